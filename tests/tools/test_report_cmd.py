"""report: the page from synthetic scenes, a synth data set and a recording, checked in headless Chromium.

The browser check injects a small script into a copy of the page (the page itself
has none) that measures every plot's drawn elements with ``getBBox`` and every
picture's ``naturalWidth``, and writes the result into the DOM that ``--dump-dom``
returns: a plot that the browser could not draw, or a picture it could not
decode, fails the test.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import cv2
import pytest

from edge.camera.recorder import SoftwareRecording
from edge.cli import main as cli
from edge.errors import EX_USAGE
from edge.sim.camera_model import D455_COLOUR_1280x720 as D455
from edge.sim.dataset import prepare, write_scene
from edge.sim.scene import render_scene

SECTIONS = ("overview", "paper", "detection", "picking", "misses", "latency")

_PROBE = """<script>
window.addEventListener("load", () => {
  const plots = [...document.querySelectorAll("svg")].map((s) => ({
    section: s.closest("section").id,
    title: s.querySelector("title").textContent,
    drawn: [...s.querySelectorAll("[data-series]")].filter((e) => {
      const b = e.getBBox(); return b.width > 0 || b.height > 0; }).length,
    width: s.getBoundingClientRect().width}));
  const images = [...document.images].map((i) => i.naturalWidth);
  const pre = document.createElement("pre"); pre.id = "probe";
  pre.textContent = JSON.stringify({plots, images, sections: [...document.querySelectorAll("section")].map((s) => s.id)});
  document.body.append(pre);
});
</script>"""


def _chromium(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        pytest.fail("the browser tests need Chromium: apt-get install -y --no-install-recommends chromium")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={tmp_path / 'chromium-profile'}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)


def probe(html: Path, tmp_path: Path) -> dict:
    """Load a copy of the page with the probe in Chromium; what the probe measured."""
    page = tmp_path / "probed.html"
    page.write_text(html.read_text(encoding="utf-8").replace("</body>", _PROBE + "</body>"), encoding="utf-8")
    dom = _chromium(tmp_path, "--virtual-time-budget=3000", "--dump-dom", page.as_uri())
    assert dom.returncode == 0, dom.stderr[-2000:]
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom.stdout, re.S)
    assert found, "the page did not finish loading in Chromium"
    return json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))


def screenshot(html: Path, tmp_path: Path) -> Path:
    shot = tmp_path / "report.png"
    _chromium(tmp_path, "--run-all-compositor-stages-before-draw", f"--screenshot={shot}",
              "--window-size=1200,2000", html.as_uri())
    img = cv2.imread(str(shot), cv2.IMREAD_GRAYSCALE)
    assert img is not None, "no screenshot"
    assert float(img.std()) > 10.0, "the screenshot is blank"
    return shot


def _run(capsys, *argv: str) -> dict:
    assert cli(["report", *argv, "--no-progress"]) == 0
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    out = tmp_path_factory.mktemp("synthetic")
    assert cli(["report", "--synthetic", "3", "--seed", "1000", "--out", str(out), "--no-progress"]) == 0
    return out


def test_synthetic_report_draws_every_plot_and_picture_in_chromium(synthetic, tmp_path):
    html = synthetic / "report.html"
    text = html.read_text(encoding="utf-8")
    assert not re.search(r'(src|href)="(https?:)?//', text), "the page must not fetch anything"
    seen = probe(html, tmp_path)
    assert seen["sections"] == list(SECTIONS)
    by_section = {p["section"] for p in seen["plots"]}
    assert by_section == {"paper", "detection", "picking", "latency"}, seen["plots"]
    for plot in seen["plots"]:
        assert plot["drawn"] > 0 and plot["width"] > 0, f"plot not drawn: {plot}"
    figures = json.loads((synthetic / "report.json").read_text())
    assert len(seen["images"]) == len(figures["worst"]) > 0, "the gallery of worst misses is empty"
    assert all(w > 0 for w in seen["images"]), "a picture of the gallery did not decode"
    screenshot(html, tmp_path)


def test_synthetic_report_figures_hang_together(synthetic):
    f = json.loads((synthetic / "report.json").read_text())
    det, pick = f["detection"], f["picking"]
    assert f["frames"] == 3 and det["images"] == 3
    assert det["labels"] == pick["stems"] > 0
    assert 0.0 <= det["mAP50"] <= 1.0 and det["mAP50_95"] <= det["mAP50"]
    o = pick["outcomes"]
    assert sum(o.values()) == pick["stems"]
    assert pick["success"] == pytest.approx(o["ok"] / pick["stems"], abs=1e-4)
    assert pick["on_mask_checked"] is True       # synthetic scenes carry the stems' masks
    assert len(f["depth_errors_mm"]) == o["ok"] + o["off"]
    assert set(f["latency_ms"]) == {"read", "detect", "pick"}
    assert all(len(v) == 3 for v in f["per_frame_ms"].values())
    assert f["pr_curve"]["recall"][-1] <= 1.0


def test_true_boxes_give_perfect_detection(tmp_path, capsys):
    cfg = tmp_path / "oracle.yaml"
    cfg.write_text("detector: {backend: oracle}\n")
    line = _run(capsys, "--synthetic", "2", "--seed", "1010", "--config", str(cfg), "--out", str(tmp_path / "o"))
    f = json.loads((tmp_path / "o" / "report.json").read_text())
    assert line["mAP50"] == pytest.approx(0.995)   # ultralytics' AP of a perfect detector, as yolo val says
    assert f["detection"]["recall"] == pytest.approx(1.0)
    assert f["picking"]["detected"] == 1.0 and f["picking"]["false_detections"] == 0


def test_a_synth_data_set_is_scored_from_its_labels_depth_and_truth(tmp_path, capsys):
    root = prepare(tmp_path / "ds")
    for index in (0, 1):      # both land in train (8:1:1 by index)
        write_scene(root, index, base_seed=5)
    out = tmp_path / "out"
    line = _run(capsys, "--data", str(root / "data.yaml"), "--split", "train", "--out", str(out))
    f = json.loads((out / "report.json").read_text())
    assert f["frames"] == 2 and line["frames"] == 2
    assert f["detection"]["images"] == 2 and f["detection"]["labels"] > 0
    assert f["picking"]["stems"] == f["detection"]["labels"]
    assert f["picking"]["on_mask_checked"] is False   # gt JSON holds no masks
    seen = probe(out / "report.html", tmp_path)
    assert all(p["drawn"] > 0 for p in seen["plots"])


def test_a_plain_yolo_data_set_gives_detection_figures_and_its_misses(tmp_path, capsys):
    root = prepare(tmp_path / "ds")
    write_scene(root, 0, base_seed=5)
    shutil.rmtree(root / "depth")
    shutil.rmtree(root / "gt")
    label = root / "labels" / "train" / "scene_000000.txt"
    # A label where there is no stem at all (the top-left corner): no box can find it.
    label.write_text(label.read_text() + "0 0.010000 0.010000 0.010000 0.010000\n")
    out = tmp_path / "out"
    _run(capsys, "--data", str(root / "data.yaml"), "--split", "train", "--out", str(out))
    f = json.loads((out / "report.json").read_text())
    assert f["detection"]["labels"] >= 2 and f["picking"] is None
    (worst,) = f["worst"]
    assert any(n.endswith("not detected") for n in worst["notes"]), worst


def test_a_recording_has_no_truth_and_says_so(tmp_path, capsys):
    rec = tmp_path / "row.db3"
    with SoftwareRecording(rec, D455, 30) as w:
        for i, seed in enumerate((3, 4)):
            sc = render_scene(seed)
            w.write(i, 1000.0 + i * 33.3, sc.frame.bgr, sc.frame.depth_mm)
    out = tmp_path / "out"
    line = _run(capsys, "--recording", str(rec), "--out", str(out))
    f = json.loads((out / "report.json").read_text())
    assert line["frames"] == 2 and line["mAP50"] is None and line["pick_success"] is None
    assert f["detection"] is None and f["picking"] is None
    assert sum(f["status_counts"].values()) > 0
    text = (out / "report.html").read_text(encoding="utf-8")
    assert "No labels in this source" in text and "No ground truth in this source" in text
    seen = probe(out / "report.html", tmp_path)
    assert {p["section"] for p in seen["plots"]} == {"paper", "latency"}
    assert all(p["drawn"] > 0 for p in seen["plots"] if p["section"] == "latency")


@pytest.mark.parametrize("argv, message", [
    (["--synthetic", "0"], "at least 1"),                  # nothing to report on
    (["--recording", "/nonexistent.db3"], "no such file"),  # a typo in the path
    (["--synthetic", "1", "--worst", "-1"], "--worst"),     # a gallery of negative size
])
def test_bad_arguments_are_usage_errors(argv, message, tmp_path, capsys):
    assert cli(["report", *argv, "--out", str(tmp_path / "o")]) == EX_USAGE
    assert message in capsys.readouterr().err


def test_true_boxes_are_refused_outside_synthetic_scenes(tmp_path, capsys):
    cfg = tmp_path / "oracle.yaml"
    cfg.write_text("detector: {backend: oracle}\n")
    root = prepare(tmp_path / "ds")
    write_scene(root, 0, base_seed=5)
    argv = ["report", "--data", str(root / "data.yaml"), "--split", "train", "--config", str(cfg),
            "--out", str(tmp_path / "o")]
    assert cli(argv) == EX_USAGE
    assert "oracle" in capsys.readouterr().err

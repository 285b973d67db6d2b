"""detect: synthetic scenes written as photos and a recording, through the shipped model.

The scenes come from edge.sim.scene.render_scene and are written with cv2.imwrite (the
colour as PNG or JPEG, the depth as 16-bit PNG), so the command reads them exactly
as it reads field photos. Bad inputs are refused before the model is loaded.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from edge.camera.recorder import SoftwareRecording
from edge.cli import main as cli
from edge.errors import EX_UNAVAILABLE, EX_USAGE
from edge.sim.camera_model import D455_COLOUR_1280x720 as D455
from edge.sim.scene import render_scene

SEEDS = (3, 4)


def leftovers(out: Path) -> list[str]:
    """What a refused run left in --out: nothing at all, hidden work folder included."""
    return sorted(p.name for p in out.iterdir()) if out.exists() else []


@pytest.fixture(scope="module")
def scenes(tmp_path_factory):
    d = tmp_path_factory.mktemp("scenes")
    out = {}
    for seed in SEEDS:
        sc = render_scene(seed)
        cv2.imwrite(str(d / f"plant{seed}.png"), sc.frame.bgr)
        cv2.imwrite(str(d / f"plant{seed}_depth.png"), sc.frame.depth_mm)
        out[seed] = sc
    cv2.imwrite(str(d / "plant3.jpg"), out[3].frame.bgr)
    cv2.imwrite(str(d / "bare.png"), np.full((720, 1280, 3), (40, 90, 50), np.uint8))
    k = D455
    (d / "d455.yaml").write_text(yaml.safe_dump({"fx": k.fx_px, "fy": k.fy_px, "cx": k.cx_px, "cy": k.cy_px,
                                                "width": k.width_px, "height": k.height_px,
                                                "coeffs": list(k.coeffs)}))
    return d, out


@pytest.fixture(scope="module")
def with_depth(scenes, tmp_path_factory):
    """One run on two photos with depth and the intrinsics file; its stdout line."""
    d, _ = scenes
    out = tmp_path_factory.mktemp("with_depth")
    argv = ["detect", str(d / "plant3.png"), str(d / "plant4.png"), "--out", str(out),
            "--depth", str(d / "plant3_depth.png"), str(d / "plant4_depth.png"),
            "--intrinsics", str(d / "d455.yaml"), "--figures"]
    return cli(argv), out


def read_rows(out: Path) -> list[dict]:
    with open(out / "detections.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def test_photos_with_depth_give_3d_points_near_the_truth(with_depth, scenes):
    status, out = with_depth
    _, truth = scenes
    assert status == 0
    rows = read_rows(out)
    doc = json.loads((out / "detections.json").read_text())
    assert len(doc["results"]) == len(rows) > 0 and doc["summary"]["stems"] == len(rows)
    ok = [r for r in rows if r["status"] == "ok"]
    assert ok, rows
    for r in ok:
        seed = int(Path(r["source"]).stem.removeprefix("plant"))
        xyz = np.array([float(r[c]) for c in ("x_cam_mm", "y_cam_mm", "z_cam_mm")])
        nearest = min(np.linalg.norm(xyz - s.pick_xyz_cam_mm) for s in truth[seed].stems)
        assert nearest < 25.0, (r, nearest)   # the picking point of a real stem, not somewhere else
        assert r["depth_given"] == "True" and r["depth_source"] in ("D", "D1")
    for name in ("plant3.png", "plant4.png"):
        img = cv2.imread(str(out / "annotated" / name))
        assert img.shape == (720, 1280, 3)
    assert any((out / "figures").rglob("*_fig9.png"))
    assert leftovers(out) == ["annotated", "detections.csv", "detections.json", "figures"]


def test_annotated_image_shows_the_results(with_depth, scenes):
    _, out = with_depth
    d, _ = scenes
    drawn = cv2.imread(str(out / "annotated" / "plant3.png")).astype(int)
    photo = cv2.imread(str(d / "plant3.png")).astype(int)
    for r in (r for r in read_rows(out) if r["source"].endswith("plant3.png") and r["u_px"]):
        u, v = int(float(r["u_px"])), int(float(r["v_px"]))
        window = np.s_[v - 8:v + 9, u - 8:u + 9]
        assert np.abs(drawn[window] - photo[window]).sum() > 0   # the point is marked there


def test_a_photo_without_depth_still_gets_its_2d_point(scenes, tmp_path, capsys):
    d, _ = scenes
    out = tmp_path / "out"
    assert cli(["detect", str(d / "plant3.jpg"), str(d / "bare.png"), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "without depth" in err and "no stems detected" in err
    rows = read_rows(out)
    assert rows and {r["source"] for r in rows} == {str(d / "plant3.jpg")}   # the bare photo: zero rows
    for r in rows:
        assert r["status"] in ("no_valid_depth", "no_stem_pixels", "no_skeleton", "roi_too_small")
        assert r["depth_given"] == "False" and r["x_cam_mm"] == ""
    assert any(r["status"] == "no_valid_depth" and r["u_px"] for r in rows)
    doc = json.loads((out / "detections.json").read_text())
    assert [i["stems"] for i in doc["inputs"]] == [len(rows), 0]
    assert (out / "annotated" / "bare.png").is_file() and (out / "annotated" / "plant3.png").is_file()


def test_a_recording_gives_one_annotated_image_per_frame(scenes, tmp_path, capsys):
    _, truth = scenes
    rec = tmp_path / "field.db3"
    with SoftwareRecording(rec, D455, 30) as w:
        for i, seed in enumerate(SEEDS):
            w.write(i, 1000.0 + i * 33.3, truth[seed].frame.bgr, truth[seed].frame.depth_mm)
    out = tmp_path / "out"
    assert cli(["detect", str(rec), "--out", str(out)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["images"] == len(SEEDS) and summary["targets"] > 0
    assert sorted(p.name for p in (out / "annotated").iterdir()) == ["field_000000.png", "field_000001.png"]
    assert {r["frame"] for r in read_rows(out)} <= {"0", "1"}


def _write(path: Path, array: np.ndarray) -> Path:
    cv2.imwrite(str(path), array)
    return path


@pytest.mark.parametrize("case, message", [
    ("missing", "input not found"),                   # a typo in a path
    ("missing_depth", "depth image not found"),
    ("depth_size", "must be aligned"),                # depth of another size than the colour
    ("depth_8bit", "16-bit"),                         # an 8-bit depth PNG (a screenshot of it)
    ("depth_colour", "channel"),                      # a colourised depth picture
    ("depth_count", "one --depth per photo"),         # two photos, one depth
    ("unknown_kind", "not a photo"),                  # a .txt
    ("not_an_image", "cannot be read as an image"),   # a .png that is not one
    ("intrinsics_size", "intrinsics are for"),        # intrinsics of another stream
    ("intrinsics_key", "missing fy"),                 # a key left out
])
def test_bad_input_is_refused_with_no_output(scenes, tmp_path, capsys, case, message):
    d, _ = scenes
    out = tmp_path / "out"
    photo, depth = str(d / "plant3.png"), str(d / "plant3_depth.png")
    argv = ["detect", photo, "--out", str(out), "--depth", depth]
    if case == "missing":
        argv[1] = str(tmp_path / "plant9.png")
    elif case == "missing_depth":
        argv[-1] = str(tmp_path / "none.png")
    elif case == "depth_size":
        argv[-1] = str(_write(tmp_path / "small.png", np.full((480, 848), 600, np.uint16)))
    elif case == "depth_8bit":
        argv[-1] = str(_write(tmp_path / "d8.png", np.full((720, 1280), 60, np.uint8)))
    elif case == "depth_colour":
        argv[-1] = str(_write(tmp_path / "dc.png", np.full((720, 1280, 3), 600, np.uint16)))
    elif case == "depth_count":
        argv[2:2] = [str(d / "plant4.png")]
    elif case == "unknown_kind":
        (tmp_path / "notes.txt").write_text("x")
        argv[1] = str(tmp_path / "notes.txt")
    elif case == "not_an_image":
        (tmp_path / "fake.png").write_bytes(b"not a png at all")
        argv[1] = str(tmp_path / "fake.png")
    elif case == "intrinsics_size":
        (tmp_path / "k.yaml").write_text("{fx: 400, fy: 400, cx: 320, cy: 240, width: 640, height: 480}")
        argv += ["--intrinsics", str(tmp_path / "k.yaml")]
    else:
        (tmp_path / "k.yaml").write_text("{fx: 400, cx: 320, cy: 240, width: 1280, height: 720}")
        argv += ["--intrinsics", str(tmp_path / "k.yaml")]
    assert cli(argv) == EX_USAGE
    assert message in capsys.readouterr().err
    assert leftovers(out) == []


def test_a_run_that_fails_half_way_leaves_no_results(scenes, tmp_path, capsys):
    """A damaged recording after a good photo: the photo's work is thrown away with it."""
    d, _ = scenes
    out = tmp_path / "out"
    out.mkdir()
    (out / "detections.json").write_text("{}")   # an earlier, complete run's results stay as they were
    bad = tmp_path / "broken.db3"
    bad.write_bytes(b"\x00" * 4096)
    status = cli(["detect", str(d / "bare.png"), str(bad), "--out", str(out)])
    assert status == EX_UNAVAILABLE   # the recording cannot be played: a camera error
    assert "broken.db3" in capsys.readouterr().err
    assert leftovers(out) == ["detections.json"] and (out / "detections.json").read_text() == "{}"

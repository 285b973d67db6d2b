"""``tomato-edge run``: the demo end to end, its refusals, and a clean stop on SIGTERM."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from edge.cli import main

MODELS = Path(__file__).resolve().parents[3] / "models"


def _lines(out: str) -> list[dict]:
    return [json.loads(line) for line in out.strip().splitlines() if line.startswith("{")]


def test_demo_runs_the_shipped_model_and_the_controller_gets_what_was_published(tmp_path, capsys):
    # On a loaded machine the loop falls behind the camera: the capture thread keeps only
    # the latest frame, so the loop sees fewer frames of each scene, further apart, and
    # a track unseen for tracking.max_age_s is dropped before it confirms (the shipped
    # model finds one stem in these scenes). Pacing the camera at 5 fps and a longer age
    # keep the test on what it checks: what was published reaches the controller.
    cfg = tmp_path / "paced.yaml"
    cfg.write_text("camera: {fps: 5}\ntracking: {max_age_s: 5.0}\n")
    assert main(["run", "--demo", "--frames", "6", "--config", str(cfg)]) == 0
    lines = _lines(capsys.readouterr().out)
    frames = [x for x in lines if "seq" in x]
    received = [x["controller_received"] for x in lines if "controller_received" in x]
    summary = lines[-1]
    assert summary["backend"] == "openvino", "the demo must run the shipped model, not a fallback"
    assert len(frames) == 6 and summary["summary"]["frames"] == 6
    assert summary["summary"]["detections"] == sum(f["detections"] for f in frames)
    # No detection is lost: each one is measured or a counted reason.
    assert summary["summary"]["detections"] == summary["summary"]["measured"] + sum(
        summary["no_target_reasons"].values())
    # The demo holds each scene for several frames, so stems keep their track ids.
    ids = [t["id"] for f in frames for t in f["targets"]]
    assert ids and all(isinstance(i, int) for i in ids)
    assert len(set(ids)) < len(ids), f"no track id came back on a later frame: {ids}"
    # What the simulated controller decoded is what the loop published, to the wire's 0.1 mm.
    by_seq = {f["seq"]: f["targets"] for f in frames}
    non_empty = [r for r in received if r["targets_mm"]]
    assert non_empty, "the simulated controller received no target"
    for r in non_empty:
        assert sorted(r["track_ids"]) == sorted(t["id"] for t in by_seq[r["frame_seq"]])
        sent = sorted(t["xyz_base_mm"] for t in by_seq[r["frame_seq"]])
        assert len(sent) == len(r["targets_mm"])
        for a, b in zip(sorted(r["targets_mm"]), sent, strict=True):
            assert max(abs(x - y) for x, y in zip(a, b, strict=True)) <= 0.11
    assert summary["link"]["protocol"] == "framed" and summary["controller"]["last_status_state"] == "paused"


def test_a_corrupt_model_is_an_error_even_in_the_demo(tmp_path, capsys):
    for f in MODELS.glob("stem_fastmlca_n_int8_ov.*"):
        shutil.copy(f, tmp_path / f.name)
    binary = tmp_path / "stem_fastmlca_n_int8_ov.bin"
    data = bytearray(binary.read_bytes())
    data[len(data) // 2] ^= 0x01
    binary.write_bytes(bytes(data))
    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"detector: {{backend: openvino, model_path: {tmp_path / 'stem_fastmlca_n_int8_ov.xml'}}}\n")
    rc = main(["run", "--demo", "--config", str(cfg), "--frames", "1"])
    out, err = capsys.readouterr()
    assert rc != 0
    assert not [x for x in _lines(out) if "seq" in x], "no frame may run on a corrupt model"
    assert "sha256" in err or "hash" in err


def test_frames_must_be_positive(capsys):
    assert main(["run", "--demo", "--frames", "0"]) == 64
    assert "at least 1" in capsys.readouterr().err


def test_sigterm_mid_run_stops_within_two_seconds_with_a_last_status():
    proc = subprocess.Popen([sys.executable, "-m", "edge.cli", "run", "--demo", "--frames", "100000"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        first = proc.stdout.readline()
        while first and '"seq"' not in first:
            first = proc.stdout.readline()
        assert '"seq"' in first, proc.stderr.read()
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=10)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert took <= 2.0, f"stopping took {took:.2f} s"
    summary = _lines(out)[-1]
    assert summary["stop"] == "signal SIGTERM"
    assert summary["controller"]["last_status_state"] == "paused"


def test_a_missing_serial_port_is_retried_and_reported(tmp_path, capsys):
    cfg = tmp_path / "noport.yaml"
    cfg.write_text(f"detector: {{backend: oracle}}\nlink: {{protocol: framed, port: {tmp_path / 'nope'}}}\n")
    assert main(["run", "--config", str(cfg), "--frames", "3"]) == 0
    out, err = capsys.readouterr()
    summary = _lines(out)[-1]
    assert summary["link"]["port_open"] is False and summary["link"]["port_open_failures"] >= 1
    assert "No such file" in summary["link"]["last_port_error"]
    assert summary["loop"]["state"] == "degraded"
    assert f"port {tmp_path / 'nope'} not open" in err

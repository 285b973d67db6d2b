"""`tomato-edge run --demo`: the main job on its embedded defaults, end to end."""

from __future__ import annotations

import json

import pytest

from edge.cli import main

pytest.importorskip("edge.sim.scene", reason="the synthetic camera (edge.sim) is not importable")


def _lines(out: str) -> list[dict]:
    return [json.loads(line) for line in out.strip().splitlines() if line.startswith("{")]


def test_demo_reports_every_frame_and_a_consistent_summary(capsys):
    assert main(["run", "--demo", "--frames", "3"]) == 0
    lines = _lines(capsys.readouterr().out)
    frames, summary = lines[:-1], lines[-1]
    assert [f["seq"] for f in frames] == [0, 1, 2]
    assert summary["summary"]["frames"] == 3
    assert summary["summary"]["detections"] == sum(f["detections"] for f in frames)
    assert summary["summary"]["targets"] == sum(len(f["targets"]) for f in frames)
    # One TARGETS message per frame reaches the (simulated) link, empty ones included.
    assert summary["link"] == {"protocol": "none", "target_messages_published": 3}
    # No detection is lost: each one is a target or a counted reason.
    assert summary["summary"]["detections"] == summary["summary"]["targets"] + sum(
        summary["no_target_reasons"].values())
    for f in frames:
        assert len(f["targets"]) <= f["detections"]
        for t in f["targets"]:
            assert len(t["xyz_base_mm"]) == 3 and 0.0 <= t["score"] <= 1.0


def test_frames_must_be_positive():
    with pytest.raises(SystemExit, match="at least 1"):
        main(["run", "--demo", "--frames", "0"])

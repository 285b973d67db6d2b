"""``bench loop`` runs the real loop to the simulated controller and prints one JSON object last."""

from __future__ import annotations

import json

from edge.cli import main

KEYS = {"fps", "camera_fps", "latency_ms_p50", "latency_ms_p99", "stage_ms_p50", "overhead_ms_p50",
        "dropped_frames", "cpu_percent", "rss_mb_peak", "backend", "fps_goal_ratio"}


def test_prints_the_loop_figures(capsys):
    assert main(["bench", "loop", "--seconds", "2", "--backend", "oracle", "--bank", "2", "--fps", "15",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert KEYS <= set(out)
    assert set(out["stage_ms_p50"]) == {"capture", "detect", "pick", "publish"}
    assert out["backend"] == "oracle" and out["frames"] > 0 and out["camera_fps"] > 0
    assert out["latency_ms_p50"] > 0 and out["rss_mb_peak"] > 0

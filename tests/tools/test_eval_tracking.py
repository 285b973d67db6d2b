"""`tomato-edge eval tracking`: the scoring on hand-made sequences, and the command on rendered ones."""

from __future__ import annotations

import json

import numpy as np
import pytest

from edge.camera.synthetic import scaled_intrinsics
from edge.config import load_config
from edge.sim.camera_model import project_points
from edge.sim.scene import StemTruth
from edge.track import TrackingConfig
from edge.types import PickResult, PickStatus
from tomato_edge_tools.eval_tracking import IdLog, SeqFrame, apply, evaluate, match_truth, travel

INTR = scaled_intrinsics(320, 180)
APPROACH_MM = 5.0
STEM_BASE = np.array([0.0, 0.0, 500.0])


def stem_at(k: int) -> tuple[StemTruth, np.ndarray]:
    """The one stem of frame ``k``, seen from a camera ``k * APPROACH_MM`` nearer; and that pose."""
    T = travel(np.eye(4), k * APPROACH_MM)
    cam = apply(np.linalg.inv(T), STEM_BASE)
    u, v = project_points(cam[None, :], INTR)[0]
    mask = np.zeros((INTR.height_px, INTR.width_px), bool)
    mask[:, int(round(u)) - 1:int(round(u)) + 2] = True
    box = (u - 2.0, v - 20.0, u + 2.0, v + 20.0)
    return StemTruth(box, mask, 1.0, True, (u, v), tuple(cam), 2.0, 60.0), T


def result(truth: StemTruth, dz_mm: float, source: str = "D") -> PickResult:
    cam = np.asarray(truth.pick_xyz_cam_mm) + (0.0, 0.0, dz_mm)
    return PickResult(PickStatus.OK, truth.box_xyxy_px, 0.9, uv_px=truth.pick_uv_px, depth_mm=float(cam[2]),
                      depth_source=source, xyz_cam_mm=tuple(cam), xyz_base_mm=tuple(cam))


def sequence(dz_mm: list[float], sources: list[str], start_seq: int = 0, t0_s: float = 0.0) -> list[SeqFrame]:
    out = []
    for k, (dz, src) in enumerate(zip(dz_mm, sources, strict=True)):
        truth, T = stem_at(k)
        res = result(truth, dz, src) if src != "none" else PickResult(
            PickStatus.NO_VALID_DEPTH, truth.box_xyxy_px, 0.9, uv_px=truth.pick_uv_px)
        out.append(SeqFrame(start_seq + k, t0_s + k / 30.0, T, INTR, [truth], [res]))
    return out


def test_fused_beats_single_where_the_last_frame_is_off_and_without_depth():
    config = load_config(None)
    biased = sequence([0.5, -0.5, 0.3, -0.2, 6.0], ["D", "D", "D", "D", "D1"])       # last frame: D1 6 mm off
    holed = sequence([0.2, -0.3, 0.4, 0.1, 0.0], ["D", "D", "D", "D", "none"], 10, 5.0)  # last frame: no depth
    out = evaluate(2, 0, config, TrackingConfig(), None, frames=5, approach_mm=APPROACH_MM, progress=False,
                   sequences=[biased, holed])
    assert (out["stems"], out["frames"], out["stem_frames"]) == (2, 10, 10)
    assert out["single_depth_within_2_5mm"] == 0.0 and out["single_no_valid_depth"] == 0.5
    assert out["fused_depth_within_2_5mm"] == 1.0 and out["fused_no_valid_depth"] == 0.0
    assert out["fused_pick_success"] == 1.0 and out["single_pick_success"] == 0.5      # 6 mm is within 10 mm
    assert out["id_switches_per_100"] == 0.0 and out["fragmented_per_100"] == 0.0
    assert out["fusion_latency_ms"] == pytest.approx(100.0)
    # Not told the 5 mm steps, a mean lags the approach by about half the window's travel;
    # the constant-velocity fit, which motion: auto gives unposed frames, lags less.
    static = evaluate(2, 0, config, TrackingConfig(motion="static"), None, frames=5, approach_mm=APPROACH_MM,
                      progress=False, sequences=[biased, holed])
    assert static["nopose_fused_depth_abs_err_mm_median"] > 5.0
    assert out["nopose_fused_depth_abs_err_mm_median"] < static["nopose_fused_depth_abs_err_mm_median"]
    assert static["fused_depth_within_2_5mm"] == 1.0          # told the pose, the model does not matter


def test_id_log_counts_switches_and_fragments_per_100_stem_frames():
    log = IdLog(stem_frames=10)
    for tid in (1, 1, 2, 1, 1):        # away and back: two switches, one extra id
        log.add("a", tid)
    for tid in (3, 3, None, 3, 2):     # a frame without a track is neither; track 2 then takes a second stem
        log.add("b", tid)
    assert log.summary("") == {"id_switches_per_100": 30.0, "fragmented_per_100": 20.0, "merged_per_100": 10.0}


def test_truth_identity_follows_a_stem_and_opens_new_ones():
    known: list[np.ndarray] = []
    assert match_truth(known, [np.array([0.0, 0.0, 500.0]), np.array([100.0, 0.0, 500.0])]) == [0, 1]
    assert match_truth(known, [np.array([101.0, 0.0, 503.0]), np.array([0.0, 300.0, 500.0])]) == [1, 2]
    # The camera's travel and the truth it moves agree: a stem standing still stays put in the base frame.
    pts = [apply(T, s.pick_xyz_cam_mm) for s, T in (stem_at(k) for k in range(4))]
    assert np.allclose(pts, STEM_BASE)


def test_eval_tracking_command(capsys):
    from edge.cli import main

    assert main(["eval", "tracking", "--count", "2", "--frames", "3", "--seed", "7000", "--json"]) == 0
    cap = capsys.readouterr()
    d = json.loads(cap.out.strip().splitlines()[-1])
    for key in ("single_depth_within_2_5mm", "fused_depth_within_2_5mm", "single_pick_success", "fused_pick_success",
                "single_no_valid_depth", "fused_no_valid_depth"):
        assert 0.0 <= d[key] <= 1.0, key
    assert d["stems"] >= 2 and d["frames"] == 3 * d["sequences"]
    assert d["id_switches_per_100"] >= 0.0 and d["tracker_ms_p50"] > 0.0 and d["fusion_latency_ms"] == 100.0
    assert d["counters"]["frames"] == d["frames"]
    assert "eval tracking" in cap.err


def test_eval_tracking_bad_override_is_a_config_error(capsys):
    from edge.cli import main

    assert main(["eval", "tracking", "--count", "1", "--no-progress", "--set", "min_confirmations=0"]) == 78
    assert main(["eval", "tracking", "--count", "1", "--no-progress", "--set", "gate"]) == 78
    assert "min_confirmations" in capsys.readouterr().err


def test_eval_tracking_scores_a_named_condition(capsys):
    from edge.cli import main

    argv = ["eval", "tracking", "--count", "2", "--frames", "2", "--seed", "7000", "--json", "--no-progress"]
    assert main([*argv, "--condition", "stereo_depth"]) == 0
    stereo = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert main(argv) == 0
    plain = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert stereo["condition"] == "stereo_depth" and plain["condition"] == "default"
    # The same stems, their depth matched instead of modelled.
    assert stereo["stems"] == plain["stems"]
    assert stereo["single_depth_abs_err_mm_median"] != plain["single_depth_abs_err_mm_median"]


@pytest.mark.parametrize("argv", [["--count", "0"], ["--frames", "0"], ["--approach-mm-per-frame", "60"],
                                  ["--condition", "moonlit"]])
def test_eval_tracking_refuses_bad_arguments(argv, capsys):
    from edge.cli import main

    assert main(["eval", "tracking", *argv]) == 64
    assert "eval tracking" in capsys.readouterr().err

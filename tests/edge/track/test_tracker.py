"""The tracker: stable ids, fused depth, confirmation, ageing, camera motion and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from edge.track import Tracker, TrackingConfig, as_targets
from edge.types import PickResult, PickStatus

DT_S = 1.0 / 30.0


def ok(xyz, box=(100.0, 100.0, 120.0, 160.0), source="D", cam=None) -> PickResult:
    """An OK result whose base and camera points are ``xyz`` (identity hand-eye) unless ``cam`` is given."""
    return PickResult(PickStatus.OK, box, 0.9, uv_px=((box[0] + box[2]) / 2, (box[1] + box[3]) / 2),
                      depth_mm=xyz[2], depth_source=source, xyz_cam_mm=tuple(cam or xyz), xyz_base_mm=tuple(xyz))


def no_depth(box=(100.0, 100.0, 120.0, 160.0)) -> PickResult:
    return PickResult(PickStatus.NO_VALID_DEPTH, box, 0.9, uv_px=((box[0] + box[2]) / 2, (box[1] + box[3]) / 2),
                      reason="no depth")


def run(tracker, frames, start=0):
    """Feed ``frames`` (lists of results) at 30 fps; the targets after each."""
    return [tracker.update(start + i, (start + i) * DT_S, r) for i, r in enumerate(frames)]


def test_ids_are_stable_and_distinct_over_noisy_frames():
    rng = np.random.default_rng(0)
    a, b = np.array([0.0, 0.0, 500.0]), np.array([60.0, 10.0, 520.0])
    box_a, box_b = (100.0, 100.0, 120.0, 160.0), (200.0, 110.0, 220.0, 170.0)
    tr = Tracker(TrackingConfig())
    out = run(tr, [[ok(tuple(a + rng.normal(0, 1.0, 3)), box_a), ok(tuple(b + rng.normal(0, 1.0, 3)), box_b)]
                   for _ in range(20)])
    ids = {tuple(sorted((t.result_index, t.track_id) for t in frame)) for frame in out}
    assert len(ids) == 1 and len({tid for _, tid in ids.pop()}) == 2
    assert tr.counters().tracks_created == 2 and tr.counters().associations == 38


def test_two_stems_on_the_same_box_are_kept_apart_by_depth():
    # A stem 40 mm behind another, where the image puts both boxes in the same place.
    tr = Tracker(TrackingConfig())
    out = run(tr, [[ok((0.0, 0.0, 500.0)), ok((0.0, 0.0, 540.0))] for _ in range(5)])
    by_index = [{t.result_index: t.track_id for t in frame} for frame in out]
    assert all(d == by_index[0] for d in by_index) and len(set(by_index[0].values())) == 2


def test_the_point_is_published_only_after_the_confirmations_and_then_is_the_fused_one():
    tr = Tracker(TrackingConfig(min_confirmations=3, motion="static"))
    zs = [500.0, 502.0, 501.0, 515.0, 501.0]          # the fourth is off by more than outlier_mm
    out = run(tr, [[ok((0.0, 0.0, z))] for z in zs])
    assert [f[0].confirmed for f in out] == [False, False, True, True, True]
    assert [f[0].xyz_base_mm is None for f in out] == [True, True, False, False, False]
    assert out[2][0].xyz_base_mm == pytest.approx((0.0, 0.0, 501.0))
    assert out[3][0].xyz_base_mm == pytest.approx((0.0, 0.0, 501.0))      # the outlier left out
    assert out[4][0].frames_fused == 4 and out[4][0].sources.d == 5
    assert len(as_targets(out[1])) == 0 and as_targets(out[4])[0].frame_seq == 4


def test_a_frame_without_depth_keeps_the_fused_point_flagged_stale():
    tr = Tracker(TrackingConfig(min_confirmations=2, motion="static"))
    out = run(tr, [[ok((0.0, 0.0, 500.0))], [ok((0.0, 0.0, 502.0))], [no_depth()], []])
    seen_no_depth, unseen = out[2][0], out[3][0]
    assert seen_no_depth.xyz_base_mm == pytest.approx((0.0, 0.0, 501.0))
    assert seen_no_depth.depth_fresh is False and seen_no_depth.result_index == 0
    assert seen_no_depth.sources.none == 1 and out[1][0].depth_fresh is True
    assert unseen.result_index is None and unseen.xyz_base_mm is not None
    assert tr.counters().empty_frames == 1


def test_tracks_age_out_and_the_fused_point_expires_with_the_depth():
    cfg = TrackingConfig(min_confirmations=1, max_age_s=0.1)
    tr = Tracker(cfg)
    tr.update(0, 0.0, [ok((0.0, 0.0, 500.0))])
    # Seen again without depth after 0.08 s, then 0.16 s: alive, but the depth is too old.
    assert tr.update(1, 0.08, [no_depth()])[0].xyz_base_mm is not None
    late = tr.update(2, 0.16, [no_depth()])[0]
    assert late.track_id == 1 and late.xyz_base_mm is None and not late.confirmed
    assert tr.update(3, 0.30, []) == [] and tr.counters().tracks_dropped == 1
    again = tr.update(4, 0.31, [ok((0.0, 0.0, 500.0))])
    assert [t.track_id for t in again] == [2]           # a new id, never a reused one


def approach(tracker, *, posed: bool, box_step_px: float, frames: int = 6):
    """A stem standing still while the camera approaches 30 mm per frame (beyond the gate)."""
    stem_base = np.array([10.0, -20.0, 600.0])
    out = []
    for k in range(frames):
        T = np.eye(4)
        T[2, 3] = 30.0 * k
        box = (100.0 + box_step_px * k, 100.0, 120.0 + box_step_px * k, 160.0)
        r = ok(tuple(stem_base - T[:3, 3]), box)       # xyz_base_mm as the fixed (identity) hand-eye gives it
        out = tracker.update(k, k * DT_S, [r], T_base_cam=T if posed else None)
    return out, tuple(stem_base)


def test_known_camera_motion_keeps_the_track_and_its_point():
    out, stem_base = approach(tr := Tracker(TrackingConfig()), posed=True, box_step_px=40.0)
    assert [t.track_id for t in out] == [1] and out[0].xyz_base_mm == pytest.approx(stem_base)
    assert out[0].frames_fused == 6 and tr.counters().gated_points == 0


def test_unknown_motion_beyond_both_gates_opens_a_new_track_each_frame():
    # The documented tolerance: the point jumps beyond gate_mm and the box keeps no overlap.
    approach(tr := Tracker(TrackingConfig()), posed=False, box_step_px=40.0)
    assert tr.counters().tracks_created == 6


def test_unknown_motion_beyond_the_gate_with_a_steady_box_keeps_the_id_and_restarts_the_fusion():
    out, _ = approach(tr := Tracker(TrackingConfig(reseed_after=2)), posed=False, box_step_px=0.0)
    c = tr.counters()
    # Frames 1, 3, 5 are gated out; frames 2 and 4 restart the track's points.
    assert [t.track_id for t in out] == [1] and (c.gated_points, c.reseeds) == (5, 2)
    assert out[0].confirmations == 1 and not out[0].confirmed


def test_a_background_reading_keeps_the_id_and_stays_out_of_the_fused_point():
    tr = Tracker(TrackingConfig(min_confirmations=2, motion="static"))
    out = run(tr, [[ok((0.0, 0.0, 500.0))], [ok((0.0, 0.0, 502.0))], [ok((0.0, 0.0, 690.0))],
                   [ok((0.0, 0.0, 501.0))]])
    assert {t.track_id for f in out for t in f} == {1}
    assert out[2][0].xyz_base_mm == pytest.approx((0.0, 0.0, 501.0)) and out[2][0].depth_fresh is False
    assert out[3][0].xyz_base_mm == pytest.approx((0.0, 0.0, 501.0)) and out[3][0].sources.none == 1
    assert tr.counters().gated_points == 1 and tr.counters().reseeds == 0


def test_unknown_motion_within_the_gate_keeps_the_id():
    tr = Tracker(TrackingConfig(gate_mm=25.0))
    out = run(tr, [[ok((0.0, 0.0, 600.0 - 5.0 * k))] for k in range(8)])
    assert {t.track_id for f in out for t in f} == {1}


@pytest.mark.parametrize(("motion", "lag_mm"), [
    ("auto", 0.0),                  # no pose: the line follows the drift
    ("static", 3.5),                # a mean of the 8 kept points lags by 3.5 frames' travel
    ("constant_velocity", 0.0),
])
def test_unreported_drift_is_followed_by_the_constant_velocity_fit(motion, lag_mm):
    # The camera approaches 1 mm per frame unreported: the stem drifts 1 mm per frame nearer.
    tr = Tracker(TrackingConfig(motion=motion))
    out = run(tr, [[ok((0.0, 0.0, 600.0 - 1.0 * k))] for k in range(12)])
    assert out[-1][0].track_id == 1
    assert out[-1][0].xyz_base_mm[2] == pytest.approx(600.0 - 11.0 + lag_mm, abs=1e-6)


def test_auto_fuses_posed_frames_as_standing_still():
    # Told the pose, a stem's points scatter about one place; the mean and the line differ at the end.
    zs = [500.0, 501.0, 500.0, 501.0, 500.0, 503.0]
    posed = Tracker(TrackingConfig(motion="auto"))
    blind = Tracker(TrackingConfig(motion="auto"))
    for k, z in enumerate(zs):
        a = posed.update(k, k * DT_S, [ok((0.0, 0.0, z))], T_base_cam=np.eye(4))
        b = blind.update(k, k * DT_S, [ok((0.0, 0.0, z))])
    assert a[0].xyz_base_mm[2] == pytest.approx(np.mean(zs))
    assert b[0].xyz_base_mm[2] > a[0].xyz_base_mm[2]


def test_a_result_without_depth_is_associated_by_its_box_alone():
    tr = Tracker(TrackingConfig())
    tr.update(0, 0.0, [no_depth((100.0, 100.0, 120.0, 160.0))])
    out = tr.update(1, DT_S, [no_depth((102.0, 101.0, 122.0, 161.0)), no_depth((400.0, 100.0, 420.0, 160.0))])
    assert sorted((t.result_index, t.track_id) for t in out) == [(0, 1), (1, 2)]
    assert all(t.xyz_base_mm is None and t.confirmations == 0 for t in out)


def test_mode_off_publishes_each_frames_own_point_only():
    tr = Tracker(TrackingConfig(mode="off"))
    out = run(tr, [[ok((0.0, 0.0, 500.0))], [ok((0.0, 0.0, 504.0))], [no_depth()]])
    assert out[0][0].xyz_base_mm == (0.0, 0.0, 500.0) and out[1][0].xyz_base_mm == (0.0, 0.0, 504.0)
    assert out[2][0].xyz_base_mm is None and {f[0].track_id for f in out} == {1}


@pytest.mark.parametrize(("seq", "t_s"), [
    (4, 0.5),           # the same seq again
    (3, 0.5),           # an older seq
    (6, 0.1),           # a newer seq whose capture time went back
    (6, math.nan),      # a capture time that is not a time
    ("x", 0.5),         # not a sequence number
])
def test_a_stale_or_malformed_frame_is_refused_and_counted(seq, t_s):
    tr = Tracker(TrackingConfig(min_confirmations=1))
    tr.update(4, 0.4, [ok((0.0, 0.0, 500.0))])
    assert tr.update(seq, t_s, [ok((0.0, 0.0, 900.0))]) == []
    c = tr.counters()
    assert c.stale_frames == 1 and c.tracks_created == 1
    assert tr.update(5, 0.45, [ok((0.0, 0.0, 500.0))])[0].xyz_base_mm == (0.0, 0.0, 500.0)


def test_non_finite_points_and_bad_poses_become_measurements_without_depth():
    tr = Tracker(TrackingConfig(min_confirmations=1))
    nan_cam = ok((0.0, 0.0, 500.0), cam=(math.nan, 0.0, 500.0))
    out = tr.update(0, 0.0, [nan_cam], T_base_cam=np.eye(4))
    assert out[0].xyz_base_mm is None and out[0].sources.none == 1
    bad_T = np.eye(4)
    bad_T[0, 0] = 2.0                                   # not a rotation
    out = tr.update(1, DT_S, [ok((0.0, 0.0, 500.0))], T_base_cam=bad_T)
    assert out[0].track_id == 1 and out[0].xyz_base_mm is None
    tr.update(2, 2 * DT_S, [ok((0.0, 0.0, 500.0))], T_base_cam=[[1, 2], [3, 4]])
    c = tr.counters()
    assert (c.non_finite_points, c.bad_transforms) == (1, 2)


def test_unusable_results_are_dropped_and_counted():
    tr = Tracker(TrackingConfig())
    junk = [None, "result", ok((0.0, 0.0, 500.0), box=(math.nan, 0.0, 10.0, 10.0)),
            PickResult(PickStatus.NO_STEM_PIXELS, (0.0, 0.0, 10.0, 10.0), 0.5)]
    assert tr.update(0, 0.0, junk) == []
    c = tr.counters()
    assert (c.bad_results, c.ignored_results, c.empty_frames, c.tracks_created) == (3, 1, 1, 0)
    assert tr.update(1, DT_S, 42) == [] and tr.counters().bad_results == 4       # not a sequence at all


def test_a_full_table_drops_new_tracks_and_keeps_the_old():
    tr = Tracker(TrackingConfig(max_tracks=2))
    boxes = [(100.0 * i, 0.0, 100.0 * i + 20.0, 60.0) for i in range(4)]
    out = tr.update(0, 0.0, [ok((100.0 * i, 0.0, 500.0), b) for i, b in enumerate(boxes)])
    assert [t.result_index for t in out] == [0, 1] and tr.counters().table_full == 2
    out = tr.update(1, DT_S, [ok((100.0 * i, 0.0, 500.0), b) for i, b in enumerate(boxes)])
    assert [t.track_id for t in out] == [1, 2] and tr.counters().table_full == 4


def test_reset_forgets_tracks_and_the_last_frame():
    tr = Tracker(TrackingConfig())
    tr.update(10, 1.0, [ok((0.0, 0.0, 500.0))])
    tr.reset()
    assert len(tr) == 0
    assert [t.track_id for t in tr.update(0, 0.0, [ok((0.0, 0.0, 500.0))])] == [2]


def test_settings_refuse_unknown_fields_and_bad_values():
    with pytest.raises(ValueError, match="extra"):
        TrackingConfig(gate=10.0)
    with pytest.raises(ValueError, match="mode"):
        TrackingConfig(mode="kalman")
    with pytest.raises(ValueError, match="min_confirmations"):
        TrackingConfig(min_confirmations=0)

"""pick(): one result per detection, a status and a reason for every failure path."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from edge.config import AppConfig, parse_config
from edge.errors import PickingError
from edge.picking import pick, pick_one
from edge.picking.geometry import check_rigid
from edge.types import Detections, Frame, Intrinsics, PickStatus

INTR = Intrinsics(160, 120, 100.0, 100.0, 80.0, 60.0, model="none")
STEM_BOX = (60.0, 30.0, 75.0, 91.0)          # the stem's bounding box, x2/y2 exclusive


def make_frame(*, stem_depth=600, bg_depth=900, uniform=False, seq=3) -> Frame:
    """A dark background, a bright leaf, and a green stem from (62, 31) to (72, 89), 4 px wide."""
    bgr = np.full((120, 160, 3), (35, 60, 40), np.uint8)
    depth = np.full((120, 160), bg_depth, np.uint16)
    if not uniform:
        cv2.rectangle(bgr, (10, 20), (45, 100), (120, 210, 150), -1)
        cv2.line(bgr, (62, 31), (72, 89), (60, 150, 90), 4)
        mask = np.zeros((120, 160), np.uint8)
        cv2.line(mask, (62, 31), (72, 89), 1, 4)
        depth[mask > 0] = stem_depth
        rng = np.random.default_rng(0)
        bgr = np.clip(bgr + rng.normal(0, 2, bgr.shape), 0, 255).astype(np.uint8)
    return Frame(seq=seq, t_capture_s=1.0, bgr=bgr, depth_mm=depth, intrinsics=INTR)


def config(**picking) -> AppConfig:
    return parse_config({"picking": picking})


def test_a_clean_stem_is_picked_on_its_centre_line_with_its_depth():
    res = pick(make_frame(), Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False))
    assert len(res) == 1
    r = res[0]
    assert r.status is PickStatus.OK and r.reason.startswith(r.rule)
    u, v = r.uv_px
    assert v == pytest.approx(60.0, abs=0.5)                  # the box's centre row
    u_line = 62 + (72 - 62) * (v - 31) / (89 - 31)
    assert abs(u - u_line) <= 1.0
    assert r.depth_mm == 600.0 and r.depth_source == "D"
    assert np.allclose(r.xyz_cam_mm, ((u - 80) * 6.0, (v - 60) * 6.0, 600.0))
    assert r.xyz_base_mm == r.xyz_cam_mm                      # identity hand-eye by default
    assert r.debug["t_ms"] > 0


def test_surface_to_axis_adds_the_radius_and_the_hand_eye_transform_applies():
    T = np.eye(4)
    T[:3, 3] = (100.0, -50.0, 10.0)
    cfg = parse_config({"geometry": {"T_base_cam": T.tolist()}})
    r = pick(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
    assert r.status is PickStatus.OK
    rng_surface = math.sqrt(sum(c * c for c in geo_surface(r)))
    assert np.linalg.norm(r.xyz_cam_mm) - rng_surface == pytest.approx(r.debug["radius_mm"], abs=1e-6)
    assert 1.0 <= r.debug["radius_mm"] <= 2.5
    assert np.allclose(np.subtract(r.xyz_base_mm, r.xyz_cam_mm), (100.0, -50.0, 10.0))


def geo_surface(r):
    from edge.picking.geometry import deproject
    return deproject(INTR, r.uv_px[0], r.uv_px[1], r.depth_mm)


def test_a_hole_in_the_depth_is_filled_by_secondary_extraction():
    f = make_frame()
    u, v = 67, 60
    f.depth_mm[v - 3:v + 4, u - 5:u + 6] = 0                  # the point itself reads nothing
    r = pick(f, Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.OK and r.depth_source == "D1"
    assert r.depth_mm == pytest.approx(600.0, abs=1.0)


def test_no_depth_anywhere_gives_no_target():
    f = make_frame(stem_depth=0, bg_depth=0)
    r = pick(f, Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.NO_VALID_DEPTH and "no valid depth" in r.reason
    assert r.xyz_cam_mm is None and r.xyz_base_mm is None and r.uv_px is not None


def test_depth_outside_the_window_gives_no_target():
    r = pick(make_frame(stem_depth=1500, bg_depth=2000), Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.NO_VALID_DEPTH


@pytest.mark.parametrize("box, match", [
    ((70.0, 50.0, 72.0, 52.0), "min_roi_px"),               # 2x2 px box, margin 0
    ((300.0, 10.0, 320.0, 40.0), "min_roi_px"),             # outside the image
])
def test_too_small_or_outside_boxes(box, match):
    r = pick(make_frame(), Detections.from_boxes([box]), config(roi_margin_px=0))[0]
    assert r.status is PickStatus.ROI_TOO_SMALL and match in r.reason


def test_a_non_finite_box_is_refused_with_a_reason():
    cfg = config()
    r = pick_one(make_frame(), (math.nan, 0.0, 10.0, 10.0), 0.5, cfg, check_rigid(np.eye(4)))
    assert r.status is PickStatus.ROI_TOO_SMALL and "finite" in r.reason


def test_a_single_colour_roi_has_no_stem_pixels():
    r = pick(make_frame(uniform=True), Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.NO_STEM_PIXELS and "single colour" in r.reason


def test_an_empty_skeleton_gives_no_target():
    r = pick_one(make_frame(), STEM_BOX, 0.5, config(), check_rigid(np.eye(4)),
                 thin_fn=lambda m: np.zeros_like(m, bool))
    assert r.status is PickStatus.NO_SKELETON and "thinning" in r.reason and r.xyz_base_mm is None


def test_outside_the_work_envelope():
    cfg = parse_config({"geometry": {"envelope_min_mm": [-10, -10, 0], "envelope_max_mm": [10, 10, 100]}})
    r = pick(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
    assert r.status is PickStatus.OUTSIDE_ENVELOPE and "envelope" in r.reason
    assert r.xyz_base_mm is None and r.depth_mm is not None


def test_one_result_per_detection_in_order_and_none_for_none():
    f = make_frame()
    boxes = [STEM_BOX, (0.0, 0.0, 3.0, 3.0), STEM_BOX]
    res = pick(f, Detections.from_boxes(boxes, score=[0.9, 0.5, 0.7]), config(roi_margin_px=0))
    assert [r.status for r in res] == [PickStatus.OK, PickStatus.ROI_TOO_SMALL, PickStatus.OK]
    assert [r.score for r in res] == pytest.approx([0.9, 0.5, 0.7])
    assert pick(f, Detections.empty(), config()) == []


def test_same_frame_same_answer():
    f = make_frame()
    a = pick(f, Detections.from_boxes([STEM_BOX]), config())[0]
    b = pick(f, Detections.from_boxes([STEM_BOX]), config())[0]
    assert a.uv_px == b.uv_px and a.xyz_base_mm == b.xyz_base_mm


def test_paper_literal_settings_still_pick_a_clean_stem():
    cfg = config(thin_eroded=True, d1_statistic="mean", d1_source="eroded", d_behind_mm=None,
                 surface_to_axis=False, stem_radius_mm=None)
    r = pick(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
    assert r.status is PickStatus.OK and r.depth_mm == 600.0


def test_non_rigid_hand_eye_is_refused():
    cfg = AppConfig()
    bad = cfg.model_copy(update={"geometry": cfg.geometry.model_copy(
        update={"T_base_cam": ((2.0, 0, 0, 0), (0, 1.0, 0, 0), (0, 0, 1.0, 0), (0, 0, 0, 1.0))})})
    with pytest.raises(PickingError, match="rigid"):
        pick(make_frame(), Detections.from_boxes([STEM_BOX]), bad)


@pytest.mark.parametrize("frame, dets", [
    ("not a frame", Detections.empty()),
    (None, Detections.empty()),
])
def test_wrong_input_types_are_refused(frame, dets):
    with pytest.raises(PickingError, match="Frame"):
        pick(frame, dets, AppConfig())


def test_wrong_detections_type_is_refused():
    with pytest.raises(PickingError, match="Detections"):
        pick(make_frame(), [STEM_BOX], AppConfig())


def test_debug_figures_are_written(tmp_path):
    cfg = config(debug_dir=str(tmp_path))
    res = pick(make_frame(seq=42), Detections.from_boxes([STEM_BOX, (300.0, 10.0, 320.0, 40.0)]), cfg)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["000042_00_fig8.png", "000042_00_fig9.png"]
    fig8 = cv2.imread(str(tmp_path / "000042_00_fig8.png"))
    c0, r0, c1, r1 = res[0].debug["roi_xyxy"]
    f = 240 // (r1 - r0)
    # Three panels (segmentation, erosion, thinning) side by side with two 2-px gaps.
    assert fig8.shape[:2] == ((r1 - r0) * f, (3 * (c1 - c0) + 4) * f)
    assert res[0].debug["skeleton"].any()


def test_scene_stems_all_get_a_status(sim_scenes):
    n = ok = 0
    cfg = AppConfig()
    for sc in sim_scenes[:6]:
        stems = sc.labelled
        res = pick(sc.frame, Detections.from_boxes([s.box_xyxy_px for s in stems]), cfg)
        assert len(res) == len(stems)
        for r in res:
            n += 1
            assert isinstance(r.status, PickStatus) and (r.status is PickStatus.OK or r.reason)
            if r.status is PickStatus.OK:
                ok += 1
                assert 400 <= r.depth_mm <= 1000 and np.all(np.isfinite(r.xyz_base_mm))
    assert n >= 6 and ok >= n // 2


def test_a_given_choice_of_piece_replaces_the_path_s_own():
    """choose_fn (the ranker's training uses it) decides the piece; the rest of the path runs on it."""
    from edge.picking.stem import StemChoice

    f, cfg = make_frame(), config(surface_to_axis=False)
    T = check_rigid(cfg.geometry.T_base_cam)
    seen = {}

    def left_edge_only(seg, roi, depth_roi, box_roi, v_c, u_c):
        seen.update(shape=roi.shape, depth_shape=depth_roi.shape, box=box_roi, centre=(v_c, u_c))
        mask = np.zeros(seg.shape, bool)
        mask[:, box_roi[0]] = True                        # the box's left column, a vertical line
        return StemChoice(mask, seg.clustering.k, 0, 0.0, False)

    r = pick_one(f, STEM_BOX, 1.0, cfg, T, choose_fn=left_edge_only)
    c0 = math.floor(STEM_BOX[0]) - cfg.picking.roi_margin_px
    assert r.status is PickStatus.OK and r.uv_px[0] == c0 + seen["box"][0]
    assert seen["depth_shape"] == seen["shape"][:2]           # the ROI's own depth goes with it
    assert seen["centre"][0] + (math.floor(STEM_BOX[1]) - cfg.picking.roi_margin_px) == pytest.approx(60.0)
    none = pick_one(f, STEM_BOX, 1.0, cfg, T, choose_fn=lambda *_: None)
    assert none.status is PickStatus.NO_STEM_PIXELS


def test_d_is_kept_against_a_d1_pulled_forward_by_a_nearer_part_of_the_piece():
    f = make_frame()
    stem = f.depth_mm == 600
    far_from_point = np.zeros_like(stem)
    far_from_point[:48] = True                                # the stem's upper part, 12+ rows from the point
    f.depth_mm[stem & far_from_point] = 560                   # reads nearer (a leaf of its colour, say)
    kept = pick(f, Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False))[0]
    assert kept.status is PickStatus.OK and kept.depth_source == "D" and kept.depth_mm == 600.0
    assert kept.debug["D1_mm"] < 597.0                         # D is more than d_behind_mm behind D1
    paper = pick(f, Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False, d1_support_px=None))[0]
    assert paper.depth_source == "D1" and paper.depth_mm == pytest.approx(kept.debug["D1_mm"])

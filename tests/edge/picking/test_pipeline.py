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
from edge.picking.segmenter import (
    RankedPieces,
    Segmented,
    ShapeScoredPieces,
    StemMapSegmenter,
    segmenter_for,
)
from edge.picking.settings import PAPER_LITERAL, PickingConfig
from edge.picking.stem import StemChoice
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


def run(frame, dets, cfg: AppConfig):
    """pick() with the config's picking and geometry sections, as the service calls it."""
    return pick(frame, dets, cfg.picking, cfg.geometry)


def run_one(frame, box, cfg: AppConfig, **kw):
    return pick_one(frame, box, 0.5, cfg.picking, cfg.geometry, check_rigid(cfg.geometry.T_base_cam), **kw)


class GivenMask:
    """A segmenter that returns one fixed mask: the protocol is all the path needs of one."""

    thin_fn = None

    def __init__(self, make_mask, thin_fn=None):
        self.make_mask, self.seen = make_mask, []
        if thin_fn is not None:
            self.thin_fn = thin_fn

    def choose(self, roi, *, keep_images=False):
        self.seen.append(roi)
        mask = self.make_mask(roi)
        if mask is None:
            return Segmented(None, "given: no mask", {"segmenter": "given"})
        return Segmented(StemChoice(mask, 0, -1, 1.0, False), "", {"segmenter": "given"})


def test_a_clean_stem_is_picked_on_its_centre_line_with_its_depth():
    res = run(make_frame(), Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False))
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


def test_a_box_that_stops_short_of_the_stem_is_extended_to_its_end():
    """The box covers the stem's rows 30 to 65 of 29 to 91; the stem map looks 15 % further and moves the bottom down."""
    short = (60.0, 30.0, 75.0, 65.0)
    cut = run(make_frame(), Detections.from_boxes([short]), config(surface_to_axis=False))[0]   # off by default
    grown = run(make_frame(), Detections.from_boxes([short]), config(surface_to_axis=False, box_extend_frac=0.15))[0]
    assert cut.status is grown.status is PickStatus.OK
    assert cut.uv_px[1] == pytest.approx(47.5, abs=0.5) and "box_rows_px" not in cut.debug
    top, bottom = grown.debug["box_rows_px"]
    assert top == 30.0 and 65.0 + 2 < bottom <= 65.0 + 0.15 * 35 + 1   # the top stays; the bottom goes on
    assert grown.uv_px[1] >= cut.uv_px[1] + 1.5                     # nearer the stem's middle (row 60)
    assert grown.box_xyxy_px == short                               # the result names the detector's box
    # The other end likewise; on the stem's own box the map's blur grows both ends alike, the point stays.
    upper = run(make_frame(), Detections.from_boxes([(60.0, 50.0, 75.0, 91.0)]),
                config(surface_to_axis=False, box_extend_frac=0.15))[0]
    assert upper.debug["box_rows_px"][0] < 50.0 - 2 and upper.debug["box_rows_px"][1] == 91.0
    exact = run(make_frame(), Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False, box_extend_frac=0.15))[0]
    assert exact.uv_px[1] == pytest.approx(60.0, abs=1.5)


def test_surface_to_axis_adds_the_radius_and_the_hand_eye_transform_applies():
    T = np.eye(4)
    T[:3, 3] = (100.0, -50.0, 10.0)
    cfg = parse_config({"geometry": {"T_base_cam": T.tolist()}})
    r = run(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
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
    r = run(f, Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.OK and r.depth_source == "D1"
    assert r.depth_mm == pytest.approx(600.0, abs=1.0)


def test_no_depth_anywhere_gives_no_target():
    f = make_frame(stem_depth=0, bg_depth=0)
    r = run(f, Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.NO_VALID_DEPTH and "no valid depth" in r.reason
    assert r.xyz_cam_mm is None and r.xyz_base_mm is None and r.uv_px is not None


def test_depth_outside_the_window_gives_no_target():
    r = run(make_frame(stem_depth=1500, bg_depth=2000), Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.NO_VALID_DEPTH


@pytest.mark.parametrize("box, match", [
    ((70.0, 50.0, 72.0, 52.0), "min_roi_px"),               # 2x2 px box, margin 0
    ((300.0, 10.0, 320.0, 40.0), "min_roi_px"),             # outside the image
])
def test_too_small_or_outside_boxes(box, match):
    r = run(make_frame(), Detections.from_boxes([box]), config(roi_margin_px=0))[0]
    assert r.status is PickStatus.ROI_TOO_SMALL and match in r.reason


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_non_finite_box_is_bad_input_not_a_small_roi(bad):
    r = run_one(make_frame(), (bad, 0.0, 10.0, 10.0), config())
    assert r.status is PickStatus.BAD_INPUT and r.status.value == "bad_input" and "finite" in r.reason
    assert r.uv_px is None and r.xyz_base_mm is None


def test_a_single_colour_roi_has_no_stem_pixels():
    r = run(make_frame(uniform=True), Detections.from_boxes([STEM_BOX]), config())[0]
    assert r.status is PickStatus.NO_STEM_PIXELS and "single colour" in r.reason


def test_an_empty_skeleton_gives_no_target():
    """A segmenter's thinning is the path's: one that leaves nothing gives no target."""
    def column(roi):
        mask = np.zeros(roi.bgr.shape[:2], bool)
        mask[:, roi.box[0] + 2] = True
        return mask

    kept = run_one(make_frame(), STEM_BOX, config(), segmenter=GivenMask(column))
    assert kept.status is PickStatus.OK
    gone = run_one(make_frame(), STEM_BOX, config(), segmenter=GivenMask(column, lambda m: np.zeros_like(m, bool)))
    assert gone.status is PickStatus.NO_SKELETON and "thinning" in gone.reason and gone.xyz_base_mm is None


def test_outside_the_work_envelope():
    cfg = parse_config({"geometry": {"envelope_min_mm": [-10, -10, 0], "envelope_max_mm": [10, 10, 100]}})
    r = run(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
    assert r.status is PickStatus.OUTSIDE_ENVELOPE and "envelope" in r.reason
    assert r.xyz_base_mm is None and r.depth_mm is not None


def test_one_result_per_detection_in_order_and_none_for_none():
    f = make_frame()
    boxes = [STEM_BOX, (0.0, 0.0, 3.0, 3.0), STEM_BOX]
    res = run(f, Detections.from_boxes(boxes, score=[0.9, 0.5, 0.7]), config(roi_margin_px=0))
    assert [r.status for r in res] == [PickStatus.OK, PickStatus.ROI_TOO_SMALL, PickStatus.OK]
    assert [r.score for r in res] == pytest.approx([0.9, 0.5, 0.7])
    assert run(f, Detections.empty(), config()) == []


def test_same_frame_same_answer():
    f = make_frame()
    a = run(f, Detections.from_boxes([STEM_BOX]), config())[0]
    b = run(f, Detections.from_boxes([STEM_BOX]), config())[0]
    assert a.uv_px == b.uv_px and a.xyz_base_mm == b.xyz_base_mm


def test_paper_literal_settings_come_from_one_place_and_run_the_paper_s_path():
    paper = PickingConfig.paper_literal()
    assert {k: getattr(paper, k) for k in PAPER_LITERAL} == PAPER_LITERAL
    defaults = PickingConfig()
    assert all(getattr(defaults, k) != v for k, v in PAPER_LITERAL.items()), "each entry departs from a default"
    assert isinstance(segmenter_for(paper), ShapeScoredPieces)
    cfg = AppConfig(picking=paper)
    r = run(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
    assert r.status is PickStatus.OK and r.depth_mm == 600.0 and r.depth_source == "D"
    assert r.debug["segmenter"] == "kmeans" and "radius_mm" not in r.debug     # K-means, the point on the surface
    # Thinning the eroded mask: a stem 4 px wide survives the 3x3 erosion.
    assert r.debug["erosion_skipped"] is False
    hole = make_frame()
    hole.depth_mm[57:64, 62:73] = 0                                     # the point reads nothing
    r = run(hole, Detections.from_boxes([STEM_BOX]), cfg)[0]
    # D1 is the eroded mask's plain mean: the hole around the point adds no depth to it.
    assert r.status is PickStatus.OK and r.depth_source == "D1" and r.depth_mm == pytest.approx(600.0)


def test_non_rigid_hand_eye_is_refused():
    cfg = AppConfig()
    bad = cfg.model_copy(update={"geometry": cfg.geometry.model_copy(
        update={"T_base_cam": ((2.0, 0, 0, 0), (0, 1.0, 0, 0), (0, 0, 1.0, 0), (0, 0, 0, 1.0))})})
    with pytest.raises(PickingError, match="rigid"):
        run(make_frame(), Detections.from_boxes([STEM_BOX]), bad)


@pytest.mark.parametrize("frame, dets", [
    ("not a frame", Detections.empty()),
    (None, Detections.empty()),
])
def test_wrong_input_types_are_refused(frame, dets):
    with pytest.raises(PickingError, match="Frame"):
        run(frame, dets, AppConfig())


def test_wrong_detections_type_is_refused():
    with pytest.raises(PickingError, match="Detections"):
        run(make_frame(), [STEM_BOX], AppConfig())


def test_debug_figures_are_written(tmp_path):
    cfg = config(debug_dir=str(tmp_path))
    res = run(make_frame(seq=42), Detections.from_boxes([STEM_BOX, (300.0, 10.0, 320.0, 40.0)]), cfg)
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
        res = run(sc.frame, Detections.from_boxes([s.box_xyxy_px for s in stems]), cfg)
        assert len(res) == len(stems)
        for r in res:
            n += 1
            assert isinstance(r.status, PickStatus) and (r.status is PickStatus.OK or r.reason)
            if r.status is PickStatus.OK:
                ok += 1
                assert 400 <= r.depth_mm <= 1000 and np.all(np.isfinite(r.xyz_base_mm))
    assert n >= 6 and ok >= n // 2


def test_a_segmenter_s_mask_is_what_the_rest_of_the_path_runs_on():
    """Any class with the protocol's two members plugs in; the path picks on its mask."""
    f, cfg = make_frame(), config(surface_to_axis=False)

    def left_edge_only(roi):
        mask = np.zeros(roi.bgr.shape[:2], bool)
        mask[:, roi.box[0]] = True                        # the box's left column, a vertical line
        return mask

    given = GivenMask(left_edge_only)
    r = run_one(f, STEM_BOX, cfg, segmenter=given)
    (roi,) = given.seen
    c0 = math.floor(STEM_BOX[0]) - cfg.picking.roi_margin_px
    assert r.status is PickStatus.OK and r.uv_px[0] == c0 + roi.box[0] and r.debug["segmenter"] == "given"
    assert roi.depth_mm.shape == roi.bgr.shape[:2]              # the ROI's own depth goes with it
    assert roi.centre_row + roi.bounds[1] == pytest.approx(60.0)
    none = run_one(f, STEM_BOX, cfg, segmenter=GivenMask(lambda roi: None))
    assert none.status is PickStatus.NO_STEM_PIXELS and none.reason == "given: no mask"


@pytest.mark.parametrize("picking, expected", [
    ({}, StemMapSegmenter),                                               # the default
    ({"stem_map": None}, RankedPieces),                                   # K-means, the ranker
    ({"stem_map": None, "stem_ranker": None}, ShapeScoredPieces),         # K-means, the shape score
])
def test_the_segmenter_is_chosen_from_the_settings(picking, expected):
    cfg = config(**picking)
    seg = segmenter_for(cfg.picking)
    assert type(seg) is expected
    r = run(make_frame(), Detections.from_boxes([STEM_BOX]), cfg)[0]
    assert r.status is PickStatus.OK
    assert r.debug["segmenter"] == ("stem_map" if expected is StemMapSegmenter else "kmeans")


def test_d_is_kept_against_a_d1_pulled_forward_by_a_nearer_part_of_the_piece():
    f = make_frame()
    stem = f.depth_mm == 600
    far_from_point = np.zeros_like(stem)
    far_from_point[:48] = True                                # the stem's upper part, 12+ rows from the point
    f.depth_mm[stem & far_from_point] = 560                   # reads nearer (a leaf of its colour, say)
    kept = run(f, Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False))[0]
    assert kept.status is PickStatus.OK and kept.depth_source == "D" and kept.depth_mm == 600.0
    assert kept.debug["D1_mm"] < 597.0                         # D is more than d_behind_mm behind D1
    paper = run(f, Detections.from_boxes([STEM_BOX]), config(surface_to_axis=False, d1_support_px=None))[0]
    assert paper.depth_source == "D1" and paper.depth_mm == pytest.approx(kept.debug["D1_mm"])


def test_d_read_through_the_stem_from_the_surface_beside_it_is_not_kept():
    # The background 40 mm behind the stem, and read through the stem around the point.
    f = make_frame(bg_depth=640)
    stem = f.depth_mm == 600
    around_point = np.zeros_like(stem)
    around_point[50:71] = True
    f.depth_mm[stem & around_point] = 640
    dets = Detections.from_boxes([STEM_BOX])
    r = run(f, dets, config(surface_to_axis=False))[0]
    assert r.status is PickStatus.OK and r.depth_source == "D1" and r.depth_mm == pytest.approx(600.0, abs=1.0)
    support_alone = run(f, dets, config(surface_to_axis=False, d_beside_ring_px=None))[0]
    assert support_alone.depth_source == "D" and support_alone.depth_mm == 640.0


@pytest.mark.parametrize("ring", [[0, 3], [3, 2], [2, 17]])
def test_the_beside_ring_must_be_in_order(ring):
    with pytest.raises(ValueError, match="d_beside_ring_px"):
        PickingConfig(d_beside_ring_px=ring)


def test_a_stem_whose_depth_is_too_thin_gets_a_status_not_a_guess_when_asked():
    from dataclasses import replace

    from edge.config import parse_config
    from edge.picking import geometry
    from edge.sim.scene import render_scene
    from edge.types import PickStatus

    scene = render_scene(3)
    stem = scene.labelled[0]
    x1, y1, x2, y2 = map(int, stem.box_xyxy_px)
    depth = scene.frame.depth_mm.copy()
    depth[y1 + (y2 - y1) // 5:y2 + 1, x1:x2 + 1] = 0     # only the top fifth of the stem keeps depth
    frame = replace(scene.frame, depth_mm=depth)
    statuses = {}
    for trust in (None, 12):
        cfg = parse_config({"picking": {"d1_trust_px": trust}})
        r = pick_one(frame, stem.box_xyxy_px, 1.0, cfg.picking, cfg.geometry,
                     geometry.check_rigid(cfg.geometry.T_base_cam))
        statuses[trust] = (r.status, r.reason)
    assert statuses[None][0] is PickStatus.OK                     # the default takes D1 from the top
    assert statuses[12][0] is PickStatus.NO_VALID_DEPTH
    assert statuses[12][1].startswith("stem depth too thin to trust")

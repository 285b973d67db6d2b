"""The synthetic scene generator: determinism, ground-truth geometry, depth model."""

from __future__ import annotations

import numpy as np
import pytest

from edge.sim.camera_model import D455_COLOUR_1280x720, project_points
from edge.sim.depth_model import DepthModel, apply_depth_model
from edge.sim.scene import SceneOptions, render_scene

CLEAN = SceneOptions(depth_noise=False, depth_holes_thin=False, flying_pixels=False)


@pytest.fixture(scope="module")
def scenes():
    return [render_scene(seed) for seed in range(12)]


def test_same_seed_same_scene():
    a, b = render_scene(7), render_scene(7)
    assert np.array_equal(a.frame.bgr, b.frame.bgr)
    assert np.array_equal(a.frame.depth_mm, b.frame.depth_mm)
    assert [s.box_xyxy_px for s in a.stems] == [s.box_xyxy_px for s in b.stems]
    assert [s.pick_xyz_cam_mm for s in a.labelled] == [s.pick_xyz_cam_mm for s in b.labelled]


def test_other_seed_other_scene():
    a, b = render_scene(1), render_scene(2)
    assert not np.array_equal(a.frame.bgr, b.frame.bgr)


def test_frame_is_a_d455_colour_stream(scenes):
    f = scenes[0].frame
    assert f.bgr.shape == (720, 1280, 3) and f.bgr.dtype == np.uint8
    assert f.depth_mm.shape == (720, 1280) and f.depth_mm.dtype == np.uint16
    assert 600 < f.intrinsics.fx_px < 680 and 600 < f.intrinsics.fy_px < 680
    assert f.intrinsics.model == "brown_conrady" and any(f.intrinsics.coeffs)


def test_scenes_have_labelled_stems_in_the_depth_window(scenes):
    labelled = [s for sc in scenes for s in sc.labelled]
    assert len(labelled) >= len(scenes)            # about two per scene
    z = np.array([s.pick_xyz_cam_mm[2] for s in labelled])
    assert np.all((z > 380) & (z < 1020)), z
    r = np.array([s.radius_mm for s in labelled])
    assert np.all((r >= 1.0) & (r <= 2.5))         # 2 to 5 mm thick


def test_truth_point_projects_onto_its_pixel(scenes):
    for sc in scenes:
        for s in sc.labelled:
            uv = project_points(np.array([s.pick_xyz_cam_mm]), sc.frame.intrinsics)[0]
            assert np.allclose(uv, s.pick_uv_px, atol=0.25), (uv, s.pick_uv_px)


def test_truth_point_is_on_the_box_centre_line_and_the_mask(scenes):
    for sc in scenes:
        for s in sc.labelled:
            x1, y1, x2, y2 = s.box_xyxy_px
            u, v = s.pick_uv_px
            assert abs(v - (y1 + y2 - 1) / 2) < 1e-6
            assert x1 - 1 <= u <= x2
            r, c = int(round(v)), int(round(u))
            assert s.mask[r - 1:r + 2, c - 1:c + 2].any()
            rows, cols = np.nonzero(s.mask)
            assert (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1) == (x1, y1, x2, y2)


def test_unlabelled_stems_say_why(scenes):
    for sc in scenes:
        for s in sc.stems:
            assert s.labelled == (s.reason == "")


def test_clean_depth_at_the_picking_point_is_the_stem_surface():
    n = 0
    for seed in range(20):
        sc = render_scene(seed, CLEAN)
        for s in sc.labelled:
            u, v = (int(round(c)) for c in s.pick_uv_px)
            if not s.mask[v, u]:
                continue
            z_axis = s.pick_xyz_cam_mm[2]
            d = float(sc.frame.depth_mm[v, u])
            # The front surface lies between the axis and one radius nearer; half a
            # pixel along a stem tilted towards the camera moves it about 1 mm more.
            assert z_axis - s.radius_mm - 2.0 <= d <= z_axis + 1.0, (d, z_axis, s.radius_mm)
            n += 1
    assert n >= 15


def test_clean_depth_equals_the_rendered_geometry():
    sc = render_scene(3, CLEAN)
    valid = sc.frame.depth_mm > 0
    diff = np.abs(sc.frame.depth_mm[valid].astype(np.float64) - sc.depth_true_mm[valid])
    assert diff.max() <= 0.5 + 1e-6   # only rounding to whole millimetres


def test_noisy_depth_on_thick_surfaces_is_within_the_noise_model():
    sc = render_scene(3)
    model = DepthModel()
    import cv2

    truth = sc.depth_true_mm
    # Thick, smooth surfaces: far from any depth edge and not on thin structures.
    k = np.ones((7, 7), np.uint8)
    smooth = (cv2.dilate(truth, k) - cv2.erode(truth, k)) < 5.0
    ok = smooth & (truth > 400) & (truth < 3000) & (sc.frame.depth_mm > 0)
    err = sc.frame.depth_mm[ok].astype(np.float64) - truth[ok]
    sigma = model.sigma_mm(truth[ok])
    assert ok.sum() > 10000
    assert np.mean(np.abs(err) <= 4 * sigma + 1.0) > 0.995


def _plane(z_mm: float) -> np.ndarray:
    return np.full((200, 200), z_mm, np.float32)


def test_depth_noise_grows_with_z_squared():
    model = DepthModel(flying_pixels=False, thin_structures=False)
    rng = np.random.default_rng(0)
    s500 = (apply_depth_model(_plane(2000.0), np.zeros((200, 200), np.int32), [], model, rng) - 2000.0).std()
    s1000 = (apply_depth_model(_plane(4000.0), np.zeros((200, 200), np.int32), [], model, rng) - 4000.0).std()
    assert 3.3 < s1000 / s500 < 4.7
    assert s1000 == pytest.approx(model.sigma_mm(4000.0), rel=0.15)


@pytest.mark.parametrize("z_mm", [
    100.0,    # nearer than min-Z
    7000.0,   # beyond the range
    0.0,      # no surface at all (sky through the roof)
])
def test_depth_is_invalid_outside_the_sensor_range(z_mm):
    d = apply_depth_model(_plane(z_mm), np.zeros((200, 200), np.int32), [], DepthModel(),
                          np.random.default_rng(0))
    assert not d.any()


def test_flying_pixels_lie_between_the_surfaces():
    z = _plane(600.0)
    z[:, 100:] = 1200.0
    model = DepthModel(noise=False, thin_structures=False)
    d = apply_depth_model(z, np.zeros(z.shape, np.int32), [], model, np.random.default_rng(0))
    between = (d > 610) & (d < 1190)
    assert between.any()
    assert between[:, :98].sum() == 0 and between[:, 103:].sum() == 0   # only at the edge


def test_thin_stems_lose_their_depth_and_the_switch_turns_it_off():
    def bad_share(opts):
        bad = total = 0
        for seed in range(15):
            sc = render_scene(seed, opts)
            for s in sc.labelled:
                u, v = (int(round(c)) for c in s.pick_uv_px)
                if not s.mask[v, u]:
                    continue
                total += 1
                d = float(sc.frame.depth_mm[v, u])
                bad += d == 0 or abs(d - s.pick_xyz_cam_mm[2]) > 20
        return bad / max(total, 1)

    assert bad_share(SceneOptions()) > 0.2
    assert bad_share(SceneOptions(depth_holes_thin=False, flying_pixels=False)) < 0.05


def test_projection_matches_librealsense():
    rs = pytest.importorskip("pyrealsense2")
    intr = D455_COLOUR_1280x720
    ri = rs.intrinsics()
    ri.width, ri.height = intr.width_px, intr.height_px
    ri.fx, ri.fy, ri.ppx, ri.ppy = intr.fx_px, intr.fy_px, intr.cx_px, intr.cy_px
    ri.model = rs.distortion.brown_conrady
    ri.coeffs = list(intr.coeffs)
    pts = np.array([[0, 0, 500.0], [300, -150, 700.0], [-400, 220, 900.0], [120, 80, 450.0]])
    ours = project_points(pts, intr)
    theirs = np.array([rs.rs2_project_point_to_pixel(ri, list(p)) for p in pts])
    assert np.allclose(ours, theirs, atol=1e-3)

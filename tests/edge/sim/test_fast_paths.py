"""The generator's fast paths give exactly what their plain NumPy forms give.

Each reference below is the straightforward form a fast path replaced (boolean
indexing, np.nonzero, np.take, a full-frame draw, a division through np.where). The
default scenes' digests (tests/edge/camera/test_scene_sequences.py) pin the paths
they run; these also cover the ones only randomised scenes run.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edge.sim import d455, randomise
from edge.sim.camera_model import project_point, project_points
from edge.sim.conditions import condition
from edge.sim.depth_model import DepthModel, _flying
from edge.sim.render import _SHIFT, Canvas, _fixed, draw_sphere, tube_mask
from edge.sim.scene import render_scene


@pytest.fixture(scope="module")
def scenes():
    return [render_scene(seed, condition("randomised")) for seed in (3, 4, 5)]


def _stereo_occlusion_reference(z, true_mm, focal_px, baseline_mm):
    h, w = true_mm.shape
    with np.errstate(divide="ignore"):
        disp = np.where(true_mm > 0, np.float32(focal_px * baseline_mm) / true_mm, np.float32(0.0))
    hx = disp - np.arange(w, dtype=np.float32)[None, :]
    suffix = np.maximum.accumulate(hx[:, ::-1], axis=1)[:, ::-1]
    hidden = np.zeros((h, w), bool)
    hidden[:, :-1] = suffix[:, 1:] > hx[:, :-1] + np.float32(0.5)
    z[hidden] = 0.0


def test_stereo_occlusion_matches_the_numpy_division(scenes):
    for s in scenes:
        fast, ref = s.depth_true_mm.copy(), s.depth_true_mm.copy()
        d455.stereo_occlusion(fast, s.depth_true_mm, 640.0, 95.0)
        _stereo_occlusion_reference(ref, s.depth_true_mm, 640.0, 95.0)
        assert (fast != s.depth_true_mm).any()   # something was occluded
        np.testing.assert_array_equal(fast, ref)


def _flying_reference(z, model, rng):
    k = np.ones((3, 3), np.uint8)
    valid = z > 0
    zmax = cv2.dilate(z, k)
    zmin = cv2.erode(np.where(valid, z, np.float32(1e9)), k)
    edge = valid & (zmax - zmin > model.flying_edge_mm) & (zmin < 1e8)
    rows, cols = np.nonzero(edge)
    if rows.size == 0:
        return
    pick = rng.random(rows.size) < model.flying_fraction
    r, c = rows[pick], cols[pick]
    t = rng.random(r.size).astype(np.float32)
    z[r, c] = zmin[r, c] + t * (zmax[r, c] - zmin[r, c])


def test_flying_pixels_match_np_nonzero(scenes):
    for i, s in enumerate(scenes):
        fast, ref = s.depth_true_mm.copy(), s.depth_true_mm.copy()
        _flying(fast, DepthModel(), np.random.default_rng(i))
        _flying_reference(ref, DepthModel(), np.random.default_rng(i))
        assert (fast != s.depth_true_mm).sum() > 100
        np.testing.assert_array_equal(fast, ref)


@pytest.mark.parametrize("n_ids", [40, 256, 300])
def test_per_pixel_lookup_matches_np_take(n_ids):
    rng = np.random.default_rng(n_ids)
    ids = rng.integers(0, n_ids, (90, 160)).astype(np.int32)
    table = rng.random(n_ids).astype(np.float32)
    np.testing.assert_array_equal(randomise._per_pixel(ids, n_ids)(table), np.take(table, ids))


def _canvas_copy(cv: Canvas) -> Canvas:
    return Canvas(cv.bgr.copy(), cv.depth_mm.copy(), cv.ids.copy(), cv.intr)


@pytest.mark.parametrize("family", ["film", "dense", "dark"])
def test_recolour_background_matches_boolean_indexing(scenes, family):
    s = scenes[0]
    base = Canvas(s.frame.bgr.copy(), s.depth_true_mm.copy(), np.zeros(s.depth_true_mm.shape, np.int32),
                  condition("default").intrinsics)
    fast = _canvas_copy(base)
    randomise.recolour_background(fast, family, np.random.default_rng(1))
    ref = _canvas_copy(base)
    rng = np.random.default_rng(1)
    gaps = ref.depth_mm == 0
    h, w = gaps.shape
    if family == "film":
        level = rng.uniform(215, 250)
        ref.bgr[gaps] = np.uint8(level)
        rows = np.clip(level * np.linspace(0.75, 1.05, h), 0, 255).astype(np.uint8)
        wash = np.ascontiguousarray(np.broadcast_to(rows[:, None, None], ref.bgr.shape))
        cv2.addWeighted(ref.bgr, 0.6, wash, 0.4, 0.0, dst=ref.bgr)
    elif family == "dense":
        tone = randomise.smooth_upsample(rng.random((18, 32)).astype(np.float32), (w, h))
        leaf = np.array([30, 75, 40], np.float32) * rng.uniform(0.6, 1.1)
        ref.bgr[gaps] = np.clip((0.5 + tone[gaps])[:, None] * leaf, 0, 255).astype(np.uint8)
    else:
        cv2.convertScaleAbs(ref.bgr, dst=ref.bgr, alpha=float(rng.uniform(0.08, 0.25)))
    assert gaps.any() and (fast.bgr != base.bgr).any()
    np.testing.assert_array_equal(fast.bgr, ref.bgr)


def _sphere_reference(cv, centre_mm, radius_mm, bgr, obj_id, light_dir):
    c = np.asarray(centre_mm, dtype=np.float64)
    u, v = project_point(float(c[0]), float(c[1]), float(c[2]), cv.intr)
    rpx = radius_mm * cv.intr.fx_px / c[2]
    h, w = cv.depth_mm.shape
    cx0, cx1 = max(int(np.floor(u - rpx)), 0), min(int(np.ceil(u + rpx)) + 1, w)
    cy0, cy1 = max(int(np.floor(v - rpx)), 0), min(int(np.ceil(v + rpx)) + 1, h)
    if cx0 >= cx1 or cy0 >= cy1:
        return
    nx = (np.arange(cx0, cx1, dtype=np.float32)[None, :] - np.float64(u)) / rpx
    ny = (np.arange(cy0, cy1, dtype=np.float32)[:, None] - np.float64(v)) / rpx
    d2 = nx * nx + ny * ny
    inside = d2 <= 1.0
    nz = np.sqrt(np.maximum(1.0 - d2, 0.0))
    lam = np.minimum(np.maximum(-(nx * light_dir[0] + ny * light_dir[1]) + nz * light_dir[2], 0.0), 1.0)
    spec = lam ** 24 * 110.0
    shade = 0.35 + 0.65 * lam
    col = np.minimum(np.maximum(np.asarray(bgr, np.float32)[None, None, :] * shade[..., None] + spec[..., None], 0), 255)
    sl = (slice(cy0, cy1), slice(cx0, cx1))
    cv.bgr[sl][inside] = col[inside].astype(np.uint8)
    cv.depth_mm[sl][inside] = (c[2] - radius_mm * nz[inside]).astype(np.float32)
    cv.ids[sl][inside] = obj_id


def test_spheres_match_boolean_indexing_and_pow(scenes):
    """Spheres inside, across the border of and beyond the image, over a real scene."""
    s = scenes[1]
    intr = condition("default").intrinsics
    base = Canvas(s.frame.bgr.copy(), s.depth_true_mm.copy(), np.zeros(s.depth_true_mm.shape, np.int32), intr)
    fast, ref = _canvas_copy(base), _canvas_copy(base)
    rng = np.random.default_rng(0)
    light = np.array([0.3, -0.6, 0.6])
    light /= np.linalg.norm(light)
    for k in range(60):
        centre = np.array([rng.uniform(-700, 700), rng.uniform(-450, 450), rng.uniform(400, 1200)])
        args = (centre, float(rng.uniform(3, 45)), tuple(rng.uniform(0, 255, 3)), k + 1, light)
        draw_sphere(fast, *args)
        _sphere_reference(ref, *args)
    assert (fast.ids > 0).sum() > 1000
    for a, b in ((fast.bgr, ref.bgr), (fast.depth_mm, ref.depth_mm), (fast.ids, ref.ids)):
        np.testing.assert_array_equal(a, b)


def test_tube_mask_in_a_window_is_the_full_frames_crop():
    intr = condition("default").intrinsics
    # A stem across the left border and one well inside, each with the window _draw_items gives it.
    for axis in (np.array([[-420.0, -40.0, 700.0], [-380.0, 10.0, 690.0], [-340.0, 60.0, 705.0]]),
                 np.array([[20.0, -60.0, 520.0], [35.0, -10.0, 515.0], [30.0, 45.0, 530.0]])):
        radius = 2.0
        uv = project_points(axis, intr)
        pad = 4 + int(2 * radius * intr.fx_px / axis[:, 2].min())
        c0 = int(np.clip(np.floor(uv[:, 0].min()) - pad, 0, intr.width_px))
        c1 = int(np.clip(np.ceil(uv[:, 0].max()) + pad, 0, intr.width_px))
        r0 = int(np.clip(np.floor(uv[:, 1].min()) - pad, 0, intr.height_px))
        r1 = int(np.clip(np.ceil(uv[:, 1].max()) + pad, 0, intr.height_px))
        full = tube_mask(intr, axis, radius)
        win = tube_mask(intr, axis, radius, (r0, r1, c0, c1))
        assert win.any() and full.sum() == win.sum()
        np.testing.assert_array_equal(win, full[r0:r1, c0:c1])


def test_fixed_point_lines_shift_by_whole_pixels():
    """What tube_mask's window relies on: a line moved by whole pixels covers the moved pixels."""
    a = np.zeros((60, 80), np.uint8)
    b = np.zeros((60, 80), np.uint8)
    p, q = _fixed(np.array([[10.3, 12.7], [50.6, 40.2]]))
    cv2.line(a, tuple(int(v) for v in p), tuple(int(v) for v in q), 1, 3, cv2.LINE_8, _SHIFT)
    off = np.array([7 << _SHIFT, 5 << _SHIFT])
    cv2.line(b, tuple(int(v) for v in p + off), tuple(int(v) for v in q + off), 1, 3, cv2.LINE_8, _SHIFT)
    np.testing.assert_array_equal(a[:-5, :-7], b[5:, 7:])

"""Depth matched from a synthetic infrared pair (edge.sim.stereo) and the stereo_depth condition."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edge.sim import stereo
from edge.sim.conditions import CONDITIONS, HELD_OUT
from edge.sim.scene import SceneOptions, render_scene


def _textured(h: int, w: int, seed: int = 0) -> np.ndarray:
    """Smooth random texture, so that every column differs from its neighbours."""
    rng = np.random.default_rng(seed)
    return cv2.GaussianBlur(rng.uniform(0, 255, (h, w)).astype(np.float32), (0, 0), 1.0) * 2.0


def test_right_view_of_a_plane_moves_it_left_by_its_disparity_to_a_fraction_of_a_pixel():
    left = np.tile(np.arange(40, dtype=np.float32) * 3.0, (2, 1))
    right = stereo.right_view(left, np.full((2, 40), 4.25, np.float32))
    # right(x) = left(x + 4.25), linear between pixels, up to the last one the left image has.
    assert np.allclose(right[:, :35], (np.arange(35) + 4.25) * 3.0)
    assert np.allclose(right[:, 36:], 39 * 3.0)


def test_right_view_moves_a_near_object_further_and_fills_what_only_the_right_imager_sees():
    w = 60
    left = np.full((1, w), 10.0, np.float32)
    disparity = np.full((1, w), 2.0, np.float32)
    left[0, 30:40] = 200.0          # a near object, columns 30..39
    disparity[0, 30:40] = 12.0
    right = stereo.right_view(left, disparity)[0]
    # The object lands 12 px left (18..27); just right of it the right imager sees
    # background the left one cannot, and takes the background's value.
    assert np.all(right[18:28] == 200.0)
    assert np.all(right[28:38] == 10.0) and np.all(right[:17] == 10.0)


def test_the_matcher_recovers_two_planes_and_loses_only_what_the_right_imager_cannot_see():
    h, w = 64, 200
    left = _textured(h, w)
    disparity = np.full((h, w), 20.0, np.float32)
    disparity[:, 120:] = 35.5
    right = stereo.right_view(left, disparity)
    rng = np.random.default_rng(1)
    found = stereo.match(left.clip(0, 255).astype(np.uint8), right.clip(0, 255).astype(np.uint8),
                         stereo.StereoRig(), rng)
    core = found[8:-8]
    assert np.median(np.abs(core[:, 40:110] - 20.0)) < 0.25
    assert np.median(np.abs(core[:, 130:-8] - 35.5)) < 0.35   # half-pixel shifts lock worst
    # The left border band is as wide as the disparity there (20 px), not the matcher's
    # whole search range (112): most of columns 30..100 are matched.
    assert (core[:, 30:100] > 0).mean() > 0.9
    assert (core[:, :15] > 0).mean() < 0.2


@pytest.fixture(scope="module")
def scenes():
    return [(render_scene(seed), render_scene(seed, CONDITIONS["stereo_depth"])) for seed in (3, 11)]


def test_stereo_depth_keeps_the_scene_and_its_truth_and_replaces_only_the_depth(scenes):
    for base, matched in scenes:
        assert np.array_equal(base.frame.bgr, matched.frame.bgr)
        assert np.array_equal(base.depth_true_mm, matched.depth_true_mm)
        assert np.array_equal([s.pick_xyz_cam_mm for s in base.stems], [s.pick_xyz_cam_mm for s in matched.stems],
                              equal_nan=True)
        assert not np.array_equal(base.frame.depth_mm, matched.frame.depth_mm)


def test_matched_depth_is_right_where_it_is_valid_and_in_the_sensors_range(scenes):
    for _, matched in scenes:
        z = matched.frame.depth_mm.astype(np.float32)
        true = matched.depth_true_mm
        valid = (z > 0) & (true > 0)
        assert valid.mean() > 0.5
        assert z[z > 0].min() >= 380 and z.max() <= 6000
        rel = np.abs(z[valid] - true[valid]) / true[valid]
        assert np.median(rel) < 0.02


def test_matched_depth_is_deterministic_and_a_sequence_gets_fresh_noise():
    opts = CONDITIONS["stereo_depth"]
    a, b = render_scene(7, opts), render_scene(7, opts)
    assert np.array_equal(a.frame.depth_mm, b.frame.depth_mm)
    c = render_scene(7, opts, noise_seed=1)
    assert not np.array_equal(a.frame.depth_mm, c.frame.depth_mm)


def test_a_sequence_keeps_the_scenes_projector_pattern_and_draws_each_frames_image_noise(monkeypatch):
    dots, noise = [], []
    real_dots, real_noisy = stereo._dots, stereo._noisy
    monkeypatch.setattr(stereo, "_dots", lambda z, rng, rig: dots.append(real_dots(z, rng, rig)) or dots[-1])
    monkeypatch.setattr(stereo, "_noisy", lambda img, sigma, rng: noise.append(real_noisy(img, sigma, rng)) or noise[-1])
    opts = CONDITIONS["stereo_depth"]
    render_scene(7, opts, noise_seed=1)
    render_scene(7, opts, noise_seed=2)
    assert len(dots) == 2 and np.array_equal(dots[0], dots[1]) and dots[0].max() > 0
    assert len(noise) == 4 and not np.array_equal(noise[0], noise[2]) and not np.array_equal(noise[1], noise[3])


def test_stereo_depth_is_held_out_and_not_part_of_the_randomised_profile():
    assert "stereo_depth" in HELD_OUT
    assert not SceneOptions.randomised().depth_stereo_matching

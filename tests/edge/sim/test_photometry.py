"""The lighting's two ways: the default scenes' exact float steps and the randomised scenes' fast ones."""

from __future__ import annotations

import cv2
import numpy as np

from edge.sim.photometry import Lighting, apply_lighting, smooth_upsample


def test_smooth_upsample_is_the_one_step_bicubic_to_within_a_hundredth():
    small = np.random.default_rng(0).random((9, 16)).astype(np.float32)
    big = smooth_upsample(small, (1280, 720))
    one_step = cv2.resize(small, (1280, 720), interpolation=cv2.INTER_CUBIC)
    assert big.shape == (720, 1280) and big.dtype == np.float32
    assert np.abs(big - one_step).max() < 0.01


def test_fast_lighting_agrees_with_the_exact_one_and_draws_the_same_numbers():
    bgr = np.full((180, 320, 3), 120, np.uint8)
    depth = np.full((180, 320), 800.0, np.float32)
    light = Lighting(True, False, 1.1, (0.9, 1.0, 1.2), 0.0, 0.0, 100)
    rng_a, rng_b = np.random.default_rng(5), np.random.default_rng(5)
    exact = apply_lighting(bgr, depth, light, rng_a).astype(int)
    fast = apply_lighting(bgr, depth, light, rng_b, fast=True).astype(int)
    assert np.abs(exact - fast).mean() < 2.0 and np.percentile(np.abs(exact - fast), 99) <= 6
    assert rng_a.random() == rng_b.random()

"""The randomised camera effects: what each does to an image, and that each is cheap in uint8."""

from __future__ import annotations

import cv2
import numpy as np

from edge.sim import optics


def _image(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return cv2.GaussianBlur(rng.integers(30, 220, (120, 160, 3), dtype=np.uint8), (0, 0), 2.0)


def test_filtering_through_float_agrees_with_opencvs_uint8_filter_to_one_grey_level():
    img = _image()
    for r in (2, 3):
        k = np.zeros((2 * r + 1, 2 * r + 1), np.float32)
        cv2.circle(k, (r, r), r, 1.0, -1)
        k /= k.sum()
        ours = optics._filter_u8(img, k).astype(int)
        assert np.abs(ours - cv2.filter2D(img, -1, k).astype(int)).max() <= 1


def test_chroma_noise_moves_the_colour_and_leaves_the_luma():
    img = _image()
    out = optics._chroma_noise(img, 6.0, np.random.default_rng(1))
    y0, y1 = (cv2.cvtColor(a, cv2.COLOR_BGR2YCrCb).astype(float) for a in (img, out))
    assert np.abs(y1[..., 0] - y0[..., 0]).mean() < 0.6          # rounding only
    assert np.abs(y1[..., 1:] - y0[..., 1:]).mean() > 2.0        # the colour wandered


def test_hard_shadows_hold_two_gains_with_soft_edges():
    img = np.full((120, 160, 3), 100, np.uint8)
    out = optics._hard_shadows(img, np.random.default_rng(2))
    levels = np.unique(out)
    assert {45, 125} <= set(levels.tolist())                     # 0.45 in shade, 1.25 in sun
    assert len(levels) > 2                                       # and the edges in between


def test_glare_brightens_most_around_the_bright_sky():
    img = np.full((160, 160, 3), 60, np.uint8)
    img[:40] = 250                                               # the glass roof
    depth = np.zeros((160, 160), np.float32)
    out = optics._glare(img, depth, 20.0).astype(int)
    assert (out[60:80] - 60).mean() > (out[140:] - 60).mean() >= 19   # veil everywhere, bloom near the sky

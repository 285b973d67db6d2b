"""Depth by stereo matching: what a matcher makes of the scene, instead of a model of its errors.

A D455 computes depth by matching its two infrared images, 95 mm apart, at the depth
stream's resolution (848x480), and the aligned stream brings the result to the
colour image. :func:`matched_depth` does the same with the scene's own pixels:

1. **The left image** is the colour frame's luminance at 848x480, with the
   projector's dot pattern added: brighter the nearer the surface (with z squared),
   and faint to none in sunlight, drawn per scene and kept over a sequence's frames.
2. **The right image** (:func:`right_view`) is the left one seen from 95 mm to the
   right, made from the true depth: each pixel the right imager also sees moves left
   by its disparity, to a fraction of a pixel, and what only the right imager sees
   (just right of a near object) takes the farther side's value beside it, as a
   background surface's colour would.
3. Both get sensor noise of their own, and OpenCV's semi-global matcher
   (:func:`match`) compares them, with a left-right check, a uniqueness test and
   speckle removal.
4. Depth is ``f B / disparity``, brought to the colour image's size by nearest
   neighbour, as the aligned stream is.

So the D455's failures come from matching itself, not from a rule per effect: a stem
one or two depth pixels wide takes the background's disparity or none, flat
surfaces without the projector's texture fail the uniqueness test or take their
neighbours' disparity, near objects
fatten into the background by part of the matching window, and the background just
left of them, which the right imager cannot see, is invalid or wrong. The colour
camera is taken to sit at the left imager (on a real D455 it sits beside it, and
the aligned stream reprojects).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edge.sim.d455 import disparity_px, hidden_from_right


@dataclass(frozen=True)
class StereoRig:
    """The infrared pair and its matcher: a D455's geometry, OpenCV's semi-global matching."""

    width_px: int = 848
    height_px: int = 480
    baseline_mm: float = 95.0
    max_disparity_px: int = 112        # a multiple of 16: depth from about 360 mm on at 848 px
    block_px: int = 5                  # the matching window's side
    uniqueness_pct: int = 10           # the best match must beat the second by this much
    noise_sigma: tuple[float, float] = (1.0, 4.0)   # sensor noise per image, grey levels, drawn per scene
    dot_fraction: float = 0.1          # share of pixels the projector's dots light
    dot_gain: tuple[float, float] = (0.0, 80.0)     # a dot's brightness at 500 mm, drawn per scene (0: sunlit)


def matched_depth(bgr: np.ndarray, true_mm: np.ndarray, focal_px: float, rng: np.random.Generator,
                  rig: StereoRig = StereoRig(), noise_rng: np.random.Generator | None = None) -> np.ndarray:
    """Depth in mm (float32, colour resolution, 0 = invalid) matched from an infrared pair of the scene.

    Parameters
    ----------
    bgr : (H, W, 3) uint8
        The colour frame; its luminance stands in for the infrared image.
    true_mm : (H, W) float32
        True depth aligned to the colour image, 0 where there is no surface.
    focal_px : float
        The colour camera's focal length at its own resolution.
    rng : numpy.random.Generator
        Draws the projector's strength and pattern and the sensors' noise level,
        which stay the same over a sequence (the projector moves with the camera).
    noise_rng : numpy.random.Generator, optional
        Draws both images' noise and the matcher's padding: a frame's own, fresh in
        each frame of a sequence. None: ``rng`` draws them too (one frame alone).
    """
    h, w = true_mm.shape
    size = (rig.width_px, rig.height_px)
    scale = rig.width_px / w
    grey = cv2.resize(cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY), size, interpolation=cv2.INTER_AREA).astype(np.float32)
    z = cv2.resize(true_mm, size, interpolation=cv2.INTER_NEAREST)
    f = focal_px * scale
    disparity = disparity_px(z, f, rig.baseline_mm)
    left = grey + _dots(z, rng, rig)
    right = right_view(left, disparity)
    sigma = rng.uniform(*rig.noise_sigma)
    frame_rng = rng if noise_rng is None else noise_rng
    left_u8 = _noisy(left, sigma, frame_rng)
    right_u8 = _noisy(right, sigma, frame_rng)
    found = match(left_u8, right_u8, rig, frame_rng)
    depth = np.zeros_like(found)
    ok = found > 0
    depth[ok] = np.float32(f * rig.baseline_mm) / found[ok]
    return cv2.resize(depth, (w, h), interpolation=cv2.INTER_NEAREST)


def right_view(left: np.ndarray, disparity: np.ndarray) -> np.ndarray:
    """The image ``left`` seen by the right imager, from each pixel's disparity; float32 (H, W).

    Every pixel the right imager sees (:func:`~edge.sim.d455.hidden_from_right`)
    lands ``disparity`` pixels to the left; a right pixel between two of them takes
    the linear blend of their values where they are neighbours (less than 1.5 px
    apart), and where a gap opens between them (what only the right imager sees,
    beside a near object) the farther one's value, but for the half pixel beside
    each. Past the last sample of a row the nearest one's value is kept.

    Examples
    --------
    A flat surface at disparity 2 moves two pixels left:

    >>> row = np.arange(8, dtype=np.float32)[None, :] * 10
    >>> right_view(row, np.full((1, 8), 2.0, np.float32)).tolist()
    [[20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 70.0, 70.0]]
    """
    h, w = left.shape
    rows, cols = np.nonzero(~hidden_from_right(disparity))
    near = disparity[rows, cols]
    # Rows laid end to end ``span`` apart, so that one sorted array serves every row
    # (a seen pixel lands within -max(disparity) .. w - 1 of its row's start); the
    # running maximum evens out the half pixel by which a seen pixel may step back.
    lead = int(np.ceil(float(near.max()))) + 1 if near.size else 1
    span = w + lead + 1
    key = np.maximum.accumulate(cols - near.astype(np.float64) + (rows * span + lead))
    value = left[rows, cols]
    target = (np.arange(w)[None, :] + (np.arange(h)[:, None] * span + lead)).ravel()
    target_row = np.repeat(np.arange(h), w)
    # The sample at or left of each target: how many keys are at most the target, less
    # one; for a whole-number target that is how many keys' ceilings are (a cumulative count).
    at_most = np.cumsum(np.bincount(np.ceil(key).astype(np.int64), minlength=h * span))
    before = at_most[target] - 1
    last = key.size - 1
    i, j = np.clip(before, 0, last), np.clip(before + 1, 0, last)
    i_in = (before >= 0) & (rows[i] == target_row)
    j_in = (before < last) & (rows[j] == target_row)
    gap = key[j] - key[i]
    t = np.clip((target - key[i]) / np.where(gap > 0, gap, 1.0), 0.0, 1.0).astype(np.float32)
    vi, vj = value[i], value[j]
    # Across a gap a pixel within half a pixel of a sample is that sample's; the rest is the farther side's.
    across = np.where(target - key[i] < 0.5, vi,
                      np.where(key[j] - target < 0.5, vj, np.where(near[i] <= near[j], vi, vj)))
    between = np.where(gap < 1.5, vi + t * (vj - vi), across)
    out = np.where(i_in & j_in, between, np.where(j_in, vj, vi))
    return out.reshape(h, w).astype(np.float32)


def match(left: np.ndarray, right: np.ndarray, rig: StereoRig = StereoRig(),
          rng: np.random.Generator | None = None) -> np.ndarray:
    """Disparity of every left pixel in px (float32), 0 where the matcher found none.

    OpenCV's semi-global block matching (three-direction variant, the fastest), with
    the smoothness penalties OpenCV's documentation suggests, a one-pixel left-right
    consistency check, the uniqueness test and speckle removal. OpenCV leaves the
    first ``max_disparity_px`` columns unmatched, where not every disparity can be
    tried; a D455 loses only what the right imager cannot see, a band as wide as the
    disparity there. So both images are widened on the left by noise of their own
    (from ``rng``, a fixed generator when None), which matches nothing, and the
    widening cut off again.
    """
    b = rig.block_px
    pad = rig.max_disparity_px
    noise = rng if rng is not None else np.random.default_rng(0)
    h, w = left.shape
    wide_l = np.hstack([noise.integers(0, 256, (h, pad), dtype=np.uint8), left])
    wide_r = np.hstack([noise.integers(0, 256, (h, pad), dtype=np.uint8), right])
    sgbm = cv2.StereoSGBM_create(minDisparity=0, numDisparities=rig.max_disparity_px, blockSize=b,
                                 P1=8 * b * b, P2=32 * b * b, disp12MaxDiff=1, preFilterCap=31,
                                 uniquenessRatio=rig.uniqueness_pct, speckleWindowSize=100, speckleRange=2,
                                 mode=cv2.STEREO_SGBM_MODE_SGBM_3WAY)
    raw = sgbm.compute(wide_l, wide_r)[:, pad:]
    found = raw.astype(np.float32) / np.float32(16.0)
    found[raw <= 0] = 0.0
    return found


def _dots(z: np.ndarray, rng: np.random.Generator, rig: StereoRig) -> np.ndarray:
    """The projector's dots on the left image: brighter with 1/z squared, a per-scene gain (0 in full sun)."""
    gain = rng.uniform(*rig.dot_gain)
    lit = (rng.random(z.shape) < rig.dot_fraction).astype(np.float32)
    falloff = np.zeros_like(z)
    ok = z > 0
    falloff[ok] = np.minimum((np.float32(500.0) / z[ok]) ** 2, np.float32(2.0))
    return cv2.GaussianBlur(lit, (3, 3), 0.7) * falloff * np.float32(gain)


def _noisy(img: np.ndarray, sigma: float, rng: np.random.Generator) -> np.ndarray:
    noisy = img + rng.standard_normal(img.shape, dtype=np.float32) * np.float32(sigma)
    return np.clip(noisy, 0, 255).astype(np.uint8)

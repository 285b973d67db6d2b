"""More of what a D455 does to depth: the artefacts beyond the base model, each switchable.

:func:`edge.sim.depth_model.apply_depth_model` calls these when its
:class:`~edge.sim.depth_model.DepthModel` switches them on (all are off in the
default scenes, whose bytes are pinned):

* **Spatially correlated noise**: stereo matching works on windows, so its error is
  smooth over a few pixels, not white; its RMS still grows with z squared.
* **Stereo occlusion**: the right imager, 95 mm to the right, cannot see the
  background just left of a near object, so the depth there is invalid: a band as
  wide as the disparity step.
* **Edge fattening**: the matching window straddles a depth edge and the nearer
  surface wins, so near objects grow by a few pixels into the background.
* **Thin structures lost in patches** (see :func:`patch_field`): a thin stem loses
  its depth along stretches of its length, holes in some and the background read
  through in others, not pixel by pixel.
* **Colour-depth misregistration** (:func:`misregister`): the depth-to-colour
  extrinsics a camera ships with drift with heat and knocks, and the aligned depth
  then sits a pixel or two off the colour image, most visibly on a stem a few
  pixels wide.
"""

from __future__ import annotations

import cv2
import numpy as np

#: Side, in pixels, of the correlation of the matching error (the D455's 7x7 census
#: window, smoothed further by its spatial filter).
CORRELATION_PX = 8


def correlated_noise(z: np.ndarray, sigma_scale: float, rng: np.random.Generator) -> None:
    """Add noise with RMS ``sigma_scale * z**2``, smooth over :data:`CORRELATION_PX`, in place.

    Parameters
    ----------
    z : (H, W) float32
        Depth in mm, 0 = invalid; invalid pixels stay 0.
    sigma_scale : float
        RMS error per mm squared of depth (``s / (f * B)`` of the base model).
    rng : numpy.random.Generator
    """
    h, w = z.shape
    gh, gw = max(h // CORRELATION_PX, 2), max(w // CORRELATION_PX, 2)
    # Bilinear upsampling of unit normals lowers their RMS to about 0.6; undo it.
    field = cv2.resize(rng.standard_normal((gh, gw)).astype(np.float32), (w, h),
                       interpolation=cv2.INTER_LINEAR) * np.float32(1.6 * sigma_scale)
    # Invalid pixels (0) stay 0: their error term is field * 0 * 0.
    field *= z
    field *= z
    z += field


def stereo_occlusion(z: np.ndarray, true_mm: np.ndarray, focal_px: float, baseline_mm: float) -> None:
    """Invalidate what the right imager cannot see: bands left of near objects, in place.

    Examples
    --------
    A near stem (500 mm) from column 90 on, before a background at 1500 mm: the
    disparity step is 640 * 95 * (1/500 - 1/1500) = 81 px, and so is the band.

    >>> t = np.full((1, 100), 1500.0, np.float32); t[0, 90:] = 500.0
    >>> z = t.copy(); stereo_occlusion(z, t, 640.0, 95.0)
    >>> hidden = np.nonzero(z[0] == 0)[0]
    >>> int(hidden.min()), int(hidden.max())
    (10, 89)
    """
    z[hidden_from_right(disparity_px(true_mm, focal_px, baseline_mm))] = 0.0


def disparity_px(true_mm: np.ndarray, focal_px: float, baseline_mm: float) -> np.ndarray:
    """The disparity ``f B / z`` of every pixel, float32; 0 where there is no surface (``z`` 0)."""
    # OpenCV divides as NumPy does (the same float32 quotients), several times faster;
    # where there is no surface (0) it gives inf, and the disparity there is 0.
    d = cv2.divide(float(np.float32(focal_px * baseline_mm)), true_mm)
    np.copyto(d, np.float32(0.0), where=~(true_mm > 0))
    return d


def hidden_from_right(disparity: np.ndarray) -> np.ndarray:
    """Which pixels the right imager cannot see, bool (H, W), from each pixel's disparity.

    A pixel at column x with disparity d(x) is hidden from the right imager when some
    pixel x' > x has d(x') - d(x) > x' - x. With h(x) = d(x) - x that is max over
    x' > x of h(x') > h(x): one running maximum from the right per row.
    """
    h, w = disparity.shape
    hx = disparity - np.arange(w, dtype=np.float32)[None, :]
    suffix = np.maximum.accumulate(hx[:, ::-1], axis=1)[:, ::-1]
    hidden = np.zeros((h, w), bool)
    hidden[:, :-1] = suffix[:, 1:] > hx[:, :-1] + np.float32(0.5)
    return hidden


def edge_fattening(z: np.ndarray, rng: np.random.Generator, *, width_px: int = 2, edge_mm: float = 60.0) -> None:
    """Let nearer surfaces grow into the farther ones by up to ``width_px``, in place.

    Where the nearest depth within ``width_px`` is more than ``edge_mm`` nearer than
    the pixel's own, the pixel takes it, in most places (a low-frequency mask decides
    where, as texture would).
    """
    k = 2 * width_px + 1
    big = np.where(z > 0, z, np.float32(1e9))
    near = cv2.erode(big, np.ones((k, k), np.uint8))
    h, w = z.shape
    where = cv2.resize(rng.random((max(h // 16, 2), max(w // 16, 2))).astype(np.float32), (w, h),
                       interpolation=cv2.INTER_LINEAR) < 0.7
    take = (z > 0) & (near < 1e8) & (z - near > edge_mm) & where
    np.copyto(z, near, where=take)


def patch_field(rng: np.random.Generator, shape: tuple[int, int], scale_px: float = 12.0) -> np.ndarray:
    """A smooth random field in [0, 1) of ``shape``, with blobs about ``scale_px`` across.

    Thresholding it gives the stretches of a thin structure whose depth is lost.
    """
    h, w = shape
    gh, gw = max(int(np.ceil(h / scale_px)) + 1, 2), max(int(np.ceil(w / scale_px)) + 1, 2)
    small = rng.random((gh, gw)).astype(np.float32)
    return cv2.resize(small, (int(gw * scale_px), int(gh * scale_px)), interpolation=cv2.INTER_CUBIC)[:h, :w]


def misregister(z: np.ndarray, rng: np.random.Generator, max_px: int) -> tuple[int, int]:
    """Shift the depth image against the colour by whole pixels, in place; returns ``(dx, dy)``.

    Each offset is drawn evenly from ``-max_px .. max_px`` (so now and then none),
    positive right and down; what the shift uncovers at the border has no depth (0),
    as an aligned stream has none there.

    Examples
    --------
    >>> z = np.arange(1, 10, dtype=np.float32).reshape(3, 3)
    >>> class One:
    ...     def integers(self, lo, hi, size): return np.array([1, 0])
    >>> misregister(z, One(), 1), z.tolist()
    ((1, 0), [[0.0, 1.0, 2.0], [0.0, 4.0, 5.0], [0.0, 7.0, 8.0]])
    """
    dx, dy = (int(v) for v in rng.integers(-max_px, max_px + 1, size=2))
    if dx or dy:
        h, w = z.shape
        moved = np.zeros_like(z)
        moved[max(dy, 0):h + min(dy, 0), max(dx, 0):w + min(dx, 0)] = \
            z[max(-dy, 0):h + min(-dy, 0), max(-dx, 0):w + min(-dx, 0)]
        z[...] = moved
    return dx, dy

"""A small painter's-algorithm rasteriser for synthetic plant scenes.

Every primitive writes colour, true depth (float32 mm, 0 = no surface) and an
object id into one :class:`Canvas`. Primitives are drawn far to near, so nearer
ones overwrite what they occlude; that is exact for the scenes here, where objects
do not interpenetrate except where a stem meets its vine. OpenCV's rasteriser is
used with 4 bits of sub-pixel precision because thin stems are 1 to 8 px wide and
integer rounding would quantise their width.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from edge.sim.camera_model import project_point, project_points
from edge.types import Intrinsics

_SHIFT = 4
_ONE = 1 << _SHIFT
# Cylinder depth is drawn as three concentric rings: ring i covers |d| <= r * _RING_FRAC[i]
# and takes the surface depth at the middle of its band, sqrt(1 - d^2) of the radius.
_RING_FRAC = (1.0, 2.0 / 3.0, 1.0 / 3.0)
_RING_DEPTH = tuple(float(np.sqrt(1 - m * m)) for m in (5 / 6, 3 / 6, 1 / 6))
_RING_SHADE = (0.62, 0.85, 1.0)


@dataclass
class Canvas:
    bgr: np.ndarray        # (H, W, 3) uint8
    depth_mm: np.ndarray   # (H, W) float32, 0 where no surface (sky, open roof)
    ids: np.ndarray        # (H, W) int32 object id, 0 = background
    intr: Intrinsics

    @classmethod
    def new(cls, intr: Intrinsics) -> Canvas:
        h, w = intr.height_px, intr.width_px
        return cls(np.zeros((h, w, 3), np.uint8), np.zeros((h, w), np.float32),
                   np.zeros((h, w), np.int32), intr)


def _fixed(uv: np.ndarray) -> np.ndarray:
    return np.round(uv * _ONE).astype(np.int32)


def draw_tube(cv: Canvas, axis_mm: np.ndarray, radius_mm: float, bgr: tuple[float, float, float],
              obj_id: int) -> None:
    """A cylinder of constant radius along a 3-D polyline (N, 3), shaded round."""
    uv = project_points(axis_mm, cv.intr)
    if not np.all(np.isfinite(uv)):
        return
    # Plain Python numbers: a tube is a few segments and NumPy scalars cost more than the lines.
    z = axis_mm[:, 2].tolist()
    zm = [0.5 * (z[i] + z[i + 1]) for i in range(len(z) - 1)]
    pts = [tuple(p) for p in _fixed(uv).tolist()]
    base = np.asarray(bgr, dtype=np.float64)
    for frac, dfrac, shade in zip(_RING_FRAC, _RING_DEPTH, _RING_SHADE, strict=True):
        colour = tuple(min(max(float(c), 0.0), 255.0) for c in base * shade)
        for i, m in enumerate(zm):
            thick = max(1, int(round(2.0 * radius_mm * frac * cv.intr.fx_px / m)))
            if frac < 1.0 and thick < 2:
                break  # sub-pixel rings add nothing but cost
            p, q = pts[i], pts[i + 1]
            cv2.line(cv.bgr, p, q, colour, thick, cv2.LINE_8, _SHIFT)
            cv2.line(cv.depth_mm, p, q, float(m - radius_mm * dfrac), thick, cv2.LINE_8, _SHIFT)
            cv2.line(cv.ids, p, q, int(obj_id), thick, cv2.LINE_8, _SHIFT)


def tube_mask(intr: Intrinsics, axis_mm: np.ndarray, radius_mm: float,
              window: tuple[int, int, int, int] | None = None) -> np.ndarray:
    """Every pixel the tube would cover were nothing in front of it (bool (H, W)).

    With ``window`` (row0, row1, col0, col1) only that part of the image, drawn there
    directly: the same pixels as the full image's crop when the tube lies inside the
    window (its lines are shifted by whole pixels), for a fraction of the work.
    """
    r0, r1, c0, c1 = window if window is not None else (0, intr.height_px, 0, intr.width_px)
    m = np.zeros((r1 - r0, c1 - c0), np.uint8)
    uv = project_points(axis_mm, intr)
    if not np.all(np.isfinite(uv)):
        return m.astype(bool)
    pts = _fixed(uv) - np.array([c0 * _ONE, r0 * _ONE], np.int32)
    z = axis_mm[:, 2]
    for i in range(len(pts) - 1):
        thick = max(1, int(round(2.0 * radius_mm * intr.fx_px / (0.5 * (z[i] + z[i + 1])))))
        cv2.line(m, tuple(pts[i]), tuple(pts[i + 1]), 1, thick, cv2.LINE_8, _SHIFT)
    return m.astype(bool)


def draw_sphere(cv: Canvas, centre_mm: np.ndarray, radius_mm: float, bgr: tuple[float, float, float],
                obj_id: int, light_dir: np.ndarray) -> None:
    """A shaded sphere with a specular highlight; true per-pixel depth."""
    c = np.asarray(centre_mm, dtype=np.float64)
    u, v = project_point(float(c[0]), float(c[1]), float(c[2]), cv.intr)
    if not (math.isfinite(u) and math.isfinite(v)):
        return
    rpx = radius_mm * cv.intr.fx_px / c[2]
    h, w = cv.depth_mm.shape
    x0, x1 = math.floor(u - rpx), math.ceil(u + rpx) + 1
    y0, y1 = math.floor(v - rpx), math.ceil(v + rpx) + 1
    cx0, cx1, cy0, cy1 = max(x0, 0), min(x1, w), max(y0, 0), min(y1, h)
    if cx0 >= cx1 or cy0 >= cy1:
        return
    # Pixel offsets from the centre in radii, as a row and a column broadcast over the box.
    nx = (np.arange(cx0, cx1, dtype=np.float32)[None, :] - np.float64(u)) / rpx
    ny = (np.arange(cy0, cy1, dtype=np.float32)[:, None] - np.float64(v)) / rpx
    d2 = nx * nx + ny * ny
    inside = d2 <= 1.0
    nz = np.sqrt(np.maximum(1.0 - d2, 0.0))   # d2 >= 0, so at most 1
    # -(a + b) == (-a) + (-b) exactly, so the negation runs on the row and the column, not the box.
    lam = np.minimum(np.maximum((nx * -light_dir[0] + ny * -light_dir[1]) + nz * light_dir[2], 0.0), 1.0)
    # lam ** 24 by squaring: a fifth of pow's time, equal to it but in the last bits.
    lam8 = lam * lam
    lam8 *= lam8
    lam8 *= lam8
    spec = lam8 * lam8
    spec *= lam8
    spec *= 110.0
    shade = 0.35 + 0.65 * lam
    # Channel by channel over the box, then copied in under the disc's mask: the values
    # of a three-channel broadcast and boolean indexing, at a third of their time.
    channels = []
    for b in np.asarray(bgr, np.float32):
        col = b * shade
        col += spec
        channels.append(np.minimum(np.maximum(col, 0), 255, out=col).astype(np.uint8))
    sl = (slice(cy0, cy1), slice(cx0, cx1))
    disc = inside.view(np.uint8)
    cv2.copyTo(cv2.merge(channels), disc, cv.bgr[sl])
    cv2.copyTo((c[2] - radius_mm * nz).astype(np.float32), disc, cv.depth_mm[sl])
    np.copyto(cv.ids[sl], np.int32(obj_id), where=inside)


def draw_polygon(cv: Canvas, poly_mm: np.ndarray, bgr: tuple[float, float, float], obj_id: int,
                 vein_bgr: tuple[float, float, float] | None = None) -> None:
    """A flat polygon (a leaflet) at the mean depth of its vertices, with a midrib."""
    uv = project_points(poly_mm, cv.intr)
    if not np.all(np.isfinite(uv)):
        return
    pts = _fixed(uv)[None]
    z = float(poly_mm[:, 2].mean())
    cv2.fillPoly(cv.bgr, pts, bgr, cv2.LINE_8, _SHIFT)
    cv2.fillPoly(cv.depth_mm, pts, z, cv2.LINE_8, _SHIFT)
    cv2.fillPoly(cv.ids, pts, int(obj_id), cv2.LINE_8, _SHIFT)
    if vein_bgr is not None:
        n = len(pts[0])
        cv2.line(cv.bgr, tuple(pts[0][0]), tuple(pts[0][n // 2]), vein_bgr, 1, cv2.LINE_AA, _SHIFT)

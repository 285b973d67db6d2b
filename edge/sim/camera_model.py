"""The synthetic D455's colour camera: intrinsics and projection.

Projection follows librealsense's ``rs2_project_point_to_pixel`` for the
Brown-Conrady model, so a point rendered here deprojects back through
``rs2_deproject_pixel_to_point`` (and through edge.picking's own deprojection) to
where it came from. Pixel coordinates are pixel centres at integers, as in
librealsense and OpenCV drawing.
"""

from __future__ import annotations

import math

import numpy as np

from edge.types import Intrinsics

# A D455 colour module at 1280x720 reports fx, fy near 640 and a few tenths of a
# percent of radial distortion; these values are of that order (not one unit's).
D455_COLOUR_1280x720 = Intrinsics(
    width_px=1280, height_px=720,
    fx_px=641.2, fy_px=640.4, cx_px=643.9, cy_px=362.1,
    coeffs=(-0.0556, 0.0652, -0.0003, 0.0007, -0.0209),
    model="brown_conrady",
)


def project_points(xyz_cam_mm: np.ndarray, intr: Intrinsics = D455_COLOUR_1280x720) -> np.ndarray:
    """Project camera-frame points (N, 3) in mm to pixels (N, 2) as (u, v).

    Points at or behind the camera (Z <= 1 mm) come out as NaN.
    """
    p = np.asarray(xyz_cam_mm, dtype=np.float64).reshape(-1, 3)
    z = p[:, 2:3]
    behind = z[:, 0] <= 1.0
    xy = p[:, :2] / np.where(behind[:, None], 1.0, z)
    x, y = _distorted(xy[:, 0], xy[:, 1], intr)
    uv = np.stack([x * intr.fx_px + intr.cx_px, y * intr.fy_px + intr.cy_px], axis=1)
    uv[behind] = np.nan
    return uv


def project_point(x_mm: float, y_mm: float, z_mm: float,
                  intr: Intrinsics = D455_COLOUR_1280x720) -> tuple[float, float]:
    """:func:`project_points` for one point, in plain floats: the same arithmetic, bit for bit.

    The renderer projects every fruit's centre alone; NumPy's per-call cost on one
    point is many times the arithmetic. Returns (nan, nan) at or behind the camera.
    """
    if z_mm <= 1.0:
        return math.nan, math.nan
    x, y = _distorted(x_mm / z_mm, y_mm / z_mm, intr)
    return x * intr.fx_px + intr.cx_px, y * intr.fy_px + intr.cy_px


def _distorted(x, y, intr: Intrinsics):
    """Normalised coordinates through the Brown-Conrady model (unchanged for any other).

    Only ``+`` and ``*``, so it takes floats or arrays alike and gives the same bits
    for both (:func:`project_point` is :func:`project_points` for one point).
    """
    if intr.model != "brown_conrady":
        return x, y
    k1, k2, p1, p2, k3 = intr.coeffs
    r2 = x * x + y * y
    f = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2
    return (x * f + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
            y * f + 2 * p2 * x * y + p1 * (r2 + 2 * y * y))

"""Step 6 of the picking path: pixel and depth to a 3-D point in the robot base frame.

Depth is aligned to colour, so the picking point is deprojected with the colour
stream's intrinsics, distortion included, exactly as librealsense's
``rs2_deproject_pixel_to_point`` does (rsutil.h, librealsense 2.59), then moved into
the robot base frame by the hand-eye transform ``T_base_cam``.

Beyond the paper, the point can be moved from the stem's visible surface to its
axis: the depth camera sees the near side of a cylinder of radius r, so the axis
lies r further along the viewing ray. r is estimated from the width of the stem
mask, the depth and fx.

References
----------
.. [RS2] Intel RealSense SDK 2.0, ``include/librealsense2/rsutil.h``,
   ``rs2_deproject_pixel_to_point``.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from edge.errors import PickingError
from edge.types import Intrinsics

logger = logging.getLogger(__name__)

DISTORTION_MODELS = frozenset({"none", "brown_conrady", "inverse_brown_conrady"})
_ITERATIONS = 10   # librealsense: "10 iterations determined empirically"


def deproject(intr: Intrinsics, u_px, v_px, depth_mm) -> np.ndarray:
    """Camera-frame point(s) of pixel(s) at a depth, as ``rs2_deproject_pixel_to_point``.

    Parameters
    ----------
    intr : Intrinsics
        Colour-stream intrinsics; ``model`` is one of "none", "brown_conrady",
        "inverse_brown_conrady".
    u_px, v_px : float or array
        Pixel column and row (pixel centres at integers, as librealsense).
    depth_mm : float or array
        Depth (the Z coordinate) in millimetres.

    Returns
    -------
    (..., 3) float64
        ``(X, Y, Z)`` in camera millimetres (X right, Y down, Z ahead).

    Notes
    -----
    As librealsense, in float32: ``x = (u - ppx) / fx``, ``y = (v - ppy) / fy``; for
    "brown_conrady" the forward distortion is inverted by ten fixed-point iterations
    ``x = (x0 - dx(x, y)) / (1 + k1 r^2 + k2 r^4 + k3 r^6)``; "inverse_brown_conrady"
    does the same with the tangential terms evaluated at the undivided coordinates,
    as librealsense 2.5x does; then ``X = depth * x``, ``Y = depth * y``, ``Z = depth``.

    Examples
    --------
    >>> k = Intrinsics(640, 480, 600.0, 600.0, 320.0, 240.0, model="none")
    >>> deproject(k, 620.0, 240.0, 500.0).round(3).tolist()
    [250.0, 0.0, 500.0]
    """
    if intr.model not in DISTORTION_MODELS:
        raise ValueError(f"distortion model must be one of {sorted(DISTORTION_MODELS)}, got {intr.model!r}")
    f32 = np.float32
    # np.float32() keeps a scalar a scalar (one point costs scalar arithmetic, not
    # 0-d array operations) and turns a sequence into a float32 array.
    u = f32(u_px)
    v = f32(v_px)
    d = f32(depth_mm)
    x = (u - f32(intr.cx_px)) / f32(intr.fx_px)
    y = (v - f32(intr.cy_px)) / f32(intr.fy_px)
    if intr.model != "none":
        k1, k2, p1, p2, k3 = (f32(c) for c in intr.coeffs)
        xo, yo = x, y
        for _ in range(_ITERATIONS):
            r2 = x * x + y * y
            icdist = f32(1) / (f32(1) + ((k3 * r2 + k2) * r2 + k1) * r2)
            if intr.model == "inverse_brown_conrady":
                xq, yq = x / icdist, y / icdist
            else:
                xq, yq = x, y
            dx = f32(2) * p1 * xq * yq + p2 * (r2 + f32(2) * xq * xq)
            dy = f32(2) * p2 * xq * yq + p1 * (r2 + f32(2) * yq * yq)
            x = (xo - dx) * icdist
            y = (yo - dy) * icdist
    return np.stack([d * x, d * y, d], axis=-1).astype(np.float64)


def check_rigid(T, *, atol: float = 1e-4) -> np.ndarray:
    """Return ``T`` as a (4, 4) float64 array, or raise if it is not a rigid transform.

    Parameters
    ----------
    T : array_like
        Candidate camera-to-base transform, millimetres.
    atol : float
        Tolerance on orthonormality, det(R) = +1 and the last row.

    Raises
    ------
    PickingError
        If T is not 4x4 and finite, its rotation part is not orthonormal with
        determinant +1, or its last row is not ``0 0 0 1``.

    Examples
    --------
    >>> check_rigid(np.eye(4)).shape
    (4, 4)
    """
    m = np.asarray(T, dtype=np.float64)
    if m.shape != (4, 4):
        raise PickingError(f"T_base_cam must be 4x4, got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise PickingError("T_base_cam holds non-finite values")
    r = m[:3, :3]
    if not np.allclose(r @ r.T, np.eye(3), atol=atol) or not math.isclose(np.linalg.det(r), 1.0, abs_tol=atol):
        raise PickingError("T_base_cam's rotation part is not orthonormal with det +1: not a rigid transform")
    if not np.allclose(m[3], (0.0, 0.0, 0.0, 1.0), atol=atol):
        raise PickingError(f"T_base_cam's last row must be 0 0 0 1, got {m[3].tolist()}")
    return m


def to_base(T: np.ndarray, xyz_cam_mm) -> np.ndarray:
    """Apply a (checked) 4x4 transform to camera-frame point(s) (..., 3).

    Examples
    --------
    >>> T = np.eye(4); T[:3, 3] = (10.0, 0.0, -5.0)
    >>> to_base(T, (1.0, 2.0, 3.0)).tolist()
    [11.0, 2.0, -2.0]
    """
    p = np.asarray(xyz_cam_mm, dtype=np.float64)
    return p @ T[:3, :3].T + T[:3, 3]


def radius_from_width(width_px: float, depth_mm: float, fx_px: float) -> float:
    """Stem radius in mm from its apparent width across the stem (pinhole model).

    Examples
    --------
    >>> radius_from_width(6.0, 640.0, 640.0)
    3.0
    """
    if width_px <= 0 or depth_mm <= 0 or fx_px <= 0:
        return 0.0
    return 0.5 * float(width_px) * float(depth_mm) / float(fx_px)


def surface_to_axis(xyz_surface_mm, radius_mm: float) -> np.ndarray:
    """Move a point seen on a cylinder's near surface to its axis, along the viewing ray.

    For a stem across the line of sight the ray through the centre of its image
    meets the surface at distance r before the axis.

    Examples
    --------
    >>> surface_to_axis((0.0, 0.0, 500.0), 2.0).tolist()
    [0.0, 0.0, 502.0]
    """
    p = np.asarray(xyz_surface_mm, dtype=np.float64)
    rng = float(np.linalg.norm(p))
    if rng <= 0 or radius_mm <= 0:
        return p.copy()
    return p * ((rng + float(radius_mm)) / rng)


def in_envelope(xyz_mm, lo_mm, hi_mm) -> bool:
    """Whether a point lies inside the axis-aligned box ``lo <= p <= hi`` (inclusive).

    Examples
    --------
    >>> in_envelope((0, 0, 0), (-1, -1, -1), (1, 1, 1)), in_envelope((2, 0, 0), (-1, -1, -1), (1, 1, 1))
    (True, False)
    """
    p = np.asarray(xyz_mm, dtype=np.float64)
    return bool(np.all(np.isfinite(p)) and np.all(p >= np.asarray(lo_mm)) and np.all(p <= np.asarray(hi_mm)))

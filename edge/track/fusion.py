"""Depth fused over frames: a robust point from a track's recent measurements.

One stem seen over several frames gives several noisy 3-D points, some from the
direct depth D at the picking pixel and some from the secondary extraction D1
(paper, section 2.3.7), which reads the stem's surface mask and is biased on thin
stems. The fused point is a weighted mean around a weighted median: the median
(per axis) shrugs off flying pixels and a background reading, points further than
``outlier_mm`` from it are left out, and the mean of the rest averages down the
noise; D1 points count ``d1_weight`` against 1 for D, so they decide only where no
D is at hand.

A track keeps at most ``tracking.window`` points, a handful: for so few, NumPy's
cost per call is larger than the arithmetic, so these are plain Python over
sequences of ``(x, y, z)`` tuples. They are pure, and tested with no tracker
around them.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

logger = logging.getLogger(__name__)

#: Depth sources of :class:`edge.types.PickResult`, as counted per track.
SOURCES = ("D", "D1", "none")

Point = tuple[float, float, float]


def weighted_median(points: Sequence[Point], weights: Sequence[float]) -> Point:
    """Per-axis weighted median: on each axis, the lowest value whose weight reaches half the total.

    Parameters
    ----------
    points : sequence of (x, y, z)
        At least one point.
    weights : sequence of float
        One positive weight per point.

    Returns
    -------
    (x, y, z) tuple of float

    Raises
    ------
    ValueError
        No points, or not one weight per point.

    Examples
    --------
    >>> weighted_median([(1, 0, 0), (2, 0, 0), (10, 0, 0)], [1, 1, 1])
    (2, 0, 0)
    >>> weighted_median([(1, 0, 0), (2, 0, 0), (10, 0, 0)], [1, 1, 5])
    (10, 0, 0)
    """
    if not points or len(points) != len(weights):
        raise ValueError(f"need at least one point and one weight per point, got {len(points)} points "
                         f"and {len(weights)} weights")
    half = 0.5 * sum(weights)
    out = []
    for axis in range(3):
        acc = 0.0
        for value, w in sorted(zip([p[axis] for p in points], weights, strict=True)):
            acc += w
            if acc >= half:
                out.append(value)
                break
    return out[0], out[1], out[2]


def fuse_points(points: Sequence[Point], weights: Sequence[float], *, outlier_mm: float) -> tuple[Point, int]:
    """The fused point of one track's measurements, and how many of them it rests on.

    Parameters
    ----------
    points : sequence of (x, y, z)
        Measured points in the base frame (mm), at least one.
    weights : sequence of float
        Positive weight of each point (1 for D, ``d1_weight`` for D1).
    outlier_mm : float
        Points further than this from the weighted median are left out of the mean.

    Returns
    -------
    xyz_mm : (x, y, z)
        Weighted mean of the inliers; the median itself where none is within
        ``outlier_mm`` of it (the per-axis median need not be a measured point).
    inliers : int
        Points the mean rests on (0 when it is the median).

    Examples
    --------
    >>> fuse_points([(0, 0, 500), (0, 0, 502), (0, 0, 900)], [1, 1, 1], outlier_mm=6.0)
    ((0.0, 0.0, 501.0), 2)
    """
    mx, my, mz = weighted_median(points, weights)
    lim = outlier_mm * outlier_mm
    sx = sy = sz = sw = 0.0
    n = 0
    for (x, y, z), w in zip(points, weights, strict=True):
        dx, dy, dz = x - mx, y - my, z - mz
        if dx * dx + dy * dy + dz * dz <= lim:
            sx += w * x
            sy += w * y
            sz += w * z
            sw += w
            n += 1
    if n == 0:
        return (float(mx), float(my), float(mz)), 0
    return (sx / sw, sy / sw, sz / sw), n


def _line(points: Sequence[Point], weights: Sequence[float], times: Sequence[float], t_ref: float,
          keep: Sequence[bool]) -> tuple[Point, Point] | None:
    """Weighted least-squares line through the kept points, per axis: (value at ``t_ref``, slope)."""
    sw = st = stt = 0.0
    sp = [0.0, 0.0, 0.0]
    spt = [0.0, 0.0, 0.0]
    for p, w, t, k in zip(points, weights, times, keep, strict=True):
        if not k:
            continue
        dt = t - t_ref                # centred on t_ref, so the intercept is the value there
        sw += w
        st += w * dt
        stt += w * dt * dt
        for a in range(3):
            sp[a] += w * p[a]
            spt[a] += w * p[a] * dt
    if sw <= 0.0:
        return None
    den = sw * stt - st * st
    if den <= 1e-9 * sw * stt or den <= 0.0:     # one instant only: no slope to fit
        return (sp[0] / sw, sp[1] / sw, sp[2] / sw), (0.0, 0.0, 0.0)
    value = tuple((sp[a] * stt - spt[a] * st) / den for a in range(3))
    slope = tuple((sw * spt[a] - st * sp[a]) / den for a in range(3))
    return value, slope  # type: ignore[return-value]


def _robust_line(points: Sequence[Point], weights: Sequence[float], times: Sequence[float],
                 t_ref: float) -> tuple[Point, Point]:
    """Theil-Sen line per axis: (value at ``t_ref``, slope), blind to a minority of outliers."""
    n = len(points)
    slope = []
    for a in range(3):
        s = sorted((points[j][a] - points[i][a]) / (times[j] - times[i])
                   for i in range(n) for j in range(i + 1, n) if times[j] != times[i])
        slope.append(s[(len(s) - 1) // 2] if s else 0.0)
    rest = [tuple(p[a] - slope[a] * (t - t_ref) for a in range(3)) for p, t in zip(points, times, strict=True)]
    return weighted_median(rest, weights), (slope[0], slope[1], slope[2])  # type: ignore[arg-type]


def fuse_points_moving(points: Sequence[Point], weights: Sequence[float], times_s: Sequence[float], t_now_s: float,
                       *, outlier_mm: float) -> tuple[Point, int]:
    """The fused point of a track that may be moving: a robust straight-line fit, read at ``t_now_s``.

    Where the camera's motion is not known, a stem standing still drifts in the base
    frame as the camera moves, and a mean over the window would lag it by half the
    window's travel. A constant-velocity fit (weighted least squares per axis over
    time) follows the drift instead; points further than ``outlier_mm`` from the first
    fit are left out and the line is fitted again. It pays for that with noise: the
    end of a fitted line is less certain than a mean.

    Parameters
    ----------
    points, weights : as :func:`fuse_points`
    times_s : sequence of float
        Capture time of each point.
    t_now_s : float
        When to read the line (the current frame).
    outlier_mm : float

    Returns
    -------
    xyz_mm : (x, y, z)
    inliers : int
        Points of the least-squares fit; 0 when none was near the robust line, which
        is then the answer.

    Raises
    ------
    ValueError
        No points, or not one weight and one time per point.

    Examples
    --------
    >>> pts = [(0.0, 0.0, 500.0), (0.0, 0.0, 499.0), (0.0, 0.0, 498.0), (0.0, 0.0, 530.0)]
    >>> xyz, n = fuse_points_moving(pts, [1, 1, 1, 1], [0.0, 1.0, 2.0, 3.0], 4.0, outlier_mm=6.0)
    >>> [round(c, 6) for c in xyz], n
    ([0.0, 0.0, 496.0], 3)
    """
    if not points or not len(points) == len(weights) == len(times_s):
        raise ValueError(f"need at least one point and a weight and a time per point, got {len(points)} points, "
                         f"{len(weights)} weights and {len(times_s)} times")
    v, b = _robust_line(points, weights, times_s, t_now_s)
    lim = outlier_mm * outlier_mm
    keep = [sum((p[a] - v[a] - b[a] * (t - t_now_s)) ** 2 for a in range(3)) <= lim
            for p, t in zip(points, times_s, strict=True)]
    n = sum(keep)
    if n == 0:
        return v, 0
    return _line(points, weights, times_s, t_now_s, keep)[0], n  # type: ignore[index]

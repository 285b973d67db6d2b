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

"""Associating a frame's measurements with live tracks: one cost matrix, one assignment.

A pair's cost is built from what both sides have:

* both have a 3-D point in the base frame, within ``gate_mm``:
  ``distance / gate_mm + iou_weight * (1 - IoU)``. Distance decides (it separates a
  stem from one behind it that the image puts in the same place); box overlap breaks
  near ties.
* either lacks one (no valid depth in this frame, or a track that never had a depth):
  ``1 + (1 - IoU)``, refused below ``iou_min``; the image alone decides.
* both have one, further apart than ``gate_mm``: ``2 + (1 - IoU)``, refused below
  ``iou_min``. A depth that read the background behind a thin stem lands far from
  the stem's track while its box stays put; the pair is the costliest allowed, so
  any in-gate pairing wins over it, and the tracker keeps the id but not the point.

The optimal assignment over the matrix is scipy's ``linear_sum_assignment`` (the
Hungarian method's modern form); refused pairs carry a large finite cost and are
dropped afterwards, so a refused pair is never forced on anyone.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

logger = logging.getLogger(__name__)

#: Cost of a refused pair: above any allowed cost, finite so the solver accepts the matrix.
REFUSED = 1.0e6

Box = tuple[float, float, float, float]
Point = tuple[float, float, float]


def box_iou(a: Box, b: Box) -> float:
    """Intersection over union of two ``(x1, y1, x2, y2)`` boxes; 0 when either is empty.

    Examples
    --------
    >>> box_iou((0, 0, 10, 10), (5, 0, 15, 10))
    0.3333333333333333
    >>> box_iou((0, 0, 10, 10), (20, 20, 30, 30))
    0.0
    """
    iw = min(a[2], b[2]) - max(a[0], b[0])
    ih = min(a[3], b[3]) - max(a[1], b[1])
    if iw <= 0.0 or ih <= 0.0:
        return 0.0
    inter = iw * ih
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0.0 else 0.0


def pair_cost(m_xyz: Point | None, m_box: Box, t_xyz: Point | None, t_box: Box, *,
              gate_mm: float, iou_min: float, iou_weight: float) -> float:
    """Cost of associating one measurement with one track, :data:`REFUSED` when gated out.

    Examples
    --------
    >>> pair_cost((0, 0, 500), (0, 0, 10, 10), (0, 0, 505), (0, 0, 10, 10),
    ...           gate_mm=25.0, iou_min=0.2, iou_weight=0.5)
    0.2
    >>> pair_cost((0, 0, 500), (0, 0, 10, 10), (0, 0, 700), (0, 0, 10, 10),
    ...           gate_mm=25.0, iou_min=0.2, iou_weight=0.5)
    2.0
    >>> pair_cost(None, (0, 0, 10, 10), (0, 0, 505), (50, 50, 60, 60),
    ...           gate_mm=25.0, iou_min=0.2, iou_weight=0.5) == REFUSED
    True
    """
    iou = box_iou(m_box, t_box)
    base = 1.0
    if m_xyz is not None and t_xyz is not None:
        d = math.dist(m_xyz, t_xyz)
        if d <= gate_mm:
            return d / gate_mm + iou_weight * (1.0 - iou)
        base = 2.0
    if iou < iou_min or iou <= 0.0:
        return REFUSED
    return base + (1.0 - iou)


def assign(m_xyz: Sequence[Point | None], m_box: Sequence[Box], t_xyz: Sequence[Point | None],
           t_box: Sequence[Box], *, gate_mm: float, iou_min: float, iou_weight: float) -> list[tuple[int, int]]:
    """The optimal gated assignment of measurements to tracks.

    Parameters
    ----------
    m_xyz, m_box : sequences of length M
        Each measurement's base-frame point (None without depth) and box.
    t_xyz, t_box : sequences of length T
        Each track's reference point (None if it has none) and last box.
    gate_mm, iou_min, iou_weight : float
        As in :class:`edge.track.settings.TrackingConfig`.

    Returns
    -------
    list of (measurement index, track index)
        Pairs that passed their gate, each index at most once.

    Examples
    --------
    >>> assign([(0, 0, 500), (100, 0, 500)], [(0, 0, 10, 10)] * 2,
    ...        [(98, 0, 500), (1, 0, 500)], [(0, 0, 10, 10)] * 2,
    ...        gate_mm=25.0, iou_min=0.2, iou_weight=0.5)
    [(0, 1), (1, 0)]
    """
    if not m_box or not t_box:
        return []
    cost = [[pair_cost(mx, mb, tx, tb, gate_mm=gate_mm, iou_min=iou_min, iou_weight=iou_weight)
             for tx, tb in zip(t_xyz, t_box, strict=True)] for mx, mb in zip(m_xyz, m_box, strict=True)]
    pairs = _unambiguous(cost)
    if pairs is not None:
        return pairs
    rows, cols = linear_sum_assignment(np.array(cost))
    return [(int(r), int(c)) for r, c in zip(rows, cols, strict=True) if cost[r][c] < REFUSED]


def _unambiguous(cost: list[list[float]]) -> list[tuple[int, int]] | None:
    """The allowed pairs, when no row or column has more than one: then they are the optimum.

    The common frame (stems well apart, each near its own track) needs no solver.
    """
    pairs = []
    used = set()
    for r, row in enumerate(cost):
        allowed = [c for c, v in enumerate(row) if v < REFUSED]
        if len(allowed) > 1 or (allowed and allowed[0] in used):
            return None
        if allowed:
            used.add(allowed[0])
            pairs.append((r, allowed[0]))
    return pairs

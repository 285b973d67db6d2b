"""Step 4 of the picking path: the picking point on the stem's skeleton.

Paper section 2.3.6: the stem runs roughly from the top of its box to the bottom,
and the picking point is where its skeleton crosses the box's horizontal centre
line. The rules, in order, and the name each reports:

* ``centre_crossing``: skeleton pixels of the main branch on the centre row; where
  it crosses more than once (a curl, or a spur the pruning kept) the crossing
  nearest the box's vertical centre line wins.
* ``nearest_to_centre``: no crossing (a broken or horizontal stem): the main
  branch's pixel nearest the centre row, and of those the one nearest the vertical
  centre line.

The main branch is the skeleton's largest 8-connected piece. With no skeleton left
there is no point, and the caller reports why.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import cv2
import numpy as np

logger = logging.getLogger(__name__)

@dataclass(frozen=True)
class PickPoint:
    """The picking point in ROI pixels (``u`` column, ``v`` row) and the rule that fired."""

    u: int
    v: int
    rule: str
    branch_px: int    # pixels of the main branch


def main_branch(skeleton: np.ndarray) -> np.ndarray:
    """The largest 8-connected piece of a skeleton (bool, same shape; empty if none).

    Examples
    --------
    >>> s = np.zeros((5, 6), bool); s[0, :2] = True; s[2:, 4] = True
    >>> np.argwhere(main_branch(s)).tolist()
    [[2, 4], [3, 4], [4, 4]]
    """
    img = np.ascontiguousarray(skeleton, dtype=np.uint8)
    if img.ndim != 2:
        raise ValueError(f"skeleton must be 2-D, got shape {img.shape}")
    n, labels, stats, _ = cv2.connectedComponentsWithStats(img, connectivity=8)
    if n <= 1:
        return np.zeros(img.shape, bool)
    best = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    return labels == best


def pick_point(skeleton: np.ndarray, centre_row: float, centre_col: float, *,
               main: np.ndarray | None = None) -> PickPoint | None:
    """Find the picking point on a skeleton.

    Parameters
    ----------
    skeleton : (H, W) bool
        The pruned skeleton of the stem, in ROI pixels.
    centre_row, centre_col : float
        The box's horizontal and vertical centre lines, in ROI pixel coordinates.
    main : (H, W) bool, optional
        The skeleton's main branch, when the caller already has it.

    Returns
    -------
    PickPoint or None
        None when the skeleton is empty.

    Examples
    --------
    >>> s = np.zeros((9, 9), bool); s[:, 4] = True
    >>> pick_point(s, 4.0, 4.0)
    PickPoint(u=4, v=4, rule='centre_crossing', branch_px=9)
    >>> s[3:6] = False
    >>> pick_point(s, 4.0, 4.0).rule
    'nearest_to_centre'
    """
    if main is None:
        main = main_branch(skeleton)
    rows, cols = np.nonzero(main)
    if rows.size == 0:
        return None
    v_c = int(np.floor(centre_row + 0.5))
    on_row = cols[rows == v_c]
    if on_row.size:
        u = int(on_row[np.argmin(np.abs(on_row - centre_col))])
        return PickPoint(u, v_c, "centre_crossing", int(rows.size))
    # Nearest to the centre row first, then to the centre column.
    key = np.abs(rows - centre_row) * 1e6 + np.abs(cols - centre_col)
    i = int(np.argmin(key))
    return PickPoint(int(cols[i]), int(rows[i]), "nearest_to_centre", int(rows.size))


def stem_direction(skeleton: np.ndarray, u: int, v: int, *, half_window_px: int = 6) -> tuple[float, float]:
    """Unit direction ``(tx, ty)`` of the skeleton near (u, v), by its principal axis.

    Falls back to vertical ``(0, 1)`` with fewer than three skeleton pixels near the
    point. The sign is arbitrary.

    Examples
    --------
    >>> s = np.zeros((20, 20), bool); s[np.arange(20), np.arange(20)] = True
    >>> [round(abs(c), 3) for c in stem_direction(s, 10, 10)]
    [0.707, 0.707]
    """
    h, w = skeleton.shape
    r0, r1 = max(v - half_window_px, 0), min(v + half_window_px + 1, h)
    c0, c1 = max(u - half_window_px, 0), min(u + half_window_px + 1, w)
    rows, cols = np.nonzero(skeleton[r0:r1, c0:c1])
    if rows.size < 3:
        return 0.0, 1.0
    return principal_axis(cols, rows)


def principal_axis(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Unit vector ``(tx, ty)`` along the largest spread of the points (x, y); sign arbitrary.

    The major eigenvector of their 2x2 scatter matrix, in closed form: the angle
    ``0.5 atan2(2 Sxy, Sxx - Syy)``, cheaper than ``np.linalg.eigh`` on these few
    points (it runs twice per stem). Points with no preferred direction
    give ``(1, 0)``.

    Examples
    --------
    >>> [round(c, 3) for c in principal_axis(np.array([0, 1, 2, 3]), np.array([0, 2, 4, 6]))]
    [0.447, 0.894]
    """
    xm = np.asarray(x, dtype=np.float64)
    ym = np.asarray(y, dtype=np.float64)
    xm = xm - xm.mean()
    ym = ym - ym.mean()
    theta = 0.5 * math.atan2(2.0 * float(xm @ ym), float(xm @ xm) - float(ym @ ym))
    return math.cos(theta), math.sin(theta)


def stem_width_px(mask: np.ndarray, skeleton: np.ndarray, u: int, v: int, *, half_window_px: int = 6,
                  direction: tuple[float, float] | None = None) -> float:
    """Width of the stem across its direction at skeleton pixel (u, v), in pixels.

    The mask's area in a strip across the stem, divided by the strip's length along
    the stem: for a band of width W, a strip of length L holds W * L pixels at any
    angle. The strip runs ``half_window_px - 1`` pixels either side of the point along
    the direction (from :func:`stem_direction`, or ``direction`` when already known),
    shortened to where the skeleton near the axis actually runs (a stem ending inside
    the strip), and reaches ``half_window_px`` pixels across it, so a neighbour merged
    into the mask further away is not counted.

    Why not a chord (the run of the row or column through the point, times the sine
    of its angle to the stem): one ragged mask edge or a direction a few degrees off
    halves a chord, while the strip's area averages over its length.

    Returns 0.0 when the point is not on the mask.

    Examples
    --------
    >>> m = np.zeros((20, 20), bool); m[:, 8:12] = True
    >>> s = np.zeros_like(m); s[:, 9] = True
    >>> stem_width_px(m, s, 9, 10)
    4.0
    """
    h, w = mask.shape
    if not (0 <= v < h and 0 <= u < w) or not mask[v, u]:
        return 0.0
    if direction is None:
        direction = stem_direction(skeleton, u, v, half_window_px=half_window_px)
    tx, ty = float(direction[0]), float(direction[1])
    hw = int(half_window_px)
    r0, r1 = max(v - hw - 1, 0), min(v + hw + 2, h)
    c0, c1 = max(u - hw - 1, 0), min(u + hw + 2, w)
    rows, cols = np.nonzero(mask[r0:r1, c0:c1])
    x, y = cols + (c0 - u), rows + (r0 - v)
    along, across = x * tx + y * ty, y * tx - x * ty
    srows, scols = np.nonzero(skeleton[r0:r1, c0:c1])
    xs, ys = scols + (c0 - u), srows + (r0 - v)
    s_along, s_across = xs * tx + ys * ty, ys * tx - xs * ty
    on_axis = np.abs(s_across) <= 2.0
    reach = hw - 1.0
    lo = max(-reach, float(s_along[on_axis].min())) if on_axis.any() else 0.0
    hi = min(reach, float(s_along[on_axis].max())) if on_axis.any() else 0.0
    inside = (along >= lo - 0.5) & (along <= hi + 0.5) & (np.abs(across) <= hw)
    return float(np.count_nonzero(inside)) / (hi - lo + 1.0)

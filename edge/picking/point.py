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
from dataclasses import dataclass

import cv2
import numpy as np

logger = logging.getLogger(__name__)

RULES = ("centre_crossing", "nearest_to_centre")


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


def pick_point(skeleton: np.ndarray, centre_row: float, centre_col: float) -> PickPoint | None:
    """Find the picking point on a skeleton.

    Parameters
    ----------
    skeleton : (H, W) bool
        The pruned skeleton of the stem, in ROI pixels.
    centre_row, centre_col : float
        The box's horizontal and vertical centre lines, in ROI pixel coordinates.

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
    main = main_branch(skeleton)
    rows, cols = np.nonzero(main)
    if rows.size == 0:
        return None
    v_c = int(round(centre_row))
    on_row = cols[rows == v_c]
    if on_row.size:
        u = int(on_row[np.argmin(np.abs(on_row - centre_col))])
        return PickPoint(u, v_c, "centre_crossing", int(rows.size))
    # Nearest to the centre row first, then to the centre column.
    key = np.abs(rows - centre_row) * 1e6 + np.abs(cols - centre_col)
    i = int(np.argmin(key))
    return PickPoint(int(cols[i]), int(rows[i]), "nearest_to_centre", int(rows.size))

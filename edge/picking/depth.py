"""Step 5 of the picking path: the picking point's depth by secondary extraction.

Paper section 2.3.7: thin stems often give the depth camera nothing to match, so
the depth at the picking point is a hole or the background seen through. The
eroded stem mask is multiplied with the depth image to get the stem's depths
{n0}; those inside the valid window are kept ({n1}; the paper's sentence says
"excluding depth ranges between 400-1000 mm", which read literally would drop the
working range itself, so here the window is what is kept); their mean is D1. With
D the depth at the picking point:

    |D1 - D| <= k  ->  use D        |D1 - D| > k  ->  use D1

A D that is missing or outside the window is never used (the rule above would take
a hole, D = 0, as "far from D1" anyway). With no valid depth at all there is no
target. The reference value k is calibrated on stems whose depth is complete, as
the mean of |D1 - D| (section 3.3, Table 5: k = 215.68 mm) or its maximum (section
2.3.7); :func:`calibrate_k` does either.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

logger = logging.getLogger(__name__)

K_RULES = frozenset({"mean", "max"})
D1_STATISTICS = frozenset({"mean", "median"})


@dataclass(frozen=True)
class DepthResult:
    """The depth chosen for one picking point.

    ``depth_mm`` is None when no valid depth exists, and ``reason`` says why.
    ``source`` is "D" (the point's own depth) or "D1" (secondary extraction).
    """

    depth_mm: float | None
    source: str | None
    d_mm: float | None            # D: depth at the point, None when invalid
    d1_mm: float | None           # D1: statistic of the valid depths under the mask
    n_valid: int                  # how many mask pixels had a valid depth
    reason: str = ""


def valid_depths(depth_mm: np.ndarray, mask: np.ndarray, window_mm: tuple[float, float]) -> np.ndarray:
    """Depths under a mask that lie inside the window (the paper's {n1}), float32.

    Parameters
    ----------
    depth_mm : (H, W) uint16
        Depth aligned to colour, 0 = invalid.
    mask : (H, W) bool
        The eroded stem mask.
    window_mm : (lo, hi)
        Inclusive window of depths kept.

    Examples
    --------
    >>> d = np.array([[0, 500, 1200], [450, 600, 700]], np.uint16)
    >>> m = np.array([[1, 1, 1], [1, 0, 1]], bool)
    >>> valid_depths(d, m, (400, 1000)).tolist()
    [500.0, 450.0, 700.0]
    """
    if depth_mm.shape != mask.shape:
        raise ValueError(f"depth {depth_mm.shape} and mask {mask.shape} must have the same shape")
    n0 = depth_mm[mask]
    lo, hi = window_mm
    return n0[(n0 >= lo) & (n0 <= hi)].astype(np.float32)


def secondary_extraction(d_mm: float, depths_n1: np.ndarray, *, k_mm: float,
                         window_mm: tuple[float, float], d1_statistic: str = "mean") -> DepthResult:
    """Choose between the point's depth D and the mask's depth D1 (paper section 2.3.7).

    Parameters
    ----------
    d_mm : float
        D, the raw depth at the picking point (0 = invalid).
    depths_n1 : (n,) float
        The valid depths under the eroded mask (:func:`valid_depths`).
    k_mm : float
        Reference value k; D is kept while ``|D1 - D| <= k``.
    window_mm : (lo, hi)
        Depths kept as valid.
    d1_statistic : {"mean", "median"}
        How D1 summarises the valid depths; the paper uses the mean.

    Returns
    -------
    DepthResult

    Examples
    --------
    >>> r = secondary_extraction(526.32, np.array([306.73]), k_mm=215.68, window_mm=(0, 1000))
    >>> r.source, round(r.depth_mm, 2)
    ('D1', 306.73)
    >>> secondary_extraction(600.0, np.array([590.0, 610.0]), k_mm=215.68, window_mm=(400, 1000)).source
    'D'
    >>> secondary_extraction(0.0, np.array([]), k_mm=215.68, window_mm=(400, 1000)).reason
    'no valid depth at the point or under the eroded stem mask'
    """
    if d1_statistic not in D1_STATISTICS:
        raise ValueError(f"d1_statistic must be one of {sorted(D1_STATISTICS)}, got {d1_statistic!r}")
    if not k_mm > 0:
        raise ValueError(f"k_mm must be > 0, got {k_mm}")
    lo, hi = window_mm
    d_ok = lo <= d_mm <= hi and d_mm > 0
    d = float(d_mm) if d_ok else None
    n = int(depths_n1.size)
    if n:
        d1 = float(np.mean(depths_n1, dtype=np.float64) if d1_statistic == "mean" else np.median(depths_n1))
    else:
        d1 = None
    if d is None and d1 is None:
        return DepthResult(None, None, None, None, 0, "no valid depth at the point or under the eroded stem mask")
    if d1 is None:
        return DepthResult(d, "D", d, None, 0)
    if d is None or abs(d1 - d) > k_mm:
        return DepthResult(d1, "D1", d, d1, n)
    return DepthResult(d, "D", d, d1, n)


def calibrate_k(d_mm, d1_mm, *, rule: str = "mean") -> dict[str, float]:
    """The reference value k from stems with complete depth (paper section 3.3).

    Parameters
    ----------
    d_mm, d1_mm : array_like
        D and D1 of each calibration stem.
    rule : {"mean", "max"}
        ``k`` is the mean of ``|D1 - D|`` (section 3.3) or its maximum (section 2.3.7).

    Returns
    -------
    dict
        ``k_mm`` plus ``mean_mm``, ``min_mm``, ``max_mm`` of ``|D1 - D|`` and ``n``.

    Examples
    --------
    >>> calibrate_k([526.32, 472.83], [306.73, 298.36])["k_mm"]
    197.03
    """
    if rule not in K_RULES:
        raise ValueError(f"rule must be one of {sorted(K_RULES)}, got {rule!r}")
    d = np.asarray(d_mm, dtype=np.float64)
    d1 = np.asarray(d1_mm, dtype=np.float64)
    if d.shape != d1.shape or d.ndim != 1 or d.size == 0:
        raise ValueError(f"d_mm and d1_mm must be equal-length 1-D and non-empty, got {d.shape} and {d1.shape}")
    diff = np.abs(d1 - d)
    out = {"mean_mm": float(diff.mean()), "min_mm": float(diff.min()), "max_mm": float(diff.max()),
           "n": int(diff.size)}
    out["k_mm"] = round(out["mean_mm"] if rule == "mean" else out["max_mm"], 2)
    return out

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
from dataclasses import dataclass, replace

import cv2
import numpy as np

from edge.picking.point import principal_axis

logger = logging.getLogger(__name__)

K_RULES = frozenset({"mean", "max"})
D1_STATISTICS = frozenset({"mean", "median", "surface", "along_stem"})
#: Depths near the point that must agree with D (the point's own among them) for D to
#: be kept against a D1 that none of them agrees with (see secondary_extraction).
MIN_SUPPORT_PX = 3
#: Depths beside the stem near the point that must agree with D for D to count as the
#: background read through the stem, whatever the support check says (secondary_extraction).
MIN_BESIDE_PX = 2
#: Stem depths near the point that D1 needs to be trusted, with point_depth's trust_px.
MIN_TRUSTED = 3
#: How a result with too little of the stem's own depth says so (PickResult.reason).
TOO_THIN = "stem depth too thin to trust"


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
    n_mask_px: int = 0            # pixels of the mask D1 was read from (valid or not)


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


def surface_depth(z_mm: np.ndarray, s_px: np.ndarray, *, trim_mm: float = 2.0, iterations: int = 6) -> float:
    """Depth of the stem's surface at ``s = 0`` from depths seen along it, robust to see-through.

    Parameters
    ----------
    z_mm : (n,) float
        Valid depths of stem pixels.
    s_px : (n,) float
        Each pixel's position along the stem relative to the picking point, in pixels.
    trim_mm : float
        A depth more than this behind the fitted line is dropped as not the stem's.
    iterations : int
        Fit-and-trim rounds at most.

    Returns
    -------
    float
        The fitted line's depth at ``s = 0``.

    Notes
    -----
    Stereo matching fails on thin stems by reporting what is *behind* them (the
    background read through, or flying pixels between stem and background), never
    something in front. So a straight line ``z = a + b s`` (a stem is straight over a
    few pixels, but may lean in depth) is fitted by least squares, the depths more than
    ``trim_mm`` behind it are dropped, and the fit is repeated: each round moves the
    line towards the nearest surface. A line needs a spread of s; with fewer than 3
    points or no spread only the level ``a`` is fitted. The result is clipped to the
    range of the depths kept.

    Where D1 goes wrong on a stem whose point is right, it is mostly in front of the
    stem: the piece reaches onto a nearer leaf or vine of its colour. Trimming the
    front too would also drop the stem where the background dominates the piece, and
    the background read through a stem agrees with itself, so the front is left to
    the support check of :func:`secondary_extraction`, which looks at whether any
    depth near the point agrees with D1.

    Examples
    --------
    >>> s = np.arange(-5.0, 6.0)
    >>> z = 600.0 + 0.5 * s
    >>> z[::2] += 80.0                           # half the pixels see the leaf behind
    >>> round(surface_depth(z, s), 2)
    600.0
    """
    z = np.asarray(z_mm, dtype=np.float64)
    s = np.asarray(s_px, dtype=np.float64)
    # One product with the kept pixels' indicator gives every sum the line fit needs
    # (n, sum z, sum s, sum s^2, sum s z): half the time of refitting from the kept
    # arrays each round, for the same line.
    moments = np.stack([np.ones_like(z), z, s, s * s, s * z])
    keep = np.ones(z.size, bool)
    n_keep = z.size
    sums = moments.sum(axis=1)
    a = sums[1] / sums[0]
    for _ in range(iterations):
        n, sz, ss, sss, ssz = sums.tolist()
        s_kept = s[keep]
        if n >= 3 and s_kept.max() - s_kept.min() >= 2.0:
            b = (n * ssz - ss * sz) / (n * sss - ss * ss)
            a = (sz - b * ss) / n
            pred = a + b * s
        else:
            a = sz / n
            pred = a
        new = keep & (z - pred <= trim_mm)
        n_new = int(np.count_nonzero(new))
        # Trimming only ever drops pixels, so an unchanged count is an unchanged set.
        if n_new < 2 or n_new == n_keep:
            break
        keep, n_keep = new, n_new
        sums = moments @ keep.astype(np.float64)
    # Never extrapolate beyond the depths that were kept: a steep line fitted on a
    # few pixels far from the point says little about the point.
    zs = z[keep]
    return float(min(max(a, zs.min()), zs.max()))


def along_stem_depth(z_mm: np.ndarray, s_px: np.ndarray, *, trim_mm: float = 2.0,
                     bandwidth_px: float = 12.0, iterations: int = 4) -> tuple[float, np.ndarray]:
    """Depth of the stem's surface at ``s = 0`` from a local fit of the depths along its length.

    Parameters
    ----------
    z_mm : (n,) float
        Valid depths of stem pixels, n >= 1.
    s_px : (n,) float
        Each pixel's position along the stem relative to the picking point, in pixels.
    trim_mm : float
        Depths more than this behind the fit, or more than three times this in front
        of it, are dropped as not the stem's.
    bandwidth_px : float
        Standard deviation of the Gaussian weight along the stem: depths near the
        point count most, so a stem that curves in depth is followed where it matters.
    iterations : int
        Rounds of the local fit after :func:`surface_depth`'s global one.

    Returns
    -------
    depth : float
        The local line's depth at ``s = 0``.
    kept : (n,) bool
        The depths the final fit kept (the stem's own, as far as the fit can tell).

    Notes
    -----
    :func:`surface_depth` fits one line to the whole piece; a peduncle leaning 30 mm
    in depth over its length and curving is not one line, and where the point's own
    depth is a hole the global line's error at the point is the whole story. Here the
    global, behind-trimmed line only starts a weighted local line (weights
    ``exp(-s^2 / 2 bw^2)``), refitted while trimming what lies behind it (see-through,
    holes filled by the background) and, more loosely, what lies in front (a nearer
    leaf or vine fattened into the stem's pixels). The result is clipped to the range
    of the depths kept, so it never extrapolates past the stem's own depths.

    Examples
    --------
    >>> s = np.arange(-20.0, 21.0)
    >>> z = 600.0 + 0.02 * s * s                 # a stem curving away in depth
    >>> z[::3] += 90.0                           # the background read through
    >>> d, kept = along_stem_depth(z, s)
    >>> round(d, 1), round(surface_depth(z, s), 1), bool(kept[::3].any())
    (600.8, 601.2, False)
    """
    z = np.asarray(z_mm, dtype=np.float64)
    s = np.asarray(s_px, dtype=np.float64)
    a = surface_depth(z, s, trim_mm=trim_mm)
    w = np.exp(-0.5 * (s / bandwidth_px) ** 2)
    keep = (z - a <= 4.0 * trim_mm + 0.05 * np.abs(s)) & (a - z <= 12.0 * trim_mm)
    at_point = a
    for _ in range(iterations):
        if not keep.any():
            break
        wk, sk, zk = w[keep], s[keep], z[keep]
        sw = wk.sum()
        sm = float(wk @ sk) / sw
        var = float(wk @ (sk - sm) ** 2) / sw
        zm = float(wk @ zk) / sw
        b = float(wk @ ((sk - sm) * (zk - zm))) / sw / var if var > 1.0 else 0.0
        at_point = zm - b * sm
        pred = zm + b * (s - sm)
        new = (z - pred <= trim_mm) & (pred - z <= 3.0 * trim_mm)
        if new.sum() < 2 or np.array_equal(new, keep):
            break
        keep = new
    if not keep.any():
        return a, keep
    zs = z[keep]
    return float(min(max(at_point, zs.min()), zs.max())), keep


def d1_estimate(depths_n1: np.ndarray, *, statistic: str = "mean", s_px: np.ndarray | None = None,
                trim_mm: float = 2.0) -> float | None:
    """D1 from the valid depths under the eroded mask; None when there are none.

    ``statistic`` is "mean" (the paper), "median", "surface" (:func:`surface_depth`) or
    "along_stem" (:func:`along_stem_depth`); the last two need ``s_px``, the positions
    along the stem.

    Examples
    --------
    >>> d1_estimate(np.array([600.0, 602.0, 700.0]))
    634.0
    >>> d1_estimate(np.array([600.0, 602.0, 700.0]), statistic="median")
    602.0
    """
    if statistic not in D1_STATISTICS:
        raise ValueError(f"statistic must be one of {sorted(D1_STATISTICS)}, got {statistic!r}")
    if depths_n1.size == 0:
        return None
    if statistic == "mean":
        return float(np.mean(depths_n1, dtype=np.float64))
    if statistic == "median":
        return float(np.median(depths_n1))
    if s_px is None or s_px.shape != depths_n1.shape:
        raise ValueError(f"statistic {statistic!r} needs s_px, one position per depth")
    if statistic == "along_stem":
        return along_stem_depth(depths_n1, s_px, trim_mm=trim_mm)[0]
    return surface_depth(depths_n1, s_px, trim_mm=trim_mm)


def secondary_extraction(d_mm: float, depths_n1: np.ndarray, *, k_mm: float,
                         window_mm: tuple[float, float], d1_statistic: str = "mean",
                         s_px: np.ndarray | None = None, trim_mm: float = 2.0,
                         d_behind_mm: float | None = None, near_mm: np.ndarray | None = None,
                         beside_mm: np.ndarray | None = None) -> DepthResult:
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
    d1_statistic : {"mean", "median", "surface"}
        How D1 summarises the valid depths (:func:`d1_estimate`); the paper uses the mean.
    s_px : (n,) float, optional
        Positions of the depths along the stem, for "surface".
    trim_mm : float
        See :func:`surface_depth`.
    d_behind_mm : float, optional
        Beyond the paper: a D more than this behind D1 is taken as seen through the
        stem and not used. None (the paper) applies only the k rule.
    near_mm : (m,) float, optional
        Beyond the paper: the valid depths of the D1 pixels near the point. A D behind
        D1 (by ``d_behind_mm``) is still kept when none of them lies within ``trim_mm``
        of D1 while at least ``MIN_SUPPORT_PX`` lie within it of D (see the notes).
    beside_mm : (b,) float, optional
        Beyond the paper: the valid depths of pixels beside the stem near the point. D
        is never kept by the support check when ``MIN_BESIDE_PX`` of them lie within
        ``trim_mm`` of it (see the notes).

    Returns
    -------
    DepthResult

    Notes
    -----
    The support check. D1 is fitted over the whole piece, so a leaf or vine of the
    stem's colour that the piece reaches onto, nearer than the stem, pulls it forward;
    D, right on the stem, then lies "behind" D1 and would be taken as seen through. A
    D1 that no depth near the point agrees with describes no surface there, so D is
    kept when none of ``near_mm`` lies within ``trim_mm`` of D1 and at least
    ``MIN_SUPPORT_PX`` lie within it of D (one agreeing depth could be a flying
    pixel). Where D is a hole there is nothing to fall back on, and D1 is used.

    The support check cannot tell that case from its opposite: a patch of see-through
    around the point, where D and its neighbours all read the background and D1,
    fitted on the stem's depths further along, is right. The surface beside the stem
    tells them apart: the background read through the stem shows beside it too,
    while the stem's own depth does not (beyond the pixel or two it is fattened
    into). So a D that ``beside_mm`` shows is taken as seen through.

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
    if not k_mm > 0:
        raise ValueError(f"k_mm must be > 0, got {k_mm}")
    lo, hi = window_mm
    d_ok = lo <= d_mm <= hi and d_mm > 0
    d = float(d_mm) if d_ok else None
    n = int(depths_n1.size)
    d1 = d1_estimate(depths_n1, statistic=d1_statistic, s_px=s_px, trim_mm=trim_mm)
    if d is None and d1 is None:
        return DepthResult(None, None, None, None, 0, "no valid depth at the point or under the eroded stem mask")
    if d1 is None:
        return DepthResult(d, "D", d, None, 0)
    seen_through = (d is not None and d_behind_mm is not None and d - d1 > d_behind_mm
                    and not _supports_d_over_d1(near_mm, d, d1, trim_mm, beside_mm))
    if d is None or abs(d1 - d) > k_mm or seen_through:
        return DepthResult(d1, "D1", d, d1, n)
    return DepthResult(d, "D", d, d1, n)


def _supports_d_over_d1(near_mm: np.ndarray | None, d: float, d1: float, tol_mm: float,
                        beside_mm: np.ndarray | None = None) -> bool:
    """Whether the depths near the point back D, none backs D1, and D is not also beside the stem.

    See secondary_extraction's notes.
    """
    if near_mm is None:
        return False
    if beside_mm is not None and _count_within(beside_mm, d, tol_mm) >= MIN_BESIDE_PX:
        return False
    return _count_within(near_mm, d1, tol_mm) == 0 and _count_within(near_mm, d, tol_mm) >= MIN_SUPPORT_PX


def _count_within(values, centre: float, tol: float) -> int:
    return int(np.count_nonzero(np.abs(np.asarray(values, dtype=np.float64) - centre) <= tol))


def point_depth(depth_roi_mm: np.ndarray, d1_mask: np.ndarray, u: int, v: int, *,
                direction: tuple[float, float], k_mm: float, window_mm: tuple[float, float],
                d1_statistic: str = "mean", trim_mm: float = 2.0, d_behind_mm: float | None = None,
                support_px: int | None = None, half_rows_px: int | None = None,
                trust_px: float | None = None, min_trusted: int = MIN_TRUSTED,
                piece_mask: np.ndarray | None = None, beside_ring_px: tuple[int, int] | None = None) -> DepthResult:
    """The picking point's depth: D at ``(u, v)`` against D1 from the mask's depths (section 2.3.7).

    Parameters
    ----------
    depth_roi_mm : (H, W) uint16
        The ROI's aligned depth, 0 = invalid.
    d1_mask : (H, W) bool
        The pixels whose depths make D1 (the eroded stem mask in the paper).
    u, v : int
        The picking point, ROI column and row.
    direction : (float, float)
        The stem's unit direction at the point; the positions along the stem for
        ``d1_statistic="surface"`` use it where fewer than three depths are valid.
    k_mm, window_mm, d1_statistic, trim_mm, d_behind_mm
        As :func:`secondary_extraction`.
    support_px : int, optional
        Half side of the square window around the point whose valid D1 depths are
        the ``near_mm`` of :func:`secondary_extraction`; None leaves the check out.
    piece_mask : (H, W) bool, optional
        The stem's piece; with ``beside_ring_px`` and ``support_px``, the valid depths
        ``beside_ring_px`` pixels from it in the same window are the ``beside_mm`` of
        :func:`secondary_extraction` (:func:`beside_depths`), read only where D is valid.
    beside_ring_px : (int, int), optional
        Nearest and farthest distance of the ring beside the stem; None leaves it out.
    half_rows_px : int, optional
        Keep only the mask's rows within this many of the point; None keeps all.
    trust_px : float, optional
        Beyond the paper: when D1 is chosen, at least ``min_trusted`` of the stem's own
        depths (those :func:`along_stem_depth` keeps) must lie within this many pixels
        of the point along the stem; otherwise there is no depth, and the reason says
        the stem's depth is too thin to trust. None (the paper) takes D1 as it is.
    min_trusted : int
        See ``trust_px``.

    Returns
    -------
    DepthResult
        With ``n_mask_px``, the mask pixels D1 was read from.

    Notes
    -----
    For "surface", each depth's position along the stem is its pixel's offset from
    the point projected on the principal axis of the pixels used
    (:func:`edge.picking.point.principal_axis`), so a stem leaning in the image is
    followed along its own length.

    Examples
    --------
    >>> d = np.zeros((5, 5), np.uint16); d[:, 2] = 600
    >>> m = np.zeros((5, 5), bool); m[:, 2] = True
    >>> r = point_depth(d, m, 2, 2, direction=(0.0, 1.0), k_mm=215.68, window_mm=(400, 1000))
    >>> r.source, r.depth_mm, r.n_mask_px
    ('D', 600.0, 5)
    """
    if half_rows_px is not None:
        d1_mask = d1_mask.copy()
        d1_mask[: max(v - half_rows_px, 0)] = False
        d1_mask[v + half_rows_px + 1:] = False
    lo, hi = window_mm
    rows, cols = np.nonzero(d1_mask)
    z = depth_roi_mm[rows, cols]
    ok = (z >= lo) & (z <= hi)
    n1 = z[ok].astype(np.float32)
    rows_n1, cols_n1 = rows[ok], cols[ok]
    s_px = None
    if (d1_statistic in ("surface", "along_stem") or trust_px is not None) and n1.size:
        du_px, dv_px = cols_n1 - u, rows_n1 - v
        tx, ty = principal_axis(du_px, dv_px) if n1.size >= 3 else direction
        s_px = du_px * tx + dv_px * ty
    near_mm = None
    if support_px is not None:
        near_mm = n1[(np.abs(rows_n1 - v) <= support_px) & (np.abs(cols_n1 - u) <= support_px)]
    d_mm = float(depth_roi_mm[v, u])
    beside_mm = None
    if support_px is not None and piece_mask is not None and beside_ring_px is not None and lo <= d_mm <= hi:
        beside_mm = beside_depths(depth_roi_mm, piece_mask, u, v, half_px=support_px, ring_px=beside_ring_px,
                                  window_mm=window_mm)
    res = secondary_extraction(d_mm, n1, k_mm=k_mm, window_mm=window_mm,
                               d1_statistic=d1_statistic, s_px=s_px, trim_mm=trim_mm,
                               d_behind_mm=d_behind_mm, near_mm=near_mm, beside_mm=beside_mm)
    res = replace(res, n_mask_px=int(rows.size))
    if trust_px is not None and res.source == "D1":
        return _trusted(res, n1, s_px, trim_mm, trust_px, min_trusted)
    return res


def beside_depths(depth_mm: np.ndarray, piece_mask: np.ndarray, u: int, v: int, *, half_px: int,
                  ring_px: tuple[int, int], window_mm: tuple[float, float]) -> np.ndarray:
    """Valid depths ``ring_px[0]`` to ``ring_px[1]`` pixels (chessboard) from the piece, near (u, v).

    Only the square of half side ``half_px`` around the point is read; the dilations
    run on that square and the ring's width around it, not on the whole ROI.

    Examples
    --------
    >>> d = np.full((9, 9), 700, np.uint16); d[:, 4] = 600
    >>> m = np.zeros((9, 9), bool); m[:, 4] = True
    >>> beside_depths(d, m, 4, 4, half_px=1, ring_px=(2, 3), window_mm=(400, 1000)).size
    0
    >>> beside_depths(d, m, 4, 4, half_px=2, ring_px=(2, 3), window_mm=(400, 1000)).tolist()
    [700.0, 700.0, 700.0, 700.0, 700.0, 700.0, 700.0, 700.0, 700.0, 700.0]
    """
    near_px, far_px = ring_px
    pad = half_px + far_px
    r0, c0 = max(v - pad, 0), max(u - pad, 0)
    piece = np.ascontiguousarray(piece_mask[r0:v + pad + 1, c0:u + pad + 1], dtype=np.uint8)
    inner = cv2.dilate(piece, np.ones((2 * near_px - 1,) * 2, np.uint8))
    outer = cv2.dilate(piece, np.ones((2 * far_px + 1,) * 2, np.uint8))
    ring = (outer != 0) & (inner == 0)
    # The point's square, in the crop's coordinates.
    rows = slice(max(v - half_px, 0) - r0, v + half_px + 1 - r0)
    cols = slice(max(u - half_px, 0) - c0, u + half_px + 1 - c0)
    return valid_depths(depth_mm[r0:v + pad + 1, c0:u + pad + 1][rows, cols], ring[rows, cols], window_mm)


def _trusted(res: DepthResult, n1: np.ndarray, s_px: np.ndarray, trim_mm: float, trust_px: float,
             min_trusted: int) -> DepthResult:
    """``res``, or no depth when too few of the stem's own depths lie near the point (point_depth)."""
    _, kept = along_stem_depth(n1, s_px, trim_mm=trim_mm)
    near = int(np.count_nonzero(kept & (np.abs(s_px) <= trust_px)))
    if near >= min_trusted:
        return res
    return replace(res, depth_mm=None, source=None,
                   reason=f"{TOO_THIN} ({near} of the stem's own depths within {trust_px:g} px of the point, "
                          f"{min_trusted} needed)")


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

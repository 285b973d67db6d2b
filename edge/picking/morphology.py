"""Step 3 of the picking path: erosion, Zhang-Suen thinning and spur pruning.

Paper section 2.3.5: the stem mask from the clustering is eroded (Eq. 2) to drop
specks and burrs, thinned to a one-pixel skeleton with Zhang and Suen's parallel
algorithm [Zha84]_, and cleaned by "endpoint judgement": a pixel with exactly one
foreground 8-neighbour is an endpoint, and the short branches that end in one are
deleted so that the main line of the stem stays.

Everything here works on ``uint8`` images holding 0 and 1 and runs as a handful of
OpenCV calls per sub-iteration: the 8-neighbourhood of every pixel is encoded as
one byte by a 3x3 correlation with powers of two, and a 256-entry lookup table
says what to do with each neighbourhood. No Python loop touches every pixel.

References
----------
.. [Zha84] T. Y. Zhang and C. Y. Suen, "A fast parallel algorithm for thinning
   digital patterns", Communications of the ACM 27(3), 236-239, 1984.
.. [Ros70] A. Rosenfeld, "Connectivity in digital pictures", Journal of the ACM
   17(1), 146-160, 1970 (simple pixels).
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

logger = logging.getLogger(__name__)

THIN_METHODS = frozenset({"skimage", "zhang84"})

# Bit of each 8-neighbour in the neighbourhood code (the order skimage uses):
#   NW=1  N=2  NE=4
#   W=128  .   E=8
#   SW=64 S=32 SE=16
_BIT_KERNEL = np.array([[1, 2, 4], [128, 0, 8], [64, 32, 16]], np.float32)
# (row, col) offset of bit i.
_BIT_OFFSETS = ((-1, -1), (-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1))
# Zhang and Suen's P2..P9 (clockwise from north) as bit numbers.
_P2_TO_P9 = (1, 2, 3, 4, 5, 6, 7, 0)

# skimage's table (inherited from CellProfiler) departs from [Zha84]'s conditions
# in these 25 neighbourhoods, value = 1: delete in the first sub-iteration only,
# 2: second only, 3: both, 0: keep. Most are corner pixels whose two neighbours
# touch diagonally (codes 10, 40, 130, 160: deletable although A(P1) = 2), which
# skimage removes to avoid staircases; a few are asymmetric. Taken as they are,
# so that "skimage" thinning equals skimage.morphology.skeletonize(method="zhang")
# pixel for pixel (tests/edge/picking/test_morphology.py checks it).
_SKIMAGE_DEVIATIONS = {
    3: 1, 6: 1, 10: 3, 11: 1, 12: 1, 14: 1, 24: 2, 26: 2, 40: 3, 48: 0, 56: 2, 96: 2,
    104: 2, 108: 2, 129: 0, 130: 3, 131: 1, 134: 1, 160: 3, 161: 1, 176: 2, 192: 2,
    194: 1, 198: 1, 224: 2,
}


def _bits(code: int) -> list[int]:
    return [(code >> i) & 1 for i in range(8)]


def _zhang84_table() -> np.ndarray:
    """Deletion table from [Zha84]'s conditions: bit 0 = first sub-iteration, bit 1 = second."""
    table = np.zeros(256, np.uint8)
    for code in range(256):
        b = _bits(code)
        p = [b[i] for i in _P2_TO_P9]             # P2 .. P9
        n_fg = sum(p)                               # B(P1)
        a = sum(1 for i in range(8) if p[i] == 0 and p[(i + 1) % 8] == 1)   # A(P1)
        if not (2 <= n_fg <= 6 and a == 1):
            continue
        p2, _, p4, _, p6, _, p8, _ = p
        first = p2 * p4 * p6 == 0 and p4 * p6 * p8 == 0
        second = p2 * p4 * p8 == 0 and p2 * p6 * p8 == 0
        table[code] = (1 if first else 0) | (2 if second else 0)
    return table


def _is_simple(code: int) -> bool:
    """Whether deleting the centre keeps the topology (8-connected fg, 4-connected bg) [Ros70]."""
    b = _bits(code)
    fg = {_BIT_OFFSETS[i] for i in range(8) if b[i]}
    bg = {_BIT_OFFSETS[i] for i in range(8) if not b[i]}

    def components(cells: set, four: bool) -> list[set]:
        out, todo = [], set(cells)
        while todo:
            stack, comp = [todo.pop()], set()
            while stack:
                r, c = stack.pop()
                comp.add((r, c))
                for q in list(todo):
                    dr, dc = abs(q[0] - r), abs(q[1] - c)
                    if (dr + dc == 1) if four else max(dr, dc) == 1:
                        todo.discard(q)
                        stack.append(q)
            out.append(comp)
        return out

    n_fg = len(components(fg, four=False))
    four_nb = {(-1, 0), (0, 1), (1, 0), (0, -1)}
    n_bg = sum(1 for comp in components(bg, four=True) if comp & four_nb)
    return n_fg == 1 and n_bg == 1


def _build_tables() -> dict[str, np.ndarray]:
    z84 = _zhang84_table()
    sk = z84.copy()
    for code, value in _SKIMAGE_DEVIATIONS.items():
        sk[code] = value
    codes = np.arange(256)
    popcount = np.array([bin(c).count("1") for c in codes], np.uint8)
    in_block = np.array([
        any(all(_bits(c)[i] for i in trio) for trio in ((1, 2, 3), (3, 4, 5), (5, 6, 7), (7, 0, 1)))
        for c in codes])
    simple = np.array([_is_simple(int(c)) for c in codes])
    return {
        "skimage_1": ((sk & 1) > 0).astype(np.uint8), "skimage_2": ((sk & 2) > 0).astype(np.uint8),
        "zhang84_1": ((z84 & 1) > 0).astype(np.uint8), "zhang84_2": ((z84 & 2) > 0).astype(np.uint8),
        "endpoint": (popcount == 1).astype(np.uint8),
        "popcount": popcount,
        "block_simple": (in_block & simple).astype(np.uint8),
    }


_T = _build_tables()


def _as_binary(mask: np.ndarray, name: str = "mask") -> np.ndarray:
    """Check a 2-D mask and return it as a C-contiguous uint8 image of 0 and 1 (a new array)."""
    mask = np.asarray(mask)
    if mask.ndim != 2:
        raise ValueError(f"{name} must be 2-D (H, W), got shape {mask.shape}")
    return np.ascontiguousarray(mask != 0, dtype=np.uint8)


def neighbour_code(img01: np.ndarray) -> np.ndarray:
    """Encode each pixel's 8-neighbourhood as one byte (out-of-image neighbours are 0).

    Parameters
    ----------
    img01 : (H, W) uint8
        Binary image of 0 and 1.

    Returns
    -------
    (H, W) uint8
        Sum of the bits of the foreground neighbours (NW=1, N=2, NE=4, E=8, SE=16,
        S=32, SW=64, W=128); the pixel itself does not count.

    Examples
    --------
    >>> img = np.array([[1, 1, 0], [0, 1, 0], [0, 0, 0]], np.uint8)
    >>> int(neighbour_code(img)[1, 1])
    3
    """
    # A correlation with integer weights is exact; the sum never exceeds 255.
    return cv2.filter2D(img01, cv2.CV_8U, _BIT_KERNEL, borderType=cv2.BORDER_CONSTANT)


def erode(mask: np.ndarray, *, kernel_px: int = 3) -> np.ndarray:
    """Binary erosion by a square structuring element (paper Eq. 2).

    ``S = A (-) B = {(x, y) | B_xy is a subset of A}``: a pixel stays only if the
    whole ``kernel_px`` x ``kernel_px`` square centred on it lies in the mask.
    Outside the image counts as background.

    Parameters
    ----------
    mask : (H, W) array, bool or integer
        Foreground is non-zero.
    kernel_px : int, optional
        Side of the square, odd and >= 1; 1 returns the mask unchanged.

    Returns
    -------
    (H, W) bool

    Examples
    --------
    >>> m = np.zeros((5, 5), bool); m[1:4, 1:4] = True
    >>> erode(m, kernel_px=3).sum()
    np.int64(1)
    """
    if kernel_px < 1 or kernel_px % 2 == 0:
        raise ValueError(f"kernel_px must be odd and >= 1, got {kernel_px}")
    img = _as_binary(mask)
    if kernel_px == 1:
        return img.astype(bool)
    kernel = np.ones((kernel_px, kernel_px), np.uint8)
    out = cv2.erode(img, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=0)
    return out.astype(bool)


def thin(mask: np.ndarray, *, method: str = "skimage") -> np.ndarray:
    """Zhang-Suen parallel thinning to a one-pixel-wide skeleton [Zha84]_.

    Parameters
    ----------
    mask : (H, W) array, bool or integer
        Foreground is non-zero.
    method : {"skimage", "zhang84"}, optional
        ``"skimage"`` uses skimage's deletion table and gives exactly
        ``skimage.morphology.skeletonize(mask, method="zhang")``; ``"zhang84"``
        derives the table from the paper's conditions.

    Returns
    -------
    (H, W) bool

    Notes
    -----
    Each iteration has two sub-iterations. In each, every foreground pixel's
    neighbourhood code is computed from the image as it was at the start of the
    sub-iteration, the table says which pixels go, and they all go at once; this is
    [Zha84]'s parallel scheme, and skimage's. Pixels outside the image count as
    background. [Zha84]'s conditions for deleting P1 are
    ``2 <= B(P1) <= 6``, ``A(P1) == 1`` (one 0-to-1 transition around P2..P9) and
    ``P2*P4*P6 == 0, P4*P6*P8 == 0`` in the first sub-iteration,
    ``P2*P4*P8 == 0, P2*P6*P8 == 0`` in the second. skimage's table differs from
    them in 25 neighbourhoods (see ``_SKIMAGE_DEVIATIONS``).

    Neither table guarantees a skeleton free of 2x2 blocks: a mask with one-pixel
    holes can leave one (skimage issue #8180). :func:`remove_blocks` removes them.

    Examples
    --------
    >>> m = np.zeros((5, 7), bool); m[1:4, 1:6] = True
    >>> thin(m).astype(int)
    array([[0, 0, 0, 0, 0, 0, 0],
           [0, 0, 0, 0, 1, 0, 0],
           [0, 1, 1, 1, 0, 0, 0],
           [0, 0, 0, 0, 0, 0, 0],
           [0, 0, 0, 0, 0, 0, 0]])
    """
    if method not in THIN_METHODS:
        raise ValueError(f"method must be one of {sorted(THIN_METHODS)}, got {method!r}")
    img = _as_binary(mask)
    if not img.any():
        return img.astype(bool)
    # Work on the bounding box plus a one-pixel frame of background: thinning never
    # grows the mask, and the frame keeps the out-of-image neighbours at 0.
    x, y, w, h = cv2.boundingRect(img)
    r0, c0 = max(y - 1, 0), max(x - 1, 0)
    r1, c1 = min(y + h + 1, img.shape[0]), min(x + w + 1, img.shape[1])
    sub = img[r0:r1, c0:c1]
    tables = (_T[f"{method}_1"], _T[f"{method}_2"])
    removed = True
    while removed:
        removed = False
        for table in tables:
            delete = cv2.LUT(neighbour_code(sub), table)
            cv2.bitwise_and(delete, sub, dst=delete)
            if cv2.countNonZero(delete):
                cv2.subtract(sub, delete, dst=sub)
                removed = True
    return img.astype(bool)


def _blocks(img01: np.ndarray) -> np.ndarray:
    """Top-left corners of the 2x2 foreground blocks, (H - 1, W - 1) uint8."""
    b = cv2.bitwise_and(img01[:-1, :-1], img01[1:, :-1])
    cv2.bitwise_and(b, img01[:-1, 1:], dst=b)
    cv2.bitwise_and(b, img01[1:, 1:], dst=b)
    return b


def remove_blocks(skeleton: np.ndarray) -> np.ndarray:
    """Delete pixels of 2x2 foreground blocks until none is left.

    Parameters
    ----------
    skeleton : (H, W) array, bool or integer

    Returns
    -------
    (H, W) bool
        The skeleton without any 2x2 block of foreground pixels.

    Notes
    -----
    First, simple pixels [Ros70]_ (deleting them changes neither the number of
    8-connected foreground components nor of 4-connected background ones) that sit
    in a block are deleted in four passes, one per subfield ``(row % 2, col % 2)``:
    no two pixels of one subfield are neighbours, so deleting all the candidates of a
    subfield at once preserves topology. A block left after that has no simple pixel;
    it is where two one-pixel diagonal lines cross between pixels, and one of its
    pixels is deleted anyway (its arm then detaches from the crossing, which is the
    only topology change this function makes).

    Examples
    --------
    >>> s = np.array([[1, 0, 0], [1, 1, 0], [1, 1, 1]], bool)
    >>> remove_blocks(s).astype(int)
    array([[1, 0, 0],
           [1, 1, 0],
           [0, 1, 1]])
    """
    img = _as_binary(skeleton, "skeleton")
    if img.shape[0] < 2 or img.shape[1] < 2 or not _blocks(img).any():
        return img.astype(bool)
    rows = (np.arange(img.shape[0]) % 2)[:, None]
    cols = (np.arange(img.shape[1]) % 2)[None, :]
    for _ in range(4):   # one round nearly always does it; a block never survives four
        for pr in (0, 1):
            for pc in (0, 1):
                cand = cv2.LUT(neighbour_code(img), _T["block_simple"])
                cand &= img
                cand[(rows != pr) | (cols != pc)] = 0
                img -= cand
        if not _blocks(img).any():
            return img.astype(bool)
    while True:
        b = _blocks(img)
        if not b.any():
            return img.astype(bool)
        r, c = np.argwhere(b)[0]
        logger.debug("2x2 block at (%d, %d) has no simple pixel: deleting its top-left one", r, c)
        img[r, c] = 0


def endpoints(skeleton: np.ndarray) -> np.ndarray:
    """Endpoints: foreground pixels with exactly one foreground 8-neighbour (section 2.3.5).

    Examples
    --------
    >>> s = np.zeros((3, 5), bool); s[1, 1:4] = True
    >>> np.argwhere(endpoints(s)).tolist()
    [[1, 1], [1, 3]]
    """
    img = _as_binary(skeleton, "skeleton")
    ends = cv2.LUT(neighbour_code(img), _T["endpoint"])
    return (ends & img).astype(bool)


def prune_spurs(skeleton: np.ndarray, *, length_px: int) -> np.ndarray:
    """Delete branches shorter than ``length_px`` that run from an endpoint to a junction.

    Parameters
    ----------
    skeleton : (H, W) array, bool or integer
        A one-pixel-wide skeleton (no 2x2 blocks).
    length_px : int
        Spurs with fewer pixels than this (the junction not counted) are deleted;
        0 keeps everything.

    Returns
    -------
    (H, W) bool

    Notes
    -----
    The paper's endpoint judgement (section 2.3.5) deletes endpoints; done blindly
    ``length_px`` times it would also shorten the stem itself and erase every piece
    shorter than twice that. Instead the skeleton is cut into branches by taking out
    its junctions (pixels with three or more neighbours), and a branch is a spur if it
    holds an endpoint, touches a junction and is short. A piece with no junction
    (a whole stem, or a fragment of one) is never deleted. The junction pixels a
    deleted spur leaves as a bump are thinned away by one more pass of
    :func:`thin`. All of it is a few OpenCV calls and a labelling, with no loop over
    pixels.

    Examples
    --------
    >>> s = np.zeros((11, 7), bool); s[:, 3] = True; s[5, 4:6] = True
    >>> p = prune_spurs(s, length_px=3)
    >>> int(p.sum()), bool(p[:, 3].all())
    (11, True)
    """
    if length_px < 0:
        raise ValueError(f"length_px must be >= 0, got {length_px}")
    img = _as_binary(skeleton, "skeleton")
    if length_px == 0 or not img.any():
        return img.astype(bool)
    code = neighbour_code(img)
    count = cv2.LUT(code, _T["popcount"])
    junction = (count >= 3) & (img != 0)
    if not junction.any():
        return img.astype(bool)
    ends = (count == 1) & (img != 0)
    branches = img.copy()
    branches[junction] = 0
    n, labels, stats, _ = cv2.connectedComponentsWithStats(branches, connectivity=8)
    near_junction = cv2.dilate(junction.view(np.uint8), np.ones((3, 3), np.uint8)) != 0
    has_end = np.zeros(n, bool)
    has_end[labels[ends]] = True
    touches = np.zeros(n, bool)
    touches[labels[near_junction & (branches != 0)]] = True
    spur = has_end & touches & (stats[:, cv2.CC_STAT_AREA] < length_px)
    spur[0] = False
    if not spur.any():
        return img.astype(bool)
    img[spur[labels]] = 0
    return thin(img, method="skimage")


def skeletonize(mask: np.ndarray, *, method: str = "skimage", prune_px: int = 0, thin_fn=None) -> np.ndarray:
    """Thin, remove 2x2 blocks, prune spurs: the skeleton the picking point is read from.

    Parameters
    ----------
    mask : (H, W) array, bool or integer
    method : {"skimage", "zhang84"}, optional
        Thinning table, see :func:`thin`.
    prune_px : int, optional
        Spur length below which branches are pruned, see :func:`prune_spurs`.
    thin_fn : callable, optional
        Replaces :func:`thin` (``thin_fn(mask) -> bool array``); the benchmark's
        reference path passes skimage's here.

    Returns
    -------
    (H, W) bool
        One pixel wide, without 2x2 blocks.

    Examples
    --------
    >>> m = np.zeros((9, 9), bool); m[1:8, 3:6] = True
    >>> np.argwhere(skeletonize(m))[:, 1].tolist()
    [4, 4, 4, 4, 4]
    """
    thinned = thin(mask, method=method) if thin_fn is None else np.asarray(thin_fn(mask), bool)
    return prune_spurs(remove_blocks(thinned), length_px=prune_px)

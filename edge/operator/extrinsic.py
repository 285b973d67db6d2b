"""The camera-to-base transform ``T_base_cam`` from points measured in both frames.

The arm touches a marker the camera sees; each touch gives one pair: the marker's
position in the camera frame (deprojected from the colour image and its depth) and
the tool tip's position in the robot base frame (from the controller). A rigid
transform (rotation and translation, no scale: both frames are in millimetres) maps
one set onto the other; it is found in closed form by Kabsch's method with Umeyama's
reflection fix [Kab76]_ [Ume91]_.

One bad pair (a touch that slipped, a marker read off the wrong blob) pulls a
least-squares fit everywhere, so the fit is made robust by RANSAC [Fis81]_: every
minimal sample of three pairs (all of them for a small set, a seeded random choice
for a large one) proposes a transform, the pairs within ``inlier_mm`` of it vote,
and the largest vote (then the smallest RMS) wins and is refitted on its inliers.

Sets that cannot fix a rotation are refused before any fit, with the reason: fewer
than three pairs, points that coincide, points on one line, and distances between
points that disagree in scale between the frames (one file in metres).

References
----------
.. [Kab76] W. Kabsch, "A solution for the best rotation to relate two sets of
   vectors", Acta Crystallographica A32 (1976) 922-923.
.. [Ume91] S. Umeyama, "Least-squares estimation of transformation parameters
   between two point patterns", IEEE TPAMI 13(4) (1991) 376-380.
.. [Fis81] M. A. Fischler, R. C. Bolles, "Random sample consensus", Comm. ACM
   24(6) (1981) 381-395.
"""

from __future__ import annotations

import csv
import itertools
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from edge.errors import UsageError

logger = logging.getLogger(__name__)

#: The CSV header a pairs file must start with, in this order.
COLUMNS = ("cam_x", "cam_y", "cam_z", "base_x", "base_y", "base_z")
#: Fewest pairs that fix a rigid transform, and the fewest that can also check it.
MIN_PAIRS = 3
RECOMMENDED_PAIRS = 6
#: Points closer than this count as one marker position.
COINCIDENT_MM = 1.0
#: Points whose RMS distance from their best line is below this are collinear: the
#: rotation about that line is then fixed by noise alone.
MIN_OFF_LINE_MM = 5.0
#: Distances between points may differ between the frames by measurement noise, not
#: by a factor: beyond this the two files are taken to be in different units.
MAX_SCALE_DEVIATION = 0.1
#: Below this many triples every one is tried; above, a seeded random choice.
EXHAUSTIVE_TRIPLES = 2000
MAX_PAIRS_FILE_BYTES = 1024 * 1024


class PairsError(UsageError):
    """The pairs file, or the set of pairs in it, cannot give a transform."""


@dataclass(frozen=True)
class ExtrinsicFit:
    """A fitted camera-to-base transform and how each pair agrees with it.

    Attributes
    ----------
    T_base_cam : (4, 4) float64
        Rigid transform, millimetres: ``base = R @ cam + t``.
    residual_mm : (N,) float64
        Distance between each pair's base point and its transformed camera point.
    inlier : (N,) bool
        The pairs the final fit is made on: the largest consensus set, refitted
        until it no longer changes.
    rms_mm : float
        RMS of the inliers' residuals.
    inlier_mm : float
        The threshold used.
    """

    T_base_cam: np.ndarray
    residual_mm: np.ndarray
    inlier: np.ndarray
    rms_mm: float
    inlier_mm: float

    @property
    def n_inliers(self) -> int:
        return int(self.inlier.sum())


def read_pairs(path: str | Path) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """The camera and base points of a pairs CSV, with the file line of each pair.

    Parameters
    ----------
    path : str or Path
        CSV with the header ``cam_x,cam_y,cam_z,base_x,base_y,base_z`` (millimetres);
        blank lines and lines starting with ``#`` are skipped.

    Returns
    -------
    cam_mm, base_mm : (N, 3) float64
    lines : list of int
        1-based line of each pair in the file, for the report.

    Raises
    ------
    PairsError
        Missing or unreadable file, a wrong header, a row with the wrong number of
        fields, or a value that is not a finite number (line and column named).
    """
    p = Path(path)
    try:
        raw = p.read_bytes()[: MAX_PAIRS_FILE_BYTES + 1]
    except FileNotFoundError:
        raise PairsError(f"pairs file not found: {p}") from None
    except OSError as e:
        raise PairsError(f"cannot read pairs file {p}: {e.strerror}") from None
    if len(raw) > MAX_PAIRS_FILE_BYTES:
        raise PairsError(f"pairs file {p} is over {MAX_PAIRS_FILE_BYTES} bytes: not a list of point pairs")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise PairsError(f"pairs file {p} is not UTF-8 text (byte offset {e.start})") from None
    rows = [(n, r) for n, r in enumerate(csv.reader(text.splitlines()), start=1)
            if r and any(c.strip() for c in r) and not r[0].lstrip().startswith("#")]
    if not rows:
        raise PairsError(f"pairs file {p} is empty; it needs the header {','.join(COLUMNS)} and one row per pair")
    header_line, header = rows[0]
    if tuple(c.strip().lower() for c in header) != COLUMNS:
        raise PairsError(f"{p} line {header_line}: the header must be {','.join(COLUMNS)}, "
                         f"got {','.join(header)}")
    values, lines = [], []
    for n, row in rows[1:]:
        if len(row) != len(COLUMNS):
            raise PairsError(f"{p} line {n}: {len(row)} fields, expected {len(COLUMNS)} ({','.join(COLUMNS)})")
        values.append([_number(p, n, col, cell) for col, cell in zip(COLUMNS, row, strict=True)])
        lines.append(n)
    pts = np.array(values, dtype=np.float64).reshape(-1, 6)
    return pts[:, :3], pts[:, 3:], lines


def _number(path: Path, line: int, column: str, cell: str) -> float:
    try:
        x = float(cell)
    except ValueError:
        raise PairsError(f"{path} line {line}, column {column}: {cell.strip()!r} is not a number "
                         "(millimetres, a dot for the decimal point)") from None
    if not math.isfinite(x):
        raise PairsError(f"{path} line {line}, column {column}: {cell.strip()!r} is not a finite number")
    return x


def kabsch(cam_mm: np.ndarray, base_mm: np.ndarray) -> np.ndarray:
    """The least-squares rigid transform taking ``cam_mm`` onto ``base_mm``.

    Parameters
    ----------
    cam_mm, base_mm : (N, 3) float, N >= 3
        Corresponding points, millimetres.

    Returns
    -------
    (4, 4) float64
        ``T`` with ``base ~ T[:3, :3] @ cam + T[:3, 3]``.

    Notes
    -----
    With centroids removed, ``H = cam.T @ base`` and ``H = U S V^T``; the rotation
    is ``R = V D U^T`` with ``D = diag(1, 1, sign(det(V U^T)))``, which keeps R a
    rotation when the best orthogonal matrix would be a reflection [Ume91]_; then
    ``t = mean(base) - R mean(cam)``.

    Examples
    --------
    >>> cam = np.array([[0., 0, 0], [100, 0, 0], [0, 100, 0], [0, 0, 100]])
    >>> T = kabsch(cam, cam + [10., 20, 30])
    >>> T[:3, 3].round(6).tolist(), np.allclose(T[:3, :3], np.eye(3))
    ([10.0, 20.0, 30.0], True)
    """
    cam_c, base_c = cam_mm.mean(axis=0), base_mm.mean(axis=0)
    h = (cam_mm - cam_c).T @ (base_mm - base_c)
    u, _s, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    t = np.eye(4)
    t[:3, :3] = r
    t[:3, 3] = base_c - r @ cam_c
    return t


def residuals_mm(T: np.ndarray, cam_mm: np.ndarray, base_mm: np.ndarray) -> np.ndarray:
    """Distance of each base point from its camera point moved by ``T``, millimetres."""
    return np.linalg.norm(cam_mm @ T[:3, :3].T + T[:3, 3] - base_mm, axis=1)


def degeneracy(points_mm: np.ndarray) -> str | None:
    """Why ``points_mm`` cannot fix a rotation, or None when they can.

    Examples
    --------
    >>> degeneracy(np.array([[0., 0, 0], [100, 0, 0], [0, 100, 0]])) is None
    True
    >>> degeneracy(np.array([[0., 0, 0], [100, 0, 0], [200, 0, 0]]))[:9]
    'collinear'
    """
    n = len(points_mm)
    if n < MIN_PAIRS:
        return f"too few: {n} pair(s), at least {MIN_PAIRS} are needed ({RECOMMENDED_PAIRS} or more to check the fit)"
    distinct = _distinct(points_mm)
    if distinct < MIN_PAIRS:
        return (f"coincident: only {distinct} distinct position(s) among {n} points (closer than "
                f"{COINCIDENT_MM} mm count as one); move the marker between touches, and check the "
                "values are millimetres")
    centred = points_mm - points_mm.mean(axis=0)
    s = np.linalg.svd(centred, compute_uv=False)
    off_line_mm = math.hypot(s[1], s[2]) / math.sqrt(n)
    if off_line_mm < MIN_OFF_LINE_MM:
        return (f"collinear: the points lie within {off_line_mm:.2f} mm (RMS) of one line, so the rotation "
                f"about it is unknown; place the marker off that line (at least {MIN_OFF_LINE_MM} mm, "
                "better a spread of 100 mm or more in every direction)")
    return None


def _distinct(points_mm: np.ndarray) -> int:
    reps: list[np.ndarray] = []
    for p in points_mm:
        if all(np.linalg.norm(p - q) >= COINCIDENT_MM for q in reps):
            reps.append(p)
            if len(reps) >= MIN_PAIRS:
                break
    return len(reps)


def scale_ratio(cam_mm: np.ndarray, base_mm: np.ndarray) -> float:
    """Median ratio of base to camera distances over all pairs of points (1 for a rigid map).

    The median keeps one bad pair from moving it, so it tells units apart, not outliers.
    """
    i, j = np.triu_indices(len(cam_mm), k=1)
    dc = np.linalg.norm(cam_mm[i] - cam_mm[j], axis=1)
    db = np.linalg.norm(base_mm[i] - base_mm[j], axis=1)
    keep = dc >= COINCIDENT_MM
    return float(np.median(db[keep] / dc[keep])) if keep.any() else float("nan")


def check_pairs(cam_mm: np.ndarray, base_mm: np.ndarray) -> None:
    """Refuse a set of pairs that cannot give a rigid transform; the message says why.

    Raises
    ------
    PairsError
        Fewer than three pairs, coincident or collinear points in either frame, or
        distances that disagree in scale between the frames.
    """
    for frame, pts in (("camera", cam_mm), ("base", base_mm)):
        why = degeneracy(pts)
        if why is not None:
            raise PairsError(f"the {frame} points are {why}")
    ratio = scale_ratio(cam_mm, base_mm)
    if not abs(ratio - 1.0) <= MAX_SCALE_DEVIATION:
        raise PairsError(f"distances between base points are {ratio:.4g} times those between camera points; "
                         "a rigid transform needs both frames in millimetres (is one column in metres?)")


def _triples(n: int, iterations: int, rng: np.random.Generator):
    if math.comb(n, 3) <= EXHAUSTIVE_TRIPLES:
        yield from itertools.combinations(range(n), 3)
        return
    for _ in range(iterations):
        yield tuple(rng.choice(n, 3, replace=False))


def fit_extrinsic(cam_mm: np.ndarray, base_mm: np.ndarray, *, inlier_mm: float = 5.0,
                  iterations: int = 1000, seed: int = 0) -> ExtrinsicFit:
    """Fit ``T_base_cam`` to the pairs, robust to bad pairs by RANSAC.

    Parameters
    ----------
    cam_mm, base_mm : (N, 3) float
        Corresponding points, millimetres.
    inlier_mm : float
        A pair within this distance of a candidate transform votes for it.
    iterations : int
        Random minimal samples tried when there are too many to try them all.
    seed : int
        Seed of that random choice, so a file always gives the same answer.

    Returns
    -------
    ExtrinsicFit

    Raises
    ------
    PairsError
        The set is degenerate (:func:`check_pairs`), or fewer than three pairs, or
        fewer than half of them, agree with any one transform.
    """
    if not inlier_mm > 0:
        raise PairsError(f"the inlier threshold must be a positive distance in mm, got {inlier_mm}")
    check_pairs(cam_mm, base_mm)
    n = len(cam_mm)
    rng = np.random.default_rng(seed)
    best: tuple[int, float, np.ndarray] | None = None
    for idx in _triples(n, iterations, rng):
        sample = list(idx)
        if degeneracy(cam_mm[sample]) or degeneracy(base_mm[sample]):
            continue
        inl = residuals_mm(kabsch(cam_mm[sample], base_mm[sample]), cam_mm, base_mm) <= inlier_mm
        if inl.sum() < MIN_PAIRS or degeneracy(cam_mm[inl]):
            continue
        t = kabsch(cam_mm[inl], base_mm[inl])
        res = residuals_mm(t, cam_mm, base_mm)
        score = (int((res <= inlier_mm).sum()), -float(np.sqrt(np.mean(res[inl] ** 2))))
        if best is None or score > best[:2]:
            best = (*score, inl)
    if best is None or best[0] * 2 < n:
        found = 0 if best is None else best[0]
        raise PairsError(f"no transform agrees with more than {found} of the {n} pairs within {inlier_mm} mm: "
                         "check that each row pairs the same touch in both frames, that both are millimetres, "
                         "or raise --inlier-mm if the measurements are that noisy")
    return _refine(cam_mm, base_mm, best[2], inlier_mm)


def _refine(cam_mm: np.ndarray, base_mm: np.ndarray, inlier: np.ndarray, inlier_mm: float) -> ExtrinsicFit:
    """Refit on the inliers until the inlier set stops changing (a few rounds at most)."""
    for _ in range(10):
        t = kabsch(cam_mm[inlier], base_mm[inlier])
        res = residuals_mm(t, cam_mm, base_mm)
        new = res <= inlier_mm
        if new.sum() < MIN_PAIRS or degeneracy(cam_mm[new]) or np.array_equal(new, inlier):
            break
        inlier = new
    rms = float(np.sqrt(np.mean(res[inlier] ** 2)))
    logger.info("T_base_cam fitted on %d of %d pairs, RMS %.3f mm", int(inlier.sum()), len(inlier), rms)
    return ExtrinsicFit(T_base_cam=t, residual_mm=res, inlier=inlier.copy(), rms_mm=rms, inlier_mm=inlier_mm)

"""Step 2a of the picking path: K-means++ colour clustering with k chosen by silhouette.

Paper section 2.3.5: the ROI's pixels are clustered by K-means with K-means++
initialisation [Art07]_; k is tried over a range and the k with the largest mean
silhouette coefficient [Rou87]_ is kept; each k is fitted ``n_init = 10`` times and
the fit with the lowest SSE wins. The paper does this on every pixel with
scikit-learn, which costs tens to hundreds of milliseconds per stem, mostly in the
silhouette (O(n^2) in the pixels). Here it is done the lean way:

* fit and score on a jittered, stratified sample of the ROI's pixels, then label
  every pixel by its nearest centre;
* all ``n_init`` runs of all k run together as one batch: one matrix product gives
  every distance of every run, so a Lloyd iteration is a handful of NumPy calls;
* K-means++ seeds the ``k_max`` centres of each of the ``n_init`` restarts once, and a
  run with k clusters starts from the first k of them (each is still a K-means++
  seeding for its k);
* a run stops when its centres move less than scikit-learn's tolerance: its centres
  are frozen from then on;
* the silhouettes of all k come from one pairwise-distance matrix of the sample.

Why not OpenCV's ``cv2.kmeans`` (K-means++ seeding, C++)? On these small samples
the batched NumPy fits are as fast, and its seeding draws from OpenCV's global
generator instead of a table fixed per seed. Why not compiled loops (numba)? The
fits' arithmetic, not NumPy's per-call cost, is most of this step, so a JIT
compiler and its cache on the appliance would buy little against this path's
NumPy and OpenCV rule.

The random numbers (sample offsets, K-means++ draws) come from a table made once
per seed, so the same ROI always gives the same clusters and no generator is made
per ROI.

References
----------
.. [Art07] D. Arthur and S. Vassilvitskii, "k-means++: the advantages of careful
   seeding", Proc. ACM-SIAM SODA, 1027-1035, 2007.
.. [Rou87] P. J. Rousseeuw, "Silhouettes: a graphical aid to the interpretation and
   validation of cluster analysis", J. Comput. Appl. Math. 20, 53-65, 1987.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass

import cv2
import numpy as np

logger = logging.getLogger(__name__)

_BIG = np.float32(1e30)   # distance to an unused centre slot: never the nearest

# Scratch memory of the Lloyd loop, grown when a larger batch comes and then reused, so
# that the per-ROI hot path does not allocate its two largest arrays every time. The
# picking path runs in the service's one main-loop thread.
_SCRATCH: dict[str, np.ndarray] = {}


def _scratch(name: str, size: int, dtype) -> np.ndarray:
    buf = _SCRATCH.get(name)
    if buf is None or buf.size < size or buf.dtype != dtype:
        buf = np.empty(max(size, 1), dtype)
        _SCRATCH[name] = buf
    return buf[:size]


@dataclass(frozen=True)
class Clustering:
    """The chosen clustering of one ROI.

    ``centres`` is (k, d) float32; ``silhouettes`` holds the mean silhouette of each
    k tried, in order from ``k_min`` (NaN where a k could not be scored);
    ``sample_labels`` are the labels of the sample the fit was made on;
    ``centres_by_k`` holds the best (lowest-SSE) centres found for every k tried.
    """

    k: int
    centres: np.ndarray
    inertia: float
    silhouettes: np.ndarray
    k_min: int
    sample_labels: np.ndarray
    n_iter: int
    centres_by_k: tuple = ()


@functools.lru_cache(maxsize=16)
def random_table(seed: int, sample_px: int, n_init: int, k_max: int) -> tuple[np.ndarray, np.ndarray]:
    """Uniform draws in [0, 1) for the pixel sample and the K-means++ seeding.

    Returns ``(u_sample (sample_px,), u_init (n_init, k_max))``, both float64 and
    read-only, cached per argument set.
    """
    rng = np.random.default_rng(seed)
    u_sample = rng.random(sample_px)
    u_init = rng.random((n_init, k_max))
    u_sample.flags.writeable = False
    u_init.flags.writeable = False
    return u_sample, u_init


def sample_indices(n_px: int, sample_px: int, u: np.ndarray) -> np.ndarray:
    """Jittered stratified sample of ``sample_px`` indices out of ``n_px``.

    The raster is cut into ``sample_px`` equal strata and one index is drawn in each,
    at the offset ``u``; the indices are distinct and increasing, and every part of the
    ROI is represented. With ``n_px <= sample_px`` every index is returned.

    Examples
    --------
    >>> sample_indices(10, 4, np.array([0.0, 0.5, 0.99, 0.2])).tolist()
    [0, 3, 7, 8]
    """
    if n_px <= sample_px:
        return np.arange(n_px)
    idx = ((np.arange(sample_px) + u[:sample_px]) * (n_px / sample_px)).astype(np.intp)
    np.minimum(idx, n_px - 1, out=idx)
    return idx


def squared_distances(x: np.ndarray) -> np.ndarray:
    """Squared Euclidean distances between all points, (n, n) float32, >= 0.

    Computed as ``|a|^2 + |b|^2 - 2 a.b`` after centring the points, which keeps the
    cancellation error of float32 far below a colour step. The K-means++ seeding and
    the silhouette share this one matrix.
    """
    xc = x - x.mean(axis=0, dtype=np.float32)
    sq = np.einsum("ij,ij->i", xc, xc)
    d2 = xc @ np.ascontiguousarray(xc.T)     # not xc @ xc.T: NumPy's A A^T path is slow for tiny d
    d2 *= -2.0
    d2 += sq[:, None]
    d2 += sq[None, :]
    np.maximum(d2, 0.0, out=d2)
    np.fill_diagonal(d2, 0.0)
    return d2


def kmeans_pp_indices(d2: np.ndarray, k: int, u: np.ndarray) -> np.ndarray:
    """K-means++ seeding of ``len(u)`` restarts at once [Art07]_, as point indices.

    Parameters
    ----------
    d2 : (n, n) float
        Squared distances between the points (:func:`squared_distances`).
    k : int
        Centres per restart.
    u : (r, >= k) float
        Uniform draws: ``u[:, 0]`` picks the first centre uniformly, ``u[:, j]`` the
        j-th with probability proportional to the squared distance to the nearest
        centre chosen so far.

    Returns
    -------
    (r, k) intp
        Indices of the seeds. Where fewer than k distinct points exist, the missing
        centres repeat the first one.

    Examples
    --------
    >>> x = np.array([[0.0], [0.1], [10.0]], np.float32)
    >>> kmeans_pp_indices(squared_distances(x), 2, np.array([[0.0, 0.5]])).tolist()
    [[0, 2]]
    """
    n = d2.shape[0]
    r = u.shape[0]
    idx = np.empty((r, k), np.intp)
    idx[:, 0] = np.minimum((u[:, 0] * n).astype(np.intp), n - 1)
    near = d2[idx[:, 0]]                       # (r, n): squared distance to the nearest seed
    for j in range(1, k):
        cum = np.cumsum(near, axis=1)
        total = cum[:, -1]
        # First index whose cumulative weight passes the target; a restart whose points
        # all coincide with its seeds (total 0) falls back to its first seed.
        pick = np.minimum((cum <= (u[:, j] * total)[:, None]).sum(axis=1), n - 1)
        idx[:, j] = np.where(total > 0, pick, idx[:, 0])
        np.minimum(near, d2[idx[:, j]], out=near)
    return idx


def augment(x: np.ndarray) -> np.ndarray:
    """(n, d) -> (d + 1, n) float32: the points as columns with a row of ones."""
    xa = np.empty((x.shape[1] + 1, x.shape[0]), np.float32)
    xa[:-1] = x.T
    xa[-1] = 1.0
    return xa


def _centre_rows(centres: np.ndarray, pad: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """(m, d) centres -> (m, d + 1) rows [-2c, |c|^2 + pad] so that rows @ [x; 1] = |x - c|^2 - |x|^2.

    ``pad`` is 0 for a used centre slot and a huge value for an unused one, which
    then is never the nearest. ``out``, (m, d + 1) float32, is filled and returned
    instead of a new array (the Lloyd loop reuses one).
    """
    m, d = centres.shape
    rows = np.empty((m, d + 1), np.float32) if out is None else out
    np.multiply(centres, -2.0, out=rows[:, :d])
    np.einsum("ij,ij->i", centres, centres, out=rows[:, d])
    rows[:, d] += pad
    return rows


def lloyd(x: np.ndarray, centres: np.ndarray, valid: np.ndarray, *, max_iter: int = 300,
          tol: float = 1e-4) -> tuple[np.ndarray, np.ndarray, int, np.ndarray]:
    """Lloyd's iterations for a batch of runs sharing the same points.

    Parameters
    ----------
    x : (n, d) float32
    centres : (r, k, d) float32
        Starting centres of r runs, k slots each.
    valid : (r, k) bool
        Which slots a run uses (a run with fewer clusters leaves the rest unused).
    max_iter : int
        Iterations at most.
    tol : float
        Relative tolerance as scikit-learn's: a run has converged when the sum of the
        squared moves of its centres is at most ``tol`` times the mean variance of x.

    Returns
    -------
    centres : (r, k, d) float32
    inertia : (r,) float64
        Sum of squared distances of the points to their nearest centre.
    n_iter : int
        Iterations made (the most any run needed).
    dist : (r, k, n) float32
        ``|x - c|^2 - |x|^2`` for the final centres (huge for unused slots).

    Notes
    -----
    One iteration for all active runs is two matrix products: ``[-2c, |c|^2] @ [x; 1]``
    gives every squared distance (less the constant ``|x|^2``), the minimum over the k
    slots marks each point's cluster, and ``membership @ [x, 1]`` gives the sums and the
    counts of the new means at once. A converged run keeps its centres while the others
    go on: the whole batch is still computed, which on these small batches costs less
    than gathering the active runs every iteration, for the same results. An empty cluster keeps
    its centre.
    Ties go to every nearest centre in the update (only duplicate centres can tie on
    real data; they then stay duplicates).
    """
    r, k, d = centres.shape
    n = x.shape[0]
    xa = augment(x)
    x1 = np.ascontiguousarray(xa.T)            # (n, d + 1): points with a column of ones
    tol_abs = float(tol * np.mean(np.var(x, axis=0)))
    flat = centres.astype(np.float32).reshape(r * k, d)
    pad = np.where(np.asarray(valid, bool).reshape(-1), np.float32(0), _BIG).astype(np.float32)
    rows = np.empty((r * k, d + 1), np.float32)
    near = _scratch("near", r * k * n, np.bool_).reshape(r, k, n)
    member = _scratch("member", r * k * n, np.float32).reshape(r * k, n)
    moving = np.ones((r * k, 1), bool)
    it = 0
    while it < max_iter:
        it += 1
        dist = (_centre_rows(flat, pad, out=rows) @ xa).reshape(r, k, n)
        np.equal(dist, dist.min(axis=1)[:, None, :], out=near)
        np.copyto(member, near.reshape(r * k, n), casting="unsafe")
        sums = member @ x1                                          # (r * k, d + 1)
        counts = sums[:, d:]
        new = sums[:, :d] / np.maximum(counts, 1.0)
        # An empty cluster, and every cluster of a run that has converged, stays put.
        np.copyto(new, flat, where=(counts == 0) | ~moving)
        shift = np.square(new - flat).reshape(r, k * d).sum(axis=1)
        flat = new
        run_moving = shift > tol_abs
        if not run_moving.any():
            break
        moving = np.repeat(run_moving, k)[:, None]
    dist = (_centre_rows(flat, pad) @ xa).reshape(r, k, n)
    sq = np.einsum("ij,ij->i", x, x).astype(np.float64)
    inertia = np.maximum(dist.min(axis=1) + sq[None, :], 0.0).sum(axis=1)
    return flat.reshape(r, k, d), inertia, it, dist


def predict(x: np.ndarray, centres: np.ndarray, *, x_aug: np.ndarray | None = None) -> np.ndarray:
    """Label of the nearest centre for every point (ties to the lowest label).

    Parameters
    ----------
    x : (n, d) float32
    centres : (k, d) float32
    x_aug : (d + 1, n) float32, optional
        ``x`` as columns with a row of ones, when the caller labels the same points
        more than once (see :func:`augment`).

    Returns
    -------
    (n,) int32

    Examples
    --------
    >>> predict(np.array([[0, 0], [9, 9], [4, 4]], np.float32),
    ...         np.array([[1, 1], [8, 8]], np.float32)).tolist()
    [0, 1, 0]
    """
    return predict_by_k(x, [np.ascontiguousarray(centres, np.float32)], x_aug=x_aug)[0]


def predict_by_k(x: np.ndarray, centres_by_k, *, x_aug: np.ndarray | None = None) -> np.ndarray:
    """:func:`predict` for several sets of centres at once: one matrix product for all.

    Parameters
    ----------
    x : (n, d) float32
    centres_by_k : sequence of (k_i, d) float32
    x_aug : (d + 1, n) float32, optional
        As :func:`predict`.

    Returns
    -------
    (m, n) int32
        Row i labels the points by ``centres_by_k[i]``.

    Examples
    --------
    >>> x = np.array([[0, 0], [9, 9], [4, 4]], np.float32)
    >>> predict_by_k(x, [np.array([[1, 1], [8, 8]], np.float32),
    ...                  np.array([[0, 0], [4, 4], [9, 9]], np.float32)]).tolist()
    [[0, 1, 0], [0, 2, 1]]
    """
    m = len(centres_by_k)
    n, d = x.shape
    if m == 0:
        return np.zeros((0, n), np.int32)
    k_top = max(c.shape[0] for c in centres_by_k)
    padded = np.zeros((m, k_top, d), np.float32)
    pad = np.full((m, k_top), _BIG, np.float32)
    for i, c in enumerate(centres_by_k):
        padded[i, : c.shape[0]] = c
        pad[i, : c.shape[0]] = 0.0
    rows = _centre_rows(padded.reshape(m * k_top, d), pad.reshape(-1))
    xa = augment(x) if x_aug is None else x_aug
    # Distances laid out (point, set, slot) so that each argmin runs over one contiguous
    # row of k_top values; OpenCV's row argmin (first minimum, as NumPy's) is faster
    # than NumPy's strided argmin over the slot axis.
    dist = (xa.T @ rows.T).reshape(n * m, k_top)
    return np.ascontiguousarray(cv2.reduceArgMin(dist, 1).reshape(n, m).T)


def pairwise_distances(x: np.ndarray) -> np.ndarray:
    """Euclidean distances between all points, (n, n) float32 (for the silhouette)."""
    return np.sqrt(squared_distances(x))


def silhouette_means(dist: np.ndarray, labels: np.ndarray, ks: np.ndarray) -> np.ndarray:
    """Mean silhouette coefficient of several labellings of the same points [Rou87]_.

    Parameters
    ----------
    dist : (n, n) float
        Pairwise distances.
    labels : (m, n) int
        m labellings; labelling i uses labels ``0 .. ks[i] - 1``.
    ks : (m,) int

    Returns
    -------
    (m,) float64
        Mean over the points of ``s = (b - a) / max(a, b)``, ``a`` the mean distance to
        the rest of the point's own cluster, ``b`` the smallest mean distance to another
        cluster; ``s = 0`` for a point alone in its cluster (as scikit-learn's
        ``silhouette_score``). NaN where a labelling has fewer than 2 non-empty
        clusters or as many clusters as points (the silhouette is undefined there).
    """
    m, n = labels.shape
    offsets = np.concatenate([[0], np.cumsum(ks)[:-1]])
    total = int(np.sum(ks))
    # One indicator matrix for all labellings: column offsets[i] + c is cluster c of i.
    flat = labels + offsets[:, None]
    onehot = np.zeros((n, total), dist.dtype)
    onehot[np.arange(n)[None, :].repeat(m, 0), flat] = 1.0
    sums = (dist @ onehot).astype(np.float64)               # (n, total)
    counts = onehot.sum(axis=0, dtype=np.float64)           # (total,)
    own = np.take_along_axis(sums, flat.T, axis=1)          # (n, m)
    own_count = counts[flat.T]
    a = own / np.maximum(own_count - 1.0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        mean_to = sums / counts[None, :]
    mean_to[:, counts == 0] = np.inf
    np.put_along_axis(mean_to, flat.T, np.inf, axis=1)
    b = np.minimum.reduceat(mean_to, offsets, axis=1)       # (n, m)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (b - a) / np.maximum(a, b)
    s[own_count <= 1.0] = 0.0
    s = np.nan_to_num(s, nan=0.0, posinf=0.0, neginf=0.0)
    out = s.mean(axis=0)
    n_clusters = np.add.reduceat((counts > 0).astype(np.int64), offsets)
    out[(n_clusters < 2) | (n_clusters >= n)] = np.nan
    return out


def cluster(x: np.ndarray, *, k_min: int = 2, k_max: int = 6, n_init: int = 10,
            max_iter: int = 50, tol: float = 1e-4, u_init: np.ndarray | None = None,
            seed: int = 0) -> Clustering:
    """Cluster points by K-means++ for each k in ``k_min..k_max``; keep the best silhouette.

    Parameters
    ----------
    x : (n, d) float32
        The (sampled) points to fit and score on.
    k_min, k_max : int
        Range of k tried, ``2 <= k_min <= k_max``.
    n_init : int
        Restarts per k; the one with the lowest SSE is kept (paper: 10).
    max_iter : int
        Lloyd iterations at most.
    tol : float
        Convergence tolerance, relative to the mean variance (scikit-learn's meaning).
    u_init : (>= n_init, >= k_max) float, optional
        Uniform draws for the seeding; by default from :func:`random_table` of ``seed``.
    seed : int
        Seed used when ``u_init`` is not given.

    Returns
    -------
    Clustering
        The k with the largest mean silhouette (the smallest such k on a tie, as the
        paper's ``argmax + 2``). When no k can be scored (fewer than 2 distinct points)
        ``k`` is 1 and every point is in cluster 0.

    Raises
    ------
    ValueError
        If x is not (n, d) with n >= 1 or the k range is invalid.

    Examples
    --------
    >>> pts = np.array([[0, 0], [1, 0], [0, 1], [20, 20], [21, 20], [20, 21]], np.float32)
    >>> c = cluster(pts, k_min=2, k_max=3)
    >>> c.k, sorted(np.bincount(c.sample_labels).tolist())
    (2, [3, 3])
    """
    x = np.asarray(x)
    if x.ndim != 2 or x.shape[0] < 1:
        raise ValueError(f"x must be (n, d) with n >= 1, got shape {x.shape}")
    if not 2 <= k_min <= k_max:
        raise ValueError(f"need 2 <= k_min <= k_max, got k_min={k_min}, k_max={k_max}")
    if n_init < 1:
        raise ValueError(f"n_init must be >= 1, got {n_init}")
    x = np.ascontiguousarray(x, dtype=np.float32)
    n = x.shape[0]
    ks = np.arange(k_min, min(k_max, n - 1) + 1)
    if ks.size == 0 or not np.any(x != x[0]):
        return Clustering(1, x[:1].copy(), 0.0, np.full(k_max - k_min + 1, np.nan), k_min,
                          np.zeros(n, np.int32), 0)
    if u_init is None:
        u_init = random_table(seed, 1, n_init, k_max)[1]
    k_top = int(ks[-1])
    d2 = squared_distances(x)
    seeds = x[kmeans_pp_indices(d2, k_top, np.asarray(u_init)[:n_init, :k_top])]   # (n_init, k_top, d)
    # Run (k, i) starts from the first k seeds of restart i.
    starts = np.broadcast_to(seeds, (ks.size,) + seeds.shape).reshape(-1, k_top, x.shape[1])
    valid = (np.arange(k_top)[None, :] < np.repeat(ks, n_init)[:, None])
    centres, inertia, n_iter, dist = lloyd(x, starts, valid, max_iter=max_iter, tol=tol)
    best = inertia.reshape(ks.size, n_init).argmin(axis=1) + np.arange(ks.size) * n_init
    labels = dist[best].argmin(axis=1).astype(np.int32)                # (m, n), the final E-step
    sil = silhouette_means(np.sqrt(d2, out=d2), labels, ks)
    scores = np.full(k_max - k_min + 1, np.nan)
    scores[: ks.size] = sil
    if np.all(np.isnan(sil)):
        return Clustering(1, x[:1].copy(), 0.0, scores, k_min, np.zeros(n, np.int32), n_iter)
    i = int(np.nanargmax(sil))
    k = int(ks[i])
    by_k = tuple(centres[b, :kk].copy() for b, kk in zip(best, ks, strict=True))
    return Clustering(k, by_k[i], float(inertia[best[i]]), scores, k_min,
                      labels[i].astype(np.int32), n_iter, by_k)

"""K-means++ with k by silhouette, against scikit-learn on the same pixel samples."""

from __future__ import annotations

import numpy as np
import pytest

from edge.picking import kmeans as km
from edge.picking.roi import centre_row, crop_bounds
from edge.picking.segment import Segmentation, roi_features
from edge.picking.stem import select_stem

sklearn_cluster = pytest.importorskip("sklearn.cluster")
sklearn_metrics = pytest.importorskip("sklearn.metrics")


def blobs(seed: int, centres, n_each: int = 40, spread: float = 2.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.concatenate([rng.normal(c, spread, (n_each, len(c))) for c in centres]).astype(np.float32)


# --- sampling and seeding ---------------------------------------------------------------

def test_sample_indices_are_distinct_increasing_and_spread():
    u = km.random_table(0, 100, 10, 6)[0]
    idx = km.sample_indices(10_000, 100, u)
    assert idx.size == 100 and np.all(np.diff(idx) > 0)
    # One index per stratum of 100 pixels.
    assert np.array_equal(idx // 100, np.arange(100))


def test_sample_indices_take_everything_from_a_small_roi():
    assert km.sample_indices(37, 100, np.zeros(100)).tolist() == list(range(37))


def test_random_table_is_cached_read_only_and_seeded():
    a = km.random_table(5, 64, 10, 6)
    b = km.random_table(5, 64, 10, 6)
    assert a[0] is b[0] and not a[0].flags.writeable
    assert not np.array_equal(km.random_table(6, 64, 10, 6)[0], a[0])


def test_kmeans_pp_seeds_spread_over_the_clusters():
    x = blobs(1, [(0, 0, 0), (100, 0, 0), (0, 100, 0)])
    idx = km.kmeans_pp_indices(km.squared_distances(x), 3, km.random_table(0, 1, 10, 3)[1])
    # With D^2 weighting, every restart puts its three seeds in three different blobs.
    assert all(len(set((i // 40).tolist())) == 3 for i in idx)


def test_kmeans_pp_on_identical_points_repeats_the_first_seed():
    x = np.ones((10, 3), np.float32)
    idx = km.kmeans_pp_indices(km.squared_distances(x), 4, np.full((2, 4), 0.5))
    assert np.all(idx == idx[:, :1])


# --- Lloyd, predict, silhouette ------------------------------------------------------------

def test_lloyd_finds_the_blob_centres_and_reports_inertia():
    x = blobs(2, [(10, 10, 10), (60, 60, 60)], spread=1.0)
    start = np.array([[[0, 0, 0], [100, 100, 100]]], np.float32)
    c, inertia, n_iter, dist = km.lloyd(x, start, np.ones((1, 2), bool), max_iter=50)
    assert np.allclose(np.sort(c[0], axis=0), [[10, 10, 10], [60, 60, 60]], atol=0.6)
    labels = dist[0].argmin(axis=0)
    expected = ((x - c[0][labels]) ** 2).sum()
    assert inertia[0] == pytest.approx(expected, rel=1e-4)
    assert 1 <= n_iter < 50


def test_lloyd_keeps_an_empty_cluster_where_it_was():
    x = blobs(3, [(0, 0, 0)], spread=1.0)
    start = np.array([[[0, 0, 0], [500, 500, 500]]], np.float32)
    c, _, _, _ = km.lloyd(x, start, np.ones((1, 2), bool))
    assert np.allclose(c[0, 1], [500, 500, 500])


def test_unused_slots_never_take_points():
    x = blobs(4, [(0, 0, 0), (50, 50, 50)])
    start = np.array([[[0, 0, 0], [50, 50, 50], [25, 25, 25]]], np.float32)
    c, _, _, dist = km.lloyd(x, start, np.array([[True, True, False]]))
    assert set(dist[0].argmin(axis=0).tolist()) <= {0, 1}


def test_silhouette_means_match_scikit_learn():
    rng = np.random.default_rng(5)
    x = blobs(5, [(0, 0, 0), (20, 0, 0), (0, 25, 5)], n_each=30, spread=6.0)
    labels = np.stack([rng.integers(0, k, x.shape[0]) for k in (2, 3, 4)])
    labels[2, :3] = 3          # make sure every cluster of the k=4 labelling is used
    ours = km.silhouette_means(km.pairwise_distances(x), labels, np.array([2, 3, 4]))
    ref = [sklearn_metrics.silhouette_score(x, lab) for lab in labels]
    assert np.allclose(ours, ref, atol=1e-5)


def test_silhouette_of_a_singleton_cluster_is_zero_like_scikit_learn():
    x = blobs(6, [(0, 0, 0), (30, 30, 30)], n_each=10)
    lab = (np.arange(20) >= 10).astype(int)
    lab[0] = 2                 # point 0 alone in cluster 2
    ours = km.silhouette_means(km.pairwise_distances(x), lab[None], np.array([3]))
    assert ours[0] == pytest.approx(sklearn_metrics.silhouette_score(x, lab), abs=1e-5)


def test_silhouette_is_nan_with_one_cluster():
    x = blobs(7, [(0, 0, 0)])
    assert np.isnan(km.silhouette_means(km.pairwise_distances(x), np.zeros((1, 40), int), np.array([2]))[0])


# --- cluster: edge cases and choice of k ---------------------------------------------------

@pytest.mark.parametrize("centres, k", [
    ([(0, 0, 0), (90, 90, 90)], 2),
    ([(0, 0, 0), (90, 0, 0), (0, 90, 0)], 3),
    ([(0, 0, 0), (90, 0, 0), (0, 90, 0), (0, 0, 90), (90, 90, 90)], 5),
])
def test_cluster_picks_the_number_of_blobs(centres, k):
    c = km.cluster(blobs(8, centres), k_min=2, k_max=6)
    assert c.k == k and len(c.centres_by_k) == 5 and c.centres.shape == (k, 3)


def test_cluster_of_one_colour_has_k_one():
    c = km.cluster(np.full((50, 3), 7.0, np.float32))
    assert c.k == 1 and np.all(c.sample_labels == 0) and np.all(np.isnan(c.silhouettes))


def test_cluster_of_one_point():
    c = km.cluster(np.zeros((1, 3), np.float32))
    assert c.k == 1 and c.sample_labels.tolist() == [0]


@pytest.mark.parametrize("x, kw, match", [
    (np.zeros((5,), np.float32), {}, "shape"),
    (np.zeros((0, 3), np.float32), {}, "n >= 1"),
    (np.zeros((5, 3), np.float32), {"k_min": 1}, "k_min"),
    (np.zeros((5, 3), np.float32), {"k_min": 4, "k_max": 3}, "k_min"),
    (np.zeros((5, 3), np.float32), {"n_init": 0}, "n_init"),
])
def test_cluster_rejects(x, kw, match):
    with pytest.raises(ValueError, match=match):
        km.cluster(x, **kw)


def test_cluster_is_deterministic():
    x = blobs(9, [(0, 0, 0), (40, 40, 40), (80, 0, 40)], spread=8)
    a, b = km.cluster(x), km.cluster(x)
    assert a.k == b.k and np.array_equal(a.centres, b.centres)


# --- the reference check: same k and stem mask as scikit-learn -----------------------------

def _reference_segmentation(x_sample, feats, shape, k_min=2, k_max=6, n_init=10):
    fits, scores = [], []
    for k in range(k_min, k_max + 1):
        f = sklearn_cluster.KMeans(n_clusters=k, init="k-means++", n_init=n_init, random_state=0).fit(x_sample)
        fits.append(f)
        scores.append(sklearn_metrics.silhouette_score(x_sample, f.labels_))
    i = int(np.argmax(scores))
    cl = km.Clustering(k_min + i, fits[i].cluster_centers_.astype(np.float32), float(fits[i].inertia_),
                       np.asarray(scores), k_min, fits[i].labels_.astype(np.int32), int(fits[i].n_iter_),
                       tuple(f.cluster_centers_.astype(np.float32) for f in fits))
    return Segmentation(shape, feats, cl, km.predict(feats, cl.centres).reshape(shape))


def _compare(rois, sample_px=None, max_iter=None):
    from edge.picking.settings import PickingConfig
    defaults = PickingConfig()
    sample_px = sample_px or defaults.sample_px
    max_iter = max_iter or defaults.max_iter
    u_s, u_i = km.random_table(0, sample_px, 10, 6)
    same_k, ious = [], []
    for roi, box, vc, uc in rois:
        h, w = roi.shape[:2]
        feats = roi_features(roi, space=defaults.feature_space)
        x = feats[km.sample_indices(h * w, sample_px, u_s)]
        cl = km.cluster(x, u_init=u_i, max_iter=max_iter)
        lean = Segmentation((h, w), feats, cl, km.predict(feats, cl.centres).reshape(h, w))
        ref = _reference_segmentation(x, feats, (h, w))
        same_k.append(lean.clustering.k == ref.clustering.k)
        # The stem piece of the silhouette's k, as the paper keeps it (min_score -inf stops
        # the search there): the search over the other k compares their clusterings too,
        # and at k = 5 or 6 equally good local optima differ between implementations.
        a = select_stem(lean, box, vc, uc, min_score=-np.inf)
        b = select_stem(ref, box, vc, uc, min_score=-np.inf)
        if a is None or b is None:
            ious.append(float(a is None and b is None))
            continue
        union = (a.mask | b.mask).sum()
        ious.append((a.mask & b.mask).sum() / union if union else 1.0)
    return np.mean(same_k), np.asarray(ious)


def _synthetic_rois(n: int, seed: int):
    """Own stem-like ROIs: a green stroke across a box on a two-tone background, with noise."""
    import cv2
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        h, w = (int(v) for v in rng.integers(30, 70, 2))
        roi = np.empty((h, w, 3), np.uint8)
        roi[:] = rng.uniform(20, 90, 3)
        cv2.circle(roi, (int(rng.integers(0, w)), int(rng.integers(0, h))), int(rng.integers(5, 25)),
                   tuple(float(v) for v in rng.uniform(120, 240, 3)), -1)
        cv2.line(roi, (4, 4), (w - 5, h - 5), tuple(float(v) for v in (60, 140, 80) * rng.uniform(0.8, 1.2, 3)),
                 int(rng.integers(2, 6)))
        roi = np.clip(roi + rng.normal(0, 3, roi.shape), 0, 255).astype(np.uint8)
        out.append((roi, (4, 4, w - 4, h - 4), (h - 1) / 2, (w - 1) / 2))
    return out


def test_same_k_and_stem_mask_as_scikit_learn_on_own_synthetic_rois():
    frac_k, ious = _compare(_synthetic_rois(20, seed=11))
    assert frac_k >= 0.95
    assert np.mean(ious >= 0.95) >= 0.95


@pytest.fixture(scope="module")
def scene_rois():
    """60 ROIs of labelled synthetic stems (the reference check's sample)."""
    scene = pytest.importorskip("edge.sim.scene", reason="edge.sim.scene is not importable yet")
    rois = []
    seed = 5000
    while len(rois) < 60 and seed < 5200:
        sc = scene.render_scene(seed)
        seed += 1
        for s in sc.labelled:
            c0, r0, c1, r1 = crop_bounds(s.box_xyxy_px, sc.frame.bgr.shape[:2], margin_px=4)
            x1, y1, x2, y2 = s.box_xyxy_px
            box = (int(np.floor(x1)) - c0, int(np.floor(y1)) - r0, int(np.ceil(x2)) - c0, int(np.ceil(y2)) - r0)
            rois.append((sc.frame.bgr[r0:r1, c0:c1], box, centre_row(s.box_xyxy_px) - r0,
                         (x1 + x2 - 1) / 2 - c0))
    return rois[:60]


def test_same_k_and_stem_mask_as_scikit_learn_on_scene_rois(scene_rois):
    frac_k, ious = _compare(scene_rois)
    assert len(scene_rois) == 60
    assert frac_k >= 0.95, frac_k
    assert np.mean(ious >= 0.95) >= 0.95, np.round(ious, 3)

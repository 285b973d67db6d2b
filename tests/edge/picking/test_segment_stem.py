"""Feature spaces, the ROI segmentation and the stem-piece rule."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edge.picking import kmeans as km
from edge.picking.segment import Segmentation, roi_features, segment
from edge.picking.stem import score_pieces, select_stem


@pytest.mark.parametrize("space", ["bgr", "lab", "hsv"])
def test_features_shape_and_dtype(space):
    roi = np.random.default_rng(0).integers(0, 256, (7, 9, 3), dtype=np.uint8)
    f = roi_features(roi, space=space)
    assert f.shape == (63, 3) and f.dtype == np.float32


def test_hsv_cone_keeps_the_two_ends_of_red_together():
    # Hue 2 and hue 177 (OpenCV, 0..179) are both red; plain HSV puts them 175 apart.
    a = cv2.cvtColor(np.array([[[2, 255, 200]]], np.uint8), cv2.COLOR_HSV2BGR)
    b = cv2.cvtColor(np.array([[[177, 255, 200]]], np.uint8), cv2.COLOR_HSV2BGR)
    fa, fb = roi_features(a, space="hsv")[0], roi_features(b, space="hsv")[0]
    green = roi_features(cv2.cvtColor(np.array([[[60, 255, 200]]], np.uint8), cv2.COLOR_HSV2BGR), space="hsv")[0]
    assert np.linalg.norm(fa - fb) < 0.2 * np.linalg.norm(fa - green)


@pytest.mark.parametrize("roi, match", [
    (np.zeros((4, 4), np.uint8), "uint8"),
    (np.zeros((4, 4, 3), np.float32), "uint8"),
])
def test_features_reject_bad_rois(roi, match):
    with pytest.raises(ValueError, match=match):
        roi_features(roi)


def test_features_reject_unknown_space():
    with pytest.raises(ValueError, match="'rgb'"):
        roi_features(np.zeros((2, 2, 3), np.uint8), space="rgb")


def stem_roi(seed=0, width=3):
    """A 40x30 ROI: dark background, a bright leaf on the left, a green diagonal stem."""
    rng = np.random.default_rng(seed)
    roi = np.full((40, 30, 3), (40, 70, 45), np.uint8)
    roi[5:35, 0:8] = (90, 200, 120)
    cv2.line(roi, (9, 2), (25, 37), (60, 140, 85), width)
    roi = np.clip(roi + rng.normal(0, 2, roi.shape), 0, 255).astype(np.uint8)
    stem = np.zeros((40, 30), np.uint8)
    cv2.line(stem, (9, 2), (25, 37), 1, width)
    return roi, stem.astype(bool)


def test_segment_labels_every_pixel_and_knows_every_k():
    roi, _ = stem_roi()
    seg = segment(roi)
    assert seg.labels.shape == (40, 30) and seg.clustering.k in range(2, 7)
    for k in range(2, 7):
        assert seg.labels_for(k).max() < k
    with pytest.raises(ValueError, match="k=9"):
        seg.labels_for(9)


def test_select_stem_finds_the_diagonal_and_not_the_leaf():
    roi, truth = stem_roi()
    seg = segment(roi)
    choice = select_stem(seg, (9, 2, 26, 38), 19.5, 17.0)
    assert choice is not None
    # All of the piece is stem (its core, at a higher k, is a fine answer too), it runs
    # the length of the box, and nothing of the leaf is in it.
    precision = (choice.mask & truth).sum() / choice.mask.sum()
    rows = np.flatnonzero(choice.mask.any(axis=1))
    assert precision > 0.9 and rows.min() <= 4 and rows.max() >= 35
    assert not choice.mask[10:30, 0:6].any()


def test_score_prefers_a_thin_piece_spanning_the_box_through_its_centre():
    lab = np.zeros((20, 20), np.int32)
    lab[np.arange(20), np.arange(20)] = 1          # the diagonal spans the box
    lab[12:20, 0:6] = 2                            # a compact blob in a corner
    pieces = score_pieces(lab, 3, (0, 0, 20, 20), 9.5, 9.5)
    assert pieces[0][1] == 1
    scores = {p[1]: p[0] for p in pieces}
    assert scores[1] > scores[2] and scores[1] > scores[0]


def test_score_pieces_of_an_empty_box():
    assert score_pieces(np.zeros((5, 5), np.int32), 1, (2, 2, 2, 4), 1.0, 1.0) == []


def test_select_stem_gives_none_for_one_colour():
    seg = segment(np.full((12, 12, 3), 90, np.uint8))
    assert seg.clustering.k == 1 and select_stem(seg, (2, 2, 10, 10), 6.0, 6.0) is None


def test_select_stem_searches_other_k_when_the_first_has_no_stem():
    # k=2 puts the stem with the leaf; k=3 separates it. Build the clustering by hand.
    h, w = 30, 30
    feats = np.zeros((h * w, 3), np.float32)
    img = np.zeros((h, w), np.int32)
    img[:, :21] = 1                                # a leaf covering half the box
    cv2.line(img.view(np.int32), (14, 0), (25, 29), 2, 2)
    colours = np.array([[0, 0, 0], [100, 100, 100], [110, 110, 110]], np.float32)
    feats[:] = colours[img.reshape(-1)]
    cen2 = np.array([[0, 0, 0], [105, 105, 105]], np.float32)
    cl = km.Clustering(2, cen2, 0.0, np.array([0.9, 0.5]), 2, np.zeros(1, np.int32), 1, (cen2, colours))
    seg = Segmentation((h, w), feats, cl, km.predict(feats, cen2).reshape(h, w))
    choice = select_stem(seg, (13, 0, 27, 30), 14.5, 19.5, min_score=0.5)
    assert choice.k == 3 and choice.k_fallback
    assert (choice.mask == (img == 2)).mean() > 0.98


def test_all_k_labelled_at_once_equal_labelling_each_k():
    roi, _ = stem_roi()
    seg = segment(roi)
    assert seg.labels_by_k is not None and seg.labels_by_k.shape == (5, 40, 30)
    for k in range(2, 7):
        one = km.predict(seg.features, seg.clustering.centres_by_k[k - 2]).reshape(40, 30)
        assert np.array_equal(seg.labels_for(k), one)
    assert np.array_equal(seg.labels, seg.labels_by_k[seg.clustering.k - 2])


def test_select_stem_is_the_same_with_labels_given_or_made_per_k():
    rng = np.random.default_rng(3)
    for _ in range(20):
        roi, _ = stem_roi(width=int(rng.integers(1, 5)))
        roi = np.clip(roi + rng.normal(0, 6, roi.shape), 0, 255).astype(np.uint8)
        seg = segment(roi)
        if seg.clustering.k < 2:
            continue
        bare = Segmentation(seg.shape, seg.features, seg.clustering, seg.labels)     # no labels_by_k
        for min_score in (0.7, -np.inf):
            a = select_stem(seg, (9, 2, 26, 38), 19.5, 17.0, min_score=min_score)
            b = select_stem(bare, (9, 2, 26, 38), 19.5, 17.0, min_score=min_score)
            assert (a.k, a.cluster, a.score, a.k_fallback) == (b.k, b.cluster, b.score, b.k_fallback)
            assert np.array_equal(a.mask, b.mask)


def test_pieces_of_neighbouring_labels_stay_apart():
    # Label 0 ends at the column where label 1 begins: in the side-by-side layout of
    # the one-hot masks they must not merge.
    lab = np.zeros((6, 6), np.int32)
    lab[:, 3:] = 1
    pieces = score_pieces(lab, 2, (0, 0, 6, 6), 2.5, 2.5)
    assert sorted(p[1] for p in pieces) == [0, 1]
    for _, label, piece, comp in pieces:
        assert np.array_equal(comp == piece, lab == label)


@pytest.mark.parametrize(("space", "code"), [("lab", "COLOR_BGR2Lab"), ("hsv", "COLOR_BGR2HSV"), ("bgr", None)])
def test_warm_up_makes_the_conversion_the_path_will_make(monkeypatch, space, code):
    import cv2

    from edge.picking import segment as seg_mod
    from edge.picking import warm_up

    seen = []
    real = cv2.cvtColor
    monkeypatch.setattr(seg_mod.cv2, "cvtColor", lambda img, c: seen.append(c) or real(img, c))
    warm_up(space)
    assert seen == ([] if code is None else [getattr(cv2, code)])


def test_warm_up_refuses_an_unknown_space():
    from edge.picking import warm_up

    with pytest.raises(ValueError, match="space must be one of"):
        warm_up("rgb")

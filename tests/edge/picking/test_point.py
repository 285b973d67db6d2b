"""The picking point on the skeleton (paper section 2.3.6), the stem's direction and width."""

from __future__ import annotations

import numpy as np
import pytest

from edge.picking.point import (
    main_branch,
    pick_point,
    principal_axis,
    stem_direction,
    stem_width_px,
)


def vertical(h=21, w=11, col=5) -> np.ndarray:
    s = np.zeros((h, w), bool)
    s[:, col] = True
    return s


def test_centre_crossing():
    p = pick_point(vertical(), 10.0, 5.0)
    assert (p.u, p.v, p.rule, p.branch_px) == (5, 10, "centre_crossing", 21)


def test_several_crossings_take_the_one_nearest_the_centre_column():
    s = np.zeros((21, 21), bool)
    s[:, 4] = True
    s[:, 12] = True
    s[0, 4:13] = True                          # one branch: a U shape crossing the row twice
    p = pick_point(s, 10.0, 11.0)
    assert (p.u, p.v, p.rule) == (12, 10, "centre_crossing")


def test_crossings_of_other_pieces_lose_to_the_main_branch():
    s = vertical()
    s[8:13, 7] = True                          # a short piece right at the centre
    p = pick_point(s, 10.0, 7.0)
    assert p.u == 5 and p.rule == "centre_crossing"


def test_broken_stem_takes_the_nearest_point_of_the_main_branch():
    s = vertical()
    s[8:14] = False                            # gap over the centre row; upper piece is longer
    p = pick_point(s, 10.0, 5.0)
    assert (p.u, p.v, p.rule) == (5, 7, "nearest_to_centre")


def test_horizontal_stem_never_crosses_and_takes_the_nearest_point():
    s = np.zeros((21, 21), bool)
    s[4, 2:19] = True
    p = pick_point(s, 10.0, 10.0)
    assert (p.u, p.v, p.rule) == (10, 4, "nearest_to_centre")


def test_no_skeleton_no_point():
    assert pick_point(np.zeros((9, 9), bool), 4.0, 4.0) is None
    assert not main_branch(np.zeros((9, 9), bool)).any()


def test_main_branch_refuses_wrong_ndim():
    with pytest.raises(ValueError, match="2-D"):
        main_branch(np.zeros(5, bool))


@pytest.mark.parametrize("angle_deg", [0, 30, 60, 90])
def test_direction_and_width_across_the_stem(angle_deg):
    import cv2
    h = w = 61
    t = np.deg2rad(angle_deg)
    d = np.array([np.sin(t), np.cos(t)])      # (x, y), from straight down
    p0, p1 = (np.array([30, 30]) - 25 * d), (np.array([30, 30]) + 25 * d)
    mask = np.zeros((h, w), np.uint8)
    cv2.line(mask, tuple(int(v) for v in p0.round()), tuple(int(v) for v in p1.round()), 1, 6)
    skel = np.zeros((h, w), np.uint8)
    cv2.line(skel, tuple(int(v) for v in p0.round()), tuple(int(v) for v in p1.round()), 1, 1)
    tx, ty = stem_direction(skel.astype(bool), 30, 30)
    assert abs(abs(tx * d[0] + ty * d[1]) - 1.0) < 0.02
    width = stem_width_px(mask.astype(bool), skel.astype(bool), 30, 30)
    assert width == pytest.approx(7.0, abs=1.2)   # cv2 draws thickness 6 about 7 px wide


def test_width_off_the_mask_is_zero():
    m = np.zeros((9, 9), bool)
    assert stem_width_px(m, m, 4, 4) == 0.0


def test_width_ignores_a_neighbour_merged_beside_the_stem():
    import cv2
    mask = np.zeros((41, 41), np.uint8)
    cv2.line(mask, (10, 0), (30, 40), 1, 3)            # leaning, 4.9 px across
    true_width = mask[5:35].sum() / (30 * np.hypot(20, 40) / 40)   # area over length
    skel = np.zeros_like(mask)
    cv2.line(skel, (10, 0), (30, 40), 1, 1)
    alone = stem_width_px(mask.astype(bool), skel.astype(bool), 20, 20)
    mask[:, 30:] = 1                                    # a leaf of the same cluster, joined below
    merged = stem_width_px(mask.astype(bool), skel.astype(bool), 20, 20)
    assert alone == pytest.approx(true_width, abs=0.3)
    assert merged == pytest.approx(alone, abs=0.3)


def test_width_where_the_stem_ends_near_the_point():
    m = np.zeros((30, 30), bool)
    m[10:30, 12:15] = True                              # 3 px wide, starts 2 rows above the point
    s = np.zeros_like(m)
    s[10:30, 13] = True
    assert stem_width_px(m, s, 13, 12) == pytest.approx(3.0, abs=0.35)


def test_principal_axis_is_the_major_eigenvector_of_the_scatter():
    rng = np.random.default_rng(0)
    for _ in range(50):
        pts = rng.normal(size=(12, 2)) @ rng.normal(size=(2, 2))
        cen = pts - pts.mean(axis=0)
        vals, vecs = np.linalg.eigh(cen.T @ cen)
        t = np.array(principal_axis(pts[:, 0], pts[:, 1]))
        assert abs(np.linalg.norm(t) - 1.0) < 1e-12
        assert abs(abs(t @ vecs[:, 1]) - 1.0) < 1e-9

"""The tracker's pure parts: the robust fusion of a track's points and the gated assignment."""

from __future__ import annotations

import math

import numpy as np
import pytest

from edge.track.associate import REFUSED, assign, box_iou, pair_cost
from edge.track.fusion import fuse_points, fuse_points_moving, weighted_median

GATES = {"gate_mm": 25.0, "iou_min": 0.2, "iou_weight": 0.5}
BOX = (100.0, 100.0, 120.0, 160.0)


@pytest.mark.parametrize(("values", "weights", "expected"), [
    ([1.0], [1.0], 1.0),                           # one point is its own median
    ([1.0, 2.0, 10.0], [1.0, 1.0, 1.0], 2.0),      # the middle one
    ([1.0, 2.0, 10.0], [1.0, 1.0, 5.0], 10.0),     # a heavy point wins
    ([3.0, 1.0, 2.0, 4.0], [1.0] * 4, 2.0),        # even count: the lower middle, order-free
])
def test_weighted_median_table(values, weights, expected):
    pts = [(v, 0.0, 2.0 * v) for v in values]
    assert weighted_median(pts, weights) == (expected, 0.0, 2.0 * expected)


@pytest.mark.parametrize(("points", "weights"), [([], []), ([(0.0, 0.0, 0.0)], [1.0, 1.0])])
def test_weighted_median_refuses_empty_or_mismatched(points, weights):
    with pytest.raises(ValueError, match="one weight per point"):
        weighted_median(points, weights)


def test_fusion_leaves_out_a_background_reading_and_averages_the_rest():
    pts = [(0.0, 0.0, 500.0), (0.0, 0.0, 501.0), (0.0, 0.0, 502.0), (0.0, 0.0, 780.0)]
    xyz, n = fuse_points(pts, [1.0] * 4, outlier_mm=6.0)
    assert n == 3 and xyz == pytest.approx((0.0, 0.0, 501.0))


def test_fusion_discounts_d1_against_d():
    # Two D at 500 and two D1 3 mm short (inside the outlier gate): the D1 pull is a fifth of an equal vote.
    pts = [(0.0, 0.0, 500.0), (0.0, 0.0, 500.0), (0.0, 0.0, 497.0), (0.0, 0.0, 497.0)]
    xyz, n = fuse_points(pts, [1.0, 1.0, 0.2, 0.2], outlier_mm=6.0)
    assert n == 4 and xyz[2] == pytest.approx(500.0 - 3.0 * 0.4 / 2.4)
    assert xyz[2] > fuse_points(pts, [1.0] * 4, outlier_mm=6.0)[0][2]


def test_fused_point_stays_inside_the_points_bounds():
    # Invariant: a weighted mean of inliers never leaves the box the points span.
    rng = np.random.default_rng(3)
    for _ in range(200):
        n = int(rng.integers(1, 10))
        pts = [tuple(float(c) for c in p) for p in rng.normal(500.0, 5.0, (n, 3))]
        w = [float(x) for x in rng.choice([1.0, 0.2], n)]
        xyz, k = fuse_points(pts, w, outlier_mm=float(rng.uniform(1.0, 20.0)))
        lo, hi = np.min(pts, axis=0), np.max(pts, axis=0)
        assert np.all(np.asarray(xyz) >= lo - 1e-9) and np.all(np.asarray(xyz) <= hi + 1e-9)
        assert 0 <= k <= n


def test_moving_fusion_recovers_a_line_and_reads_it_now():
    times = [0.0, 0.1, 0.2, 0.3, 0.4]
    pts = [(1.0 + 10.0 * t, -2.0, 500.0 - 30.0 * t) for t in times]
    xyz, n = fuse_points_moving(pts, [1.0] * 5, times, 0.5, outlier_mm=6.0)
    assert n == 5 and xyz == pytest.approx((6.0, -2.0, 485.0))


def test_moving_fusion_leaves_out_outliers_and_copes_with_one_instant():
    times = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    pts = [(0.0, 0.0, 500.0 - t) for t in times]
    pts[2] = (0.0, 0.0, 520.0)                          # a background reading mid-way
    xyz, n = fuse_points_moving(pts, [1.0] * 6, times, 5.0, outlier_mm=6.0)
    assert n == 5 and xyz == pytest.approx((0.0, 0.0, 495.0))
    # All at one time: no slope, the weighted mean.
    xyz, n = fuse_points_moving([(0.0, 0.0, 500.0), (0.0, 0.0, 502.0)], [1.0, 1.0], [1.0, 1.0], 1.0, outlier_mm=6.0)
    assert n == 2 and xyz == pytest.approx((0.0, 0.0, 501.0))
    assert fuse_points_moving([(1.0, 2.0, 3.0)], [1.0], [0.0], 7.0, outlier_mm=6.0) == ((1.0, 2.0, 3.0), 1)
    with pytest.raises(ValueError, match="a time per point"):
        fuse_points_moving([(1.0, 2.0, 3.0)], [1.0], [], 0.0, outlier_mm=6.0)


@pytest.mark.parametrize(("a", "b", "iou"), [
    ((0, 0, 10, 10), (0, 0, 10, 10), 1.0),            # the same box
    ((0, 0, 10, 10), (5, 0, 15, 10), 1.0 / 3.0),      # half overlap
    ((0, 0, 10, 10), (10, 0, 20, 10), 0.0),           # touching edges only
    ((0, 0, 10, 10), (2, 2, 2, 8), 0.0),              # an empty box
])
def test_box_iou_table(a, b, iou):
    assert box_iou(a, b) == pytest.approx(iou)
    assert box_iou(b, a) == pytest.approx(iou)


def test_pair_cost_gates_on_distance_when_both_have_points():
    near = pair_cost((0.0, 0.0, 500.0), BOX, (0.0, 0.0, 510.0), BOX, **GATES)
    assert near == pytest.approx(10.0 / 25.0)
    # Beyond the gate: allowed on a good box overlap only, and dearer than any pair within it.
    assert pair_cost((0.0, 0.0, 500.0), BOX, (0.0, 0.0, 530.0), BOX, **GATES) == pytest.approx(2.0)
    far_box = (300.0, 300.0, 320.0, 360.0)
    assert pair_cost((0.0, 0.0, 500.0), BOX, (0.0, 0.0, 530.0), far_box, **GATES) == REFUSED
    # Far apart on the image but near in 3-D (the camera moved): still allowed, at a higher cost.
    moved = pair_cost((0.0, 0.0, 500.0), BOX, (0.0, 0.0, 510.0), (300.0, 300.0, 320.0, 360.0), **GATES)
    assert moved == pytest.approx(near + 0.5)


def test_pair_cost_falls_back_to_iou_without_a_point():
    half = (110.0, 100.0, 130.0, 160.0)
    assert pair_cost(None, BOX, (0.0, 0.0, 500.0), half, **GATES) == pytest.approx(1.0 + 1.0 - 1.0 / 3.0)
    assert pair_cost((0.0, 0.0, 500.0), BOX, None, BOX, **GATES) == pytest.approx(1.0)
    assert pair_cost(None, BOX, None, (200.0, 100.0, 220.0, 160.0), **GATES) == REFUSED


def test_assign_finds_the_optimum_and_never_forces_a_refused_pair():
    m = [(0.0, 0.0, 500.0), (100.0, 0.0, 500.0), (500.0, 0.0, 500.0)]
    t = [(98.0, 0.0, 500.0), (1.0, 0.0, 500.0)]
    pairs = assign(m, [BOX] * 3, t, [BOX] * 2, **GATES)
    assert sorted(pairs) == [(0, 1), (1, 0)]          # the third is gated out of both
    assert assign([], [], t, [BOX] * 2, **GATES) == []
    assert assign(m, [BOX] * 3, [], [], **GATES) == []


def test_assign_prefers_the_global_optimum_to_a_greedy_one():
    # Greedy would give measurement 0 to track 0 (4 mm) and leave measurement 1 beyond the gate.
    m = [(0.0, 0.0, 500.0), (-20.0, 0.0, 500.0)]
    t = [(-4.0, 0.0, 500.0), (20.0, 0.0, 500.0)]
    assert sorted(assign(m, [BOX] * 2, t, [BOX] * 2, **GATES)) == [(0, 1), (1, 0)]
    assert math.dist(m[0], t[1]) <= 25.0 and math.dist(m[1], t[0]) <= 25.0


def test_assign_agrees_with_the_solver_on_random_scenes():
    # The solver-free path for conflict-free frames must give what the solver gives.
    from scipy.optimize import linear_sum_assignment

    rng = np.random.default_rng(11)
    for _ in range(300):
        n_m, n_t = int(rng.integers(0, 5)), int(rng.integers(0, 5))
        spread = float(rng.choice([30.0, 300.0]))       # crowded (conflicts) or far apart
        m = [tuple(rng.normal(0.0, spread, 3) + (0, 0, 600)) if rng.random() > 0.2 else None for _ in range(n_m)]
        t = [tuple(rng.normal(0.0, spread, 3) + (0, 0, 600)) for _ in range(n_t)]
        mb = [(float(x), 0.0, float(x) + 20.0, 60.0) for x in rng.uniform(0, 100, n_m)]
        tb = [(float(x), 0.0, float(x) + 20.0, 60.0) for x in rng.uniform(0, 100, n_t)]
        got = assign(m, mb, t, tb, **GATES)
        if not n_m or not n_t:
            assert got == []
            continue
        cost = np.array([[pair_cost(a, ab, b, bb, **GATES) for b, bb in zip(t, tb, strict=True)]
                         for a, ab in zip(m, mb, strict=True)])
        rows, cols = linear_sum_assignment(cost)
        ref = [(int(r), int(c)) for r, c in zip(rows, cols, strict=True) if cost[r, c] < REFUSED]
        assert len(got) == len(ref)
        assert sum(cost[r, c] for r, c in got) == pytest.approx(sum(cost[r, c] for r, c in ref))

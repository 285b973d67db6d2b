"""Secondary extraction (paper section 2.3.7) and the calibration of k (section 3.3, Table 5)."""

from __future__ import annotations

import numpy as np
import pytest

from edge.picking.depth import (
    TOO_THIN,
    along_stem_depth,
    calibrate_k,
    d1_estimate,
    point_depth,
    secondary_extraction,
    surface_depth,
    valid_depths,
)

# Paper Table 5: original depth D and mean depth D1 of ten stems with complete depth, mm.
TABLE5_D = [526.32, 472.83, 589.73, 610.52, 565.33, 723.46, 534.65, 582.76, 631.78, 574.39]
TABLE5_D1 = [306.73, 298.36, 341.84, 405.79, 364.91, 477.90, 321.50, 351.02, 425.69, 361.25]
TABLE5_DIFF = [219.59, 174.47, 247.89, 204.73, 200.42, 245.56, 213.15, 231.74, 206.09, 213.14]
WINDOW = (400, 1000)


def test_table5_arithmetic():
    assert np.allclose(np.abs(np.subtract(TABLE5_D1, TABLE5_D)), TABLE5_DIFF, atol=0.005)
    mean = calibrate_k(TABLE5_D, TABLE5_D1, rule="mean")
    assert round(mean["mean_mm"], 2) == 215.68 and mean["k_mm"] == 215.68
    assert round(mean["min_mm"], 2) == 174.47 and round(mean["max_mm"], 2) == 247.89
    assert calibrate_k(TABLE5_D, TABLE5_D1, rule="max")["k_mm"] == 247.89
    assert mean["n"] == 10


def test_table5_stems_take_d1_with_the_papers_k():
    # Every Table 5 stem differs by more than k = 215.68 except those at or below it.
    sources = [secondary_extraction(d, np.array([d1]), k_mm=215.68, window_mm=(0, 1000)).source
               for d, d1 in zip(TABLE5_D, TABLE5_D1, strict=True)]
    assert sources == ["D1" if diff > 215.68 else "D" for diff in TABLE5_DIFF]


@pytest.mark.parametrize("d, n1, expected_source, expected_depth", [
    (600.0, [598.0, 602.0], "D", 600.0),            # D agrees with D1: D
    (900.0, [600.0, 610.0], "D1", 605.0),           # D 295 mm behind D1 (> k): D1
    (0.0, [600.0, 610.0], "D1", 605.0),             # D is a hole: D1
    (1200.0, [990.0, 996.0], "D1", 993.0),          # D outside the window, though |D1 - D| < k: D1
    (350.0, [420.0, 430.0], "D1", 425.0),           # D nearer than the window: D1
    (650.0, [], "D", 650.0),                        # no valid depth under the mask: D alone
])
def test_secondary_extraction_rule(d, n1, expected_source, expected_depth):
    r = secondary_extraction(d, np.array(n1, np.float32), k_mm=215.68, window_mm=WINDOW)
    assert r.source == expected_source and r.depth_mm == pytest.approx(expected_depth)
    assert r.reason == ""


def test_no_valid_depth_gives_no_depth_and_a_reason():
    r = secondary_extraction(0.0, np.array([], np.float32), k_mm=215.68, window_mm=WINDOW)
    assert r.depth_mm is None and r.source is None and "no valid depth" in r.reason


def test_d_behind_rule_catches_a_near_background_the_k_rule_keeps():
    n1 = np.array([600.0, 601.0, 599.0])
    paper = secondary_extraction(640.0, n1, k_mm=215.68, window_mm=WINDOW)
    strict = secondary_extraction(640.0, n1, k_mm=215.68, window_mm=WINDOW, d_behind_mm=3.0)
    assert paper.source == "D" and strict.source == "D1" and strict.depth_mm == pytest.approx(600.0)
    # A D nearer than D1 is never "seen through".
    assert secondary_extraction(590.0, n1, k_mm=215.68, window_mm=WINDOW, d_behind_mm=3.0).source == "D"


@pytest.mark.parametrize("kw, match", [
    ({"k_mm": 0.0}, "k_mm"),
    ({"k_mm": 10.0, "d1_statistic": "mode"}, "'mode'"),
])
def test_secondary_extraction_rejects(kw, match):
    with pytest.raises(ValueError, match=match):
        secondary_extraction(600.0, np.array([600.0]), window_mm=WINDOW, **kw)


def test_valid_depths_keep_the_window_under_the_mask():
    d = np.array([[0, 399, 400], [1000, 1001, 700]], np.uint16)
    m = np.array([[1, 1, 1], [1, 1, 0]], bool)
    assert valid_depths(d, m, WINDOW).tolist() == [400.0, 1000.0]
    with pytest.raises(ValueError, match="same shape"):
        valid_depths(d, m[:1], WINDOW)


def test_d1_statistics():
    z = np.array([600.0, 602.0, 604.0, 900.0])
    assert d1_estimate(z) == pytest.approx(676.5)
    assert d1_estimate(z, statistic="median") == pytest.approx(603.0)
    assert d1_estimate(np.array([])) is None
    with pytest.raises(ValueError, match="s_px"):
        d1_estimate(z, statistic="surface")


def test_surface_depth_follows_a_leaning_stem_and_drops_what_is_behind():
    s = np.arange(-10.0, 11.0)
    z = 700.0 + 0.8 * s                        # the stem leans towards the camera
    rng = np.random.default_rng(0)
    seen_through = rng.random(s.size) < 0.6
    z_obs = np.where(seen_through, z + rng.uniform(15, 300, s.size), z)
    assert surface_depth(z_obs, s) == pytest.approx(700.0, abs=0.05)
    # The plain mean is pulled far behind.
    assert np.mean(z_obs) > 720


def test_surface_depth_with_one_point_or_no_spread():
    assert surface_depth(np.array([612.0]), np.array([3.0])) == 612.0
    assert surface_depth(np.array([600.0, 604.0]), np.array([0.0, 0.0])) == pytest.approx(602.0)


def test_calibrate_k_rejects():
    with pytest.raises(ValueError, match="rule"):
        calibrate_k([1.0], [2.0], rule="median")
    with pytest.raises(ValueError, match="non-empty"):
        calibrate_k([], [], rule="mean")
    with pytest.raises(ValueError, match="equal-length"):
        calibrate_k([1.0, 2.0], [2.0], rule="mean")


def test_depths_near_the_point_can_keep_d_against_an_unsupported_d1():
    n1 = np.array([560.0] * 20 + [600.0] * 10)                # D1 fitted between two surfaces
    d1 = d1_estimate(n1)
    near_d = np.array([600.0, 601.0, 599.0, 640.0])           # near the point: the stem, and one see-through
    kw = dict(k_mm=215.68, window_mm=WINDOW, d_behind_mm=3.0)
    assert secondary_extraction(600.0, n1, **kw).source == "D1"
    kept = secondary_extraction(600.0, n1, near_mm=near_d, **kw)
    assert kept.source == "D" and kept.depth_mm == 600.0 and kept.d1_mm == pytest.approx(d1)
    # One depth near the point agreeing with D1, or too few agreeing with D: D1 as before.
    assert secondary_extraction(600.0, n1, near_mm=np.append(near_d, d1 + 1.5), **kw).source == "D1"
    assert secondary_extraction(600.0, n1, near_mm=np.array([600.0, 601.0]), **kw).source == "D1"
    # Without d_behind_mm the support is never asked.
    assert secondary_extraction(600.0, n1, k_mm=215.68, window_mm=WINDOW, near_mm=near_d).source == "D"


def test_a_d_that_shows_beside_the_stem_too_is_not_kept_by_the_support_check():
    n1 = np.array([560.0] * 20 + [600.0] * 10)
    near_d = np.array([600.0, 601.0, 599.0, 640.0])
    kw = dict(k_mm=215.68, window_mm=WINDOW, d_behind_mm=3.0, near_mm=near_d)
    # Two depths beside the stem agree with D: D is the background read through it.
    seen = secondary_extraction(600.0, n1, beside_mm=np.array([600.5, 599.0, 700.0]), **kw)
    assert seen.source == "D1" and seen.depth_mm == pytest.approx(d1_estimate(n1))
    # One agreeing depth beside (a flying pixel, say), or the surface beside at another depth: D kept.
    assert secondary_extraction(600.0, n1, beside_mm=np.array([600.5, 700.0]), **kw).source == "D"
    assert secondary_extraction(600.0, n1, beside_mm=np.array([700.0] * 5), **kw).source == "D"
    assert secondary_extraction(600.0, n1, beside_mm=np.array([]), **kw).source == "D"


def test_point_depth_reads_beside_the_stem_only_near_the_point():
    # A stem (columns 3-5) at 600 mm, its rows 16-24 around the point (row 20) reading the
    # background at 640 mm through it; the background beside the stem is at 640 mm.
    depth = np.full((41, 9), 640, np.uint16)
    depth[:, 3:6] = 600
    depth[16:25, 3:6] = 640
    mask = np.zeros((41, 9), bool)
    mask[:, 3:6] = True
    kw = dict(direction=(0.0, 1.0), k_mm=215.68, window_mm=WINDOW, d1_statistic="surface",
              d_behind_mm=3.0, support_px=4)
    ring = dict(piece_mask=mask, beside_ring_px=(2, 3))                   # columns 0-1 and 7-8
    assert point_depth(depth, mask, 4, 20, **kw).source == "D"          # the support check alone keeps 640
    seen = point_depth(depth, mask, 4, 20, **ring, **kw)
    assert seen.source == "D1" and seen.depth_mm == 600.0
    # The same surface beside the stem, but only away from the point: D kept.
    depth[10:31, [0, 1, 7, 8]] = 700
    assert point_depth(depth, mask, 4, 20, **ring, **kw).source == "D"


def test_along_stem_depth_follows_a_curving_stem_where_one_line_cannot():
    # A stem bending away in depth on one side of the point: one global line is
    # pulled by the far end, the local fit is not.
    s = np.arange(-30.0, 31.0)
    z = 600.0 + np.where(s > 0, 0.03 * s * s, 0.0)
    z[::4] += 120.0                                   # the background read through
    local, kept = along_stem_depth(z, s)
    assert abs(local - 600.0) < 0.6
    assert abs(surface_depth(z, s) - 600.0) > abs(local - 600.0)
    stem = np.arange(s.size) % 4 != 0
    assert not kept[::4].any() and kept[stem & (s <= 0)].all()


def test_along_stem_depth_clips_to_the_depths_it_kept():
    s = np.array([10.0, 11.0, 12.0, 13.0])
    z = np.array([610.0, 611.0, 612.0, 613.0])       # only far from the point: no extrapolation
    local, kept = along_stem_depth(z, s)
    assert 610.0 <= local <= 613.0 and kept.all()


def _stem_roi(valid_rows):
    depth = np.zeros((41, 9), np.uint16)
    mask = np.zeros((41, 9), bool)
    mask[:, 3:6] = True
    for r in valid_rows:
        depth[r, 3:6] = 640
    return depth, mask


def test_trust_says_when_the_stem_depth_near_the_point_is_too_thin():
    # The point (row 20) is a hole; the stem has depth only at its top end.
    depth, mask = _stem_roi(range(0, 6))
    kw = dict(direction=(0.0, 1.0), k_mm=215.68, window_mm=(400, 1000), d1_statistic="surface")
    plain = point_depth(depth, mask, 4, 20, **kw)
    assert plain.source == "D1" and plain.depth_mm == 640.0       # the paper's rule takes it
    flagged = point_depth(depth, mask, 4, 20, trust_px=8, **kw)
    assert flagged.depth_mm is None and flagged.source is None
    assert flagged.reason.startswith(TOO_THIN) and flagged.d1_mm == 640.0
    # Depth on both sides of the point, within reach: trusted.
    depth, mask = _stem_roi([14, 15, 16, 24, 25, 26])
    ok = point_depth(depth, mask, 4, 20, trust_px=8, **kw)
    assert ok.source == "D1" and ok.depth_mm == 640.0
    # A valid D at the point needs no trust: the check is on D1 only.
    depth, mask = _stem_roi([20])
    assert point_depth(depth, mask, 4, 20, trust_px=8, **kw).source == "D"


def test_along_stem_is_a_d1_statistic():
    depth, mask = _stem_roi([14, 15, 16, 24, 25, 26])
    r = point_depth(depth, mask, 4, 20, direction=(0.0, 1.0), k_mm=215.68, window_mm=(400, 1000),
                    d1_statistic="along_stem")
    assert r.source == "D1" and r.depth_mm == 640.0
    with pytest.raises(ValueError, match="along_stem"):
        d1_estimate(np.array([600.0]), statistic="along_stem")

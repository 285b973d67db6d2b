"""Erosion (Eq. 2), Zhang-Suen thinning, 2x2-block removal, endpoints and spur pruning."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from edge.picking import morphology as mo

skimage_morphology = pytest.importorskip("skimage.morphology")


def has_block(img) -> bool:
    s = np.asarray(img, bool)
    if s.shape[0] < 2 or s.shape[1] < 2:
        return False
    return bool((s[:-1, :-1] & s[1:, :-1] & s[:-1, 1:] & s[1:, 1:]).any())


def random_masks(n: int, seed: int):
    """Random masks of every kind the tests need: noise, blobs, opened noise, thin lines."""
    rng = np.random.default_rng(seed)
    for i in range(n):
        h, w = (int(v) for v in rng.integers(1, 40, 2))
        m = rng.random((h, w)) < rng.uniform(0.15, 0.9)
        kind = i % 4
        if kind == 1:
            m = cv2.dilate(m.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
        elif kind == 2:
            m = cv2.morphologyEx(m.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)) > 0
        elif kind == 3:
            m = np.zeros((h + 20, w + 20), np.uint8)
            for _ in range(3):
                p = tuple(int(v) for v in rng.integers(0, [w + 20, h + 20]))
                q = tuple(int(v) for v in rng.integers(0, [w + 20, h + 20]))
                cv2.line(m, p, q, 1, int(rng.integers(1, 9)))
            m = m > 0
        yield m


def stem_like_masks(n: int, seed: int):
    """Curved thick strokes and ellipses, the shapes a stem mask has."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        h, w = (int(v) for v in rng.integers(15, 90, 2))
        m = np.zeros((h, w), np.uint8)
        t = np.linspace(0, 1, 12)[:, None]
        p0, p1, p2 = (rng.uniform([0, 0], [w, h]) for _ in range(3))
        pts = ((1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t ** 2 * p2).astype(np.int32)
        cv2.polylines(m, [pts], False, 1, int(rng.integers(1, 9)))
        if rng.random() < 0.5:
            centre = tuple(int(v) for v in rng.uniform([0, 0], [w, h]))
            axes = tuple(int(v) for v in rng.integers(2, 12, 2))
            cv2.ellipse(m, centre, axes, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        yield m > 0


# --- neighbourhood code and tables ------------------------------------------------

def test_neighbour_code_equals_the_explicit_sum():
    rng = np.random.default_rng(1)
    img = (rng.random((13, 17)) < 0.5).astype(np.uint8)
    p = np.pad(img, 1)
    manual = (p[:-2, :-2] * 1 + p[:-2, 1:-1] * 2 + p[:-2, 2:] * 4 + p[1:-1, 2:] * 8
              + p[2:, 2:] * 16 + p[2:, 1:-1] * 32 + p[2:, :-2] * 64 + p[1:-1, :-2] * 128)
    assert np.array_equal(mo.neighbour_code(img), manual)


def test_zhang84_table_follows_the_papers_conditions():
    t = mo._zhang84_table()
    NW, N, NE, E, SE, S, SW, W = 1, 2, 4, 8, 16, 32, 64, 128
    # The first sub-iteration takes south and east boundary pixels, the second north and west ones.
    assert t[W + NW + N + NE + E] == 1        # on a south edge (S empty)
    assert t[W + SW + S + SE + E] == 2        # on a north edge (N empty)
    assert t[N + NE + E + SE + S] == 2        # on a west edge
    assert t[N + NW + W + SW + S] == 1        # on an east edge
    assert t[E + SE + S] == 3                 # a north-west corner goes in either
    # An endpoint (B = 1), an interior pixel (B = 8) and a line's middle (A = 2) stay.
    assert t[N] == 0 and t[255] == 0 and t[N + S] == 0


def test_simple_pixel_table_matches_yokoi_connectivity_number():
    # Yokoi's 8-connectivity number N8 = sum over k in {0,2,4,6} of x'_k - x'_k x'_{k+1} x'_{k+2}
    # with x' = 1 - x around the ring E, NE, N, NW, W, SW, S, SE; simple iff N8 == 1.
    bit = {"NW": 0, "N": 1, "NE": 2, "E": 3, "SE": 4, "S": 5, "SW": 6, "W": 7}
    ring = ["E", "NE", "N", "NW", "W", "SW", "S", "SE"]
    for code in range(256):
        x = [(code >> bit[name]) & 1 for name in ring]
        xb = [1 - v for v in x]
        n8 = sum(xb[k] - xb[k] * xb[(k + 1) % 8] * xb[(k + 2) % 8] for k in (0, 2, 4, 6))
        assert mo._is_simple(code) == (n8 == 1), code


# --- erosion (Eq. 2) -----------------------------------------------------------------

def test_erode_golden():
    m = np.zeros((7, 7), bool)
    m[1:6, 1:6] = True
    m[0, 3] = True                       # a burr
    out = mo.erode(m, kernel_px=3)
    expected = np.zeros((7, 7), bool)
    expected[2:5, 2:5] = True
    assert np.array_equal(out, expected)


def test_erode_treats_outside_as_background_and_kernel_one_is_identity():
    m = np.ones((5, 5), bool)
    assert mo.erode(m, kernel_px=3).sum() == 9
    assert np.array_equal(mo.erode(m, kernel_px=1), m)


@pytest.mark.parametrize("kernel", [0, 2, -3])
def test_erode_rejects_even_or_non_positive_kernels(kernel):
    with pytest.raises(ValueError, match="kernel_px"):
        mo.erode(np.ones((3, 3), bool), kernel_px=kernel)


# --- thinning: edge cases, golden, equality with skimage ------------------------------

@pytest.mark.parametrize("fn", [mo.thin, mo.skeletonize, mo.endpoints, mo.remove_blocks,
                                lambda m: mo.prune_spurs(m, length_px=3),
                                lambda m: mo.erode(m, kernel_px=3)])
def test_empty_input_gives_empty_output(fn):
    out = fn(np.zeros((6, 9), bool))
    assert out.shape == (6, 9) and out.dtype == bool and not out.any()


def test_one_pixel_stays():
    m = np.zeros((5, 5), bool)
    m[2, 2] = True
    assert np.array_equal(mo.thin(m), m)
    assert np.array_equal(mo.skeletonize(m, prune_px=5), m)
    assert not mo.endpoints(m).any()          # no neighbour: not an endpoint by the paper's rule


@pytest.mark.parametrize("shape", [(1, 1), (1, 7), (7, 1), (2, 2), (9, 9), (6, 15)])
def test_all_foreground_matches_skimage(shape):
    m = np.ones(shape, bool)
    assert np.array_equal(mo.thin(m), skimage_morphology.skeletonize(m, method="zhang"))
    assert mo.thin(m).any()


@pytest.mark.parametrize("fn", [mo.thin, mo.skeletonize, mo.endpoints, mo.remove_blocks, mo.erode,
                                lambda m: mo.prune_spurs(m, length_px=2)])
@pytest.mark.parametrize("bad", [np.zeros(5, bool), np.zeros((3, 3, 3), bool)])
def test_wrong_ndim_is_refused(fn, bad):
    with pytest.raises(ValueError, match="2-D"):
        fn(bad)


def test_unknown_method_is_named_in_the_error():
    with pytest.raises(ValueError, match="'lee'"):
        mo.thin(np.ones((3, 3), bool), method="lee")


def test_golden_skeleton_of_a_bar():
    m = np.zeros((7, 12), bool)
    m[2:5, 1:11] = True
    expected = np.zeros((7, 12), bool)
    expected[3, 1:9] = True                   # skimage's table leaves the bar's ends asymmetric
    expected[2, 9] = True
    got = mo.thin(m)
    assert np.array_equal(got, skimage_morphology.skeletonize(m, method="zhang"))
    assert np.array_equal(got, expected)


def test_thin_equals_skimage_zhang_on_random_masks():
    for m in random_masks(400, seed=7):
        assert np.array_equal(mo.thin(m), skimage_morphology.skeletonize(m, method="zhang")), m.astype(int)


def test_thin_equals_skimage_zhang_on_stem_like_masks():
    for m in stem_like_masks(150, seed=8):
        assert np.array_equal(mo.thin(m), skimage_morphology.skeletonize(m, method="zhang"))


def test_thin_equals_skimage_on_the_stem_masks_of_synthetic_scenes(sim_scenes):
    n = 0
    for scene in sim_scenes:
        for stem in scene.labelled:
            rows, cols = np.nonzero(stem.mask)
            m = stem.mask[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
            assert np.array_equal(mo.thin(m), skimage_morphology.skeletonize(m, method="zhang"))
            n += 1
    assert n >= 20


def test_zhang84_differs_from_skimage_where_documented():
    # [Zha84]'s conditions erase a 2x2 square completely (a known flaw of the paper's
    # table); skimage's table keeps two pixels of it.
    sq = np.zeros((4, 4), bool)
    sq[1:3, 1:3] = True
    assert not mo.thin(sq, method="zhang84").any()
    assert mo.thin(sq, method="skimage").sum() == 2


# --- 2x2 blocks, endpoints, pruning ---------------------------------------------------

def test_skimage_thinning_can_leave_a_2x2_block_and_remove_blocks_clears_it():
    # Two one-pixel holes side by side: the thinned ring keeps a block (skimage #8180).
    m = np.array([[1, 1, 1], [1, 0, 1], [1, 1, 1], [1, 1, 1], [1, 0, 1], [1, 1, 0]], bool)
    t = mo.thin(m)
    assert has_block(t)
    cleaned = mo.remove_blocks(t)
    assert not has_block(cleaned)
    assert not (cleaned & ~t).any()
    n_before = cv2.connectedComponents(t.astype(np.uint8), connectivity=8)[0]
    n_after = cv2.connectedComponents(cleaned.astype(np.uint8), connectivity=8)[0]
    assert n_after == n_before


def test_remove_blocks_breaks_a_crossing_of_two_diagonal_lines():
    # An X through a 2x2 block has no simple pixel; one pixel still has to go.
    m = np.zeros((8, 8), bool)
    for i in range(8):
        m[i, i] = True
        m[i, 7 - i] = True
    assert has_block(m)
    out = mo.remove_blocks(m)
    assert not has_block(out) and (m.sum() - out.sum()) == 1


@settings(max_examples=150, deadline=None)
@given(arrays(np.bool_, st.tuples(st.integers(1, 24), st.integers(1, 24))))
def test_skeleton_never_holds_a_2x2_block(mask):
    sk = mo.skeletonize(mask, prune_px=3)
    assert not has_block(sk)
    assert not (sk & ~mask).any()             # thinning only ever deletes


@settings(max_examples=100, deadline=None)
@given(arrays(np.bool_, st.tuples(st.integers(1, 20), st.integers(1, 20))))
def test_thinning_is_idempotent(mask):
    once = mo.thin(mask)
    assert np.array_equal(mo.thin(once), once)


def test_endpoints_golden():
    s = np.zeros((5, 7), bool)
    s[2, 1:6] = True
    s[0:2, 3] = True                          # a two-pixel branch up from the middle
    # (1, 3) touches three pixels, so only the tip (0, 3) of the branch is an endpoint.
    assert sorted(map(tuple, np.argwhere(mo.endpoints(s)).tolist())) == [(0, 3), (2, 1), (2, 5)]


def test_prune_removes_a_short_spur_and_keeps_the_stem():
    s = np.zeros((21, 9), bool)
    s[:, 4] = True                            # the stem
    s[10, 5:8] = True                         # a 3-pixel spur off its middle
    out = mo.prune_spurs(s, length_px=5)
    assert out[:, 4].all()
    assert not out[10, 6:8].any()
    assert out.sum() <= 22


def test_prune_keeps_long_branches_and_whole_short_segments():
    s = np.zeros((21, 15), bool)
    s[:, 4] = True
    s[10, 5:13] = True                        # an 8-pixel branch: not a spur at length 5
    s[2, 9:12] = True                         # a separate 3-pixel segment: no junction, kept
    out = mo.prune_spurs(s, length_px=5)
    assert out[10, 5:13].all() and out[2, 9:12].all() and out[:, 4].all()


def test_prune_length_zero_is_a_no_op_and_negative_is_refused():
    s = np.zeros((9, 9), bool)
    s[:, 4] = True
    s[4, 5] = True
    assert np.array_equal(mo.prune_spurs(s, length_px=0), s)
    with pytest.raises(ValueError, match="length_px"):
        mo.prune_spurs(s, length_px=-1)


def test_skeletonize_accepts_a_replacement_thinning():
    m = np.zeros((9, 9), bool)
    m[1:8, 3:6] = True
    ref = mo.skeletonize(m, thin_fn=lambda x: skimage_morphology.skeletonize(x, method="zhang"))
    assert np.array_equal(ref, mo.skeletonize(m))

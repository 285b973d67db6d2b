"""The learned stem ranker: its inputs, the candidates it sees, its card checks, its choices."""

from __future__ import annotations

import json
import math
import shutil

import cv2
import numpy as np
import pytest

from edge.errors import ModelError
from edge.picking.ranker import (
    DEPTH_CLIP,
    DEPTH_SCALE_MM,
    IN_CHANNELS,
    N_SCALARS,
    PATCH_PX,
    StemRanker,
    choose_stem,
    load_ranker,
    piece_inputs,
    ranker_path,
)
from edge.picking.segment import segment
from edge.picking.stem import _piece_scores, candidate_pieces


@pytest.fixture(scope="module")
def shipped():
    return load_ranker("shipped")


@pytest.fixture
def ranker_copy(tmp_path, shipped):
    """The shipped model and card copied to tmp_path, to be altered."""
    dst = tmp_path / "r.onnx"
    shutil.copy(shipped.path, dst)
    shutil.copy(shipped.path.with_name("stem_ranker.card.json"), tmp_path / "r.card.json")
    return dst


def _stem_roi(seed=0):
    """A 30x20 ROI: a dark-green diagonal stem across a lighter leaf and a vertical vine."""
    rng = np.random.default_rng(seed)
    roi = np.full((30, 20, 3), (60, 140, 80), np.uint8)
    cv2.line(roi, (2, 0), (2, 29), (40, 100, 60), 2)            # the vine, off the centre
    cv2.line(roi, (16, 0), (4, 29), (40, 100, 60), 2)           # the stem, through the centre
    return np.clip(roi + rng.normal(0, 2, roi.shape), 0, 255).astype(np.uint8)


def test_piece_inputs_centre_the_colour_and_average_the_mask():
    roi = np.zeros((12, 8, 3), np.uint8)
    roi[:, :4] = (0, 0, 255)
    masks = np.zeros((2, 12, 8), bool)
    masks[0, :, :4] = True
    x, s = piece_inputs(roi, np.zeros((12, 8), np.uint16), (0, 0, 8, 12), masks, np.array([0.9, 0.1]),
                        np.array([0, 3]))
    assert x.shape == (2, IN_CHANNELS, PATCH_PX, PATCH_PX) and x.dtype == np.float32
    assert np.allclose(x[:, :3].mean(axis=(2, 3)), 0.0, atol=1e-5)      # the box's mean is removed
    assert np.array_equal(x[0, :3], x[1, :3])                           # one image, two masks
    assert math.isclose(float(x[0, 3].mean()), 0.5, abs_tol=1e-6) and not x[1, 3].any()
    assert np.allclose(s, [[0.9, 0.0, 0.0], [0.1, 1 / 12, 3 / 4]])


def test_piece_inputs_use_only_the_box():
    roi = np.zeros((20, 20, 3), np.uint8)
    roi[:5] = 255                                   # outside the box: must not count
    masks = np.ones((1, 10, 10), bool)
    depth = np.full((20, 20), 600, np.uint16)
    depth[:5] = 900
    x, _ = piece_inputs(roi, depth, (5, 8, 15, 18), masks, np.array([0.5]), np.array([0]))
    assert not x[0, :3].any() and not x[0, 5].any()
    assert np.all(x[0, 4] == 1.0)


def test_piece_inputs_refuse_masks_of_another_size():
    with pytest.raises(ValueError, match="box's size"):
        piece_inputs(np.zeros((10, 10, 3), np.uint8), np.zeros((10, 10), np.uint16), (0, 0, 10, 10),
                     np.ones((1, 9, 10), bool), np.array([0.0]), np.array([0]))
    with pytest.raises(ValueError, match="ROI's size"):
        piece_inputs(np.zeros((10, 10, 3), np.uint8), np.zeros((10, 9), np.uint16), (0, 0, 10, 10),
                     np.ones((1, 10, 10), bool), np.array([0.0]), np.array([0]))


def test_piece_inputs_give_depth_relative_to_the_box_median_where_valid():
    roi = np.zeros((PATCH_PX, PATCH_PX, 3), np.uint8)                  # the patch's own size: no resampling
    depth = np.full((PATCH_PX, PATCH_PX), 800, np.uint16)
    depth[:, :4] = 0                                  # a hole
    depth[:, 4:8] = 650                               # 150 mm in front of the median: clipped at -3
    depth[:, 8:12] = 300                              # nearer than the window: invalid
    depth[:, 12:14] = 2000                            # beyond it: invalid
    box = (0, 0, PATCH_PX, PATCH_PX)
    x, _ = piece_inputs(roi, depth, box, np.ones((1, PATCH_PX, PATCH_PX), bool), np.array([0.0]),
                        np.array([0]), window_mm=(400, 1000))
    valid, rel = x[0, 4], x[0, 5]
    assert np.array_equal(valid[0], [0.0] * 4 + [1.0] * 4 + [0.0] * 6 + [1.0] * 10)
    assert np.allclose(rel[0], [0.0] * 4 + [-DEPTH_CLIP] * 4 + [0.0] * 16)
    depth[:, 4:8] = 790                               # 10 mm in front: -0.2 scales
    x, _ = piece_inputs(roi, depth, box, np.ones((1, PATCH_PX, PATCH_PX), bool), np.array([0.0]),
                        np.array([0]), window_mm=(400, 1000))
    assert np.allclose(x[0, 5, :, 4:8], -10.0 / DEPTH_SCALE_MM)


def test_candidates_are_the_best_pieces_by_shape_score_in_order():
    roi = _stem_roi()
    seg = segment(roi, k_max=4)
    box = (0, 0, 20, 30)
    cands = candidate_pieces(seg, box, 14.5, 9.5, top_n=3)
    score, layer, label, comp, columns_of = _piece_scores(seg.all_labels(), 4, box, 14.5, 9.5, 4)
    best = np.sort(score[np.isfinite(score)])[::-1][:3]
    assert np.allclose(cands.score, best)
    assert cands.masks.shape == (len(best), 30, 20)
    for mask, lay, lab in zip(cands.masks, cands.layer, cands.label, strict=True):
        assert np.all(seg.all_labels()[lay][mask] == lab)            # a piece is of one cluster
        n, _ = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
        assert n == 2                                                 # and one 8-connected piece


def test_a_single_colour_roi_has_no_candidates():
    seg = segment(np.full((10, 10, 3), 90, np.uint8))
    assert candidate_pieces(seg, (0, 0, 10, 10), 4.5, 4.5, top_n=6) is None


def test_shipped_ranker_loads_with_its_card(shipped):
    assert shipped.card.patch_px == PATCH_PX and 1 <= shipped.top_n <= 12
    assert shipped.card.metrics["val_top1"] > shipped.card.metrics["val_top1_shape_score"]
    assert load_ranker("shipped") is shipped                          # loaded once per process
    assert load_ranker(None) is None and ranker_path(None) is None


def test_choose_stem_returns_one_of_the_candidates(shipped):
    roi = _stem_roi()
    seg = segment(roi, k_max=4)
    choice = choose_stem(seg, roi, np.full((30, 20), 600, np.uint16), (0, 0, 20, 30), 14.5, 9.5, shipped)
    cands = candidate_pieces(seg, (0, 0, 20, 30), 14.5, 9.5, top_n=shipped.top_n)
    assert any(np.array_equal(choice.mask, m) for m in cands.masks)
    assert choice.k_fallback == (choice.k != seg.clustering.k)


def test_a_missing_ranker_is_a_clear_error(tmp_path):
    with pytest.raises(ModelError, match="does not exist.*train-ranker"):
        StemRanker(tmp_path / "nope.onnx")


def test_a_ranker_without_its_card_is_refused(ranker_copy):
    ranker_copy.with_name("r.card.json").unlink()
    with pytest.raises(ModelError, match="has no card"):
        StemRanker(ranker_copy)


def test_a_changed_ranker_file_is_refused(ranker_copy):
    data = bytearray(ranker_copy.read_bytes())
    data[-1] ^= 0xFF
    ranker_copy.write_bytes(bytes(data))
    with pytest.raises(ModelError, match="sha256"):
        StemRanker(ranker_copy)


def _write_card(model, **changes):
    """Write the card beside ``model`` again with ``changes``, sealed by the project's writer."""
    from edge.detect.card import write_card
    from edge.picking.ranker import RankerCard

    card = RankerCard.model_validate_json(model.with_name(model.stem + ".card.json").read_text())
    write_card(model, card.model_copy(update=changes))


def _edit_card_by_hand(model, **changes):
    card_file = model.with_name(model.stem + ".card.json")
    raw = json.loads(card_file.read_text())
    raw.update(changes)
    card_file.write_text(json.dumps(raw, indent=2))


@pytest.mark.parametrize(("field", "value", "match"), [
    ("features_version", 99, "features v99"),
    ("patch_px", 32, "at 32 px"),
])
def test_a_card_for_other_features_is_refused(ranker_copy, field, value, match):
    _write_card(ranker_copy, **{field: value})
    with pytest.raises(ModelError, match=match):
        StemRanker(ranker_copy)


def test_an_invalid_card_is_refused_in_one_line(ranker_copy):
    _edit_card_by_hand(ranker_copy, top_n=0)
    with pytest.raises(ModelError, match="card .* is invalid: top_n: ") as err:
        StemRanker(ranker_copy)
    assert "\n" not in str(err.value)


# (field, value written by hand): each would change what the ranker does
EDITS = [
    ("top_n", 3),                 # pieces scored per stem
    ("features_version", 99),     # the inputs it was trained on
    ("patch_px", 32),             # the side of the patch it sees
]


@pytest.mark.parametrize("field,value", EDITS, ids=[f for f, _ in EDITS])
def test_a_card_edited_by_hand_is_refused_naming_the_field(ranker_copy, field, value):
    from edge.errors import ModelConfigError

    _edit_card_by_hand(ranker_copy, **{field: value})
    with pytest.raises(ModelConfigError, match=f"was edited after it was written: .*{field}.*train-ranker"):
        StemRanker(ranker_copy)


def test_a_card_written_again_by_the_project_s_writer_is_obeyed(ranker_copy):
    _write_card(ranker_copy, top_n=3)
    assert StemRanker(ranker_copy).top_n == 3


def test_a_file_that_is_not_a_model_is_refused(ranker_copy):
    from edge.artefacts import sha256_of

    ranker_copy.write_bytes(b"not an onnx model")
    _write_card(ranker_copy, sha256=sha256_of(ranker_copy))
    with pytest.raises(ModelError, match="cannot be loaded"):
        StemRanker(ranker_copy)


def test_warm_up_refuses_a_missing_ranker_before_the_first_frame(tmp_path):
    from edge.picking import warm_up

    with pytest.raises(ModelError, match="does not exist"):
        warm_up("lab", stem_ranker=str(tmp_path / "missing.onnx"))


def test_the_ranker_finds_more_stems_than_the_shape_score_on_synthetic_scenes(sim_scenes, shipped):
    """On the package's synthetic stems (seeds from 4000, not trained on), the ranker's
    piece gives a point on the true stem at least as often as the shape score's."""
    from edge.config import parse_config
    from edge.picking import pick_one
    from edge.picking.geometry import check_rigid
    from edge.types import PickStatus

    def on_stem(cfg):
        T = check_rigid(cfg.geometry.T_base_cam)
        hits = n = 0
        for sc in sim_scenes:
            for t in sc.labelled:
                r = pick_one(sc.frame, t.box_xyxy_px, 1.0, cfg.picking, cfg.geometry, T)
                n += 1
                if r.status is PickStatus.OK:
                    rows, cols = np.nonzero(t.mask)
                    hits += np.min(np.hypot(rows - r.uv_px[1], cols - r.uv_px[0])) <= 2.0
        return hits / n

    learned = on_stem(parse_config({"picking": {"stem_map": None}}))
    shape = on_stem(parse_config({"picking": {"stem_map": None, "stem_ranker": None}}))
    assert learned >= shape and learned >= 0.85, (learned, shape)



def test_a_model_giving_non_finite_scores_is_an_error(tmp_path):
    onnx = pytest.importorskip("onnx")
    from onnx import TensorProto, helper

    from edge.detect.card import sha256_of, write_card
    from edge.picking.ranker import FEATURES_VERSION, RankerCard

    # scores = log(-1) * sum(scalars): NaN for every piece.
    graph = helper.make_graph(
        [helper.make_node("ReduceSum", ["scalars", "axes"], ["sum"], keepdims=0),
         helper.make_node("Log", ["minus_one"], ["nan"]),
         helper.make_node("Mul", ["sum", "nan"], ["scores"])],
        "nan_ranker",
        [helper.make_tensor_value_info("patches", TensorProto.FLOAT, ["n", IN_CHANNELS, PATCH_PX, PATCH_PX]),
         helper.make_tensor_value_info("scalars", TensorProto.FLOAT, ["n", N_SCALARS])],
        [helper.make_tensor_value_info("scores", TensorProto.FLOAT, ["n"])],
        [helper.make_tensor("axes", TensorProto.INT64, [1], [1]),
         helper.make_tensor("minus_one", TensorProto.FLOAT, [], [-1.0])])
    path = tmp_path / "nan.onnx"
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)], ir_version=8), path)
    write_card(path, RankerCard(name="nan", features_version=FEATURES_VERSION, patch_px=PATCH_PX, top_n=6,
                                sha256=sha256_of(path)))
    ranker = StemRanker(path)
    with pytest.raises(ModelError, match="finite"):
        ranker.scores(np.zeros((2, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32), np.ones((2, N_SCALARS), np.float32))

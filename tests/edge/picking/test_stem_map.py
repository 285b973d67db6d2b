"""The learned stem map: its input, the mask taken from it, its card checks, its place in the path."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from edge.errors import ModelConfigError, ModelError
from edge.picking.learned import PATCH_PX
from edge.picking.stem_map import (
    IN_CHANNELS,
    StemMap,
    choose_stem_by_map,
    extend_box_rows,
    load_stem_map,
    map_inputs,
    mask_from_map,
    stem_map_path,
)


@pytest.fixture(scope="module")
def shipped():
    return load_stem_map("shipped")


@pytest.fixture
def map_copy(tmp_path, shipped):
    """The shipped model and card copied to tmp_path, to be altered."""
    dst = tmp_path / "m.onnx"
    shutil.copy(shipped.path, dst)
    shutil.copy(shipped.path.with_name("stem_map.card.json"), tmp_path / "m.card.json")
    return dst


def test_map_inputs_are_the_ranker_channels_without_a_mask():
    from edge.picking.ranker import piece_inputs

    rng = np.random.default_rng(0)
    roi = rng.integers(0, 255, (30, 20, 3), dtype=np.uint8)
    depth = rng.integers(300, 1100, (30, 20)).astype(np.uint16)
    box = (2, 3, 18, 27)
    x = map_inputs(roi, depth, box)
    p, _ = piece_inputs(roi, depth, box, np.ones((1, 24, 16), bool), np.zeros(1), np.zeros(1))
    assert x.shape == (1, IN_CHANNELS, PATCH_PX, PATCH_PX) and x.dtype == np.float32
    assert np.array_equal(x[0], p[0, [0, 1, 2, 4, 5]])


def test_map_inputs_refuse_a_box_outside_the_roi_and_a_depth_of_another_size():
    roi = np.zeros((10, 10, 3), np.uint8)
    with pytest.raises(ValueError, match="non-empty part"):
        map_inputs(roi, np.zeros((10, 10), np.uint16), (0, 0, 11, 10))
    with pytest.raises(ValueError, match="ROI's size"):
        map_inputs(roi, np.zeros((10, 9), np.uint16), (0, 0, 10, 10))


def test_the_mask_is_the_piece_through_the_centre_rows_most_probable_pixel():
    p = np.zeros((9, 12), np.float32)
    p[:, 2] = 0.7                      # a long vine
    p[2:7, 8] = 0.9                    # the stem, brighter on the centre row
    mask = mask_from_map(p, 4, 0.5)
    assert np.array_equal(np.argwhere(mask), np.argwhere(p == 0.9))


def test_where_the_centre_row_is_below_threshold_the_heaviest_piece_is_taken():
    p = np.zeros((9, 12), np.float32)
    p[0:3, 2] = 0.6                    # light and short
    p[5:9, 8:10] = 0.8                 # heavier; neither crosses row 4
    mask = mask_from_map(p, 4, 0.5)
    assert mask.sum() == 8 and mask[5:9, 8:10].all()
    assert mask_from_map(np.full((5, 5), 0.2, np.float32), 2, 0.5) is None


def test_where_the_centre_row_fades_below_threshold_the_stem_through_it_is_kept_at_the_low_one():
    p = np.zeros((9, 12), np.float32)
    p[:, 2] = 0.8                      # a vine, bright all along, away from the centre row's peak
    p[:, 8] = 0.7                      # the stem the centre row crosses ...
    p[4, 2] = 0.3
    p[4, 8] = 0.4                      # ... fading below threshold there, as thin stems do
    assert mask_from_map(p, 4, 0.5)[:, 2].any()          # without hysteresis: the heavier vine piece
    mask = mask_from_map(p, 4, 0.5, low_threshold=0.35)
    assert mask[:, 8].all() and mask.sum() == 9
    assert mask_from_map(p, 4, 0.5, low_threshold=0.45)[:, 2].any()   # the seed is below the low one too


def test_the_low_threshold_must_lie_below_the_threshold():
    from edge.config import parse_config
    from edge.errors import ConfigError

    with pytest.raises(ConfigError, match="stem_map_low_threshold"):
        parse_config({"picking": {"stem_map_threshold": 0.4, "stem_map_low_threshold": 0.4}})
    assert parse_config({"picking": {"stem_map_low_threshold": None}}).picking.stem_map_low_threshold is None


def test_the_shipped_map_loads_with_its_card(shipped):
    assert shipped.card.patch_px == PATCH_PX
    assert shipped.card.metrics["val_centre_on_stem"] >= 0.9
    assert load_stem_map("shipped") is shipped
    assert load_stem_map(None) is None and stem_map_path(None) is None


def test_the_shipped_map_finds_a_drawn_stem():
    """A dark-green diagonal stem through the box's centre, a vine of the same green beside it."""
    import cv2

    shipped = load_stem_map("shipped")
    rng = np.random.default_rng(1)
    roi = np.full((44, 24, 3), (60, 140, 80), np.uint8)
    cv2.line(roi, (17, 4), (7, 39), (40, 100, 60), 3)
    roi = np.clip(roi + rng.normal(0, 2, roi.shape), 0, 255).astype(np.uint8)
    depth = np.full((44, 24), 800, np.uint16)
    stem = np.zeros((44, 24), np.uint8)
    cv2.line(stem, (17, 4), (7, 39), 1, 3)
    depth[stem > 0] = 760                         # the stem stands in front of the leaf
    choice, prob_box = choose_stem_by_map(roi, depth, (4, 4, 20, 40), 21.5, shipped)
    assert prob_box.shape == (36, 16)
    assert choice is not None and choice.mask.shape == (44, 24)
    assert (choice.mask & (stem > 0)).sum() / max(choice.mask.sum(), 1) >= 0.5
    assert not choice.mask[:4].any() and not choice.mask[:, :4].any()      # only inside the box


def test_a_missing_map_is_a_clear_error(tmp_path):
    with pytest.raises(ModelError, match="does not exist.*train-stem-map"):
        StemMap(tmp_path / "nope.onnx")


def test_a_changed_map_file_is_refused(map_copy):
    data = bytearray(map_copy.read_bytes())
    data[-1] ^= 0xFF
    map_copy.write_bytes(bytes(data))
    with pytest.raises(ModelError, match="sha256"):
        StemMap(map_copy)


def _write_card(model, **changes):
    """Write the card beside ``model`` again with ``changes``, sealed by the project's writer."""
    from edge.detect.card import write_card
    from edge.picking.stem_map import StemMapCard

    card = StemMapCard.model_validate_json(model.with_name(model.stem + ".card.json").read_text())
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
def test_a_card_for_other_features_is_refused(map_copy, field, value, match):
    _write_card(map_copy, **{field: value})
    with pytest.raises(ModelError, match=match):
        StemMap(map_copy)


def test_a_ranker_card_is_not_a_stem_maps(map_copy):
    _edit_card_by_hand(map_copy, top_n=6)
    with pytest.raises(ModelError, match="card .* is invalid: top_n: Extra inputs are not permitted"):
        StemMap(map_copy)


# --- the fields the runtime reads are under the card's fields_sha256 ---------------------

# (field, value written by hand): each would change what the runtime trusts the model to be
EDITS = [
    ("features_version", 99),     # the inputs it was trained on
    ("patch_px", 32),             # the side of the patch it sees
]


@pytest.mark.parametrize("field,value", EDITS, ids=[f for f, _ in EDITS])
def test_a_card_edited_by_hand_is_refused_naming_the_field(map_copy, field, value):
    _edit_card_by_hand(map_copy, **{field: value})
    with pytest.raises(ModelConfigError, match=f"was edited after it was written: .*{field}.*train-stem-map"):
        StemMap(map_copy)


def test_a_card_written_before_the_seal_is_refused(map_copy):
    card_file = map_copy.with_name("m.card.json")
    raw = json.loads(card_file.read_text())
    del raw["fields_sha256"]
    card_file.write_text(json.dumps(raw))
    with pytest.raises(ModelConfigError, match="has no fields_sha256"):
        StemMap(map_copy)


@pytest.mark.parametrize("field,value", [("notes", "re-checked by hand"), ("metrics", {"val_iou_median": 0.5}),
                                         ("training_data", "elsewhere"), ("name", "renamed")])
def test_descriptive_fields_may_be_edited(map_copy, field, value):
    _edit_card_by_hand(map_copy, **{field: value})
    assert getattr(StemMap(map_copy).card, field) == value


def test_every_card_field_is_sealed_or_descriptive():
    from edge.detect.card import sealed_fields
    from edge.picking.ranker import RankerCard
    from edge.picking.stem_map import StemMapCard

    for card in (StemMapCard, RankerCard):
        assert set(sealed_fields(card)) | card.DESCRIPTIVE_FIELDS | {"fields_sha256"} == set(card.model_fields)
    assert {"format", "features_version", "patch_px", "sha256"} <= set(sealed_fields(StemMapCard))
    assert "top_n" in sealed_fields(RankerCard)


def test_the_shipped_cards_are_sealed():
    from edge.picking.ranker import load_ranker

    assert len(load_stem_map("shipped").card.fields_sha256) == 64
    assert len(load_ranker("shipped").card.fields_sha256) == 64


def test_a_ranker_file_is_refused_as_a_map(tmp_path):
    from edge.detect.card import sha256_of, write_card
    from edge.picking.ranker import load_ranker
    from edge.picking.stem_map import FEATURES_VERSION, StemMapCard

    ranker = load_ranker("shipped")
    path = tmp_path / "r.onnx"
    shutil.copy(ranker.path, path)
    write_card(path, StemMapCard(name="r", features_version=FEATURES_VERSION, patch_px=PATCH_PX,
                                 sha256=sha256_of(path)))
    with pytest.raises(ModelError, match="has inputs"):
        StemMap(path)


def test_a_model_giving_values_outside_0_1_is_an_error(tmp_path):
    # out = 2 * the first channel: not a probability where the input exceeds 0.5.
    helper = pytest.importorskip("onnx.helper")

    model = StemMap(_map_model(tmp_path, "not_probabilities",
                               [helper.make_node("Mul", ["first", "two"], ["stem_probability"])], {"two": 2.0}))
    assert model.probabilities(np.full((1, IN_CHANNELS, PATCH_PX, PATCH_PX), 0.25, np.float32)).max() == 0.5
    with pytest.raises(ModelError, match="probabilities"):
        model.probabilities(np.ones((2, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32))


def test_warm_up_refuses_a_missing_map_before_the_first_frame(tmp_path):
    from edge.picking import warm_up

    with pytest.raises(ModelError, match="does not exist"):
        warm_up("lab", stem_map=str(tmp_path / "missing.onnx"))


def test_the_map_finds_more_stems_than_the_kmeans_path_on_synthetic_scenes(sim_scenes):
    """On the package's synthetic stems (seeds from 4000, not trained on), the stem map's
    point lies on the true stem at least as often as the K-means path's with its ranker."""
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

    learned = on_stem(parse_config({}))
    kmeans = on_stem(parse_config({"picking": {"stem_map": None}}))
    assert learned >= kmeans and learned >= 0.9, (learned, kmeans)


def _map_model(tmp_path, name: str, nodes: list, scalars: dict[str, float]):
    """A stem-map file with its card: ``nodes`` turn ``first`` (the patch's first channel) into
    ``stem_probability``, with the named float ``scalars`` as constants."""
    onnx = pytest.importorskip("onnx")
    from onnx import TensorProto, helper

    from edge.detect.card import sha256_of, write_card
    from edge.picking.stem_map import FEATURES_VERSION, StemMapCard

    ints = [helper.make_tensor(k, TensorProto.INT64, [1], [v]) for k, v in (("starts", 0), ("ends", 1), ("axes", 1))]
    floats = [helper.make_tensor(k, TensorProto.FLOAT, [], [v]) for k, v in scalars.items()]
    graph = helper.make_graph(
        [helper.make_node("Slice", ["patches", "starts", "ends", "axes"], ["first"]), *nodes], name,
        [helper.make_tensor_value_info("patches", TensorProto.FLOAT, ["n", IN_CHANNELS, PATCH_PX, PATCH_PX])],
        [helper.make_tensor_value_info("stem_probability", TensorProto.FLOAT, ["n", 1, PATCH_PX, PATCH_PX])],
        ints + floats)
    path = tmp_path / f"{name}.onnx"
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)], ir_version=8), path)
    write_card(path, StemMapCard(name=name, features_version=FEATURES_VERSION, patch_px=PATCH_PX,
                                 sha256=sha256_of(path)))
    return path


def _constant_map(tmp_path, value: float):
    """A stem map that gives ``value`` for every pixel (0 * the first channel + value)."""
    helper = pytest.importorskip("onnx.helper")

    return _map_model(tmp_path, "constant", [helper.make_node("Mul", ["first", "zero"], ["nothing"]),
                                             helper.make_node("Add", ["nothing", "value"], ["stem_probability"])],
                      {"zero": 0.0, "value": value})


def test_a_map_with_no_stem_pixel_gives_no_target_and_says_why(tmp_path, sim_scenes):
    from edge.config import parse_config
    from edge.picking import pick_one
    from edge.picking.geometry import check_rigid
    from edge.types import PickStatus

    cfg = parse_config({"picking": {"stem_map": str(_constant_map(tmp_path, 0.2))}})
    sc = sim_scenes[0]
    r = pick_one(sc.frame, sc.labelled[0].box_xyxy_px, 1.0, cfg.picking, cfg.geometry,
                 check_rigid(cfg.geometry.T_base_cam))
    assert r.status is PickStatus.NO_STEM_PIXELS and "stem_map_threshold=0.5" in r.reason
    assert r.xyz_base_mm is None and r.debug["segmenter"] == "stem_map"


# --- a file of the wrong kind named by the config exits 78, in one line ------------------

def _shipped(name):
    from edge.artefacts import shipped_models_dir

    return shipped_models_dir() / name


def _picking_damage(tmp_path, damage):
    """The model file to name in the config, after ``damage``."""
    if damage == "detector model":
        return _shipped("stem_fastmlca_n_fp32.onnx")
    if damage == "missing":
        return tmp_path / "missing.onnx"
    model = tmp_path / "m.onnx"
    shutil.copy(_shipped("stem_map.onnx"), model)
    shutil.copy(_shipped("stem_map.card.json"), tmp_path / "m.card.json")
    if damage == "detector card":
        shutil.copy(_shipped("stem_fastmlca_n_fp32.card.json"), tmp_path / "m.card.json")
    elif damage == "hash":
        model.write_bytes(model.read_bytes()[:-1])
    elif damage == "edited":
        _edit_card_by_hand(model, patch_px=32)
    return model


@pytest.mark.parametrize("setting,damage,message", [
    ("stem_map", "detector model", "stem map card .* is invalid: features_version: Field required"),  # its card beside
    ("stem_map", "detector card", "stem map card .* is invalid: "),     # the stem map with the detector's card
    ("stem_map", "missing", "does not exist"),
    ("stem_map", "hash", "does not match its card"),
    ("stem_map", "edited", "was edited after it was written"),
    ("stem_ranker", "detector model", "stem ranker card .* is invalid: features_version: Field required"),
])
def test_a_picking_model_named_by_the_config_exits_78_in_one_line(tmp_path, capsys, setting, damage, message):
    import re

    from edge import cli

    model = _picking_damage(tmp_path, damage)
    picking = {"stem_map": None, setting: str(model)} if setting == "stem_ranker" else {setting: str(model)}
    config = tmp_path / "config.yaml"
    config.write_text(json.dumps({"detector": {"backend": "oracle"}, "picking": picking}))
    assert cli.main(["run", "--demo", "--frames", "1", "--config", str(config)]) == 78
    said = [line for line in capsys.readouterr().err.splitlines() if not re.match(r"\d{4}-\d\d-\d\d ", line)]
    assert len(said) == 1 and said[0].startswith("tomato-edge: ") and re.search(message, said[0]), said
    assert len(said[0]) < 500, said[0]


class _RowsMap:
    """A stand-in stem map: stem probability 0.9 in the patch's middle columns, on patch rows [lo, hi)."""

    def __init__(self, lo: int, hi: int) -> None:
        self.lo, self.hi = lo, hi

    def probabilities(self, patches):
        p = np.zeros((len(patches), PATCH_PX, PATCH_PX), np.float32)
        p[:, self.lo:self.hi, 10:14] = 0.9
        return p


def _frame(h=100, w=60):
    return np.zeros((h, w, 3), np.uint8), np.full((h, w), 600, np.uint16)


def test_extend_box_rows_moves_only_the_end_the_stem_runs_beyond():
    bgr, dep = _frame()
    # box rows 40..64 (24 rows), looked at 36..68 (32 rows, 4/3 px a patch row): the stem fills patch rows 0..21,
    # image rows 36..65.3: the top moves out by 4 rows, the bottom's 1.3 rows are within a cell and stay.
    assert extend_box_rows(bgr, dep, (20.0, 40.0, 40.0, 64.0), _RowsMap(0, 22), frac=1 / 6) == (20.0, 36.0, 40.0, 64.0)


def test_extend_box_rows_leaves_the_box_without_a_stem_or_room():
    bgr, dep = _frame()
    box = (20.0, 40.0, 40.0, 64.0)
    assert extend_box_rows(bgr, dep, box, _RowsMap(0, 0), frac=0.15) == box            # no stem in the map
    assert extend_box_rows(bgr, dep, (20.0, 40.0, 21.0, 64.0), _RowsMap(0, 24), frac=0.15) == (20.0, 40.0, 21.0, 64.0)
    # at the image's edge the look is clipped: the box grows to the frame's first row, no further
    assert extend_box_rows(bgr, dep, (20.0, 5.0, 40.0, 45.0), _RowsMap(0, 24), frac=0.25)[1] == 0.0

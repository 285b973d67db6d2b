"""Every way a model can be wrong gives one clear ModelError, never a traceback."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from edge import artefacts
from edge.detect import DetectorConfig, build_detector
from edge.detect import shipped as shipped_mod
from edge.detect.card import card_path, load_card, make_card, write_card
from edge.detect.yolo import YoloDetector
from edge.errors import ModelConfigError, ModelError, exit_status_of

# --- helpers -----------------------------------------------------------------------------


def _copy_model(src, dst_dir):
    """Copy an artefact (and .bin) and its card into dst_dir; the new artefact path."""
    dst_dir.mkdir(parents=True, exist_ok=True)
    dst = dst_dir / src.name
    shutil.copy(src, dst)
    if src.suffix == ".xml":
        shutil.copy(src.with_suffix(".bin"), dst.with_suffix(".bin"))
    shutil.copy(card_path(src), card_path(dst))
    return dst


def _rewrite_card(path, **changes):
    card = load_card(path, verify_hash=False).model_copy(update=changes)
    write_card(path, card)


def _rehash(path):
    """Make the card agree with whatever bytes the artefact now has."""
    _rewrite_card(path, sha256=make_card(path, name="x", arch="x", precision="fp32", imgsz=32,
                                         class_names=["x"], strides=[8]).sha256)


def _build(backend, path, **kw):
    return build_detector(DetectorConfig(backend=backend, model_path=str(path), precision="fp32",
                                         threads=1, **kw))


BACKENDS_FOR = {".onnx": ["onnxruntime", "openvino"], ".xml": ["openvino"]}


def _artefacts(tiny):
    return [(be, p) for p in (tiny.onnx, tiny.openvino) for be in BACKENDS_FOR[p.suffix]]


# --- corrupt and truncated files ---------------------------------------------------------

@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty", "flip"])
def test_damaged_file_with_stale_card_is_refused_by_hash(tiny_model, tmp_path, damage):
    for backend, src in _artefacts(tiny_model):
        path = _copy_model(src, tmp_path / f"{backend}-{src.suffix[1:]}-{damage}")
        target = path.with_suffix(".bin") if path.suffix == ".xml" else path
        data = bytearray(target.read_bytes())
        if damage == "truncate":
            data = data[: len(data) // 2]
        elif damage == "garbage":
            data = bytearray(np.random.default_rng(0).integers(0, 256, len(data), dtype=np.uint8))
        elif damage == "empty":
            data = bytearray()
        else:
            data[len(data) // 2] ^= 0xFF   # one flipped byte in the weights
        target.write_bytes(bytes(data))
        with pytest.raises(ModelError, match="does not match its card"):
            _build(backend, path)


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty", "zero_tail"])
def test_damaged_file_with_matching_card_is_refused_before_or_by_the_runtime(tiny_model, tmp_path, damage):
    """Even when the card was rewritten for the damaged bytes, the load fails cleanly."""
    for backend, src in _artefacts(tiny_model):
        for part in ((".xml", ".bin") if src.suffix == ".xml" else (".onnx",)):
            path = _copy_model(src, tmp_path / f"{backend}-{src.suffix[1:]}-{part[1:]}-{damage}")
            target = path.with_suffix(part)
            data = target.read_bytes()
            if damage == "truncate":
                data = data[: len(data) * 2 // 3]
            elif damage == "garbage":
                data = np.random.default_rng(1).integers(0, 256, len(data), dtype=np.uint8).tobytes()
            elif damage == "empty":
                data = b""
            else:
                data = data[: len(data) // 2] + bytes(len(data) - len(data) // 2)
            target.write_bytes(data)
            _rehash(path)
            with pytest.raises(ModelError) as err:
                _build(backend, path)
            assert path.name in str(err.value) or path.with_suffix(part).name in str(err.value)


def test_missing_bin_and_missing_card(tiny_model, tmp_path):
    path = _copy_model(tiny_model.openvino, tmp_path / "nobin")
    path.with_suffix(".bin").unlink()
    with pytest.raises(ModelError, match="cannot read model file"):
        _build("openvino", path)
    path = _copy_model(tiny_model.onnx, tmp_path / "nocard")
    card_path(path).unlink()
    with pytest.raises(ModelError, match="model card not found"):
        _build("onnxruntime", path)


def test_unreadable_card(tiny_model, tmp_path):
    path = _copy_model(tiny_model.onnx, tmp_path / "badcard")
    card_path(path).write_text("{not json")
    with pytest.raises(ModelError, match="unreadable"):
        _build("onnxruntime", path)
    card = json.loads(card_path(tiny_model.onnx).read_text())
    card["imgsz"] = "big"
    card_path(path).write_text(json.dumps(card))
    with pytest.raises(ModelError, match="invalid: imgsz"):
        _build("onnxruntime", path)


def test_missing_model_file():
    with pytest.raises(ModelError, match="not found"):
        _build("onnxruntime", "/nonexistent/stem.onnx")


# --- card, artefact and config disagree --------------------------------------------------

# (card field changes, message expected) for a card that lies about the artefact
WRONG_CARDS = [
    ({"class_names": ["stem", "leaf"]}, "1 classes, but its card lists 2"),     # nc
    ({"imgsz": 160}, "input height is 320 but its card says 160"),             # input size
    ({"input_hw": (320, 160), "imgsz": 320}, r"input width is 320 but its card says 160 \(input 160x320\)"),
    ({"strides": [8, 16]}, "anchors"),                                          # head layout
    ({"normalisation": "(x-mean)/std"}, "normalisation"),                      # preprocessing
]


@pytest.mark.parametrize("changes,message", WRONG_CARDS)
def test_card_that_disagrees_with_the_artefact(tiny_model, tmp_path, changes, message):
    for backend, src in _artefacts(tiny_model):
        path = _copy_model(src, tmp_path / f"{backend}-{src.suffix[1:]}")
        _rewrite_card(path, **changes)
        with pytest.raises(ModelError, match=message):
            _build(backend, path)


def test_card_format_must_match_the_file(tiny_model, tmp_path):
    path = _copy_model(tiny_model.onnx, tmp_path / "fmt")
    _rewrite_card(path, format="openvino")
    with pytest.raises(ModelError, match="format 'openvino' but the artefact is onnx"):
        _build("onnxruntime", path)


def test_wrong_input_size_in_config(tiny_model):
    for backend, path in _artefacts(tiny_model):
        with pytest.raises(ModelError, match="input size 320 .* detector.imgsz=640"):
            _build(backend, path, imgsz=640)
        _build(backend, path, imgsz=tiny_model.imgsz)   # the right size is accepted


def test_wrong_classes_in_config(tiny_model):
    with pytest.raises(ModelError, match="detector.class_names"):
        _build("onnxruntime", tiny_model.onnx, class_names=["peduncle"])


def test_warm_up_runs_and_checks_the_output(tiny_model):
    """A model whose output is not a YOLOv8 head is refused at warm-up, not on the first frame."""

    class Engine:
        name = "fake"

        def __init__(self, out_shape):
            self.input = np.zeros((1, 3, tiny_model.imgsz, tiny_model.imgsz), np.float32)
            self._out = np.zeros(out_shape, np.float32)
            self.runs = 0

        def run(self):
            self.runs += 1
            return self._out

    card = load_card(tiny_model.onnx)
    cfg = DetectorConfig(warmup_runs=3)
    good = Engine((1, 5, 2100))
    YoloDetector(good, card, cfg)
    assert good.runs == 3, "warm-up must run at construction"
    with pytest.raises(ModelError, match=r"output is \(1, 84, 2100\)"):
        YoloDetector(Engine((1, 84, 2100)), card, cfg)
    bad = Engine((1, 5, 2100))
    bad._out[:] = np.nan
    with pytest.raises(ModelError, match="non-finite"):
        YoloDetector(bad, card, cfg)


# --- missing runtime, device, shipped model, oracle --------------------------------------

@pytest.mark.parametrize("backend,runtime,hint", [
    ("openvino", "openvino", 'pip install "tomato-edge[appliance]"'),
    ("onnxruntime", "onnxruntime", "onnxruntime is a core dependency"),
])
def test_missing_runtime_names_the_extra(monkeypatch, tmp_path, backend, runtime, hint):
    monkeypatch.setitem(sys.modules, runtime, None)          # import now raises ModuleNotFoundError
    monkeypatch.delitem(sys.modules, f"edge.detect.{backend}_backend", raising=False)
    with pytest.raises(ModelError) as err:
        _build(backend, tmp_path / "any.onnx")
    assert f"needs {runtime}, which is not installed" in str(err.value)
    assert hint in str(err.value)


def test_missing_openvino_device(tiny_model):
    with pytest.raises(ModelError, match="device 'NOSUCHDEVICE' is not present"):
        _build("openvino", tiny_model.openvino, device="NOSUCHDEVICE")


@pytest.mark.parametrize("backend,precision,name", [
    ("openvino", "int8", "stem_fastmlca_n_int8_ov.xml"),
    ("onnxruntime", "int8", "stem_fastmlca_n_int8.onnx"),
    ("onnxruntime", "fp32", "stem_fastmlca_n_fp32.onnx"),
])
def test_shipped_default_missing_says_how_to_make_one(monkeypatch, tmp_path, backend, precision, name):
    pytest.importorskip(backend)
    monkeypatch.setattr(artefacts, "shipped_models_dir", lambda: tmp_path)
    with pytest.raises(ModelError, match=f"no shipped model {name} .*tomato-edge model export"):
        build_detector(DetectorConfig(backend=backend, precision=precision))


def test_shipped_default_is_found_and_its_precision_checked(monkeypatch, tmp_path, tiny_model):
    monkeypatch.setattr(artefacts, "shipped_models_dir", lambda: tmp_path)
    shutil.copy(tiny_model.onnx, tmp_path / "stem_fastmlca_n_fp32.onnx")
    shutil.copy(card_path(tiny_model.onnx), tmp_path / "stem_fastmlca_n_fp32.card.json")
    det = build_detector(DetectorConfig(backend="onnxruntime", precision="fp32", threads=1))
    assert det.source.endswith("stem_fastmlca_n_fp32.onnx")
    shutil.copy(tmp_path / "stem_fastmlca_n_fp32.onnx", tmp_path / "stem_fastmlca_n_int8.onnx")
    shutil.copy(tmp_path / "stem_fastmlca_n_fp32.card.json", tmp_path / "stem_fastmlca_n_int8.card.json")
    # It names detector.precision, the setting to fix: a config error, exit 78.
    with pytest.raises(ModelConfigError, match="has a fp32 card but detector.precision is int8") as err:
        build_detector(DetectorConfig(backend="onnxruntime", precision="int8", threads=1))
    assert exit_status_of(err.value) == 78


def test_the_detector_finds_and_hashes_artefacts_with_the_shared_functions():
    # One definition each, in edge.artefacts: the detector and the picking models agree.
    from edge.detect import card

    for name in ("CARD_SUFFIX", "artefact_files", "sha256_of", "card_path"):
        assert getattr(card, name) is getattr(artefacts, name), name
    assert shipped_mod.shipped_models_dir is artefacts.shipped_models_dir


def test_shipped_models_dir_is_the_models_package():
    import tomato_edge_models

    assert shipped_mod.shipped_models_dir().resolve() == \
        shipped_mod.Path(tomato_edge_models.__file__).parent.resolve()


def test_oracle_needs_ground_truth():
    from edge.types import Detections

    with pytest.raises(ModelError, match="oracle.*ground-truth"):
        build_detector(DetectorConfig(backend="oracle"))
    truth = Detections.from_boxes([[1, 2, 3, 4]])
    det = build_detector(DetectorConfig(backend="oracle"), ground_truth=lambda: truth)
    assert det.detect(np.zeros((4, 4, 3), np.uint8)) is truth


def test_config_rejects_unknown_keys():
    from pydantic import ValidationError

    with pytest.raises(ValidationError):
        DetectorConfig(backend="openvino", thread=2)


# --- every field the runtime reads is under the card's fields_sha256 ---------------------

SHIPPED = ["stem_fastmlca_n_fp32.onnx", "stem_fastmlca_n_int8.onnx", "stem_fastmlca_n_int8_ov.xml"]


@pytest.fixture
def shipped_copy(tmp_path):
    """The shipped FP32 ONNX detector and its card, copied where a test may edit them."""
    return _copy_model(shipped_mod.shipped_models_dir() / SHIPPED[0], tmp_path / "shipped")


def _edit_card_by_hand(path, **changes):
    raw = json.loads(card_path(path).read_text())
    raw.update(changes)
    card_path(path).write_text(json.dumps(raw, indent=2))


# (field, value written by hand): each would change what the detector does
EDITS = [
    ("class_names", ["stem", "leaf"]),        # class count and names of every box
    ("letterbox_pad_value", 0),               # grey of the padding the network sees
    ("imgsz", 800),                           # input size (the rectangle's longest side stays valid)
    ("strides", [8, 16]),                     # head layout
    ("normalisation", "(x-mean)/std"),        # preprocessing
    ("precision", "int8"),                    # which shipped file a precision picks
    ("output_layout", "(1, anchors, 4+nc)"),  # how the output is read
    ("input_hw", [800, 480]),                 # portrait instead of landscape
]


@pytest.mark.parametrize("field,value", EDITS, ids=[f for f, _ in EDITS])
def test_card_edited_by_hand_is_refused_naming_the_field(shipped_copy, field, value):
    if field == "imgsz":   # the shipped input is 800x480: a new imgsz needs its rectangle too
        _edit_card_by_hand(shipped_copy, input_hw=[480, 960])
        value = 960
    _edit_card_by_hand(shipped_copy, **{field: value})
    with pytest.raises(ModelConfigError, match=f"was edited after it was written.*{field}"):
        load_card(shipped_copy)
    with pytest.raises(ModelConfigError, match="was edited"):
        _build("onnxruntime", shipped_copy)


def test_a_rectangle_that_is_not_the_cards_imgsz_is_refused(shipped_copy):
    _edit_card_by_hand(shipped_copy, input_hw=[480, 640])   # imgsz says 800
    with pytest.raises(ModelConfigError, match="input_hw .*longest side equal to imgsz 800"):
        load_card(shipped_copy)


def test_a_card_written_before_input_hw_existed_keeps_its_seal():
    """The 640x640 detector's card, sealed before the field was added: the seal leaves unset fields out."""
    from edge.detect.card import ModelCard, check_seal

    path = Path(__file__).parent / "data" / "card_written_before_input_hw.json"
    raw = json.loads(path.read_text())
    assert "input_hw" not in raw
    card = ModelCard.model_validate(raw)
    check_seal(card, path, what="model", again="-")   # raises when the seal no longer matches
    assert card.network_hw == (640, 640) and card.describe_input() == "640"


def test_card_written_before_the_seal_is_refused(shipped_copy):
    raw = json.loads(card_path(shipped_copy).read_text())
    del raw["fields_sha256"]
    card_path(shipped_copy).write_text(json.dumps(raw))
    with pytest.raises(ModelConfigError, match="has no fields_sha256"):
        load_card(shipped_copy)


@pytest.mark.parametrize("field,value", [("notes", "re-checked by hand"), ("metrics", {"mAP50": 0.5}),
                                         ("training_data", "elsewhere"), ("name", "renamed")])
def test_descriptive_fields_may_be_edited(shipped_copy, field, value):
    _edit_card_by_hand(shipped_copy, **{field: value})
    assert getattr(load_card(shipped_copy), field) == value


def test_every_card_field_is_sealed_or_descriptive():
    from edge.detect.card import DESCRIPTIVE_FIELDS, SEALED_FIELDS, ModelCard

    assert set(SEALED_FIELDS) | DESCRIPTIVE_FIELDS | {"fields_sha256"} == set(ModelCard.model_fields)
    read_by_runtime = {"format", "precision", "imgsz", "input_layout", "input_dtype", "colour_order",
                       "normalisation", "letterbox_pad_value", "class_names", "strides", "sha256"}
    assert read_by_runtime <= set(SEALED_FIELDS)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_cards_are_sealed(name):
    card = load_card(shipped_mod.shipped_models_dir() / name)
    assert len(card.fields_sha256) == 64


def test_write_card_seals_what_it_writes(shipped_copy):
    card = load_card(shipped_copy)
    write_card(shipped_copy, card.model_copy(update={"letterbox_pad_value": 0, "fields_sha256": ""}))
    assert load_card(shipped_copy).letterbox_pad_value == 0


def test_shipped_openvino_detector_loads():
    pytest.importorskip("openvino")
    det = build_detector(DetectorConfig(backend="openvino", threads=1, warmup_runs=1))
    assert det.source.endswith(SHIPPED[2]) and det.engine.name.startswith("openvino")


# --- model errors that the config causes exit 78, in one line ----------------------------

def _card_damage(path, damage):
    if damage == "missing model":
        path.unlink()
    elif damage == "missing card":
        card_path(path).unlink()
    elif damage == "hash":
        _edit_card_by_hand(path, sha256="0" * 64)
    elif damage == "edited":
        _edit_card_by_hand(path, class_names=["stem", "leaf"])
    elif damage == "invalid":
        _edit_card_by_hand(path, imgsz="big", strides="no", extra_field=1)
    elif damage == "not json":
        card_path(path).write_text("{not json")
    elif damage == "stem map card":
        card_path(path).write_text(card_path(shipped_mod.shipped_models_dir() / "stem_map.onnx").read_text())


@pytest.mark.parametrize("damage,message", [
    ("missing model", "model file not found"),
    ("missing card", "model card not found"),
    ("hash", "does not match its card"),
    ("edited", "was edited after it was written"),
    ("invalid", "is invalid: "),
    ("not json", "is unreadable"),
    ("stem map card", "is invalid: "),        # a card of another kind of model
])
def test_model_named_by_the_config_exits_78_in_one_line(shipped_copy, tmp_path, monkeypatch, capsys,
                                                         damage, message):
    import types

    from edge import cli
    from edge.config import load_config

    module = types.ModuleType("detector_probe_cmd")
    module.add_arguments = lambda p: p.add_argument("--config")
    module.main = lambda args: build_detector(load_config(args.config).detector) and 0
    monkeypatch.setitem(sys.modules, module.__name__, module)
    monkeypatch.setitem(cli.COMMANDS, (None, "probe"), (module.__name__, "build the configured detector"))
    _card_damage(shipped_copy, damage)
    config = tmp_path / "config.yaml"
    config.write_text(f"detector: {{backend: onnxruntime, model_path: {str(shipped_copy)!r}, threads: 1}}\n")
    assert cli.main(["probe", "--config", str(config)]) == 78
    said = [line for line in capsys.readouterr().err.splitlines() if line.startswith("tomato-edge")]
    assert len(said) == 1 and message in said[0], said


def test_validation_summary_of_a_card_of_another_model_is_one_line():
    from pydantic import ValidationError

    from edge.errors import validation_summary
    from edge.picking.stem_map import StemMapCard

    detector_card = json.loads(card_path(shipped_mod.shipped_models_dir() / SHIPPED[0]).read_text())
    with pytest.raises(ValidationError) as err:
        StemMapCard.model_validate(detector_card)
    assert len(str(err.value).splitlines()) > 10       # what the message used to carry
    summary = validation_summary(err.value)
    assert "\n" not in summary and "more problems" in summary and len(summary) < 300


def test_model_path_of_a_kind_no_backend_reads_is_a_config_error(shipped_copy, tmp_path):
    pytest.importorskip("openvino")
    other = tmp_path / "stem.pt"
    shutil.copy(shipped_copy, other)
    shutil.copy(card_path(shipped_copy), card_path(other))
    with pytest.raises(ModelConfigError, match="neither .onnx nor OpenVINO .xml"):
        _build("openvino", other)

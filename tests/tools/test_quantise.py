"""`tomato-edge model quantise`: both INT8 paths on a tiny trained model, and the gate.

The FP32 export comes from the session fixtures in conftest.py. The train split has
32 images, fewer than the default 300 calibration images, which is itself a case
under test (all are used, with a warning).
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("YOLO_OFFLINE", "1")

from edge import cli  # noqa: E402
from edge.detect.card import card_path, load_card  # noqa: E402
from edge.errors import ModelError  # noqa: E402

pytestmark = [pytest.mark.train, pytest.mark.slow]

EX_CONFIG, EX_SOFTWARE, EX_REFUSED = 78, 70, 1


def _fp32(tiny_export) -> Path:
    return Path(tiny_export["onnx"]["path"])


def _quantise(argv, capsys, last_json):
    capsys.readouterr()
    rc = cli.main(["model", "quantise", *argv, "--threads", "1", "--no-progress"])
    out = capsys.readouterr()
    return rc, last_json(out.out), out.err


@pytest.fixture(scope="module")
def fp32_copy(tiny_export, tmp_path_factory, copy_artefact) -> Path:
    """The FP32 ONNX in a folder of this module's own, so INT8 outputs land beside it."""
    return copy_artefact(_fp32(tiny_export), tmp_path_factory.mktemp("quantise"))


def test_onnxruntime_int8_passes_the_gate(fp32_copy, tiny_data, capsys, caplog, last_json):
    onnx = pytest.importorskip("onnx")
    caplog.set_level(logging.WARNING)
    rc, summary, err = _quantise(["--model", str(fp32_copy), "--data", str(tiny_data),
                                  "--backend", "onnxruntime", "--max-drop", "25"], capsys, last_json)
    assert rc == 0, err[-3000:]
    out = fp32_copy.with_name("stem_fastmlca_n_int8.onnx")  # the shipped default's name
    assert summary["accepted"] is True and summary["model"] == str(out)
    # 32 train images < the default 300: all used, with a warning
    assert summary["calib_images"] == 32
    assert any("fewer than the 300 calibration images" in r.getMessage() for r in caplog.records)

    card = load_card(out)  # hash verified
    assert card.precision == "int8" and card.format == "onnx" and card.imgsz == 160
    assert card.class_names == ["stem"] and card.training_command == load_card(fp32_copy).training_command
    assert card.metrics["mAP50"] == pytest.approx(summary["int8"]["mAP50"], abs=1e-6)
    assert card.metrics["fp32_mAP50"] == pytest.approx(summary["fp32"]["mAP50"], abs=1e-6)
    assert card.metrics["mAP50_drop_points"] <= 25
    assert summary["fp32"]["mAP50"] > 0.2 and summary["int8"]["mAP50"] > 0.2  # INT8 still detects
    assert "gate passed" in card.notes and "static QDQ" in card.notes

    model = onnx.load(str(out))
    ops = [n.op_type for n in model.graph.node]
    assert ops.count("QuantizeLinear") > 50  # the backbone really is int8
    # Per-channel weights: the first conv's weight scale is a vector.
    inits = {t.name: t for t in model.graph.initializer}
    scales = [inits[n.input[1]] for n in model.graph.node
              if n.op_type == "DequantizeLinear" and n.input[0].endswith("weight_quantized")]
    assert scales and any(len(s.dims) == 1 and s.dims[0] > 1 for s in scales)
    # The decode reads float: no DequantizeLinear feeds the DFL softmax or the class sigmoid.
    producer = {o: n.op_type for n in model.graph.node for o in n.output}
    decode = [n for n in model.graph.node if n.name.startswith("/model.23/")
              and n.op_type in ("Softmax", "Sigmoid") and "/cv" not in n.name]
    assert {n.op_type for n in decode} == {"Softmax", "Sigmoid"}
    assert all(producer.get(i) != "DequantizeLinear" for n in decode for i in n.input)
    assert summary["decode_nodes_float"] >= 20


def test_openvino_int8_passes_the_gate(fp32_copy, tiny_data, capsys, last_json):
    pytest.importorskip("nncf")
    ov = pytest.importorskip("openvino")
    rc, summary, err = _quantise(["--model", str(fp32_copy), "--data", str(tiny_data),
                                  "--backend", "openvino", "--max-drop", "25", "--calib-images", "16"],
                                 capsys, last_json)
    assert rc == 0, err[-3000:]
    out = fp32_copy.parent / "openvino" / "stem_fastmlca_n_int8.xml"
    assert summary["accepted"] is True and summary["model"] == str(out)
    card = load_card(out)
    assert card.precision == "int8" and card.format == "openvino"
    assert "preset MIXED" in card.notes and card.metrics["mAP50"] > 0.2

    model = ov.Core().read_model(str(out))
    types = [op.get_type_name() for op in model.get_ordered_ops()]
    assert types.count("FakeQuantize") > 50
    sig = [op for op in model.get_ordered_ops() if op.get_friendly_name() == "/model.23/Sigmoid"]
    sm = [op for op in model.get_ordered_ops() if op.get_friendly_name() == "/model.23/dfl/Softmax"]
    assert len(sig) == len(sm) == 1
    for op in sig + sm:
        assert all(i.get_source_output().get_node().get_type_name() != "FakeQuantize" for i in op.inputs())
    assert 'element_type="f16"' not in out.read_text()  # float parts stay FP32

    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig

    det = build_detector(DetectorConfig(backend="openvino", model_path=str(out), threads=1))
    assert det.engine.precision == "f32"  # the non-int8 layers (the decode) run in f32


def test_gate_refuses_when_int8_is_worse(fp32_copy, tiny_data, tmp_path, capsys, last_json):
    """A negative --max-drop demands INT8 beat FP32 by 100 points: impossible, so refused."""
    out = tmp_path / "q" / "refused_int8.onnx"
    argv = ["--model", str(fp32_copy), "--data", str(tiny_data), "--backend", "onnxruntime",
            "--calib-images", "4", "--max-drop", "-100", "--out", str(out)]
    rc, summary, err = _quantise(argv, capsys, last_json)
    assert rc == EX_REFUSED
    assert "REFUSED" in err and "limit -100" in err and "nothing written" in err
    assert summary["accepted"] is False and summary["model"] is None
    assert summary["mAP50_drop_points"] > -100
    assert not out.exists() and not card_path(out).exists()
    assert [p.name for p in out.parent.iterdir()] == []  # no scratch left behind either

    rc, summary, err = _quantise([*argv, "--keep-rejected"], capsys, last_json)
    assert rc == EX_REFUSED and not out.exists()
    kept = out.with_name("refused_int8.rejected.onnx")
    assert summary["model"] == str(kept)
    card = load_card(kept)
    assert card.notes.startswith("REJECTED by the accuracy gate") and card.precision == "int8"


def test_gate_refuses_with_a_worse_evaluator(fp32_copy, tiny_data, tmp_path, capsys, monkeypatch,
                                             last_json):
    """The gate reads the evaluator: an INT8 result 2 points down fails the default 1.0."""
    from tomato_edge_tools import evaluate

    real = evaluate.evaluate_model
    seen = {}

    def worse_int8(model, data, **kw):
        res = real(model, data, **kw)
        seen[load_card(model).precision] = res
        if "fp32" in seen and load_card(model).precision == "int8":
            res["mAP50"] = seen["fp32"]["mAP50"] - 0.02
        return res

    monkeypatch.setattr(evaluate, "evaluate_model", worse_int8)
    out = tmp_path / "w_int8.onnx"
    rc, summary, err = _quantise(["--model", str(fp32_copy), "--data", str(tiny_data), "--backend",
                                  "onnxruntime", "--calib-images", "4", "--out", str(out)],
                                 capsys, last_json)
    assert set(seen) == {"fp32", "int8"}  # both sides measured, through the runtime
    assert summary["mAP50_drop_points"] == pytest.approx(2.0, abs=1e-4)
    assert rc == EX_REFUSED and not out.exists() and "drop 2.00 points, limit 1" in err


@pytest.mark.parametrize("fp32, int8, max_drop, accepted", [
    (0.80, 0.795, 1.0, True),    # half a point down: within the default
    (0.80, 0.79, 1.0, True),     # exactly one point down: still accepted
    (0.80, 0.789, 1.0, False),   # 1.1 points down
    (0.80, 0.81, -0.5, True),    # negative margin: INT8 must gain half a point, gains one
    (0.00, 0.00, 1.0, True),     # a model that finds nothing loses nothing
])
def test_gate_table(fp32, int8, max_drop, accepted):
    from tomato_edge_tools.quantise import gate

    ok, drop = gate(fp32, int8, max_drop)
    assert ok is accepted and drop == pytest.approx((fp32 - int8) * 100)


def test_decode_scope_is_found_in_the_graph(tiny_export):
    onnx = pytest.importorskip("onnx")
    from tomato_edge_tools._quant_decode import onnx_decode_scope, openvino_decode_scope

    scope = onnx_decode_scope(onnx.load(str(_fp32(tiny_export))))
    types = set(scope.types.values())
    assert {"Softmax", "Sigmoid", "Conv", "Concat", "Mul", "Sub", "Add"} <= types
    assert "/model.23/dfl/conv/Conv" in scope.names  # the DFL expectation, kept float
    # stopped exactly at the last conv of each of the 3 levels' box and class branches
    assert sorted(scope.boundary) == sorted(f"/model.23/{b}.{i}/{b}.{i}.2/Conv"
                                            for b in ("cv2", "cv3") for i in range(3))
    ov = pytest.importorskip("openvino")
    ov_scope = openvino_decode_scope(ov.convert_model(str(_fp32(tiny_export))))
    assert set(scope.names) - set(ov_scope.names) <= {"/model.23/Concat_3"}  # OpenVINO renames the output


def test_decode_scope_refuses_a_graph_without_a_yolo_head():
    pytest.importorskip("onnx")
    from onnx import TensorProto, helper

    from tomato_edge_tools._quant_decode import onnx_decode_scope

    w = helper.make_tensor("w", TensorProto.FLOAT, [4, 3, 3, 3], np.zeros(108, np.float32).tolist())
    graph = helper.make_graph(
        [helper.make_node("Conv", ["x", "w"], ["c"], name="conv"),
         helper.make_node("Relu", ["c"], ["y"], name="relu")], "g",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 3, 8, 8])],
        [helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 4, 6, 6])], [w])
    with pytest.raises(ModelError, match="cannot find the YOLOv8 head"):
        onnx_decode_scope(helper.make_model(graph))


def test_calibration_tensor_is_the_runtimes_input(tiny_export, tiny_data):
    """Calibration sees exactly what the detector feeds its network."""
    import cv2

    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig
    from tomato_edge_tools._eval_data import load_data_yaml
    from tomato_edge_tools._quant_calib import calibration_tensor, select_calibration_images

    ds = load_data_yaml(tiny_data)
    picked = select_calibration_images(ds, "train", 5, seed=3)
    assert picked == select_calibration_images(ds, "train", 5, seed=3) and len(set(picked)) == 5
    det = build_detector(DetectorConfig(backend="onnxruntime", model_path=str(_fp32(tiny_export))))
    det.preprocess(cv2.imread(str(picked[0])))
    np.testing.assert_array_equal(calibration_tensor(picked[0], 160, 114), det.engine.input)


def test_a_rectangular_model_is_calibrated_and_carded_at_its_rectangle(tiny_rect_export, tiny_data, tmp_path,
                                                                       copy_artefact, capsys, last_json):
    import cv2

    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig
    from tomato_edge_tools._quant_calib import calibration_tensor

    fp32 = copy_artefact(Path(tiny_rect_export["onnx"]["path"]), tmp_path)
    rc, summary, err = _quantise(["--model", str(fp32), "--data", str(tiny_data), "--backend", "onnxruntime",
                                  "--max-drop", "25"], capsys, last_json)
    assert rc == 0 and summary["accepted"] is True, err[-3000:]
    card = load_card(summary["model"])
    assert card.precision == "int8" and card.network_hw == (160, 320)
    det = build_detector(DetectorConfig(backend="onnxruntime", model_path=summary["model"], threads=1))
    image = sorted((tiny_data.parent / "images" / "train").glob("*.png"))[0]
    det.preprocess(cv2.imread(str(image)))
    assert det.engine.input.shape == (1, 3, 160, 320)
    np.testing.assert_array_equal(calibration_tensor(image, card.network_hw, 114), det.engine.input)
    assert summary["int8"]["mAP50"] > 0.2


@pytest.mark.parametrize("extra, message", [
    # no such model
    (["--model", "missing.onnx"], "no such file"),
    # OpenVINO IR is not the input: the FP32 ONNX is
    (["--model", "{xml}"], "FP32 .onnx"),
    (["--calib-images", "0"], "--calib-images"),
    (["--max-drop", "nan"], "--max-drop"),
    # the other backend's suffix
    (["--out", "x.xml"], "writes a .onnx artefact"),
    (["--data", "nope.yaml"], "no such file"),
    # a split the data set does not have
    (["--eval-split", "test"], "no 'test' split"),
    (["--model", "{int8}"], "is an int8 artefact"),
])
def test_bad_arguments_exit_78(fp32_copy, tiny_export, tiny_data, tmp_path, capsys, copy_artefact,
                               extra, message):
    from edge.detect.card import write_card

    int8 = copy_artefact(fp32_copy, tmp_path / "i8")
    write_card(int8, load_card(int8).model_copy(update={"precision": "int8"}))
    subst = {"{xml}": tiny_export["openvino"]["path"], "{int8}": str(int8)}
    extra = [subst.get(a, a) for a in extra]
    argv = ["model", "quantise", "--model", str(fp32_copy), "--data", str(tiny_data),
            "--backend", "onnxruntime", "--out", str(tmp_path / "o"), *extra]
    assert cli.main(argv) == EX_CONFIG
    assert message in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_int8_name():
    from tomato_edge_tools.quantise import int8_name

    assert int8_name(Path("a/stem_fastmlca_n_fp32.onnx")) == "stem_fastmlca_n_int8"
    assert int8_name(Path("a/custom.onnx")) == "custom_int8"


def test_a_balanced_model_is_calibrated_on_balanced_frames_and_keeps_its_card(tiny_export, tiny_data, tmp_path,
                                                                             copy_artefact, capsys, last_json,
                                                                             monkeypatch):
    """The calibration tensors are the balanced detector's input, and the INT8 card names the same balance."""
    import cv2

    from edge.artefacts import write_card
    from edge.detect.colour import NORMALISATIONS
    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig
    from tomato_edge_tools import _quant_calib

    balanced = copy_artefact(_fp32(tiny_export), tmp_path / "balanced")
    write_card(balanced, load_card(balanced).model_copy(update={"normalisation": NORMALISATIONS["grey_world"]}))
    fed = []
    real = _quant_calib.calibration_tensor

    def recording(image, imgsz, pad_value=114, balance_bgr=None):
        t = real(image, imgsz, pad_value, balance_bgr)
        fed.append((image, t))
        return t

    monkeypatch.setattr(_quant_calib, "calibration_tensor", recording)
    rc, summary, err = _quantise(["--model", str(balanced), "--data", str(tiny_data), "--backend", "onnxruntime",
                                  "--max-drop", "100", "--calib-images", "4"], capsys, last_json)
    assert rc == 0, err[-3000:]
    assert load_card(summary["model"]).normalisation == NORMALISATIONS["grey_world"]
    det = build_detector(DetectorConfig(backend="onnxruntime", model_path=str(balanced), precision="fp32"))
    assert len(fed) == 4
    for image, tensor in fed:
        det.preprocess(cv2.imread(str(image)))
        np.testing.assert_array_equal(tensor, det.engine.input)

"""`tomato-edge model export`: ONNX and IR of a tiny trained model, their cards, and refusals.

The model comes from the session fixtures in conftest.py (trained once, exported
once); tests that damage an artefact work on copies.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("YOLO_OFFLINE", "1")

from edge import cli  # noqa: E402
from edge.detect.card import card_path, load_card, make_card, write_card  # noqa: E402
from edge.errors import EX_CONFIG, EX_DATAERR, ModelError  # noqa: E402

pytestmark = [pytest.mark.train, pytest.mark.slow]


def _paths(tiny_export) -> tuple[Path, Path]:
    return Path(tiny_export["onnx"]["path"]), Path(tiny_export["openvino"]["path"])


def test_export_writes_onnx_and_ir_with_complete_cards(tiny_export, tiny_data):
    onnx = pytest.importorskip("onnx")
    onnx_path, xml_path = _paths(tiny_export)
    assert onnx_path.name == "stem_fastmlca_n_fp32.onnx"  # the shipped default's name
    # The IR sits in its own folder: a card is named after the stem, so it would
    # otherwise overwrite the ONNX's card.
    assert xml_path == onnx_path.parent / "openvino" / "stem_fastmlca_n_fp32.xml"
    assert card_path(onnx_path) != card_path(xml_path)

    for path, fmt in ((onnx_path, "onnx"), (xml_path, "openvino")):
        card = load_card(path)  # verifies the sha256 too
        assert card.format == fmt and card.precision == "fp32"
        assert card.imgsz == 160 and card.class_names == ["stem"] and card.strides == [8, 16, 32]
        assert card.arch == "fastmlca-n"
        assert (card.input_layout, card.colour_order, card.normalisation) == ("NCHW", "RGB", "x/255")
        assert str(tiny_data) in card.training_data and "train 32" in card.training_data
        assert card.training_command.startswith("tomato-edge model train --data ")
        assert "--imgsz 160" in card.training_command and "--hyp nbs=4" in card.training_command
        # Metrics measured on the artefact itself, and the model really detects.
        assert set(card.metrics) >= {"precision", "recall", "mAP50", "mAP50_95", "images"}
        assert card.metrics["images"] == 16 and card.metrics["mAP50"] > 0.2
        assert "vs PyTorch max |diff|" in card.notes

    model = onnx.load(str(onnx_path))
    assert {o.domain: o.version for o in model.opset_import}[""] == 17
    dims = [d.dim_value for d in model.graph.input[0].type.tensor_type.shape.dim]
    assert dims == [1, 3, 160, 160]  # static: the runtime binds one fixed buffer
    assert not any(n.op_type == "Identity" for n in model.graph.node)  # slimmed
    # FP32 IR: no weight was compressed to f16.
    assert 'element_type="f16"' not in xml_path.read_text()


def test_onnx_and_ir_agree_with_torch(tiny_export, tiny_weights, tiny_data):
    """An independent check of the exports on a real letterboxed val image."""
    torch = pytest.importorskip("torch")
    import cv2
    import onnxruntime as ort
    from ultralytics import YOLO

    import tomato_edge_models.fastmlca  # noqa: F401
    from edge.detect.preprocess import InputWriter

    onnx_path, xml_path = _paths(tiny_export)
    image = sorted((tiny_data.parent / "images" / "val").glob("*.png"))[3]
    x = np.zeros((1, 3, 160, 160), np.float32)
    InputWriter(x).write(cv2.imread(str(image)))
    model = YOLO(str(tiny_weights)).model.float().eval()
    with torch.no_grad():
        ref = model(torch.from_numpy(x))[0].numpy()
    got = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"]).run(None, {"images": x})[0]
    assert got.shape == ref.shape == (1, 5, 20 * 20 + 10 * 10 + 5 * 5)
    assert np.abs(got[:, :4] - ref[:, :4]).max() < 1e-2  # pixels
    assert np.abs(got[:, 4:] - ref[:, 4:]).max() < 1e-4  # scores
    assert ref[0, 4].max() > 0.25  # the image has stems and the model sees them

    import openvino as ov

    compiled = ov.Core().compile_model(str(xml_path), "CPU", {"INFERENCE_PRECISION_HINT": "f32"})
    got_ir = compiled.create_infer_request().infer({0: x})[compiled.output(0)]
    assert np.abs(got_ir[:, :4] - ref[:, :4]).max() < 1e-2
    assert np.abs(got_ir[:, 4:] - ref[:, 4:]).max() < 1e-4
    # and the command measured the same on its own check images
    assert tiny_export["onnx"]["box_diff_px"] < 0.05 and tiny_export["onnx"]["score_diff"] < 1e-3


def test_runtime_runs_both_exports(tiny_export, tiny_data):
    import cv2

    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig

    onnx_path, xml_path = _paths(tiny_export)
    image = cv2.imread(str(sorted((tiny_data.parent / "images" / "val").glob("*.png"))[3]))
    boxes = {}
    for backend, path in (("onnxruntime", onnx_path), ("openvino", xml_path)):
        det = build_detector(DetectorConfig(backend=backend, model_path=str(path), threads=1))
        boxes[backend] = det.detect(image).xyxy_px
        assert len(boxes[backend]) >= 1
    assert boxes["onnxruntime"].shape == boxes["openvino"].shape
    np.testing.assert_allclose(boxes["onnxruntime"], boxes["openvino"], atol=0.05)


def test_a_rectangular_export_has_a_rectangular_graph_card_and_runtime(tiny_rect_export, tiny_data):
    """--input-hw 160x320: the graph, both cards and the runtime take the rectangle, not a square."""
    onnx = pytest.importorskip("onnx")
    import cv2

    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig

    assert tiny_rect_export["imgsz"] == 320 and tiny_rect_export["input_hw"] == [160, 320]
    onnx_path, xml_path = _paths(tiny_rect_export)
    model = onnx.load(str(onnx_path))
    assert [d.dim_value for d in model.graph.input[0].type.tensor_type.shape.dim] == [1, 3, 160, 320]
    image = cv2.imread(str(sorted((tiny_data.parent / "images" / "val").glob("*.png"))[3]))
    boxes = {}
    for backend, path in (("onnxruntime", onnx_path), ("openvino", xml_path)):
        card = load_card(path)
        assert card.imgsz == 320 and card.network_hw == (160, 320)
        assert "at input 320x160 (width x height)" in card.notes
        assert card.metrics["images"] == 16 and card.metrics["mAP50"] > 0.2   # measured on the rectangle
        det = build_detector(DetectorConfig(backend=backend, model_path=str(path), threads=1))
        assert det.engine.input.shape == (1, 3, 160, 320)
        boxes[backend] = det.detect(image).xyxy_px
        assert len(boxes[backend]) >= 1
    np.testing.assert_allclose(boxes["onnxruntime"], boxes["openvino"], atol=0.05)


def test_export_refuses_a_diverging_model(tiny_export, tiny_weights, tmp_path, monkeypatch, capsys):
    """An ONNX whose outputs stray from PyTorch's is deleted and the command fails."""
    import shutil

    from tomato_edge_tools import export

    onnx_path, _ = _paths(tiny_export)

    def fake_export(yolo, *, imgsz, opset, dest):  # reuse the good export: no re-tracing
        shutil.copy2(onnx_path, dest)
        return dest

    real_torch_outputs = export.torch_outputs

    def shifted(model, tensors):  # as if the export lost half a pixel on every box
        outs = real_torch_outputs(model, tensors)
        for o in outs:
            o[:, :4] += 0.5
        return outs

    monkeypatch.setattr(export, "export_onnx", fake_export)
    monkeypatch.setattr(export, "torch_outputs", shifted)
    out = tmp_path / "out"
    rc = cli.main(["model", "export", "--weights", str(tiny_weights), "--out", str(out),
                   "--formats", "onnx", "--no-eval", "--threads", "1"])
    assert rc == EX_DATAERR              # the artefact is wrong, not the command line
    err = capsys.readouterr().err
    assert re.search(r"diverges on 4 images: max \|diff\| 0\.50\d* px in boxes \(limit 0\.05\)", err)
    assert not list(out.glob("*.onnx")) and not list(out.glob("*.card.json"))


def test_tampered_card_hash_is_refused(tiny_export, tiny_data, tmp_path, copy_artefact, capsys):
    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig

    onnx_path, _ = _paths(tiny_export)
    copy = copy_artefact(onnx_path, tmp_path)
    raw = json.loads(card_path(copy).read_text())
    raw["sha256"] = "0" * 64
    card_path(copy).write_text(json.dumps(raw))
    with pytest.raises(ModelError, match="does not match its card"):
        load_card(copy)
    with pytest.raises(ModelError, match="does not match its card"):
        build_detector(DetectorConfig(backend="onnxruntime", model_path=str(copy)))
    # and the commands that read artefacts refuse it too, as a file the command line names
    assert cli.main(["model", "eval", "--model", str(copy), "--data", str(tiny_data)]) == EX_CONFIG
    assert "does not match its card" in capsys.readouterr().err
    rc = cli.main(["model", "quantise", "--model", str(copy), "--data", str(tiny_data),
                   "--backend", "onnxruntime", "--out", str(tmp_path / "q")])
    assert rc == EX_CONFIG and not (tmp_path / "q").exists()


@pytest.mark.parametrize("which", ["onnx", "openvino"])
def test_truncated_model_is_refused(tiny_export, tmp_path, copy_artefact, which):
    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig

    onnx_path, xml_path = _paths(tiny_export)
    src = onnx_path if which == "onnx" else xml_path
    copy = copy_artefact(src, tmp_path)
    damaged = copy if which == "onnx" else copy.with_suffix(".bin")
    damaged.write_bytes(damaged.read_bytes()[: damaged.stat().st_size // 2])
    backend = "onnxruntime" if which == "onnx" else "openvino"
    # The card's hash catches it first...
    with pytest.raises(ModelError, match="does not match its card"):
        build_detector(DetectorConfig(backend=backend, model_path=str(copy)))
    # ...and with a card re-made for the damaged bytes, the file checks still refuse it.
    card = load_card(copy, verify_hash=False)
    write_card(copy, make_card(copy, name=card.name, arch=card.arch, precision=card.precision,
                               imgsz=card.imgsz, class_names=card.class_names, strides=card.strides))
    with pytest.raises(ModelError, match="truncated|cannot load|corrupt|cannot read"):
        build_detector(DetectorConfig(backend=backend, model_path=str(copy)))


@pytest.mark.parametrize("extra, message", [
    # no such checkpoint
    (["--weights", "missing.pt"], "no such file"),
    # not a multiple of 32: refused before torch loads
    (["--imgsz", "100"], "multiple of 32"),
    # a multiple of 32 but not of 160: FastMLCA's MLCA grid cannot export
    (["--imgsz", "192"], "multiple of 160"),
    # a rectangle whose sides are not multiples of FastMLCA's 160, or of 32 at all
    (["--input-hw", "160x192"], "multiple of 160 on each side"),
    (["--input-hw", "100x320"], "multiples of 32"),
    # --imgsz that is not the rectangle's longest side
    (["--input-hw", "160x320", "--imgsz", "160"], "longest side, 320"),
    # unknown format
    (["--formats", "tflite"], "choose from onnx, openvino"),
    # opset out of range
    (["--opset", "7"], "--opset"),
    # a name that is a path
    (["--name", "a/b"], "--name"),
    # a data set that is not there
    (["--data", "nope.yaml"], "no such file"),
])
def test_bad_arguments_exit_78(tiny_weights, tmp_path, capsys, extra, message):
    argv = ["model", "export", "--weights", str(tiny_weights), "--out", str(tmp_path / "o"), *extra]
    assert cli.main(argv) == EX_CONFIG
    assert message in capsys.readouterr().err
    assert not list((tmp_path / "o").glob("*.onnx")) if (tmp_path / "o").exists() else True


def test_training_command_reproduces_the_run():
    pytest.importorskip("ultralytics")
    from tomato_edge_tools.export import training_command

    args = {"task": "detect", "mode": "train", "model": "/x/models/yamls/fastmlca-yolov8n.yaml",
            "data": "/d/data.yaml", "imgsz": 640, "epochs": 30, "batch": 16, "seed": 0,
            "patience": 100, "rect": True, "cache": "ram", "project": "/r", "name": "n",
            "lr0": 0.01, "mosaic": 1.0, "nbs": 16}
    cmd = training_command(args)
    assert cmd.startswith("tomato-edge model train --data /d/data.yaml --arch fastmlca-n --imgsz 640 "
                          "--epochs 30 --batch 16 --seed 0")
    assert "--rect" in cmd and "--cache ram" in cmd and "--hyp nbs=16" in cmd
    assert "lr0" not in cmd and "mosaic" not in cmd  # ultralytics' defaults are left out
    assert "--project" not in cmd and "name=" not in cmd  # where a run was kept is not how


def test_training_command_names_the_weights_a_run_started_from():
    pytest.importorskip("ultralytics")
    from tomato_edge_tools.export import training_command

    base = {"model": "/x/models/yamls/fastmlca-yolov8n.yaml", "data": "/d/data.yaml", "imgsz": 640}
    assert "--init-weights /w/best.pt" in training_command({**base, "pretrained": "/w/best.pt"})
    assert "--init-weights" not in training_command({**base, "pretrained": False})


# --- the picking models' trainers, and the benchmark's export: what a refusal exits ------

TINY_STEM_MAP = ["model", "train-stem-map", "--count", "24", "--val-count", "12", "--epochs", "1", "--width", "4",
                 "--threads", "1", "--json", "--no-progress"]
TINY_RANKER = ["model", "train-ranker", "--count", "24", "--val-count", "12", "--epochs", "1", "--channels", "4",
               "--candidates", "6", "--top-n", "4", "--threads", "1", "--json", "--no-progress"]


def test_a_stem_map_export_that_disagrees_with_torch_exits_65(tmp_path, monkeypatch, capsys):
    pytest.importorskip("onnx")
    from tomato_edge_tools import train_stem_map

    real_predict = train_stem_map.predict
    # As if the export had lost half a probability on every pixel.
    monkeypatch.setattr(train_stem_map, "predict", lambda net, patches: real_predict(net, patches) + 0.5)
    assert cli.main([*TINY_STEM_MAP, "--out", str(tmp_path / "m.onnx")]) == EX_DATAERR
    assert "the exported model disagrees with torch by 5.00e-01" in capsys.readouterr().err


def test_a_ranker_export_that_disagrees_with_torch_exits_65(tmp_path, monkeypatch, capsys):
    pytest.importorskip("onnx")
    from tomato_edge_tools import train_ranker

    real_train = train_ranker.train

    def shifted(*args, **kwargs):  # as if the export had lost 1 on every score
        net, val_scores = real_train(*args, **kwargs)
        return net, val_scores + 1.0

    monkeypatch.setattr(train_ranker, "train", shifted)
    assert cli.main([*TINY_RANKER, "--out", str(tmp_path / "r.onnx")]) == EX_DATAERR
    assert "the exported model disagrees with torch by 1.00e+00" in capsys.readouterr().err


def test_a_stem_map_run_with_no_training_stem_exits_70(tmp_path, monkeypatch, capsys):
    from tomato_edge_tools import train_stem_map

    monkeypatch.setattr(train_stem_map, "collect", lambda *a, **k: {"patches": np.zeros((0, 5, 24, 24), np.float32)})
    assert cli.main([*TINY_STEM_MAP, "--out", str(tmp_path / "m.onnx")]) == 70
    assert "no training stem had a ROI the picking path would take; raise --count" in capsys.readouterr().err
    assert not (tmp_path / "m.onnx").exists()


def test_a_graph_without_the_detection_head_is_a_model_error():
    from edge.errors import exit_status_of
    from tomato_edge_tools._bench_models import decode_node_names

    with pytest.raises(ModelError, match="cannot find the detection head in the graph") as err:
        decode_node_names(["/backbone/conv/Conv", "images"])
    assert exit_status_of(err.value) == EX_DATAERR

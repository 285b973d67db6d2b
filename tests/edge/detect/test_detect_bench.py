"""``tomato-edge bench detector``: one JSON line with every backend and precision."""

from __future__ import annotations

import doctest
import json

import pytest

from edge.detect import card, postprocess, preprocess


@pytest.mark.parametrize("module", [preprocess, postprocess, card])
def test_docstring_examples(module):
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0


@pytest.mark.slow
@pytest.mark.train
def test_bench_prints_one_json_object_last(tmp_path, capsys):
    pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    pytest.importorskip("nncf")
    from edge.cli import main

    rc = main(["bench", "detector", "--json", "--model", "yolov8n", "--imgsz", "160", "--iters", "3",
               "--warmup", "1", "--ultralytics-iters", "2", "--calib-images", "2", "--threads", "1",
               "--workdir", str(tmp_path), "--test-time-flip"])
    assert rc == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    result = json.loads(last)
    keys = {"name", "precision", "pre_ms_p50", "infer_ms_p50", "post_ms_p50", "total_ms_p50", "total_ms_p95"}
    got = {(r["name"], r["precision"], r.get("test_time_flip", False)) for r in result["backends"]}
    pairs = {("onnxruntime", "fp32"), ("onnxruntime", "int8"), ("openvino", "fp32"), ("openvino", "int8")}
    assert got == {(*pair, flip) for pair in pairs for flip in (False, True)}
    ratios = result["test_time_flip_over_plain_p50"]
    assert set(ratios) == {" ".join(pair) for pair in pairs} and all(r > 0 for r in ratios.values())
    for row in result["backends"]:
        assert keys <= row.keys()
        assert 0 < row["total_ms_p50"] <= row["total_ms_p95"]
        assert row["pre_ms_p50"] + row["infer_ms_p50"] + row["post_ms_p50"] <= row["total_ms_p95"] * 1.5
    assert result["speedup_vs_ultralytics"] > 0
    assert result["model"]["random_weights"] is True
    assert any("int8 made on the fly" in n for n in result["notes"])


@pytest.mark.slow
@pytest.mark.train
def test_bench_of_a_rectangular_artefact_calibrates_and_times_it_at_its_rectangle_beside_another(tmp_path, capsys):
    pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    pytest.importorskip("nncf")
    from edge.cli import main
    from edge.detect.card import card_path
    from tomato_edge_tools._bench_models import build_random_yolo, export_fp32, model_yaml

    yaml_path, scale = model_yaml("yolov8n")
    yolo = build_random_yolo(yaml_path, tmp_path, imgsz=160, scale=scale)
    square = export_fp32(yolo, imgsz=160)["onnx"]
    (tmp_path / "square").mkdir()
    for f in (square, card_path(square)):      # the next export writes the same file names
        f.rename(tmp_path / "square" / f.name)
    square = tmp_path / "square" / square.name
    fp32 = export_fp32(yolo, imgsz=(96, 160))["onnx"]
    rc = main(["bench", "detector", "--json", "--model", str(fp32), "--iters", "3", "--warmup", "1",
               "--calib-images", "2", "--threads", "1", "--backends", "onnxruntime", "--workdir", str(tmp_path / "w"),
               "--compare", str(square)])
    assert rc == 0
    result = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    rows = {(r["precision"], r["input"], r.get("compared", False)) for r in result["backends"]}
    assert rows == {("fp32", "160x96", False), ("int8", "160x96", False), ("fp32", "160", True)}
    assert all(r["total_ms_p50"] > 0 for r in result["backends"])
    assert any("int8 made on the fly" in n for n in result["notes"])

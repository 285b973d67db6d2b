"""`tomato-edge model eval`: agreement with ultralytics' val, the metrics, the data reader.

The agreement test uses the tiny trained model of conftest.py; the rest needs no
torch: the metric code is checked against hand-worked cases and, where
ultralytics is installed, against ultralytics' own functions on random inputs.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("YOLO_OFFLINE", "1")

from edge import cli  # noqa: E402
from edge.errors import ConfigError  # noqa: E402
from tomato_edge_tools._eval_data import label_path, load_data_yaml, read_labels  # noqa: E402
from tomato_edge_tools._eval_metrics import (  # noqa: E402
    IOU_THRESHOLDS,
    DetectionStats,
    ap_per_class,
    box_iou,
    match_predictions,
)

EX_CONFIG = 78
KEYS = {"precision", "recall", "mAP50", "mAP50_95", "images", "backend", "model", "split"}


# --- agreement with ultralytics ----------------------------------------------------------

@pytest.mark.train
@pytest.mark.slow
def test_eval_agrees_with_ultralytics_val(tiny_export, tiny_weights, tiny_data, tmp_path):
    torch = pytest.importorskip("torch")
    from ultralytics import YOLO

    import tomato_edge_models.fastmlca  # noqa: F401
    from tomato_edge_tools._ultralytics_offline import offline_ultralytics
    from tomato_edge_tools.evaluate import evaluate_model

    torch.set_num_threads(1)
    with offline_ultralytics(threads=1):
        # rect=False: square letterbox, as the appliance and our evaluator run
        r = YOLO(str(tiny_weights)).val(data=str(tiny_data), imgsz=160, rect=False, batch=16, conf=0.001,
                                        iou=0.7, split="val", device="cpu", workers=0, plots=False,
                                        verbose=False, project=str(tmp_path), name="val")
    ref = dict(zip(("precision", "recall", "mAP50", "mAP50_95"), r.mean_results(), strict=True))
    assert ref["mAP50"] > 0.2 and ref["precision"] > 0.2 and ref["recall"] > 0.2  # it detects

    for path in (tiny_export["onnx"]["path"], tiny_export["openvino"]["path"]):
        ours = evaluate_model(path, tiny_data, split="val", threads=1, progress=False)
        assert ours["images"] == 16 and ours["labels"] == int(r.nt_per_class.sum())
        for key, value in ref.items():
            assert ours[key] == pytest.approx(value, abs=0.01), (path, key, ours[key], value)


@pytest.mark.train
@pytest.mark.slow
def test_eval_command_prints_json(tiny_export, tiny_data, capsys, last_json):
    xml = tiny_export["openvino"]["path"]
    assert cli.main(["model", "eval", "--model", xml, "--data", str(tiny_data), "--json",
                     "--threads", "1", "--no-progress"]) == 0
    out = last_json(capsys.readouterr().out)
    assert KEYS <= set(out)
    assert out["backend"] == "openvino" and out["split"] == "val" and out["images"] == 16
    assert out["model"] == xml and out["boxes"] == "input" and out["conf"] == 0.001
    assert 0.2 < out["mAP50"] <= 1 and 0 < out["mAP50_95"] < out["mAP50"]

    # --boxes image scores the clipped frame-pixel boxes the appliance reports
    assert cli.main(["model", "eval", "--model", tiny_export["onnx"]["path"], "--data",
                     str(tiny_data), "--json", "--boxes", "image", "--threads", "1",
                     "--no-progress"]) == 0
    img = last_json(capsys.readouterr().out)
    assert img["backend"] == "onnxruntime" and img["boxes"] == "image"
    assert img["mAP50"] == pytest.approx(out["mAP50"], abs=0.05)


@pytest.mark.parametrize("extra, message", [
    (["--model", "missing.onnx"], "no such file"),
    (["--data", "missing.yaml"], "no such file"),
    # the data set has no test split
    (["--split", "test"], "no 'test' split"),
    (["--conf", "2"], "--conf"),
    (["--max-det", "0"], "--max-det"),
    (["--box-merge-iou", "1.5"], "--box-merge-iou"),
    # ONNX Runtime cannot run OpenVINO IR
    (["--backend", "onnxruntime", "--model", "{xml}"], "runs .onnx artefacts"),
    # a checkpoint is not an artefact
    (["--model", "{pt}"], "expected an .onnx or OpenVINO .xml"),
    (["--limit", "0"], "--limit"),
])
def test_bad_arguments_exit_78(tmp_path, capsys, extra, message):
    data = _write_dataset(tmp_path, {"a.jpg": "0 0.5 0.5 0.2 0.2\n"})
    model = tmp_path / "m.onnx"
    model.write_bytes(b"\x08" * 100)
    (tmp_path / "m.xml").write_text("<net/>")
    (tmp_path / "m.pt").write_bytes(b"x")
    subst = {"{xml}": str(tmp_path / "m.xml"), "{pt}": str(tmp_path / "m.pt")}
    argv = ["model", "eval", "--model", str(model), "--data", str(data), *[subst.get(a, a) for a in extra]]
    assert cli.main(argv) == EX_CONFIG
    assert message in capsys.readouterr().err


def test_module_imports_without_torch():
    import subprocess
    import sys

    code = ("import sys, tomato_edge_tools.evaluate, tomato_edge_tools.quantise, tomato_edge_tools.export\n"
            "print(sorted(m for m in ('torch', 'ultralytics', 'nncf', 'openvino') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


# --- the metrics -------------------------------------------------------------------------

def _stats(images) -> dict:
    st = DetectionStats()
    for pred, conf, true in images:
        pred, true = np.asarray(pred, float).reshape(-1, 4), np.asarray(true, float).reshape(-1, 4)
        st.add(pred, np.asarray(conf, float), np.zeros(len(pred), int), true, np.zeros(len(true), int))
    return st.summary()


# ultralytics' 101-point AP tops out at 0.995: its curve drops to precision 0 at recall
# 1.0 itself, and the trapezoid loses half of the last 0.01 step. Ours must do the same.
PERFECT_AP = 0.995


def test_perfect_predictions_score_one():
    boxes = [[10, 10, 50, 60], [70, 20, 90, 90]]
    s = _stats([(boxes, [0.9, 0.8], boxes), (boxes[:1], [0.7], boxes[:1])])
    assert (s["precision"], s["recall"]) == pytest.approx((1, 1), abs=1e-6)
    assert (s["mAP50"], s["mAP50_95"]) == pytest.approx((PERFECT_AP, PERFECT_AP), abs=1e-9)
    assert s["images"] == 2 and s["labels"] == 3 and s["predictions"] == 3


def test_no_predictions_score_zero():
    s = _stats([([], [], [[0, 0, 10, 10]])])
    assert (s["precision"], s["recall"], s["mAP50"], s["mAP50_95"]) == (0, 0, 0, 0)


def test_iou_078_counts_at_six_of_ten_thresholds():
    # IoU 0.78: a hit at 0.50 .. 0.75, a miss at 0.80 .. 0.95
    s = _stats([([[0, 0, 10, 7.8]], [0.9], [[0, 0, 10, 10]])])
    assert s["mAP50"] == pytest.approx(PERFECT_AP, abs=1e-9)
    assert s["mAP50_95"] == pytest.approx(0.6 * PERFECT_AP, abs=1e-9)


def test_a_duplicate_is_a_false_positive_and_the_best_score_claims_the_label():
    iou = np.array([[0.62, 0.91]])  # one label; predictions in descending confidence
    tp = match_predictions(np.array([0, 0]), np.array([0]), iou)
    # the first (more confident) prediction claims the label at 0.50 .. 0.60 ...
    assert tp[0].tolist() == [t <= 0.62 for t in IOU_THRESHOLDS]
    # ... the second gets it only where the first could not: 0.65 .. 0.90
    assert tp[1].tolist() == [0.62 < t <= 0.91 for t in IOU_THRESHOLDS]
    # a prediction of another class never matches
    assert not match_predictions(np.array([1]), np.array([0]), np.array([[1.0]])).any()


def test_metrics_equal_ultralytics_on_random_cases():
    torch = pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    from types import SimpleNamespace

    from ultralytics.engine.validator import BaseValidator
    from ultralytics.utils import metrics as um

    rng = np.random.default_rng(0)
    fake = SimpleNamespace(iouv=torch.linspace(0.5, 0.95, 10))
    for _ in range(20):
        m, n, nc = int(rng.integers(1, 8)), int(rng.integers(1, 30)), int(rng.integers(1, 4))
        true = rng.uniform(0, 100, (m, 2))
        true = np.hstack([true, true + rng.uniform(5, 40, (m, 2))])
        pred = true[rng.integers(0, m, n)] + rng.normal(0, 4, (n, 4))
        pred[:, 2:] = np.maximum(pred[:, 2:], pred[:, :2] + 1)
        pc, tc = rng.integers(0, nc, n), rng.integers(0, nc, m)
        iou = box_iou(true, pred)
        np.testing.assert_allclose(iou, um.box_iou(torch.tensor(true), torch.tensor(pred)).numpy(), atol=1e-6)
        ours = match_predictions(pc, tc, iou)
        theirs = BaseValidator.match_predictions(fake, torch.tensor(pc), torch.tensor(tc), torch.tensor(iou))
        np.testing.assert_array_equal(ours, theirs.numpy())

    n = 400
    tp = rng.random((n, 10)) < np.linspace(0.8, 0.2, 10)
    conf = rng.random(n)
    pc, tc = rng.integers(0, 3, n), rng.integers(0, 3, 250)
    mine = ap_per_class(tp, conf, pc, tc)
    ref = um.ap_per_class(tp, conf, pc, tc)
    np.testing.assert_allclose(mine.precision, ref[2], atol=1e-9)
    np.testing.assert_allclose(mine.recall, ref[3], atol=1e-9)
    np.testing.assert_allclose(mine.ap, ref[5], atol=1e-9)


# --- the data set reader -----------------------------------------------------------------

def _write_dataset(root: Path, labels: dict[str, str], split: str = "val") -> Path:
    import cv2

    (root / "images" / split).mkdir(parents=True, exist_ok=True)
    (root / "labels" / split).mkdir(parents=True, exist_ok=True)
    for name, text in labels.items():
        cv2.imwrite(str(root / "images" / split / name), np.zeros((20, 40, 3), np.uint8))
        (root / "labels" / split / Path(name).with_suffix(".txt")).write_text(text)
    data = root / "data.yaml"
    data.write_text(f"path: {root}\ntrain: images/{split}\nval: images/{split}\nnames: [stem]\n")
    return data


def test_label_path_replaces_the_last_images_folder():
    assert label_path("/d/images/x/images/val/a.jpg") == Path("/d/images/x/labels/val/a.txt")


def test_read_labels_polygons_duplicates_and_errors(tmp_path, caplog):
    data = _write_dataset(tmp_path, {
        "box.jpg": "0 0.5 0.5 0.2 0.4\n0 0.5 0.5 0.2 0.4\n",  # a duplicate row: dropped
        "poly.jpg": "0 0.1 0.2 0.3 0.2 0.3 0.6 0.1 0.6\n",     # a polygon: its bounding box
        "bad.jpg": "3 0.5 0.5 0.2 0.2\n",                        # class 3 of 1
        "junk.jpg": "0 0.5 x 0.2 0.2\n",
        "empty.jpg": "",
    })
    ds = load_data_yaml(data)
    assert ds.names == ["stem"] and len(ds.images("val")) == 5
    img = tmp_path / "images" / "val"
    cls, xywh = read_labels(img / "box.jpg", 1)
    assert cls.tolist() == [0] and "duplicate" in caplog.text
    cls, xywh = read_labels(img / "poly.jpg", 1)
    np.testing.assert_allclose(xywh, [[0.2, 0.4, 0.2, 0.4]])
    assert read_labels(img / "empty.jpg", 1)[0].size == 0
    assert read_labels(tmp_path / "images" / "val" / "unlabelled.jpg", 1)[0].size == 0
    with pytest.raises(ConfigError, match="class ids"):
        read_labels(img / "bad.jpg", 1)
    with pytest.raises(ConfigError, match="not numbers"):
        read_labels(img / "junk.jpg", 1)


def test_data_yaml_forms(tmp_path, monkeypatch):
    data = _write_dataset(tmp_path / "set", {"a.jpg": "0 0.5 0.5 0.1 0.1\n"})
    _write_dataset(tmp_path / "set" / "inner", {"b.jpg": "0 0.5 0.5 0.1 0.1\n", "c.jpg": ""})
    monkeypatch.chdir(tmp_path)
    # a relative path is tried under the current folder first, as ultralytics does ...
    rel = tmp_path / "set" / "rel.yaml"
    rel.write_text("path: set\nval: [images/val, images/val]\nnames: {0: stem}\n")
    assert len(load_data_yaml(rel).images("val")) == 1  # listed twice, found once
    # ... then under the YAML's own folder
    rel.write_text("path: inner\nval: images/val\nnames: [stem]\n")
    assert [p.name for p in load_data_yaml(rel).images("val")] == ["b.jpg", "c.jpg"]
    # an image list
    (tmp_path / "set" / "list.txt").write_text("./images/val/a.jpg\n")
    lst = tmp_path / "set" / "list.yaml"
    lst.write_text("val: list.txt\nnames: [stem]\n")
    assert load_data_yaml(lst).images("val") == [(tmp_path / "set" / "images" / "val" / "a.jpg").resolve()]
    for text, message in (("- 1\n", "mapping"), ("val: x\n", "lacks names"), ("{", "YAML")):
        data.write_text(text)
        with pytest.raises(ConfigError, match=message):
            load_data_yaml(data)


# --- held-out conditions, rendered on the fly ---------------------------------------------

SHIPPED_DETECTOR = Path(__file__).resolve().parents[2] / "models" / "stem_fastmlca_n_fp32.onnx"


def test_scene_labels_are_the_rows_synth_writes():
    from edge.sim.dataset import yolo_label_lines
    from edge.sim.scene import render_scene
    from tomato_edge_tools._eval_data import scene_labels

    scene = render_scene(3)
    cls, xywhn = scene_labels(scene)
    rows = [[float(v) for v in line.split()] for line in yolo_label_lines(scene)]
    assert len(rows) == len(cls) > 0 and not cls.any()
    assert np.allclose(xywhn, np.asarray(rows)[:, 1:], atol=1e-6)


@pytest.mark.skipif(not SHIPPED_DETECTOR.is_file(), reason="no shipped detector")
def test_eval_conditions_scores_each_condition_apart(capsys, last_json):
    assert cli.main(["model", "eval", "--model", str(SHIPPED_DETECTOR), "--condition", "default",
                     "--condition", "hps_cast", "--scenes", "1", "--threads", "1", "--json",
                     "--no-progress"]) == 0
    out = last_json(capsys.readouterr().out)
    rows = out["conditions"]
    assert [r["condition"] for r in rows] == ["default", "hps_cast"]
    # A colour cast moves no stem: the same labels, scored apart.
    assert rows[0]["labels"] == rows[1]["labels"] > 0 and all(r["images"] == 1 for r in rows)
    assert out["mAP50"] == rows[0]["mAP50"] and out["scenes_per_condition"] == 1
    assert out["box_merge_iou"] is None                # plain NMS unless asked, as ultralytics val
    assert out["test_time_flip"] is False


@pytest.mark.skipif(not SHIPPED_DETECTOR.is_file(), reason="no shipped detector")
def test_eval_conditions_with_the_test_time_flip_scores_the_fused_output(capsys, last_json):
    from tomato_edge_tools.evaluate import evaluate_conditions

    common = dict(scenes=2, threads=1, progress=False)
    plain = evaluate_conditions(SHIPPED_DETECTOR, ["default"], **common)[0]
    flipped = evaluate_conditions(SHIPPED_DETECTOR, ["default"], flip=True, **common)[0]
    assert flipped["labels"] == plain["labels"] and flipped["mAP50_95"] != plain["mAP50_95"]
    assert cli.main(["model", "eval", "--model", str(SHIPPED_DETECTOR), "--condition", "default", "--scenes", "1",
                     "--threads", "1", "--test-time-flip", "--json", "--no-progress"]) == 0
    assert last_json(capsys.readouterr().out)["test_time_flip"] is True


@pytest.mark.skipif(not SHIPPED_DETECTOR.is_file(), reason="no shipped detector")
def test_eval_conditions_with_box_voting_moves_boxes_not_scores():
    from tomato_edge_tools.evaluate import evaluate_conditions

    common = dict(scenes=2, threads=1, progress=False)
    plain = evaluate_conditions(SHIPPED_DETECTOR, ["default"], **common)[0]
    voted = evaluate_conditions(SHIPPED_DETECTOR, ["default"], merge_iou=0.6, **common)[0]
    assert voted["labels"] == plain["labels"] and voted["predictions"] == plain["predictions"]
    assert voted["mAP50_95"] != plain["mAP50_95"]      # the same boxes, placed otherwise


@pytest.mark.parametrize("extra, message", [
    ([], "--data is needed"),
    (["--condition", "moonlight"], "backlit"),     # the known names are listed
    (["--condition", "backlit", "--scenes", "0"], "--scenes"),
])
def test_eval_conditions_bad_arguments_exit_78(tmp_path, capsys, extra, message):
    model = tmp_path / "m.onnx"
    model.write_bytes(b"\x08" * 100)
    assert cli.main(["model", "eval", "--model", str(model), *extra]) == EX_CONFIG
    assert message in capsys.readouterr().err


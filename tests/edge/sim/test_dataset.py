"""`tomato-edge synth` output: YOLO layout, labels, depth and ground truth files."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
import yaml

from edge.cli import main


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("synth")
    assert main(["synth", "--out", str(out), "--count", "20", "--seed", "3", "--preview", "1"]) == 0
    return out


def test_layout_and_split(dataset):
    counts = {s: len(list((dataset / "images" / s).glob("*.jpg"))) for s in ("train", "val", "test")}
    assert counts == {"train": 16, "val": 2, "test": 2}
    for kind, ext in (("labels", "txt"), ("depth", "png"), ("gt", "json")):
        for s, n in counts.items():
            assert len(list((dataset / kind / s).glob(f"*.{ext}"))) == n
    data = yaml.safe_load((dataset / "data.yaml").read_text())
    assert data["names"] == {0: "stem"} and data["train"] == "images/train"
    assert (dataset / "preview" / "scene_000000.png").is_file()


def test_labels_parse_as_yolo_and_lie_in_bounds(dataset):
    n = 0
    for f in (dataset / "labels").rglob("*.txt"):
        for line in f.read_text().splitlines():
            parts = line.split()
            assert len(parts) == 5 and parts[0] == "0"
            cx, cy, w, h = map(float, parts[1:])
            assert 0 < w <= 1 and 0 < h <= 1
            assert 0 <= cx - w / 2 and cx + w / 2 <= 1 and 0 <= cy - h / 2 and cy + h / 2 <= 1
            n += 1
    assert n >= 20


def test_depth_png_is_16_bit_and_matches_ground_truth_count(dataset):
    img = next((dataset / "depth" / "train").glob("*.png"))
    d = cv2.imread(str(img), cv2.IMREAD_UNCHANGED)
    assert d.dtype == np.uint16 and d.shape == (720, 1280)
    gt = json.loads((dataset / "gt" / "train" / img.with_suffix(".json").name).read_text())
    labels = (dataset / "labels" / "train" / img.with_suffix(".txt").name).read_text().splitlines()
    assert len(labels) == sum(s["labelled"] for s in gt["stems"])
    assert gt["intrinsics"]["width_px"] == 1280


def test_same_seed_same_files(dataset, tmp_path):
    assert main(["synth", "--out", str(tmp_path), "--count", "3", "--seed", "3"]) == 0
    for rel in ("labels/train/scene_000001.txt", "gt/train/scene_000002.json"):
        assert (tmp_path / rel).read_text() == (dataset / rel).read_text()


def test_ultralytics_loads_the_data_set(dataset):
    pytest.importorskip("ultralytics")
    from ultralytics.data.dataset import YOLODataset
    from ultralytics.data.utils import check_det_dataset

    data = check_det_dataset(str(dataset / "data.yaml"))
    assert data["nc"] == 1 and data["names"] == {0: "stem"}
    ds = YOLODataset(img_path=data["train"], data=data, task="detect", imgsz=320, augment=False)
    assert len(ds) == 16
    n_boxes = sum(len(lbl["cls"]) for lbl in ds.labels)
    assert n_boxes == sum(len(f.read_text().splitlines()) for f in (dataset / "labels" / "train").glob("*.txt"))


def test_data_yaml_says_which_scenes_made_it_and_the_card_repeats_it(dataset):
    import yaml

    made_by = yaml.safe_load((dataset / "data.yaml").read_text())["synth"]
    assert made_by == {"condition": "default", "seed": 3, "count": 20}
    pytest.importorskip("torch")
    from tomato_edge_tools.export import training_data

    assert "synthetic scenes (default), 20 from seed 3; images: train 16" in training_data(
        {"data": str(dataset / "data.yaml")})


def test_a_mixed_profile_takes_blocks_of_ten_from_each(dataset, tmp_path):
    """``default+hps_cast``: scenes 0-9 are the default set's own, 10-19 the cast's, so every split holds both."""
    from edge.sim.conditions import condition
    from edge.sim.dataset import scene_seed
    from edge.sim.scene import render_scene

    assert main(["synth", "--out", str(tmp_path), "--count", "20", "--seed", "3", "--condition",
                 "default+hps_cast"]) == 0
    for rel in ("gt/train/scene_000001.json", "gt/val/scene_000008.json", "gt/test/scene_000009.json"):
        assert (tmp_path / rel).read_text() == (dataset / rel).read_text()
    for rel in ("gt/train/scene_000011.json", "gt/val/scene_000018.json"):
        assert (tmp_path / rel).read_text() != (dataset / rel).read_text()
    cast = cv2.imread(str(tmp_path / "images/train/scene_000012.jpg"))
    expected = render_scene(scene_seed(3, 12), condition("hps_cast"), seq=12).frame.bgr
    assert np.abs(cast.astype(int) - expected.astype(int)).mean() < 3  # JPEG, not another scene
    assert yaml.safe_load((tmp_path / "data.yaml").read_text())["synth"]["condition"] == "default+hps_cast"


@pytest.mark.parametrize("name", ["default+", "default+nosuch"])
def test_a_bad_mixed_profile_is_refused_before_anything_is_written(tmp_path, capsys, name):
    from edge.errors import EX_USAGE

    assert main(["synth", "--out", str(tmp_path / "x"), "--count", "2", "--condition", name]) == EX_USAGE
    assert "--condition" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()

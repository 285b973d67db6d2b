"""Session fixtures for the export, quantise and eval tests: one tiny model that detects.

Comparing our evaluator with ultralytics' val, or FP32 with INT8, means nothing on
a model that finds nothing, so a FastMLCA-n is trained here, once per test session,
on 32 easy images: bright rectangles on dark noise, 320x192 (letterboxed to 160x96
plus padding, so the letterbox geometry is exercised), at imgsz 160. The recipe
(AdamW at 3e-3, batch 4 with an optimiser step per batch, no augmentation, no
warm-up) reaches mAP50 about 0.6 in 8 epochs, about 40 s on one busy core. The
export is made once as well; tests that alter artefacts copy them first.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

# Before ultralytics is first imported, in case a module of this folder imports it.
os.environ.setdefault("YOLO_OFFLINE", "1")

TINY_IMGSZ = 160
TINY_TRAIN = 32
TINY_VAL = 16
TINY_EPOCHS = 8


def make_rectangles_dataset(root: Path, *, n_train: int = TINY_TRAIN, n_val: int = TINY_VAL,
                            width: int = 320, height: int = 192, seed: int = 0) -> Path:
    """Bright rectangles (class 0, "stem") on dark noise, in YOLO layout; returns data.yaml."""
    import cv2

    rng = np.random.default_rng(seed)
    for split, count in (("train", n_train), ("val", n_val)):
        (root / "images" / split).mkdir(parents=True)
        (root / "labels" / split).mkdir(parents=True)
        for i in range(count):
            img = rng.integers(0, 60, (height, width, 3), dtype=np.uint8)
            rows = []
            for _ in range(int(rng.integers(1, 4))):
                w = int(rng.integers(width // 8, width // 3))
                h = int(rng.integers(height // 5, height // 2))
                x0, y0 = int(rng.integers(0, width - w)), int(rng.integers(0, height - h))
                colour = tuple(int(c) for c in rng.integers(120, 255, 3))
                cv2.rectangle(img, (x0, y0), (x0 + w - 1, y0 + h - 1), colour, -1)
                rows.append(f"0 {(x0 + w / 2) / width:.6f} {(y0 + h / 2) / height:.6f} "
                            f"{w / width:.6f} {h / height:.6f}")
            cv2.imwrite(str(root / "images" / split / f"{i:03d}.png"), img)
            (root / "labels" / split / f"{i:03d}.txt").write_text("\n".join(rows) + "\n")
    data = root / "data.yaml"
    data.write_text(f"path: {root}\ntrain: images/train\nval: images/val\nnames:\n  0: stem\n")
    return data


def _last_json(text: str) -> dict:
    for line in reversed(text.strip().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    raise AssertionError(f"no JSON line in output:\n{text[-2000:]}")


def _copy_artefact(path: Path, dest_dir: Path) -> Path:
    from edge.detect.card import card_path

    dest_dir.mkdir(parents=True, exist_ok=True)
    files = [path, card_path(path)] + ([path.with_suffix(".bin")] if path.suffix == ".xml" else [])
    for f in files:
        shutil.copy2(f, dest_dir / f.name)
    return dest_dir / path.name


@pytest.fixture(scope="session")
def last_json():
    """``last_json(text)``: the JSON object a command printed as its last stdout line."""
    return _last_json


@pytest.fixture(scope="session")
def copy_artefact():
    """``copy_artefact(path, dest_dir)``: copy an artefact with its card (and an IR's .bin)."""
    return _copy_artefact


@pytest.fixture(scope="session")
def rectangles_dataset():
    """The maker of the rectangles data set, for tests that need one of their own size."""
    pytest.importorskip("cv2")
    return make_rectangles_dataset


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory) -> Path:
    """data.yaml of the rectangles data set (32 train, 16 val images)."""
    pytest.importorskip("cv2")
    return make_rectangles_dataset(tmp_path_factory.mktemp("rectangles"))


@pytest.fixture(scope="session")
def tiny_weights(tmp_path_factory, tiny_data) -> Path:
    """best.pt of a FastMLCA-n trained on :func:`tiny_data` through `tomato-edge model train`."""
    torch = pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    from edge import cli

    torch.set_num_threads(1)
    project = tmp_path_factory.mktemp("runs")
    hyp = {"nbs": 4, "optimizer": "AdamW", "lr0": 0.003, "warmup_epochs": 0, "mosaic": 0,
           "scale": 0, "translate": 0, "hsv_h": 0, "hsv_s": 0, "hsv_v": 0}
    argv = ["model", "train", "--data", str(tiny_data), "--arch", "fastmlca-n",
            "--imgsz", str(TINY_IMGSZ), "--epochs", str(TINY_EPOCHS), "--batch", "4", "--seed", "0",
            "--project", str(project), "--name", "tiny", "--threads", "1", "--device", "cpu"]
    for k, v in hyp.items():
        argv += ["--hyp", f"{k}={v}"]
    assert cli.main(argv) == 0
    best = project / "tiny" / "weights" / "best.pt"
    assert best.is_file()
    return best


@pytest.fixture(scope="session")
def tiny_export(tmp_path_factory, tiny_weights, tiny_data) -> dict:
    """`tomato-edge model export` of :func:`tiny_weights`, both formats.

    Returns the command's JSON summary plus ``out``, the folder.
    Tests must not modify these files; copy them first (``copy_artefact``).
    """
    pytest.importorskip("openvino")
    import torch

    from edge import cli

    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("export")
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):  # capsys is per test; this fixture is per session
        rc = cli.main(["model", "export", "--weights", str(tiny_weights), "--out", str(out),
                       "--data", str(tiny_data), "--threads", "1"])
    assert rc == 0, buf.getvalue()[-3000:]
    summary = _last_json(buf.getvalue())
    summary["out"] = str(out)
    return summary


@pytest.fixture(scope="session")
def tiny_rect_export(tmp_path_factory, tiny_weights, tiny_data) -> dict:
    """`tomato-edge model export --input-hw 160x320` of :func:`tiny_weights`, both formats.

    Returns the command's JSON summary plus ``out``, the folder. Read-only, as :func:`tiny_export`.
    """
    pytest.importorskip("openvino")
    import torch

    from edge import cli

    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("export_rect")
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = cli.main(["model", "export", "--weights", str(tiny_weights), "--out", str(out),
                       "--input-hw", "160x320", "--data", str(tiny_data), "--threads", "1"])
    assert rc == 0, buf.getvalue()[-3000:]
    summary = _last_json(buf.getvalue())
    summary["out"] = str(out)
    return summary


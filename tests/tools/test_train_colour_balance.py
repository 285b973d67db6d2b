"""``model train --colour-balance grey_world``: balanced training images, kept on resume, written on the card."""

import json
import os

import numpy as np
import pytest

os.environ.setdefault("YOLO_OFFLINE", "1")

torch = pytest.importorskip("torch")
pytest.importorskip("ultralytics")
cv2 = pytest.importorskip("cv2")

from edge import cli  # noqa: E402
from edge.detect.colour import NORMALISATIONS, PLAIN, SIM_BALANCE_BGR, grey_world  # noqa: E402

pytestmark = [pytest.mark.train, pytest.mark.slow]

IMGSZ = 160
GREY_WORLD = NORMALISATIONS["grey_world"]


@pytest.fixture
def seen_by_the_trainer(monkeypatch):
    """What the run's data sets held at the first save; then stop, as a kill would."""
    from ultralytics.engine import trainer as trainer_mod

    original = trainer_mod.BaseTrainer.save_model
    seen = {}

    def save_model(self):
        for split, loader in (("train", self.train_loader), ("val", self.test_loader)):
            ds = loader.dataset
            seen[split] = {"class": type(ds).__name__, "images": [], "raw": []}
            for i in range(len(ds)):
                seen[split]["images"].append(ds.load_image(i)[0].copy())   # as the batches get it
                seen[split]["raw"].append(cv2.imread(ds.im_files[i]))   # IMGSZ wide already: not resized
        saved = original(self)
        if not seen.get("fired"):
            seen["fired"] = True
            raise KeyboardInterrupt
        return saved

    monkeypatch.setattr(trainer_mod.BaseTrainer, "save_model", save_model)
    return seen


def _normalisation(pt):
    ckpt = torch.load(pt, map_location="cpu", weights_only=False)
    return (ckpt["model"] or ckpt["ema"]).yaml.get("normalisation")


def test_balanced_training_resumes_balanced_and_exports_a_balanced_card(tmp_path, capsys, seen_by_the_trainer,
                                                                       rectangles_dataset):
    data = rectangles_dataset(tmp_path / "data", n_train=8, n_val=4, width=IMGSZ, height=96)
    project = tmp_path / "runs"
    argv = ["model", "train", "--data", str(data), "--arch", "fastmlca-n", "--imgsz", str(IMGSZ),
            "--epochs", "2", "--batch", "4", "--seed", "0", "--project", str(project), "--name", "gw",
            "--threads", "1", "--device", "cpu", "--cache", "ram"]
    assert cli.main([*argv, "--colour-balance", "grey_world"]) == 130   # stopped after epoch 1
    for split in ("train", "val"):
        assert seen_by_the_trainer[split]["class"] == "GreyWorldDataset"
        seen = seen_by_the_trainer[split]
        for im, raw in zip(seen["images"], seen["raw"], strict=True):   # from the RAM cache: balanced once
            assert not np.array_equal(im, raw)
            np.testing.assert_array_equal(im, grey_world(raw, SIM_BALANCE_BGR))
    last = project / "gw" / "weights" / "last.pt"
    assert _normalisation(last) == GREY_WORLD

    # Resumed without the flag: the checkpoint's balance is kept, not the flag's default.
    assert cli.main([*argv, "--resume"]) == 0
    best = project / "gw" / "weights" / "best.pt"
    assert _normalisation(best) == GREY_WORLD

    capsys.readouterr()
    out = tmp_path / "out"
    assert cli.main(["model", "export", "--weights", str(best), "--imgsz", str(IMGSZ), "--out", str(out),
                     "--formats", "onnx", "--no-eval"]) == 0
    card = json.loads((out / "stem_fastmlca_n_fp32.card.json").read_text())
    assert card["normalisation"] == GREY_WORLD
    assert card["training_command"].endswith("--colour-balance grey_world")


def test_plain_training_keeps_the_papers_normalisation(tmp_path, seen_by_the_trainer, rectangles_dataset):
    data = rectangles_dataset(tmp_path / "data", n_train=4, n_val=4, width=IMGSZ, height=96)
    argv = ["model", "train", "--data", str(data), "--arch", "fastmlca-n", "--imgsz", str(IMGSZ),
            "--epochs", "1", "--batch", "4", "--project", str(tmp_path / "runs"), "--name", "plain",
            "--threads", "1", "--device", "cpu"]
    assert cli.main(argv) == 130
    assert seen_by_the_trainer["train"]["class"] == "YOLODataset"
    for im, raw in zip(seen_by_the_trainer["train"]["images"], seen_by_the_trainer["train"]["raw"], strict=True):
        np.testing.assert_array_equal(im, raw)   # the drawn colours as they are
    assert _normalisation(tmp_path / "runs" / "plain" / "weights" / "last.pt") == PLAIN

"""``tomato-edge model train-ranker``: a tiny real run writes a model the appliance loads."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from edge.errors import EX_USAGE

pytest.importorskip("torch")
pytest.importorskip("onnx")

from edge import cli  # noqa: E402

pytestmark = [pytest.mark.train]


def test_a_tiny_run_writes_a_model_and_card_that_load(tmp_path, capsys):
    from edge.picking.ranker import IN_CHANNELS, N_SCALARS, PATCH_PX, StemRanker

    out = tmp_path / "r.onnx"
    rc = cli.main(["model", "train-ranker", "--count", "24", "--val-count", "12", "--epochs", "1",
                   "--channels", "4", "--candidates", "6", "--top-n", "4", "--threads", "1",
                   "--out", str(out), "--json", "--no-progress"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["train_stems"] == 24 and summary["val_stems"] == 12
    assert 0.0 <= summary["val_top1"] <= summary["val_any_in_top_n"] <= 1.0
    assert summary["onnx_max_abs_diff"] <= 1e-3
    ranker = StemRanker(out)
    assert ranker.top_n == 4 and ranker.card.metrics["val_top1"] == summary["val_top1"]
    scores = ranker.scores(np.zeros((3, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32),
                           np.zeros((3, N_SCALARS), np.float32))
    assert scores.shape == (3,) and np.all(np.isfinite(scores))


def test_collect_labels_a_piece_right_only_when_its_point_is_on_the_stem():
    from edge.config import load_config
    from tomato_edge_tools.train_ranker import collect

    data = collect(10, 40000, load_config(None), 6, progress=False)
    assert data["patches"].shape[:2] == (10, 6) and data["scalars"].shape == (10, 6, 3)
    assert not (data["right"] & ~data["used"]).any()               # only real pieces are right
    assert data["right"].any(1).mean() >= 0.8                       # most stems have a right piece
    assert np.all(np.diff(data["scalars"][:, :, 0], axis=1)[data["used"][:, 1:]] <= 0)   # best S first


@pytest.mark.parametrize(("argv", "message"), [
    (["--top-n", "8", "--candidates", "6"], "--top-n .* must be <= --candidates"),
    (["--out", "model.pt"], "must name an .onnx file"),
    (["--epochs", "0"], "--epochs must be >= 1"),
    (["--lr", "0"], "--lr must be > 0"),
    (["--condition", "dusk"], "no condition 'dusk'"),
])
def test_bad_arguments_are_refused(argv, message, tmp_path, capsys):
    assert cli.main(["model", "train-ranker", "--out", str(tmp_path / "r.onnx"), *argv]) == EX_USAGE
    assert re.search(message, capsys.readouterr().err)


def test_the_listwise_loss_favours_the_right_piece():
    import torch

    from tomato_edge_tools.train_ranker import listwise_loss, top1

    right = torch.tensor([[False, True, False]])
    used = torch.ones(1, 3, dtype=torch.bool)
    good = listwise_loss(torch.tensor([[0.0, 5.0, 0.0]]), right, used)
    bad = listwise_loss(torch.tensor([[5.0, 0.0, 0.0]]), right, used)
    assert float(good) < 0.02 < 4.0 < float(bad)
    assert top1(np.array([[0.0, 5.0, 0.0]]), right.numpy(), used.numpy(), 3) == 1.0
    assert top1(np.array([[0.0, 5.0, 0.0]]), right.numpy(), used.numpy(), 1) == 0.0

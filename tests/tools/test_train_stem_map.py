"""``tomato-edge model train-stem-map``: a tiny real run writes a model the appliance loads."""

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
    from edge.picking.learned import PATCH_PX
    from edge.picking.stem_map import IN_CHANNELS, StemMap

    out = tmp_path / "m.onnx"
    rc = cli.main(["model", "train-stem-map", "--count", "24", "--val-count", "12", "--epochs", "1",
                   "--width", "4", "--threads", "1", "--out", str(out), "--json", "--no-progress"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["train_stems"] == 24 and summary["val_stems"] == 12
    assert 0.0 <= summary["val_iou_median"] <= 1.0 and 0.0 <= summary["val_centre_on_stem"] <= 1.0
    assert summary["onnx_max_abs_diff"] <= 1e-4
    model = StemMap(out)
    assert model.card.metrics["val_iou_median"] == summary["val_iou_median"]
    prob = model.probabilities(np.zeros((3, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32))
    assert prob.shape == (3, PATCH_PX, PATCH_PX) and 0.0 <= prob.min() <= prob.max() <= 1.0


def test_collect_crops_as_the_path_and_targets_the_true_mask():
    from edge.config import load_config
    from tomato_edge_tools.train_stem_map import collect

    data = collect(10, 40000, load_config(None), progress=False)
    n = len(data["patches"])
    assert 8 <= n <= 10 and data["target"].shape == (n, 24, 24)
    assert len(data["box_masks"]) == n == len(data["centre_rows"])
    assert all(m.base is None for m in data["box_masks"])        # not views keeping whole scenes alive
    for target, truth, row in zip(data["target"], data["box_masks"], data["centre_rows"], strict=True):
        assert 0.0 < float(target.max()) <= 1.0                      # the stem is in its box
        # The share of stem in the patch is the share of stem in the box.
        assert abs(float(target.astype(np.float32).mean()) - truth.mean()) < 0.02
        assert 0 <= row < truth.shape[0]


def test_validation_metrics_score_a_perfect_map_as_perfect():
    from tomato_edge_tools.train_stem_map import validation_metrics

    truth = np.zeros((24, 24), bool)
    truth[:, 10:13] = True
    val = {"box_masks": [truth], "centre_rows": [12]}
    m = validation_metrics(truth[None].astype(np.float32), val, (0.5, None))
    assert m == {"val_iou_median": 1.0, "val_centre_on_stem": 1.0, "val_stems": 1}
    m = validation_metrics(np.roll(truth, 8, axis=1)[None].astype(np.float32), val, (0.5, None))
    assert m["val_iou_median"] == 0.0 and m["val_centre_on_stem"] == 0.0


def test_jittered_boxes_move_each_edge_by_at_most_the_share_and_stay_in_the_image():
    from tomato_edge_tools.eval_picking import jitter_box

    rng = np.random.default_rng(0)
    for _ in range(200):
        x1, y1, x2, y2 = jitter_box((10.0, 20.0, 30.0, 60.0), (64, 36), 0.25, rng)
        assert 0.0 <= x1 < x2 <= 36.0 and 0.0 <= y1 < y2 <= 64.0
        assert abs(x1 - 10) <= 5 and abs(y1 - 20) <= 10 and abs(y2 - 60) <= 10
        assert x2 - x1 >= 10 - 1e-9 and y2 - y1 >= 20 - 1e-9          # at least half the box is kept


def test_a_jittered_collection_differs_from_the_true_boxes_one():
    from edge.config import load_config
    from tomato_edge_tools.train_stem_map import collect

    true = collect(6, 40000, load_config(None), progress=False)
    moved = collect(6, 40000, load_config(None), progress=False, box_jitter=0.2)
    assert len(moved["patches"]) >= 5
    assert not np.array_equal(true["target"][:5], moved["target"][:5])


@pytest.mark.parametrize(("argv", "message"), [
    (["--out", "model.pt"], "must name an .onnx file"),
    (["--box-jitter", "0.7"], "--box-jitter must be in"),
    (["--epochs", "0"], "--epochs must be >= 1"),
    (["--width", "0"], "--width must be >= 1"),
    (["--lr", "0"], "--lr must be > 0"),
    (["--threads", "0"], "--threads must be >= 1"),
    (["--condition", "dusk"], "no condition 'dusk'"),
    (["--val-condition", "dusk"], "no condition 'dusk'"),
    (["--curve", "5,x"], "--curve must be stem counts"),
    (["--count", "100", "--curve", "100"], "--curve sizes must lie between"),
    (["--curve-count", "0"], "--curve-count must be >= 1"),
])
def test_bad_arguments_are_refused(argv, message, tmp_path, capsys):
    assert cli.main(["model", "train-stem-map", "--out", str(tmp_path / "m.onnx"), *argv]) == EX_USAGE
    assert re.search(message, capsys.readouterr().err)


def test_a_learning_curve_reports_each_size_on_every_held_out_condition(tmp_path, capsys):
    from edge.sim.conditions import HELD_OUT

    rc = cli.main(["model", "train-stem-map", "--count", "24", "--val-count", "8", "--epochs", "1", "--width", "4",
                   "--threads", "1", "--curve", "12", "--curve-count", "6", "--condition", "training",
                   "--out", str(tmp_path / "m.onnx"), "--json", "--no-progress"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    curve = summary["learning_curve"]
    assert [p["train_stems"] for p in curve] == [12, summary["train_stems"]]
    for point in curve:
        assert set(point["held_out"]) == set(HELD_OUT)
        assert all(1 <= m["val_stems"] <= 6 for m in point["held_out"].values())
    card = json.loads((tmp_path / "m.card.json").read_text())
    assert "(training)" in card["training_data"]


def test_collect_draws_the_scenes_of_the_options_given():
    from edge.config import load_config
    from edge.sim.conditions import TRAINING
    from tomato_edge_tools.train_stem_map import collect

    plain = collect(6, 40000, load_config(None), progress=False)
    randomised = collect(6, 40000, load_config(None), progress=False, options=TRAINING)
    assert len(randomised["patches"]) >= 4
    assert not np.array_equal(plain["patches"][:4], randomised["patches"][:4])


def test_collect_each_splits_the_count_among_profiles_and_joins_them_in_order():
    from tomato_edge_tools._learned_export import collect_each

    calls = []

    def collect(n, seed, *, options, tag):
        calls.append((n, seed, options, tag))
        return {"x": np.full(n, seed), "rows": [options] * n}

    out = collect_each(collect, 7, 40000, ["a", "b"], tag=1)
    assert calls == [(4, 40000, "a", 1), (3, 140000, "b", 1)]
    assert out["x"].tolist() == [40000] * 4 + [140000] * 3 and out["rows"] == ["a"] * 4 + ["b"] * 3


def test_a_run_on_two_profiles_says_so_in_its_card(tmp_path, capsys):
    rc = cli.main(["model", "train-stem-map", "--count", "12", "--val-count", "4", "--epochs", "1", "--width", "4",
                   "--threads", "1", "--condition", "default+training", "--out", str(tmp_path / "m.onnx"), "--json",
                   "--no-progress"])
    assert rc == 0
    assert json.loads(capsys.readouterr().out.strip().splitlines()[-1])["train_stems"] == 12
    assert "(default+training)" in json.loads((tmp_path / "m.card.json").read_text())["training_data"]

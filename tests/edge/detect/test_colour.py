"""Grey-world colour balance: the gains, the card's name for it, and the runtime that follows the card."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from edge.artefacts import card_path
from edge.detect.card import load_card
from edge.detect.colour import (
    MAX_GAIN,
    NORMALISATIONS,
    PLAIN,
    SIM_BALANCE_BGR,
    balance_target,
    grey_world,
    grey_world_gains,
    grey_world_name,
    mean_balance,
)
from edge.detect.preprocess import InputWriter
from edge.detect.settings import DetectorConfig
from edge.detect.yolo import input_balance
from edge.errors import ModelError

HPS_GAIN_BGR = (0.55, 0.95, 1.35)   # an orange cast: blue down, red up


def _scene_like(seed=0, hw=(90, 160)):
    """Leaf-green noise with a few red blobs: roughly the balance of a greenhouse frame."""
    rng = np.random.default_rng(seed)
    img = np.empty((*hw, 3), np.float32)
    img[..., 0], img[..., 1], img[..., 2] = 60, 100, 70
    img += rng.normal(0, 20, img.shape)
    img[10:30, 20:50] = (40, 40, 170)
    return np.clip(img, 0, 255).astype(np.uint8)


def _cast(img, gains):
    return np.clip(img.astype(np.float32) * np.asarray(gains, np.float32), 0, 255).astype(np.uint8)


def test_a_colour_cast_is_divided_out():
    neutral = _scene_like()
    cast = _cast(neutral, HPS_GAIN_BGR)
    a, b = grey_world(neutral), grey_world(cast)
    assert np.abs(cast.astype(int) - neutral).mean() > 15          # the cast is large ...
    assert np.abs(a.astype(int) - b).mean() < 3                    # ... and gone after the balance
    assert mean_balance([b]) == pytest.approx(SIM_BALANCE_BGR, abs=0.01)


def test_gains_are_clipped_and_a_black_frame_is_left_alone():
    red = np.zeros((8, 8, 3), np.uint8)
    red[..., 2] = 200
    red[..., 1] = 1
    gains = grey_world_gains(red)
    assert gains.max() == pytest.approx(MAX_GAIN) and gains.min() == pytest.approx(1 / MAX_GAIN)
    np.testing.assert_array_equal(grey_world_gains(np.zeros((4, 4, 3), np.uint8)), np.ones(3, np.float32))


def test_the_cards_name_round_trips_and_unknown_ones_are_refused():
    assert balance_target(PLAIN) is None
    assert balance_target(NORMALISATIONS["grey_world"]) == SIM_BALANCE_BGR
    assert balance_target(grey_world_name((1.0, 1.0, 1.0))) == (1.0, 1.0, 1.0)
    for bad in ("(x-mean)/std", "grey_world(1:1:1)", "grey_world(3.000:0.000:0.000),x/255",
                "grey_world(0.5:0.5:0.5),x/255"):
        with pytest.raises(ValueError, match="normalisation|target"):
            balance_target(bad)


def test_sim_balance_is_the_default_scenes_measured_balance():
    """The constant is what its comment says: the mean balance of 60 default scenes from seed 700000."""
    from edge.sim.conditions import condition
    from edge.sim.scene import render_scene

    frames = [render_scene(700000 + i, condition("default"), seq=i).frame.bgr for i in range(60)]
    assert mean_balance(frames) == pytest.approx(SIM_BALANCE_BGR, abs=0.0015)


def test_input_writer_balances_as_training_does_and_saturates_the_same():
    cast = _cast(_scene_like(hw=(64, 64)), HPS_GAIN_BGR)
    t = np.zeros((1, 3, 64, 64), np.float32)
    InputWriter(t, balance_bgr=SIM_BALANCE_BGR).write(cast)
    trained_on = grey_world(cast)[..., ::-1].transpose(2, 0, 1)[None] / np.float32(255)   # RGB, x/255
    assert t.max() <= 1.0
    np.testing.assert_allclose(t, trained_on, atol=1.01 / 255)   # rounding to uint8 at most
    plain = np.zeros_like(t)
    InputWriter(plain).write(cast)
    np.testing.assert_allclose(plain, cast[..., ::-1].transpose(2, 0, 1)[None] / np.float32(255), atol=1e-6)


class _Card:
    def __init__(self, normalisation):
        self.normalisation = normalisation


@pytest.mark.parametrize("normalisation,mode,expected", [
    (PLAIN, "model", None),
    (PLAIN, "grey_world", SIM_BALANCE_BGR),
    (PLAIN, "none", None),
    (grey_world_name((1.0, 1.0, 1.0)), "model", (1.0, 1.0, 1.0)),
    (grey_world_name((1.0, 1.0, 1.0)), "grey_world", (1.0, 1.0, 1.0)),   # a balanced model keeps its own
    (grey_world_name((1.0, 1.0, 1.0)), "none", None),
])
def test_the_runtime_follows_the_card_and_the_config(normalisation, mode, expected, caplog):
    got = input_balance(_Card(normalisation), DetectorConfig(colour_balance=mode), source="m.onnx")
    assert got == expected
    assert ("was trained on grey-world balanced frames" in caplog.text) == (mode == "none" and normalisation != PLAIN)


def test_an_unknown_normalisation_is_a_model_error():
    with pytest.raises(ModelError, match="normalisation '\\(x-mean\\)/std'.*implements"):
        input_balance(_Card("(x-mean)/std"), DetectorConfig(), source="m.onnx")


def test_a_balanced_card_balances_the_detectors_input(tiny_model, tmp_path):
    """An artefact whose card names the balance gets balanced input; the same bytes with a plain card do not."""
    from edge.artefacts import write_card
    from edge.detect.registry import build_detector

    dst = tmp_path / tiny_model.onnx.name
    shutil.copy(tiny_model.onnx, dst)
    card = load_card(tiny_model.onnx).model_copy(update={"normalisation": NORMALISATIONS["grey_world"]})
    write_card(dst, card)
    assert card_path(dst).is_file()
    frame = _cast(_scene_like(hw=(180, 320)), HPS_GAIN_BGR)
    tensors = {}
    for name, path in (("balanced", dst), ("plain", tiny_model.onnx)):
        det = build_detector(DetectorConfig(backend="onnxruntime", model_path=str(path), precision="fp32",
                                            threads=1, warmup_runs=1))
        det.preprocess(frame)
        tensors[name] = det.engine.input.copy()
    writer_out = np.zeros_like(tensors["plain"])
    InputWriter(writer_out, balance_bgr=SIM_BALANCE_BGR).write(frame)
    np.testing.assert_array_equal(tensors["balanced"], writer_out)
    assert np.abs(tensors["balanced"] - tensors["plain"]).mean() > 0.02

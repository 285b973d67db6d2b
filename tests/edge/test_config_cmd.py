"""``tomato-edge config --check`` refuses what ``run`` would, the model file named included."""

from __future__ import annotations

import json
import shutil

import pytest

from edge.cli import main
from edge.detect.card import card_path
from edge.detect.shipped import shipped_models_dir


@pytest.fixture
def model(tmp_path):
    src = shipped_models_dir() / "stem_fastmlca_n_fp32.onnx"
    dst = tmp_path / src.name
    shutil.copy(src, dst)
    shutil.copy(card_path(src), card_path(dst))
    return dst


def _config(tmp_path, model_path, **detector):
    p = tmp_path / "config.yaml"
    fields = {"backend": "onnxruntime", "model_path": str(model_path), **detector}
    p.write_text(f"detector: {json.dumps(fields)}\n")
    return p


def _edit(path, **changes):
    raw = json.loads(card_path(path).read_text())
    raw.update(changes)
    card_path(path).write_text(json.dumps(raw))


# (what is wrong with the model the config names, message)
CASES = [
    (lambda m: m.unlink(), "model file not found"),
    (lambda m: card_path(m).unlink(), "model card not found"),
    (lambda m: m.write_bytes(m.read_bytes()[:-1]), "does not match its card"),
    (lambda m: _edit(m, class_names=["stem", "leaf"]), "was edited after it was written"),
]


@pytest.mark.parametrize("damage,message", CASES, ids=["no model", "no card", "truncated", "edited card"])
def test_check_refuses_a_model_the_config_names(model, tmp_path, capsys, damage, message):
    damage(model)
    assert main(["config", "--check", str(_config(tmp_path, model))]) == 78
    assert message in capsys.readouterr().err


def test_check_refuses_a_card_the_detector_section_contradicts(model, tmp_path, capsys):
    assert main(["config", "--check", str(_config(tmp_path, model, imgsz=320))]) == 78
    assert "detector.imgsz=320" in capsys.readouterr().err


def test_check_accepts_a_good_model(model, tmp_path, capsys):
    p = _config(tmp_path, model)
    assert main(["config", "--check", str(p)]) == 0
    assert capsys.readouterr().out == f"{p}: valid\n"

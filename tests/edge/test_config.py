"""The one config: defaults, validation, and exit 78 naming the bad field."""

from __future__ import annotations

import subprocess
import sys

import pytest

from edge.cli import main
from edge.config import AppConfig, config_reference_markdown, load_config, parse_config
from edge.errors import ConfigError


def test_defaults_need_no_file():
    cfg = load_config(None)
    assert cfg == AppConfig()
    assert cfg.picking.secondary_k_mm == pytest.approx(215.68)
    assert cfg.picking.depth_window_mm == (400, 1000)


def test_every_field_has_a_description():
    for name, section in AppConfig.model_fields.items():
        assert section.description, name
        for key, f in section.annotation.model_fields.items():
            assert f.description, f"{name}.{key}"


def test_reference_lists_every_field():
    ref = config_reference_markdown()
    for name, section in AppConfig.model_fields.items():
        for key in section.annotation.model_fields:
            assert f"`{key}`" in ref, f"{name}.{key}"


@pytest.mark.parametrize("yaml_text, field, given", [
    ("camera:\n  fsp: 30\n", "camera.fsp", "30"),                 # unknown key (typo)
    ("camera:\n  fps: fast\n", "camera.fps", "fast"),             # wrong type
    ("camera:\n  fps: 500\n", "camera.fps", "500"),               # out of range
    ("picking:\n  k_min: 5\n  k_max: 3\n", "picking", "k_min"),   # inconsistent pair
    ("detector:\n  backend: tensorrt\n", "detector.backend", "tensorrt"),  # not a choice
    ("geometry:\n  T_base_cam: [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n",
     "geometry.T_base_cam", "rigid"),                             # not a rigid transform
    ("- just\n- a list\n", "mapping", "list"),                    # not a mapping at all
    ("camera: [unclosed\n", "not valid YAML", "camera"),          # broken YAML
])
def test_bad_config_exits_78_naming_the_field(tmp_path, capsys, yaml_text, field, given):
    p = tmp_path / "bad.yaml"
    p.write_text(yaml_text)
    assert main(["config", "--check", str(p)]) == 78
    err = capsys.readouterr().err
    assert field in err and given in err
    assert "Traceback" not in err


def test_missing_file_exits_78(tmp_path, capsys):
    assert main(["run", "--config", str(tmp_path / "nope.yaml")]) == 78
    assert "not found" in capsys.readouterr().err


def test_bad_config_exit_status_from_the_real_command(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("service:\n  log_level: LOUD\n")
    r = subprocess.run([sys.executable, "-m", "edge.cli", "run", "--config", str(p)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 78
    assert "service.log_level" in r.stderr and "LOUD" in r.stderr and "Traceback" not in r.stderr


def test_good_config_file_round_trips(tmp_path):
    p = tmp_path / "good.yaml"
    p.write_text("camera:\n  fps: 30\npicking:\n  k_max: 4\n")
    cfg = load_config(p)
    assert cfg.camera.fps == 30 and cfg.picking.k_max == 4
    assert parse_config(cfg.model_dump(mode="json")) == cfg


def test_parse_config_rejects_unknown_section():
    with pytest.raises(ConfigError, match="unknown key 'cameras'"):
        parse_config({"cameras": {}})

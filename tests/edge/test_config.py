"""The one config: defaults, validation, and exit 78 naming the bad field."""

from __future__ import annotations

import subprocess
import sys

import pytest
from pydantic import ValidationError

from edge.cli import main
from edge.config import AppConfig, config_reference_markdown, load_config, parse_config
from edge.errors import ConfigError, PickingError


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
    ("camera: {fps: 30}\ncamera: {fps: 15}\n", "camera", "twice"),  # duplicate key, last would win
    ("camera:\n  fps: 30\n  fps: 15\n", "camera.fps", "lines 2 and 3"),  # duplicate inside a section
    # inverted envelope: every point outside, zero targets and exit 0
    ("geometry: {envelope_min_mm: [2000,2000,2000], envelope_max_mm: [-2000,-2000,-2000]}\n",
     "geometry.envelope_max_mm", "on x"),
    ("geometry: {envelope_max_mm: [1000, 1000, -2000]}\n",       # empty on one axis only
     "geometry.envelope_max_mm", "on z"),
    ("geometry: {envelope_min_mm: [.nan, 0, 0]}\n", "geometry.envelope_min_mm.0", "nan"),  # NaN corner
    ("geometry: {envelope_max_mm: [.inf, .inf, .inf]}\n", "geometry.envelope_max_mm", "inf"),  # check off
    ("geometry: {envelope_min_mm: [-.inf, 0, 0]}\n", "geometry.envelope_min_mm.0", "-inf"),
    ("geometry:\n  T_base_cam: [[1,0,0,.nan],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n",
     "geometry.T_base_cam", "nan"),                               # NaN in the transform
    ("picking: {secondary_k_mm: .inf}\n", "picking.secondary_k_mm", "inf"),  # another stage's section
    ("camera: {open_timeout_s: .nan}\n", "camera.open_timeout_s", "nan"),
])
def test_bad_config_exits_78_naming_the_field(tmp_path, capsys, yaml_text, field, given):
    p = tmp_path / "bad.yaml"
    p.write_text(yaml_text)
    assert main(["config", "--check", str(p)]) == 78
    err = capsys.readouterr().err
    assert field in err and given in err
    assert "Traceback" not in err


def test_config_that_is_not_utf8_exits_78(tmp_path, capsys):
    p = tmp_path / "latin1.yaml"
    p.write_bytes(b'detector: {backend: oracle}\nlink: {port: "/dev/\xff"}\n')
    assert main(["config", "--check", str(p)]) == 78
    err = capsys.readouterr().err
    assert "not UTF-8" in err and "line 2" in err and "Traceback" not in err


def test_alias_bomb_is_refused_at_once(tmp_path, capsys):
    # 334 bytes that expand to 9**9 values: validation and its error message never ended.
    lines = ["detector: {backend: oracle}", "a: &a [x,x,x,x,x,x,x,x,x]"]
    lines += [f"{n}: &{n} [{','.join([f'*{p}'] * 9)}]" for p, n in zip("abcdefgh", "bcdefghi", strict=True)]
    p = tmp_path / "bomb.yaml"
    p.write_text("\n".join(lines) + "\n")
    assert main(["config", "--check", str(p)]) == 78
    err = capsys.readouterr().err
    assert "refused" in err and "aliases" in err and len(err) < 500


def test_error_message_quotes_a_huge_value_short():
    # Shared references, as YAML aliases make them: 9**6 strings behind 55 lists.
    value = ["x"] * 9
    for _ in range(5):
        value = [value] * 9
    with pytest.raises(ConfigError) as err:
        parse_config({"detector": {"backend": "oracle"}, "huge": value, "x" * 10_000: 1})
    message = str(err.value)
    assert "unknown key 'huge'" in message and "..." in message
    assert len(message) < 1000


def test_error_message_lists_a_bounded_number_of_problems():
    with pytest.raises(ConfigError) as err:
        parse_config({f"section{i}": {} for i in range(5000)})
    lines = str(err.value).splitlines()
    assert len(lines) == 22 and lines[-1].strip() == "... and 4980 more"


def test_oversized_config_file_is_refused(tmp_path, capsys):
    p = tmp_path / "big.yaml"
    p.write_text("# padding\n" * 30_000)
    assert main(["config", "--check", str(p)]) == 78
    assert "bytes: not a config" in capsys.readouterr().err


def _float_fields():
    """(section, key, value with one non-finite number) for every float field of the defaults."""
    defaults = AppConfig()
    for section in AppConfig.model_fields:
        model = getattr(defaults, section)
        for key in type(model).model_fields:
            value = getattr(model, key)
            if isinstance(value, float):
                yield section, key, lambda bad: bad
            elif isinstance(value, tuple) and value and isinstance(value[0], float):
                yield section, key, lambda bad, v=value: [bad, *v[1:]]
            elif isinstance(value, tuple) and value and isinstance(value[0], tuple):
                yield section, key, lambda bad, v=value: [[bad, *v[0][1:]], *v[1:]]


@pytest.mark.parametrize("bad", [float("nan"), "nan", float("inf"), float("-inf")])
def test_no_float_field_of_any_section_takes_a_non_finite_number(bad):
    fields = list(_float_fields())
    assert len(fields) > 10
    for section, key, with_bad in fields:
        with pytest.raises(ConfigError) as err:
            parse_config({section: {key: with_bad(bad)}})
        # Named as the section's own check names it, or as the config-wide check does.
        assert f"'{section}" in str(err.value) and key in str(err.value), (section, key, str(err.value))


def test_envelope_corners_may_touch_nothing_else():
    cfg = parse_config({"geometry": {"envelope_min_mm": [-1, -1, 0], "envelope_max_mm": [1, 1, 0.5]}})
    assert cfg.geometry.envelope_max_mm == (1.0, 1.0, 0.5)
    with pytest.raises(ConfigError, match="on y"):
        parse_config({"geometry": {"envelope_min_mm": [0, 1, 0], "envelope_max_mm": [1, 1, 1]}})


def test_config_and_picking_path_share_one_rigid_check():
    from edge.config import GeometryConfig
    from edge.picking.geometry import check_rigid

    bad = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, -1, 0), (0, 0, 0, 1))   # a reflection: det -1
    with pytest.raises(PickingError) as direct:
        check_rigid(bad)
    with pytest.raises(ValidationError) as via_config:
        GeometryConfig(T_base_cam=bad)
    assert str(direct.value) in str(via_config.value)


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

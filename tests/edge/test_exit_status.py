"""One table from error family to exit status, each row checked through the command."""

from __future__ import annotations

import re
import sys
import types
from pathlib import Path

import pytest

from edge import cli
from edge.errors import (
    EXIT_STATUS,
    CameraError,
    ConfigError,
    DependencyError,
    ModelConfigError,
    ModelError,
    ModelRuntimeMissingError,
    PickingError,
    TomatoEdgeError,
    UsageError,
    exit_status_of,
)
from firmware_link.errors import LinkError, TargetValueError

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def fake_command(monkeypatch):
    """``tomato-edge fake`` runs the function the test gives it."""
    module = types.ModuleType("fake_exit_status_cmd")
    module.add_arguments = lambda parser: parser.add_argument("--config", default=None)
    monkeypatch.setitem(sys.modules, module.__name__, module)
    monkeypatch.setitem(cli.COMMANDS, (None, "fake"), (module.__name__, "raises what the test says"))

    def install(body):
        module.main = body
    return install


def _raise(error):
    def body(_args):
        raise error
    return body


# (error raised by a command, exit status, text of the one stderr line)
ROWS = [
    (UsageError("--frames must be at least 1"), 64, "--frames must be at least 1"),
    (ConfigError("invalid config: 'camera.fps'"), 78, "camera.fps"),
    (ModelConfigError("model file not found: /nope.onnx (detector.model_path)"), 78, "detector.model_path"),
    (DependencyError("this command needs 'torch'"), 69, "needs 'torch'"),
    (ModelRuntimeMissingError("detector backend 'openvino' needs openvino"), 69, "needs openvino"),
    (CameraError("D455 vanished"), 69, "CameraError: D455 vanished"),
    (ModelError("ONNX Runtime failed on m.onnx"), 65, "ModelError: ONNX Runtime failed"),
    (LinkError("serial port /dev/ttyACM0 vanished"), 74, "LinkError: serial port"),   # not a TomatoEdgeError
    (TargetValueError("x is NaN"), 74, "TargetValueError: x is NaN"),
    (PickingError("ROI is empty"), 70, "PickingError: ROI is empty"),
    (TomatoEdgeError("something else"), 70, "TomatoEdgeError: something else"),
]


@pytest.mark.parametrize("error,status,text", ROWS, ids=lambda v: type(v).__name__ if isinstance(v, Exception) else "")
def test_each_family_exits_with_its_status(fake_command, capsys, error, status, text):
    fake_command(_raise(error))
    assert cli.main(["fake"]) == status
    err = capsys.readouterr().err
    assert text in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    # The type is named where the message alone would not say what failed.
    assert ("Error:" in err) == (not isinstance(error, (UsageError, ConfigError, DependencyError)))


def test_interrupt_exits_130_quietly(fake_command, capsys):
    fake_command(_raise(KeyboardInterrupt()))
    assert cli.main(["fake"]) == 130
    assert capsys.readouterr().err == ""


def test_a_bug_keeps_its_traceback(fake_command):
    fake_command(_raise(ZeroDivisionError("bug")))
    with pytest.raises(ZeroDivisionError):
        cli.main(["fake"])
    assert exit_status_of(ZeroDivisionError()) is None


def test_a_command_refusing_its_arguments_is_a_usage_error(fake_command, capsys):
    # The idiom of the commands: raise SystemExit("message").
    fake_command(_raise(SystemExit("tomato-edge fake: --count must be at least 1")))
    assert cli.main(["fake"]) == 64
    assert capsys.readouterr().err.strip() == "tomato-edge fake: --count must be at least 1"


def test_a_command_status_passes_through(fake_command):
    fake_command(lambda _args: 3)
    assert cli.main(["fake"]) == 3
    fake_command(_raise(SystemExit(5)))
    with pytest.raises(SystemExit) as e:
        cli.main(["fake"])
    assert e.value.code == 5


def test_bad_command_line_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["run", "--frames", "many"])
    assert e.value.code == 64
    assert "invalid int value" in capsys.readouterr().err


def test_missing_command_module_is_unavailable(monkeypatch, capsys):
    monkeypatch.setitem(cli.COMMANDS, (None, "fake"), ("tomato_edge_no_such_module", "missing"))
    assert cli.main(["fake"]) == 69
    assert "'tomato_edge_no_such_module', which is not installed" in capsys.readouterr().err


def test_run_frames_zero_is_a_usage_error(capsys):
    assert cli.main(["run", "--demo", "--frames", "0"]) == 64
    assert capsys.readouterr().err.startswith("tomato-edge: --frames must be at least 1")


def test_missing_model_path_exits_78_through_the_command(fake_command, tmp_path, capsys):
    # What `run` does first: load the config, then build the detector it names.
    from edge.config import load_config
    from edge.detect.registry import build_detector

    fake_command(lambda args: build_detector(load_config(args.config).detector) and 0)
    p = tmp_path / "nomodel.yaml"
    p.write_text("detector: {backend: onnxruntime, model_path: /nope.onnx}\n")
    assert cli.main(["fake", "--config", str(p)]) == 78
    assert "model file not found: /nope.onnx (detector.model_path)" in capsys.readouterr().err


def test_model_config_error_is_both_families():
    # The demo falls back on a model error; the exit status is the config's.
    error = ModelConfigError("x")
    assert isinstance(error, ModelError) and isinstance(error, ConfigError)
    assert exit_status_of(error) == 78


def test_no_row_shadows_a_later_one():
    families = [family for family, _ in EXIT_STATUS]
    for i, family in enumerate(families):
        earlier = [f for f in families[:i] if issubclass(family, f)]
        assert not earlier, f"{family.__name__} is shadowed by {earlier[0].__name__}"


def test_readme_documents_the_table():
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## The `tomato-edge` command"):]
    section = section[:section.index("\n## ", 1)]
    for family, status in EXIT_STATUS:
        row = re.search(rf"^\| `{status}` .*`{family.__name__}`", section, re.M)
        assert row, f"README's exit-status table lacks {family.__name__} -> {status}"


def test_one_definition_of_ex_config():
    text = "\n".join(p.read_text() for p in (ROOT / "edge").rglob("*.py"))
    assert len(re.findall(r"^EX_CONFIG\s*=", text, re.M)) == 1


def test_a_reader_closing_stdout_early_ends_the_command_quietly():
    import subprocess

    # A real pipe whose reader is gone before the command writes its 20 kB.
    proc = subprocess.Popen([sys.executable, "-m", "edge.cli", "config", "--reference"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 141, err
    assert "Traceback" not in err and "BrokenPipeError" not in err

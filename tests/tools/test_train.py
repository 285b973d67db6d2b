"""``tomato-edge model train``: options, defaults and refusals (no torch needed)."""

import subprocess
import sys

import pytest

from edge import cli
from edge.errors import EX_CONFIG, ConfigError
from tomato_edge_tools import train


def _parse(*argv):
    parser = cli.build_parser(only=("model", "train"))
    return parser.parse_args(["model", "train", *argv])


@pytest.fixture
def data_yaml(tmp_path):
    path = tmp_path / "data.yaml"
    path.write_text(f"path: {tmp_path}\ntrain: images/train\nval: images/val\nnames:\n  0: stem\n")
    return path


def test_defaults_are_the_papers_table_2(data_yaml):
    args = _parse("--data", str(data_yaml))
    assert (args.imgsz, args.epochs, args.batch, args.workers) == (640, 200, 64, 16)
    assert args.arch == "fastmlca-n" and args.seed == 0
    assert args.resume is None and args.cache == "none" and not args.rect


def test_overrides_are_identical_across_archs(data_yaml):
    # The comparison table is only fair if both models train with the same settings.
    common = ["--data", str(data_yaml), "--epochs", "3", "--batch", "8", "--name", "x"]
    a = train._overrides(_parse(*common, "--arch", "fastmlca-n"), data_yaml, "x")
    b = train._overrides(_parse(*common, "--arch", "yolov8n"), data_yaml, "x")
    assert a == b
    assert a["pretrained"] is False  # nothing to download
    assert a["project"].startswith("/")  # ultralytics would move a relative one under its runs_dir


def test_resume_flag_forms(data_yaml, tmp_path):
    assert _parse("--data", str(data_yaml), "--resume").resume == "auto"
    assert _parse("--data", str(data_yaml), "--resume", "w/last.pt").resume == "w/last.pt"


def test_init_weights_start_a_new_run_from_a_checkpoint(data_yaml, tmp_path):
    ckpt = tmp_path / "best.pt"
    ckpt.write_bytes(b"checkpoint")
    args = _parse("--data", str(data_yaml), "--init-weights", str(ckpt))
    assert train._overrides(args, data_yaml, "x")["pretrained"] == str(ckpt.resolve())
    both = _parse("--data", str(data_yaml), "--init-weights", str(ckpt), "--resume", str(ckpt))
    with pytest.raises(ConfigError, match="give one of them"):
        train.main(both)


def test_help_documents_cpu_settings(capsys):
    with pytest.raises(SystemExit):
        _parse("--help")
    out = capsys.readouterr().out
    for word in ("On a CPU", "--cache ram", "--rect", "--threads", "--resume", "multiple of 160"):
        assert word in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--imgsz", "600"], "multiple of 160"),  # MLCA's grid
        (["--imgsz", "608"], "multiple of 160"),  # fine for YOLOv8, not for FastMLCA
        (["--arch", "yolov8n", "--imgsz", "600"], "multiple of 32"),
        (["--arch", "fastmlca-m"], "unknown arch"),
        (["--epochs", "0"], "--epochs must be at least 1"),
        (["--batch", "0"], "--batch must be at least 1"),
        (["--resume"], "no checkpoint at"),
        (["--resume", "/nonexistent/last.pt"], "no checkpoint at"),
        (["--init-weights", "/nonexistent/best.pt"], "no such PyTorch checkpoint"),
        (["--init-weights", "data.yaml"], "no such PyTorch checkpoint"),
    ],
)
def test_bad_options_are_config_errors(data_yaml, tmp_path, argv, message):
    args = _parse("--data", str(data_yaml), "--project", str(tmp_path / "runs"), *argv)
    with pytest.raises(ConfigError, match=message):
        train.main(args)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "no such file"),
        ("train: [a\n", "not valid YAML"),
        ("- a list\n", "must be a mapping"),
        ("train: images/train\nval: images/val\n", "lacks names"),
    ],
)
def test_bad_data_yaml(tmp_path, content, message):
    path = tmp_path / "data.yaml"
    if content is not None:
        path.write_text(content)
    with pytest.raises(ConfigError, match=message):
        train.main(_parse("--data", str(path)))


def test_cli_exits_with_config_status(tmp_path, capsys):
    rc = cli.main(["model", "train", "--data", str(tmp_path / "missing.yaml")])
    assert rc == EX_CONFIG
    assert "no such file" in capsys.readouterr().err


def test_module_imports_without_torch():
    code = (
        "import sys, tomato_edge_tools.train as t; "
        "print('torch' in sys.modules, 'ultralytics' in sys.modules, callable(t.main))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False", "True"]

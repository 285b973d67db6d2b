"""The `tomato-edge` command: every subcommand has its own help; `run` stays lean."""

from __future__ import annotations

import subprocess
import sys

import pytest

from edge.cli import COMMANDS, main


def test_top_level_help_lists_every_command(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    for group, name in COMMANDS:
        assert (group or name) in out


@pytest.mark.parametrize("key", sorted(COMMANDS, key=lambda k: (k[0] or "", k[1])),
                         ids=lambda k: " ".join(p for p in k if p))
def test_each_subcommand_has_its_own_help(key, capsys):
    argv = [p for p in key if p] + ["--help"]
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "usage: tomato-edge" in out and key[1] in out


def test_group_alone_shows_its_subcommands(capsys):
    with pytest.raises(SystemExit):
        main(["model"])
    assert "train" in capsys.readouterr().out


def test_no_command_is_a_usage_error(capsys):
    assert main([]) == 64


def test_run_never_loads_train_time_packages():
    code = ("import sys; from edge.cli import main; rc = main(['run', '--demo', '--frames', '1']); "
            "bad = [m for m in ('torch', 'ultralytics', 'tomato_edge_tools') if m in sys.modules]; "
            "print('LOADED', bad); sys.exit(rc)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "LOADED []" in r.stdout


@pytest.mark.parametrize("before", [
    [],                                   # no global option
    ["--log-level", "DEBUG"],             # option and value as two words: "DEBUG" is not the command
    ["--log-level=WARNING"],              # one word
    ["--log", "ERROR"],                   # an abbreviation argparse accepts
])
def test_global_options_before_the_command(before, capsys):
    with pytest.raises(SystemExit) as e:
        main([*before, "run", "--help"])
    assert e.value.code == 0
    assert "--frames" in capsys.readouterr().out, "the run command's own options were not loaded"


@pytest.mark.parametrize("argv,key", [
    (["--log-level", "DEBUG", "run", "--demo"], (None, "run")),
    (["--log-level", "INFO", "model", "eval", "--model", "run"], ("model", "eval")),
    (["run", "--config", "model"], (None, "run")),          # a value after the command is not a command
    (["--log-level", "DEBUG"], None),
])
def test_which_finds_the_command_word(argv, key):
    from edge.cli import _which

    assert _which(argv) == key


def test_log_level_before_a_command_runs_it(tmp_path, capsys):
    p = tmp_path / "good.yaml"
    p.write_text("camera: {fps: 30}\n")
    assert main(["--log-level", "DEBUG", "config", "--check", str(p)]) == 0
    assert capsys.readouterr().out == f"{p}: valid\n"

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

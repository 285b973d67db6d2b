"""Logs go to stderr, data to stdout; under journald each line carries its syslog priority."""

from __future__ import annotations

import logging
import os
import re
import subprocess
import sys

import pytest

from edge import cli


@pytest.fixture
def root_logger():
    """Restore the root logger's handlers and level after the test."""
    root = logging.getLogger()
    handlers, level = list(root.handlers), root.level
    yield root
    root.handlers[:] = handlers
    root.setLevel(level)


def _journal_env_for(stream) -> dict:
    st = os.fstat(stream.fileno())
    return {"JOURNAL_STREAM": f"{st.st_dev}:{st.st_ino}"}


def test_logs_go_to_stderr_with_a_time_on_a_terminal(root_logger, capsys, monkeypatch):
    monkeypatch.delenv("JOURNAL_STREAM", raising=False)
    cli.setup_logging("INFO")
    logging.getLogger("edge.test").info("loaded %s", "x.yaml")
    out, err = capsys.readouterr()
    assert out == ""
    assert re.fullmatch(r"\d{4}-\d\d-\d\d \d\d:\d\d:\d\d,\d{3} INFO edge.test: loaded x.yaml\n", err)


@pytest.mark.parametrize("level,priority", [
    (logging.CRITICAL, 2),
    (logging.ERROR, 3),
    (logging.WARNING, 4),
    (logging.INFO, 6),
    (logging.DEBUG, 7),
])
def test_journal_lines_carry_the_syslog_priority(root_logger, capfd, monkeypatch, level, priority):
    monkeypatch.setenv("JOURNAL_STREAM", _journal_env_for(sys.stderr)["JOURNAL_STREAM"])
    cli.setup_logging("DEBUG")
    logging.getLogger("edge.test").log(level, "first\nsecond")
    out, err = capfd.readouterr()
    assert out == ""
    # No timestamp (journald adds its own); every line of a record is filed at its priority.
    assert err == f"<{priority}>edge.test: first\n<{priority}>second\n"


def test_journal_stream_of_another_file_is_not_the_journal(tmp_path):
    other = tmp_path / "other"
    other.write_text("")
    with open(other) as fh:
        env = _journal_env_for(fh)
    with open(tmp_path / "err", "w") as err:
        assert not cli.stderr_is_journal(err, env)
        assert cli.stderr_is_journal(err, _journal_env_for(err))
        assert not cli.stderr_is_journal(err, {"JOURNAL_STREAM": "garbage"})
        assert not cli.stderr_is_journal(err, {})


def test_command_under_journald_logs_priorities_to_stderr_and_data_to_stdout(tmp_path):
    good = tmp_path / "good.yaml"
    good.write_text("camera: {fps: 30}\n")
    bad = tmp_path / "bad.yaml"
    bad.write_text("camera: {fps: fast}\n")
    for config, status in ((good, 0), (bad, 78)):
        err_path = tmp_path / f"{config.stem}.err"
        with open(err_path, "w") as err:
            env = {**os.environ, **_journal_env_for(err)}
            r = subprocess.run([sys.executable, "-m", "edge.cli", "--log-level", "DEBUG", "config", "--check",
                                str(config)], stdout=subprocess.PIPE, stderr=err, text=True, env=env, timeout=120)
        assert r.returncode == status
        lines = err_path.read_text().splitlines()
        if status == 0:
            assert r.stdout == f"{config}: valid\n"
            assert f"<6>edge.config: config loaded from {config}" in lines
        else:
            assert r.stdout == ""
            assert lines[0] == "<3>tomato-edge: invalid config:"
            assert lines[1].startswith("<3>  'camera.fps'")
        assert all(re.match(r"<[0-7]>", line) for line in lines), lines


def test_setup_logging_twice_keeps_one_handler(root_logger):
    cli.setup_logging("INFO")
    cli.setup_logging("DEBUG")
    ours = [h for h in root_logger.handlers if isinstance(h, cli._StderrHandler)]
    assert len(ours) == 1 and root_logger.level == logging.DEBUG

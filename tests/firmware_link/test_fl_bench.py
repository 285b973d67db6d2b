"""The link benchmark command: its JSON line and its figures' arithmetic."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys

from firmware_link import bench


def _run(argv: list[str], capsys) -> dict:
    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    assert bench.main(parser.parse_args(argv)) == 0
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def test_bench_reports_codec_and_wire_figures(capsys, pty_pair) -> None:
    # pty_pair only makes the test skip without socat; the bench starts its own.
    figures = _run(["--json", "--iterations", "300", "--modbus-reads", "5"], capsys)
    assert figures["wire_bytes_targets8"] == 190  # 8 targets of 21 bytes (protocol 2)
    assert figures["wire_ms_115200"] == round(190 * 10 / 115200 * 1000, 3)
    assert figures["wire_ms_921600"] == round(190 * 10 / 921600 * 1000, 3)
    for key in ("encode_targets8_us", "decode_targets8_us", "check_targets8_us"):
        assert figures[key] > 0
    assert figures["modbus_reads"] == 5 and figures["modbus_read_ms_median"] > 0
    assert figures["modbus_registers"] == 104


def test_bench_runs_as_a_module() -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "firmware_link.bench", "--json", "--iterations", "100",
         "--modbus-reads", "0"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    figures = json.loads(proc.stdout.strip().splitlines()[-1])
    assert figures["modbus_error"] == "skipped" and figures["modbus_read_ms_median"] is None

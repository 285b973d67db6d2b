"""The runtime's OpenVINO backend loads OpenVINO without its usage telemetry."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

pytest.importorskip("openvino")
pytest.importorskip("openvino_telemetry")

# Run in a fresh interpreter: in this one openvino may already be loaded.
PROBE = """
import socket, threading
tried = []
def refuse(*a, **k):
    tried.append(a)
    raise OSError("network access")
socket.socket.connect = refuse
socket.getaddrinfo = refuse
import edge.detect.openvino_backend
import openvino
from openvino_telemetry.utils.opt_in_checker import OptInChecker, ConsentCheckResult
assert OptInChecker().check(False) is ConsentCheckResult.DECLINED
others = [t.name for t in threading.enumerate() if t is not threading.main_thread()]
print("THREADS", others, "NETWORK", len(tried))
"""


def _env(home) -> dict:
    """A fresh home, and none of the variables by which the telemetry stays quiet in CI jobs."""
    ci = ("CI", "TF_BUILD", "JENKINS_URL")
    return {**{k: v for k, v in os.environ.items() if k not in ci}, "HOME": str(home)}


def test_importing_the_backend_sends_and_writes_nothing(tmp_path):
    env = _env(tmp_path)
    r = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "THREADS [] NETWORK 0" in r.stdout
    assert not (tmp_path / "intel").exists(), "OpenVINO's telemetry wrote its client id and counters"


def test_without_the_fix_openvino_would_report(tmp_path):
    """The probe can fail: plain `import openvino` does start the telemetry's sender."""
    code = "import threading, openvino; print('THREADS', [t.name for t in threading.enumerate()][1:])"
    env = _env(tmp_path)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr[-2000:]
    assert (tmp_path / "intel").exists() or "ThreadPoolExecutor" in r.stdout

"""The unit file: systemd's own verifier, its exposure score, and the settings the service relies on."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys

import pytest

from ._helpers import (
    EXEC_PATH,
    MAX_EXPOSURE,
    UNIT,
    exposure,
    unit_settings,
    verify,
    with_exec_start,
)

SETTINGS = unit_settings(UNIT.read_text())


def _one(section: str, key: str) -> str:
    values = SETTINGS.get((section, key))
    assert values, f"[{section}] {key}= is missing"
    return values[-1]


@pytest.fixture
def runnable_unit(tmp_path):
    """The unit as shipped but for ExecStart's path, which names an executable that exists.

    verify refuses a unit whose command is not there; nothing else is changed.
    """
    binary = tmp_path / "tomato-edge"
    binary.write_text("#!/bin/sh\nexit 0\n")
    binary.chmod(0o755)
    unit = tmp_path / "tomato-edge.service"
    unit.write_text(with_exec_start(UNIT.read_text(), binary))
    return unit


def test_systemd_verifies_the_unit_without_a_warning(systemd_analyze, runnable_unit):
    r = verify(systemd_analyze, runnable_unit)
    assert r.returncode == 0, r.stderr
    assert r.stderr.strip() == "", f"systemd-analyze verify warned:\n{r.stderr}"


def test_verify_reports_a_misspelt_setting(systemd_analyze, runnable_unit):
    """The check above can fail: an unknown key is a warning on stderr, not an error code."""
    runnable_unit.write_text(runnable_unit.read_text().replace("NoNewPrivileges=", "NoNewPrivilege="))
    r = verify(systemd_analyze, runnable_unit)
    assert "NoNewPrivilege" in r.stderr


def test_verify_refuses_a_missing_command(systemd_analyze):
    r = verify(systemd_analyze, UNIT)
    assert r.returncode != 0 and EXEC_PATH in r.stderr


def test_exposure_score_is_at_most_3(systemd_analyze):
    score = exposure(systemd_analyze, UNIT)
    print(f"systemd-analyze security --offline=true exposure: {score}")
    assert score <= MAX_EXPOSURE


def test_exposure_score_rises_without_the_sandbox(systemd_analyze, tmp_path):
    """The score measures the sandbox: the unit with only its [Service] basics scores far worse."""
    kept = ("[", "Type=", "ExecStart=", "User=", "Group=", "Restart")
    bare = "\n".join(line for line in UNIT.read_text().splitlines() if line.startswith(kept))
    unit = tmp_path / "tomato-edge.service"
    unit.write_text(bare + "\n")
    assert exposure(systemd_analyze, unit) > MAX_EXPOSURE


def test_service_contract():
    """What the loop and the installer count on."""
    assert _one("Service", "Type") == "notify"
    assert _one("Service", "NotifyAccess") == "main"
    assert _one("Service", "ExecStart").split()[:2] == [EXEC_PATH, "run"]
    assert "--config /etc/tomato-edge/config.yaml" in _one("Service", "ExecStart")
    assert _one("Service", "ExecReload") == "/bin/kill -HUP $MAINPID"
    assert _one("Service", "WatchdogSec") == "10s"
    assert _one("Service", "Restart") == "on-failure"
    assert _one("Service", "User") == "tomato-edge"
    assert set(_one("Service", "SupplementaryGroups").split()) == {"dialout", "plugdev"}
    assert _one("Service", "MemoryDenyWriteExecute") == "no", "OpenVINO's JIT needs W+X memory"
    assert ("Unit", "StartLimitBurst") in SETTINGS and ("Unit", "StartLimitIntervalSec") in SETTINGS


def test_restarts_stop_for_the_statuses_a_restart_cannot_cure():
    errors = pytest.importorskip("edge.errors")
    table = getattr(errors, "EXIT_STATUS", None)
    if table is None:
        pytest.skip("edge.errors has no EXIT_STATUS table in this tree")
    status = dict(table)
    prevented = {int(s) for s in _one("Service", "RestartPreventExitStatus").split()}
    assert prevented == {status[errors.ConfigError], status[errors.ModelError]} == {78, 65}
    assert status[errors.CameraError] not in prevented, "a camera that comes back must be retried"


# The unit's environment only, in a fresh interpreter: every CI marker by which these
# libraries keep quiet on their own is absent.
TELEMETRY_PROBE = """
import socket, sys, threading
tried = []
def refuse(*a, **k):
    tried.append(a)
    raise OSError("network access")
socket.socket.connect = refuse
socket.getaddrinfo = refuse
import onnxruntime
onnxruntime.InferenceSession(sys.argv[1], providers=["CPUExecutionProvider"])
import openvino
others = [t.name for t in threading.enumerate() if t is not threading.main_thread()]
print("THREADS", others, "NETWORK", len(tried))
"""


def _unit_environment(home) -> dict[str, str]:
    env = dict(v.split("=", 1) for line in SETTINGS[("Service", "Environment")] for v in line.split())
    assert env["HOME"] == "/var/lib/tomato-edge", "HOME must be the StateDirectory"
    return {**env, "HOME": str(home), "PATH": os.environ["PATH"], "OMP_NUM_THREADS": "1"}


def _probe(env) -> subprocess.CompletedProcess:
    model = str(UNIT.parents[1] / "models" / "stem_map.onnx")
    return subprocess.run([sys.executable, "-c", TELEMETRY_PROBE, model], env=env,
                          capture_output=True, text=True, timeout=180)


def _need_runtimes() -> None:
    # Looked up, not imported: importing openvino here would start its sender in this process.
    for name in ("openvino", "onnxruntime"):
        if importlib.util.find_spec(name) is None:
            pytest.skip(f"{name} is not installed (the appliance extra)")


def test_the_units_environment_keeps_the_runtimes_quiet(tmp_path):
    _need_runtimes()
    quiet = _probe(_unit_environment(tmp_path / "quiet"))
    assert quiet.returncode == 0, quiet.stderr[-2000:]
    assert "THREADS [] NETWORK 0" in quiet.stdout
    assert not (tmp_path / "quiet" / "intel").exists(), "OpenVINO wrote its client id and counters"
    assert not (tmp_path / "quiet" / ".cache").exists(), "ONNX Runtime wrote its device id or events"


def test_without_the_units_environment_the_runtimes_would_report(tmp_path):
    """The check above can fail: with HOME alone, both write under it."""
    _need_runtimes()
    env = {"HOME": str(tmp_path), "PATH": os.environ["PATH"], "OMP_NUM_THREADS": "1"}
    loud = _probe(env)
    assert loud.returncode == 0, loud.stderr[-2000:]
    assert (tmp_path / ".cache" / "Microsoft").exists(), "ONNX Runtime kept no device id"
    assert (tmp_path / "intel").exists() or "openvino_telemetry" in loud.stdout, "OpenVINO did not report"

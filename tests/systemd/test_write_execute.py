"""Why the unit keeps MemoryDenyWriteExecute=no: OpenVINO cannot run the detector without W+X memory.

The kernel's own form of that setting, ``prctl(PR_SET_MDWE, PR_MDWE_REFUSE_EXEC_GAIN)``
(Linux 6.3), is set in a fresh interpreter before the shipped OpenVINO model is
compiled and run; the same probe without it is the control.
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys

import pytest

from ._helpers import REPO

MODEL = REPO / "models" / "stem_fastmlca_n_int8_ov.xml"

PROBE = """
import ctypes, sys
PR_SET_MDWE, PR_MDWE_REFUSE_EXEC_GAIN = 65, 1
if sys.argv[1] == "deny":
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(PR_SET_MDWE, PR_MDWE_REFUSE_EXEC_GAIN, 0, 0, 0) != 0:
        print("NO MDWE", ctypes.get_errno())
        sys.exit(0)
import numpy as np
from edge.detect.openvino_telemetry import disable_openvino_telemetry
disable_openvino_telemetry()
import openvino as ov
try:
    model = ov.Core().compile_model(sys.argv[2], "CPU")
    shape = [d.get_length() for d in model.input(0).get_partial_shape()]
    model(np.zeros(shape, np.float32))
except RuntimeError as e:
    print("FAILED", str(e).splitlines()[-1] if str(e) else "")
else:
    print("INFERENCE OK")
"""


def _probe(mode: str) -> str:
    if importlib.util.find_spec("openvino") is None:
        pytest.skip("openvino is not installed (the appliance extra)")
    if not MODEL.exists():
        pytest.skip(f"{MODEL.name} is not in this tree")
    r = subprocess.run([sys.executable, "-c", PROBE, mode, str(MODEL)], capture_output=True,
                       text=True, timeout=300, cwd=REPO)
    assert r.returncode == 0, r.stderr[-2000:]
    if r.stdout.startswith("NO MDWE"):
        pytest.skip("this kernel has no PR_SET_MDWE (Linux 6.3 or newer)")
    return r.stdout


def test_openvino_runs_the_detector_with_write_execute_memory():
    assert "INFERENCE OK" in _probe("allow")


def test_openvino_fails_when_write_execute_memory_is_denied():
    assert "FAILED" in _probe("deny")

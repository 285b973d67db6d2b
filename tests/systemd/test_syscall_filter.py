"""The unit's SystemCallFilter= lets the runtimes work: OpenVINO, ONNX Runtime, librealsense, OpenCV.

The allow list is computed from the unit's own ``SystemCallFilter=`` lines, in order,
with the groups expanded by ``systemd-analyze syscall-filter``, and loaded with
libseccomp (what systemd uses) into a fresh interpreter, denying everything else
with EPERM as ``SystemCallErrorNumber=EPERM`` does. The probe then runs one inference
of each model. A call from a denied group (setpriority, in @resources) must fail in
the same process, which shows the filter is in force.
"""

from __future__ import annotations

import ctypes.util
import importlib.util
import json
import subprocess
import sys

import pytest

from ._helpers import REPO, UNIT, unit_settings

PROBE = r"""
import ctypes, errno, json, os, sys
names = json.load(open(sys.argv[1]))
lib = ctypes.CDLL("libseccomp.so.2")
lib.seccomp_init.restype = ctypes.c_void_p
lib.seccomp_init.argtypes = [ctypes.c_uint32]
lib.seccomp_syscall_resolve_name.argtypes = [ctypes.c_char_p]
lib.seccomp_rule_add.argtypes = [ctypes.c_void_p, ctypes.c_uint32, ctypes.c_int, ctypes.c_uint]
lib.seccomp_load.argtypes = [ctypes.c_void_p]
SCMP_ACT_ALLOW, SCMP_ACT_ERRNO = 0x7FFF0000, 0x00050000
ctx = lib.seccomp_init(SCMP_ACT_ERRNO | errno.EPERM)
for name in names:
    nr = lib.seccomp_syscall_resolve_name(name.encode())
    if nr >= 0:                        # negative: not a call on this architecture
        lib.seccomp_rule_add(ctx, SCMP_ACT_ALLOW, nr, 0)
assert lib.seccomp_load(ctx) == 0, "seccomp_load failed"
try:
    os.setpriority(os.PRIO_PROCESS, 0, os.getpriority(os.PRIO_PROCESS, 0))
    print("SETPRIORITY ALLOWED")
except PermissionError:
    print("SETPRIORITY DENIED")

import threading, socket
import numpy as np, cv2
cv2.resize(np.zeros((720, 1280, 3), np.uint8), (640, 360))
from edge.detect.openvino_telemetry import disable_openvino_telemetry
disable_openvino_telemetry()
import openvino as ov
model = ov.Core().compile_model(sys.argv[2], "CPU")
shape = [d.get_length() for d in model.input(0).get_partial_shape()]
model(np.zeros(shape, np.float32))
import onnxruntime as ort
session = ort.InferenceSession(sys.argv[3], providers=["CPUExecutionProvider"])
inp = session.get_inputs()[0]
session.run(None, {inp.name: np.zeros([1] + list(inp.shape[1:]), np.float32)})
import pyrealsense2 as rs
rs.context().query_devices()
a, b = socket.socketpair(socket.AF_UNIX, socket.SOCK_DGRAM)
a.send(b"READY=1"); assert b.recv(16) == b"READY=1"
t = threading.Thread(target=lambda: None); t.start(); t.join()
print("RUNTIMES OK")
"""


def _group(systemd_analyze: str, name: str, seen: set[str]) -> set[str]:
    """A syscall, or a @group expanded recursively."""
    if not name.startswith("@"):
        return {name}
    if name in seen:
        return set()
    seen.add(name)
    out = subprocess.run([systemd_analyze, "syscall-filter", name], capture_output=True,
                         text=True, check=True, timeout=30).stdout
    calls: set[str] = set()
    for line in out.splitlines()[1:]:
        item = line.strip()
        if item and not item.startswith("#"):
            calls |= _group(systemd_analyze, item, seen)
    return calls


def allowed_syscalls(systemd_analyze: str) -> set[str]:
    """The unit's SystemCallFilter= lines applied in order, as systemd applies them."""
    lines = unit_settings(UNIT.read_text())[("Service", "SystemCallFilter")]
    assert not lines[0].startswith("~"), "the first line must be an allow list"
    allowed: set[str] = set()
    for line in lines:
        deny = line.startswith("~")
        calls = set().union(*(_group(systemd_analyze, n, set()) for n in line.lstrip("~").split()))
        allowed = allowed - calls if deny else allowed | calls
    return allowed


def test_the_filter_is_what_the_unit_says(systemd_analyze):
    allowed = allowed_syscalls(systemd_analyze)
    assert {"sched_setaffinity", "mbind", "set_mempolicy"} <= allowed, "the runtimes pin threads with these"
    assert not {"setpriority", "sched_setscheduler", "mount", "reboot", "chroot"} & allowed


def test_the_runtimes_work_under_the_units_syscall_filter(systemd_analyze, tmp_path):
    if ctypes.util.find_library("seccomp") is None:
        pytest.skip("libseccomp is not installed (systemd depends on it)")
    for name in ("openvino", "onnxruntime", "pyrealsense2"):
        if importlib.util.find_spec(name) is None:
            pytest.skip(f"{name} is not installed (the appliance extra)")
    names = tmp_path / "allowed.json"
    names.write_text(json.dumps(sorted(allowed_syscalls(systemd_analyze))))
    models = REPO / "models"
    r = subprocess.run([sys.executable, "-c", PROBE, str(names), str(models / "stem_fastmlca_n_int8_ov.xml"),
                        str(models / "stem_map.onnx")], capture_output=True, text=True, timeout=300,
                       cwd=REPO, env={"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "OMP_NUM_THREADS": "1",
                                      "ORT_DISABLE_TELEMETRY": "1", "OPENVINO_TELEMETRY_OPTOUT": "1"})
    assert "SETPRIORITY DENIED" in r.stdout, r.stdout + r.stderr[-2000:]
    assert r.returncode == 0 and "RUNTIMES OK" in r.stdout, r.stdout + r.stderr[-3000:]
    # Without sched_setaffinity ONNX Runtime logs "pthread_setaffinity_np failed ...
    # Operation not permitted" for each pool thread, and OpenVINO loses its pinning.
    assert "Operation not permitted" not in r.stderr, r.stderr[-3000:]

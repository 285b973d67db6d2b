"""The backend registry, lazy imports, the Link protocol, and package boundaries."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import firmware_link
from firmware_link import (
    BACKENDS,
    Link,
    LinkBackendError,
    LinkClosedError,
    LinkConfig,
    TargetValueError,
    backend_class,
    open_link,
)
from firmware_link.null_link import NullLink
from firmware_link.ring import FrameRing

PACKAGE_DIR = Path(firmware_link.__file__).parent


def _run(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60, cwd=PACKAGE_DIR.parent)


def test_pymodbus_is_imported_only_for_modbus() -> None:
    proc = _run(
        "import sys\n"
        "from firmware_link import backend_class, open_link, LinkConfig\n"
        "backend_class('framed'); open_link(LinkConfig(protocol='none')).close()\n"
        "assert 'pymodbus' not in sys.modules, 'framed/none imported pymodbus'\n"
        "backend_class('modbus')\n"
        "assert 'pymodbus' in sys.modules\n"
        "print('ok')\n")
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr


def test_missing_pymodbus_is_one_clear_error() -> None:
    proc = _run(
        "import sys\n"
        "sys.modules['pymodbus'] = None  # as if it were not installed\n"
        "from firmware_link import backend_class, LinkBackendError\n"
        "try:\n"
        "    backend_class('modbus')\n"
        "except LinkBackendError as exc:\n"
        "    print(exc)\n")
    assert proc.returncode == 0, proc.stderr
    assert "pymodbus" in proc.stdout and "tomato-edge[appliance]" in proc.stdout


def test_unknown_protocol() -> None:
    with pytest.raises(LinkBackendError, match="framed"):
        backend_class("can-bus")


def test_registry_covers_every_config_protocol() -> None:
    allowed = set(LinkConfig.model_fields["protocol"].annotation.__args__)
    assert set(BACKENDS) == allowed


def test_every_backend_offers_the_link_interface() -> None:
    for protocol in BACKENDS:
        cls = backend_class(protocol)
        for name in ("start", "close", "publish", "set_status", "clear", "get_command",
                     "counters", "is_up"):
            assert hasattr(cls, name), f"{cls.__name__} lacks {name}"
    link = open_link(LinkConfig(protocol="none"))
    assert isinstance(link, Link)
    link.close()


def test_firmware_link_imports_nothing_from_edge() -> None:
    offenders = []
    for path in PACKAGE_DIR.rglob("*.py"):
        tree = ast.parse(path.read_text(), filename=str(path))
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            offenders += [f"{path.name}: {n}" for n in names if n.split(".")[0] in
                          ("edge", "tomato_edge_tools", "tomato_edge_models", "tools", "models")]
    assert not offenders


def test_null_link_checks_counts_and_drops() -> None:
    got = []
    link = NullLink(LinkConfig(), on_command=got.append)
    link.start()
    link.publish(1, 2, [(1.0, 2.0, 3.0, 0.5)])
    link.set_status("running", 0, 30.0, 40.0)
    link.clear()
    with pytest.raises(TargetValueError):
        link.publish(2, 3, [(float("inf"), 0, 0, 0.5)])
    c = link.counters()
    assert (c.targets_published, c.frames_sent) == (1, 0) and not link.is_up
    assert link.get_command(timeout=0.01) is None
    link.close()
    with pytest.raises(LinkClosedError):
        link.set_status("running", 0, 1, 1)


def test_context_manager_starts_and_closes() -> None:
    with open_link(LinkConfig(protocol="none")) as link:
        link.publish(1, 1, [])
    with pytest.raises(LinkClosedError):
        link.publish(1, 1, [])


def test_frame_ring_keeps_the_last_32() -> None:
    t = [0.0]
    ring = FrameRing(32, clock=lambda: t[0])
    for i in range(40):
        t[0] = i * 0.01
        ring.record("tx", bytes([i]), f"frame {i}")
    entries = ring.entries()
    assert len(entries) == 32 and entries[0].note == "frame 8" and entries[-1].note == "frame 39"
    dump = ring.dump().splitlines()
    assert len(dump) == 32 and "frame 39" in dump[-1] and dump[-1].rstrip().endswith("27")
    assert FrameRing(4).dump() == "  (no frames recorded)"

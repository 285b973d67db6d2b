"""Paths and helpers the unit file, udev rules and install script tests share."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SYSTEMD_DIR = REPO / "systemd"
UNIT = SYSTEMD_DIR / "tomato-edge.service"
RULES = SYSTEMD_DIR / "99-tomato-edge.rules"
INSTALL = SYSTEMD_DIR / "install.sh"
#: Where the unit expects the installed command (and where install.sh puts it).
EXEC_PATH = "/opt/tomato-edge/venv/bin/tomato-edge"
MAX_EXPOSURE = 3.0


def unit_settings(text: str) -> dict[tuple[str, str], list[str]]:
    """Every (section, key) of a unit file with its values in order (keys may repeat)."""
    settings: dict[tuple[str, str], list[str]] = {}
    section = ""
    for raw in text.splitlines():
        line = raw.strip()
        if not line or line[0] in "#;":
            continue
        if line.startswith("["):
            section = line.strip("[]")
            continue
        key, _, value = line.partition("=")
        settings.setdefault((section, key.strip()), []).append(value.strip())
    return settings


def with_exec_start(unit_text: str, binary: Path) -> str:
    """The unit with its ExecStart= command path (and nothing else) replaced by ``binary``."""
    changed = unit_text.replace(f"ExecStart={EXEC_PATH} ", f"ExecStart={binary} ", 1)
    diff = [(a, b) for a, b in zip(unit_text.splitlines(), changed.splitlines(), strict=True) if a != b]
    assert len(diff) == 1 and diff[0][0].startswith("ExecStart="), diff
    return changed


def verify(systemd_analyze: str, unit_path: Path) -> subprocess.CompletedProcess:
    """``systemd-analyze verify`` on one unit file; warnings land on stderr."""
    return subprocess.run([systemd_analyze, "verify", str(unit_path)],
                          capture_output=True, text=True, timeout=60)


EXPOSURE = re.compile(r"Overall exposure level for \S+: (\d+(?:\.\d+)?)")


def exposure(systemd_analyze: str, unit_path: Path) -> float:
    """The overall exposure score ``systemd-analyze security --offline=true`` gives the unit."""
    r = subprocess.run([systemd_analyze, "security", "--offline=true", "--no-pager", str(unit_path)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    m = EXPOSURE.search(r.stdout)
    assert m, f"no overall exposure line in:\n{r.stdout[-2000:]}"
    return float(m.group(1))

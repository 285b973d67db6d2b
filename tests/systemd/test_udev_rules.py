"""systemd/99-tomato-edge.rules: udev's own verifier where it has one, and a check of udev's syntax.

``udevadm verify`` came with systemd 254; on older systems (Debian 12 has 252) the
rules get only ``_udev_syntax.rule_errors``, which is tested here on broken rules.
"""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest

from ._helpers import RULES
from ._udev_syntax import rule_errors


def _udevadm_verify() -> str | None:
    udevadm = shutil.which("udevadm")
    if udevadm is None:
        return None
    r = subprocess.run([udevadm, "verify", "--help"], capture_output=True, timeout=30)
    return udevadm if r.returncode == 0 else None


def test_the_rules_parse():
    udevadm = _udevadm_verify()
    if udevadm is not None:
        r = subprocess.run([udevadm, "verify", str(RULES)], capture_output=True, text=True, timeout=30)
        assert r.returncode == 0, r.stdout + r.stderr
    assert rule_errors(RULES.read_text()) == []


BROKEN = [
    # (rule line, what the checker must say)
    ('SUBSYSTEM="usb", MODE="0660"', "match-only"),                  # assignment to a match key
    ('SUBSYSTEM=="usb", GROUP=="plugdev"', "cannot be matched"),     # match on an assign-only key
    ('SUBSYSTEM=="usb", MODE="0660" GROUP="plugdev"', "no comma"),   # missing comma
    ('SUBSYSTEM=="usb", MODE=0660', "cannot parse"),                 # unquoted value
    ('SUBSYSTEMS=="usb", ATTRS="8086", MODE="0660"', "needs"),       # ATTRS without {attr}
    ('SUBSYSTEM=="usb", GRUOP="plugdev"', "unknown key GRUOP"),      # misspelt key
    ('SUBSYSTEM=="usb", ATTR{idVendor}=="8086"', "no assignment"),   # matches, does nothing
]


@pytest.mark.parametrize("line, message", BROKEN)
def test_the_checker_finds_broken_rules(line, message):
    errors = rule_errors(line + "\n")
    assert any(message in e for e in errors), errors


def _rules() -> list[str]:
    return [line for line in RULES.read_text().splitlines() if line and not line.startswith("#")]


def test_the_d455_goes_to_plugdev():
    d455 = [r for r in _rules() if 'idVendor}=="8086"' in r and 'idProduct}=="0b5c"' in r]
    subsystems = {re.search(r'SUBSYSTEM=="([^"]+)"', r).group(1) for r in d455}
    assert subsystems == {"usb", "video4linux"}, "libusb opens the USB node, V4L2 the video nodes"
    assert all('GROUP="plugdev"' in r and 'MODE="0660"' in r for r in d455)


def test_the_arm_adapter_rule_names_dev_tomato_arm():
    arm = [r for r in _rules() if 'SYMLINK+="tomato-arm"' in r]
    assert len(arm) == 1
    for placeholder in ("@ARM_VENDOR@", "@ARM_PRODUCT@", "@ARM_SERIAL@"):
        assert placeholder in arm[0], "install.sh fills these in from --arm-usb"
    assert 'GROUP="dialout"' in arm[0]

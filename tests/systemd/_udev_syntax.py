"""A check of udev rules syntax for systems whose udevadm has no ``verify`` (before systemd 254).

It checks what udev(7) defines: comma-separated ``KEY[{attr}] OP "value"`` pairs,
the keys udev knows, match operators only on match keys and assignments only on
assignable ones.
"""

from __future__ import annotations

import re

MATCH_ONLY = {"ACTION", "DEVPATH", "KERNEL", "KERNELS", "SUBSYSTEM", "SUBSYSTEMS", "DRIVER",
              "DRIVERS", "ATTRS", "TAGS", "TEST", "PROGRAM", "RESULT", "CONST"}
ASSIGN_ONLY = {"OWNER", "GROUP", "MODE", "SECLABEL", "RUN", "LABEL", "GOTO", "IMPORT", "OPTIONS",
               "WAIT_FOR"}
BOTH = {"NAME", "SYMLINK", "ATTR", "SYSCTL", "ENV", "TAG"}
WITH_ATTR = {"ATTR", "ATTRS", "SYSCTL", "ENV", "TEST", "IMPORT", "RUN", "SECLABEL", "CONST"}
MATCH_OPS = {"==", "!="}
ASSIGN_OPS = {"=", "+=", "-=", ":="}
PAIR = re.compile(r'\s*([A-Z_]+)(?:\{([^}]*)\})?\s*(==|!=|\+=|-=|:=|=)\s*"((?:[^"\\]|\\.)*)"\s*(,?)')


def rule_errors(text: str) -> list[str]:
    """What is wrong with each rule line of a udev rules file, as 'line N: reason'."""
    errors = []
    for n, line in enumerate(text.replace("\\\n", "").splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        errors += [f"line {n}: {e}" for e in _pair_errors(line)]
    return errors


def _pair_errors(line: str) -> list[str]:
    errors, pos, assigns = [], 0, 0
    while pos < len(line):
        m = PAIR.match(line, pos)
        if not m or m.end() == pos:
            return errors + [f"cannot parse from {line[pos:pos + 30]!r}"]
        key, attr, op, _value, sep = m.groups()
        errors += _key_errors(key, attr, op)
        assigns += op in ASSIGN_OPS
        pos = m.end()
        if not sep and pos < len(line):
            errors.append(f"no comma before {line[pos:pos + 30]!r}")
    return errors + ([] if assigns else ["a rule with no assignment does nothing"])


def _key_errors(key: str, attr: str | None, op: str) -> list[str]:
    if key not in MATCH_ONLY | ASSIGN_ONLY | BOTH:
        return [f"unknown key {key}"]
    if (key in WITH_ATTR) != (attr is not None) and key not in {"IMPORT", "RUN"}:
        return [f"{key} {'needs' if attr is None else 'takes no'} {{attribute}}"]
    if key in MATCH_ONLY and op not in MATCH_OPS:
        return [f"{key} is match-only, got {op}"]
    if key in ASSIGN_ONLY and op not in ASSIGN_OPS:
        return [f"{key} cannot be matched, got {op}"]
    return []

"""The Modbus RTU register map, declared once as a table, and its register image.

This module imports no pymodbus: the table, the packing of values into 16-bit
registers and the Markdown rendering of the map (the section of
``firmware_link/README.md`` between the ``register-map`` markers) are plain
Python, so a PLC-side tool or a test can use them alone.

Conventions (documented in the README):

* addresses are PDU addresses, 0-based (the "4x" reference is address + 40001);
* FC03 (holding) and FC04 (input) read the same map;
* 32-bit values take two registers, high word first ("big-endian word order",
  ABCD); each register is big-endian on the wire as Modbus has it;
* signed values are two's complement.
"""

from __future__ import annotations

import logging
import zlib
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Literal

from .messages import CommandCode, State, Targets

logger = logging.getLogger(__name__)

__all__ = [
    "COMMAND_ADDRESS",
    "MAP_HASH",
    "MAP_SIZE",
    "MAP_VERSION",
    "MAX_READ_REGISTERS",
    "READS_FOR_MAP",
    "REGISTER_MAP",
    "Register",
    "RegisterImage",
    "decode_block",
    "render_markdown",
]

MAP_VERSION = 2
TARGET_BASE = 16
TARGET_STRIDE = 11
MAX_TARGETS = 8
AGE_NONE = 0xFFFF
#: Most registers one FC03/FC04 request may read (Modbus application protocol 6.3).
MAX_READ_REGISTERS = 125


@dataclass(frozen=True)
class Register:
    """One named value in the map."""

    address: int
    name: str
    kind: Literal["u16", "u32", "i32"]
    access: Literal["R", "RW"]
    unit: str
    doc: str

    @property
    def size(self) -> int:
        """Registers taken: 1 for u16, 2 for 32-bit values."""
        return 1 if self.kind == "u16" else 2


def _state_doc() -> str:
    return ", ".join(f"{s.value} {s.name.lower()}" for s in State)


def _command_doc() -> str:
    names = {CommandCode.CLEAR_FAULT: "acknowledge (clears a fault)"}
    return ", ".join(f"{c.value} {names.get(c, c.name.lower().replace('_', ' '))}"
                     for c in CommandCode)


def _target_rows() -> list[Register]:
    rows = []
    for i in range(MAX_TARGETS):
        base = TARGET_BASE + TARGET_STRIDE * i
        rows += [
            Register(base + 0, f"target{i}_x", "i32", "R", "0.1 mm", f"Target {i} x, robot base frame."),
            Register(base + 2, f"target{i}_y", "i32", "R", "0.1 mm", f"Target {i} y, robot base frame."),
            Register(base + 4, f"target{i}_z", "i32", "R", "0.1 mm", f"Target {i} z, robot base frame."),
            Register(base + 6, f"target{i}_score", "u16", "R", "permille",
                     f"Target {i} detector confidence, 0..1000."),
            Register(base + 7, f"target{i}_flags", "u16", "R", "bits",
                     f"Target {i} flags: 0x1 depth from mask mean, 0x2 near envelope edge."),
            Register(base + 8, f"target{i}_track_id", "u32", "R", "id",
                     f"Target {i} track id, the same stem across frames; 0 when untracked."),
            Register(base + 10, f"target{i}_frames_fused", "u16", "R", "count",
                     f"Target {i} camera frames its point was fused from; 1 for a one-frame point."),
        ]
    return rows


#: The register map: the one declaration the server, the docs and the tests use.
REGISTER_MAP: tuple[Register, ...] = (
    Register(0, "heartbeat", "u16", "R", "count",
             "Increments every heartbeat period, wraps; if it stops, the appliance is gone."),
    Register(1, "state", "u16", "R", "enum", _state_doc() + "."),
    Register(2, "fault_bits", "u32", "R", "bits",
             "0x1 camera, 0x2 detector, 0x4 depth, 0x8 link, 0x10 overtemp, 0x20 watchdog, "
             "0x40 config."),
    Register(4, "frame_seq", "u32", "R", "count", "Camera frame sequence of the target block."),
    Register(6, "target_age_ms", "u16", "R", "ms",
             "Age of the target block when read, saturating; 65535 when there is none."),
    Register(7, "fps_centi", "u16", "R", "0.01 fps", "Frames per second x 100, saturating."),
    Register(8, "latency_tenth_ms", "u16", "R", "0.1 ms",
             "Capture-to-publish latency, saturating."),
    Register(9, "command_count", "u16", "R", "count",
             "Increments on every accepted command, wraps: the PLC's confirmation."),
    Register(10, "last_command", "u16", "R", "enum", "Code of the last accepted command."),
    Register(11, "command", "u16", "RW", "enum",
             f"Write one of: {_command_doc()}. Reads 0. Other values: exception 03; "
             "exception 06 while the command queue is full (write again later)."),
    Register(12, "target_count", "u16", "R", "count",
             "Valid targets in the block, 0..8; slots beyond it read 0."),
    Register(13, "map_version", "u16", "R", "", f"Layout version of this map ({MAP_VERSION})."),
    Register(14, "map_hash", "u32", "R", "",
             "CRC-32 of this table (addresses, names, types, access); changes with the layout."),
    *_target_rows(),
)

MAP_SIZE = max(r.address + r.size for r in REGISTER_MAP)
#: FC03/FC04 requests a PLC needs to read the whole map.
READS_FOR_MAP = -(-MAP_SIZE // MAX_READ_REGISTERS)
_BY_NAME = {r.name: r for r in REGISTER_MAP}
COMMAND_ADDRESS = _BY_NAME["command"].address


def _table_hash(rows: Iterable[Register]) -> int:
    text = ";".join(f"{r.address},{r.name},{r.kind},{r.access}" for r in rows)
    return zlib.crc32(text.encode("ascii")) & 0xFFFFFFFF


MAP_HASH = _table_hash(REGISTER_MAP)


def _check_table() -> None:
    """Refuse overlapping or unordered rows at import: the table is the contract."""
    end = 0
    for r in REGISTER_MAP:
        if r.address < end:
            raise ValueError(f"register {r.name} at {r.address} overlaps the previous one")
        end = r.address + r.size
    if len(_BY_NAME) != len(REGISTER_MAP):
        raise ValueError("duplicate register names")


_check_table()


def _to_words(kind: str, value: int) -> tuple[int, ...]:
    if kind == "u16":
        if not 0 <= value <= 0xFFFF:
            raise ValueError(f"{value} does not fit u16")
        return (value,)
    if kind == "i32":
        if not -(1 << 31) <= value < (1 << 31):
            raise ValueError(f"{value} does not fit i32")
        value &= 0xFFFFFFFF
    elif not 0 <= value <= 0xFFFFFFFF:
        raise ValueError(f"{value} does not fit u32")
    return (value >> 16, value & 0xFFFF)


def _from_words(kind: str, words: list[int] | tuple[int, ...]) -> int:
    if kind == "u16":
        return words[0]
    v = (words[0] << 16) | words[1]
    if kind == "i32" and v & 0x80000000:
        v -= 1 << 32
    return v


class RegisterImage:
    """The map's current values as 16-bit words (not thread-safe: lock around it)."""

    def __init__(self) -> None:
        self.words = [0] * MAP_SIZE
        self.set("map_version", MAP_VERSION)
        self.set("map_hash", MAP_HASH)
        self.set("target_age_ms", AGE_NONE)

    def set(self, name: str, value: int) -> None:
        """Write one named value (raises ValueError if it does not fit)."""
        r = _BY_NAME[name]
        self.words[r.address : r.address + r.size] = _to_words(r.kind, int(value))

    def get(self, name: str) -> int:
        """Read one named value."""
        r = _BY_NAME[name]
        return _from_words(r.kind, self.words[r.address : r.address + r.size])

    def set_targets(self, message: Targets) -> None:
        """Write a TARGETS message's block; unused slots are zeroed."""
        self.set("frame_seq", message.frame_seq)
        self.set("target_count", len(message.targets))
        end = TARGET_BASE + TARGET_STRIDE * MAX_TARGETS
        self.words[TARGET_BASE:end] = [0] * (end - TARGET_BASE)
        for i, t in enumerate(message.targets):
            self.set(f"target{i}_x", t.x_tenth_mm)
            self.set(f"target{i}_y", t.y_tenth_mm)
            self.set(f"target{i}_z", t.z_tenth_mm)
            self.set(f"target{i}_score", t.score_permille)
            self.set(f"target{i}_flags", t.flags)
            self.set(f"target{i}_track_id", t.track_id)
            self.set(f"target{i}_frames_fused", t.frames_fused)

    def clear_targets(self) -> None:
        """Zero the target block (count 0, no age); frame_seq is kept."""
        end = TARGET_BASE + TARGET_STRIDE * MAX_TARGETS
        self.words[TARGET_BASE:end] = [0] * (end - TARGET_BASE)
        self.set("target_count", 0)
        self.set("target_age_ms", AGE_NONE)


def decode_block(words: list[int] | tuple[int, ...], start: int = 0) -> dict[str, int]:
    """Decode registers read from ``start`` into named values (a PLC's view).

    Only values wholly inside the block are returned.

    >>> img = RegisterImage(); img.set("state", 1)
    >>> decode_block(img.words)["state"], decode_block(img.words)["map_version"] == MAP_VERSION
    (1, True)
    """
    out = {}
    for r in REGISTER_MAP:
        lo = r.address - start
        if lo >= 0 and lo + r.size <= len(words):
            out[r.name] = _from_words(r.kind, list(words[lo : lo + r.size]))
    return out


def render_markdown() -> str:
    """Return the register map as a Markdown table (the README section)."""
    lines = [
        "| Address | 4x ref | Name | Type | Access | Unit | Meaning |",
        "|--------:|-------:|------|------|--------|------|---------|",
    ]
    targets_done = False
    for r in REGISTER_MAP:
        if r.address >= TARGET_BASE + TARGET_STRIDE:
            if not targets_done:
                last = TARGET_BASE + TARGET_STRIDE * MAX_TARGETS - 1
                lines.append(
                    f"| {TARGET_BASE + TARGET_STRIDE}..{last} | | target1..target7 | | R | | "
                    f"Targets 1 to 7, each laid out as target0 at +{TARGET_STRIDE} per target. |"
                )
                targets_done = True
            continue
        span = f"{r.address}" if r.size == 1 else f"{r.address}-{r.address + 1}"
        ref = f"{40001 + r.address}" if r.size == 1 else f"{40001 + r.address}-{40002 + r.address}"
        lines.append(
            f"| {span} | {ref} | `{r.name}` | {r.kind} | {r.access} | {r.unit} | "
            f"{r.doc} |"
        )
    return "\n".join(lines)

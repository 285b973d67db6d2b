"""Typed Python records for the messages of ``messages.yaml``.

One frozen dataclass per message, plus the enums and flag sets of the spec. The
field names and order here are checked against the spec by
:func:`check_bindings` (run in the tests), so the spec stays the one definition
and these classes are only its Python spelling.
"""

from __future__ import annotations

import dataclasses
import enum
import logging
from dataclasses import dataclass
from typing import ClassVar, NamedTuple

from .errors import SpecError
from .spec import Spec

logger = logging.getLogger(__name__)

__all__ = [
    "MESSAGE_CLASSES",
    "Ack",
    "Command",
    "CommandCode",
    "FaultBits",
    "Heartbeat",
    "Hello",
    "Message",
    "Nack",
    "NackReason",
    "Role",
    "State",
    "Status",
    "TargetFlags",
    "TargetRecord",
    "Targets",
    "check_bindings",
]


class Role(enum.IntEnum):
    """Which end of the link sent a HELLO."""

    APPLIANCE = 1
    CONTROLLER = 2


class State(enum.IntEnum):
    """Appliance state, carried in STATUS and in the Modbus ``state`` register."""

    STARTING = 0
    RUNNING = 1
    DEGRADED = 2
    FAULT = 3
    PAUSED = 4


class CommandCode(enum.IntEnum):
    """Commands from the controller (framed COMMAND, Modbus ``command`` register)."""

    PAUSE = 1
    RESUME = 2
    REQUEST_TARGETS = 3
    CLEAR_FAULT = 4


class NackReason(enum.IntEnum):
    """Why a frame was refused."""

    UNKNOWN_TYPE = 1
    BAD_LENGTH = 2
    BAD_VALUE = 3
    SCHEMA_MISMATCH = 4
    BUSY = 5
    NOT_READY = 6
    UNSUPPORTED = 7


class TargetFlags(enum.IntFlag):
    """Per-target flag bits."""

    DEPTH_SECONDARY = 0x0001
    NEAR_ENVELOPE = 0x0002


class FaultBits(enum.IntFlag):
    """Appliance fault bits."""

    CAMERA = 0x00000001
    DETECTOR = 0x00000002
    DEPTH = 0x00000004
    LINK = 0x00000008
    OVERTEMP = 0x00000010
    WATCHDOG = 0x00000020
    CONFIG = 0x00000040


#: Python class of each spec enum / flag set, keyed by the spec's name.
ENUM_CLASSES: dict[str, type[enum.IntEnum]] = {
    "role": Role,
    "state": State,
    "command": CommandCode,
    "nack_reason": NackReason,
}
FLAG_CLASSES: dict[str, type[enum.IntFlag]] = {
    "target_flags": TargetFlags,
    "fault_bits": FaultBits,
}


class TargetRecord(NamedTuple):
    """One target as it travels: integers, 0.1 mm and permille.

    Build it with :func:`firmware_link.targets.target_from_mm`, which refuses
    values that do not fit instead of wrapping them. ``track_id`` 0 means the
    point is not tracked; ``frames_fused`` 1 is a one-frame point (protocol 2).
    """

    x_tenth_mm: int
    y_tenth_mm: int
    z_tenth_mm: int
    score_permille: int
    flags: int
    track_id: int = 0
    frames_fused: int = 1


@dataclass(frozen=True, slots=True)
class Hello:
    """HELLO, both ways: who is speaking and which schema it was built from."""

    NAME: ClassVar[str] = "hello"
    protocol_version: int
    role: int
    device_id: int
    schema_hash: int


@dataclass(frozen=True, slots=True)
class Targets:
    """TARGETS: the picking points of one camera frame (``count`` is ``len(targets)``)."""

    NAME: ClassVar[str] = "targets"
    frame_seq: int
    t_capture_us: int
    targets: tuple[TargetRecord, ...] = ()


@dataclass(frozen=True, slots=True)
class Status:
    """STATUS: the appliance heartbeat."""

    NAME: ClassVar[str] = "status"
    state: int
    fault_bits: int
    fps_centi: int
    latency_us: int
    heartbeat: int


@dataclass(frozen=True, slots=True)
class Heartbeat:
    """HEARTBEAT: the controller heartbeat."""

    NAME: ClassVar[str] = "heartbeat"
    counter: int
    uptime_ms: int


@dataclass(frozen=True, slots=True)
class Command:
    """COMMAND: from the controller."""

    NAME: ClassVar[str] = "command"
    command: int


@dataclass(frozen=True, slots=True)
class Ack:
    """ACK of one frame."""

    NAME: ClassVar[str] = "ack"
    acked_type: int
    acked_seq: int


@dataclass(frozen=True, slots=True)
class Nack:
    """NACK of one frame, with a reason."""

    NAME: ClassVar[str] = "nack"
    nacked_type: int
    nacked_seq: int
    reason: int


Message = Hello | Targets | Status | Heartbeat | Command | Ack | Nack

#: Python class of each spec message, keyed by the spec's name.
MESSAGE_CLASSES: dict[str, type] = {
    cls.NAME: cls for cls in (Hello, Targets, Status, Heartbeat, Command, Ack, Nack)
}


def check_bindings(spec: Spec) -> None:
    """Raise :class:`SpecError` unless these classes spell ``spec`` exactly.

    Checks message names, field names and order (the array's count field is
    implied by the tuple length), enum and flag member values, and the target
    record's fields.
    """
    if set(MESSAGE_CLASSES) != {m.name for m in spec.messages}:
        raise SpecError(
            f"messages.py has {sorted(MESSAGE_CLASSES)}, spec has "
            f"{sorted(m.name for m in spec.messages)}"
        )
    for m in spec.messages:
        cls = MESSAGE_CLASSES[m.name]
        want = [f.name for f in m.fields if not (m.array and f.name == m.array.count_field)]
        if m.array:
            want.append(m.array.name)
        have = [f.name for f in dataclasses.fields(cls)]
        if have != want:
            raise SpecError(f"{cls.__name__} fields {have} != spec {want}")
    target = spec.structs["target"]
    if list(TargetRecord._fields) != [f.name for f in target.fields]:
        raise SpecError(f"TargetRecord fields {TargetRecord._fields} != spec")
    for kind, classes, values in (
        ("enum", ENUM_CLASSES, spec.enums),
        ("flags", FLAG_CLASSES, spec.flags),
    ):
        if set(classes) != set(values):
            raise SpecError(f"{kind} sets {sorted(classes)} != spec {sorted(values)}")
        for name, cls in classes.items():
            have_members = {m.name.lower(): int(m.value) for m in cls}
            if have_members != values[name]:
                raise SpecError(f"{kind} {name}: {have_members} != spec {values[name]}")

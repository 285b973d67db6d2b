"""Conversion of the main loop's values to wire integers, refusing what does not fit.

A coordinate is an int32 in 0.1 mm on the wire (about +-214.7 km). A value that is
NaN, infinite or outside that range is refused with :class:`TargetValueError`;
it is never wrapped or clipped, because a wrapped coordinate is a real place the
arm could cut.
"""

from __future__ import annotations

import logging
import math
import operator
from collections.abc import Iterable, Sequence
from typing import NamedTuple

from .errors import TargetValueError
from .messages import State, TargetRecord, Targets

logger = logging.getLogger(__name__)

__all__ = [
    "MAX_TARGETS",
    "INT32_MAX",
    "INT32_MIN",
    "StatusValues",
    "TargetMM",
    "mm_to_tenth_mm",
    "status_values",
    "target_from_mm",
    "targets_message",
]

INT32_MIN = -(1 << 31)
INT32_MAX = (1 << 31) - 1
U8_MAX = 0xFF
U16_MAX = 0xFFFF
U32_MAX = 0xFFFFFFFF
U64_MAX = (1 << 64) - 1
MAX_TARGETS = 8


class TargetMM(NamedTuple):
    """One target as the main loop has it, robot base frame, millimetres."""

    x_mm: float
    y_mm: float
    z_mm: float
    score: float
    flags: int = 0
    track_id: int = 0
    frames_fused: int = 1


class StatusValues(NamedTuple):
    """Checked status values, in wire units."""

    state: State
    fault_bits: int
    fps_centi: int
    latency_us: int


def _check_int(name: str, value: object, lo: int, hi: int) -> int:
    # operator.index takes int, IntFlag and numpy integers, but not floats; a bool
    # is an int to Python and almost always a mistake here.
    if isinstance(value, bool):
        raise TargetValueError(f"{name}={value!r} must be an integer, not a bool")
    try:
        v = operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        raise TargetValueError(f"{name}={value!r} must be an integer") from None
    if not lo <= v <= hi:
        raise TargetValueError(f"{name}={v} is outside {lo}..{hi}")
    return v


def _finite(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        # numpy scalars are not int/float subclasses for every dtype; accept
        # anything float() takes, but never a string.
        if isinstance(value, (str, bytes)) or not hasattr(value, "__float__"):
            raise TargetValueError(f"{name}={value!r} is not a number")
    f = float(value)  # type: ignore[arg-type]
    if not math.isfinite(f):
        raise TargetValueError(f"{name}={f!r} is not finite")
    return f


def mm_to_tenth_mm(name: str, value_mm: float) -> int:
    """Return ``value_mm`` in 0.1 mm as an int32, rounding half to even.

    Raises
    ------
    TargetValueError
        If the value is not a finite number or does not fit an int32.

    >>> mm_to_tenth_mm("x_mm", 123.45)
    1234
    >>> mm_to_tenth_mm("x_mm", -0.06)
    -1
    """
    f = _finite(name, value_mm)
    tenth = round(f * 10.0)
    if not INT32_MIN <= tenth <= INT32_MAX:
        raise TargetValueError(
            f"{name}={f!r} mm is outside the int32 0.1-mm range "
            f"({INT32_MIN / 10:.1f}..{INT32_MAX / 10:.1f} mm)"
        )
    return tenth


def target_from_mm(
    x_mm: float, y_mm: float, z_mm: float, score: float, flags: int = 0,
    track_id: int = 0, frames_fused: int = 1,
) -> TargetRecord:
    """Convert one target to its wire record.

    Parameters
    ----------
    x_mm, y_mm, z_mm : float
        Picking point in the robot base frame, millimetres.
    score : float
        Detector confidence in [0, 1]; sent as permille.
    flags : int
        :class:`~firmware_link.messages.TargetFlags` bits, a u16.
    track_id : int
        The stem's track across frames, a u32; 0 when the point is not tracked.
    frames_fused : int
        Camera frames the point was fused from, a u8; 1 for a one-frame point.

    Returns
    -------
    TargetRecord

    Raises
    ------
    TargetValueError
        Naming the value that does not fit.
    """
    s = _finite("score", score)
    if not 0.0 <= s <= 1.0:
        raise TargetValueError(f"score={s!r} is outside 0..1")
    return TargetRecord(
        mm_to_tenth_mm("x_mm", x_mm),
        mm_to_tenth_mm("y_mm", y_mm),
        mm_to_tenth_mm("z_mm", z_mm),
        round(s * 1000.0),
        _check_int("flags", flags, 0, U16_MAX),
        _check_int("track_id", track_id, 0, U32_MAX),
        _check_int("frames_fused", frames_fused, 0, U8_MAX),
    )


def targets_message(
    frame_seq: int, t_capture_us: int, targets: Iterable[Sequence[float]]
) -> Targets:
    """Check and convert one frame's targets into a TARGETS message.

    Parameters
    ----------
    frame_seq : int
        Camera frame sequence number, u32.
    t_capture_us : int
        Capture time in microseconds (appliance clock), u64.
    targets : iterable of (x_mm, y_mm, z_mm, score[, flags[, track_id[, frames_fused]]])
        At most 8. Trailing fields may be omitted: ``flags`` defaults to 0,
        ``track_id`` to 0 (untracked), ``frames_fused`` to 1.

    Returns
    -------
    Targets

    Raises
    ------
    TargetValueError
        If there are more than 8 targets or any value does not fit; the message
        names the target index and the field.
    """
    frame_seq = _check_int("frame_seq", frame_seq, 0, U32_MAX)
    t_capture_us = _check_int("t_capture_us", t_capture_us, 0, U64_MAX)
    records = []
    for i, t in enumerate(targets):
        if i >= MAX_TARGETS:
            raise TargetValueError(
                f"more than {MAX_TARGETS} targets in frame {frame_seq}; rank them and send the best"
            )
        if not 4 <= len(t) <= 7:
            raise TargetValueError(
                f"target {i}: expected (x_mm, y_mm, z_mm, score[, flags[, track_id"
                f"[, frames_fused]]]), got {len(t)} values"
            )
        try:
            records.append(target_from_mm(*t))
        except TargetValueError as exc:
            raise TargetValueError(f"target {i} of frame {frame_seq}: {exc}") from None
    return Targets(frame_seq, t_capture_us, tuple(records))


def status_values(state: State | int | str, fault_bits: int, fps: float, latency_ms: float) -> StatusValues:
    """Check status values and convert them to wire units.

    ``fps`` and ``latency_ms`` are telemetry: they saturate at the top of their
    wire type rather than being refused, but NaN or negative values are refused.

    Raises
    ------
    TargetValueError
        For an unknown state, fault bits that are not a u32, or a NaN/negative
        fps or latency.
    """
    try:
        st = State[state.upper()] if isinstance(state, str) else State(state)
    except (KeyError, ValueError):
        raise TargetValueError(
            f"state={state!r} is not one of {[s.name.lower() for s in State]}"
        ) from None
    bits = _check_int("fault_bits", fault_bits, 0, U32_MAX)
    f = _finite("fps", fps)
    lat = _finite("latency_ms", latency_ms)
    if f < 0 or lat < 0:
        raise TargetValueError(f"fps={f!r} and latency_ms={lat!r} must not be negative")
    return StatusValues(st, bits, min(round(f * 100.0), U16_MAX), min(round(lat * 1000.0), U32_MAX))

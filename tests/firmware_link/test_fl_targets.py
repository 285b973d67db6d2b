"""Conversion of the main loop's millimetres to wire integers: refuse, never wrap."""

from __future__ import annotations

import math

import numpy as np
import pytest

from firmware_link.errors import TargetValueError
from firmware_link.messages import State, TargetRecord
from firmware_link.targets import (
    INT32_MAX,
    mm_to_tenth_mm,
    status_values,
    target_from_mm,
    targets_message,
)


@pytest.mark.parametrize(
    ("mm", "tenth"),
    [
        (0.0, 0),
        (123.45, 1234),  # 1234.5 after scaling: rounds half to even
        (123.46, 1235),
        (-0.04, 0),
        (-987.66, -9877),
        (INT32_MAX / 10, INT32_MAX),  # the largest value that fits
        (-(2**31) / 10, -(2**31)),
    ],
)
def test_mm_to_tenth_mm(mm: float, tenth: int) -> None:
    assert mm_to_tenth_mm("x_mm", mm) == tenth


@pytest.mark.parametrize(
    ("value", "match"),
    [
        (math.nan, "not finite"),
        (math.inf, "not finite"),
        (-math.inf, "not finite"),
        ((INT32_MAX + 1) / 10, "int32 0.1-mm range"),  # one step past the top
        (-3e8, "int32 0.1-mm range"),
        ("12.5", "not a number"),  # a string is never a coordinate
        (None, "not a number"),
    ],
)
def test_mm_to_tenth_mm_refuses(value: object, match: str) -> None:
    with pytest.raises(TargetValueError, match=match):
        mm_to_tenth_mm("x_mm", value)  # type: ignore[arg-type]


def test_target_from_mm_and_numpy_scalars() -> None:
    assert target_from_mm(1.0, -2.0, 3.0, 0.5, 3) == TargetRecord(10, -20, 30, 500, 3)
    rec = target_from_mm(np.float32(1.5), np.float64(-2), np.int64(3), np.float32(1.0),
                         np.uint16(1))
    assert rec == TargetRecord(15, -20, 30, 1000, 1)


@pytest.mark.parametrize(
    ("target", "record"),
    [
        ((1, 2, 3, 0.5), TargetRecord(10, 20, 30, 500, 0, 0, 1)),  # no flags: untracked, one frame
        ((1, 2, 3, 0.5, 2), TargetRecord(10, 20, 30, 500, 2, 0, 1)),  # flags only
        ((1, 2, 3, 0.5, 2, 17), TargetRecord(10, 20, 30, 500, 2, 17, 1)),  # a track id
        ((1, 2, 3, 0.5, 2, 17, 6), TargetRecord(10, 20, 30, 500, 2, 17, 6)),  # all seven
        ((1, 2, 3, 0.5, 0, 2**32 - 1, 255), TargetRecord(10, 20, 30, 500, 0, 2**32 - 1, 255)),
        ((1, 2, 3, 0.5, 0, np.uint32(9), np.int64(0)), TargetRecord(10, 20, 30, 500, 0, 9, 0)),
    ],
)
def test_targets_message_takes_every_tuple_length(target: tuple, record: TargetRecord) -> None:
    msg = targets_message(7, 0, [target])
    assert msg.targets == (record,)
    assert all(type(v) is int for v in msg.targets[0])  # numpy scalars become wire ints


@pytest.mark.parametrize(
    ("target", "match"),
    [
        ((0, 0, 0, 1.5), "score=1.5"),  # confidence above 1
        ((0, 0, 0, -0.1), "score"),
        ((0, 0, 0, math.nan), "score=nan"),
        ((0, 0, 0, 0.5, -1), "flags=-1"),
        ((0, 0, 0, 0.5, 0x10000), "flags=65536"),
        ((0, 0, 0, 0.5, True), "bool"),  # a bool is a mistake, not a flag set
        ((0, 0, 0, 0.5, 1.0), "flags"),  # a float is not a flag set
        ((0, math.nan, 0, 0.5), "y_mm=nan"),
        ((0, 0, 0, 0.5, 0, -1), "track_id=-1"),
        ((0, 0, 0, 0.5, 0, 2**32), "track_id=4294967296"),  # one past the u32
        ((0, 0, 0, 0.5, 0, 7.0), "track_id"),  # a float is not an id
        ((0, 0, 0, 0.5, 0, None), "track_id"),  # untracked is 0, not None
        ((0, 0, 0, 0.5, 0, 1, 256), "frames_fused=256"),  # one past the u8
        ((0, 0, 0, 0.5, 0, 1, -1), "frames_fused=-1"),
        ((0, 0, 0, 0.5, 0, 1, False), "bool"),
        ((0, 0), "expected"),  # too few values
        ((0, 0, 0, 0.5, 0, 1, 1, 0), "expected"),  # too many values
    ],
)
def test_targets_message_names_the_bad_value(target: tuple, match: str) -> None:
    with pytest.raises(TargetValueError, match=match) as info:
        targets_message(7, 0, [(1, 2, 3, 0.5), target])
    assert "target 1 of frame 7" in str(info.value) or "target 1:" in str(info.value)


def test_targets_message_limits() -> None:
    assert len(targets_message(1, 2, [(0, 0, 0, 0.5)] * 8).targets) == 8
    with pytest.raises(TargetValueError, match="more than 8"):
        targets_message(1, 2, [(0, 0, 0, 0.5)] * 9)
    with pytest.raises(TargetValueError, match="frame_seq"):
        targets_message(2**32, 0, [])
    with pytest.raises(TargetValueError, match="t_capture_us"):
        targets_message(1, -1, [])
    assert targets_message(1, 2, ()).targets == ()


def test_status_values() -> None:
    assert status_values("running", 5, 29.87, 41.25) == (State.RUNNING, 5, 2987, 41250)
    assert status_values(State.FAULT, 0, 0, 0).state == State.FAULT
    # telemetry saturates instead of wrapping
    assert status_values(1, 0, 1e6, 1e12)[2:] == (0xFFFF, 0xFFFFFFFF)
    for bad in [("flying", 0, 1, 1), (9, 0, 1, 1), ("running", -1, 1, 1),
                ("running", 0, math.nan, 1), ("running", 0, 1, -5.0)]:
        with pytest.raises(TargetValueError):
            status_values(*bad)

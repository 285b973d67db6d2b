"""The frame codec: round trips in every slicing, a table of damaged streams, refusals.

The damaged-stream table is also fed to the C parser (test at the bottom), which
must refuse the same blocks for the same reasons.
"""

from __future__ import annotations

import struct
from collections.abc import Callable

import pytest

from firmware_link.cobs import crc16_ccitt_false
from firmware_link.codec import SPEC, BadFrame, Decoder, Frame, decode_block, encode
from firmware_link.errors import EncodeError
from firmware_link.messages import (
    Ack,
    Command,
    CommandCode,
    Hello,
    Role,
    Status,
    TargetRecord,
    Targets,
)
from firmware_link.vectors import (
    SAMPLE_MESSAGES,
    canonical,
    decode_events,
    raw_frame,
    write_vectors,
)


def target_payload(count_field: int, records: int, score: int = 500) -> bytes:
    rec = struct.pack("<iiiHHIB", 1, 2, 3, score, 0, 9, 1)
    return struct.pack("<IQB", 5, 6, count_field) + rec * records


CMD = encode(Command(CommandCode.PAUSE), 7)
CMD_TEXT = "FRAME command seq=7 command=1"
TGT_MSG = Targets(40, 123456, tuple(TargetRecord(1000 * i, -i, 7, 900, 0, i + 1, 3) for i in range(4)))
TGT = encode(TGT_MSG, 8)
TGT_TEXT = canonical(Frame(2, 8, TGT_MSG))


#: The schema hash of protocol version 1 (x, y, z, score, flags per target): what
#: firmware built before the track id says in its HELLO.
V1_SCHEMA_HASH = 0x9FEC3AC4
OLD_HELLO_PAYLOAD = struct.pack("<BBHI", 1, 2, 9, V1_SCHEMA_HASH)


def _bad_crc(type_id: int, seq: int, payload: bytes) -> bytes:
    """A frame whose CRC is off by one bit: everything else is right."""
    body = struct.pack("<BBH", SPEC.protocol_version, type_id, seq) + payload
    return raw_frame(type_id, seq, payload, crc=crc16_ccitt_false(body) ^ 0x0001)


# (name, stream, expected events). Each name is a C identifier: the C test reuses it.
DAMAGED = [
    # garbage in front, no zero in it: the frame's leading 0x00 ends it (cobs: its
    # first code byte points past the end)
    ("garbage_front", b"\x13\x37\x42" + CMD, ["BAD cobs", CMD_TEXT]),
    # garbage holding zeros: empty blocks are ignored, the non-empty one refused
    ("garbage_with_zeros", b"\x00\x00\x05\x00" + CMD, ["BAD cobs", CMD_TEXT]),
    # garbage that happens to be valid COBS but too short for a header
    ("garbage_short", b"\x02\x01" + CMD, ["BAD short", CMD_TEXT]),
    # a TARGETS frame whose CRC is one bit off, then the next frame is taken
    ("bad_crc_then_good", _bad_crc(2, 8, target_payload(1, 1)) + CMD, ["BAD crc", CMD_TEXT]),
    # a frame cut short inside a run, then a good one whose 0x00 ends it: the last
    # code byte points past the end
    ("truncated_mid_run", TGT[:-2] + CMD, ["BAD cobs", CMD_TEXT]),
    # a frame cut short on a run boundary: valid COBS, so the CRC catches it
    ("truncated_on_boundary", TGT[:-10] + CMD, ["BAD crc", CMD_TEXT]),
    # a good frame, then a tail cut short: nothing is invented from the tail
    ("truncated_tail", CMD + TGT[:-5], [CMD_TEXT]),
    # a stray 0x00 inside a frame splits it: the head ends on a run boundary (crc),
    # the rest starts mid-run (cobs); then resync
    ("zero_inside_frame", TGT[:30] + b"\x00" + TGT[31:] + CMD,
     ["BAD crc", "BAD cobs", CMD_TEXT]),
    # more than max_block bytes without a 0x00: counted once, dropped to the next 0x00
    ("oversized", b"\x01" * (SPEC.max_block + 1) + CMD, ["BAD oversized", CMD_TEXT]),
    # far longer still: still one refusal
    ("oversized_long", b"\x11" * 5000 + CMD, ["BAD oversized", CMD_TEXT]),
    # exactly max_block bytes is not oversized: it decodes (147 zeros) and fails the CRC
    ("max_block_exactly", b"\x00" + b"\x01" * SPEC.max_block + CMD, ["BAD crc", CMD_TEXT]),
    # CRC good, protocol version wrong: a COMMAND from version 1 firmware
    ("wrong_version", raw_frame(5, 1, b"\x01", version=1) + CMD, ["BAD version", CMD_TEXT]),
    # a HELLO keeps its layout in every version: decoded whatever its version, so the
    # receiver can name the old schema and refuse it (version 1's hash)
    ("old_version_hello", raw_frame(1, 4, OLD_HELLO_PAYLOAD, version=1) + CMD,
     [f"FRAME hello seq=4 protocol_version=1 role=2 device_id=9 schema_hash={V1_SCHEMA_HASH}",
      CMD_TEXT]),
    # ... but only a well-formed one: any other foreign-version block is refused for its version
    ("old_version_hello_short", raw_frame(1, 4, OLD_HELLO_PAYLOAD[:-1], version=1) + CMD,
     ["BAD version", CMD_TEXT]),
    ("old_version_hello_bad_role", raw_frame(1, 4, b"\x01\x07" + OLD_HELLO_PAYLOAD[2:], version=1)
     + CMD, ["BAD version", CMD_TEXT]),
    # a HELLO of this version with a bad role is refused on its value, as before
    ("hello_bad_role", raw_frame(1, 4, b"\x02\x07" + OLD_HELLO_PAYLOAD[2:]) + CMD,
     ["BAD value", CMD_TEXT]),
    # CRC good, message type unknown
    ("unknown_type", raw_frame(0x42, 1, b"\x01\x02") + CMD, ["BAD type", CMD_TEXT]),
    # CRC good, COMMAND with two payload bytes
    ("command_too_long", raw_frame(5, 1, b"\x01\x00") + CMD, ["BAD length", CMD_TEXT]),
    # CRC good, TARGETS with count 2 but one record (an oversized length claim)
    ("count_exceeds_records", raw_frame(2, 1, target_payload(2, 1)) + CMD,
     ["BAD length", CMD_TEXT]),
    # CRC good, TARGETS claiming count 9: refused on the count before the length
    # (nine records would not even fit a block: that is the oversized row)
    ("count_above_max", raw_frame(2, 1, target_payload(9, 0)) + CMD, ["BAD value", CMD_TEXT]),
    # CRC good, a score of 1001 permille
    ("score_above_max", raw_frame(2, 1, target_payload(1, 1, score=1001)) + CMD,
     ["BAD value", CMD_TEXT]),
    # CRC good, an unknown command code
    ("unknown_command", raw_frame(5, 1, b"\x63") + CMD, ["BAD value", CMD_TEXT]),
    # runs of delimiters are empty frames: ignored, not counted
    ("delimiter_run", b"\x00" * 10 + CMD + b"\x00" * 3, [CMD_TEXT]),
    # two good frames back to back
    ("back_to_back", CMD + TGT, [CMD_TEXT, TGT_TEXT]),
]


def _feed(stream: bytes, how: str) -> tuple[list[str], Decoder]:
    d = Decoder()
    if how == "whole":
        events = d.feed(stream)
    elif how == "halves":
        half = len(stream) // 2
        events = d.feed(stream[:half]) + d.feed(stream[half:])
    else:
        events = [e for i in range(len(stream)) for e in d.feed(stream[i : i + 1])]
    return [canonical(e) for e in events], d


FEEDS = ["whole", "halves", "bytes"]


@pytest.mark.parametrize("how", FEEDS)
@pytest.mark.parametrize(("name", "seq", "message"), SAMPLE_MESSAGES, ids=[s[0] for s in SAMPLE_MESSAGES])
def test_every_message_round_trips_in_every_slicing(name: str, seq: int, message: object,
                                                    how: str) -> None:
    wire = encode(message, seq)  # type: ignore[arg-type]
    events, d = _feed(wire, how)
    assert events == [canonical(Frame(SPEC.message(message.NAME).type_id, seq, message))]  # type: ignore[attr-defined]
    assert (d.frames, d.bad_frames, d.pending) == (1, 0, 0)
    frame = decode_block(wire[1:-1])
    assert isinstance(frame, Frame) and frame.message == message and frame.seq == seq


@pytest.mark.parametrize("how", FEEDS)
@pytest.mark.parametrize(("name", "stream", "expected"), DAMAGED, ids=[d[0] for d in DAMAGED])
def test_damaged_streams(name: str, stream: bytes, expected: list[str], how: str) -> None:
    events, d = _feed(stream, how)
    assert events == expected
    bad = [e for e in expected if e.startswith("BAD")]
    assert d.bad_frames == len(bad)
    assert sum(d.bad_by_reason.values()) == len(bad)
    assert d.frames == len(expected) - len(bad)


def test_bad_frame_keeps_header_when_crc_held() -> None:
    (bad, good) = Decoder().feed(raw_frame(0x42, 0x1234, b"\x01") + CMD)
    assert bad == BadFrame("type", 0x42, 0x1234, bad.block)
    assert isinstance(good, Frame)
    (crc_bad,) = Decoder().feed(_bad_crc(5, 3, b"\x01"))
    assert (crc_bad.reason, crc_bad.msg_type, crc_bad.seq) == ("crc", None, None)


def test_truncated_tail_is_held_until_more_arrives() -> None:
    d = Decoder()
    assert d.feed(TGT[:-5]) == []
    assert d.pending > 0
    assert [canonical(e) for e in d.feed(TGT[-5:])] == [TGT_TEXT]
    assert d.pending == 0


def test_reset_drops_partial_block_keeps_counters() -> None:
    d = Decoder()
    d.feed(b"\x13\x37" + CMD)
    assert d.feed(TGT[:20]) == [] and d.pending == 19
    d.reset()
    assert d.pending == 0
    # Without the reset, CMD's leading 0x00 would close the partial block as bad.
    assert [canonical(e) for e in d.feed(CMD)] == [CMD_TEXT]
    assert (d.frames, d.bad_frames) == (2, 1)


def test_wire_size_of_eight_targets() -> None:
    full = next(m for n, _, m in SAMPLE_MESSAGES if n == "targets_eight")
    # 4 header + 13 fixed + 8 * 21 + 2 CRC = 187 raw; +1 COBS code; +2 delimiters.
    assert SPEC.structs["target"].size == 21
    assert len(encode(full, 0)) == 190 == SPEC.max_block + 2


@pytest.mark.parametrize(
    ("build", "match"),
    [
        # seq is a u16
        (lambda: encode(Ack(2, 1), 0x10000), "seq"),
        (lambda: encode(Ack(2, 1), -1), "seq"),
        # nine targets do not fit a TARGETS frame
        (lambda: encode(Targets(1, 1, (TargetRecord(0, 0, 0, 0, 0),) * 9), 0), "exceed"),
        # the score is at most 1000 permille
        (lambda: encode(Targets(1, 1, (TargetRecord(0, 0, 0, 1001, 0),)), 0), "score_permille"),
        # track_id is a u32, frames_fused a u8 (protocol 2)
        (lambda: encode(Targets(1, 1, (TargetRecord(0, 0, 0, 0, 0, 2**32, 1),)), 0), "track_id"),
        (lambda: encode(Targets(1, 1, (TargetRecord(0, 0, 0, 0, 0, 1, 256),)), 0), "frames_fused"),
        # a coordinate beyond int32 must not wrap
        (lambda: encode(Targets(1, 1, (TargetRecord(2**31, 0, 0, 0, 0),)), 0), "x_tenth_mm"),
        # a float where an integer belongs
        (lambda: encode(Targets(1.5, 1, ()), 0), "frame_seq"),  # type: ignore[arg-type]
        # an enum value the spec does not list
        (lambda: encode(Hello(1, 7, 1, 1), 0), "role"),
        (lambda: encode(Status(9, 0, 0, 0, 0), 0), "state"),
        # a record with the wrong number of fields
        (lambda: encode(Targets(1, 1, ((1, 2, 3),)), 0), "record"),  # type: ignore[arg-type]
        # something that is not a message at all
        (lambda: encode("hello", 0), "not a wire message"),  # type: ignore[arg-type]
    ],
)
def test_encoder_refuses_out_of_range(build: Callable[[], bytes], match: str) -> None:
    with pytest.raises(EncodeError, match=match):
        build()


def test_encoder_takes_the_extremes() -> None:
    msg = Targets(2**32 - 1, 2**64 - 1, (TargetRecord(-(2**31), 2**31 - 1, 0, 1000, 0xFFFF,
                                                      2**32 - 1, 255),))
    (frame,) = Decoder().feed(encode(msg, 0xFFFF))
    assert frame.message == msg and frame.seq == 0xFFFF
    assert Hello(1, Role.CONTROLLER, 0xFFFF, 0xFFFFFFFF) == Decoder().feed(
        encode(Hello(1, Role.CONTROLLER, 0xFFFF, 0xFFFFFFFF), 1))[0].message


# -- C agreement ------------------------------------------------------------------
def _c_events(output: str) -> dict[str, list[str]]:
    by_name: dict[str, list[str]] = {}
    for line in output.splitlines():
        name, _, rest = line.partition(" ")
        by_name.setdefault(name, []).append(rest)
    return by_name


def test_c_parser_agrees_on_damaged_streams(c_tools, tmp_path) -> None:
    path = tmp_path / "damaged.txt"
    write_vectors(path, [(name, stream) for name, stream, _ in DAMAGED])
    c = _c_events(c_tools.run_vectors("decode", stdin=path.read_text()))
    for name, stream, expected in DAMAGED:
        got = [e for e in c[name] if not e.startswith("REENC")]
        assert got == decode_events(stream), name
        assert got[:-1] == expected, name

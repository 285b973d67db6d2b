"""The RTU splitter alone: every stream whole, in two parts and byte by byte."""

from __future__ import annotations

import pytest
from pymodbus.framer import FramerRTU

from firmware_link.modbus_rtu import RtuSplitter, crc16_modbus, frame_gap_s, rtu_frame

GAP = 0.02
REQ = rtu_frame(5, b"\x03\x00\x0d\x00\x01")
REPLY6 = rtu_frame(6, b"\x03\x04\x00\x01\x00\x02")
VENDOR = rtu_frame(6, b"\x41\x01\x02\x03")
FC16 = rtu_frame(5, b"\x10\x00\x0b\x00\x01\x02\x00\x01")
EXC = rtu_frame(6, b"\x83\x02")


def test_crc_matches_pymodbus() -> None:
    for body in (b"\x05\x03\x00\x0d\x00\x01", b"\x01", bytes(range(200))):
        assert crc16_modbus(body) == int.from_bytes(
            FramerRTU.compute_CRC(body).to_bytes(2, "big"), "little")


def test_gap_is_three_and_a_half_characters_or_20_ms() -> None:
    assert frame_gap_s(1200) == pytest.approx(3.5 * 11 / 1200)
    assert frame_gap_s(115200) == 0.02


def _split(parts: list[bytes], gap_after: set[int] = frozenset()) -> tuple[list[bytes], list[str]]:
    """Feed ``parts`` 1 ms apart (or after a silence where listed); return frames, drops."""
    drops: list[str] = []
    s = RtuSplitter(GAP, on_drop=lambda data, why: drops.append(why))
    now, out = 0.0, []
    for i, part in enumerate(parts):
        out += s.feed(part, now)
        now += 0.5 if i in gap_after else 0.001
    s.expire(now + 1.0)
    return out, drops


# Each row: a stream, the frames it holds, the drop reasons it causes.
STREAMS = [
    (REQ, [REQ], []),  # one request
    (REPLY6 + REQ, [REPLY6, REQ], []),  # another slave's reply, then ours
    (VENDOR + REQ, [VENDOR, REQ], []),  # a code the table does not know, by its CRC
    (EXC + FC16 + REQ, [EXC, FC16, REQ], []),  # exception reply, FC16, ours
    (b"\xff\x13" + REQ, [REQ], ["garbage"]),  # noise before a frame, dropped in one
    (REQ[:-1], [], ["silence"]),  # a truncated frame
    (REQ[:-1] + bytes([REQ[-1] ^ 1]), [], ["garbage", "silence"]),  # a bad CRC
]


@pytest.mark.parametrize(("stream", "frames", "drops"), STREAMS,
                         ids=["one", "reply-then-ours", "vendor-then-ours", "three",
                              "noise-first", "truncated", "bad-crc"])
def test_streams_whole_in_halves_and_byte_by_byte(stream: bytes, frames: list[bytes],
                                                  drops: list[str]) -> None:
    assert _split([stream]) == (frames, drops)
    for cut in range(1, len(stream)):
        assert _split([stream[:cut], stream[cut:]])[0] == frames, cut
    assert _split([bytes([b]) for b in stream])[0] == frames


def test_a_stray_byte_after_the_crc_voids_the_frame_when_it_comes_with_it() -> None:
    stream = REQ + b"\x00"
    assert _split([stream]) == ([], ["trailing", "silence"])
    for cut in range(1, len(stream)):
        expected = [REQ] if cut == len(REQ) else []
        # Cut right after the CRC, the read ended with the frame: it is answered
        # before the stray byte comes, which is then line noise of its own.
        assert _split([stream[:cut], stream[cut:]])[0] == expected, cut


def test_silence_ends_what_was_held() -> None:
    # A truncated frame, silence, then a whole one: only the whole one counts.
    frames, drops = _split([REQ[:5], REQ], gap_after={0})
    assert (frames, drops) == ([REQ], ["silence"])


def test_a_frame_is_held_until_what_follows_it_is_known() -> None:
    s = RtuSplitter(GAP)
    assert s.feed(REQ + REPLY6[:3], 0.0) == []  # the next frame's head came along
    assert s.holding
    assert s.feed(REPLY6[3:], 0.001) == [REQ, REPLY6]
    assert not s.holding


def test_the_buffer_stays_bounded() -> None:
    s = RtuSplitter(GAP)
    for i in range(100):
        s.feed(bytes([0x05, 0x41]) + bytes(range(250)), i * 0.001)
    assert len(s._buf) <= 512  # noqa: SLF001

"""COBS and CRC-16/CCITT-FALSE against published vectors."""

from __future__ import annotations

import pytest

from firmware_link.cobs import cobs_decode, cobs_encode, crc16_ccitt_false


@pytest.mark.parametrize(
    ("raw", "stuffed"),
    [
        # The examples of Cheshire & Baker / the Wikipedia COBS article.
        (b"\x00", b"\x01\x01"),
        (b"\x00\x00", b"\x01\x01\x01"),
        (b"\x00\x11\x00", b"\x01\x02\x11\x01"),
        (b"\x11\x22\x00\x33", b"\x03\x11\x22\x02\x33"),
        (b"\x11\x22\x33\x44", b"\x05\x11\x22\x33\x44"),
        (b"\x11\x00\x00\x00", b"\x02\x11\x01\x01\x01"),
        # 254 non-zero bytes: one full 0xFF run, then an empty final run.
        (bytes(range(1, 255)), b"\xff" + bytes(range(1, 255)) + b"\x01"),
        # 255 non-zero bytes: the run is split after 254.
        (bytes(range(1, 256)), b"\xff" + bytes(range(1, 255)) + b"\x02\xff"),
        # A zero right after a full run.
        (bytes(range(1, 255)) + b"\x00", b"\xff" + bytes(range(1, 255)) + b"\x01\x01"),
    ],
)
def test_cobs_known_vectors(raw: bytes, stuffed: bytes) -> None:
    assert cobs_encode(raw) == stuffed
    assert cobs_decode(stuffed) == raw


@pytest.mark.parametrize(
    "block",
    [
        b"",  # nothing: not even the code byte an empty frame has
        b"\x05\x11\x22",  # code promises 4 data bytes, 2 present: a truncated tail
        b"\x02\x11\x00",  # a 0x00 inside a block
        b"\x01\x03\x11",  # second run cut short
    ],
)
def test_cobs_decode_refuses_invalid(block: bytes) -> None:
    assert cobs_decode(block) is None


def test_cobs_output_never_holds_zero() -> None:
    data = bytes(i % 7 for i in range(1000))  # zeros every 7th byte, runs > 254 none
    assert 0 not in cobs_encode(data)
    assert cobs_decode(cobs_encode(data)) == data


@pytest.mark.parametrize(
    ("data", "crc"),
    [
        (b"123456789", 0x29B1),  # the catalogue check value of CRC-16/CCITT-FALSE
        (b"", 0xFFFF),  # init value, no final xor
        (b"\x00", 0xE1F0),
    ],
)
def test_crc16_ccitt_false(data: bytes, crc: int) -> None:
    assert crc16_ccitt_false(data) == crc

"""COBS byte stuffing and the CRC-16/CCITT-FALSE checksum, as pure functions.

COBS (Consistent Overhead Byte Stuffing, [CB99]_) rewrites a frame so that it holds
no 0x00 byte, which leaves 0x00 free to mark frame boundaries: a receiver that lost
sync only has to wait for the next 0x00. The overhead is one byte per 254.

References
----------
.. [CB99] S. Cheshire, M. Baker, "Consistent Overhead Byte Stuffing",
   IEEE/ACM Transactions on Networking 7(2), 1999.
"""

from __future__ import annotations

import binascii
import logging

logger = logging.getLogger(__name__)

__all__ = ["cobs_decode", "cobs_encode", "crc16_ccitt_false"]

_MAX_RUN = 254


def crc16_ccitt_false(data: bytes | bytearray | memoryview) -> int:
    """CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor.

    >>> hex(crc16_ccitt_false(b"123456789"))
    '0x29b1'
    """
    return binascii.crc_hqx(data, 0xFFFF)


def cobs_encode(data: bytes | bytearray) -> bytes:
    """Stuff ``data`` so that the result holds no 0x00 byte.

    Parameters
    ----------
    data : bytes
        Any bytes, zeros included.

    Returns
    -------
    bytes
        ``len(data) + 1 + len(data) // 254`` bytes at most, none of them 0x00.

    Notes
    -----
    Each zero-free piece between zeros becomes ``code, piece`` with
    ``code = len(piece) + 1``; pieces longer than 254 are cut into 254-byte runs
    with code 0xFF, which implies no zero. The C encoder emits the same bytes.

    >>> cobs_encode(b"\\x11\\x00\\x00\\x22").hex()
    '0211010222'
    """
    out = bytearray()
    for piece in bytes(data).split(b"\x00"):
        while len(piece) >= _MAX_RUN:
            out.append(0xFF)
            out += piece[:_MAX_RUN]
            piece = piece[_MAX_RUN:]
        out.append(len(piece) + 1)
        out += piece
    return bytes(out)


def cobs_decode(block: bytes | bytearray | memoryview) -> bytes | None:
    """Undo :func:`cobs_encode`; return None if ``block`` is not valid COBS.

    Invalid means a 0x00 inside the block, or a code byte that points past its end
    (the tail of a truncated frame). It never raises, because its input comes
    straight off the wire.

    >>> cobs_decode(bytes.fromhex("0211010222")).hex()
    '11000022'
    >>> cobs_decode(b"\\x05\\x11") is None
    True
    """
    n = len(block)
    if n == 0 or 0 in block:
        return None
    # Walk the chain of code bytes. Every code after the first stands where the
    # stuffed zero was, so the fast path copies the block once and zeroes those
    # positions; only a 0xFF code (a 254-byte run, implying no zero) forces the
    # slow path that drops the code byte instead.
    codes = []
    i = 0
    long_run = False
    while i < n:
        code = block[i]
        if code == 0xFF:
            long_run = True
        codes.append(i)
        i += code
    if i != n:
        return None
    if not long_run:
        out = bytearray(block)
        for pos in codes[1:]:
            out[pos] = 0
        return bytes(out[1:])
    out = bytearray()
    prev = None
    for pos in codes:
        if prev is not None and block[prev] != 0xFF:
            out.append(0)
        out += block[pos + 1 : pos + block[pos]]
        prev = pos
    return bytes(out)

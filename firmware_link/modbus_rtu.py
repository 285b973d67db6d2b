"""Modbus RTU framing for a server on a shared RS-485 bus: bytes in, whole frames out.

An RTU frame has no start marker and no length field::

    +---------+----------+----------------------+-----------------+
    | unit u8 | func u8  | data (0..252 bytes)  | CRC-16 (lo, hi) |
    +---------+----------+----------------------+-----------------+
    CRC-16/MODBUS: poly 0xA001 (reflected 0x8005), init 0xFFFF, low byte first

Its end is 3.5 character times of silence, which a PC never sees: a USB RS-485
adapter hands over whatever arrived within its latency timer (16 ms on FTDI), so
one read may hold another slave's request or reply and then ours, or two of our
requests. pymodbus 3.16.1 decodes the first frame of a read and discards the
rest. :class:`RtuSplitter` instead cuts the stream into frames itself:

* the function code gives the candidate lengths (a request and a reply of the
  same code differ: FC03 asks in 8 bytes, answers in 5 + byte count); the
  candidate whose CRC checks is the frame. Codes it does not know (vendor codes,
  FC08, FC2B) end at the first length whose CRC checks;
* bytes that make no frame (line noise, a frame cut by a port reopen) are
  skipped one at a time until a frame starts; bytes still held when silence
  follows them are dropped;
* frames are released only when the bytes after them are accounted for: the read
  ended at their end, or a frame follows. A frame followed by bytes that never
  become a frame (one stray byte after the CRC) is malformed and dropped, as the
  silence rule of RTU would have it. A stray byte that comes in a later read
  than the frame cannot be told from the head of the next frame; the frame
  has been answered by then.

The CRC lets a false frame through with odds near 2^-16 per candidate; the
server then still checks the request's own length and fields.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

logger = logging.getLogger(__name__)

__all__ = ["MAX_FRAME", "RtuSplitter", "crc16_modbus", "frame_gap_s", "rtu_frame"]

#: Longest RTU frame: unit, function, 252 data bytes, CRC.
MAX_FRAME = 256
_MIN_FRAME = 4
_NEED = 0  # _frame_len: more bytes needed
_BAD = -1  # _frame_len: no frame starts here
# USB serial adapters deliver bytes in bursts (an FTDI latency timer is 16 ms), so
# a gap shorter than this may fall inside one frame. PLC poll cycles are longer.
_MIN_GAP_S = 0.02


def _crc_table() -> tuple[int, ...]:
    table = []
    for byte in range(256):
        crc = byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
        table.append(crc)
    return tuple(table)


_CRC_TABLE = _crc_table()


def crc16_modbus(data: bytes) -> int:
    """CRC-16/MODBUS of ``data``; the frame carries it low byte first.

    >>> hex(crc16_modbus(b"123456789"))
    '0x4b37'
    """
    crc = 0xFFFF
    for b in data:
        crc = (crc >> 8) ^ _CRC_TABLE[(crc ^ b) & 0xFF]
    return crc


def rtu_frame(unit: int, pdu: bytes) -> bytes:
    """Return the RTU frame of ``pdu`` (function code and data) for ``unit``."""
    body = bytes([unit]) + pdu
    return body + crc16_modbus(body).to_bytes(2, "little")


def frame_gap_s(baud: int) -> float:
    """Silence that ends a frame: 3.5 characters of 11 bits, at least 20 ms."""
    return max(3.5 * 11 / baud, _MIN_GAP_S)


def _fixed(n: int) -> Callable[[bytes], int]:
    return lambda b: n


def _counted(pos: int) -> Callable[[bytes], int]:
    """Length of a frame whose byte count is the u8 at ``pos`` (data follows it)."""
    return lambda b: b[pos] + pos + 3 if len(b) > pos else _NEED


def _counted16(b: bytes) -> int:
    """FC18 reply: a u16 byte count at 2..3 (FIFO count and values follow it)."""
    return (b[2] << 8 | b[3]) + 6 if len(b) > 3 else _NEED


# Candidate lengths per function code: the request's and the reply's (Modbus
# Application Protocol v1.1b3). Codes not here are found by their CRC alone.
_LENGTHS: dict[int, tuple[Callable[[bytes], int], ...]] = {
    0x01: (_fixed(8), _counted(2)),
    0x02: (_fixed(8), _counted(2)),
    0x03: (_fixed(8), _counted(2)),
    0x04: (_fixed(8), _counted(2)),
    0x05: (_fixed(8),),
    0x06: (_fixed(8),),
    0x07: (_fixed(4), _fixed(5)),
    0x0B: (_fixed(4), _fixed(8)),
    0x0C: (_fixed(4), _counted(2)),
    0x0F: (_counted(6), _fixed(8)),
    0x10: (_counted(6), _fixed(8)),
    0x11: (_fixed(4), _counted(2)),
    0x14: (_counted(2),),
    0x15: (_counted(2),),
    0x16: (_fixed(10),),
    0x17: (_counted(10), _counted(2)),
    0x18: (_fixed(6), _counted16),
}


def _crc_ok(buf: bytes, n: int) -> bool:
    return crc16_modbus(buf[: n - 2]) == buf[n - 2] | buf[n - 1] << 8


def _scan_crc(buf: bytes) -> int:
    """Shortest length from 4 whose CRC checks, or 0; one pass over ``buf``."""
    crc = 0xFFFF
    top = min(len(buf), MAX_FRAME)
    for i in range(top - 2):
        crc = (crc >> 8) ^ _CRC_TABLE[(crc ^ buf[i]) & 0xFF]
        if i >= 1 and crc == buf[i + 1] | buf[i + 2] << 8:
            return i + 3
    return 0


def _frame_len(buf: bytes, *, scan: bool = True) -> int:
    """Length of the frame at the start of ``buf``, or ``_NEED`` or ``_BAD``."""
    if len(buf) < _MIN_FRAME:
        return _NEED
    fc = buf[1]
    rules = (_fixed(5),) if fc & 0x80 else _LENGTHS.get(fc)
    if rules is None:
        if not scan:
            return _BAD
        n = _scan_crc(buf)
        if n:
            return n
        return _BAD if len(buf) >= MAX_FRAME else _NEED
    need = False
    for n in sorted({rule(buf) for rule in rules}):
        if n == _NEED:
            need = True
        elif not _MIN_FRAME <= n <= MAX_FRAME:
            continue
        elif n > len(buf):
            need = True
        elif _crc_ok(buf, n):
            return n
    return _NEED if need else _BAD


class RtuSplitter:
    """Cut a received byte stream into RTU frames (see the module docstring).

    Parameters
    ----------
    gap_s : float
        Silence after which held bytes are dropped (:func:`frame_gap_s`).
    on_drop : callable, optional
        Called with ``(bytes, reason)`` for every block dropped, for the ring
        and the counters. Reasons: ``garbage``, ``trailing``, ``silence``.
    """

    def __init__(self, gap_s: float, on_drop: Callable[[bytes, str], None] | None = None) -> None:
        self.gap_s = gap_s
        self._on_drop = on_drop
        self._buf = b""
        self._pending: list[bytes] = []
        self._last_rx_s = 0.0

    @property
    def holding(self) -> bool:
        """True while bytes wait for more bytes or for silence."""
        return bool(self._buf)

    def deadline_s(self) -> float:
        """When held bytes will be dropped unless more arrive."""
        return self._last_rx_s + self.gap_s

    def reset(self) -> None:
        """Forget everything held (after a port reopen)."""
        self._buf = b""
        self._pending.clear()

    def feed(self, data: bytes, now: float) -> list[bytes]:
        """Take one read's bytes; return the frames completed and accounted for.

        Parameters
        ----------
        data : bytes
            What the port returned.
        now : float
            Monotonic time of the read, seconds.

        Returns
        -------
        list of bytes
            Whole frames, unit byte to CRC, in arrival order.
        """
        self.expire(now)
        self._last_rx_s = now
        buf = self._buf + data
        while buf:
            n = _frame_len(buf)
            if n > 0:
                self._pending.append(buf[:n])
                buf = buf[n:]
                continue
            skip = 1 if n == _BAD else self._garbage_before_frame(buf)
            if not skip:
                break
            self._drop_pending()
            self._drop(buf[:skip], "garbage")
            buf = buf[skip:]
        self._buf = buf[-2 * MAX_FRAME :]
        if self._buf:
            return []
        out, self._pending = self._pending, []
        return out

    def expire(self, now: float) -> None:
        """Drop held bytes, and the frames they followed, once silence ended them."""
        if self._buf and now - self._last_rx_s >= self.gap_s:
            self._drop_pending()
            self._drop(self._buf, "silence")
            self._buf = b""

    def _garbage_before_frame(self, buf: bytes) -> int:
        """Offset of a complete frame of a known code later in ``buf``, or 0.

        The start of ``buf`` waits for more bytes, but if a whole frame follows
        within this read, what came before it was noise, not a frame's head.
        """
        for i in range(1, len(buf) - _MIN_FRAME + 1):
            if _frame_len(buf[i:], scan=False) > 0:
                return i
        return 0

    def _drop_pending(self) -> None:
        # Frames followed by bytes that made no frame had no silence after them.
        for frame in self._pending:
            self._drop(frame, "trailing")
        self._pending.clear()

    def _drop(self, data: bytes, reason: str) -> None:
        logger.debug("modbus: dropped %d bytes (%s)", len(data), reason)
        if self._on_drop is not None:
            self._on_drop(data, reason)

"""An RTU framer for pymodbus 3.16.1 that honours the silence between frames.

pymodbus's ``FramerRTU`` finds frames by decoding, not by timing. Bytes it cannot
decode (another slave's vendor function code, line noise) stay in its buffer; the
next request is appended to them, the hunt then meets a CRC failure and drops the
whole buffer, our request included. On a shared RS-485 bus that loses one poll
after every foreign frame it does not know.

Modbus RTU says a frame ends with 3.5 character times of silence. This framer
applies that: bytes that were followed by silence are a frame of their own, so
they are dropped before the new bytes are decoded.
"""

from __future__ import annotations

import logging
import time

from pymodbus.framer import FramerRTU

logger = logging.getLogger(__name__)

__all__ = ["GapRtuFramer", "frame_gap_s"]

# USB serial adapters deliver bytes in bursts (an FTDI latency timer is 16 ms), so
# a gap shorter than this may fall inside one frame. PLC poll cycles are longer.
_MIN_GAP_S = 0.02


def frame_gap_s(baud: int) -> float:
    """Silence that ends a frame: 3.5 characters of 11 bits, at least 20 ms."""
    return max(3.5 * 11 / baud, _MIN_GAP_S)


class GapRtuFramer(FramerRTU):
    """``FramerRTU`` that drops held bytes once silence has followed them."""

    gap_s = _MIN_GAP_S

    def __init__(self, decoder) -> None:  # noqa: ANN001 - pymodbus's DecodePDU
        super().__init__(decoder)
        self._held = 0
        self._held_at_s = 0.0

    def decode(self, data: bytes) -> tuple[int, int, int, bytes]:
        """Decode like ``FramerRTU``, after dropping bytes that silence ended."""
        now = time.monotonic()
        skip = 0
        if self._held and len(data) > self._held and now - self._held_at_s >= self.gap_s:
            skip = self._held
            logger.debug("modbus: dropped %d undecodable bytes ended by silence", skip)
        used, dev_id, tid, frame = super().decode(data[skip:])
        if used:
            self._held = 0
            return used + skip, dev_id, tid, frame
        self._held = len(data) - skip
        self._held_at_s = now
        return skip, dev_id, tid, frame

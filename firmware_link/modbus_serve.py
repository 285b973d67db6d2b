"""Serving the register map: one RTU request frame in, one reply frame (or silence) out.

Only the map's function codes are served, each request checked against the
Modbus Application Protocol's own rules before the map's:

=========  ======================================  ================================
Code       Request                                 Refused with
=========  ======================================  ================================
03, 04     read ``count`` registers from ``addr``  03 if count is not 1..125,
                                                   02 if the range leaves the map
06         write one register                      02 unless it is ``command``,
                                                   03 for an unknown command,
                                                   06 while the command queue is full
16         write ``count`` registers               03 if count is not 1..123 or the
                                                   byte count is not 2 x count,
                                                   then as 06
any other  (FC01, 05, 07, 08, 0B, 11, 2B, ...)     01
=========  ======================================  ================================

A request whose frame length does not fit its code (one byte too many or too
few) gets no reply: it is not the request the PLC meant. Requests for another
unit id, and broadcasts (id 0), get no reply and change nothing: on a shared
RS-485 bus a reply from the wrong slave is a bus fault, and a broadcast command
could not be refused.

pymodbus supplies the reply PDUs' encoding; the framing and the decisions are
here, because pymodbus 3.16.1's server answers codes outside the map by itself
(FC08 echoes, FC11 reports pymodbus by name) and cannot be told not to.
"""

from __future__ import annotations

import logging
import struct
from collections.abc import Callable
from typing import NamedTuple

from pymodbus.constants import ExcCodes
from pymodbus.pdu import ExceptionResponse, ModbusPDU
from pymodbus.pdu.register_message import (
    ReadHoldingRegistersResponse,
    ReadInputRegistersResponse,
    WriteMultipleRegistersResponse,
    WriteSingleRegisterResponse,
)

from .modbus_map import COMMAND_ADDRESS, MAP_SIZE
from .modbus_rtu import rtu_frame

logger = logging.getLogger(__name__)

__all__ = ["MapServer", "Outcome"]

_MAX_READ = 125
_MAX_WRITE = 123
_ADDR_COUNT = struct.Struct(">HH")
_READ_REPLY = {3: ReadHoldingRegistersResponse, 4: ReadInputRegistersResponse}


class Outcome(NamedTuple):
    """What became of one frame.

    ``kind`` is ``served``, ``exception`` (an exception reply), ``malformed`` (ours,
    not answered) or ``foreign`` (another unit's, or a broadcast). ``reply`` is
    the RTU frame to send, or None.
    """

    kind: str
    reply: bytes | None = None
    note: str = ""


class MapServer:
    """Decide the reply to each frame, for one unit id and the register map.

    Parameters
    ----------
    unit_id : int
        The unit this appliance answers to.
    read_words : callable
        ``read_words()`` returns the whole map image (one consistent snapshot).
    write_command : callable
        ``write_command(value)`` takes a PLC's write to the command register;
        returns None if the command was taken, else the exception code.
    """

    def __init__(
        self,
        unit_id: int,
        read_words: Callable[[], list[int]],
        write_command: Callable[[int], ExcCodes | None],
    ) -> None:
        self.unit_id = unit_id
        self._read_words = read_words
        self._write_command = write_command

    def is_ours(self, frame: bytes) -> bool:
        """True if ``frame`` is addressed to this unit (a request we must consider)."""
        return frame[0] == self.unit_id

    def handle(self, frame: bytes) -> Outcome:
        """Return what to do with one whole RTU frame (unit byte to CRC)."""
        if not self.is_ours(frame):
            return Outcome("foreign")
        fc, body = frame[1], frame[2:-2]
        if fc & 0x80:
            # An exception reply bearing our id: another slave with our id.
            return Outcome("malformed", note="a reply from a device with our unit id")
        if fc in (3, 4):
            return self._read(fc, body)
        if fc == 6:
            return self._write_single(body)
        if fc == 16:
            return self._write_multiple(body)
        return self._exception(fc, ExcCodes.ILLEGAL_FUNCTION, f"function {fc:#04x}")

    def _reply(self, pdu: ModbusPDU) -> Outcome:
        return Outcome("served", rtu_frame(self.unit_id, bytes([pdu.function_code]) + pdu.encode()))

    def _exception(self, fc: int, code: ExcCodes, note: str) -> Outcome:
        pdu = ExceptionResponse(fc, code)
        return Outcome("exception",
                       rtu_frame(self.unit_id, bytes([pdu.function_code]) + pdu.encode()),
                       f"{note}: exception {int(code):02d}")

    def _read(self, fc: int, body: bytes) -> Outcome:
        if len(body) != 4:
            return Outcome("malformed", note=f"FC{fc:02d} with {len(body)} data bytes")
        address, count = _ADDR_COUNT.unpack(body)
        if not 1 <= count <= _MAX_READ:
            return self._exception(fc, ExcCodes.ILLEGAL_VALUE, f"read of {count} registers")
        if address + count > MAP_SIZE:
            return self._exception(fc, ExcCodes.ILLEGAL_ADDRESS,
                                   f"read of {address}..{address + count - 1}")
        words = self._read_words()
        return self._reply(_READ_REPLY[fc](registers=words[address : address + count]))

    def _write_single(self, body: bytes) -> Outcome:
        if len(body) != 4:
            return Outcome("malformed", note=f"FC06 with {len(body)} data bytes")
        address, value = _ADDR_COUNT.unpack(body)
        refused = self._refuse_write(6, address, 1)
        if refused is not None:
            return refused
        code = self._write_command(value)
        if code is not None:
            return self._exception(6, code, f"command {value}")
        return self._reply(WriteSingleRegisterResponse(address=address, registers=[value]))

    def _write_multiple(self, body: bytes) -> Outcome:
        if len(body) < 5 or len(body) != 5 + body[4]:
            return Outcome("malformed", note=f"FC16 with {len(body)} data bytes")
        address, count = _ADDR_COUNT.unpack(body[:4])
        if not 1 <= count <= _MAX_WRITE or body[4] != 2 * count:
            return self._exception(16, ExcCodes.ILLEGAL_VALUE,
                                   f"write of {count} registers in {body[4]} bytes")
        refused = self._refuse_write(16, address, count)
        if refused is not None:
            return refused
        value = body[5] << 8 | body[6]
        code = self._write_command(value)
        if code is not None:
            return self._exception(16, code, f"command {value}")
        return self._reply(WriteMultipleRegistersResponse(address=address, count=count))

    def _refuse_write(self, fc: int, address: int, count: int) -> Outcome | None:
        if address != COMMAND_ADDRESS or count != 1:
            return self._exception(fc, ExcCodes.ILLEGAL_ADDRESS,
                                   f"write of {address}..{address + count - 1}")
        return None

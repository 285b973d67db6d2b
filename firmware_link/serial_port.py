"""Opening the serial port both link backends use, and the errors that means.

One definition, so the framed link and the Modbus server open the port with the
same settings and treat the same failures as "retry later": a missing device
(``SerialException``), a device that is not a tty or refuses the line settings
(``termios.error``, which is not an ``OSError``), or a bad setting (``ValueError``).
"""

from __future__ import annotations

import logging
import termios

import serial

from .settings import LinkConfig

logger = logging.getLogger(__name__)

__all__ = ["OPEN_ERRORS", "PORT_ERRORS", "open_serial"]

_PARITY = {"N": serial.PARITY_NONE, "E": serial.PARITY_EVEN, "O": serial.PARITY_ODD}

#: What opening a port can raise that means "not now", to be retried with backoff.
OPEN_ERRORS = (serial.SerialException, OSError, ValueError, termios.error)
#: What using an open port can raise when it is lost (unplugged, hung up).
PORT_ERRORS = (serial.SerialException, OSError)


def open_serial(config: LinkConfig) -> serial.Serial:
    """Open the configured port, non-blocking for reads, exclusive.

    ``exclusive`` takes an advisory lock, so a second appliance process on the
    same port fails at once instead of interleaving frames.
    """
    return serial.Serial(
        port=config.port,
        baudrate=config.baud,
        bytesize=serial.EIGHTBITS,
        parity=_PARITY[config.parity],
        stopbits=config.stopbits,
        timeout=0,
        write_timeout=config.write_timeout_s,
        exclusive=True,
    )

"""firmware_link: the wire protocol between the tomato-edge appliance and the arm controller.

Two backends behind one :class:`Link` interface, chosen by ``LinkConfig.protocol``:
``framed`` (COBS + CRC-16 frames to a microcontroller; C reference in ``c/``) and
``modbus`` (Modbus RTU server for a PLC). ``none`` opens nothing. This package
imports nothing from ``edge``; pymodbus is imported only for ``modbus``.

>>> from firmware_link import LinkConfig, open_link
>>> link = open_link(LinkConfig(protocol="none"))
>>> link.start(); link.publish(1, 0, [(100.0, -20.5, 612.3, 0.93, 0)]); link.close()
>>> link.counters().targets_published
1
"""

from __future__ import annotations

import logging

from .api import BACKENDS, CommandEvent, Link, LinkCounters, backend_class, open_link
from .errors import (
    EncodeError,
    LinkBackendError,
    LinkClosedError,
    LinkError,
    SpecError,
    TargetValueError,
)
from .messages import CommandCode, FaultBits, State, TargetFlags
from .settings import LinkConfig
from .targets import TargetMM

logger = logging.getLogger(__name__)

__all__ = [
    "BACKENDS",
    "CommandCode",
    "CommandEvent",
    "EncodeError",
    "FaultBits",
    "Link",
    "LinkBackendError",
    "LinkClosedError",
    "LinkConfig",
    "LinkCounters",
    "LinkError",
    "SpecError",
    "State",
    "TargetFlags",
    "TargetMM",
    "TargetValueError",
    "backend_class",
    "open_link",
]

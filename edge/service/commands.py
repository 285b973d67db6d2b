"""The controller's commands as the loop honours them, within one frame.

``pause`` stops publishing (and clears what was published); ``resume`` starts again;
``request_targets`` publishes the next frame's targets even while paused, once;
``clear_fault`` is logged: faults clear themselves when their cause is gone.
"""

from __future__ import annotations

import logging

from firmware_link.messages import CommandCode

logger = logging.getLogger(__name__)


class CommandState:
    """What the controller has asked for so far."""

    def __init__(self) -> None:
        self.paused = False
        self._one_shot = False
        self.received: dict[str, int] = {}

    def apply(self, command: CommandCode | int) -> None:
        """Take one command; unknown codes are counted and otherwise ignored."""
        try:
            code = CommandCode(int(command))
        except ValueError:
            self.received["unknown"] = self.received.get("unknown", 0) + 1
            logger.warning("controller sent unknown command %s; ignored", command)
            return
        name = code.name.lower()
        self.received[name] = self.received.get(name, 0) + 1
        if code is CommandCode.PAUSE:
            self.paused = True
        elif code is CommandCode.RESUME:
            self.paused = False
        elif code is CommandCode.REQUEST_TARGETS:
            self._one_shot = True
        logger.info("controller command: %s", name)

    def take_one_shot(self) -> bool:
        """True once after a ``request_targets``."""
        shot, self._one_shot = self._one_shot, False
        return shot

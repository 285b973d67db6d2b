"""Errors raised by firmware_link.

Every error derives from :class:`LinkError`, so the appliance's main loop can catch
the whole package at one boundary and decide: reconnect, safe state, or exit.
The decoder never raises on bad input; these errors are for the caller's mistakes
(a coordinate that cannot be sent, a bad spec file) and for start-up failures.
"""

from __future__ import annotations

import logging

logger = logging.getLogger(__name__)

__all__ = [
    "EncodeError",
    "LinkBackendError",
    "LinkClosedError",
    "LinkError",
    "SpecError",
    "TargetValueError",
]


class LinkError(Exception):
    """Base of every error raised by firmware_link."""


class SpecError(LinkError):
    """The message specification file is malformed or inconsistent."""


class EncodeError(LinkError, ValueError):
    """A message cannot be encoded: a field is out of range or of the wrong type."""


class TargetValueError(EncodeError):
    """A target or status value was refused (NaN, infinite, or out of wire range).

    Raised by ``Link.publish`` and ``Link.set_status`` in the caller's thread, so a
    bad coordinate is refused where it was made and is never wrapped or clipped.
    """


class LinkBackendError(LinkError):
    """The configured link backend is unknown or its runtime is not installed."""


class LinkClosedError(LinkError):
    """A link was used after :meth:`close`."""

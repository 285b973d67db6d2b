"""A small ring of the last frames sent and received, dumped into link errors.

When a link error is logged the question is always "what was on the wire just
before?". The ring answers it without a capture tool (pymodbus keeps the same
kind of record, ``MAX_FRAMES``).
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from collections.abc import Callable
from typing import NamedTuple

logger = logging.getLogger(__name__)

__all__ = ["FrameRing", "RingEntry"]


class RingEntry(NamedTuple):
    """One recorded frame."""

    t_s: float
    direction: str
    note: str
    data: bytes


class FrameRing:
    """Keep the last ``size`` frames (32 by default), oldest dropped first.

    Parameters
    ----------
    size : int
        Frames kept.
    clock : callable
        Time source, seconds (``time.monotonic``).
    max_bytes : int
        Bytes kept of each frame; the ring stays small whatever arrives.
    """

    def __init__(
        self, size: int = 32, *, clock: Callable[[], float] = time.monotonic, max_bytes: int = 160
    ) -> None:
        self._entries: deque[RingEntry] = deque(maxlen=size)
        self._clock = clock
        self._max_bytes = max_bytes
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._entries)

    def record(self, direction: str, data: bytes, note: str = "") -> None:
        """Add one frame; ``direction`` is e.g. ``tx``, ``rx`` or ``rx-bad``."""
        with self._lock:
            self._entries.append(
                RingEntry(self._clock(), direction, note, bytes(data[: self._max_bytes]))
            )

    def entries(self) -> list[RingEntry]:
        """Return a copy of the recorded frames, oldest first."""
        with self._lock:
            return list(self._entries)

    def dump(self) -> str:
        """Return one line per frame: age, direction, note, hex bytes."""
        entries = self.entries()
        if not entries:
            return "  (no frames recorded)"
        now = self._clock()
        return "\n".join(
            f"  {e.t_s - now:+9.3f}s {e.direction:<6} {e.note:<24} {e.data.hex(' ')}"
            for e in entries
        )

"""A one-place mailbox between the capture thread and the main loop.

The latest frame wins: the loop never works on a backlog, and nothing grows without
bound. A frame that is overwritten before the loop took it is counted as dropped.
"""

from __future__ import annotations

import threading
from typing import Generic, TypeVar

T = TypeVar("T")


class LatestSlot(Generic[T]):
    """Holds at most one item; ``put`` overwrites, ``take`` waits for a fresh one.

    Examples
    --------
    >>> slot = LatestSlot()
    >>> slot.put(1); slot.put(2)
    >>> slot.take(timeout_s=0.0), slot.dropped
    (2, 1)
    >>> slot.take(timeout_s=0.0) is None
    True
    """

    def __init__(self, *, lossless: bool = False) -> None:
        self.lossless = lossless    # put waits for the reader instead of overwriting
        self._cv = threading.Condition()
        self._item: T | None = None
        self._closed = False
        self.dropped = 0
        self.put_count = 0

    def put(self, item: T) -> None:
        """Store ``item``, replacing (and counting) one that was never taken.

        In lossless mode (a recording played for evaluation: every frame counts) it
        waits until the reader took the last one, or the slot is closed.
        """
        with self._cv:
            if self.lossless:
                self._cv.wait_for(lambda: self._item is None or self._closed)
            if self._item is not None:
                self.dropped += 1
            self._item = item
            self.put_count += 1
            self._cv.notify_all()

    def take(self, timeout_s: float) -> T | None:
        """Return the fresh item, waiting up to ``timeout_s``; None if none came."""
        with self._cv:
            if self._item is None and not self._closed:
                self._cv.wait_for(lambda: self._item is not None or self._closed, timeout_s)
            item, self._item = self._item, None
            self._cv.notify_all()
            return item

    def discard(self) -> None:
        """Forget an untaken item (after a fault nothing from before it is used)."""
        with self._cv:
            self._item = None
            self._cv.notify_all()

    def close(self) -> None:
        """Wake a waiting ``take`` for good (shutdown)."""
        with self._cv:
            self._closed = True
            self._cv.notify_all()

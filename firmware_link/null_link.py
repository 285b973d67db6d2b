"""The ``none`` backend: no port is opened; published values are checked and dropped.

Useful on a bench without an arm: the main loop runs unchanged, a bad coordinate
still raises, and the counters still show what would have been sent.
"""

from __future__ import annotations

import logging

from .core import LinkCore

logger = logging.getLogger(__name__)

__all__ = ["NullLink"]


class NullLink(LinkCore):
    """A link to nowhere, with the same interface as the real ones."""

    backend_name = "none"

    def start(self) -> None:
        """Nothing to start; logs once that no link is configured."""
        self._check_open()
        logger.info("link: protocol 'none', targets are checked and dropped")

    def close(self) -> None:
        """Mark closed (idempotent)."""
        super().close()

    def _wake(self) -> None:
        # No thread takes the queue, so keep it empty: count and drop at once.
        with self._lock:
            self._queue.clear()
            self._clear_pending = False

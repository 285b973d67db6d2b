"""Rate-limited logging of repeated link events, with counts.

A controller with the wrong firmware, a looped-back line or a noisy connector
repeats the same fault many times a second. Logging each one floods the journal
and hides everything else, while logging none hides the fault. The link counts
every event (in :class:`~firmware_link.api.LinkCounters`) and logs each kind at
most once per interval, saying how many there were since it last logged.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable

logger = logging.getLogger(__name__)

__all__ = ["LOG_INTERVAL_S", "LogLimiter"]

#: Seconds between two log records of the same kind of event.
LOG_INTERVAL_S = 5.0


class LogLimiter:
    """Log each kind of event at most once per ``interval_s``.

    Parameters
    ----------
    log : logging.Logger
        Where the records go (the caller's module logger).
    interval_s : float
        Least time between two records of one kind.
    clock : callable
        Monotonic time source, seconds.

    Notes
    -----
    The first event of a kind is logged at once; the ones within the next
    ``interval_s`` are only counted, and the next record after the interval
    carries their number. ``detail`` is called only when a record is written, so
    an expensive dump (the frame ring) costs nothing while the kind is muted.

    >>> import logging
    >>> t = [0.0]
    >>> lim = LogLimiter(logging.getLogger("doc"), interval_s=1.0, clock=lambda: t[0])
    >>> [lim.event("noise", logging.WARNING, "bad frame") for _ in range(3)]
    [True, False, False]
    >>> t[0] = 1.5; lim.event("noise", logging.WARNING, "bad frame")
    True
    """

    def __init__(
        self,
        log: logging.Logger,
        *,
        interval_s: float = LOG_INTERVAL_S,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self._log = log
        self._interval_s = interval_s
        self._clock = clock
        self._last_s: dict[str, float] = {}
        self._count: dict[str, int] = {}

    def event(
        self,
        kind: str,
        level: int,
        msg: str,
        *args: object,
        detail: Callable[[], str] | None = None,
    ) -> bool:
        """Count one event of ``kind``; log it if that kind was quiet long enough.

        Parameters
        ----------
        kind : str
            Events of one kind share a limit.
        level : int
            Logging level of the record.
        msg, *args
            The message, with lazy ``%`` arguments as ``logging`` takes them.
        detail : callable, optional
            Returns text appended on its own lines (e.g. the frame ring).

        Returns
        -------
        bool
            True if a record was written.
        """
        now = self._clock()
        n = self._count.get(kind, 0) + 1
        last = self._last_s.get(kind)
        if last is not None and now - last < self._interval_s:
            self._count[kind] = n
            return False
        self._last_s[kind] = now
        self._count[kind] = 0
        tail = f" [{n} of these since the last report; at most one report per " \
               f"{self._interval_s:g} s]"
        if detail is not None:
            tail += "\n" + detail()
        self._log.log(level, msg + "%s", *args, tail)
        return True

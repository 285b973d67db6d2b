"""systemd's notify protocol, spoken directly: READY, WATCHDOG, STATUS, STOPPING, RELOADING.

A ``Type=notify`` unit learns that the service is up, alive or stopping from
datagrams the service sends to the AF_UNIX socket named by ``$NOTIFY_SOCKET``
(a path, or an abstract name written with a leading ``@``). Each datagram is
newline-separated ``KEY=VALUE`` lines. That is all ``sd_notify(3)`` does, so it is
written here in a page rather than pulled in as a C extension (python-systemd)
that the appliance would have to build for every target.

The class is shaped by where it is called from, the main loop:

* without ``$NOTIFY_SOCKET`` (a shell, the tests, ``run --demo``) every call is a
  no-op and no socket is ever created;
* a failed send (the manager restarted, the socket vanished, its queue is full)
  is counted and logged once, never raised: losing a ping must not crash the loop,
  and systemd's watchdog is what notices a loop that stopped pinging;
* the send has a short timeout, so a stuck manager cannot stall a frame;
* the loop decides *whether* the service is healthy; this class only says
  *when* a ping is due (:meth:`Notifier.watchdog_due`), every half of
  ``$WATCHDOG_USEC`` as ``sd_watchdog_enabled(3)`` advises.
"""

from __future__ import annotations

import logging
import os
import socket
import time
from collections.abc import Mapping

logger = logging.getLogger(__name__)

#: Longest STATUS= text sent; systemctl shows one line, the rest would be cut anyway.
STATUS_MAX_CHARS = 200
#: How long one send may block when the manager's queue is full.
SEND_TIMEOUT_S = 0.25


def _parse_address(raw: str) -> str | bytes | None:
    """The socket address ``$NOTIFY_SOCKET`` names, or None when it is not AF_UNIX.

    ``@name`` is Linux's abstract namespace: the address starts with a NUL byte.
    """
    if raw.startswith("@"):
        return b"\0" + raw[1:].encode()
    if raw.startswith("/"):
        return raw
    return None


def _watchdog_interval_s(environ: Mapping[str, str], pid: int) -> float | None:
    """Half of ``$WATCHDOG_USEC`` in seconds, or None when no watchdog is ours.

    ``$WATCHDOG_PID``, when set, names the process the watchdog is meant for; a
    child that inherited the environment must not think it is being watched.
    """
    raw_usec = environ.get("WATCHDOG_USEC")
    if not raw_usec:
        return None
    raw_pid = environ.get("WATCHDOG_PID")
    try:
        usec = int(raw_usec)
        if raw_pid and int(raw_pid) != pid:
            return None
    except ValueError:
        logger.warning("ignoring the watchdog: WATCHDOG_USEC=%r WATCHDOG_PID=%r are not integers",
                       raw_usec, raw_pid)
        return None
    if usec <= 0:
        return None
    return usec / 2e6


def one_line(text: str, max_chars: int = STATUS_MAX_CHARS) -> str:
    """``text`` as one bounded line: newlines become spaces, the tail is cut with '...'.

    A newline inside STATUS= would start a new ``KEY=VALUE`` assignment, so a
    message with one in it could set fields it never meant to.

    >>> one_line("camera lost\\nretrying")
    'camera lost retrying'
    >>> one_line("x" * 10, max_chars=6)
    'xxx...'
    """
    flat = " ".join(text.split())
    if len(flat) <= max_chars:
        return flat
    return flat[: max(max_chars - 3, 0)] + "..."


class Notifier:
    """Sends systemd notify messages, or nothing at all when not under systemd.

    Parameters
    ----------
    address : str, bytes or None
        The AF_UNIX datagram address (a path, or bytes starting with NUL for an
        abstract socket). None disables every message.
    watchdog_interval_s : float or None
        How often the watchdog wants a ping (half of ``WATCHDOG_USEC``); None when
        no watchdog is configured for this process.

    Notes
    -----
    Build it with :meth:`from_env`. The socket is opened on the first message and
    sent to unconnected, so a manager that re-creates its socket (``systemctl
    daemon-reexec``) is reached again by the next message.
    """

    def __init__(self, address: str | bytes | None, watchdog_interval_s: float | None = None):
        self._address = address
        self._interval_s = watchdog_interval_s if address is not None else None
        self._sock: socket.socket | None = None
        self._last_ping_s: float | None = None
        self.send_errors = 0

    @classmethod
    def from_env(cls, environ: Mapping[str, str] = os.environ, *, pid: int | None = None) -> Notifier:
        """A notifier for the manager named in ``environ`` (``NOTIFY_SOCKET``, ``WATCHDOG_*``).

        ``pid`` is the process the watchdog must name to be ours (default: this one).
        """
        raw = environ.get("NOTIFY_SOCKET", "")
        address = _parse_address(raw) if raw else None
        if raw and address is None:
            logger.warning("NOTIFY_SOCKET=%r is not an AF_UNIX path or @name; not notifying systemd", raw)
        pid = os.getpid() if pid is None else pid
        return cls(address, _watchdog_interval_s(environ, pid))

    @property
    def enabled(self) -> bool:
        """True when messages go to a service manager."""
        return self._address is not None

    @property
    def watchdog_interval_s(self) -> float | None:
        """Seconds between watchdog pings (half of ``WATCHDOG_USEC``), None without a watchdog."""
        return self._interval_s

    def ready(self, status: str | None = None) -> bool:
        """Tell systemd start-up (or a reload) is done: ``READY=1``, with an optional status."""
        fields = {"READY": "1"}
        if status is not None:
            fields["STATUS"] = one_line(status)
        return self.notify(fields)

    def reloading(self) -> bool:
        """Tell systemd a reload began: ``RELOADING=1`` with ``MONOTONIC_USEC``; send :meth:`ready` when done.

        systemd matches the reload against this timestamp on ``CLOCK_MONOTONIC``.
        """
        usec = time.clock_gettime_ns(time.CLOCK_MONOTONIC) // 1000
        return self.notify({"RELOADING": "1", "MONOTONIC_USEC": str(usec)})

    def stopping(self) -> bool:
        """Tell systemd the service is shutting down: ``STOPPING=1``."""
        return self.notify({"STOPPING": "1"})

    def status(self, line: str) -> bool:
        """Set the text ``systemctl status`` shows: ``STATUS=<one line>``."""
        return self.notify({"STATUS": one_line(line)})

    def watchdog(self, now_s: float | None = None) -> bool:
        """Ping the watchdog: ``WATCHDOG=1``. Call it only when every stage is healthy.

        ``now_s`` (``time.monotonic()`` by default) is remembered for :meth:`watchdog_due`.
        """
        self._last_ping_s = time.monotonic() if now_s is None else now_s
        return self.notify({"WATCHDOG": "1"})

    def watchdog_due(self, now_s: float) -> bool:
        """True when a watchdog is configured and a ping interval has passed since the last ping."""
        if self._interval_s is None:
            return False
        return self._last_ping_s is None or now_s - self._last_ping_s >= self._interval_s

    def notify(self, fields: Mapping[str, str]) -> bool:
        """Send one datagram of ``KEY=VALUE`` lines. Returns True when it was sent."""
        if self._address is None:
            return False
        message = "\n".join(f"{k}={v}" for k, v in fields.items()).encode()
        try:
            if self._sock is None:
                self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM | socket.SOCK_CLOEXEC)
                self._sock.settimeout(SEND_TIMEOUT_S)
            self._sock.sendto(message, self._address)
        except OSError as e:
            self._count_error(e)
            return False
        return True

    def _count_error(self, error: OSError) -> None:
        self.send_errors += 1
        if self.send_errors == 1:
            logger.warning("systemd notify failed (%s); further failures are counted, not logged", error)

    def close(self) -> None:
        """Close the socket, if one was opened."""
        if self._sock is not None:
            self._sock.close()
            self._sock = None

    def __enter__(self) -> Notifier:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

"""State shared by every link backend: checked publishing, queues, commands, counters.

The main loop's thread calls :meth:`LinkCore.publish`, :meth:`~LinkCore.set_status`
and :meth:`~LinkCore.clear`; the backend's own thread takes what they left here.
Everything crossing between the two goes through one lock, and nothing in here
does I/O, so a slow port can never stall the main loop.
"""

from __future__ import annotations

import dataclasses
import logging
import threading
import time
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from typing import NamedTuple

from .api import CommandCallback, CommandEvent, LinkCounters
from .errors import LinkClosedError
from .lograte import LogLimiter
from .messages import CommandCode, State, Targets
from .settings import LinkConfig
from .targets import StatusValues, status_values, targets_message

logger = logging.getLogger(__name__)

__all__ = ["LinkCore", "QueuedTargets"]

# The counters proper; LinkCounters' other fields describe the port's state.
_COUNT_FIELDS = tuple(
    f.name for f in dataclasses.fields(LinkCounters)
    if isinstance(f.default, int) and not isinstance(f.default, bool)
)


class QueuedTargets(NamedTuple):
    """One published TARGETS message and when it was published (monotonic s)."""

    t_published_s: float
    message: Targets


class LinkCore:
    """Base of every backend: the publisher side of :class:`~firmware_link.api.Link`.

    Parameters
    ----------
    config : LinkConfig
        The ``link:`` section.
    on_command : callable, optional
        Called in the link thread with each command; otherwise commands queue
        for :meth:`get_command` (bounded, oldest dropped).
    clock : callable
        Monotonic time source in seconds.
    """

    backend_name = "core"

    def __init__(
        self,
        config: LinkConfig,
        *,
        on_command: CommandCallback | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.config = config
        self._clock = clock
        self._on_command = on_command
        self._lock = threading.Lock()
        self._commands_cv = threading.Condition(self._lock)
        self._queue: deque[QueuedTargets] = deque()
        self._commands: deque[CommandEvent] = deque()
        self._status = StatusValues(State.STARTING, 0, 0, 0)
        self._status_changed = True
        self._clear_pending = False
        self._last_frame_seq = 0
        self._closed = False
        self._n = dict.fromkeys(_COUNT_FIELDS, 0)
        self._port_open = False
        self._last_port_error = ""
        self._log_limit = LogLimiter(logger, clock=clock)

    # -- main-loop side ---------------------------------------------------------
    def publish(
        self, frame_seq: int, t_capture_us: int, targets: Iterable[Sequence[float]]
    ) -> None:
        """Check one frame's targets and queue them for sending (newest wins).

        Parameters
        ----------
        frame_seq : int
            Camera frame sequence number (u32).
        t_capture_us : int
            Capture time in microseconds (u64).
        targets : iterable of (x_mm, y_mm, z_mm, score[, flags[, track_id[, frames_fused]]])
            At most 8 picking points in the robot base frame; omitted trailing
            fields default to flags 0, track_id 0 (untracked), frames_fused 1.

        Raises
        ------
        TargetValueError
            If a value is NaN, infinite, out of range, or there are more than 8.
        LinkClosedError
            After :meth:`close`.
        """
        message = targets_message(frame_seq, t_capture_us, targets)
        with self._lock:
            self._check_open()
            self._n["targets_published"] += 1
            self._last_frame_seq = message.frame_seq
            if self._status.state == State.FAULT:
                # Nothing made during a fault may reach the arm, even if the main
                # loop publishes before it has cleared the fault.
                self._n["targets_dropped_fault"] += 1
                return
            while len(self._queue) >= self.config.queue_depth:
                self._queue.popleft()
                self._n["targets_dropped_overflow"] += 1
            self._queue.append(QueuedTargets(self._clock(), message))
        self._wake()

    def set_status(
        self, state: State | int | str, fault_bits: int, fps: float, latency_ms: float
    ) -> None:
        """Set the status that every heartbeat carries.

        A state change is sent at once, not at the next heartbeat. Entering
        ``FAULT`` also clears the targets, as :meth:`clear` does.

        Raises
        ------
        TargetValueError
            For an unknown state, fault bits beyond a u32, or NaN/negative values.
        """
        values = status_values(state, fault_bits, fps, latency_ms)
        with self._lock:
            self._check_open()
            entering_fault = values.state == State.FAULT and self._status.state != State.FAULT
            if values.state != self._status.state or values.fault_bits != self._status.fault_bits:
                self._status_changed = True
            self._status = values
            if entering_fault:
                self._clear_locked()
        self._wake()

    def clear(self) -> None:
        """Drop unsent targets and have the controller drop the ones it holds."""
        with self._lock:
            self._check_open()
            self._clear_locked()
        self._wake()

    def _clear_locked(self) -> None:
        self._queue.clear()
        self._clear_pending = True

    def get_command(self, timeout: float | None = 0.0) -> CommandEvent | None:
        """Return the oldest queued controller command, or None.

        Parameters
        ----------
        timeout : float or None
            Seconds to wait for one; 0 polls, None waits for ever.
        """
        with self._commands_cv:
            if not self._commands and timeout != 0:
                self._commands_cv.wait_for(lambda: bool(self._commands) or self._closed, timeout)
            return self._commands.popleft() if self._commands else None

    def counters(self) -> LinkCounters:
        """Return a snapshot of the counters."""
        with self._lock:
            return LinkCounters(**self._n, port_open=self._port_open,
                                last_port_error=self._last_port_error)

    @property
    def is_up(self) -> bool:
        """True while the controller is known to be there (backends override)."""
        return False

    @property
    def port_is_open(self) -> bool:
        """True while the serial port is open (always False for ``none``)."""
        return self._port_open

    @property
    def last_port_error(self) -> str:
        """Why the port last failed to open or was lost; "" if it never did."""
        return self._last_port_error

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def start(self) -> None:  # pragma: no cover - every backend overrides
        """Start the backend."""
        raise NotImplementedError

    def close(self) -> None:
        """Mark the link closed and wake anyone waiting in :meth:`get_command`."""
        with self._commands_cv:
            self._closed = True
            self._commands_cv.notify_all()

    # -- link-thread side -------------------------------------------------------
    def _check_open(self) -> None:
        if self._closed:
            raise LinkClosedError(f"{self.backend_name} link is closed")

    def _wake(self) -> None:
        """Tell the link thread there is something to send (backends override)."""

    def _count(self, name: str, n: int = 1) -> None:
        with self._lock:
            self._n[name] += n

    def _take_fresh(self, now: float) -> list[QueuedTargets]:
        """Pop every queued TARGETS; the ones older than the max age are dropped."""
        with self._lock:
            items = list(self._queue)
            self._queue.clear()
            fresh = [q for q in items if now - q.t_published_s <= self.config.targets_max_age_s]
            self._n["targets_dropped_stale"] += len(items) - len(fresh)
        return fresh

    def _push_front(self, items: list[QueuedTargets]) -> None:
        """Put back what was taken and not sent, ahead of anything newer."""
        with self._lock:
            for q in reversed(items):
                self._queue.appendleft(q)
            while len(self._queue) > self.config.queue_depth:
                self._queue.popleft()
                self._n["targets_dropped_overflow"] += 1

    def _drop_queued(self, why: str) -> int:
        """Drop every queued TARGETS as stale (after a reconnect or link loss)."""
        with self._lock:
            n = len(self._queue)
            self._queue.clear()
            self._n["targets_dropped_stale"] += n
        if n:
            logger.info("link: dropped %d queued TARGETS (%s)", n, why)
        return n

    def _take_status(self) -> tuple[StatusValues, bool]:
        """Return the status and whether it changed since the last call."""
        with self._lock:
            changed = self._status_changed
            self._status_changed = False
            return self._status, changed

    def _take_clear(self) -> tuple[bool, int]:
        """Return (clear requested, last published frame_seq), resetting the request."""
        with self._lock:
            pending = self._clear_pending
            self._clear_pending = False
            return pending, self._last_frame_seq

    def _restore_clear(self) -> None:
        with self._lock:
            self._clear_pending = True

    # -- port state: counted, and logged once per change ------------------------
    def _port_opened(self) -> None:
        """Record that the port opened; logs the change."""
        with self._lock:
            failures = self._n["port_open_failures"]
            self._port_open = True
        logger.info("link: opened %s at %d baud (%d failed attempts so far)",
                    self.config.port, self.config.baud, failures)

    def _port_open_failed(self, exc: BaseException) -> None:
        """Count one failed open; log it when the state or the reason changes."""
        text = str(exc) or type(exc).__name__
        with self._lock:
            self._n["port_open_failures"] += 1
            changed = self._port_open or text != self._last_port_error
            self._port_open = False
            self._last_port_error = text
        if changed:
            logger.warning("link: cannot open %s (%s); retrying every %.2f..%.2f s, "
                           "logged again only when this changes", self.config.port, text,
                           self.config.reconnect_backoff_min_s,
                           self.config.reconnect_backoff_max_s)

    def _port_lost(self, exc: BaseException) -> None:
        """Record that an open port failed (the caller logs it with the ring)."""
        with self._lock:
            self._port_open = False
            self._last_port_error = str(exc) or type(exc).__name__

    # -- commands -----------------------------------------------------------------
    def _accept_command(self, command: CommandCode, seq: int | None) -> bool:
        """Hand one controller command to the callback or the queue.

        Returns False, and queues nothing, when the queue is full: the caller
        must then refuse the command (NACK busy, Modbus exception 06), never
        confirm it. A confirmed command that is later dropped is a PAUSE that
        the arm's operator believes was taken.
        """
        event = CommandEvent(CommandCode(command), self._clock(), self.backend_name, seq)
        if self._on_command is not None:
            self._count("commands_received")
            logger.info("link: command %s from the controller", event.command.name)
            try:
                self._on_command(event)
            except Exception:  # a bug in the callback must not kill the link thread
                logger.exception("link: on_command callback failed for %s", event)
            return True
        with self._commands_cv:
            if len(self._commands) >= self.config.command_queue_depth:
                self._n["commands_refused"] += 1
                refused = self._n["commands_refused"]
            else:
                refused = 0
                self._n["commands_received"] += 1
                self._commands.append(event)
                self._commands_cv.notify()
        if refused:
            self._log_limit.event(
                "command_refused", logging.WARNING,
                "link: command %s refused, %d commands wait for get_command()",
                event.command.name, self.config.command_queue_depth)
            return False
        logger.info("link: command %s from the controller", event.command.name)
        return True

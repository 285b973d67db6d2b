"""The publisher interface every link backend offers, and the backend registry.

The main loop sees only :class:`Link`: it publishes targets and status, clears
after a fault, and takes controller commands. Which backend sits behind it is
chosen by ``LinkConfig.protocol`` through :data:`BACKENDS`, a table of lazy import
paths, so pymodbus is imported only when Modbus is configured and a missing
runtime is one clear start-up error.
"""

from __future__ import annotations

import importlib
import logging
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from .errors import LinkBackendError
from .messages import CommandCode, State
from .settings import LinkConfig

logger = logging.getLogger(__name__)

__all__ = ["BACKENDS", "CommandEvent", "Link", "LinkCounters", "backend_class", "open_link"]


@dataclass(frozen=True, slots=True)
class CommandEvent:
    """A command received from the controller.

    Attributes
    ----------
    command : CommandCode
        What the controller asked for.
    t_received_s : float
        ``time.monotonic()`` when it arrived.
    source : str
        Backend name: ``framed`` or ``modbus``.
    seq : int or None
        Frame seq of the COMMAND on the framed link; None on Modbus.
    """

    command: CommandCode
    t_received_s: float
    source: str
    seq: int | None = None


@dataclass(frozen=True, slots=True)
class LinkCounters:
    """A snapshot of a link's counters; every backend fills the ones it has.

    The last three fields are the port's state rather than counts: whether the
    serial port is open now, and the text of the last error that opening or
    using it gave ("" if none yet). A missing or non-tty port is retried for
    ever, so these are what tells an operator why nothing is happening.
    """

    frames_sent: int = 0
    frames_received: int = 0
    bad_frames: int = 0
    reconnects: int = 0
    link_downs: int = 0
    heartbeats_sent: int = 0
    targets_published: int = 0
    targets_sent: int = 0
    targets_acked: int = 0
    targets_nacked: int = 0
    targets_retried: int = 0
    targets_given_up: int = 0
    targets_dropped_overflow: int = 0
    targets_dropped_stale: int = 0
    targets_dropped_fault: int = 0
    clears_sent: int = 0
    commands_received: int = 0
    commands_refused: int = 0
    hello_mismatches: int = 0
    loopback_hellos: int = 0
    wrong_direction_frames: int = 0
    foreign_requests_ignored: int = 0
    exceptions_sent: int = 0
    port_open_failures: int = 0
    port_open: bool = False
    last_port_error: str = ""

    @property
    def commands_dropped(self) -> int:
        """Former name of ``commands_refused``, kept for readers of the old name.

        Commands are no longer dropped after being confirmed; the ones that do
        not fit the queue are refused, and this counts them.
        """
        return self.commands_refused


CommandCallback = Callable[[CommandEvent], None]


@runtime_checkable
class Link(Protocol):
    """What the appliance's main loop uses, whatever the backend.

    ``publish``, ``set_status`` and ``clear`` only check their arguments and hand
    them to the link's own thread; they never block on I/O. A value that cannot
    be sent raises :class:`~firmware_link.errors.TargetValueError` at once.
    """

    def start(self) -> None:
        """Start the link thread; the port is opened (and reopened) there."""

    def close(self) -> None:
        """Stop the thread and close the port; idempotent."""

    def publish(
        self, frame_seq: int, t_capture_us: int, targets: Iterable[Sequence[float]]
    ) -> None:
        """Queue one frame's targets, robot base frame.

        Each is (x_mm, y_mm, z_mm, score[, flags[, track_id[, frames_fused]]]);
        omitted trailing fields default to 0, 0 (untracked) and 1.
        """

    def set_status(
        self, state: State | int | str, fault_bits: int, fps: float, latency_ms: float
    ) -> None:
        """Set the status sent with every heartbeat; ``FAULT`` also clears targets."""

    def clear(self) -> None:
        """Drop every unsent target and tell the controller to drop what it holds."""

    def get_command(self, timeout: float | None = 0.0) -> CommandEvent | None:
        """Return the oldest queued command, waiting up to ``timeout`` seconds."""

    def counters(self) -> LinkCounters:
        """Return a snapshot of the counters."""

    @property
    def is_up(self) -> bool:
        """True while the controller is known to be there."""


#: Backend class of each ``LinkConfig.protocol``, as lazy "module:Class" paths.
BACKENDS: dict[str, str] = {
    "framed": "firmware_link.framed_link:FramedLink",
    "modbus": "firmware_link.modbus_link:ModbusLink",
    "none": "firmware_link.null_link:NullLink",
}


def backend_class(protocol: str) -> type:
    """Import and return the backend class for ``protocol``.

    Raises
    ------
    LinkBackendError
        If ``protocol`` is unknown or the backend's runtime (pymodbus) is missing.
    """
    try:
        path = BACKENDS[protocol]
    except KeyError:
        raise LinkBackendError(
            f"unknown link protocol {protocol!r}; expected one of {sorted(BACKENDS)}"
        ) from None
    module_name, _, class_name = path.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        if exc.name and exc.name.startswith("firmware_link"):
            raise
        raise LinkBackendError(
            f"link protocol {protocol!r} needs the Python package {exc.name!r}, which is "
            "not installed (pip install 'tomato-edge[appliance]')"
        ) from exc
    return getattr(module, class_name)


def open_link(config: LinkConfig, *, on_command: CommandCallback | None = None) -> Link:
    """Build (not start) the link that ``config.protocol`` names.

    Parameters
    ----------
    config : LinkConfig
        The ``link:`` section.
    on_command : callable, optional
        Called in the link thread with each :class:`CommandEvent`; when omitted,
        commands queue up for :meth:`Link.get_command`. Keep it short.

    Returns
    -------
    Link
        Call ``start()`` on it, and ``close()`` (or use it as a context manager).
    """
    cls = backend_class(config.protocol)
    logger.info("link: %s backend on %s", config.protocol, config.port)
    return cls(config, on_command=on_command)

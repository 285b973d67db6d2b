"""The Modbus RTU link for a PLC: the appliance is the server (slave).

The map is :data:`firmware_link.modbus_map.REGISTER_MAP`. The main loop's values go
into a :class:`~firmware_link.modbus_map.RegisterImage` under a lock; every read
copies the image under that lock, so a PLC always reads one consistent
snapshot, never half of an update.

One thread owns the port, as in the framed link: it opens it (and reopens it with
backoff), cuts what it reads into RTU frames (:mod:`firmware_link.modbus_rtu`),
answers the frames addressed to our unit (:mod:`firmware_link.modbus_serve`), and
counts the heartbeat register. pymodbus 3.16.1's serial server was replaced
because it handles one frame per read (the rest of a USB adapter's batch is
lost), answers function codes outside the map by itself, and replies to a bad
read quantity with a malformed exception.

Safety rules it keeps:

* nothing published before a loss is served after it: when polling stops for
  ``link_down_timeout_s``, or the port is lost, the target block is cleared;
* a target block older than ``targets_max_age_s`` reads as empty;
* a command the queue cannot take is refused with exception 06, not confirmed.
"""

from __future__ import annotations

import logging
import select
import threading
import time
from collections.abc import Callable

import serial
from pymodbus.constants import ExcCodes

from .api import CommandCallback
from .core import LinkCore
from .messages import CommandCode
from .modbus_map import AGE_NONE, RegisterImage
from .modbus_rtu import RtuSplitter, frame_gap_s
from .modbus_serve import MapServer, Outcome
from .ring import FrameRing
from .serial_port import OPEN_ERRORS, PORT_ERRORS, open_serial
from .settings import LinkConfig

logger = logging.getLogger(__name__)

__all__ = ["ModbusLink"]

# Longest the thread sleeps in select(): how soon close() is noticed.
_POLL_S = 0.05


class ModbusLink(LinkCore):
    """Modbus RTU server with the documented register map.

    Parameters
    ----------
    config : LinkConfig
        The ``link:`` section; ``protocol`` should be ``modbus``. ``unit_id``,
        ``baud``, ``parity`` and ``stopbits`` are used.
    on_command : callable, optional
        Called in the link thread with each command the PLC writes.
    serial_factory : callable, optional
        Opens the port from the config (default
        :func:`~firmware_link.serial_port.open_serial`).
    clock : callable
        Monotonic time source, seconds.
    """

    backend_name = "modbus"

    def __init__(
        self,
        config: LinkConfig,
        *,
        on_command: CommandCallback | None = None,
        serial_factory: Callable[[LinkConfig], serial.Serial] = open_serial,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(config, on_command=on_command, clock=clock)
        self._serial_factory = serial_factory
        self._image = RegisterImage()
        self._published_at_s: float | None = None
        self._ring = FrameRing(config.ring_size, clock=clock)
        self._splitter = RtuSplitter(frame_gap_s(config.baud), on_drop=self._on_drop)
        self._server = MapServer(config.unit_id, self._read_words, self._write_command)
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._serving = threading.Event()
        self._ser: serial.Serial | None = None
        self._last_request_s: float | None = None
        self._up = False
        self._next_heartbeat_s = 0.0
        self._publish_status_locked()

    # -- public -------------------------------------------------------------------
    @property
    def is_up(self) -> bool:
        """True while the PLC has polled us within ``link_down_timeout_s``."""
        return self._up

    @property
    def ring(self) -> FrameRing:
        """The ring of recent RTU frames."""
        return self._ring

    def wait_serving(self, timeout: float | None = None) -> bool:
        """Block until the server has the port open; False on timeout."""
        return self._serving.wait(timeout)

    def registers(self) -> list[int]:
        """A copy of the register image (what the next read returns)."""
        return self._read_words()

    def start(self) -> None:
        """Start the server thread (idempotent); the port is opened there."""
        self._check_open()
        if self._thread is not None:
            return
        self._thread = threading.Thread(target=self._run, name="firmware-link-modbus",
                                        daemon=True)
        self._thread.start()

    def close(self, timeout: float = 3.0) -> None:
        """Stop the server thread and close the port (idempotent)."""
        if self._closed:
            return
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)
            if self._thread.is_alive():
                logger.error("link: modbus thread did not stop within %.1f s", timeout)
        self._close_port()
        super().close()

    # -- main-loop side: publish straight into the image ----------------------------
    def _wake(self) -> None:
        # Called after publish/set_status/clear: no thread needs waking, the
        # image is updated here, in the caller's thread, under the lock.
        with self._lock:
            if self._clear_pending:
                self._clear_pending = False
                self._image.clear_targets()
                self._published_at_s = None
                self._n["clears_sent"] += 1
            if self._queue:
                item = self._queue[-1]
                self._n["targets_dropped_overflow"] += len(self._queue) - 1
                self._queue.clear()
                self._image.set_targets(item.message)
                self._published_at_s = item.t_published_s
                self._n["targets_sent"] += 1
            self._publish_status_locked()

    def _publish_status_locked(self) -> None:
        st = self._status
        self._image.set("state", int(st.state))
        self._image.set("fault_bits", st.fault_bits)
        self._image.set("fps_centi", st.fps_centi)
        self._image.set("latency_tenth_ms", min(round(st.latency_us / 100), 0xFFFF))
        self._status_changed = False

    def _refresh_age_locked(self, now: float) -> None:
        if self._published_at_s is None:
            self._image.set("target_age_ms", AGE_NONE)
            return
        age_s = now - self._published_at_s
        if age_s > self.config.targets_max_age_s:
            # A stale point is worse than none: the PLC reads count 0.
            self._drop_targets_locked()
            return
        self._image.set("target_age_ms", min(int(age_s * 1000), AGE_NONE - 1))

    def _drop_targets_locked(self, published_before_s: float | None = None) -> bool:
        """Clear the block if it was published before the given time (or at all)."""
        at = self._published_at_s
        if at is None or (published_before_s is not None and at > published_before_s):
            return False
        self._image.clear_targets()
        self._published_at_s = None
        self._n["targets_dropped_stale"] += 1
        return True

    def _drop_targets_after_loss(self, why: str, published_before_s: float | None = None) -> None:
        with self._lock:
            dropped = self._drop_targets_locked(published_before_s)
        if dropped:
            logger.info("link: target block cleared (%s)", why)

    # -- the map server's callbacks (link thread) ---------------------------------
    def _read_words(self) -> list[int]:
        with self._lock:
            self._refresh_age_locked(self._clock())
            return list(self._image.words)

    def _write_command(self, value: int) -> ExcCodes | None:
        try:
            command = CommandCode(value)
        except ValueError:
            return ExcCodes.ILLEGAL_VALUE
        if not self._accept_command(command, None):
            return ExcCodes.DEVICE_BUSY
        with self._lock:
            self._image.set("command_count", (self._image.get("command_count") + 1) & 0xFFFF)
            self._image.set("last_command", value)
        return None

    # -- thread -------------------------------------------------------------------
    def _run(self) -> None:
        cfg = self.config
        backoff = cfg.reconnect_backoff_min_s
        opened_before = False
        try:
            while not self._stop.is_set():
                if self._ser is None:
                    if not self._open_port(opened_before):
                        self._stop.wait(backoff)
                        backoff = min(backoff * 2, cfg.reconnect_backoff_max_s)
                        continue
                    opened_before = True
                    backoff = cfg.reconnect_backoff_min_s
                try:
                    self._service_once()
                except PORT_ERRORS as exc:
                    self._on_port_lost(exc)
                    self._stop.wait(backoff)
        except Exception:  # never die silently: the main loop sees is_up False
            logger.exception("link: modbus thread failed")
        finally:
            self._set_down()
            self._serving.clear()

    def _open_port(self, opened_before: bool) -> bool:
        cfg = self.config
        try:
            self._ser = self._serial_factory(cfg)
        except OPEN_ERRORS as exc:
            self._port_open_failed(exc)
            return False
        if opened_before:
            self._count("reconnects")
        self._port_opened()
        self._splitter.reset()
        logger.info("link: Modbus RTU unit %d on %s, %d %s%d", cfg.unit_id, cfg.port,
                    cfg.baud, cfg.parity, cfg.stopbits)
        self._serving.set()
        return True

    def _close_port(self) -> None:
        ser, self._ser = self._ser, None
        self._serving.clear()
        if ser is not None:
            try:
                ser.close()
            except PORT_ERRORS as exc:
                logger.debug("link: closing %s: %s", self.config.port, exc)

    def _on_port_lost(self, exc: BaseException) -> None:
        self._port_lost(exc)
        logger.error("link: lost Modbus port %s (%s); last %d frames:\n%s", self.config.port,
                     exc, len(self._ring), self._ring.dump())
        self._close_port()
        self._set_down()
        self._drop_targets_after_loss("port lost")

    def _service_once(self) -> None:
        ser = self._ser
        if ser is None:
            return
        now = self._clock()
        deadline = self._next_heartbeat_s
        if self._splitter.holding:
            deadline = min(deadline, self._splitter.deadline_s())
        timeout = min(max(0.0, deadline - now), _POLL_S)
        readable, _, _ = select.select([ser.fileno()], [], [], timeout)
        if readable:
            # pyserial raises SerialException when a readable port returns nothing
            # (the other end hung up): that is a lost port.
            data = ser.read(max(1, ser.in_waiting))
            for frame in self._splitter.feed(data, self._clock()):
                self._on_frame(frame)
        now = self._clock()
        self._splitter.expire(now)
        if now >= self._next_heartbeat_s:
            self._heartbeat(now)

    def _on_frame(self, frame: bytes) -> None:
        if not self._server.is_ours(frame):
            self._ring.record("rx", frame, "other unit")
            self._count("foreign_requests_ignored")
            return
        self._ring.record("rx", frame)
        self._count("frames_received")
        self._on_request(self._clock())
        outcome = self._server.handle(frame)
        self._answer(outcome)

    def _answer(self, outcome: Outcome) -> None:
        if outcome.kind == "malformed":
            self._count("bad_frames")
            self._ring.record("rx-bad", b"", outcome.note)
            self._log_limit.event("malformed", logging.WARNING,
                                  "link: Modbus request not answered: %s", outcome.note)
            return
        if outcome.kind == "exception":
            self._count("exceptions_sent")
            self._log_limit.event("exception", logging.INFO, "link: Modbus %s", outcome.note)
        if outcome.reply is not None and self._ser is not None:
            self._ring.record("tx", outcome.reply, outcome.note)
            self._ser.write(outcome.reply)
            self._count("frames_sent")

    def _on_drop(self, data: bytes, reason: str) -> None:
        self._ring.record("rx-bad", data, reason)
        self._count("bad_frames")
        self._log_limit.event("rtu_" + reason, logging.WARNING,
                              "link: dropped %d bytes that made no RTU frame (%s)",
                              len(data), reason)

    def _on_request(self, now: float) -> None:
        last = self._last_request_s
        timeout = self.config.link_down_timeout_s
        if self._up and last is not None and now - last > timeout:
            # The silence outlasted the timeout before a heartbeat noticed it.
            self._link_lost(now, last)
        self._last_request_s = now
        if not self._up:
            self._up = True
            logger.info("link: PLC polling unit %d", self.config.unit_id)

    def _link_lost(self, now: float, last: float) -> None:
        cfg = self.config
        logger.error("link: no Modbus request for unit %d for %.2f s, link down; last %d "
                     "frames:\n%s", cfg.unit_id, now - last, len(self._ring), self._ring.dump())
        self._set_down()
        # Everything published before the loss was detected is stale for the PLC.
        self._drop_targets_after_loss("link down", last + cfg.link_down_timeout_s)

    def _set_down(self) -> None:
        if self._up:
            self._up = False
            self._count("link_downs")

    def _heartbeat(self, now: float) -> None:
        cfg = self.config
        self._next_heartbeat_s = now + cfg.heartbeat_period_s
        with self._lock:
            self._image.set("heartbeat", (self._image.get("heartbeat") + 1) & 0xFFFF)
            self._refresh_age_locked(now)
            self._n["heartbeats_sent"] += 1
        last = self._last_request_s
        if self._up and last is not None and now - last > cfg.link_down_timeout_s:
            self._link_lost(now, last)

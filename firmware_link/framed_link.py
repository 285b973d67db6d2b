"""The framed serial link to a microcontroller, over pyserial.

One thread owns the port. It opens it (and reopens it with exponential backoff
when it vanishes), exchanges HELLO, sends STATUS as its heartbeat, watches for
the controller's frames, and sends TARGETS either fire-and-forget or acked with
retry. A ring of the last frames is dumped into every link error it logs.

Link life cycle, as the thread sees it::

    port closed --open ok--> port open, peer down --HELLO ok--> peer up
         ^                        |  ^                              |
         +----- port error -------+  +-- no frame for link_down -----+
                                      +-- controller HELLO after restart

Safety rules it keeps:

* TARGETS go out only while the peer is up (its HELLO matched our schema);
* on every up transition and every reopen, queued TARGETS are dropped, so
  nothing published before a loss is sent after it;
* a TARGETS older than ``targets_max_age_s`` is never sent or resent;
* a retry resends the same bytes and seq, so the controller can spot duplicates.
"""

from __future__ import annotations

import logging
import os
import select
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import serial

from .api import CommandCallback
from .codec import SPEC, BadFrame, Decoder, Frame, encode, type_id_of
from .core import LinkCore, QueuedTargets
from .lograte import LogLimiter
from .messages import (
    Ack,
    Command,
    Heartbeat,
    Hello,
    Message,
    Nack,
    NackReason,
    Role,
    Status,
    Targets,
)
from .ring import FrameRing
from .serial_port import OPEN_ERRORS, PORT_ERRORS, open_serial
from .settings import LinkConfig

logger = logging.getLogger(__name__)

__all__ = ["FramedLink", "open_serial"]

_TARGETS_ID = type_id_of(Targets)
_HELLO_ID = type_id_of(Hello)
_NACK_FOR_REASON = {
    "type": NackReason.UNKNOWN_TYPE,
    "length": NackReason.BAD_LENGTH,
    "value": NackReason.BAD_VALUE,
}


@dataclass
class _InFlight:
    """The TARGETS frame waiting for its ACK."""

    seq: int
    wire: bytes
    t_published_s: float
    deadline_s: float
    resends: int = 0


class FramedLink(LinkCore):
    """Framed serial link (see the module docstring).

    Parameters
    ----------
    config : LinkConfig
        The ``link:`` section; ``protocol`` should be ``framed``.
    on_command : callable, optional
        Called in the link thread with each controller command.
    serial_factory : callable, optional
        Opens the port from the config (default :func:`open_serial`).
    clock : callable
        Monotonic time source, seconds.
    """

    backend_name = "framed"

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
        self._ring = FrameRing(config.ring_size, clock=clock)
        self._decoder = Decoder()
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._up_event = threading.Event()
        self._wake_r, self._wake_w = os.pipe()
        os.set_blocking(self._wake_r, False)
        os.set_blocking(self._wake_w, False)
        self._ser: serial.Serial | None = None
        # Everything below belongs to the link thread alone.
        self._tx_seq = 0
        self._peer_up = False
        self._peer_hello: Hello | None = None
        self._mismatch_hash: int | None = None
        self._last_rx_s = 0.0
        self._last_hello_tx_s = float("-inf")
        self._next_heartbeat_s = 0.0
        self._heartbeat = 0
        self._inflight: _InFlight | None = None
        # Every bad, misdirected or mismatched frame is counted and kept in the
        # ring; the log gets each kind at most once per interval.
        self._limit = LogLimiter(logger, clock=clock)

    # -- public -------------------------------------------------------------------
    @property
    def is_up(self) -> bool:
        """True while the controller's HELLO matched and its frames keep coming."""
        return self._up_event.is_set()

    @property
    def peer_hello(self) -> Hello | None:
        """The controller's last matching HELLO, or None."""
        return self._peer_hello

    @property
    def ring(self) -> FrameRing:
        """The ring of recent frames (read-only use)."""
        return self._ring

    def wait_up(self, timeout: float | None = None) -> bool:
        """Block until the peer is up; return False on timeout."""
        return self._up_event.wait(timeout)

    def start(self) -> None:
        """Start the link thread (idempotent); the port is opened there."""
        self._check_open()
        if self._thread is not None:
            return
        self._thread = threading.Thread(target=self._run, name="firmware-link-framed", daemon=True)
        self._thread.start()

    def close(self, timeout: float = 2.0) -> None:
        """Stop the thread, close the port and the wake pipe (idempotent)."""
        if self._closed:
            return
        self._stop.set()
        self._wake()
        if self._thread is not None:
            self._thread.join(timeout)
            if self._thread.is_alive():
                logger.error("link: thread did not stop within %.1f s", timeout)
        self._close_port()
        super().close()
        # Forget the numbers before closing: a closed fd number is soon reused, and
        # a late _wake() must not write into someone else's file.
        fds, self._wake_r, self._wake_w = (self._wake_r, self._wake_w), -1, -1
        for fd in fds:
            try:
                os.close(fd)
            except OSError:
                pass

    # -- thread -------------------------------------------------------------------
    def _wake(self) -> None:
        if self._wake_w < 0:
            return
        try:
            os.write(self._wake_w, b"\x01")
        except (BlockingIOError, OSError):
            pass  # pipe full (already awake) or closed (shutting down)

    def _run(self) -> None:
        cfg = self.config
        backoff = cfg.reconnect_backoff_min_s
        opened_before = False
        while not self._stop.is_set():
            if self._ser is None:
                try:
                    self._ser = self._serial_factory(cfg)
                except OPEN_ERRORS as exc:
                    # Retried for ever, counted, and logged once per change of reason.
                    self._port_open_failed(exc)
                    self._stop.wait(backoff)
                    backoff = min(backoff * 2, cfg.reconnect_backoff_max_s)
                    continue
                if opened_before:
                    self._count("reconnects")
                self._port_opened()
                opened_before = True
                backoff = cfg.reconnect_backoff_min_s
                try:
                    self._on_port_open()
                except PORT_ERRORS as exc:
                    self._port_failed(exc)
                    continue
            try:
                self._service_once()
            except PORT_ERRORS as exc:
                self._port_failed(exc)
            except Exception:  # a bug here must cost one reconnect, not the link
                self._log_link_error("link: internal error, reopening the port", exc_info=True)
                self._close_port()
                self._stop.wait(backoff)
        self._set_down()

    def _port_failed(self, exc: BaseException) -> None:
        self._port_lost(exc)
        self._log_link_error(f"link: port {self.config.port} failed: {exc}")
        self._close_port()
        self._set_down()
        self._drop_queued("port lost")

    def _close_port(self) -> None:
        ser, self._ser = self._ser, None
        if ser is not None:
            try:
                ser.close()
            except PORT_ERRORS as exc:
                logger.debug("link: closing %s: %s", self.config.port, exc)

    def _ring_text(self) -> str:
        return f"last {len(self._ring)} frames:\n{self._ring.dump()}"

    def _log_link_error(self, text: str, *, exc_info: bool = False) -> None:
        logger.error("%s; last %d frames:\n%s", text, len(self._ring), self._ring.dump(),
                     exc_info=exc_info)

    def _set_down(self) -> None:
        self._peer_up = False
        self._up_event.clear()
        self._inflight = None

    def _on_port_open(self) -> None:
        now = self._clock()
        self._decoder.reset()
        self._set_down()
        # Nothing published before this reopen may go out after it.
        self._drop_queued("port reopened")
        self._last_rx_s = now
        self._send_hello(now)
        self._send_status(now)

    def _service_once(self) -> None:
        ser = self._ser
        if ser is None:
            return
        now = self._clock()
        timeout = max(0.0, min(self._next_deadline(now) - now, self.config.heartbeat_period_s))
        readable, _, _ = select.select([ser.fileno(), self._wake_r], [], [], timeout)
        if self._wake_r in readable:
            try:
                os.read(self._wake_r, 4096)
            except BlockingIOError:
                pass
        if ser.fileno() in readable:
            data = ser.read(max(1, ser.in_waiting))
            self._on_bytes(data)
        now = self._clock()
        self._check_peer_timeout(now)
        self._send_due(now)

    def _next_deadline(self, now: float) -> float:
        deadline = self._next_heartbeat_s
        if self._peer_up:
            deadline = min(deadline, self._last_rx_s + self.config.link_down_timeout_s)
            if self._inflight is not None:
                deadline = min(deadline, self._inflight.deadline_s)
            with self._lock:
                waiting = bool(self._queue) or self._clear_pending
            if waiting and (self._inflight is None or self.config.targets_policy != "acked"):
                return now
        return deadline

    # -- receive ------------------------------------------------------------------
    def _on_bytes(self, data: bytes) -> None:
        for event in self._decoder.feed(data):
            if isinstance(event, Frame):
                self._ring.record("rx", event.block,
                                  f"{type(event.message).__name__.upper()} seq={event.seq}")
                self._count("frames_received")
                self._last_rx_s = self._clock()
                self._dispatch(event)
            else:
                self._on_bad(event)

    def _on_bad(self, bad: BadFrame) -> None:
        self._ring.record("rx-bad", bad.block, bad.reason)
        self._count("bad_frames")
        self._limit.event("bad", logging.WARNING, "link: bad frame from the controller: %s (%s)",
                          bad.reason, bad.block[:48].hex(" "))
        reason = _NACK_FOR_REASON.get(bad.reason)
        if reason is not None and bad.msg_type is not None and bad.seq is not None:
            self._send(Nack(bad.msg_type, bad.seq, reason))

    def _dispatch(self, frame: Frame) -> None:
        msg = frame.message
        if isinstance(msg, Hello):
            self._on_hello(frame.seq, msg)
        elif isinstance(msg, Heartbeat):
            pass  # liveness only: _last_rx_s was refreshed
        elif isinstance(msg, Command):
            if self._mismatch_hash is not None:
                self._send(Nack(frame.msg_type, frame.seq, NackReason.SCHEMA_MISMATCH))
                return
            # Queue first, confirm after: a command that will not be executed
            # is refused (BUSY, the controller may resend), never ACKed.
            if self._accept_command(msg.command, frame.seq):
                self._send(Ack(frame.msg_type, frame.seq))
            else:
                self._send(Nack(frame.msg_type, frame.seq, NackReason.BUSY))
        elif isinstance(msg, Ack):
            self._on_ack(msg)
        elif isinstance(msg, Nack):
            self._on_nack(msg)
        else:
            # STATUS or TARGETS coming back: wrong direction (a loopback, or a
            # second appliance on the line).
            self._count("wrong_direction_frames")
            self._limit.event("wrong_direction", logging.WARNING,
                              "link: %s from the controller, which only the appliance sends; "
                              "is the line looped back or shared?", type(msg).__name__.upper())
            self._send(Nack(frame.msg_type, frame.seq, NackReason.UNSUPPORTED))

    def _on_hello(self, seq: int, hello: Hello) -> None:
        now = self._clock()
        if hello.role != Role.CONTROLLER:
            self._count("loopback_hellos")
            self._limit.event("loopback_hello", logging.WARNING,
                              "link: HELLO with role %s; is the line looped back?", hello.role)
            return
        if hello.protocol_version != SPEC.protocol_version or hello.schema_hash != SPEC.schema_hash:
            self._count("hello_mismatches")
            if self._mismatch_hash != hello.schema_hash:
                # A new hash is news, but a controller flapping between two must
                # not write a ring dump per HELLO.
                self._limit.event(
                    "schema_mismatch", logging.ERROR,
                    "link: controller %d speaks protocol %d schema %#010x, we speak %d "
                    "schema %#010x; no targets will be sent until its firmware matches",
                    hello.device_id, hello.protocol_version, hello.schema_hash,
                    SPEC.protocol_version, SPEC.schema_hash, detail=self._ring_text)
            self._mismatch_hash = hello.schema_hash
            self._set_down()
            self._drop_queued("schema mismatch")
            self._send(Nack(_HELLO_ID, seq, NackReason.SCHEMA_MISMATCH))
            return
        self._mismatch_hash = None
        self._peer_hello = hello
        if not self._peer_up:
            self._peer_up = True
            self._drop_queued("link came up")
            # Limited too: a controller flapping between a good and a bad HELLO
            # would otherwise log every up.
            self._limit.event("peer_up", logging.INFO, "link: controller %d up (schema %#010x)",
                              hello.device_id, hello.schema_hash)
            self._up_event.set()
        elif now - self._last_hello_tx_s > self.config.link_down_timeout_s:
            # An unsolicited HELLO while up: the controller restarted and holds
            # nothing of ours; what was in flight belongs to its previous life.
            logger.warning("link: controller %d restarted", hello.device_id)
            self._inflight = None
            self._drop_queued("controller restarted")
            self._send_hello(now)

    def _on_ack(self, ack: Ack) -> None:
        inflight = self._inflight
        if inflight is not None and ack.acked_type == _TARGETS_ID and ack.acked_seq == inflight.seq:
            self._count("targets_acked")
            self._inflight = None

    def _on_nack(self, nack: Nack) -> None:
        inflight = self._inflight
        if inflight is not None and nack.nacked_type == _TARGETS_ID and nack.nacked_seq == inflight.seq:
            self._count("targets_nacked")
            self._limit.event("targets_nacked", logging.WARNING,
                              "link: controller refused TARGETS seq %d: %s", nack.nacked_seq,
                              NackReason(nack.reason).name)
            if nack.reason != NackReason.BUSY:
                self._inflight = None  # a refusal is final; BUSY retries on timeout
        else:
            logger.info("link: controller refused msg_type %d seq %d: %s", nack.nacked_type,
                        nack.nacked_seq, NackReason(nack.reason).name)

    def _check_peer_timeout(self, now: float) -> None:
        if self._peer_up and now - self._last_rx_s > self.config.link_down_timeout_s:
            self._count("link_downs")
            self._log_link_error(
                f"link: no valid frame from the controller for {now - self._last_rx_s:.2f} s, "
                "link down"
            )
            self._set_down()
            self._drop_queued("link down")

    # -- send ---------------------------------------------------------------------
    def _send(self, msg: Message) -> tuple[int, bytes]:
        seq = self._tx_seq
        self._tx_seq = (seq + 1) & 0xFFFF
        wire = encode(msg, seq)
        self._write(wire, f"{type(msg).__name__.upper()} seq={seq}")
        return seq, wire

    def _write(self, wire: bytes, note: str) -> None:
        ser = self._ser
        if ser is None:
            return
        self._ring.record("tx", wire, note)
        ser.write(wire)
        self._count("frames_sent")

    def _send_hello(self, now: float) -> None:
        self._send(Hello(SPEC.protocol_version, Role.APPLIANCE, self.config.device_id,
                         SPEC.schema_hash))
        self._last_hello_tx_s = now

    def _send_status(self, now: float) -> None:
        status, _ = self._take_status()
        self._heartbeat = (self._heartbeat + 1) & 0xFFFF
        self._send(Status(status.state, status.fault_bits, status.fps_centi, status.latency_us,
                          self._heartbeat))
        self._count("heartbeats_sent")
        self._next_heartbeat_s = now + self.config.heartbeat_period_s

    def _send_due(self, now: float) -> None:
        cfg = self.config
        with self._lock:
            status_changed = self._status_changed
        if now >= self._next_heartbeat_s or status_changed:
            self._send_status(now)
            if not self._peer_up and now - self._last_hello_tx_s >= cfg.heartbeat_period_s:
                self._send_hello(now)
        if not self._peer_up:
            return
        clear, last_seq = self._take_clear()
        if clear:
            # count 0: the controller drops every target it holds. Under the acked
            # policy the clear is itself acked and retried: a lost clear would leave
            # the arm holding targets from before a fault.
            seq, wire = self._send(Targets(last_seq, 0, ()))
            self._count("clears_sent")
            self._inflight = None
            if cfg.targets_policy == "acked":
                self._inflight = _InFlight(seq, wire, now, now + cfg.retry_timeout_s)
                return
        if cfg.targets_policy == "acked":
            self._service_acked(now)
        else:
            for item in self._take_fresh(now):
                self._send(item.message)
                self._count("targets_sent")

    def _service_acked(self, now: float) -> None:
        cfg = self.config
        inflight = self._inflight
        if inflight is not None:
            if now < inflight.deadline_s:
                return
            if now - inflight.t_published_s > cfg.targets_max_age_s:
                self._count("targets_dropped_stale")
                self._inflight = None
            elif inflight.resends < cfg.retry_count:
                inflight.resends += 1
                inflight.deadline_s = now + cfg.retry_timeout_s
                self._write(inflight.wire, f"TARGETS seq={inflight.seq} resend")
                self._count("targets_retried")
                return
            else:
                self._count("targets_given_up")
                self._log_link_error(
                    f"link: TARGETS seq {inflight.seq} not acked after {inflight.resends + 1} "
                    "tries, given up"
                )
                self._inflight = None
        fresh = self._take_fresh(now)
        if not fresh:
            return
        first: QueuedTargets = fresh[0]
        self._push_front(fresh[1:])
        seq, wire = self._send(first.message)
        self._count("targets_sent")
        self._inflight = _InFlight(seq, wire, first.t_published_s, now + cfg.retry_timeout_s)

"""The Modbus RTU link for a PLC: the appliance is the server (slave), via pymodbus.

The map is :data:`firmware_link.modbus_map.REGISTER_MAP`. The main loop's values go
into a :class:`~firmware_link.modbus_map.RegisterImage` under a lock; every read
copies the whole image into pymodbus's registers inside the request, so a PLC
always reads one consistent snapshot, never half of an update.

pymodbus 3.16.1 behaviour this module works around (pinned in pyproject):

* A request for a device id that is not configured gets an exception reply
  (``SimCore`` falls back to device 0, raises ``KeyError``, and the handler
  answers DEVICE_FAILURE), even with ``ignore_missing_devices=True``. On a shared
  RS-485 bus that is a bus fault. We drop such requests in ``trace_pdu`` before
  they are handled, and as a second guard drop in ``trace_packet`` any outgoing
  frame whose address byte is not our unit id (the decode-error path builds its
  exception reply before any handler runs). Broadcasts (id 0) are ignored too.
* ``SimData(readonly=True)`` also refuses the application's own writes. We mark
  nothing read-only; the device ``action`` refuses PLC writes to anything but the
  command register, and the application writes the image, not the registers.
* ``ModbusSequentialDataBlock(address, ...)`` stores ``address - 1``, so address
  0 is rejected. We build ``SimData``/``SimDevice`` directly, from address 0.
* The serial server does not reopen its port after losing it. ``trace_connect``
  tells us, and we rebuild the server with backoff.
* ``FramerRTU`` ignores the silence between frames, so undecodable foreign bytes
  cost our next request; :mod:`firmware_link.modbus_rtu` applies the RTU gap.
* ``termios.error`` while opening (a tty refusing the line settings) is not an
  ``OSError`` and escapes pymodbus; we catch it and retry with backoff.
"""

from __future__ import annotations

import asyncio
import logging
import termios
import threading
import time
from collections.abc import Callable

import serial
from pymodbus.constants import ExcCodes
from pymodbus.framer import FramerType
from pymodbus.pdu import ModbusPDU
from pymodbus.server import ModbusSerialServer
from pymodbus.simulator import DataType, SimData, SimDevice

from .api import CommandCallback
from .core import LinkCore
from .messages import CommandCode
from .modbus_map import AGE_NONE, COMMAND_ADDRESS, MAP_SIZE, RegisterImage
from .modbus_rtu import GapRtuFramer, frame_gap_s
from .ring import FrameRing
from .settings import LinkConfig

logger = logging.getLogger(__name__)

__all__ = ["ModbusLink"]

_READ_CODES = frozenset({3, 4})
_WRITE_CODES = frozenset({6, 16})


class ModbusLink(LinkCore):
    """Modbus RTU server with the documented register map.

    Parameters
    ----------
    config : LinkConfig
        The ``link:`` section; ``protocol`` should be ``modbus``. ``unit_id``,
        ``baud``, ``parity`` and ``stopbits`` are used.
    on_command : callable, optional
        Called in the link thread with each command the PLC writes.
    clock : callable
        Monotonic time source, seconds.
    """

    backend_name = "modbus"

    def __init__(
        self,
        config: LinkConfig,
        *,
        on_command: CommandCallback | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(config, on_command=on_command, clock=clock)
        self._image = RegisterImage()
        self._published_at_s: float | None = None
        self._ring = FrameRing(config.ring_size, clock=clock)
        self._thread: threading.Thread | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop_ev: asyncio.Event | None = None
        self._lost_ev: asyncio.Event | None = None
        self._serving = threading.Event()
        self._last_request_s: float | None = None
        self._up = False
        self._device = SimDevice(
            id=config.unit_id,
            simdata=[SimData(0, count=1, values=[0] * MAP_SIZE, datatype=DataType.REGISTERS)],
            action=self._action,
        )
        self._publish_status_locked()

    # -- public -------------------------------------------------------------------
    @property
    def is_up(self) -> bool:
        """True while the PLC has polled us within ``link_down_timeout_s``."""
        return self._up

    @property
    def ring(self) -> FrameRing:
        """The ring of recent RTU packets."""
        return self._ring

    def wait_serving(self, timeout: float | None = None) -> bool:
        """Block until the server has the port open; False on timeout."""
        return self._serving.wait(timeout)

    def registers(self) -> list[int]:
        """A copy of the register image (what the next read returns)."""
        with self._lock:
            self._refresh_age_locked(self._clock())
            return list(self._image.words)

    def server_kwargs(self) -> dict[str, object]:
        """Keyword arguments for ``ModbusSerialServer``, from the config."""
        cfg = self.config
        return {
            "framer": FramerType.RTU,
            "port": cfg.port,
            "baudrate": cfg.baud,
            "bytesize": 8,
            "parity": cfg.parity,
            "stopbits": cfg.stopbits,
            "trace_packet": self._trace_packet,
            "trace_pdu": self._trace_pdu,  # returning None drops a request
            "trace_connect": self._trace_connect,
        }

    def start(self) -> None:
        """Start the server thread (idempotent); the port is opened there."""
        self._check_open()
        if self._thread is not None:
            return
        self._thread = threading.Thread(target=self._thread_main, name="firmware-link-modbus",
                                        daemon=True)
        self._thread.start()

    def close(self, timeout: float = 3.0) -> None:
        """Stop the server and its thread (idempotent)."""
        if self._closed:
            return
        loop, stop = self._loop, self._stop_ev
        if loop is not None and stop is not None:
            try:
                loop.call_soon_threadsafe(stop.set)
            except RuntimeError:
                pass  # loop already closed: the thread has ended
        if self._thread is not None:
            self._thread.join(timeout)
            if self._thread.is_alive():
                logger.error("link: modbus thread did not stop within %.1f s", timeout)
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
            self._image.clear_targets()
            self._published_at_s = None
            self._n["targets_dropped_stale"] += 1
            return
        self._image.set("target_age_ms", min(int(age_s * 1000), AGE_NONE - 1))

    # -- pymodbus hooks (link thread) ----------------------------------------------
    async def _action(
        self,
        function_code: int,
        start_address: int,
        address: int,
        count: int,
        registers: list[int],
        set_values: list[int] | list[bool] | None,
    ) -> ExcCodes | None:
        """Serve one request for our unit id (pymodbus SimDevice action)."""
        del start_address  # the one block starts at 0
        now = self._clock()
        if set_values is None:
            if function_code in _READ_CODES:
                with self._lock:
                    self._refresh_age_locked(now)
                    registers[0:MAP_SIZE] = self._image.words
                return None
            if function_code in _WRITE_CODES:
                # pymodbus reads back after a write to build the FC06 echo; the
                # registers still hold the value just written, as the echo must.
                return None
            self._count("bad_frames")
            return ExcCodes.ILLEGAL_FUNCTION
        if function_code not in _WRITE_CODES:
            self._count("bad_frames")
            return ExcCodes.ILLEGAL_FUNCTION
        if address != COMMAND_ADDRESS or count != 1:
            self._count("bad_frames")
            return ExcCodes.ILLEGAL_ADDRESS
        value = int(set_values[0])
        try:
            command = CommandCode(value)
        except ValueError:
            self._count("bad_frames")
            return ExcCodes.ILLEGAL_VALUE
        with self._lock:
            self._image.set("command_count", (self._image.get("command_count") + 1) & 0xFFFF)
            self._image.set("last_command", value)
        self._deliver_command(command, None)
        return None

    def _trace_pdu(self, sending: bool, pdu: ModbusPDU) -> ModbusPDU | None:
        if sending:
            return pdu
        if pdu.dev_id != self.config.unit_id:
            # Another device's request (or a broadcast): stay silent, do not act.
            self._count("foreign_requests_ignored")
            return None
        self._count("frames_received")
        self._on_request()
        return pdu

    def _trace_packet(self, sending: bool, data: bytes) -> bytes:
        if not sending:
            self._ring.record("rx", data)
            return data
        if not data or data[0] != self.config.unit_id:
            self._count("replies_suppressed")
            self._ring.record("tx-drop", data, "not our unit id")
            return b""
        self._ring.record("tx", data)
        self._count("frames_sent")
        return data

    def _trace_connect(self, connected: bool) -> None:
        if connected:
            self._serving.set()
            return
        self._serving.clear()
        if self._lost_ev is not None:
            self._lost_ev.set()

    def _on_request(self) -> None:
        self._last_request_s = self._clock()
        if not self._up:
            self._up = True
            logger.info("link: PLC polling unit %d", self.config.unit_id)

    # -- thread -----------------------------------------------------------------
    def _thread_main(self) -> None:
        try:
            asyncio.run(self._main())
        except Exception:  # never die silently: the main loop sees is_up False
            logger.exception("link: modbus thread failed")
        finally:
            self._up = False
            self._serving.clear()

    async def _main(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._stop_ev = asyncio.Event()
        self._lost_ev = asyncio.Event()
        if self._closed:
            return
        heartbeat = asyncio.create_task(self._heartbeat_task())
        try:
            await self._serve_until_stopped(self._stop_ev, self._lost_ev)
        finally:
            heartbeat.cancel()
            try:
                await heartbeat
            except asyncio.CancelledError:
                pass

    async def _serve_until_stopped(self, stop_ev: asyncio.Event, lost_ev: asyncio.Event) -> None:
        cfg = self.config
        backoff = cfg.reconnect_backoff_min_s
        opened_before = False
        while not stop_ev.is_set():
            lost_ev.clear()
            server = ModbusSerialServer(self._device, **self.server_kwargs())
            # The handler builds its framer from this class (see modbus_rtu.py).
            server.framer = type("RtuFramer", (GapRtuFramer,), {"gap_s": frame_gap_s(cfg.baud)})
            try:
                await server.serve_forever(background=True)
            except (RuntimeError, OSError, serial.SerialException, termios.error) as exc:
                # pymodbus catches only OSError while opening; termios.error (a tty
                # refusing the line settings) would otherwise end this thread.
                # str(exc), not exc: the traceback holds pymodbus's half-built
                # transport with the port open and locked, and a log handler that
                # keeps records would keep the lock, failing every retry.
                logger.warning("link: cannot serve Modbus on %s (%s); retry in %.2f s",
                               cfg.port, str(exc), backoff)
                del exc
                await server.shutdown()
                await self._sleep_unless_stopped(stop_ev, backoff)
                backoff = min(backoff * 2, cfg.reconnect_backoff_max_s)
                continue
            if opened_before:
                self._count("reconnects")
            logger.info("link: Modbus RTU unit %d on %s, %d %s%d", cfg.unit_id, cfg.port,
                        cfg.baud, cfg.parity, cfg.stopbits)
            opened_before = True
            backoff = cfg.reconnect_backoff_min_s
            await self._first_of(stop_ev, lost_ev)
            lost = lost_ev.is_set() and not stop_ev.is_set()
            await server.shutdown()
            if lost:
                logger.error("link: lost Modbus port %s; last %d packets:\n%s", cfg.port,
                             len(self._ring), self._ring.dump())
                self._set_down()
                await self._sleep_unless_stopped(stop_ev, backoff)

    async def _first_of(self, *events: asyncio.Event) -> None:
        tasks = [asyncio.ensure_future(e.wait()) for e in events]
        try:
            await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
        finally:
            for t in tasks:
                t.cancel()
            await asyncio.gather(*tasks, return_exceptions=True)

    async def _sleep_unless_stopped(self, stop_ev: asyncio.Event, seconds: float) -> None:
        try:
            await asyncio.wait_for(stop_ev.wait(), seconds)
        except asyncio.TimeoutError:
            pass

    def _set_down(self) -> None:
        if self._up:
            self._up = False
            self._count("link_downs")

    async def _heartbeat_task(self) -> None:
        cfg = self.config
        while True:
            await asyncio.sleep(cfg.heartbeat_period_s)
            now = self._clock()
            with self._lock:
                self._image.set("heartbeat", (self._image.get("heartbeat") + 1) & 0xFFFF)
                self._refresh_age_locked(now)
                self._n["heartbeats_sent"] += 1
            last = self._last_request_s
            if self._up and last is not None and now - last > cfg.link_down_timeout_s:
                logger.error("link: no Modbus request for unit %d for %.2f s, link down; "
                             "last %d packets:\n%s", cfg.unit_id, now - last, len(self._ring),
                             self._ring.dump())
                self._set_down()

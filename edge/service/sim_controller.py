"""A simulated arm controller on a pseudo-terminal pair, for ``run --demo`` and benches.

The appliance's framed link opens the pty's slave end as if it were a UART; this
controller sits on the master end, as a microcontroller would: it answers the
appliance's HELLO, ACKs each TARGETS, sends HEARTBEATs, and reports what it decodes
(each point with its track id and the number of frames fused into it).
The pair comes from :func:`os.openpty`, so the demo needs no socat.
"""

from __future__ import annotations

import logging
import os
import select
import threading
import time
import tty
from collections.abc import Callable

from firmware_link.codec import SPEC, Decoder, Frame, encode
from firmware_link.messages import Ack, Command, Heartbeat, Hello, Message, Role, Status, Targets

logger = logging.getLogger(__name__)

#: Called with (frame_seq, t_capture_us, [(x_mm, y_mm, z_mm, score, track_id, frames_fused), ...],
#: t_received_s); track_id 0 is an untracked point. The new fields come last, so a
#: callback that reads the first four keeps working.
TargetsCallback = Callable[[int, int, list[tuple[float, float, float, float, int, int]], float], None]


class SimulatedController:
    """The controller end of the framed link, on the master side of an ``openpty`` pair.

    Parameters
    ----------
    on_targets : callable, optional
        Called in the controller's thread for every TARGETS it decodes (resends of
        the seq it just ACKed are not reported twice, as a real controller must do).
    heartbeat_s : float
        Period of the controller's HEARTBEAT.
    port : str, optional
        Sit on this existing serial device (one end of a socat pair, say) instead of
        making an ``openpty`` pair; :attr:`port` is then None.
    """

    def __init__(self, on_targets: TargetsCallback | None = None, *, heartbeat_s: float = 0.1,
                 port: str | None = None) -> None:
        self.on_targets = on_targets
        self.heartbeat_s = heartbeat_s
        if port is None:
            self._master, self._slave = os.openpty()
            tty.setraw(self._slave)
            self.port: str | None = os.ttyname(self._slave)
        else:
            self._master, self._slave = os.open(port, os.O_RDWR | os.O_NOCTTY), -1
            self.port = None
        tty.setraw(self._master)
        self.port_error: OSError | None = None
        self.decoder = Decoder()
        self.last_status: Status | None = None
        self.targets_frames = 0
        self.clears = 0
        self._last_targets_seq: int | None = None
        self._seq = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="sim-controller")

    def start(self) -> SimulatedController:
        self._thread.start()
        return self

    def send(self, msg: Message) -> None:
        """Send one frame to the appliance (thread-safe)."""
        with self._lock:
            data = encode(msg, self._seq)
            self._seq = (self._seq + 1) & 0xFFFF
            os.write(self._master, data)

    def command(self, code: int) -> None:
        """Send a COMMAND (pause, resume, request_targets ...)."""
        self.send(Command(int(code)))

    def close(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(2.0)
        for fd in (self._master, self._slave):
            if fd < 0:
                continue
            try:
                os.close(fd)
            except OSError:
                pass

    def __enter__(self) -> SimulatedController:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _run(self) -> None:
        next_hb, counter, t0 = 0.0, 0, time.monotonic()
        while not self._stop.is_set():
            ready, _, _ = select.select([self._master], [], [], 0.01)
            if ready:
                try:
                    data = os.read(self._master, 4096)
                except OSError as exc:   # the other end is gone for good
                    self.port_error = exc
                    return
                for ev in self.decoder.feed(data):
                    if isinstance(ev, Frame):
                        self._on_frame(ev)
            now = time.monotonic()
            if now >= next_hb:
                self._send_or_stop(Heartbeat(counter, int((now - t0) * 1000) & 0xFFFFFFFF))
                counter, next_hb = (counter + 1) & 0xFFFF, now + self.heartbeat_s
            if self.port_error is not None:
                return

    def _send_or_stop(self, msg: Message) -> None:
        try:
            self.send(msg)
        except OSError as exc:
            self.port_error = exc

    def _on_frame(self, frame: Frame) -> None:
        msg = frame.message
        if isinstance(msg, Hello) and msg.role == Role.APPLIANCE:
            self.send(Hello(SPEC.protocol_version, Role.CONTROLLER, 1, SPEC.schema_hash))
        elif isinstance(msg, Status):
            self.last_status = msg
        elif isinstance(msg, Targets):
            self.send(Ack(frame.msg_type, frame.seq))
            if frame.seq == self._last_targets_seq:
                return                      # a resend of what was just ACKed
            self._last_targets_seq = frame.seq
            self._on_targets(msg)

    def _on_targets(self, msg: Targets) -> None:
        t_received_s = time.monotonic()
        if not msg.targets:
            self.clears += 1
        self.targets_frames += 1
        points = [(t.x_tenth_mm / 10, t.y_tenth_mm / 10, t.z_tenth_mm / 10, t.score_permille / 1000,
                   t.track_id, t.frames_fused)
                  for t in msg.targets]
        if self.on_targets is not None:
            self.on_targets(msg.frame_seq, msg.t_capture_us, points, t_received_s)

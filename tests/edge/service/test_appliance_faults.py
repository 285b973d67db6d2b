"""The appliance under faults, on real parts: a stalled camera, garbage from the
controller, a hung stage watched through a real ``NOTIFY_SOCKET``, and commands."""

from __future__ import annotations

import os
import socket
import threading
import time

import pytest

from edge.service.notify import Notifier
from edge.service.sim_controller import SimulatedController
from firmware_link.messages import CommandCode, State

from ._harness import FAST_LINK, HangingDetector, Running, StallingCamera, build, config, wait_until


class Received:
    """What the simulated controller decoded: (t_received_s, frame_seq, t_capture_s, n_targets)."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.items: list[tuple[float, int, float, int]] = []

    def __call__(self, seq: int, t_capture_us: int, points, t_received_s: float) -> None:
        with self.lock:
            self.items.append((t_received_s, seq, t_capture_us / 1e6, len(points)))

    def since(self, t_s: float) -> list[tuple[float, int, float, int]]:
        with self.lock:
            return [i for i in self.items if i[0] >= t_s]


@pytest.fixture
def controller():
    got = Received()
    with SimulatedController(got, heartbeat_s=0.05) as ctl:
        ctl.received = got
        yield ctl


def _framed(ctl, **kw):
    return config(link={"protocol": "framed", "port": ctl.port, **FAST_LINK}, **kw)


def test_camera_stall_faults_at_the_deadline_clears_and_recovers(controller):
    cfg = _framed(controller)
    cams: list[StallingCamera] = []
    app = build(cfg, wrap_camera=lambda c: cams.append(StallingCamera(c)) or cams[0])
    with Running(app):
        wait_until(lambda: len(controller.received.since(0)) >= 3, what="targets before the stall")
        t_stall = time.monotonic()
        cams[0].stalled.set()
        t_fault = wait_until(lambda: app.health.state is State.FAULT, 3.0, "fault")
        # The deadline counts from the last frame, which came before the stall.
        assert t_fault - t_stall <= cfg.service.frame_age_deadline_s + 0.5
        wait_until(lambda: controller.last_status is not None and controller.last_status.state == State.FAULT,
                   1.0, "FAULT on the wire")
        assert controller.last_status.fault_bits & 0x1        # camera bit
        time.sleep(max(0.0, 2.0 - (time.monotonic() - t_stall)))
        cams[0].stalled.clear()
        t_back = wait_until(lambda: app.health.state is State.RUNNING, 5.0, "recovery")
        wait_until(lambda: any(n for _, _, _, n in controller.received.since(t_back)), 5.0, "targets again")
    # A frame published just before the fault may still arrive; once the clear is
    # on the wire, nothing captured before the fault follows it.
    # (t_fault is when this test saw the fault, a poll after the loop entered it.)
    after_stall = controller.received.since(t_stall)
    clears = [i for i in after_stall if i[3] == 0]
    assert clears and abs(clears[0][0] - t_fault) < 0.5, f"no clear at the fault: {after_stall}"
    stale = [i for i in after_stall if i[3] and i[0] > clears[0][0] and i[2] < t_fault]
    assert not stale, f"targets captured before the fault were sent after the clear: {stale}"
    assert app.capture.reopens >= 1 and app.totals.faults == 1


def test_garbage_from_the_controller_is_counted_and_the_loop_goes_on(controller):
    app = build(_framed(controller))
    with Running(app):
        wait_until(lambda: app.link.is_up and app.totals.frames >= 2, what="link up")
        frames_before = app.totals.frames
        rng = __import__("random").Random(7)
        for _ in range(20):
            os.write(controller._master, bytes(rng.randrange(256) for _ in range(64)) + b"\x00")
            time.sleep(0.01)
        wait_until(lambda: app.totals.frames >= frames_before + 5, what="frames after the garbage")
        assert app.link.counters().bad_frames > 0
        assert app.health.state is State.RUNNING


class NotifySocket:
    """A real AF_UNIX datagram socket standing in for systemd's notify socket."""

    def __init__(self, path) -> None:
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.sock.bind(str(path))
        self.sock.settimeout(0.05)
        self.messages: list[tuple[float, str]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="notify-socket")
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                data = self.sock.recv(4096)
            except TimeoutError:
                continue
            for line in data.decode().splitlines():
                self.messages.append((time.monotonic(), line))

    def pings(self, t0: float, t1: float) -> int:
        return sum(1 for t, m in self.messages if m == "WATCHDOG=1" and t0 <= t < t1)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2)
        self.sock.close()


@pytest.fixture
def notify_socket(tmp_path):
    ns = NotifySocket(tmp_path / "notify")
    yield ns
    ns.close()


def test_a_hung_detector_stops_the_watchdog_pings(tmp_path, notify_socket):
    env = {"NOTIFY_SOCKET": str(tmp_path / "notify"), "WATCHDOG_USEC": "400000"}
    dets: list[HangingDetector] = []
    with Notifier.from_env(env) as notifier:
        app = build(config(), notifier=notifier,
                    wrap_detector=lambda d: dets.append(HangingDetector(d)) or dets[0])
        with Running(app):
            wait_until(lambda: any(m == "READY=1" for _, m in notify_socket.messages), what="READY=1")
            time.sleep(1.0)
            t_hang = time.monotonic()
            assert notify_socket.pings(t_hang - 1.0, t_hang) >= 3   # one every 0.2 s
            dets[0].hang.set()
            time.sleep(1.5)
            t_release = time.monotonic()
            dets[0].hang.clear()
            dets[0].release.set()
            time.sleep(1.0)
        # One ping may already have been on its way when the detector hung.
        assert notify_socket.pings(t_hang + 0.3, t_release) == 0
        assert notify_socket.pings(t_release, t_release + 1.0) >= 2
    assert any(m.startswith("STATUS=") for _, m in notify_socket.messages)
    assert notify_socket.messages[-1][1] == "STOPPING=1"


def test_a_hung_capture_thread_stops_the_pings_and_is_a_named_fault(tmp_path, notify_socket):
    env = {"NOTIFY_SOCKET": str(tmp_path / "notify"), "WATCHDOG_USEC": "400000"}
    release = threading.Event()

    class BlockingCamera(StallingCamera):
        def read(self, timeout_s: float = 1.0):
            if self.stalled.is_set():
                release.wait(30)          # a read that never returns: the thread is hung
            return self.inner.read(timeout_s)

    cams: list[BlockingCamera] = []
    with Notifier.from_env(env) as notifier:
        app = build(config(), notifier=notifier, wrap_camera=lambda c: cams.append(BlockingCamera(c)) or cams[0])
        try:
            with Running(app):
                wait_until(lambda: any(m == "READY=1" for _, m in notify_socket.messages), what="READY=1")
                cams[0].stalled.set()
                t_hang = time.monotonic()
                wait_until(lambda: "capture hung" in app.health.reason, 3.0, "the capture stage named as hung")
                time.sleep(0.5)
                t_end = time.monotonic()
                assert app.health.state is State.FAULT
                deadline = app.config.service.stage_deadline_s
                assert notify_socket.pings(t_hang + deadline + 0.1, t_end) == 0
        finally:
            release.set()


def test_pause_resume_and_request_targets_within_a_frame(controller):
    app = build(_framed(controller))
    with Running(app):
        wait_until(lambda: any(n for _, _, _, n in controller.received.since(0)), what="targets")
        controller.command(CommandCode.PAUSE)
        wait_until(lambda: app.health.state is State.PAUSED, 2.0, "paused")
        frame_at_pause = app.totals.frames
        t_paused = time.monotonic()
        wait_until(lambda: app.totals.frames >= frame_at_pause + 3, what="frames while paused")
        assert not [i for i in controller.received.since(t_paused + 0.2) if i[3]]
        controller.command(CommandCode.REQUEST_TARGETS)
        t_req = time.monotonic()
        wait_until(lambda: controller.received.since(t_req), 2.0, "the requested targets")
        time.sleep(0.5)
        assert len(controller.received.since(t_req)) == 1, "request_targets sends one frame's targets"
        controller.command(CommandCode.RESUME)
        wait_until(lambda: app.health.state is State.RUNNING, 2.0, "running again")
        t_res = time.monotonic()
        wait_until(lambda: len(controller.received.since(t_res)) >= 3, what="targets after resume")
    assert app.commands.received == {"pause": 1, "request_targets": 1, "resume": 1}

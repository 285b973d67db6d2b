"""The appliance loop: capture -> detect -> pick -> publish, watched by its health.

The only module that knows every stage (STYLE.md: layers that only look down).

Threads: the capture thread keeps the latest frame in a one-place slot; the main
loop (this module) takes it, runs the detector, the picking path and the tracker,
and hands the targets to the link, whose own thread does the serial I/O. Only the main loop talks
to systemd, and it sends ``WATCHDOG=1`` only while every stage has beaten within its
deadline.

Safety rules kept here (ARCHITECTURE.md): only measured points become targets; each
target carries its frame's sequence number and capture time; entering fault clears
the published targets at once (and the tracks), and no frame that arrived before a
fault is published after it; while paused nothing is published.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

from edge.camera.protocol import Camera
from edge.config import AppConfig
from edge.errors import TomatoEdgeError
from edge.service.capture import CaptureThread
from edge.service.commands import CommandState
from edge.service.health import Health
from edge.service.slot import LatestSlot
from edge.service.stats import RollingStats
from edge.track.tracker import Tracker, as_targets
from edge.types import Frame, PickResult, PickStatus, Target
from firmware_link.api import Link
from firmware_link.errors import TargetValueError
from firmware_link.messages import State

logger = logging.getLogger(__name__)

#: Called once per processed frame with its record (for ``run``'s JSON lines).
FrameCallback = Callable[["FrameRecord"], None]


@dataclass(frozen=True)
class FrameRecord:
    """What the loop made of one frame."""

    seq: int
    t_capture_s: float
    detections: int
    results: list[PickResult]
    targets: list[Target]
    published: bool
    stage_ms: dict[str, float]
    latency_ms: float
    state: str


@dataclass
class RunTotals:
    """Counts over the whole run, for the summary."""

    frames: int = 0
    detections: int = 0
    measured: int = 0              # picking results with a measured point
    targets: int = 0
    targets_published: int = 0
    frames_not_published: dict[str, int] = field(default_factory=dict)
    no_target_reasons: dict[str, int] = field(default_factory=dict)
    faults: int = 0

    def count(self, table: dict[str, int], key: str) -> None:
        table[key] = table.get(key, 0) + 1


class DetectorSource(Protocol):
    """Where a new detector comes from on reload, and where the loop goes back to.

    The model store (``edge.deploy``) provides one; without it, reload is refused.
    """

    def reload(self) -> object:
        """Build and warm up the detector that is active now; raise a TomatoEdgeError on failure."""

    def watch(self, state: State, fault_bits: int, now_s: float) -> object | None:
        """After a switch: the previous detector when the new one keeps failing, else None."""


class Appliance:
    """Runs the loop over a camera, a detector, the picking path and a link.

    The caller builds the parts (so that tests can hand in real ones, wrapped where
    a fault must be injected) and opens the camera and the detector; the appliance
    starts the capture thread and the link, and closes everything when it ends.

    Parameters
    ----------
    config : AppConfig
    camera : Camera
        Opened.
    detector : object with ``detect(bgr) -> Detections``
    link : Link
        Not started.
    notifier : edge.service.notify.Notifier, optional
        systemd notification; None sends nothing.
    pick_fn : callable
        ``pick_fn(frame, detections) -> list[PickResult]``: the picking path.
    on_frame : callable, optional
        Called with each :class:`FrameRecord`.
    detector_source : DetectorSource, optional
        Serves ``request_reload`` (SIGHUP) and rolls a failing new model back.
    """

    def __init__(self, config: AppConfig, *, camera: Camera, detector, link: Link,
                 pick_fn: Callable, notifier=None, on_frame: FrameCallback | None = None,
                 detector_source: DetectorSource | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.config = config
        self.svc = config.service
        self.camera, self.detector, self.link = camera, detector, link
        self.pick_fn = pick_fn
        self.notifier = notifier
        self.on_frame = on_frame
        self.detector_source = detector_source
        self.clock = clock
        self.health = Health(self.svc, clock())
        # A recording played for evaluation hands over every frame; anything live, the latest.
        lossless = config.camera.source == "playback" and not config.camera.playback_real_time
        self.slot: LatestSlot[tuple[Frame, float]] = LatestSlot(lossless=lossless)
        self.stats = RollingStats(self.svc.stats_window)
        self.totals = RunTotals()
        self.commands = CommandState()
        # Tracks give stable ids; tracking.mode "off" publishes each frame's own point (the paper's way).
        self.tracker = Tracker(config.tracking)
        self.current_frame: Frame | None = None
        self.capture = CaptureThread(camera, self.slot, self.health, timeout_s=self.svc.camera_timeout_s,
                                     backoff_s=(config.camera.reconnect_backoff_s, config.camera.reconnect_backoff_max_s),
                                     open_timeout_s=config.camera.open_timeout_s, clock=clock)
        self._stop = threading.Event()
        self._reload = threading.Event()
        self._not_before_s = 0.0          # frames that arrived before this are never published
        self._next_summary_s = clock() + self.svc.summary_period_s
        self._next_status_s = 0.0
        self.stop_reason = ""
        self.reloads = 0

    # -- control -------------------------------------------------------------------
    def request_stop(self, reason: str = "stop requested") -> None:
        """Ask the loop to stop after the frame in hand (signal-safe)."""
        self.stop_reason = self.stop_reason or reason
        self._stop.set()
        self.slot.close()

    def request_reload(self) -> None:
        """Ask the loop to switch to the active model before the next frame (signal-safe)."""
        self._reload.set()

    def run(self, max_frames: int | None = None) -> RunTotals:
        """Run until stopped, the source ends, or ``max_frames`` frames are done."""
        self.link.start()
        self.capture.start()
        self.health.beat("main", self.clock())
        try:
            self._warm_up()
            while not self._stop.is_set():
                if max_frames is not None and self.totals.frames >= max_frames:
                    self.stop_reason = self.stop_reason or f"{max_frames} frames done"
                    break
                self._step()
        finally:
            self._shutdown()
        return self.totals

    # -- one iteration -------------------------------------------------------------
    def _warm_up(self) -> None:
        """Process one frame before READY=1, so the watchdog never waits on the first, slow one."""
        while not self._stop.is_set() and self.totals.frames == 0 and not self.capture.ended.is_set():
            self._step()
        self.health.started = True
        self.health.evaluate(self.clock())
        if self.notifier is not None:
            self.notifier.ready()
        logger.info("appliance ready (%s)", self.status_line())

    def _step(self) -> None:
        now = self.clock()
        self.health.beat("main", now)
        if self._reload.is_set():
            self._reload.clear()
            self._switch_detector()
        self._apply_commands()
        taken = self.slot.take(timeout_s=0.05)
        if taken is not None:
            self._process(*taken)
        elif self.capture.ended.is_set():
            self.stop_reason = self.stop_reason or "end of recording"
            self._stop.set()
        self._tick(self.clock())

    def _switch_detector(self) -> None:
        """Build and warm the active model, then swap; the old one stays if that fails."""
        if self.detector_source is None:
            logger.warning("reload: no model store configured; the detector stays as it is")
            return
        if self.notifier is not None:
            self.notifier.reloading()
        self.health.beat("main", self.clock(), allow_s=120.0)   # loading a model is slow
        try:
            detector = self.detector_source.reload()
        except TomatoEdgeError as exc:
            logger.error("reload: the new model failed to load (%s); the old one stays", exc)
        else:
            self.detector = detector
            self.reloads += 1
            logger.info("reload: detector switched")
        if self.notifier is not None:
            self.notifier.ready(self.status_line())

    def _apply_commands(self) -> None:
        while (event := self.link.get_command(timeout=0)) is not None:
            self.commands.apply(event.command)
            if self.commands.paused != self.health.paused:
                self.health.paused = self.commands.paused
                if self.commands.paused:
                    self.link.clear()

    def _process(self, frame: Frame, t_arrived_s: float) -> None:
        t_take = self.clock()
        self.current_frame = frame
        t0 = time.perf_counter()
        dets = self.detector.detect(frame.bgr)
        t1 = time.perf_counter()
        self.health.detect_took(t1 - t0)
        self.health.beat("main", self.clock())
        results = self.pick_fn(frame, dets)
        targets = self._targets(frame, results)
        t2 = time.perf_counter()
        published = self._publish(frame, t_arrived_s, targets)
        t3 = time.perf_counter()
        stage_ms = {"capture": (t_take - frame.t_capture_s) * 1e3, "detect": (t1 - t0) * 1e3,
                    "pick": (t2 - t1) * 1e3, "publish": (t3 - t2) * 1e3}
        latency_ms = (self.clock() - frame.t_capture_s) * 1e3
        self.stats.add(stage_ms, latency_ms)
        self._count(dets, results, targets, published)
        if self.on_frame is not None:
            self.on_frame(FrameRecord(frame.seq, frame.t_capture_s, len(dets), results, targets,
                                      published is None, stage_ms, latency_ms,
                                      self.health.state.name.lower()))

    def _targets(self, frame: Frame, results: list[PickResult]) -> list[Target]:
        return as_targets(self.tracker.update(frame.seq, frame.t_capture_s, results))

    def _publish(self, frame: Frame, t_arrived_s: float, targets: list[Target]) -> str | None:
        """Hand the frame's targets to the link; return why not, or None when sent."""
        if self.health.state is State.FAULT:
            return "fault"
        # Arrival, not capture time: a recording's capture times are its own.
        if t_arrived_s < self._not_before_s:
            return "arrived_before_fault"
        requested = self.commands.take_one_shot()
        if self.commands.paused and not requested:
            return "paused"
        best = sorted(targets, key=lambda t: -t.score)[: self.svc.max_targets_per_frame]
        try:
            self.link.publish(frame.seq, int(frame.t_capture_s * 1e6),
                              [(*t.xyz_base_mm, t.score, t.flags, t.track_id or 0, t.frames_fused)
                               for t in best])
        except TargetValueError as exc:   # a value the wire cannot carry: never wrap it, refuse the frame
            logger.error("link refused frame %d's targets: %s", frame.seq, exc)
            return "refused_by_link"
        return None

    def _count(self, dets, results, targets, published: str | None) -> None:
        t = self.totals
        t.frames += 1
        t.detections += len(dets)
        t.targets += len(targets)
        for r in results:
            if r.status is PickStatus.OK:
                t.measured += 1
            else:
                t.count(t.no_target_reasons, r.status.value)
        if published is None:
            t.targets_published += min(len(targets), self.svc.max_targets_per_frame)
        else:
            t.count(t.frames_not_published, published)

    # -- health, status, watchdog ----------------------------------------------------
    def _tick(self, now: float) -> None:
        self._see_link()
        was_fault = self.health.state is State.FAULT
        changed = self.health.evaluate(now)
        if self.health.state is State.FAULT and not was_fault:
            self._enter_fault(now)
        if changed or now >= self._next_status_s:
            self._send_status(now)
        if self.notifier is not None and self.notifier.watchdog_due(now) and not self.health.hung_stages(now):
            self.notifier.watchdog(now)
        if self.detector_source is not None:
            back = self.detector_source.watch(self.health.state, self.health.hard_fault_bits, now)
            if back is not None:
                logger.error("the new model keeps failing: back to the previous one")
                self.detector = back
        if now >= self._next_summary_s:
            self._next_summary_s = now + self.svc.summary_period_s
            logger.info("summary: %s", self.summary())

    def _see_link(self) -> None:
        if self.config.link.protocol == "none":
            self.health.link_seen(True)
            return
        counters = self.link.counters()
        why = "" if counters.port_open else f"port {self.config.link.port} not open: {counters.last_port_error or 'opening'}"
        self.health.link_seen(self.link.is_up, why)

    def _enter_fault(self, now: float) -> None:
        """Clear at once, and publish nothing captured before the fault."""
        self.totals.faults += 1
        self._not_before_s = now
        self.slot.discard()
        self.link.clear()
        self.tracker.reset()

    def _send_status(self, now: float) -> None:
        self._next_status_s = now + 1.0
        h = self.health
        self.link.set_status(h.state, h.wire_fault_bits, self.stats.fps(), self.stats.latest_latency_ms())
        if self.notifier is not None:
            self.notifier.status(self.status_line())

    def status_line(self) -> str:
        """One line for systemd's STATUS= and the log: state, fps, latency, reason."""
        h = self.health
        line = (f"{h.state.name.lower()}: {self.stats.fps():.1f} fps, "
                f"latency p50 {self.stats.percentile('latency', 50):.0f} ms")
        return f"{line}; {h.reason}" if h.reason else line

    def summary(self) -> dict:
        """The rolling summary: fps, latency and per-stage p50/p99, dropped frames, state."""
        return {**self.stats.summary(), "dropped_frames": self.slot.dropped,
                "state": self.health.state.name.lower(), "camera_reopens": self.capture.reopens,
                "camera_read_errors": self.capture.read_errors, "model_reloads": self.reloads}

    # -- shutdown --------------------------------------------------------------------
    def _shutdown(self) -> None:
        """Tell the controller no more targets come, then stop every thread."""
        logger.info("appliance stopping: %s", self.stop_reason or "loop ended")
        if self.notifier is not None:
            self.notifier.stopping()
        self.capture.stop()
        try:
            self.link.clear()
            self.link.set_status(State.PAUSED, 0, self.stats.fps(), self.stats.latest_latency_ms())
            self._wait_flushed(0.3)
        finally:
            self.link.close()

    def _wait_flushed(self, timeout_s: float) -> None:
        """Give the link thread a moment to put the last clear and STATUS on the wire."""
        if not self.link.is_up:
            return
        before = self.link.counters().frames_sent
        deadline = self.clock() + timeout_s
        while self.clock() < deadline and self.link.counters().frames_sent < before + 2:
            time.sleep(0.01)

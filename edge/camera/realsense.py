"""The live Intel RealSense D455 behind the :class:`~edge.camera.protocol.Camera` protocol.

One ``rs.pipeline`` on the device chosen by serial number (or the first found),
colour (BGR8) and depth (Z16) at the configured sizes and rate; each frameset goes
through :class:`edge.camera.rsframes.FrameAssembler` (filters, ``rs.align``,
millimetres, timestamps), which playback shares.

A lost camera (unplugged, a USB reset) is a state, not a crash: ``read`` raises
CameraError within its timeout while the camera reconnects with a back-off that
doubles up to ``reconnect_backoff_max_s``; the loss and the recovery are logged once
each, and a read never spins. pyrealsense2 is reached through ``self._rs`` so a test
can put a fake device list in front of it.
"""

from __future__ import annotations

import logging
import time

from edge.camera.protocol import CameraCounters, OpensAsContext
from edge.camera.rsframes import FrameAssembler, import_rs
from edge.camera.settings import CameraConfig
from edge.errors import CameraError
from edge.types import Frame, Intrinsics

logger = logging.getLogger(__name__)


def attached(rs, ctx) -> list[tuple[str, str]]:
    """``(serial, name)`` of every RealSense device the context sees."""
    out = []
    for dev in ctx.query_devices():
        out.append((dev.get_info(rs.camera_info.serial_number), dev.get_info(rs.camera_info.name)))
    return out


def stream_modes(rs, device) -> list[str]:
    """The colour and depth modes a device offers, as "colour 1280x720@30 bgr8"."""
    modes = set()
    for sensor in device.query_sensors():
        for p in sensor.get_stream_profiles():
            kind = p.stream_type()
            if kind not in (rs.stream.color, rs.stream.depth):
                continue
            v = p.as_video_stream_profile()
            name = "colour" if kind == rs.stream.color else "depth"
            modes.add(f"{name} {v.width()}x{v.height()}@{p.fps()} {p.format().name}")
    return sorted(modes)


class RealSenseCamera(OpensAsContext):
    """A live D455.

    Parameters
    ----------
    cfg : CameraConfig
        Device, stream sizes and rate, sensor options, filters, timeouts and back-off.
    record_to : str, optional
        Also write the raw streams to this librealsense recording (.db3).
    rs : module, optional
        pyrealsense2, or a stand-in with its interface (tests).
    """

    def __init__(self, cfg: CameraConfig, *, record_to: str | None = None, rs=None) -> None:
        self._cfg = cfg
        self._rs = rs if rs is not None else import_rs()
        self._record_to = record_to
        self._pipe = None
        self._asm: FrameAssembler | None = None
        self._serial: str | None = None
        self._want_open = False
        self._lost = False
        self._backoff_s = cfg.reconnect_backoff_s
        self._next_attempt_s = 0.0
        self._seq = 0
        self._domain = "host_monotonic"
        self._last_number: int | None = None
        self._n = {"frames": 0, "timeouts": 0, "reconnects": 0, "dropped": 0, "hardware": 0, "host": 0}

    # -- protocol ---------------------------------------------------------------------------
    @property
    def intrinsics(self) -> Intrinsics:
        if self._asm is None:
            raise CameraError("the D455's intrinsics are known once it is open; call open() first")
        return self._asm.intrinsics

    @property
    def timestamp_domain(self) -> str:
        return self._domain

    @property
    def depth_scale_m(self) -> float:
        if self._asm is None:
            raise CameraError("the depth scale is known once the camera is open")
        return self._asm.depth_scale_m

    def open(self) -> None:
        if self._pipe is not None:
            return
        self._start()
        self._want_open, self._lost = True, False

    def close(self) -> None:
        self._want_open = False
        self._stop()

    def counters(self) -> CameraCounters:
        return CameraCounters.of(self._n)

    def read(self, timeout_s: float = 1.0) -> Frame:
        if not self._want_open:
            raise CameraError("the D455 is not open; call open() first")
        deadline = time.monotonic() + timeout_s
        if self._lost and self._record_to:
            # Restarting the pipeline would start the recording over, on top of this one.
            raise CameraError(f"the D455 {self._serial} was lost while recording to {self._record_to}; "
                              "the file keeps what came before")
        if self._lost and not self._reconnect(deadline):
            raise CameraError(f"the D455 {self._serial} is disconnected; reconnecting "
                              f"(next attempt in {max(self._next_attempt_s - time.monotonic(), 0):.1f} s)")
        frameset = self._wait(deadline, timeout_s)
        number = frameset.get_color_frame().get_frame_number()
        if self._last_number is not None and number > self._last_number + 1:
            self._n["dropped"] += number - self._last_number - 1   # the pipeline's queue overflowed
        self._last_number = number
        frame, self._domain = self._asm.assemble(frameset, self._seq)
        self._seq += 1
        self._n["frames"] += 1
        self._n["host" if self._domain == "host_monotonic" else "hardware"] += 1
        return frame

    def _wait(self, deadline: float, timeout_s: float):
        """The next frameset holding both colour and depth (the first may hold one only)."""
        while True:
            left_ms = int((deadline - time.monotonic()) * 1000)
            if left_ms <= 0:
                self._n["timeouts"] += 1
                raise CameraError(f"the D455 {self._serial} sent no colour+depth pair within {timeout_s} s; "
                                  "check the USB 3 cable and the frame rate")
            try:
                frameset = self._pipe.wait_for_frames(left_ms)
            except RuntimeError as e:
                if self._present():
                    self._n["timeouts"] += 1
                    raise CameraError(f"no frame from the D455 {self._serial} within {timeout_s} s ({e}); "
                                      "check the USB 3 cable and the frame rate") from None
                self._lose()
                raise CameraError(f"the D455 {self._serial} disconnected; reconnecting with back-off") from None
            if frameset.get_color_frame() and frameset.get_depth_frame():
                return frameset

    # -- device -----------------------------------------------------------------------------
    def _choose(self, ctx) -> str:
        found = attached(self._rs, ctx)
        want = self._cfg.serial or self._serial   # a reconnect goes back to the same camera
        if not found:
            raise CameraError("no RealSense device is attached (none found); plug the D455 into a USB 3 port "
                              "and check the udev rules (systemd/), or set camera.source: playback")
        if want is None:
            return found[0][0]
        if want not in {s for s, _ in found}:
            seen = ", ".join(f"{s} ({n})" for s, n in found)
            raise CameraError(f"no RealSense device with serial {want} is attached; found {seen}: "
                              "set camera.serial to one of them, or unset it to take the first")
        return want

    def _start(self) -> None:
        rs, cfg = self._rs, self._cfg
        ctx = rs.context()
        serial = self._choose(ctx)
        rcfg = rs.config()
        rcfg.enable_device(serial)
        rcfg.enable_stream(rs.stream.color, cfg.width_px, cfg.height_px, rs.format.bgr8, cfg.fps)
        rcfg.enable_stream(rs.stream.depth, cfg.depth_width_px, cfg.depth_height_px, rs.format.z16, cfg.fps)
        if self._record_to:
            rcfg.enable_record_to_file(self._record_to)
        pipe = rs.pipeline(ctx)
        try:
            profile = pipe.start(rcfg)
        except RuntimeError as e:
            raise CameraError(self._why_not(ctx, serial, e)) from None
        try:
            self._apply_options(profile.get_device())
            asm = FrameAssembler(rs, cfg, profile, f"the D455 {serial}")
            pipe.wait_for_frames(int(cfg.open_timeout_s * 1000))
        except (RuntimeError, CameraError) as e:
            pipe.stop()
            if isinstance(e, CameraError):
                raise
            raise CameraError(f"the D455 {serial} started but sent no frame within {cfg.open_timeout_s} s "
                              f"({e}); check the USB 3 link") from None
        self._pipe, self._asm, self._serial = pipe, asm, serial
        self._last_number = None
        logger.info("D455 %s streaming colour %dx%d and depth %dx%d at %d fps", serial, cfg.width_px,
                    cfg.height_px, cfg.depth_width_px, cfg.depth_height_px, cfg.fps)

    def _why_not(self, ctx, serial: str, e: RuntimeError) -> str:
        cfg = self._cfg
        asked = (f"colour {cfg.width_px}x{cfg.height_px}@{cfg.fps} bgr8 and "
                 f"depth {cfg.depth_width_px}x{cfg.depth_height_px}@{cfg.fps} z16")
        modes: list[str] = []
        for dev in ctx.query_devices():
            if dev.get_info(self._rs.camera_info.serial_number) == serial:
                modes = stream_modes(self._rs, dev)
        return (f"the D455 {serial} cannot stream {asked} ({e}); it offers: {', '.join(modes) or 'nothing'}; "
                "set camera.width_px/height_px/depth_width_px/depth_height_px/fps to one of those")

    def _apply_options(self, device) -> None:
        rs, cfg = self._rs, self._cfg
        depth = device.first_depth_sensor()
        wanted = []
        if cfg.visual_preset is not None:
            wanted.append((depth, rs.option.visual_preset, float(getattr(rs.rs400_visual_preset, cfg.visual_preset))))
        wanted.append((depth, rs.option.enable_auto_exposure, 1.0 if cfg.auto_exposure else 0.0))
        if not cfg.auto_exposure:
            wanted.append((depth, rs.option.exposure, float(cfg.exposure_us)))
        if cfg.laser_power_mw is not None:
            wanted.append((depth, rs.option.laser_power, float(cfg.laser_power_mw)))
        if cfg.emitter_enabled is not None:
            wanted.append((depth, rs.option.emitter_enabled, 1.0 if cfg.emitter_enabled else 0.0))
        colour = device.first_color_sensor()
        wanted.append((colour, rs.option.enable_auto_exposure, 1.0 if cfg.colour_auto_exposure else 0.0))
        if not cfg.colour_auto_exposure:
            wanted.append((colour, rs.option.exposure, float(cfg.colour_exposure_100us)))
        for sensor, option, value in wanted:
            if not sensor.supports(option):
                raise CameraError(f"the D455's {sensor.get_info(rs.camera_info.name)} has no option {option.name}; "
                                  "remove it from the camera section")
            try:
                sensor.set_option(option, value)
            except RuntimeError as e:
                r = sensor.get_option_range(option)
                raise CameraError(f"the D455 refused {option.name} = {value} ({e}); its range is "
                                  f"{r.min}..{r.max} in steps of {r.step}") from None

    def _present(self) -> bool:
        return self._serial in {s for s, _ in attached(self._rs, self._rs.context())}

    def _stop(self) -> None:
        if self._pipe is not None:
            try:
                self._pipe.stop()
            except RuntimeError as e:   # stopping a pipeline whose device vanished
                logger.debug("D455 %s: stop after loss: %s", self._serial, e)
        self._pipe = None

    # -- reconnect --------------------------------------------------------------------------
    def _lose(self) -> None:
        self._stop()
        self._lost = True
        self._backoff_s = self._cfg.reconnect_backoff_s
        self._next_attempt_s = time.monotonic() + self._backoff_s
        logger.warning("D455 %s lost; reconnecting every %.1f..%.1f s", self._serial,
                       self._cfg.reconnect_backoff_s, self._cfg.reconnect_backoff_max_s)

    def _reconnect(self, deadline: float) -> bool:
        """Attempt reconnects due before ``deadline``, sleeping between them; True once back."""
        while True:
            now = time.monotonic()
            if now < self._next_attempt_s:
                if self._next_attempt_s >= deadline:
                    time.sleep(max(deadline - now, 0.0))
                    return False
                time.sleep(self._next_attempt_s - now)
            try:
                self._start()
            except CameraError as e:
                self._backoff_s = min(2 * self._backoff_s, self._cfg.reconnect_backoff_max_s)
                self._next_attempt_s = time.monotonic() + self._backoff_s
                logger.debug("D455 reconnect failed (%s); next in %.1f s", e, self._backoff_s)
                continue
            self._lost = False
            self._n["reconnects"] += 1
            logger.warning("D455 %s reconnected", self._serial)
            return True

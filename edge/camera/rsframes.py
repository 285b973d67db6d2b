"""librealsense framesets in, :class:`edge.types.Frame` out: what live and playback share.

The live D455 and a recording go through the same steps, so the loop cannot tell
them apart: the depth post-processing chain in Intel's recommended order, depth
aligned to colour with ``rs.align``, colour converted to BGR, depth converted to
millimetres with the device's own depth scale, and the device's timestamps mapped
to ``time.monotonic()``. Intrinsics, extrinsics and the depth scale are read from
the stream profiles and the depth sensor, never from constants.

A depth stream that is already registered to colour (same intrinsics, identity
extrinsic, no decimation: what the synthetic camera records) is not passed through
``rs.align``: aligning a stream onto itself resamples pixel footprints and moves
some pixels by one, which would only add error.
"""

from __future__ import annotations

import logging
import time

import cv2
import numpy as np

from edge.camera.settings import CameraConfig
from edge.errors import CameraError
from edge.types import Frame, Intrinsics

logger = logging.getLogger(__name__)

# librealsense distortion model -> edge.types.Intrinsics.model. librealsense's own
# deprojection ignores the coefficients of modified_brown_conrady, so "none" makes
# the picking path deproject exactly as librealsense does for that model.
_MODEL_FROM_RS = {"brown_conrady": "brown_conrady", "inverse_brown_conrady": "inverse_brown_conrady",
                  "none": "none", "modified_brown_conrady": "none"}
_HOLE_FILLING_MODES = {"fill_from_left": 0, "farest_from_around": 1, "nearest_from_around": 2}
_DEVICE_DOMAINS = ("hardware_clock", "global_time")


def import_rs():
    """Import pyrealsense2, or raise one CameraError that says how to install it."""
    try:
        import pyrealsense2 as rs
    except ImportError as e:
        raise CameraError(f"pyrealsense2 cannot be imported ({e}); install the appliance extra "
                          "(pip install \"tomato-edge[appliance]\") and libusb-1.0 "
                          "(apt-get install libusb-1.0-0)") from None
    return rs


def short_float(x: float) -> float:
    """A float32 from librealsense as the shortest decimal that rounds to it.

    librealsense stores intrinsics as float32; 641.2 comes back as 641.2000122...
    Reading it as "641.2" gives back the value that was written.
    """
    return float(str(np.float32(x)))


def intrinsics_from_rs(i) -> Intrinsics:
    """:class:`Intrinsics` from an ``rs.intrinsics``; unknown distortion models are refused."""
    name = i.model.name
    if name not in _MODEL_FROM_RS:
        raise CameraError(f"the colour stream reports distortion model {name!r}, which the picking path "
                          f"cannot deproject; known: {sorted(_MODEL_FROM_RS)}")
    return Intrinsics(int(i.width), int(i.height), short_float(i.fx), short_float(i.fy),
                      short_float(i.ppx), short_float(i.ppy),
                      tuple(short_float(c) for c in i.coeffs), _MODEL_FROM_RS[name])


def intrinsics_to_rs(rs, intr: Intrinsics):
    """An ``rs.intrinsics`` from :class:`Intrinsics` (for the software device)."""
    i = rs.intrinsics()
    i.width, i.height = intr.width_px, intr.height_px
    i.fx, i.fy, i.ppx, i.ppy = intr.fx_px, intr.fy_px, intr.cx_px, intr.cy_px
    i.model = getattr(rs.distortion, intr.model)
    i.coeffs = list(intr.coeffs)
    return i


class DeviceClock:
    """Maps frame timestamps to ``time.monotonic()`` seconds.

    A device clock (hardware or global time) is mapped by an offset fixed at the
    first frame, so intervals between frames are the device's and not the host's
    scheduling; call :meth:`reset` after every (re)open, as a device's clock may
    restart. Frames stamped by the host (system time) get time.monotonic() at arrival.
    """

    def __init__(self) -> None:
        self._offset_s: float | None = None
        self._domain = ""
        self._last_s = float("-inf")

    def reset(self) -> None:
        self._offset_s = None

    def stamp(self, frame) -> tuple[float, str]:
        """``(t_capture_s, domain)`` of a librealsense frame."""
        now = time.monotonic()
        domain = frame.get_frame_timestamp_domain().name
        if domain not in _DEVICE_DOMAINS:
            self._last_s = now
            return now, "host_monotonic"
        t_dev_s = frame.get_timestamp() / 1000.0
        if self._offset_s is None or domain != self._domain or t_dev_s + self._offset_s < self._last_s:
            # First frame, a change of clock, or a device clock that went back (a reset):
            # fix the offset again, no earlier than the last frame, so capture times
            # never run backwards.
            self._offset_s, self._domain = max(now, self._last_s) - t_dev_s, domain
        self._last_s = t_dev_s + self._offset_s
        return self._last_s, domain


def build_filters(rs, cfg: CameraConfig) -> list[tuple[str, object]]:
    """The depth post-processing chain in Intel's recommended order, only what is switched on."""
    chain: list[tuple[str, object]] = []
    if cfg.filter_decimation > 1:
        f = rs.decimation_filter()
        f.set_option(rs.option.filter_magnitude, cfg.filter_decimation)
        chain.append(("decimation", f))
    if cfg.filter_disparity:
        chain.append(("depth_to_disparity", rs.disparity_transform(True)))
    if cfg.filter_spatial:
        f = rs.spatial_filter()
        f.set_option(rs.option.filter_magnitude, cfg.spatial_magnitude)
        f.set_option(rs.option.filter_smooth_alpha, cfg.spatial_alpha)
        f.set_option(rs.option.filter_smooth_delta, cfg.spatial_delta)
        chain.append(("spatial", f))
    if cfg.filter_temporal:
        f = rs.temporal_filter()
        f.set_option(rs.option.filter_smooth_alpha, cfg.temporal_alpha)
        f.set_option(rs.option.filter_smooth_delta, cfg.temporal_delta)
        f.set_option(rs.option.holes_fill, cfg.temporal_persistence)
        chain.append(("temporal", f))
    if cfg.filter_disparity:
        chain.append(("disparity_to_depth", rs.disparity_transform(False)))
    if cfg.hole_filling != "off":
        chain.append(("hole_filling", rs.hole_filling_filter(_HOLE_FILLING_MODES[cfg.hole_filling])))
    return chain


def _stream(rs, profile, kind, what: str, source: str):
    try:
        return profile.get_stream(kind).as_video_stream_profile()
    except RuntimeError:
        found = sorted(s.stream_type().name for s in profile.get_streams())
        raise CameraError(f"{source} has no {what} stream (streams found: {found}); "
                          "record with both colour and depth enabled") from None


def _registered(depth_p, colour_p, decimated: bool) -> bool:
    if decimated:
        return False
    di, ci = depth_p.get_intrinsics(), colour_p.get_intrinsics()
    same = ((di.width, di.height, di.fx, di.fy, di.ppx, di.ppy, di.model, list(di.coeffs))
            == (ci.width, ci.height, ci.fx, ci.fy, ci.ppx, ci.ppy, ci.model, list(ci.coeffs)))
    e = depth_p.get_extrinsics_to(colour_p)
    identity = (np.allclose(e.rotation, np.eye(3).ravel(), atol=1e-7)
                and np.allclose(e.translation, 0.0, atol=1e-9))
    return same and identity


class FrameAssembler:
    """Turns the framesets of one started pipeline into aligned :class:`Frame` records.

    Parameters
    ----------
    rs : module
        pyrealsense2.
    cfg : CameraConfig
        Filters to apply.
    profile : rs.pipeline_profile
        The started pipeline's profile: its colour and depth streams and device.
    source : str
        Names the source in error messages ("the D455 SER123", "recording X").
    """

    def __init__(self, rs, cfg: CameraConfig, profile, source: str) -> None:
        self._rs = rs
        colour_p = _stream(rs, profile, rs.stream.color, "colour", source)
        depth_p = _stream(rs, profile, rs.stream.depth, "depth", source)
        self.intrinsics = intrinsics_from_rs(colour_p.get_intrinsics())
        self.depth_scale_m = float(profile.get_device().first_depth_sensor().get_depth_scale())
        if not self.depth_scale_m > 0:
            raise CameraError(f"{source} reports depth scale {self.depth_scale_m} m; it must be positive")
        self._mm_per_unit = self.depth_scale_m * 1000.0
        self._mm_exact = abs(self._mm_per_unit - 1.0) < 1e-6
        self.filters = build_filters(rs, cfg)
        decimated = any(name == "decimation" for name, _ in self.filters)
        self.registered = _registered(depth_p, colour_p, decimated)
        self._align = None if self.registered else rs.align(rs.stream.color)
        self._colour_format = colour_p.format().name
        if self._colour_format not in ("bgr8", "rgb8", "yuyv"):
            raise CameraError(f"{source} sends colour as {self._colour_format}; bgr8, rgb8 or yuyv is needed")
        self.clock = DeviceClock()
        logger.info("%s: colour %dx%d %s, depth %dx%d, depth scale %.6g m, %s, filters %s", source,
                    self.intrinsics.width_px, self.intrinsics.height_px, self._colour_format,
                    depth_p.width(), depth_p.height(), self.depth_scale_m,
                    "depth already registered to colour" if self.registered else "rs.align to colour",
                    [n for n, _ in self.filters] or "none")

    def process(self, frameset):
        """Filters then alignment, on a frameset; returns the frameset the Frame is made of."""
        out = frameset
        for _, f in self.filters:
            out = f.process(out).as_frameset()
        if self._align is not None:
            out = self._align.process(out)
        return out

    def assemble(self, frameset, seq: int) -> tuple[Frame, str]:
        """``(Frame, timestamp domain)`` of one colour+depth frameset."""
        fs = self.process(frameset)
        colour, depth = fs.get_color_frame(), fs.get_depth_frame()
        if not colour or not depth:
            raise CameraError("a frameset lacked colour or depth after alignment; this is a librealsense "
                              "fault, report it with the recording")
        t_s, domain = self.clock.stamp(colour)
        return Frame(seq, t_s, self._bgr(colour), self._depth_mm(depth), self.intrinsics), domain

    def _bgr(self, colour) -> np.ndarray:
        a = np.asanyarray(colour.get_data())
        if self._colour_format == "bgr8":
            return a.copy()   # the frame's buffer goes back to librealsense's pool
        if self._colour_format == "rgb8":
            return cv2.cvtColor(a, cv2.COLOR_RGB2BGR)
        return cv2.cvtColor(a, cv2.COLOR_YUV2BGR_YUYV)

    def _depth_mm(self, depth) -> np.ndarray:
        raw = np.asanyarray(depth.get_data())
        if self._mm_exact:
            return raw.copy()
        return np.clip(np.rint(raw * self._mm_per_unit), 0, 65535).astype(np.uint16)

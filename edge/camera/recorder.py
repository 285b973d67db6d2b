"""Writing frames that no D455 took into a real librealsense recording.

An ``rs.software_device`` with a stereo module (Z16 depth) and an RGB camera (BGR8
colour) is wrapped by ``rs.recorder``; every pushed frame is written by librealsense
itself, so the file is what RealSense Viewer and :class:`~edge.camera.playback.PlaybackCamera`
open, intrinsics, extrinsic, depth units and timestamps included. The synthetic
camera records this way, and so the tests' recordings are real ones made here.

Facts this is shaped by (pyrealsense2 2.59): a software device cannot feed
``rs.pipeline``, so its sensors are started with a callback of our own; the context
keeps only a weak reference to it, so this object keeps its own; recording writes
ROS2 .db3 files only. librealsense compresses in a writer thread of its own; frames
pushed faster than it compresses queue up, and what is still queued when the
recorder closes is dropped. So frames are written uncompressed by default (every
frame kept, several times the size), and :meth:`SoftwareRecording.close` counts the
frames in the finished file and raises if any is missing.
"""

from __future__ import annotations

import contextlib
import logging
import threading
from collections import deque
from pathlib import Path

import numpy as np

from edge.camera.rsframes import import_rs, intrinsics_to_rs
from edge.errors import CameraError
from edge.types import Intrinsics

logger = logging.getLogger(__name__)

_IDENTITY_R = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)


class SoftwareRecording:
    """A .db3 recording written from arrays.

    Parameters
    ----------
    path : str or Path
        Output file; must end in .db3 (librealsense writes nothing else).
    colour : Intrinsics
        Colour stream intrinsics.
    fps : int
        Nominal rate of both streams.
    depth : Intrinsics, optional
        Depth stream intrinsics; default the colour's (depth already registered).
    depth_to_colour : (rotation (9,) row-major, translation (3,) metres), optional
        Extrinsic from the depth to the colour stream; default identity.
    depth_units_m : float
        Metres per depth unit; the default makes the raw Z16 values millimetres.
    name, serial : str
        What the recording says the device is.
    compress : bool
        librealsense's lossless compression: a smaller file, but only for frames pushed
        no faster than it compresses (see the module notes).
    domain : str
        The timestamps' ``rs.timestamp_domain``: "hardware_clock" (the device's clock),
        "global_time", or "system_time" (the host's, as a device without hardware
        timestamps gives).
    """

    def __init__(self, path: str | Path, colour: Intrinsics, fps: int, *, depth: Intrinsics | None = None,
                 depth_to_colour: tuple | None = None, depth_units_m: float = 0.001,
                 name: str = "Synthetic D455", serial: str = "SYNTHETIC", compress: bool = False,
                 domain: str = "hardware_clock") -> None:
        self._rs = rs = import_rs()
        self.path = Path(path)
        if self.path.suffix.lower() != ".db3":
            raise CameraError(f"librealsense records only ROS2 .db3 files; got {self.path.name!r}: "
                              "give an output path ending in .db3")
        if not self.path.parent.is_dir():
            raise CameraError(f"cannot record to {self.path}: directory {self.path.parent} does not exist")
        depth = depth or colour
        self._depth_units = float(depth_units_m)
        self._domain = getattr(rs.timestamp_domain, domain)
        self._device = dev = rs.software_device()   # our reference keeps it alive
        if dev.supports(rs.camera_info.name):
            dev.update_info(rs.camera_info.name, name)
        else:
            dev.register_info(rs.camera_info.name, name)
        dev.register_info(rs.camera_info.serial_number, serial)
        self._dsensor = dev.add_sensor("Stereo Module")
        self._csensor = dev.add_sensor("RGB Camera")
        self._dsensor.add_read_only_option(rs.option.depth_units, self._depth_units)
        self._dprof = self._dsensor.add_video_stream(
            self._stream(rs.stream.depth, 0, depth, fps, 2, rs.format.z16)).as_video_stream_profile()
        self._cprof = self._csensor.add_video_stream(
            self._stream(rs.stream.color, 1, colour, fps, 3, rs.format.bgr8)).as_video_stream_profile()
        ext = rs.extrinsics()
        rot, trans = depth_to_colour or (_IDENTITY_R, (0.0, 0.0, 0.0))
        ext.rotation, ext.translation = [float(v) for v in rot], [float(v) for v in trans]
        self._dprof.register_extrinsics_to(self._cprof, ext)
        dev.create_matcher(rs.matchers.dlr_c)
        self._shape_c = (colour.height_px, colour.width_px, 3)
        self._shape_d = (depth.height_px, depth.width_px)
        try:
            self._recorder = rs.recorder(str(self.path), dev, compress)
        except RuntimeError as e:
            raise CameraError(f"librealsense cannot record to {self.path}: {e}") from None
        self._dsensor.open(self._dprof)
        self._csensor.open(self._cprof)
        self._dsensor.start(self._on_frame)
        self._csensor.start(self._on_frame)
        # librealsense holds the pushed buffers by pointer; keep the last few alive.
        self._held: deque[np.ndarray] = deque(maxlen=16)
        self._seen = {"colour": -1, "depth": -1}
        self._arrived = threading.Condition()
        self.frames = 0
        self._open = True

    def _stream(self, kind, uid: int, intr: Intrinsics, fps: int, bpp: int, fmt):
        s = self._rs.video_stream()
        s.type, s.index, s.uid = kind, 0, uid
        s.width, s.height, s.fps, s.bpp, s.fmt = intr.width_px, intr.height_px, fps, bpp, fmt
        s.intrinsics = intrinsics_to_rs(self._rs, intr)
        return s

    def write(self, frame_number: int, t_ms: float, bgr: np.ndarray, depth_raw: np.ndarray) -> None:
        """Push one colour+depth pair, both stamped ``t_ms`` on the device clock.

        Frame numbers must increase; the call returns once librealsense has the pair.
        """
        if not self._open:
            raise CameraError("the recording is closed")
        if bgr.shape != self._shape_c or bgr.dtype != np.uint8:
            raise CameraError(f"colour must be {self._shape_c} uint8, got {bgr.shape} {bgr.dtype}")
        if depth_raw.shape != self._shape_d or depth_raw.dtype != np.uint16:
            raise CameraError(f"depth must be {self._shape_d} uint16, got {depth_raw.shape} {depth_raw.dtype}")
        rs = self._rs
        for sensor, prof, arr, bpp in ((self._dsensor, self._dprof, depth_raw, 2),
                                       (self._csensor, self._cprof, bgr, 3)):
            arr = np.ascontiguousarray(arr)
            self._held.append(arr)
            f = rs.software_video_frame()
            f.pixels, f.stride, f.bpp = arr, arr.shape[1] * bpp, bpp
            f.timestamp, f.domain, f.frame_number = float(t_ms), self._domain, int(frame_number)
            f.profile = prof
            if bpp == 2:
                f.depth_units = self._depth_units
            sensor.on_video_frame(f)
        self._wait_written(int(frame_number))
        self.frames += 1

    def _wait_written(self, frame_number: int, timeout_s: float = 10.0) -> None:
        """Block until both frames came out of the sensors, the recorder having written them.

        The sensors queue pushed frames and drop the oldest when the queue is full, and
        the recorder writes (compresses) more slowly than frames can be pushed: without
        this wait a recording silently loses frames.
        """
        with self._arrived:
            ok = self._arrived.wait_for(lambda: min(self._seen.values()) >= frame_number, timeout_s)
        if not ok:
            raise CameraError(f"librealsense did not take frame {frame_number} within {timeout_s} s "
                              f"while recording {self.path}; the disk may be full or too slow")

    def _on_frame(self, frame) -> None:
        # Called on librealsense's thread once the recorder has the frame.
        with self._arrived:
            kind = "depth" if frame.get_profile().stream_type() == self._rs.stream.depth else "colour"
            self._seen[kind] = max(self._seen[kind], frame.get_frame_number())
            self._arrived.notify_all()

    def close(self) -> None:
        """Stop the sensors and let librealsense finish the file; idempotent."""
        if not self._open:
            return
        self._open = False
        for s in (self._dsensor, self._csensor):
            s.stop()
            s.close()
        del self._recorder   # the file is complete once the recorder is gone
        self._held.clear()
        kept = frames_in(self.path)
        if kept != {"colour": self.frames, "depth": self.frames}:
            raise CameraError(f"librealsense wrote {kept} frames to {self.path} of the {self.frames} pairs "
                              "pushed: its writer fell behind; record without compression or at a lower rate")
        logger.info("recorded %d frames to %s (%d bytes)", self.frames, self.path, self.path.stat().st_size)

    def __enter__(self) -> SoftwareRecording:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def frames_in(path: Path) -> dict[str, int]:
    """Colour and depth frames in a finished .db3 recording (a rosbag2 SQLite file)."""
    import sqlite3

    counts = {"colour": 0, "depth": 0}
    with contextlib.closing(sqlite3.connect(f"file:{path}?mode=ro", uri=True)) as con:
        rows = con.execute("SELECT topics.name, COUNT(*) FROM messages JOIN topics ON topics.id = messages.topic_id "
                           "GROUP BY topics.name").fetchall()
    for topic, n in rows:
        if "/image/data" in topic:
            counts["depth" if "/Depth_" in topic else "colour"] += n
    return counts


def depth_seen_from(z_colour_mm: np.ndarray, colour: Intrinsics, depth: Intrinsics,
                    t_depth_to_colour_m: tuple[float, float, float], depth_units_m: float = 0.001) -> np.ndarray:
    """The depth image a second camera (no rotation, offset ``t``) sees of the colour camera's surfaces.

    Parameters
    ----------
    z_colour_mm : (H, W) array
        Depth registered to colour, mm, 0 = nothing.
    colour, depth : Intrinsics
        The two cameras; colour may be "none" or "brown_conrady", depth must be "none".
    t_depth_to_colour_m : (3,) float
        ``p_colour = p_depth + t``, metres (librealsense's depth-to-colour extrinsic).
    depth_units_m : float
        Metres per output unit.

    Returns
    -------
    (depth.height_px, depth.width_px) uint16
        Z in depth units, nearest surface per pixel (a z-buffer), 0 where nothing lands.

    Notes
    -----
    Lets the synthetic camera be recorded as a D455 streams: depth at its own size
    from its own viewpoint, for ``rs.align`` to register to colour on playback.
    """
    import cv2

    if depth.model != "none" or colour.model not in ("none", "brown_conrady"):
        raise CameraError(f"depth_seen_from needs a pinhole depth camera and a none/brown_conrady colour one, "
                          f"got {depth.model} and {colour.model}")
    v, u = np.nonzero(z_colour_mm > 0)
    z = z_colour_mm[v, u].astype(np.float64)
    pts = np.stack([u, v], 1).astype(np.float64).reshape(-1, 1, 2)
    dist = np.asarray(colour.coeffs if colour.model == "brown_conrady" else (0.0,) * 5, np.float64)
    xy = cv2.undistortPoints(pts, colour.K, dist).reshape(-1, 2)
    t_mm = np.asarray(t_depth_to_colour_m, np.float64) * 1000.0
    xd, yd, zd = xy[:, 0] * z - t_mm[0], xy[:, 1] * z - t_mm[1], z - t_mm[2]
    ud = np.rint(xd / zd * depth.fx_px + depth.cx_px).astype(np.int64)
    vd = np.rint(yd / zd * depth.fy_px + depth.cy_px).astype(np.int64)
    keep = (zd > 0) & (ud >= 0) & (ud < depth.width_px) & (vd >= 0) & (vd < depth.height_px)
    out = np.full((depth.height_px, depth.width_px), np.inf)
    np.minimum.at(out, (vd[keep], ud[keep]), zd[keep])
    out[~np.isfinite(out)] = 0.0
    return np.clip(np.rint(out * (0.001 / depth_units_m)), 0, 65535).astype(np.uint16)

"""Recordings made here, by librealsense itself, from the synthetic camera.

Small frames and a handful of frames each, so the directory runs in seconds; the
one full-size recording (1280x720, for the picking comparison) holds three frames.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from edge.camera.recorder import SoftwareRecording
from edge.camera.settings import CameraConfig
from edge.camera.synthetic import SyntheticCamera
from edge.types import Frame, Intrinsics

FPS = 30
T0_MS = 5000.0   # the synthetic device's clock at the first frame


@dataclass
class Recorded:
    path: Path
    frames: list[Frame]          # what the synthetic camera served, in order
    camera: SyntheticCamera      # still holds the scenes (scene_of)
    intrinsics: Intrinsics
    t_ms: list[float]            # device timestamps written


RS_REASON = "pyrealsense2 does not import here; it needs libusb-1.0 (apt-get install libusb-1.0-0)"


def record_synthetic(path: Path, cfg: CameraConfig, n: int) -> Recorded:
    pytest.importorskip("pyrealsense2", reason=RS_REASON)
    cam = SyntheticCamera(cfg, pace=False)
    cam.open()
    frames = [cam.read() for _ in range(n)]
    t_ms = [T0_MS + i * 1000.0 / cfg.fps for i in range(n)]
    with SoftwareRecording(path, cam.intrinsics, cfg.fps) as rec:
        for i, f in enumerate(frames):
            rec.write(i, t_ms[i], f.bgr, f.depth_mm)
    return Recorded(path, frames, cam, cam.intrinsics, t_ms)


@pytest.fixture(scope="session")
def small_recording(tmp_path_factory) -> Recorded:
    """Six 424x240 frames from a bank of three scenes."""
    cfg = CameraConfig(width_px=424, height_px=240, fps=FPS, synthetic_bank=3, seed=11)
    return record_synthetic(tmp_path_factory.mktemp("rec") / "small.db3", cfg, 6)


@pytest.fixture(scope="session")
def full_recording(tmp_path_factory) -> Recorded:
    """Three full-size D455 frames (the picking path is tuned to that size)."""
    cfg = CameraConfig(fps=FPS, synthetic_bank=3, seed=20)
    return record_synthetic(tmp_path_factory.mktemp("rec") / "full.db3", cfg, 3)


def write_one_stream(path: Path, kind: str, intr: Intrinsics, n: int = 3) -> None:
    """A recording of one stream only ('colour' or 'depth'), through a software device."""
    import pyrealsense2 as rs

    from edge.camera.rsframes import intrinsics_to_rs

    dev = rs.software_device()
    sensor = dev.add_sensor("RGB Camera" if kind == "colour" else "Stereo Module")
    s = rs.video_stream()
    s.type = rs.stream.color if kind == "colour" else rs.stream.depth
    s.index, s.uid, s.width, s.height, s.fps = 0, 0, intr.width_px, intr.height_px, FPS
    s.bpp, s.fmt = (3, rs.format.bgr8) if kind == "colour" else (2, rs.format.z16)
    s.intrinsics = intrinsics_to_rs(rs, intr)
    if kind == "depth":
        sensor.add_read_only_option(rs.option.depth_units, 0.001)
    prof = sensor.add_video_stream(s).as_video_stream_profile()
    rec = rs.recorder(str(path), dev)
    q = rs.frame_queue(n + 1)
    sensor.open(prof)
    sensor.start(q)
    shape = (intr.height_px, intr.width_px, 3) if kind == "colour" else (intr.height_px, intr.width_px)
    held = []
    for i in range(n):
        a = np.full(shape, 100 + i, np.uint8 if kind == "colour" else np.uint16)
        held.append(a)
        f = rs.software_video_frame()
        f.pixels, f.stride, f.bpp = a, intr.width_px * s.bpp, s.bpp
        f.timestamp, f.domain, f.frame_number, f.profile = i * 33.3, rs.timestamp_domain.hardware_clock, i, prof
        sensor.on_video_frame(f)
    sensor.stop()
    sensor.close()
    del rec


@pytest.fixture
def one_stream_writer():
    return write_one_stream

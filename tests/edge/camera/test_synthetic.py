"""The synthetic camera: pace, ring of scenes, bank, sequences; and the source table."""

from __future__ import annotations

import sys
import time

import numpy as np
import pytest

from edge.camera import SOURCES, open_camera
from edge.camera.settings import CameraConfig
from edge.camera.synthetic import RING, SyntheticCamera
from edge.errors import CameraError

pytestmark = pytest.mark.timeout(60)

SMALL = {"width_px": 424, "height_px": 240}


def test_open_camera_builds_without_opening():
    cam = open_camera(CameraConfig(source="synthetic", **SMALL))
    assert isinstance(cam, SyntheticCamera)
    with pytest.raises(CameraError, match="not open"):
        cam.read(0.5)


@pytest.mark.parametrize("source", ["realsense", "playback"])
def test_missing_runtime_is_one_clear_error_at_build(monkeypatch, source):
    monkeypatch.setitem(sys.modules, "pyrealsense2", None)   # import pyrealsense2 now fails
    with pytest.raises(CameraError, match=r"pyrealsense2 cannot be imported.*tomato-edge\[appliance\].*libusb"):
        open_camera(CameraConfig(source=source, playback_path="x.db3"))


def test_source_table_names_importable_classes():
    import importlib

    for name, entry in SOURCES.items():
        module, cls = entry.path.split(":")
        assert callable(getattr(importlib.import_module(module), cls)), name


def test_bank_cycles_scenes_with_fresh_seq_and_time():
    cfg = CameraConfig(**SMALL, fps=90, synthetic_bank=2, seed=4)
    with SyntheticCamera(cfg) as cam:
        frames = [cam.read(1.0) for _ in range(5)]
    assert [f.seq for f in frames] == [0, 1, 2, 3, 4]
    assert np.all(np.diff([f.t_capture_s for f in frames]) > 0)
    assert np.array_equal(frames[0].bgr, frames[2].bgr) and np.array_equal(frames[1].bgr, frames[3].bgr)
    assert not np.array_equal(frames[0].bgr, frames[1].bgr)
    assert cam.counters().frames == 5 and cam.timestamp_domain == "host_monotonic"
    # Shared between served frames, so nobody may draw on them in place.
    with pytest.raises(ValueError, match="read-only"):
        frames[0].bgr[0, 0] = 0


def test_never_faster_than_fps():
    fps = 20
    with SyntheticCamera(CameraConfig(**SMALL, fps=fps, synthetic_bank=1)) as cam:
        t0 = time.monotonic()
        frames = [cam.read(1.0) for _ in range(6)]
    assert frames[-1].t_capture_s - frames[0].t_capture_s >= 5 / fps - 1e-3
    assert time.monotonic() - t0 >= 5 / fps - 1e-3


def test_scene_of_keeps_the_last_ring_of_scenes():
    with SyntheticCamera(CameraConfig(**SMALL, fps=90, synthetic_bank=2)) as cam:
        frames = [cam.read(1.0) for _ in range(RING + 3)]
    assert cam.scene_of(0) is None and cam.scene_of(2) is None
    last = frames[-1]
    scene = cam.scene_of(last.seq)
    assert scene.frame.seq == last.seq and scene.frame.t_capture_s == last.t_capture_s
    assert np.array_equal(scene.frame.bgr, last.bgr)
    assert sum(cam.scene_of(f.seq) is not None for f in frames) == RING


def test_without_bank_every_frame_is_a_new_scene():
    with SyntheticCamera(CameraConfig(**SMALL, fps=90, seed=9)) as cam:
        a, b = cam.read(2.0), cam.read(2.0)
    assert not np.array_equal(cam.scene_of(a.seq).depth_true_mm, cam.scene_of(b.seq).depth_true_mm)


def test_sequence_keeps_the_scene_with_fresh_noise_and_approaches():
    cfg = CameraConfig(**SMALL, fps=90, seed=5, synthetic_bank=4, synthetic_sequence_frames=3,
                       synthetic_approach_mm_per_frame=10.0)
    with SyntheticCamera(cfg) as cam:
        frames = [cam.read(2.0) for _ in range(4)]
    scenes = [cam.scene_of(f.seq) for f in frames]
    # Frames 0-2 are one scene: the same plants, 10 mm nearer each frame, with fresh noise.
    assert scenes[0].seed == scenes[1].seed == scenes[2].seed != scenes[3].seed
    assert not np.array_equal(frames[0].depth_mm, frames[1].depth_mm)
    z = [[s.pick_xyz_cam_mm[2] for s in sc.stems if np.isfinite(s.pick_xyz_cam_mm[2])] for sc in scenes[:3]]
    assert z[0] and len(z[0]) == len(z[1]) == len(z[2])
    for z0, z1, z2 in zip(*z, strict=True):
        assert z0 - z1 == pytest.approx(10.0, abs=3.0) and z1 - z2 == pytest.approx(10.0, abs=3.0)
    surf = [sc.depth_true_mm for sc in scenes[:2]]
    both = (surf[0] > 0) & (surf[1] > 0)
    assert np.median(surf[0][both] - surf[1][both]) == pytest.approx(10.0, abs=1.0)

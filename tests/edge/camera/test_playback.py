"""Recordings of the synthetic camera, played back through librealsense's own pipeline."""

from __future__ import annotations

import shutil
import time

import numpy as np
import pytest

from edge.camera import EndOfRecording, open_camera
from edge.camera.playback import PlaybackCamera
from edge.camera.recorder import SoftwareRecording
from edge.camera.settings import CameraConfig
from edge.config import AppConfig
from edge.errors import CameraError
from edge.picking.pipeline import pick
from edge.types import Detections, PickStatus

pytest.importorskip("pyrealsense2", reason="pyrealsense2 does not import here; it needs libusb-1.0 (apt-get install libusb-1.0-0)")

pytestmark = pytest.mark.timeout(60)


def play_all(path, **cfg) -> tuple[PlaybackCamera, list]:
    cam = PlaybackCamera(CameraConfig(source="playback", playback_path=str(path), **cfg))
    frames = []
    with cam:
        with pytest.raises(EndOfRecording):
            while True:
                frames.append(cam.read(timeout_s=2.0))
    return cam, frames


def test_playback_is_pixel_exact_with_intrinsics_scale_and_times(small_recording):
    cam, got = play_all(small_recording.path)
    sent = small_recording.frames
    assert len(got) == len(sent)
    for a, b in zip(sent, got, strict=True):
        assert np.array_equal(a.bgr, b.bgr)
        assert np.array_equal(a.depth_mm, b.depth_mm)
    # librealsense keeps intrinsics as float32.
    mine, theirs = small_recording.intrinsics, got[0].intrinsics
    assert (theirs.width_px, theirs.height_px, theirs.model) == (mine.width_px, mine.height_px, mine.model)
    np.testing.assert_allclose([theirs.fx_px, theirs.fy_px, theirs.cx_px, theirs.cy_px, *theirs.coeffs],
                               [mine.fx_px, mine.fy_px, mine.cx_px, mine.cy_px, *mine.coeffs], rtol=1e-6)
    assert cam.depth_scale_m == pytest.approx(0.001, rel=1e-6)
    # Recorded device time, mapped to monotonic by one offset: the intervals are the recorded ones.
    assert np.diff([f.t_capture_s for f in got]) == pytest.approx(np.diff(small_recording.t_ms) / 1000.0, abs=1e-6)
    assert [f.seq for f in got] == list(range(len(got)))
    assert cam.timestamp_domain == "hardware_clock"
    c = cam.counters()
    assert (c.frames, c.hardware_timestamps, c.host_timestamps, c.dropped) == (len(got), len(got), 0, 0)


def test_host_timestamped_recording_is_stamped_on_arrival(small_recording, tmp_path):
    path = tmp_path / "system_time.db3"
    with SoftwareRecording(path, small_recording.intrinsics, 30, domain="system_time") as rec:
        for i, f in enumerate(small_recording.frames[:3]):
            rec.write(i, 1.7e12 + i * 33.3, f.bgr, f.depth_mm)
    cam, got = play_all(path)
    assert len(got) == 3 and cam.timestamp_domain == "host_monotonic"
    c = cam.counters()
    assert (c.host_timestamps, c.hardware_timestamps) == (3, 0)
    assert np.all(np.diff([f.t_capture_s for f in got]) >= 0)
    assert got[-1].t_capture_s <= time.monotonic()


def test_a_device_clock_that_restarts_never_runs_capture_time_backwards(small_recording, tmp_path):
    path = tmp_path / "clock_reset.db3"
    t_ms = [5000.0, 5033.3, 40.0, 73.3]        # the device's clock restarted after frame 1
    with SoftwareRecording(path, small_recording.intrinsics, 30) as rec:
        for i, t in enumerate(t_ms):
            f = small_recording.frames[i]
            rec.write(i, t, f.bgr, f.depth_mm)
    _, got = play_all(path)
    t = np.array([f.t_capture_s for f in got])
    assert len(got) == 4 and np.all(np.diff(t) >= 0)
    assert t[1] - t[0] == pytest.approx(0.0333, abs=1e-4) and t[3] - t[2] == pytest.approx(0.0333, abs=1e-4)


def test_open_camera_builds_playback_and_reads(small_recording):
    cam = open_camera(CameraConfig(source="playback", playback_path=str(small_recording.path)))
    assert isinstance(cam, PlaybackCamera)
    with pytest.raises(CameraError, match="not open"):
        cam.read(0.5)     # built, not opened
    with cam:
        assert cam.read(2.0).seq == 0


def test_reopen_starts_from_the_beginning(small_recording):
    cam = PlaybackCamera(CameraConfig(source="playback"), path=small_recording.path)
    with cam:
        first = cam.read(2.0)
    with cam:
        again = cam.read(2.0)
    assert np.array_equal(first.bgr, again.bgr)
    assert again.seq == 1    # seq is never reused


def test_playback_picks_what_the_live_frames_pick(full_recording):
    cfg = AppConfig()
    _, played = play_all(full_recording.path)
    assert len(played) == len(full_recording.frames)
    ok = 0
    for live, back in zip(full_recording.frames, played, strict=True):
        scene = full_recording.camera.scene_of(live.seq)
        boxes = Detections.from_boxes([s.box_xyxy_px for s in scene.labelled])
        a, b = pick(live, boxes, cfg.picking, cfg.geometry), pick(back, boxes, cfg.picking, cfg.geometry)
        assert [r.status for r in a] == [r.status for r in b]
        for ra, rb in zip(a, b, strict=True):
            assert ra.uv_px == rb.uv_px
            if ra.status is PickStatus.OK:
                ok += 1
                assert ra.xyz_cam_mm == pytest.approx(rb.xyz_cam_mm, abs=1e-6)
    assert ok >= 1   # the comparison covered measured points, not only failures


def test_filters_run_on_playback_and_frames_stay_aligned_to_colour(small_recording):
    _, plain = play_all(small_recording.path)
    _, filled = play_all(small_recording.path, hole_filling="nearest_from_around")
    _, decimated = play_all(small_recording.path, filter_decimation=2, filter_disparity=True,
                            filter_spatial=True, filter_temporal=True)
    zeros = sum(int((f.depth_mm == 0).sum()) for f in plain)
    assert zeros > 0
    assert sum(int((f.depth_mm == 0).sum()) for f in filled) < zeros
    for f in decimated:
        assert f.depth_mm.shape == f.bgr.shape[:2] == (240, 424)
        assert np.count_nonzero(f.depth_mm) > 0
    # Colour is never touched by the depth chain.
    assert all(np.array_equal(a.bgr, b.bgr) for a, b in zip(plain, decimated, strict=True))


def test_filter_chain_follows_intels_order_and_is_off_by_default():
    import pyrealsense2 as rs

    from edge.camera.rsframes import build_filters

    assert build_filters(rs, CameraConfig()) == []
    every = CameraConfig(filter_decimation=3, filter_disparity=True, filter_spatial=True, filter_temporal=True,
                         hole_filling="fill_from_left", spatial_magnitude=4, temporal_alpha=0.2)
    chain = build_filters(rs, every)
    assert [n for n, _ in chain] == ["decimation", "depth_to_disparity", "spatial", "temporal",
                                     "disparity_to_depth", "hole_filling"]
    f = dict(chain)
    assert f["decimation"].get_option(rs.option.filter_magnitude) == 3
    assert f["spatial"].get_option(rs.option.filter_magnitude) == 4
    assert f["temporal"].get_option(rs.option.filter_smooth_alpha) == pytest.approx(0.2)
    assert f["hole_filling"].get_option(rs.option.holes_fill) == 0


def test_real_time_playback_keeps_order(small_recording):
    _, got = play_all(small_recording.path, playback_real_time=True)
    assert 0 < len(got) <= len(small_recording.frames)
    assert np.all(np.diff([f.t_capture_s for f in got]) > 0)


# -- bad input ---------------------------------------------------------------------------------
def _truncated(src, dst):
    data = src.read_bytes()
    dst.write_bytes(data[: len(data) // 3])


@pytest.mark.parametrize(("make", "name", "match"), [
    # an empty file: a recording interrupted before it wrote anything
    (lambda src, dst: dst.write_bytes(b""), "empty.db3", "empty"),
    # a file cut short
    (_truncated, "cut.db3", "truncated, damaged or not a recording"),
    # not a recording at all, with the right suffix
    (lambda src, dst: dst.write_bytes(b"colour,depth\n1,2\n" * 50), "notes.db3", "not a"),
    # a ROS1 .bag name on a text file
    (lambda src, dst: dst.write_text("hello"), "old.bag", "not a"),
    # a wrong suffix
    (lambda src, dst: shutil.copy(src, dst), "copy.mp4", "suffix"),
    # no file
    (lambda src, dst: None, "absent.db3", "does not exist"),
])
def test_bad_files_are_clear_errors(small_recording, tmp_path, make, name, match):
    dst = tmp_path / name
    make(small_recording.path, dst)
    cam = PlaybackCamera(CameraConfig(source="playback"), path=dst)
    with pytest.raises(CameraError, match=match):
        cam.open()


def test_unset_path_says_which_key():
    with pytest.raises(CameraError, match="playback_path is unset"):
        PlaybackCamera(CameraConfig(source="playback")).open()


@pytest.mark.parametrize(("kind", "missing"), [("colour", "depth"), ("depth", "colour")])
def test_recording_without_a_stream_names_what_it_has(small_recording, one_stream_writer, tmp_path,
                                                      kind, missing):
    path = tmp_path / f"only_{kind}.db3"
    one_stream_writer(path, kind, small_recording.intrinsics)
    cam = PlaybackCamera(CameraConfig(source="playback"), path=path)
    with pytest.raises(CameraError, match=f"no {missing} stream"):
        cam.open()

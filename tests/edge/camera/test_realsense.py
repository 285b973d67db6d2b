"""The live D455's device choice, modes, options and reconnects, against a fake device list.

The fake stands only where the hardware would: ``rs.context`` lists the devices the
test says are attached, and ``rs.pipeline`` on one of them plays a real recording
made here through librealsense, so frames, profiles and the depth sensor are real.
"""

from __future__ import annotations

import logging
import time

import pytest

from edge.camera.realsense import RealSenseCamera
from edge.camera.settings import CameraConfig
from edge.errors import CameraError

rs = pytest.importorskip("pyrealsense2", reason="pyrealsense2 does not import here; it needs libusb-1.0 (apt-get install libusb-1.0-0)")

pytestmark = pytest.mark.timeout(60)


class FakeRS:
    """pyrealsense2 with a device list the test controls."""

    def __init__(self, recording, serials):
        self.recording = str(recording)
        self.attached = list(serials)
        self.starts = 0
        self.options: dict[tuple[str, str], float] = {}

    def __getattr__(self, name):
        return getattr(rs, name)

    def context(self):
        return _Context(self)

    def config(self):
        return _Config()

    def pipeline(self, ctx=None):
        return _Pipeline(self)


class _Device:
    def __init__(self, fake, serial):
        self.fake, self.serial = fake, serial

    def get_info(self, info):
        return self.serial if info == rs.camera_info.serial_number else "Intel RealSense D455"

    def query_sensors(self):
        return rs.context().load_device(self.fake.recording).query_sensors()


class _Context:
    def __init__(self, fake):
        self.fake = fake

    def query_devices(self):
        return [_Device(self.fake, s) for s in self.fake.attached]


class _Config:
    def __init__(self):
        self.real, self.serial = rs.config(), None

    def enable_device(self, serial):
        self.serial = serial

    def enable_stream(self, *a):
        self.real.enable_stream(*a)

    def enable_record_to_file(self, path):
        raise AssertionError("not used here")


class _Sensor:
    """A sensor handle: options are recorded; the depth scale is the recording's."""

    def __init__(self, fake, name, real):
        self.fake, self.name, self.real = fake, name, real

    def supports(self, option):
        return True

    def set_option(self, option, value):
        self.fake.options[(self.name, option.name)] = value

    def get_info(self, info):
        return self.name

    def get_depth_scale(self):
        return self.real.get_depth_scale()


class _Handle:
    def __init__(self, fake, real):
        self.fake, self.real = fake, real

    def first_depth_sensor(self):
        return _Sensor(self.fake, "Stereo Module", self.real.first_depth_sensor())

    def first_color_sensor(self):
        return _Sensor(self.fake, "RGB Camera", None)


class _Profile:
    def __init__(self, fake, real):
        self.fake, self.real = fake, real

    def get_stream(self, kind):
        return self.real.get_stream(kind)

    def get_streams(self):
        return self.real.get_streams()

    def get_device(self):
        return _Handle(self.fake, self.real.get_device())


class _Pipeline:
    def __init__(self, fake):
        self.fake, self.real, self.serial = fake, rs.pipeline(), None

    def start(self, cfg):
        self.fake.starts += 1
        if cfg.serial not in self.fake.attached:
            raise RuntimeError("No device connected")
        cfg.real.enable_device_from_file(self.fake.recording, repeat_playback=True)
        cfg.real.resolve(rs.pipeline_wrapper(self.real)).get_device().as_playback().set_real_time(False)
        profile = self.real.start(cfg.real)
        self.serial = cfg.serial
        return _Profile(self.fake, profile)

    def wait_for_frames(self, timeout_ms):
        if self.serial not in self.fake.attached:
            raise RuntimeError(f"Frame didn't arrive within {timeout_ms}")
        return self.real.wait_for_frames(timeout_ms)

    def stop(self):
        self.real.stop()


def camera(fake, **kw) -> RealSenseCamera:
    cfg = CameraConfig(source="realsense", width_px=424, height_px=240, depth_width_px=424,
                       depth_height_px=240, fps=30, open_timeout_s=10.0, **kw)
    return RealSenseCamera(cfg, rs=fake)


def test_first_device_is_taken_and_frames_come(small_recording):
    fake = FakeRS(small_recording.path, ["111", "222"])
    with camera(fake) as cam:
        frames = [cam.read(2.0) for _ in range(3)]
    assert [f.seq for f in frames] == [0, 1, 2]
    assert frames[0].depth_mm.shape == (240, 424)
    assert cam.timestamp_domain == "hardware_clock"
    assert cam.counters().frames == 3 and cam.counters().hardware_timestamps == 3


def test_absent_serial_lists_what_is_attached(small_recording):
    fake = FakeRS(small_recording.path, ["111", "222"])
    with pytest.raises(CameraError, match=r"serial 999 .*found 111 \(Intel RealSense D455\), 222"):
        camera(fake, serial="999").open()


def test_no_device_at_all(small_recording):
    with pytest.raises(CameraError, match="no RealSense device is attached"):
        camera(FakeRS(small_recording.path, [])).open()


def test_a_mode_the_device_lacks_lists_the_modes_it_has(small_recording):
    fake = FakeRS(small_recording.path, ["111"])
    cam = RealSenseCamera(CameraConfig(source="realsense", width_px=640, height_px=480, fps=30), rs=fake)
    with pytest.raises(CameraError, match=r"cannot stream colour 640x480@30.*offers: colour 424x240@30 bgr8"):
        cam.open()


def test_sensor_options_are_set(small_recording):
    fake = FakeRS(small_recording.path, ["111"])
    with camera(fake, visual_preset="high_accuracy", auto_exposure=False, exposure_us=8500,
                laser_power_mw=150.0, emitter_enabled=False, colour_auto_exposure=False,
                colour_exposure_100us=156):
        pass
    assert fake.options == {
        ("Stereo Module", "visual_preset"): float(rs.rs400_visual_preset.high_accuracy),
        ("Stereo Module", "enable_auto_exposure"): 0.0,
        ("Stereo Module", "exposure"): 8500.0,
        ("Stereo Module", "laser_power"): 150.0,
        ("Stereo Module", "emitter_enabled"): 0.0,
        ("RGB Camera", "enable_auto_exposure"): 0.0,
        ("RGB Camera", "exposure"): 156.0,
    }


def test_unplugged_camera_reconnects_with_back_off(small_recording, caplog):
    caplog.set_level(logging.DEBUG, logger="edge.camera.realsense")
    fake = FakeRS(small_recording.path, ["111"])
    with camera(fake, reconnect_backoff_s=0.05, reconnect_backoff_max_s=0.2) as cam:
        cam.read(2.0)
        fake.attached = []                      # unplugged
        with pytest.raises(CameraError, match="disconnected"):
            cam.read(0.5)
        t0, failures = time.monotonic(), 0
        while time.monotonic() - t0 < 1.0:      # a loop reading a lost camera for a second
            t_read = time.monotonic()
            with pytest.raises(CameraError, match="disconnected"):
                cam.read(0.1)
            assert time.monotonic() - t_read < 0.5     # each read gives up within its timeout
            failures += 1
        attempts = sum("reconnect failed" in r.getMessage() for r in caplog.records)
        # Back-off: a handful of attempts in that second (0.05, 0.1, 0.2, 0.2, ...), never a spin.
        assert 3 <= attempts <= 8, attempts
        assert cam.counters().reconnects == 0
        fake.attached = ["111"]                 # plugged back in
        frame = None
        for _ in range(10):
            try:
                frame = cam.read(0.5)
                break
            except CameraError:
                continue
        assert frame is not None
        assert cam.counters().reconnects == 1
        cam.read(1.0)
    warnings = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING]
    # Logged once per change of state, not once per attempt.
    assert sum("lost" in m for m in warnings) == 1
    assert sum("reconnected" in m for m in warnings) == 1
    assert failures >= 5

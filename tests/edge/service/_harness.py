"""Builds the appliance from real parts for the service tests, and runs it in a thread.

The parts are the ones ``tomato-edge run`` builds (the synthetic camera, the shipped
detector or the true boxes, the picking path, a real link); a test that injects a
fault wraps one of them (:class:`StallingCamera`, :class:`HangingDetector`).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from edge.camera import open_camera
from edge.config import AppConfig, parse_config
from edge.detect.registry import build_detector
from edge.errors import CameraError
from edge.picking.pipeline import pick
from edge.service.loop import Appliance
from edge.types import Detections
from firmware_link.api import open_link

FAST_LINK = dict(heartbeat_period_s=0.05, link_down_timeout_s=0.5, retry_timeout_s=0.05,
                 reconnect_backoff_min_s=0.05, reconnect_backoff_max_s=0.2, targets_max_age_s=1.0)


def config(*, backend: str = "oracle", link: dict | None = None, camera: dict | None = None,
           service: dict | None = None, tracking: dict | None = None) -> AppConfig:
    """A config for the tests: synthetic camera in bank mode (a new scene each frame, so
    tracking is off: each frame's own points), short deadlines."""
    return parse_config({
        "tracking": {"mode": "off", **(tracking or {})},
        "camera": {"source": "synthetic", "fps": 15, "synthetic_bank": 6, "seed": 100, **(camera or {})},
        "detector": {"backend": backend},
        "link": {"protocol": "none", **(link or {})},
        "service": {"frame_age_deadline_s": 0.5, "stage_deadline_s": 1.0, "camera_timeout_s": 0.2,
                    **(service or {})},
    })


class StallingCamera:
    """A real camera whose reads time out while ``stalled`` is set, as a stalled USB camera's do."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.stalled = threading.Event()

    def read(self, timeout_s: float = 1.0):
        if self.stalled.is_set():
            time.sleep(timeout_s)
            raise CameraError(f"no frame within {timeout_s} s (stalled)")
        return self.inner.read(timeout_s)

    def __getattr__(self, name):
        return getattr(self.inner, name)


class HangingDetector:
    """A real detector that blocks inside ``detect`` while ``hang`` is set."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.hang = threading.Event()
        self.release = threading.Event()

    def detect(self, bgr):
        if self.hang.is_set():
            self.release.wait(30)
        return self.inner.detect(bgr)


def build(cfg: AppConfig, *, wrap_camera: Callable | None = None, wrap_detector: Callable | None = None,
          notifier=None, on_frame=None) -> Appliance:
    """The appliance over real parts, the camera opened; ``run`` it (or use :class:`Running`)."""
    camera = open_camera(cfg.camera)
    holder: list[Appliance] = []

    def truth() -> Detections:
        scene = camera.scene_of(holder[0].current_frame.seq)
        return Detections.from_boxes([s.box_xyxy_px for s in scene.labelled] if scene else [])

    detector = build_detector(cfg.detector, ground_truth=truth)
    camera.open()
    app = Appliance(cfg, camera=wrap_camera(camera) if wrap_camera else camera,
                    detector=wrap_detector(detector) if wrap_detector else detector,
                    link=open_link(cfg.link), notifier=notifier, on_frame=on_frame,
                    pick_fn=lambda frame, dets: pick(frame, dets, cfg.picking, cfg.geometry))
    holder.append(app)
    return app


class Running:
    """Runs ``app.run`` in a thread for a ``with`` block, and stops it at the end."""

    def __init__(self, app: Appliance, max_frames: int | None = None) -> None:
        self.app = app
        self.thread = threading.Thread(target=app.run, args=(max_frames,), name="appliance")

    def __enter__(self) -> Appliance:
        self.thread.start()
        return self.app

    def __exit__(self, *exc: object) -> None:
        self.app.request_stop("test done")
        self.thread.join(10)
        assert not self.thread.is_alive(), "the appliance did not stop within 10 s"


def wait_until(pred: Callable[[], bool], timeout_s: float = 10.0, what: str = "condition") -> float:
    """Poll ``pred``; return the time it became true; raise AssertionError on timeout."""
    deadline = time.monotonic() + timeout_s
    while not pred():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
        time.sleep(0.01)
    return time.monotonic()

"""The capture thread: reads the camera, keeps only the latest frame, recovers losses.

It owns the camera. A read that fails (timeout, disconnect) is reported to
:class:`~edge.service.health.Health`, the camera is closed and reopened with a
doubling back-off, and the thread beats all the while, so the watchdog only sees it
hung if a read itself never returns. The end of a recording ends the thread and
says so, which is not a fault.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable

from edge.camera.protocol import Camera, EndOfRecording
from edge.errors import CameraError
from edge.service.health import Health
from edge.service.slot import LatestSlot
from edge.types import Frame

logger = logging.getLogger(__name__)


class CaptureThread:
    """Runs ``camera.read`` in its own thread and puts (frame, arrival time) in ``slot``."""

    def __init__(self, camera: Camera, slot: LatestSlot[tuple[Frame, float]], health: Health, *,
                 timeout_s: float, backoff_s: tuple[float, float], open_timeout_s: float,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.camera = camera
        self.slot = slot
        self.health = health
        self.timeout_s = timeout_s
        self.backoff_s = backoff_s
        self.open_timeout_s = open_timeout_s
        self.clock = clock
        self.ended = threading.Event()        # the source has no more frames
        self.reopens = 0
        self.read_errors = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="capture")
        self._is_open = True                  # the loop opens the camera before start()

    def start(self) -> None:
        self._thread.start()

    def stop(self, timeout_s: float = 2.0) -> None:
        """Stop reading and close the camera; waits for the thread up to ``timeout_s``."""
        self._stop.set()
        self.slot.close()            # a lossless put waiting for the reader returns
        self._thread.join(timeout_s)
        if self._thread.is_alive():
            logger.error("capture: thread did not stop within %.1f s", timeout_s)
        self.camera.close()

    def _run(self) -> None:
        failing = False
        wait_s = self.backoff_s[0]
        while not self._stop.is_set():
            self.health.beat("capture", self.clock())
            try:
                if not self._is_open:
                    self.health.beat("capture", self.clock(), allow_s=self.open_timeout_s)
                    self.camera.open()
                    self._is_open = True
                    self.reopens += 1
                frame = self.camera.read(self.timeout_s)
            except CameraError as exc:
                if isinstance(exc, EndOfRecording):
                    logger.info("capture: end of recording")
                    self.health.source_ended()
                    self.ended.set()
                    return
                self.read_errors += 1
                if not failing:
                    logger.error("capture: camera failed (%s); reopening with back-off", exc)
                    failing = True
                self.health.camera_failed(str(exc))
                self._close_quietly()
                self.health.beat("capture", self.clock(), allow_s=wait_s)
                self._stop.wait(wait_s)
                wait_s = min(2 * wait_s, self.backoff_s[1])
                continue
            if failing:
                logger.info("capture: frames are back")
                failing, wait_s = False, self.backoff_s[0]
            t_arrived = self.clock()
            self.health.frame_arrived(t_arrived)
            self.slot.put((frame, t_arrived))
            if self.slot.lossless:
                # The put waited for the loop: the camera was ready, the loop was busy.
                self.health.frame_arrived(self.clock())

    def _close_quietly(self) -> None:
        try:
            self.camera.close()
        except CameraError as exc:
            logger.debug("capture: close after failure: %s", exc)
        self._is_open = False

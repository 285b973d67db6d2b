"""The synthetic D455: edge.sim scenes served as frames, with their ground truth kept.

It is the ``--demo`` source and what tests and evaluation run on. Frames come at
``camera.fps`` at most (it sleeps to keep the rate, never runs faster); the scene
of each of the last :data:`RING` frames is kept for :meth:`SyntheticCamera.scene_of`,
so an evaluation or the oracle detector can look up the truth of the frame it got.

The frames form one stream, frame ``i`` of which is:

* without sequences, the scene of seed ``camera.seed + i``;
* with ``synthetic_sequence_frames: N``, frame ``i % N`` of the scene of seed
  ``camera.seed + i // N``: the same plants with fresh depth noise, drop-outs and
  colour noise per frame, the camera ``synthetic_approach_mm_per_frame`` nearer each
  frame, the truth moving with it.

Rendering a scene costs far more than a frame period, so ``synthetic_bank: K``
renders the first K frames of that stream at open() and cycles them; every served
frame still gets its own seq and ``t_capture_s``. Frames served from the bank share
their arrays, so those arrays are read-only: a stage that drew on a frame in place
would otherwise change every later frame cut from the same scene.
"""

from __future__ import annotations

import logging
import time
from collections import OrderedDict
from dataclasses import replace

from edge.camera.protocol import CameraCounters, OpensAsContext
from edge.camera.settings import CameraConfig
from edge.errors import CameraError
from edge.sim.camera_model import D455_COLOUR_1280x720
from edge.sim.scene import Scene, SceneOptions, render_scene
from edge.types import Frame, Intrinsics

logger = logging.getLogger(__name__)

RING = 16   # scenes kept for scene_of: enough for a loop a few frames behind the camera


def scaled_intrinsics(width_px: int, height_px: int, base: Intrinsics = D455_COLOUR_1280x720) -> Intrinsics:
    """The D455 colour intrinsics scaled to another image size (as the sensor's binning does)."""
    sx, sy = width_px / base.width_px, height_px / base.height_px
    if (width_px, height_px) == (base.width_px, base.height_px):
        return base
    return replace(base, width_px=width_px, height_px=height_px, fx_px=base.fx_px * sx, fy_px=base.fy_px * sy,
                   cx_px=(base.cx_px + 0.5) * sx - 0.5, cy_px=(base.cy_px + 0.5) * sy - 0.5)


def _read_only(scene: Scene) -> Scene:
    for a in (scene.frame.bgr, scene.frame.depth_mm, scene.depth_true_mm, *(t.mask for t in scene.stems)):
        a.flags.writeable = False
    return scene


class SyntheticCamera(OpensAsContext):
    """Synthetic RGB-D frames with ground truth, behind the :class:`~edge.camera.protocol.Camera` protocol.

    Parameters
    ----------
    cfg : CameraConfig
        ``width_px``, ``height_px``, ``fps``, ``seed`` and the ``synthetic_*`` fields.
    options : SceneOptions, optional
        Scene switches; their intrinsics are replaced by the configured size's.
    pace : bool
        Keep to ``cfg.fps`` (the default). The recorder turns it off, since its
        timestamps are set from the frame index and not from the clock.
    """

    timestamp_domain = "host_monotonic"

    def __init__(self, cfg: CameraConfig, options: SceneOptions | None = None, *, pace: bool = True) -> None:
        self._cfg = cfg
        self._intr = scaled_intrinsics(cfg.width_px, cfg.height_px)
        self._opts = replace(options or SceneOptions(), intrinsics=self._intr)
        self._pace = pace
        self._period_s = 1.0 / cfg.fps
        self._bank: list[Scene] = []
        self._ring: OrderedDict[int, Scene] = OrderedDict()
        self._index = 0          # position in the frame stream
        self._seq = 0            # seq of the next frame served; never reused, reopens included
        self._next_due_s = 0.0
        self._open = False
        self._frames = 0

    @property
    def intrinsics(self) -> Intrinsics:
        return self._intr

    def render(self, index: int) -> Scene:
        """Frame ``index`` of the stream (see the module notes), rendered now."""
        n = self._cfg.synthetic_sequence_frames
        if n <= 0:
            return render_scene(self._cfg.seed + index, self._opts)
        scene_no, k = divmod(index, n)
        return render_scene(self._cfg.seed + scene_no, self._opts, noise_seed=k,
                            camera_offset_mm=(0.0, 0.0, k * self._cfg.synthetic_approach_mm_per_frame))

    def open(self) -> None:
        if self._open:
            return
        k = self._cfg.synthetic_bank
        if k and not self._bank:
            t0 = time.perf_counter()
            self._bank = [_read_only(self.render(i)) for i in range(k)]
            logger.info("synthetic camera: %d scenes rendered for the bank in %.1f s", k, time.perf_counter() - t0)
        self._next_due_s = time.monotonic()
        self._open = True

    def close(self) -> None:
        self._open = False

    def read(self, timeout_s: float = 1.0) -> Frame:
        """The next frame, no sooner than one period after the last one.

        A frame whose rendering outlasts ``timeout_s`` (no bank, a slow machine) is
        still returned, late, rather than thrown away; only waiting for the pace can
        raise CameraError.
        """
        if not self._open:
            raise CameraError("the synthetic camera is not open; call open() first")
        if self._pace:
            wait_s = self._next_due_s - time.monotonic()
            if wait_s > timeout_s:
                time.sleep(timeout_s)
                raise CameraError(f"no synthetic frame within {timeout_s} s: camera.fps is {self._cfg.fps}; "
                                  "read with a timeout longer than one frame period")
            if wait_s > 0:
                time.sleep(wait_s)
        scene = self._bank[self._index % len(self._bank)] if self._bank else self.render(self._index)
        self._index += 1
        now = time.monotonic()
        # The next frame is due one period after this one was due; once behind by a
        # whole period, one period after now, so a late frame is never followed by a burst.
        due = self._next_due_s + self._period_s
        self._next_due_s = due if due > now else now + self._period_s
        frame = replace(scene.frame, seq=self._seq, t_capture_s=now)
        self._remember(replace(scene, frame=frame))
        self._seq += 1
        self._frames += 1
        return frame

    def _remember(self, scene: Scene) -> None:
        self._ring[scene.frame.seq] = scene
        while len(self._ring) > RING:
            self._ring.popitem(last=False)

    def scene_of(self, seq: int) -> Scene | None:
        """The scene (with the frame as served) of frame ``seq``; None once it left the ring."""
        return self._ring.get(seq)

    def counters(self) -> CameraCounters:
        return CameraCounters(frames=self._frames, host_timestamps=self._frames)

"""A librealsense recording (.db3 or .bag) played as a camera, through librealsense's own pipeline.

The file is opened with ``rs.config.enable_device_from_file`` and its framesets take
the live camera's path (:class:`edge.camera.rsframes.FrameAssembler`: the same
filters, alignment, millimetres and timestamps), so what the loop sees from a
recording is what it saw in the field. Real time off (``camera.playback_real_time``,
the default) hands over every frame in order at whatever pace the reader keeps,
for tests and evaluation; on, librealsense plays at the recorded pace and frames
not read in time are lost (counted as dropped), to reproduce field timing. With real
time off, ``t_capture_s`` keeps the recorded intervals and so may run ahead of the
host's clock.

The pipeline's syncer hands out a frameset whenever either stream has a new frame,
pairing it with the other stream's last one; only sets in which both colour and
depth are newer than the last pair served are passed on, so each recorded pair is
served once and in order. The end of the
file raises :class:`~edge.camera.protocol.EndOfRecording`.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

from edge.camera.protocol import CameraCounters, EndOfRecording, OpensAsContext
from edge.camera.rsframes import FrameAssembler, import_rs
from edge.camera.settings import CameraConfig
from edge.errors import CameraError
from edge.types import Frame, Intrinsics

logger = logging.getLogger(__name__)

SUFFIXES = (".db3", ".bag")
_POLL_S = 0.05   # slice of a read's wait, so the end of the file is seen soon after the last frame


def check_recording_path(path: str | Path | None) -> Path:
    """The recording's path if it can be a recording at all; CameraError saying why not."""
    if path is None:
        raise CameraError("camera.source is playback but camera.playback_path is unset; "
                          "set it to a recording made by `tomato-edge record`")
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise CameraError(f"{p} is not a librealsense recording (suffix {p.suffix!r}); "
                          f"give a {' or '.join(SUFFIXES)} file")
    if not p.is_file():
        raise CameraError(f"recording {p} does not exist; check camera.playback_path")
    if p.stat().st_size == 0:
        raise CameraError(f"recording {p} is empty (0 bytes): the recording was interrupted before "
                          "it wrote anything; record it again")
    return p


class PlaybackCamera(OpensAsContext):
    """Frames from a recording, behind the :class:`~edge.camera.protocol.Camera` protocol.

    Parameters
    ----------
    cfg : CameraConfig
        ``playback_path``, ``playback_real_time`` and the filters.
    path : str or Path, optional
        Overrides ``cfg.playback_path``.
    """

    def __init__(self, cfg: CameraConfig, *, path: str | Path | None = None) -> None:
        self._cfg = cfg
        self._path = Path(path) if path is not None else (Path(cfg.playback_path) if cfg.playback_path else None)
        self._rs = import_rs()
        self._pipe = None
        self._playback = None
        self._asm: FrameAssembler | None = None
        self._last_pair: tuple[int, int] = (-1, -1)
        self._paused = False
        self._seq = 0
        self._domain = "host_monotonic"
        self._n = {"frames": 0, "timeouts": 0, "dropped": 0, "hardware": 0, "host": 0}

    @property
    def intrinsics(self) -> Intrinsics:
        if self._asm is None:
            raise CameraError("a recording's intrinsics are known once it is open; call open() first")
        return self._asm.intrinsics

    @property
    def depth_scale_m(self) -> float:
        if self._asm is None:
            raise CameraError("a recording's depth scale is known once it is open; call open() first")
        return self._asm.depth_scale_m

    @property
    def timestamp_domain(self) -> str:
        return self._domain

    def open(self) -> None:
        if self._pipe is not None:
            return
        rs = self._rs
        path = check_recording_path(self._path)
        rcfg = rs.config()
        rcfg.enable_device_from_file(str(path), repeat_playback=False)
        pipe = rs.pipeline()
        try:
            # Real time is set, and the playback paused, on the resolved device before the
            # pipeline starts it: frames played before the first read are otherwise lost.
            playback = rcfg.resolve(rs.pipeline_wrapper(pipe)).get_device().as_playback()
            playback.set_real_time(self._cfg.playback_real_time)
            playback.pause()
            profile = pipe.start(rcfg)
        except RuntimeError as e:
            raise CameraError(f"librealsense cannot play {path} ({e}); it is truncated, damaged or not a "
                              "recording: record it again with `tomato-edge record`") from None
        try:
            playback = profile.get_device().as_playback()
            self._asm = FrameAssembler(rs, self._cfg, profile, f"recording {path}")
        except (RuntimeError, CameraError) as e:
            pipe.stop()
            if isinstance(e, CameraError):
                raise
            raise CameraError(f"recording {path} opened but cannot be played ({e})") from None
        self._pipe, self._playback = pipe, playback
        self._last_pair = (-1, -1)
        self._paused = True
        logger.info("playing %s (real time %s)", path, "on" if self._cfg.playback_real_time else "off")

    def close(self) -> None:
        if self._pipe is not None:
            self._pipe.stop()
        self._pipe = self._playback = None

    def counters(self) -> CameraCounters:
        return CameraCounters.of(self._n)

    def read(self, timeout_s: float = 1.0) -> Frame:
        """The next recorded colour+depth pair; EndOfRecording after the last one."""
        if self._pipe is None:
            raise CameraError("the recording is not open; call open() first")
        if self._paused:
            self._playback.resume()   # the recording starts with the first read
            self._paused = False
        frameset = self._next_pair(time.monotonic() + timeout_s, timeout_s)
        frame, self._domain = self._asm.assemble(frameset, self._seq)
        self._seq += 1
        self._n["frames"] += 1
        self._n["host" if self._domain == "host_monotonic" else "hardware"] += 1
        return frame

    def _next_pair(self, deadline: float, timeout_s: float):
        while True:
            left_s = deadline - time.monotonic()
            if left_s <= 0:
                self._n["timeouts"] += 1
                raise CameraError(f"no frame from recording {self._path} within {timeout_s} s; "
                                  "the file may be damaged after this point")
            ok, fs = self._pipe.try_wait_for_frames(max(int(min(left_s, _POLL_S) * 1000), 1))
            if not ok:
                if self._playback.current_status() == self._rs.playback_status.stopped:
                    raise EndOfRecording(f"end of recording {self._path} after {self._n['frames']} frames")
                continue
            colour, depth = fs.get_color_frame(), fs.get_depth_frame()
            if not colour or not depth:
                continue   # the syncer's first set may hold one stream only
            pair = (colour.get_frame_number(), depth.get_frame_number())
            last = self._last_pair
            if pair[0] <= last[0] or pair[1] <= last[1]:
                continue   # one stream's frame again, paired with the other's next one
            if last[0] >= 0 and pair[0] > last[0] + 1:
                self._n["dropped"] += pair[0] - last[0] - 1
            self._last_pair = pair
            return fs

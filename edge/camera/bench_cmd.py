"""``tomato-edge bench camera``: frames per second of each source, and what alignment and each filter cost.

No camera is attached where this is built, so the live path is measured on a
recording laid out as a D455 streams (colour 1280x720, depth 848x480 from a
viewpoint 59 mm to the side, 30 fps), made here from synthetic scenes through a
software device: librealsense plays it, aligns it and filters it exactly as it
would the camera's frames. Measured:

* ``synthetic_fps``: the synthetic camera rendering every frame;
* ``synthetic_bank_fps``: the synthetic camera cycling a bank (unpaced capacity);
* ``playback_fps``: PlaybackCamera with real time off (filters off, alignment on);
* ``align_ms`` and ``filter_ms``: median CPU time per frame of ``rs.align`` and of
  each filter of the chain, in chain order, at that layout;
* ``recording_bytes``: the size of a 10 s recording at that layout, as the software
  recorder writes it (uncompressed), and ``compressed_mb_per_frame`` with
  librealsense's compression (what a live recording uses).

Progress and logs go to stderr; the last line on stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import logging
import tempfile
import time
from pathlib import Path

import numpy as np

from edge.camera.settings import CameraConfig

logger = logging.getLogger(__name__)

D455_DEPTH_T_M = (0.059, 0.0, 0.0)   # depth origin to colour sensor, of the order of a D455's


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--frames", type=int, default=30, help="frames per measurement (default 30)")
    p.add_argument("--record-seconds", type=float, default=10.0,
                   help="length of the recording whose size is reported (default 10)")
    p.add_argument("--json", action="store_true", help="print only the JSON line on stdout")


def _d455_depth_intrinsics(width_px: int, height_px: int):
    """Pinhole depth intrinsics of the order of a D455's (focal length near 425 px at 848x480)."""
    from edge.types import Intrinsics

    sx, sy = width_px / 848.0, height_px / 480.0
    return Intrinsics(width_px, height_px, 425.0 * sx, 425.0 * sy, 424.5 * sx - 0.5, 240.5 * sy - 0.5,
                      (0.0,) * 5, "none")


def _fps(read, n: int) -> float:
    read()   # the first read may carry one-off set-up
    t0 = time.perf_counter()
    for _ in range(n):
        read()
    return n / (time.perf_counter() - t0)


def make_d455_recording(path: Path, cfg: CameraConfig, n_frames: int, bank: int = 4, *, compress: bool = False) -> int:
    """A recording laid out as a D455 streams, from a bank of synthetic scenes; returns its size."""
    from edge.camera.recorder import SoftwareRecording, depth_seen_from
    from edge.camera.synthetic import SyntheticCamera

    cam = SyntheticCamera(cfg.model_copy(update={"synthetic_bank": bank}), pace=False)
    depth_intr = _d455_depth_intrinsics(cfg.depth_width_px, cfg.depth_height_px)
    with cam:
        pairs = []
        for _ in range(bank):
            f = cam.read()
            pairs.append((f.bgr, depth_seen_from(f.depth_mm, cam.intrinsics, depth_intr, D455_DEPTH_T_M)))
    ext = ((1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0), D455_DEPTH_T_M)
    with SoftwareRecording(path, cam.intrinsics, cfg.fps, depth=depth_intr, depth_to_colour=ext,
                           serial="SYNTHETIC-BENCH", compress=compress) as rec:
        for i in range(n_frames):
            bgr, depth = pairs[i % bank]
            rec.write(i, i * 1000.0 / cfg.fps, bgr, depth)
    return path.stat().st_size


def source_fps(cfg: CameraConfig, recording: Path, n: int) -> dict:
    from edge.camera.playback import PlaybackCamera
    from edge.camera.synthetic import SyntheticCamera

    out = {}
    with SyntheticCamera(cfg, pace=False) as cam:
        out["synthetic_fps"] = round(_fps(lambda: cam.read(), max(n // 10, 3)), 2)
    with SyntheticCamera(cfg.model_copy(update={"synthetic_bank": 4}), pace=False) as cam:
        out["synthetic_bank_fps"] = round(_fps(lambda: cam.read(), n), 1)
    with PlaybackCamera(cfg.model_copy(update={"source": "playback", "playback_real_time": False}),
                        path=recording) as cam:
        out["playback_fps"] = round(_fps(lambda: cam.read(5.0), n - 2), 1)
    return out


def processing_costs(cfg: CameraConfig, recording: Path, n: int) -> dict:
    """Median CPU ms per frame of rs.align and of each filter, every filter switched on."""
    from edge.camera.rsframes import build_filters, import_rs

    rs = import_rs()
    every = cfg.model_copy(update={"filter_decimation": 2, "filter_disparity": True, "filter_spatial": True,
                                   "filter_temporal": True, "hole_filling": "nearest_from_around"})
    chain = build_filters(rs, every)
    decimation, rest = chain[0], chain[1:]
    align = rs.align(rs.stream.color)
    times: dict[str, list[float]] = {name: [] for name, _ in chain}
    times["align"] = []
    pipe, rcfg = rs.pipeline(), rs.config()
    rcfg.enable_device_from_file(str(recording), repeat_playback=False)
    rcfg.resolve(rs.pipeline_wrapper(pipe)).get_device().as_playback().set_real_time(False)
    pipe.start(rcfg)
    try:
        for _ in range(n - 2):
            ok, fs = pipe.try_wait_for_frames(5000)
            if not ok:
                break
            _timed(times, "align", align.process, fs)
            _timed(times, decimation[0], decimation[1].process, fs.get_depth_frame())
            depth = fs.get_depth_frame()   # the other filters at full depth size, in chain order
            for name, f in rest:
                depth = _timed(times, name, f.process, depth)
    finally:
        pipe.stop()
    return {"align_ms": round(float(np.median(times.pop("align"))), 2),
            "filter_ms": {k: round(float(np.median(v)), 2) for k, v in times.items()}}


def _timed(times: dict, name: str, fn, arg):
    # Thread CPU time: librealsense runs a processing block on the calling thread, and
    # CPU time, unlike wall time, does not grow with what else the machine is running.
    t0 = time.thread_time()
    out = fn(arg)
    times[name].append((time.thread_time() - t0) * 1e3)
    return out


def main(args: argparse.Namespace) -> int:
    if args.frames < 5:
        raise SystemExit(f"tomato-edge bench camera: --frames must be at least 5, got {args.frames}")
    cfg = CameraConfig()
    with tempfile.TemporaryDirectory(prefix="bench-camera-") as tmp:
        rec = Path(tmp) / "d455.db3"
        make_d455_recording(rec, cfg, args.frames)
        result = {"colour": f"{cfg.width_px}x{cfg.height_px}", "depth": f"{cfg.depth_width_px}x{cfg.depth_height_px}",
                  "fps_asked": cfg.fps, "frames": args.frames}
        result.update(source_fps(cfg, rec, args.frames))
        result.update(processing_costs(cfg, rec, args.frames))
        n10 = int(round(args.record_seconds * cfg.fps))
        ten = Path(tmp) / "ten.db3"
        size = make_d455_recording(ten, cfg, n10)
        ten.unlink()
        small = Path(tmp) / "compressed.db3"
        packed = make_d455_recording(small, cfg, args.frames, compress=True)
        result.update({"recording_seconds": args.record_seconds, "recording_bytes": size,
                       "recording_mb_per_s": round(size / 1e6 / args.record_seconds, 1),
                       "compressed_mb_per_frame": round(packed / 1e6 / args.frames, 2)})
    if not args.json:
        for k, v in result.items():
            logger.info("%s: %s", k, v)
    print(json.dumps(result))
    return 0

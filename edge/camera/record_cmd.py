"""``tomato-edge record``: write the camera to a librealsense recording (.db3).

In the field, ``--source realsense`` records the D455's raw colour and depth streams
through librealsense's own recorder (no filter, no alignment: playback applies the
config's, so one recording can be replayed with other filter settings). At the
desk, ``--source synthetic`` records synthetic scenes the same way through a
software device, with timestamps at ``camera.fps``; it renders a bank of scenes
and cycles them, so a recording of N seconds does not take N seconds of rendering
per frame. A progress bar goes to stderr; one JSON line with what was written goes
to stdout.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

from tqdm import tqdm

from edge.config import load_config
from edge.errors import CameraError

logger = logging.getLogger(__name__)

DEFAULT_BANK = 8


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, metavar="FILE", help="recording to write (.db3)")
    p.add_argument("--seconds", required=True, type=float, metavar="N", help="length of the recording")
    p.add_argument("--source", choices=["synthetic", "realsense"], default=None,
                   help="camera to record (default: camera.source of the config, which must not be playback)")
    p.add_argument("--config", metavar="FILE", help="YAML config (the camera section is used)")
    p.add_argument("--bank", type=int, default=None, metavar="K",
                   help=f"synthetic only: scenes rendered and cycled (default camera.synthetic_bank, "
                        f"or {DEFAULT_BANK} where that is 0)")


def main(args: argparse.Namespace) -> int:
    cfg = load_config(args.config).camera
    source = args.source or cfg.source
    if source == "playback":
        raise SystemExit("tomato-edge record: camera.source is playback; give --source synthetic or realsense")
    if not args.seconds > 0:
        raise SystemExit(f"tomato-edge record: --seconds must be positive, got {args.seconds}")
    out = Path(args.out)
    if out.suffix.lower() != ".db3":
        raise SystemExit(f"tomato-edge record: librealsense writes .db3 recordings only; got {out.name!r}")
    n = max(int(round(args.seconds * cfg.fps)), 1)
    if source == "synthetic":
        bank = args.bank if args.bank is not None else (cfg.synthetic_bank or DEFAULT_BANK)
        frames = record_synthetic(cfg.model_copy(update={"source": "synthetic", "synthetic_bank": bank}), out, n)
    else:
        frames = record_realsense(cfg.model_copy(update={"source": "realsense"}), out, args.seconds)
    print(json.dumps({"out": str(out), "source": source, "frames": frames, "fps": cfg.fps,
                      "bytes": out.stat().st_size}))
    return 0


def _bar(total: int, what: str) -> tqdm:
    return tqdm(total=total, unit="frame", desc=what, file=sys.stderr, disable=None)


def record_synthetic(cfg, out: Path, n_frames: int) -> int:
    """Record ``n_frames`` synthetic frames stamped at ``cfg.fps``; returns the count written."""
    from edge.camera.recorder import SoftwareRecording
    from edge.camera.synthetic import SyntheticCamera

    cam = SyntheticCamera(cfg, pace=False)
    period_ms = 1000.0 / cfg.fps
    with cam, SoftwareRecording(out, cam.intrinsics, cfg.fps, serial=f"SYNTHETIC-{cfg.seed}") as rec:
        with _bar(n_frames, f"recording {out.name}") as bar:
            for i in range(n_frames):
                f = cam.read()
                rec.write(i, i * period_ms, f.bgr, f.depth_mm)
                bar.update(1)
    return n_frames


def record_realsense(cfg, out: Path, seconds: float) -> int:
    """Record the live D455 for ``seconds``; returns the framesets read meanwhile."""
    from edge.camera.realsense import RealSenseCamera

    cam = RealSenseCamera(cfg, record_to=str(out))
    n = 0
    # A reconnect would start a new file over this one, so the first failure ends the
    # recording; closing the camera completes the file up to there.
    with cam, _bar(int(round(seconds * cfg.fps)), f"recording {out.name}") as bar:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            try:
                cam.read(timeout_s=1.0)
            except CameraError as e:
                raise CameraError(f"recording stopped after {n} frames: {e}; {out} holds what came before") from None
            n += 1
            bar.update(1)
    # librealsense compresses in a writer thread of its own and drops what is still
    # queued when the recording closes; a file with fewer frames than were read says so.
    from edge.camera.recorder import frames_in

    kept = frames_in(out)
    if min(kept.values()) < n:
        raise CameraError(f"{out} holds {kept} frames of the {n} framesets read: librealsense's writer fell "
                          "behind (a slow disk or CPU); record shorter or at a lower rate")
    return n

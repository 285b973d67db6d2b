"""``tomato-edge bench loop``: the appliance loop end to end, measured.

Runs the real loop (synthetic camera in bank mode at the configured rate, the
configured detector, the picking path, the framed link over an ``openpty`` pair to
the simulated controller) for ``--seconds``, and reports one JSON object as the last
line of stdout. Latency is from the frame's capture time to the controller decoding
its TARGETS (both on this machine's monotonic clock), so it includes the serial hop.
``fps_goal_ratio`` compares the loop with what its stages allow:
fps / min(camera fps, 1000 / (detect p50 + pick p50)).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import resource
import sys
import threading
import time

import numpy as np

from edge.config import load_config
from edge.service.run_cmd import build_appliance
from edge.service.sim_controller import SimulatedController

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", metavar="FILE", help="YAML config; camera and link are set by the bench")
    p.add_argument("--seconds", type=float, default=60.0, help="how long to measure (after warm-up)")
    p.add_argument("--soak", type=float, default=None, metavar="SECONDS",
                   help="run this long instead and report RSS after the first minute and at the end")
    p.add_argument("--backend", choices=["openvino", "onnxruntime", "oracle"], default=None,
                   help="detector backend (default: the config's)")
    p.add_argument("--threads", type=int, default=None, help="detector runtime threads (default: the config's)")
    p.add_argument("--fps", type=int, default=30, help="synthetic camera rate")
    p.add_argument("--bank", type=int, default=4, help="synthetic scenes rendered up front and cycled")
    p.add_argument("--json", action="store_true", help="print only the JSON object")


def _rss_mb() -> float:
    with open("/proc/self/status", encoding="ascii") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def _config(args):
    cfg = load_config(args.config)
    det = {k: v for k, v in {"backend": args.backend, "threads": args.threads}.items() if v is not None}
    camera = cfg.camera.model_copy(update={"source": "synthetic", "fps": args.fps, "synthetic_bank": args.bank})
    # The stage statistics cover the whole run, as the latencies measured at the controller do.
    service = cfg.service.model_copy(update={"stats_window": 100000})
    return cfg.model_copy(update={"camera": camera, "service": service,
                                  "detector": cfg.detector.model_copy(update=det)})


class _Arrivals:
    """Capture-to-decoded latency of each TARGETS message the controller receives."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.latency_ms: list[float] = []
        self.recording = False

    def __call__(self, _seq: int, t_capture_us: int, _points, t_received_s: float) -> None:
        if self.recording and t_capture_us:
            with self.lock:
                self.latency_ms.append(t_received_s * 1e3 - t_capture_us / 1e3)


def _measure(app, arrivals: _Arrivals, seconds: float, soak: bool) -> dict:
    """Run the loop in a thread for ``seconds``; sample RSS; stop it; return raw figures."""
    t = threading.Thread(target=app.run, name="bench-loop")
    t.start()
    while app.totals.frames < 3 and t.is_alive():   # warm-up frames are not measured
        time.sleep(0.05)
    arrivals.recording = True
    f0, d0, cpu0, w0 = app.totals.frames, app.slot.dropped, os.times(), time.monotonic()
    put0 = app.slot.put_count
    rss_first_minute = None
    while time.monotonic() - w0 < seconds and t.is_alive():
        time.sleep(0.2)
        if soak and rss_first_minute is None and time.monotonic() - w0 >= 60:
            rss_first_minute = _rss_mb()
    wall = time.monotonic() - w0
    cpu1 = os.times()
    frames, puts, dropped = app.totals.frames - f0, app.slot.put_count - put0, app.slot.dropped - d0
    app.request_stop("bench done")
    t.join(10)
    cpu_s = (cpu1.user - cpu0.user) + (cpu1.system - cpu0.system)
    return {"wall_s": wall, "frames": frames, "camera_frames": puts, "dropped": dropped,
            "cpu_percent": 100 * cpu_s / wall, "rss_first_minute": rss_first_minute}


def main(args: argparse.Namespace) -> int:
    cfg = _config(args)
    arrivals = _Arrivals()
    with contextlib.ExitStack() as stack:
        ctl = stack.enter_context(SimulatedController(arrivals))
        cfg = cfg.model_copy(update={"link": cfg.link.model_copy(update={"protocol": "framed", "port": ctl.port})})
        app = build_appliance(cfg, demo=False, on_frame=None, stack=stack)
        rss_start = _rss_mb()
        raw = _measure(app, arrivals, args.soak or args.seconds, soak=args.soak is not None)
    out = _figures(app, cfg, raw, arrivals, rss_start)
    if not args.json:
        print(f"loop: {out['fps']} fps from a {out['camera_fps']} fps camera, latency p50 "
              f"{out['latency_ms_p50']} ms", file=sys.stderr)
    print(json.dumps(out))
    return 0


def _figures(app, cfg, raw: dict, arrivals: _Arrivals, rss_start: float) -> dict:
    stats = app.stats.summary()
    stage = stats["stage_ms_p50"]
    with arrivals.lock:
        lat = np.asarray(arrivals.latency_ms) if arrivals.latency_ms else np.asarray([np.nan])
    p50, p99 = float(np.percentile(lat, 50)), float(np.percentile(lat, 99))
    fps = raw["frames"] / raw["wall_s"]
    camera_fps = raw["camera_frames"] / raw["wall_s"]
    allowed = min(camera_fps, 1000.0 / (stage["detect"] + stage["pick"]))
    out = {"fps": round(fps, 2), "camera_fps": round(camera_fps, 2),
           "latency_ms_p50": round(p50, 2), "latency_ms_p99": round(p99, 2),
           "stage_ms_p50": stage, "stage_ms_p99": stats["stage_ms_p99"],
           "overhead_ms_p50": round(p50 - sum(stage.values()), 2),
           "latency_p99_over_p50": round(p99 / p50, 3),
           "fps_goal_ratio": round(fps / allowed, 3),
           "dropped_frames": raw["dropped"], "frames": raw["frames"],
           "cpu_percent": round(raw["cpu_percent"], 1),
           "rss_mb_start": round(rss_start, 1),
           "rss_mb_peak": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
           "rss_mb_end": round(_rss_mb(), 1),
           "backend": app.config.detector.backend, "threads": cfg.detector.threads,
           "seconds": round(raw["wall_s"], 1)}
    if raw["rss_first_minute"] is not None:
        out["rss_mb_after_first_minute"] = round(raw["rss_first_minute"], 1)
        out["rss_growth_after_first_minute"] = round(out["rss_mb_end"] / raw["rss_first_minute"] - 1, 4)
    return out

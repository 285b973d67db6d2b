"""``tomato-edge bench synth``: synthetic scenes per second on one core.

Prints one JSON object as its last stdout line: the wall clock's figures and the
rendering thread's CPU time (``cpu_ms_p50``), which a loaded machine moves much less.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import cv2
import numpy as np

from edge.sim.conditions import condition
from edge.sim.scene import render_scene


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--count", type=int, default=50, help="scenes to render (default 50)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--condition", default="default", metavar="NAME",
                   help="scene profile: default, or a condition or 'randomised' of edge.sim.conditions")
    p.add_argument("--json", action="store_true", help="print only the JSON result")


def main(args: argparse.Namespace) -> int:
    cv2.setNumThreads(1)   # one core: OpenCV would otherwise spread resize/blur over all
    try:
        options = condition(args.condition)
    except ValueError as e:
        raise SystemExit(f"tomato-edge bench synth: --condition: {e}") from None
    render_scene(args.seed, options)  # warm-up: the noise bank is drawn once
    times, cpu = [], []
    stems = 0
    for i in range(args.count):
        t0, c0 = time.perf_counter(), time.thread_time()
        s = render_scene(args.seed + 1 + i, options)
        times.append(time.perf_counter() - t0)
        cpu.append(time.thread_time() - c0)
        stems += len(s.labelled)
    ms = np.array(times) * 1e3
    cpu_ms = np.array(cpu) * 1e3
    result = {"bench": "synth", "condition": args.condition, "scenes": args.count, "width_px": 1280, "height_px": 720,
              "threads": 1, "ms_p50": round(float(np.median(ms)), 2),
              "ms_p95": round(float(np.percentile(ms, 95)), 2),
              "scenes_per_s": round(1000.0 / float(np.median(ms)), 2),
              # The thread's CPU time, much less sensitive than the wall clock to a loaded machine.
              "cpu_ms_p50": round(float(np.median(cpu_ms)), 2),
              "cpu_scenes_per_s": round(1000.0 / float(np.median(cpu_ms)), 2),
              "load_avg_1m": round(os.getloadavg()[0], 2),
              "labelled_stems_per_scene": round(stems / args.count, 2)}
    if not args.json:
        print(f"{result['scenes_per_s']} scenes/s (median {result['ms_p50']} ms)")
    print(json.dumps(result))
    return 0

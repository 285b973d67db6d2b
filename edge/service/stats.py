"""Rolling per-stage timing: what the summary log, STATUS and ``bench loop`` report.

Each stage's last ``window`` durations are kept in a fixed ring (no allocation per
frame beyond the float), and percentiles are computed only when a summary is asked
for, never in the per-frame path.
"""

from __future__ import annotations

import time
from collections import deque

import numpy as np

STAGES = ("capture", "detect", "pick", "publish")


class RollingStats:
    """Durations per stage and end-to-end latency over the last ``window`` frames."""

    def __init__(self, window: int = 300) -> None:
        self.window = window
        self._ms: dict[str, deque[float]] = {s: deque(maxlen=window) for s in (*STAGES, "latency")}
        self._frame_t: deque[float] = deque(maxlen=window)
        self.frames = 0

    def add(self, stage_ms: dict[str, float], latency_ms: float, t_done_s: float | None = None) -> None:
        """Record one frame's stage durations (ms) and its capture-to-sent latency."""
        for name, ms in stage_ms.items():
            self._ms[name].append(ms)
        self._ms["latency"].append(latency_ms)
        self._frame_t.append(time.monotonic() if t_done_s is None else t_done_s)
        self.frames += 1

    def fps(self) -> float:
        """Frames completed per second over the window (0 until two frames)."""
        if len(self._frame_t) < 2:
            return 0.0
        span = self._frame_t[-1] - self._frame_t[0]
        return (len(self._frame_t) - 1) / span if span > 0 else 0.0

    def percentile(self, name: str, q: float) -> float:
        """The ``q``-th percentile (0..100) of a stage's or the latency's ms; NaN if empty."""
        values = self._ms[name]
        return float(np.percentile(np.fromiter(values, float), q)) if values else float("nan")

    def latest_latency_ms(self) -> float:
        """The last frame's latency for the controller's status, never below 0 (0 before any frame).

        A recording played without real time keeps its recorded intervals
        (:mod:`edge.camera.playback`), so a frame can be stamped ahead of the host's
        clock; the wire's status carries no negative latency.
        """
        values = self._ms["latency"]
        return max(0.0, values[-1]) if values else 0.0

    def summary(self) -> dict:
        """fps, latency p50/p99 and each stage's p50/p99, in ms, rounded for logs and JSON."""
        return {
            "fps": round(self.fps(), 2),
            "latency_ms_p50": round(self.percentile("latency", 50), 2),
            "latency_ms_p99": round(self.percentile("latency", 99), 2),
            "stage_ms_p50": {s: round(self.percentile(s, 50), 3) for s in STAGES},
            "stage_ms_p99": {s: round(self.percentile(s, 99), 3) for s in STAGES},
        }

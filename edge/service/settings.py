"""The ``service:`` section of the config: the loop, its deadlines and the watchdog.

Validators check values only; they never open a device or touch the disk, so a
config can be checked on a machine without the hardware.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class ServiceConfig(_Section):
    stage_deadline_s: float = Field(2.0, gt=0, le=60, description="A thread (capture, main loop) that has not beaten within this many seconds is hung: the watchdog ping stops, so systemd restarts the service.")
    frame_age_deadline_s: float = Field(1.0, gt=0, le=60, description="No new frame for this long puts the appliance in fault (camera bit): targets are cleared and the camera is reopened.")
    detect_deadline_s: float = Field(0.5, gt=0, le=60, description="A detector call slower than this is a missed deadline; the state is degraded (detector bit) while misses continue.")
    detect_misses_to_fault: int = Field(10, ge=1, le=10000, description="This many detector deadline misses in a row put the appliance in fault (detector bit).")
    link_down_degrades: bool = Field(True, description="While the controller is not heard, report degraded (link bit) instead of running.")
    camera_timeout_s: float = Field(1.0, gt=0, le=30, description="Seconds one camera read may wait for a frame before it counts as a timeout.")
    summary_period_s: float = Field(60.0, gt=0, le=3600, description="How often the rolling summary (fps, per-stage p50/p99, dropped frames) is logged and sent as STATUS.")
    stats_window: int = Field(300, ge=10, le=100000, description="Frames the rolling per-stage statistics are taken over.")
    max_targets_per_frame: int = Field(8, ge=1, le=8, description="Best-scored targets sent per frame (the link carries at most 8).")
    status_http: str | None = Field(None, pattern=r"^[^\s:]+:\d{1,5}$", description="HOST:PORT of the read-only live view (latest annotated frame, state, fps, latency, last targets); unset: off. Keep it on 127.0.0.1 unless the network is trusted; the systemd unit's PrivateNetwork must then be relaxed.")
    max_frames: int | None = Field(None, ge=1, description="Stop after this many frames (demo and tests); unset runs until stopped.")
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = Field("INFO", description="Logging level.")

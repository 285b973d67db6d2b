"""The ``service:`` section of the config: the loop, its deadlines and the watchdog.

Validators check values only; they never open a device or touch the disk, so a
config can be checked on a machine without the hardware.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ServiceConfig(_Section):
    stage_deadline_s: float = Field(2.0, gt=0, le=60, description="A stage that has not beaten within this many seconds is stalled; the watchdog ping stops.")
    max_frames: int | None = Field(None, ge=1, description="Stop after this many frames (demo and tests); unset runs until stopped.")
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = Field("INFO", description="Logging level.")

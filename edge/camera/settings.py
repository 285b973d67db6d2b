"""The ``camera:`` section of the config: which source gives frames, and how.

Validators check values only; they never open a device or touch the disk, so a
config can be checked on a machine without the hardware.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid")


class CameraConfig(_Section):
    source: Literal["synthetic", "realsense", "playback"] = Field(
        "synthetic", description="Where frames come from: the synthetic scene generator, a live D455, or a recording.")
    serial: str | None = Field(None, description="Serial number of the D455 to open; unset takes the first one found.")
    playback_path: str | None = Field(None, description="Recording (.bag or .db3) played when source is playback.")
    width_px: int = Field(1280, ge=160, le=3840, description="Colour stream width in pixels.")
    height_px: int = Field(720, ge=120, le=2160, description="Colour stream height in pixels.")
    fps: int = Field(15, ge=1, le=90, description="Frame rate asked of the camera.")
    seed: int = Field(0, description="Seed of the synthetic camera's first scene.")

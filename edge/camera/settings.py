"""The ``camera:`` section of the config: which source gives frames, and how.

Validators check values only; they never open a device or touch the disk, so a
config can be checked on a machine without the hardware. The depth filter fields
are flat (``filter_*``) so that each one, with what it costs, has its own line in
the generated config reference.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

VisualPreset = Literal["custom", "default", "hand", "high_accuracy", "high_density", "medium_density"]
HoleFilling = Literal["off", "fill_from_left", "farest_from_around", "nearest_from_around"]


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid")


class CameraConfig(_Section):
    source: Literal["synthetic", "realsense", "playback"] = Field(
        "synthetic", description="Where frames come from: the synthetic scene generator, a live D455, or a recording.")
    serial: str | None = Field(None, description="Serial number of the D455 to open; unset takes the first one found.")
    playback_path: str | None = Field(None, description="Recording (.bag or .db3) played when source is playback.")
    width_px: int = Field(1280, ge=160, le=3840, description="Colour stream width in pixels (the synthetic camera scales its D455 intrinsics to it).")
    height_px: int = Field(720, ge=120, le=2160, description="Colour stream height in pixels.")
    depth_width_px: int = Field(848, ge=160, le=3840, description="Depth stream width in pixels; Intel recommends 848x480 for the D455's depth. Depth is aligned to colour with rs.align, about 12 ms of CPU per frame from 848x480 to 1280x720 on a 2-core Xeon (tomato-edge bench camera).")
    depth_height_px: int = Field(480, ge=90, le=2160, description="Depth stream height in pixels.")
    fps: int = Field(30, ge=1, le=90, description="Frame rate asked of the camera (colour and depth); the synthetic camera serves at most this rate.")
    seed: int = Field(0, description="Seed of the synthetic camera's first scene.")
    open_timeout_s: float = Field(5.0, gt=0, le=60, description="How long opening a source may take, first frame included, before it is a CameraError.")
    reconnect_backoff_s: float = Field(0.5, gt=0, le=60, description="Wait before the first reconnect attempt after a live camera is lost; doubled after each failed attempt.")
    reconnect_backoff_max_s: float = Field(8.0, gt=0, le=600, description="Longest wait between reconnect attempts.")
    visual_preset: VisualPreset | None = Field(None, description="D455 visual preset of the stereo module; unset keeps the device's.")
    auto_exposure: bool = Field(True, description="Auto-exposure of the stereo module; false needs exposure_us.")
    exposure_us: int | None = Field(None, ge=1, le=200000, description="Fixed exposure of the stereo module in microseconds, used when auto_exposure is false.")
    colour_auto_exposure: bool = Field(True, description="Auto-exposure of the colour sensor; false needs colour_exposure_100us.")
    colour_exposure_100us: int | None = Field(None, ge=1, le=10000, description="Fixed exposure of the colour sensor in units of 100 microseconds (the colour sensor's own unit), used when colour_auto_exposure is false.")
    laser_power_mw: float | None = Field(None, ge=0, le=360, description="Laser (projector) power in mW; unset keeps the device's.")
    emitter_enabled: bool | None = Field(None, description="Projector on or off; unset keeps the device's.")
    filter_decimation: int = Field(1, ge=1, le=8, description="Decimation magnitude of the depth before alignment (1 = off). About 3 ms of CPU per frame at 848x480 on a 2-core Xeon (bench camera); it cuts the depth resolution, and so the cost of the filters after it.")
    filter_disparity: bool = Field(False, description="Run the spatial and temporal filters in the disparity domain (depth-to-disparity before, disparity-to-depth after), as Intel recommends. About 0.1 ms of CPU per frame for each transform at 848x480 (bench camera).")
    filter_spatial: bool = Field(False, description="Edge-preserving spatial filter, the most expensive of the chain: about 26 ms of CPU per frame at 848x480 on a 2-core Xeon (bench camera), more than the 33 ms frame period allows beside the rest of the loop.")
    spatial_magnitude: int = Field(2, ge=1, le=5, description="Spatial filter iterations.")
    spatial_alpha: float = Field(0.5, ge=0.25, le=1.0, description="Spatial filter smoothing weight.")
    spatial_delta: int = Field(20, ge=1, le=50, description="Spatial filter step size (depth units) that counts as an edge.")
    filter_temporal: bool = Field(False, description="Temporal filter over consecutive depth frames: about 1.6 ms of CPU per frame at 848x480 (bench camera), but it smears depth while the arm moves.")
    temporal_alpha: float = Field(0.4, ge=0.0, le=1.0, description="Temporal filter weight of the current frame.")
    temporal_delta: int = Field(20, ge=1, le=100, description="Temporal filter step size that counts as an edge.")
    temporal_persistence: int = Field(3, ge=0, le=8, description="Temporal filter persistence mode (librealsense's index, 3 = valid in 2 of the last 4).")
    hole_filling: HoleFilling = Field("off", description="Hole filling, the last filter: fills invalid depth from neighbours. About 3 ms of CPU per frame at 848x480 (bench camera), but it invents depth where the camera measured none, which the picking path's safety rules count on seeing as 0.")
    playback_real_time: bool = Field(False, description="Play a recording at its recorded pace (frames not read in time are dropped, to reproduce field timing); false hands over every frame in order, for tests and evaluation.")
    synthetic_bank: int = Field(0, ge=0, le=256, description="Render this many synthetic scenes at open() and cycle them (each served frame gets a fresh seq and time), so the synthetic camera can feed a loop at camera.fps; 0 renders every frame.")
    synthetic_sequence_frames: int = Field(0, ge=0, le=10000, description="Serve each synthetic scene for this many frames with fresh depth noise, drop-outs and colour noise per frame (0 = a new scene every frame).")
    synthetic_approach_mm_per_frame: float = Field(0.0, ge=0.0, le=50.0, description="Within a synthetic sequence, the camera moves this far towards the plants per frame (the arm approaching); the ground truth follows.")

    @model_validator(mode="after")
    def _fixed_exposure_given(self) -> CameraConfig:
        if not self.auto_exposure and self.exposure_us is None:
            raise ValueError("auto_exposure is false but exposure_us is unset: give the fixed exposure in microseconds")
        if not self.colour_auto_exposure and self.colour_exposure_100us is None:
            raise ValueError("colour_auto_exposure is false but colour_exposure_100us is unset: give the fixed exposure")
        if self.reconnect_backoff_max_s < self.reconnect_backoff_s:
            raise ValueError(f"reconnect_backoff_max_s ({self.reconnect_backoff_max_s}) is below "
                             f"reconnect_backoff_s ({self.reconnect_backoff_s})")
        return self

"""Settings of the picking path (paper sections 2.3.4 to 2.3.7)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class PickingConfig(BaseModel):
    model_config = ConfigDict(extra="forbid")

    roi_margin_px: int = Field(4, ge=0, le=64, description="Margin added around each detection box before cropping the ROI, in pixels.")
    min_roi_px: int = Field(6, ge=2, le=64, description="A box narrower or shorter than this (after the margin) gives no target.")
    feature_space: Literal["bgr", "lab", "hsv"] = Field("lab", description="Colour space the K-means clusters pixels in.")
    k_min: int = Field(2, ge=2, le=10, description="Smallest number of clusters tried.")
    k_max: int = Field(6, ge=2, le=10, description="Largest number of clusters tried; k is chosen by the largest mean silhouette.")
    n_init: int = Field(10, ge=1, le=50, description="K-means++ restarts per k; the run with the lowest SSE is kept (paper: 10).")
    sample_px: int = Field(400, ge=50, le=20000, description="Pixels sampled from the ROI to fit K-means and score silhouettes (silhouette is O(n^2)).")
    max_iter: int = Field(50, ge=1, le=1000, description="Lloyd iterations per K-means run at most.")
    seed: int = Field(0, description="Seed of the sampling and K-means++ initialisation, so a frame always gives the same answer.")
    erode_kernel_px: int = Field(3, ge=1, le=15, description="Side of the square structuring element of the erosion (Eq. 2); 1 disables it.")
    prune_spur_px: int = Field(5, ge=0, le=100, description="Skeleton branches shorter than this, ending in an endpoint, are pruned.")
    depth_window_mm: tuple[int, int] = Field((400, 1000), description="Depths kept as valid for D and D1, in millimetres (the paper's 400..1000 mm window).")
    secondary_k_mm: float = Field(215.68, gt=0, description="Reference value k of the secondary extraction: if |D1 - D| > k use D1 (paper Table 5: 215.68 mm).")
    secondary_k_rule: Literal["mean", "max"] = Field("mean", description="How calibrate-k summarises |D1 - D| into k: mean (paper section 3.3) or max (section 2.3.7).")
    surface_to_axis: bool = Field(True, description="Move the point from the stem's visible surface to its axis by the radius estimated from the mask width.")
    debug_dir: str | None = Field(None, description="When set, debug images of every step are written here (slow; never on the appliance).")

    @model_validator(mode="after")
    def _ranges(self) -> PickingConfig:
        if self.k_min > self.k_max:
            raise ValueError(f"k_min ({self.k_min}) must be <= k_max ({self.k_max})")
        lo, hi = self.depth_window_mm
        if not 0 < lo < hi <= 65535:
            raise ValueError(f"depth_window_mm must be 0 < min < max <= 65535, got {self.depth_window_mm}")
        return self

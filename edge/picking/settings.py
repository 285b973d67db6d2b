"""Settings of the picking path (paper sections 2.3.4 to 2.3.7).

The defaults go beyond the paper where ``tomato-edge eval picking`` shows it pays
(the stem map, the ranker, D1 from the whole piece fitted as a surface, the point
on the stem's axis, ...); each such field's description says so. The paper's own
settings are :data:`PAPER_LITERAL`, in one place, and
:meth:`PickingConfig.paper_literal` builds them.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

#: The paper's settings where the defaults depart from it: K-means on the raw colour
#: values with the cluster chosen by shape alone in the silhouette's clustering
#: (section 2.3.5), the eroded mask thinned (2.3.5), D1 the mean depth under the
#: eroded mask with the k rule alone (2.3.7), and the point left on the surface.
PAPER_LITERAL: dict[str, Any] = {
    "stem_map": None,
    "stem_ranker": None,
    "feature_space": "bgr",
    "stem_search_k": False,
    "thin_eroded": True,
    "d1_source": "eroded",
    "d1_statistic": "mean",
    "d_behind_mm": None,
    "d1_support_px": None,
    "d_beside_ring_px": None,
    "surface_to_axis": False,
}


class PickingConfig(BaseModel):
    model_config = ConfigDict(extra="forbid")

    roi_margin_px: int = Field(4, ge=0, le=64, description="Margin added around each detection box before cropping the ROI, in pixels.")
    min_roi_px: int = Field(6, ge=2, le=64, description="A box narrower or shorter than this (after the margin) gives no target.")
    feature_space: Literal["bgr", "lab", "hsv"] = Field("lab", description="Colour space the K-means clusters pixels in: bgr (the paper's raw values), lab (CIE L*a*b*), hsv (the HSV cone, so that red hue does not wrap). See edge.picking.segment.")
    k_min: int = Field(2, ge=2, le=10, description="Smallest number of clusters tried.")
    k_max: int = Field(6, ge=2, le=10, description="Largest number of clusters tried; k is chosen by the largest mean silhouette.")
    n_init: int = Field(10, ge=1, le=50, description="K-means++ restarts per k; the run with the lowest SSE is kept (paper: 10).")
    sample_px: int = Field(96, ge=50, le=20000, description="Pixels sampled (jittered, stratified) from the ROI to fit K-means and score silhouettes (silhouette is O(n^2)); every pixel is then labelled by its nearest centre.")
    max_iter: int = Field(6, ge=1, le=1000, description="Lloyd iterations per K-means run at most; runs stop earlier once their centres move less than scikit-learn's tolerance.")
    seed: int = Field(0, description="Seed of the sampling and K-means++ initialisation, so a frame always gives the same answer.")
    stem_map: str | None = Field("shipped", description="Beyond the paper: the stem's mask comes from a small learned stem map of the box's colour and depth (edge.picking.stem_map) instead of K-means and the choice of a cluster's piece. 'shipped' is models/stem_map.onnx; a path names a model made by `tomato-edge model train-stem-map`; null runs the paper's K-means segmentation (feature_space .. max_iter) and chooses the stem's piece by stem_ranker or the shape score.")
    stem_map_threshold: float = Field(0.5, gt=0.0, lt=1.0, description="Stem probability from which a pixel of the stem map counts as stem; the stem's mask is the connected piece through the most probable pixel of the box's centre row.")
    stem_map_low_threshold: float | None = Field(0.3, gt=0.0, lt=1.0, description="Where the most probable pixel of the box's centre row is below stem_map_threshold but reaches this, the stem's mask is the piece through it at this lower threshold (hysteresis): a thin stem's map fades where the centre row crosses it. Null: the piece with the most probability mass at stem_map_threshold.")
    box_extend_frac: float | None = Field(None, ge=0.0, le=1.0, description="Beyond the paper, with the stem map: before the path, the stem map looks at the box grown by this share of its height above and below (0.15 is the measured setting), and where the stem runs on beyond the box its top or bottom is moved out to the stem's end, so that the box's centre row, and the picking point on it, sit nearer the stem's middle (a detector's box often stops short of one end). It costs one more stem-map run per box, about 1 ms, which is why it is off. Null: the detector's box as it is.")
    stem_search_k: bool = Field(True, description="When the silhouette's k holds no piece scoring stem_min_score, search the clusterings of the other k too (edge.picking.stem). Off keeps the paper's single clustering. Used only with stem_map and stem_ranker null (the ranker looks at every k).")
    stem_min_score: float = Field(0.7, ge=-2.0, le=1.0, description="Stem-piece score (edge.picking.stem) that ends the search at the silhouette's k; below it the other k are searched too. Used only with stem_map and stem_ranker null.")
    stem_ranker: str | None = Field("shipped", description="Used with stem_map null. Beyond the paper: a small learned model that chooses the stem among the pieces with the best shape scores (edge.picking.ranker). 'shipped' is models/stem_ranker.onnx; a path names a model made by `tomato-edge model train-ranker`; null keeps the shape-score rule alone, with its search over k (stem_search_k, stem_min_score).")
    erode_kernel_px: int = Field(3, ge=1, le=15, description="Side of the square structuring element of the erosion (Eq. 2); 1 disables it. A stem thinner than the kernel is thinned un-eroded.")
    thin_eroded: bool = Field(False, description="Thin the eroded mask, as the paper does (a stem thinner than the kernel is then thinned un-eroded). Off by default: the skeleton comes from the stem's own mask and the erosion only selects the pixels for D1.")
    thin_method: Literal["skimage", "zhang84"] = Field("skimage", description="Zhang-Suen deletion table: skimage's (equal to skimage.morphology.skeletonize(method='zhang')) or the one derived from the 1984 paper's conditions.")
    prune_spur_px: int = Field(5, ge=0, le=100, description="Skeleton branches shorter than this, running from an endpoint to a junction, are pruned (the paper's endpoint judgement).")
    depth_window_mm: tuple[int, int] = Field((400, 1000), description="Depths kept as valid for D and D1, in millimetres (the paper's 400..1000 mm window).")
    secondary_k_mm: float = Field(215.68, gt=0, description="Reference value k of the secondary extraction: if |D1 - D| > k use D1 (paper Table 5: 215.68 mm).")
    secondary_k_rule: Literal["mean", "max"] = Field("mean", description="How calibrate-k summarises |D1 - D| into k: mean (paper section 3.3) or max (section 2.3.7).")
    d1_statistic: Literal["mean", "median", "surface", "along_stem"] = Field("surface", description="How D1 summarises the valid depths under the eroded mask: mean (the paper), median, surface (a line along the stem fitted with the depths seen through it trimmed away; edge.picking.depth.surface_depth), or along_stem (depth fitted along the stem's whole visible length and read at the point; edge.picking.depth.along_stem_depth).")
    d1_trust_px: float | None = Field(None, gt=0, le=200, description="Beyond the paper, off by default: when fewer of the stem's own valid depths than the depth step needs lie within this many pixels of the point, the stem's depth is too thin to trust and the stem gets no target (no_valid_depth, reason 'stem depth too thin to trust') instead of a guess.")
    d1_source: Literal["eroded", "centre_line", "stem_mask"] = Field("stem_mask", description="Pixels whose depths make D1: the eroded stem mask (the paper), the skeleton's main branch (the stem's centre line), or the stem's whole piece un-eroded. Thin stems lose most of their depth to holes and see-through, so the whole piece keeps the most surviving stem depths; what it adds at the edges lies behind the surface, and the 'surface' fit trims it. The centre line is used where the choice is empty.")
    d1_half_rows_px: int | None = Field(None, ge=0, le=200, description="Take D1 only from mask pixels within this many rows of the picking point; unset uses the whole eroded mask (the paper).")
    d1_trim_mm: float = Field(2.0, gt=0, le=100, description="For d1_statistic 'surface': a depth more than this behind the fitted line is dropped as seen through the stem.")
    d_behind_mm: float | None = Field(3.0, gt=0, le=1000, description="Beyond the paper: a D more than this behind D1 is taken as seen through the stem and D1 is used. Unset applies the paper's k rule alone.")
    d1_support_px: int | None = Field(4, ge=1, le=50, description="Beyond the paper: a D behind D1 (d_behind_mm) is kept when none of the piece's valid depths within this many pixels of the point (a square window) lies within d1_trim_mm of D1 and at least three lie within it of D: D1 was pulled forward by a nearer leaf or vine in the piece (edge.picking.depth.secondary_extraction). Unset takes D1 whenever D is behind it.")
    d_beside_ring_px: tuple[int, int] | None = Field((2, 3), description="Beyond the paper, with d1_support_px: pixels this many pixels from the stem's piece (a ring, nearest and farthest, chessboard distance) within d1_support_px of the point are the surface beside the stem. When at least two of them lie within d1_trim_mm of D, D is the background read through the stem (it shows beside the stem too), and the support check does not keep it against D1 (edge.picking.depth.secondary_extraction). The ring starts two pixels out, past the stem's own depth fattened into its edge. Unset: the support check alone.")
    surface_to_axis: bool = Field(True, description="Move the point from the stem's visible surface to its axis by the radius estimated from the mask width, the depth and fx.")
    stem_radius_mm: tuple[float, float] | None = Field((1.0, 2.5), description="Range the estimated stem radius is clipped to before the surface-to-axis shift (peduncles are 2-5 mm thick); unset uses the estimate as it is.")
    debug_dir: str | None = Field(None, description="When set, debug images of every step (like the paper's Fig. 8 and Fig. 9) are written here (slow; never on the appliance).")

    @classmethod
    def paper_literal(cls, **overrides: Any) -> PickingConfig:
        """The settings as the paper has them (:data:`PAPER_LITERAL`), with ``overrides`` on top."""
        return cls(**{**PAPER_LITERAL, **overrides})

    @model_validator(mode="after")
    def _ranges(self) -> PickingConfig:
        if self.k_min > self.k_max:
            raise ValueError(f"k_min ({self.k_min}) must be <= k_max ({self.k_max})")
        if self.erode_kernel_px % 2 == 0:
            raise ValueError(f"erode_kernel_px must be odd, got {self.erode_kernel_px}")
        if self.stem_radius_mm is not None and not 0 <= self.stem_radius_mm[0] <= self.stem_radius_mm[1]:
            raise ValueError(f"stem_radius_mm must be 0 <= min <= max, got {self.stem_radius_mm}")
        lo, hi = self.depth_window_mm
        if not 0 < lo < hi <= 65535:
            raise ValueError(f"depth_window_mm must be 0 < min < max <= 65535, got {self.depth_window_mm}")
        if self.stem_map_low_threshold is not None and not self.stem_map_low_threshold < self.stem_map_threshold:
            raise ValueError(f"stem_map_low_threshold ({self.stem_map_low_threshold}) must be below "
                             f"stem_map_threshold ({self.stem_map_threshold})")
        ring = self.d_beside_ring_px
        if ring is not None and not 1 <= ring[0] <= ring[1] <= 16:
            raise ValueError(f"d_beside_ring_px must be [nearest, farthest] with 1 <= nearest <= farthest <= 16, got {list(ring)}")
        return self

"""The picking path end to end: detections in, one PickResult per detection out.

For each box, the paper's steps (sections 2.3.4 to 2.3.7), one function each:

1. crop the ROI around the box (:mod:`edge.picking.roi`); with
   ``picking.box_extend_frac`` set and the stem map, the box's top and bottom are
   first moved out to the stem's ends where it stops short of them
   (:func:`edge.picking.stem_map.extend_box_rows`);
2. make the stem's mask, by the segmenter the settings choose
   (:mod:`edge.picking.segmenter`: the learned stem map by default, or the paper's
   K-means and a choice of the stem's piece);
3. erode it (Eq. 2) and thin it (Zhang-Suen) with its spurs pruned
   (:mod:`edge.picking.morphology`);
4. read the picking point off the skeleton at the box's centre line
   (:mod:`edge.picking.point`);
5. get its depth by secondary extraction (:mod:`edge.picking.depth`);
6. deproject it with the colour intrinsics, optionally move it to the stem's axis
   (:mod:`edge.picking.geometry`);
7. transform it into the robot base frame and check the work envelope.

Every detection gets a status and a reason; a result is OK only with a measured
depth and a point inside the envelope. Where the defaults depart from the paper,
:mod:`edge.picking.settings` says so, and :meth:`PickingConfig.paper_literal
<edge.picking.settings.PickingConfig.paper_literal>` gives the paper's own settings.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from edge.errors import PickingError
from edge.picking import debug as debug_io
from edge.picking import morphology
from edge.picking.depth import point_depth
from edge.picking.geometry import (
    check_rigid,
    deproject,
    in_envelope,
    radius_from_width,
    surface_to_axis,
    to_base,
)
from edge.picking.point import PickPoint, main_branch, pick_point, stem_direction, stem_width_px
from edge.picking.ranker import IN_CHANNELS, N_SCALARS, PATCH_PX, load_ranker
from edge.picking.roi import Roi, crop_roi
from edge.picking.segment import warm_up as _warm_up_colour
from edge.picking.segmenter import Segmenter, StemMapSegmenter, segmenter_for
from edge.picking.stem_map import IN_CHANNELS as MAP_IN_CHANNELS
from edge.picking.stem_map import extend_box_rows, load_stem_map
from edge.types import Detections, Frame, PickResult, PickStatus

if TYPE_CHECKING:
    from edge.config import GeometryConfig
    from edge.picking.settings import PickingConfig

logger = logging.getLogger(__name__)


def _fail(status: PickStatus, box, score: float, reason: str, dbg: dict, **kw) -> PickResult:
    return PickResult(status=status, box_xyxy_px=box, score=score, reason=reason, debug=dbg, **kw)


@dataclass(frozen=True)
class _Thinned:
    """The cleaned stem of step 3 and the point of step 4, in ROI pixels."""

    eroded: np.ndarray | None
    skeleton: np.ndarray
    main: np.ndarray
    point: PickPoint | None
    erosion_skipped: bool


def _thin_and_point(mask: np.ndarray, roi: Roi, picking: PickingConfig, thin_fn, keep_images: bool) -> _Thinned:
    """Steps 3 and 4: erosion (Eq. 2), thinning and pruning, then the point on the centre line.

    The paper thins the eroded mask; stems here are 1 to 8 px wide and even the
    smallest kernel breaks many of them, so by default the skeleton comes from the
    stem's own mask and the erosion only decides which pixels feed D1
    (``thin_eroded`` restores the paper, falling back to the un-eroded mask where
    the erosion leaves less than a 3-pixel branch). With neither use configured the
    erosion is made only for the debug figures.
    """
    need_eroded = picking.thin_eroded or picking.d1_source == "eroded" or keep_images
    eroded = morphology.erode(mask, kernel_px=picking.erode_kernel_px) if need_eroded else None
    point = None
    if picking.thin_eroded:
        skeleton = morphology.skeletonize(eroded, method=picking.thin_method, prune_px=picking.prune_spur_px,
                                          thin_fn=thin_fn)
        main = main_branch(skeleton)
        point = pick_point(skeleton, roi.centre_row, roi.centre_col, main=main)
    skipped = point is None or point.branch_px < 3
    if skipped:
        skeleton = morphology.skeletonize(mask, method=picking.thin_method, prune_px=picking.prune_spur_px,
                                          thin_fn=thin_fn)
        main = main_branch(skeleton)
        point = pick_point(skeleton, roi.centre_row, roi.centre_col, main=main)
    return _Thinned(eroded, skeleton, main, point, skipped and picking.thin_eroded)


def _depth(roi: Roi, th: _Thinned, stem_mask: np.ndarray, direction, picking: PickingConfig):
    """Step 5: D at the point against D1 from the pixels ``picking.d1_source`` names.

    D1 comes from the eroded mask (the paper), the centre line or the stem's whole
    piece; from the centre line where the named pixels are empty.
    """
    d1_mask = {"eroded": th.eroded, "centre_line": th.main, "stem_mask": stem_mask}[picking.d1_source]
    if not d1_mask.any():
        d1_mask = th.main
    return point_depth(roi.depth_mm, d1_mask, th.point.u, th.point.v, direction=direction,
                       k_mm=picking.secondary_k_mm, window_mm=picking.depth_window_mm,
                       d1_statistic=picking.d1_statistic, trim_mm=picking.d1_trim_mm,
                       d_behind_mm=picking.d_behind_mm, support_px=picking.d1_support_px,
                       half_rows_px=picking.d1_half_rows_px, trust_px=picking.d1_trust_px,
                       piece_mask=stem_mask, beside_ring_px=picking.d_beside_ring_px)


def _camera_point(frame: Frame, uv_px, depth_mm: float, stem_mask: np.ndarray, th: _Thinned, direction,
                  picking: PickingConfig, dbg: dict) -> np.ndarray:
    """Step 6: deproject the point; with ``surface_to_axis``, move it to the stem's axis.

    The radius comes from the mask's width at the point (``width_px`` and
    ``radius_mm`` go into ``dbg``).
    """
    xyz_cam = deproject(frame.intrinsics, uv_px[0], uv_px[1], depth_mm)
    if not picking.surface_to_axis:
        return xyz_cam
    width = stem_width_px(stem_mask, th.skeleton, th.point.u, th.point.v, direction=direction)
    radius = radius_from_width(width, depth_mm, frame.intrinsics.fx_px)
    if picking.stem_radius_mm is not None:
        # The mask's edge is uncertain by about a pixel (blur, JPEG, clustering), a
        # millimetre of width at working range: keep the estimate to what stems are.
        radius = float(np.clip(radius, *picking.stem_radius_mm))
    dbg.update(width_px=round(width, 3), radius_mm=round(radius, 3))
    return surface_to_axis(xyz_cam, radius)


def _box_along_stem(frame: Frame, box: tuple, picking: PickingConfig, segmenter: Segmenter, dbg: dict) -> tuple:
    """The box the ROI is cut from: ``box``, its rows moved out to the stem's ends by the stem map
    (``picking.box_extend_frac``; the K-means segmenters have no map and keep the box)."""
    if picking.box_extend_frac is None or not isinstance(segmenter, StemMapSegmenter):
        return box
    grown = extend_box_rows(frame.bgr, frame.depth_mm, box, segmenter.model, frac=picking.box_extend_frac,
                            threshold=segmenter.threshold, low_threshold=segmenter.low_threshold,
                            window_mm=segmenter.window_mm)
    if grown != box:
        dbg["box_rows_px"] = (round(grown[1], 1), round(grown[3], 1))
    return grown


def pick_one(frame: Frame, box_xyxy_px, score: float, picking: PickingConfig, geometry: GeometryConfig,
             T_base_cam: np.ndarray, *, segmenter: Segmenter | None = None, keep_images: bool = False) -> PickResult:
    """Run the picking path on one detection box.

    Parameters
    ----------
    frame : Frame
    box_xyxy_px : sequence of 4 float
        The box, full-image pixels, ``x2``/``y2`` exclusive.
    score : float
        The detector's score, passed through.
    picking : PickingConfig
    geometry : GeometryConfig
        Its work envelope is used; the transform comes checked as ``T_base_cam``.
    T_base_cam : (4, 4) float64
        Checked camera-to-base transform (:func:`edge.picking.geometry.check_rigid`).
    segmenter : Segmenter, optional
        Makes the stem's mask; by default the one ``picking`` asks for
        (:func:`edge.picking.segmenter.segmenter_for`). :func:`pick` builds it once
        per frame.
    keep_images : bool
        Keep the intermediate images in ``result.debug`` (for the debug figures).

    Returns
    -------
    PickResult
    """
    t_start = time.perf_counter()
    box = tuple(float(b) for b in box_xyxy_px)
    dbg: dict = {}
    if not all(math.isfinite(b) for b in box):
        return _fail(PickStatus.BAD_INPUT, box, score, "box is not finite", dbg)
    segmenter = segmenter if segmenter is not None else segmenter_for(picking)
    # Step 1 (section 2.3.4): the ROI, of the box extended to the stem's ends where it stops short.
    roi_box = _box_along_stem(frame, box, picking, segmenter, dbg)
    roi = crop_roi(frame.bgr, frame.depth_mm, roi_box, margin_px=picking.roi_margin_px)
    if roi.width < picking.min_roi_px or roi.height < picking.min_roi_px:
        return _fail(PickStatus.ROI_TOO_SMALL, box, score, f"ROI {roi.width}x{roi.height} px after clipping "
                     f"is below min_roi_px={picking.min_roi_px}", dbg)

    # Step 2 (section 2.3.5): the stem's mask.
    seg = segmenter.choose(roi, keep_images=keep_images)
    t_mask = time.perf_counter()
    dbg.update(seg.trace)
    if keep_images:
        dbg.update(roi_xyxy=roi.bounds, labels=seg.labels, box_roi=roi.box, centre_roi=(roi.centre_col, roi.centre_row))
    choice = seg.choice
    if choice is None:
        return _fail(PickStatus.NO_STEM_PIXELS, box, score, seg.reason, dbg)
    dbg.update(stem_k=choice.k, stem_score=round(choice.score, 4), k_fallback=choice.k_fallback)

    # Steps 3 and 4 (sections 2.3.5, 2.3.6): erosion, thinning, pruning; the point.
    th = _thin_and_point(choice.mask, roi, picking, segmenter.thin_fn, keep_images)
    dbg["erosion_skipped"] = th.erosion_skipped
    if keep_images:
        dbg.update(stem_mask=choice.mask, eroded=th.eroded, skeleton=th.skeleton)
    point = th.point
    if point is None:
        return _fail(PickStatus.NO_SKELETON, box, score, "nothing left of the stem after erosion and thinning", dbg)
    c0, r0 = roi.bounds[:2]
    uv_px = (float(c0 + point.u), float(r0 + point.v))
    t_thin = time.perf_counter()
    dbg.update(rule=point.rule)

    # Step 5 (section 2.3.7): depth by secondary extraction.
    direction = stem_direction(th.skeleton, point.u, point.v)
    dres = _depth(roi, th, choice.mask, direction, picking)
    dbg.update(D_mm=dres.d_mm, D1_mm=dres.d1_mm, n_valid=dres.n_valid, d1_px=dres.n_mask_px)
    if dres.depth_mm is None:
        return _fail(PickStatus.NO_VALID_DEPTH, box, score, dres.reason, dbg, uv_px=uv_px, rule=point.rule)

    # Step 6: the 3-D point (colour intrinsics, distortion included), on the stem's axis.
    xyz_cam = _camera_point(frame, uv_px, dres.depth_mm, choice.mask, th, direction, picking, dbg)

    # Step 7: the robot base frame and the work envelope.
    base = tuple(float(x) for x in to_base(T_base_cam, xyz_cam))
    cam = tuple(float(x) for x in xyz_cam)
    common = dict(uv_px=uv_px, depth_mm=float(dres.depth_mm), depth_source=dres.source, rule=point.rule)
    t_end = time.perf_counter()
    # Where the time goes, for `tomato-edge bench picking`.
    dbg["t_steps_ms"] = {"mask": (t_mask - t_start) * 1e3, "thin_point": (t_thin - t_mask) * 1e3,
                         "depth_geometry": (t_end - t_thin) * 1e3}
    if not in_envelope(base, geometry.envelope_min_mm, geometry.envelope_max_mm):
        return _fail(PickStatus.OUTSIDE_ENVELOPE, box, score,
                     f"point {tuple(round(x, 1) for x in base)} mm is outside the work envelope", dbg, **common)
    return PickResult(status=PickStatus.OK, box_xyxy_px=box, score=score, xyz_cam_mm=cam, xyz_base_mm=base,
                      reason=f"{point.rule}, depth {dres.source}", debug=dbg, **common)


def warm_up(space: str = "lab", *, stem_ranker: str | None = None, stem_map: str | None = None) -> None:
    """Do the first ROI's one-off work at start-up, so the first stem does not pay it.

    OpenCV builds its colour-conversion tables on the first call, tens of times
    the cost of any later one; the stem map and the stem ranker named by ``stem_map`` and
    ``stem_ranker`` (``picking`` settings) are loaded, checked against their cards
    and run once. A missing or corrupt model raises :class:`edge.errors.ModelError`
    here rather than on the first frame.
    """
    _warm_up_colour(space)
    model = load_stem_map(stem_map)
    if model is not None:
        model.probabilities(np.zeros((1, MAP_IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32))
    ranker = load_ranker(stem_ranker)
    if ranker is not None:
        ranker.scores(np.zeros((1, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32),
                      np.zeros((1, N_SCALARS), np.float32))


def pick(frame: Frame, detections: Detections, picking: PickingConfig, geometry: GeometryConfig) -> list[PickResult]:
    """The picking path for every detection of a frame.

    Parameters
    ----------
    frame : Frame
        Colour and aligned depth.
    detections : Detections
        Boxes in full-image pixels.
    picking : PickingConfig
        The ``picking`` settings; the segmenter they ask for is built once per call.
    geometry : GeometryConfig
        Hand-eye transform and work envelope.

    Returns
    -------
    list of PickResult
        One per detection, in the same order.

    Raises
    ------
    PickingError
        If the inputs are of the wrong type or ``T_base_cam`` is not rigid.
    ModelError
        The stem map or ranker the settings name cannot be loaded.
    """
    if not isinstance(frame, Frame):
        raise PickingError(f"frame must be an edge.types.Frame, got {type(frame).__name__}")
    if not isinstance(detections, Detections):
        raise PickingError(f"detections must be edge.types.Detections, got {type(detections).__name__}")
    T = check_rigid(geometry.T_base_cam)
    segmenter = segmenter_for(picking)
    debug_dir = picking.debug_dir
    results = []
    for i in range(len(detections)):
        t0 = time.perf_counter()
        res = pick_one(frame, detections.xyxy_px[i], float(detections.score[i]), picking, geometry, T,
                       segmenter=segmenter, keep_images=debug_dir is not None)
        res.debug["t_ms"] = round((time.perf_counter() - t0) * 1e3, 3)
        if debug_dir is not None:
            debug_io.write_figures(debug_dir, frame, i, res)
        logger.debug("stem %d: %s (%s)", i, res.status.value, res.reason)
        results.append(res)
    return results

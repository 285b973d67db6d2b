"""The picking path end to end: detections in, one PickResult per detection out.

For each box (paper sections 2.3.4 to 2.3.7): crop the ROI, cluster its colours,
choose the stem's piece (or, by default, take the stem's mask from the learned stem
map), erode it (Eq. 2), thin it (Zhang-Suen) and prune its
spurs, read the picking point off the skeleton at the box's centre line, get its
depth by secondary extraction, deproject with the colour intrinsics, optionally
move the point to the stem's axis, transform it into the robot base frame and
check the work envelope. Every detection gets a status and a reason; a result is
OK only with a measured depth and a point inside the envelope.

Where the defaults depart from the paper (each is one setting away, and
``tomato-edge eval picking`` measures both):

* the stem's mask comes from a small learned stem map of the box's colour and depth
  (``stem_map``; see :mod:`edge.picking.stem_map`), not from K-means: colour alone
  cannot tell the stem from the vine and leaves of its own green. With
  ``stem_map: null`` the paper's K-means segmentation runs, and:
* the stem's piece is chosen among the pieces of every k: a small learned model
  scores the best of them by shape (``stem_ranker``; see :mod:`edge.picking.ranker`),
  or, with the model off, the best shape score wins and the clusterings of the
  other k are searched when the silhouette's k has no stem-like piece
  (``stem_search_k``; see :mod:`edge.picking.stem`);
* the skeleton comes from the stem's piece itself, not from its eroded mask
  (``thin_eroded``): stems are 1 to 8 px wide, and a 3x3 erosion breaks most of them;
* D1 is read from the stem's whole piece, un-eroded, and fitted as a line along the
  stem with the depths seen through it trimmed away (``d1_source``, ``d1_statistic``),
  and a D lying more than ``d_behind_mm`` behind D1 is taken as seen through: the
  paper's mean of the whole mask mixes the stem with the background that thin stems
  let through, and its k of 215.68 mm only catches a background that far behind;
  unless the depths near the point back D and not D1 (``d1_support_px``), which
  happens where a nearer leaf in the piece pulls D1 forward;
* the point is moved from the stem's surface to its axis (``surface_to_axis``).

Paper-literal settings: ``stem_map: null, stem_ranker: null, thin_eroded: true,
stem_search_k: false, d1_source: eroded, d1_statistic: mean, d_behind_mm: null,
d1_support_px: null, surface_to_axis: false``.
"""

from __future__ import annotations

import logging
import math
import time

import numpy as np

from edge.errors import PickingError
from edge.picking import debug as debug_io
from edge.picking import depth as depth_mod
from edge.picking import geometry, morphology
from edge.picking.point import (
    main_branch,
    pick_point,
    principal_axis,
    stem_direction,
    stem_width_px,
)
from edge.picking.ranker import IN_CHANNELS, N_SCALARS, PATCH_PX, choose_stem, load_ranker
from edge.picking.roi import box_in_roi, crop_bounds
from edge.picking.segment import segment
from edge.picking.segment import warm_up as _warm_up_colour
from edge.picking.stem import select_stem
from edge.picking.stem_map import IN_CHANNELS as MAP_IN_CHANNELS
from edge.picking.stem_map import choose_stem_by_map, load_stem_map
from edge.types import Detections, Frame, PickResult, PickStatus

logger = logging.getLogger(__name__)


def _fail(status: PickStatus, box, score: float, reason: str, dbg: dict, **kw) -> PickResult:
    return PickResult(status=status, box_xyxy_px=box, score=score, reason=reason, debug=dbg, **kw)


def pick_one(frame: Frame, box_xyxy_px, score: float, config, T_base_cam: np.ndarray,
             *, keep_images: bool = False, segment_fn=None, thin_fn=None, choose_fn=None) -> PickResult:
    """Run the picking path on one detection box.

    Parameters
    ----------
    frame : Frame
    box_xyxy_px : sequence of 4 float
        The box, full-image pixels, ``x2``/``y2`` exclusive.
    score : float
        The detector's score, passed through.
    config : AppConfig
        ``config.picking`` and ``config.geometry`` are used.
    T_base_cam : (4, 4) float64
        Checked camera-to-base transform.
    keep_images : bool
        Keep the intermediate images in ``result.debug`` (for the debug figures).
    segment_fn, thin_fn : callable, optional
        Replace :func:`edge.picking.segment.segment` and the Zhang-Suen thinning; the
        benchmark's reference path (scikit-learn, skimage) goes in here.
    choose_fn : callable, optional
        Replaces the choice of the stem's piece: called as ``choose_fn(seg, roi,
        depth_roi, box_roi, centre_row, centre_col)``, it returns a StemChoice or
        None. The stem ranker's training runs the rest of the path on each candidate
        through it.

    Returns
    -------
    PickResult
    """
    t_start = time.perf_counter()
    pc = config.picking
    box = tuple(float(b) for b in box_xyxy_px)
    dbg: dict = {}
    if not all(math.isfinite(b) for b in box):
        return _fail(PickStatus.ROI_TOO_SMALL, box, score, "box is not finite", dbg)
    h_img, w_img = frame.bgr.shape[:2]
    c0, r0, c1, r1 = crop_bounds(box, (h_img, w_img), margin_px=pc.roi_margin_px)
    if c1 - c0 < pc.min_roi_px or r1 - r0 < pc.min_roi_px:
        return _fail(PickStatus.ROI_TOO_SMALL, box, score,
                     f"ROI {c1 - c0}x{r1 - r0} px after clipping is below min_roi_px={pc.min_roi_px}", dbg)
    roi = frame.bgr[r0:r1, c0:c1]
    depth_roi = frame.depth_mm[r0:r1, c0:c1]
    box_roi, v_c, u_c = box_in_roi(box, (c0, r0, c1, r1))

    # Step 2: the stem's mask. By default from the learned stem map (beyond the paper);
    # else, as the paper does, by K-means segmentation (section 2.3.5) and the choice
    # of the stem's piece. A caller replacing the segmentation or the choice (the
    # benchmark's reference path, the ranker's training) gets the K-means path.
    stem_map = load_stem_map(pc.stem_map) if segment_fn is None and choose_fn is None else None
    if stem_map is not None:
        in_box = roi[box_roi[1]:box_roi[3], box_roi[0]:box_roi[2]]
        if np.all(in_box == in_box[:1, :1]):
            # Nothing in the box to see a stem by; the map would give its prior alone.
            return _fail(PickStatus.NO_STEM_PIXELS, box, score, "the ROI has a single colour", dbg)
        choice, prob_box = choose_stem_by_map(roi, depth_roi, box_roi, v_c, stem_map, window_mm=pc.depth_window_mm,
                                              threshold=pc.stem_map_threshold)
        t_segment = time.perf_counter()
        dbg.update(k=None, segmenter="stem_map")
        if keep_images:
            labels = np.zeros(roi.shape[:2], np.int32)
            b0, b1, b2, b3 = box_roi
            labels[b1:b3, b0:b2] = 1 + (prob_box >= pc.stem_map_threshold)
            dbg.update(roi_xyxy=(c0, r0, c1, r1), labels=labels, box_roi=box_roi, centre_roi=(u_c, v_c))
        if choice is None:
            return _fail(PickStatus.NO_STEM_PIXELS, box, score,
                         f"no pixel of the stem map reaches stem_map_threshold={pc.stem_map_threshold}", dbg)
    else:
        seg = (segment_fn or segment)(roi, space=pc.feature_space, k_min=pc.k_min, k_max=pc.k_max,
                                      n_init=pc.n_init, sample_px=pc.sample_px, max_iter=pc.max_iter, seed=pc.seed)
        t_segment = time.perf_counter()
        dbg.update(k=seg.clustering.k, silhouettes=seg.clustering.silhouettes.tolist(), segmenter="kmeans")
        if choose_fn is not None:
            choice = choose_fn(seg, roi, depth_roi, box_roi, v_c, u_c)
        elif (ranker := load_ranker(pc.stem_ranker)) is not None:
            choice = choose_stem(seg, roi, depth_roi, box_roi, v_c, u_c, ranker, window_mm=pc.depth_window_mm)
        else:
            choice = select_stem(seg, box_roi, v_c, u_c,
                                 min_score=pc.stem_min_score if pc.stem_search_k else -np.inf)
        if keep_images:
            dbg.update(roi_xyxy=(c0, r0, c1, r1), labels=seg.labels, box_roi=box_roi, centre_roi=(u_c, v_c))
        if choice is None:
            reason = ("the ROI has a single colour" if seg.clustering.k < 2
                      else "no cluster has a piece inside the box")
            return _fail(PickStatus.NO_STEM_PIXELS, box, score, reason, dbg)
    t_select = time.perf_counter()
    dbg.update(stem_k=choice.k, stem_score=round(choice.score, 4), k_fallback=choice.k_fallback)

    # Step 3: erosion (Eq. 2), thinning and pruning (section 2.3.5). The paper thins
    # the eroded mask; stems here are 1 to 8 px wide and even the smallest kernel
    # breaks many of them, so by default the skeleton comes from the stem's own mask
    # and the erosion decides which pixels feed D1 (thin_eroded restores the paper).
    # The erosion's only uses are the paper's thinning input and its D1 pixels; with
    # neither configured it is made only for the debug figures.
    need_eroded = pc.thin_eroded or pc.d1_source == "eroded" or keep_images
    eroded = morphology.erode(choice.mask, kernel_px=pc.erode_kernel_px) if need_eroded else None
    point = None
    if pc.thin_eroded:
        skeleton = morphology.skeletonize(eroded, method=pc.thin_method, prune_px=pc.prune_spur_px,
                                           thin_fn=thin_fn)
        main = main_branch(skeleton)
        point = pick_point(skeleton, v_c, u_c, main=main)
    erosion_skipped = point is None or point.branch_px < 3
    if erosion_skipped:
        skeleton = morphology.skeletonize(choice.mask, method=pc.thin_method, prune_px=pc.prune_spur_px,
                                           thin_fn=thin_fn)
        main = main_branch(skeleton)
        point = pick_point(skeleton, v_c, u_c, main=main)
    dbg["erosion_skipped"] = erosion_skipped and pc.thin_eroded
    if keep_images:
        dbg.update(stem_mask=choice.mask, eroded=eroded, skeleton=skeleton)
    if point is None:
        return _fail(PickStatus.NO_SKELETON, box, score, "nothing left of the stem after erosion and thinning", dbg)
    u_px, v_px = c0 + point.u, r0 + point.v
    t_thin = time.perf_counter()
    dbg.update(rule=point.rule)

    # Step 5: depth by secondary extraction (section 2.3.7): D at the point, D1 from
    # the valid depths under the eroded mask (the paper), the centre line or the
    # stem's whole piece (the centre line where the choice is empty), optionally
    # only near the point.
    d1_mask = {"eroded": eroded, "centre_line": main, "stem_mask": choice.mask}[pc.d1_source]
    if not d1_mask.any():
        d1_mask = main
    if pc.d1_half_rows_px is not None:
        d1_mask = d1_mask.copy()
        d1_mask[: max(point.v - pc.d1_half_rows_px, 0)] = False
        d1_mask[point.v + pc.d1_half_rows_px + 1:] = False
    lo, hi = pc.depth_window_mm
    rows, cols = np.nonzero(d1_mask)
    z = depth_roi[rows, cols]
    ok = (z >= lo) & (z <= hi)
    n1 = z[ok].astype(np.float32)
    rows_n1, cols_n1 = rows[ok], cols[ok]
    direction = stem_direction(skeleton, point.u, point.v)
    s_px = None
    if pc.d1_statistic == "surface" and n1.size:
        # Position along the stem: projection on the principal axis of the pixels used.
        du_px, dv_px = cols_n1 - point.u, rows_n1 - point.v
        tx, ty = principal_axis(du_px, dv_px) if n1.size >= 3 else direction
        s_px = du_px * tx + dv_px * ty
    d_raw = float(depth_roi[point.v, point.u])
    near_mm = None
    if pc.d1_support_px is not None:
        w = pc.d1_support_px
        near_mm = n1[(np.abs(rows_n1 - point.v) <= w) & (np.abs(cols_n1 - point.u) <= w)]
    dres = depth_mod.secondary_extraction(d_raw, n1, k_mm=pc.secondary_k_mm, window_mm=pc.depth_window_mm,
                                          d1_statistic=pc.d1_statistic, s_px=s_px, trim_mm=pc.d1_trim_mm,
                                          d_behind_mm=pc.d_behind_mm, near_mm=near_mm)
    dbg.update(D_mm=dres.d_mm, D1_mm=dres.d1_mm, n_valid=dres.n_valid, d1_px=int(rows.size))
    if dres.depth_mm is None:
        return _fail(PickStatus.NO_VALID_DEPTH, box, score, dres.reason, dbg,
                     uv_px=(float(u_px), float(v_px)), rule=point.rule)

    # Step 6: 3-D point (colour intrinsics, distortion included), axis, base frame.
    xyz_cam = geometry.deproject(frame.intrinsics, u_px, v_px, dres.depth_mm)
    if pc.surface_to_axis:
        width = stem_width_px(choice.mask, skeleton, point.u, point.v, direction=direction)
        radius = geometry.radius_from_width(width, dres.depth_mm, frame.intrinsics.fx_px)
        if pc.stem_radius_mm is not None:
            # The mask's edge is uncertain by about a pixel (blur, JPEG, clustering), a
            # millimetre of width at working range: keep the estimate to what stems are.
            radius = float(np.clip(radius, *pc.stem_radius_mm))
        xyz_cam = geometry.surface_to_axis(xyz_cam, radius)
        dbg.update(width_px=round(width, 3), radius_mm=round(radius, 3))
    xyz_base = geometry.to_base(T_base_cam, xyz_cam)
    cam = tuple(float(x) for x in xyz_cam)
    base = tuple(float(x) for x in xyz_base)
    common = dict(uv_px=(float(u_px), float(v_px)), depth_mm=float(dres.depth_mm), depth_source=dres.source,
                  rule=point.rule)
    geo = config.geometry
    t_end = time.perf_counter()
    # Where the time goes, for `tomato-edge bench picking` (perf_counter costs ~0.1 us).
    dbg["t_steps_ms"] = {"segment": (t_segment - t_start) * 1e3, "select": (t_select - t_segment) * 1e3,
                         "thin_point": (t_thin - t_select) * 1e3, "depth_geometry": (t_end - t_thin) * 1e3}
    if not geometry.in_envelope(base, geo.envelope_min_mm, geo.envelope_max_mm):
        return _fail(PickStatus.OUTSIDE_ENVELOPE, box, score,
                     f"point {tuple(round(x, 1) for x in base)} mm is outside the work envelope", dbg, **common)
    return PickResult(status=PickStatus.OK, box_xyxy_px=box, score=score, xyz_cam_mm=cam, xyz_base_mm=base,
                      reason=f"{point.rule}, depth {dres.source}", debug=dbg, **common)


def warm_up(space: str = "lab", *, stem_ranker: str | None = None, stem_map: str | None = None) -> None:
    """Do the first ROI's one-off work at start-up, so the first stem does not pay it.

    OpenCV builds its colour-conversion tables on the first call (67 ms here, against
    0.05 ms later); the stem map and the stem ranker named by ``stem_map`` and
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


def pick(frame: Frame, detections: Detections, config) -> list[PickResult]:
    """The picking path for every detection of a frame.

    Parameters
    ----------
    frame : Frame
        Colour and aligned depth.
    detections : Detections
        Boxes in full-image pixels.
    config : AppConfig
        The appliance config; ``config.picking`` and ``config.geometry`` are used.

    Returns
    -------
    list of PickResult
        One per detection, in the same order.

    Raises
    ------
    PickingError
        If the inputs are of the wrong type or ``T_base_cam`` is not rigid.
    """
    if not isinstance(frame, Frame):
        raise PickingError(f"frame must be an edge.types.Frame, got {type(frame).__name__}")
    if not isinstance(detections, Detections):
        raise PickingError(f"detections must be edge.types.Detections, got {type(detections).__name__}")
    T = geometry.check_rigid(config.geometry.T_base_cam)
    debug_dir = config.picking.debug_dir
    results = []
    for i in range(len(detections)):
        t0 = time.perf_counter()
        res = pick_one(frame, detections.xyxy_px[i], float(detections.score[i]), config, T,
                       keep_images=debug_dir is not None)
        res.debug["t_ms"] = round((time.perf_counter() - t0) * 1e3, 3)
        if debug_dir is not None:
            debug_io.write_figures(debug_dir, frame, i, res)
        logger.debug("stem %d: %s (%s)", i, res.status.value, res.reason)
        results.append(res)
    return results

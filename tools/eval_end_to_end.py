"""``tomato-edge eval end-to-end``: the detector's boxes into the picking path, scored against the truth.

``eval picking`` gives the picking path the true boxes; this gives it what the
appliance would: the configured detector (``detector:``, the shipped INT8 model by
default) runs on each synthetic scene at its own thresholds, and every box it keeps
goes through the picking path. Each target the path sends is matched to the
labelled stem it lands on; a stem counts as picked when a target lies on it (within
2 px of its mask) and within 10 mm in 3-D of its true picking point, the same test
as ``eval picking``'s pick_success. So:

* ``pick_success``: picked stems / labelled stems (a stem the detector misses is a failure);
* ``target_precision``: targets that picked a stem / targets sent (a target on a leaf,
  or a second target on a stem already picked, is not);
* ``stems_detected``: labelled stems with a box of IoU >= 0.5, for telling the
  detector's losses from the path's.

Conditions are scored apart (``--condition``, ``--conditions all``), one row each;
the last line on stdout is one JSON object. ``--per-stem FILE`` also writes one JSON
line per labelled stem (its best box, what the path made of that box, whether it was
picked and, if not, where it was lost: :func:`outcome`) and one per target that
picked nothing, to see where a condition loses its stems.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from tomato_edge_tools._condition_args import add_condition_arguments, requested_conditions
from tomato_edge_tools.eval_picking import (
    build_config,
    changed_settings,
    learned_provenance,
    mask_distance_px,
    open_per_stem,
    share,
    target_outcome,
)

#: A box matches a true stem from this IoU (the detection benchmarks' mAP50).
MATCH_IOU = 0.5


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenes", type=int, default=30, help="scenes per condition (default 30)")
    parser.add_argument("--scene-seed", type=int, default=20000, help="seed of the first scene (default 20000)")
    parser.add_argument("--config", default=None, help="YAML config whose detector, picking and geometry are used")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a picking field, e.g. --set stem_map=null (repeatable)")
    add_condition_arguments(parser, scored="the scenes")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    parser.add_argument("--per-stem", metavar="FILE", default=None,
                        help="also write one JSON line per labelled stem and per target that picked nothing "
                             "to FILE, to see where each condition loses its stems")


def _target_errors(truth, res) -> tuple[float, np.ndarray]:
    """An OK result's distance from the stem's mask (px) and its 3-D error against the stem's picking point (mm)."""
    return mask_distance_px(truth.mask, *res.uv_px), np.asarray(res.xyz_cam_mm) - np.asarray(truth.pick_xyz_cam_mm)


def _picks(truth, res) -> bool:
    """Whether the OK result ``res`` picks the stem ``truth`` (on its mask and within 10 mm in 3-D)."""
    px, err = _target_errors(truth, res)
    return target_outcome(px, float(np.linalg.norm(err))) == "picked"


def match_targets(scene, results) -> list[int | None]:
    """For each labelled stem, the index of the result whose target picked it (each stem once), or None."""
    from edge.types import PickStatus

    picked_by: list[int | None] = [None] * len(scene.labelled)
    for j, res in enumerate(results):
        if res.status is not PickStatus.OK:
            continue
        for i, truth in enumerate(scene.labelled):
            if picked_by[i] is None and _picks(truth, res):
                picked_by[i] = j
                break
    return picked_by


def score_scene(scene, results) -> dict[str, int]:
    """Counts of one scene: labelled stems, stems picked, targets sent and targets that picked a stem."""
    from edge.types import PickStatus

    picked = sum(j is not None for j in match_targets(scene, results))
    sent = sum(res.status is PickStatus.OK for res in results)
    return {"stems": len(scene.labelled), "picked": picked, "targets": sent, "good_targets": picked}


def stems_detected(scene, dets) -> int:
    """Labelled stems of ``scene`` with a detection box of IoU >= MATCH_IOU."""
    from edge.detect.postprocess import box_iou

    if len(dets) == 0:
        return 0
    return sum(float(box_iou(np.asarray(s.box_xyxy_px, np.float32), dets.xyxy_px).max()) >= MATCH_IOU
               for s in scene.labelled)


def outcome(picked: bool, best_iou: float, res, px_from_mask: float | None, err_3d_mm: float | None,
            dz_mm: float | None) -> str:
    """Where a labelled stem was lost, from its best-matching box's result ``res`` (None: no box).

    "picked" (by any box's target); "not detected" (no box of IoU >= 0.5); "no target"
    (its box gave none: see the line's status); else what its box's target did, from
    its distance from the stem's mask and its errors (:func:`target_outcome`): "target
    off the stem", "target depth off" or "target off the point"; or "target picked
    another stem" when it was close enough but went to a stem matched before this one.
    """
    from edge.types import PickStatus

    if picked:
        return "picked"
    if res is None or best_iou < MATCH_IOU:
        return "not detected"
    if res.status is not PickStatus.OK:
        return "no target"
    lost = target_outcome(px_from_mask, err_3d_mm, dz_mm)
    return "target picked another stem" if lost == "picked" else lost


def _rounded(values, digits: int = 2):
    return None if values is None else [round(float(v), digits) for v in values]


def scene_records(scene, dets, results) -> list[dict]:
    """``--per-stem`` lines of one scene: one per labelled stem, then one per target that picked nothing."""
    from edge.detect.postprocess import box_iou
    from edge.types import PickStatus

    picked_by = match_targets(scene, results)
    lines = []
    for i, truth in enumerate(scene.labelled):
        ious = box_iou(np.asarray(truth.box_xyxy_px, np.float32), dets.xyxy_px) if len(dets) else np.zeros(0)
        best = int(np.argmax(ious)) if len(ious) else None
        res = results[best] if best is not None else None
        best_iou = float(ious[best]) if best is not None else 0.0
        rec = {"kind": "stem", "scene_seed": scene.seed, "stem": i, "box_xyxy_px": _rounded(truth.box_xyxy_px),
               "radius_mm": round(truth.radius_mm, 3), "visible_fraction": round(truth.visible_fraction, 3),
               "truth_xyz_cam_mm": _rounded(truth.pick_xyz_cam_mm), "best_iou": round(best_iou, 3)}
        px = err_mm = dz = None
        if res is not None:
            rec.update(box_score=round(float(res.score), 3), seen_box_xyxy_px=_rounded(res.box_xyxy_px),
                       status=res.status.value, reason=res.reason, depth_source=res.depth_source,
                       uv_px=_rounded(res.uv_px), xyz_cam_mm=_rounded(res.xyz_cam_mm))
            if res.status is PickStatus.OK:
                px, err = _target_errors(truth, res)
                err_mm, dz = float(np.linalg.norm(err)), float(err[2])
                rec.update(px_from_mask=round(px, 2), err_3d_mm=round(err_mm, 2), dz_mm=round(dz, 2))
        rec["outcome"] = outcome(picked_by[i] is not None, best_iou, res, px, err_mm, dz)
        lines.append(rec)
    used = set(j for j in picked_by if j is not None)
    for j, res in enumerate(results):
        if res.status is PickStatus.OK and j not in used:
            lines.append({"kind": "stray_target", "scene_seed": scene.seed, "box_xyxy_px": _rounded(res.box_xyxy_px),
                          "box_score": round(float(res.score), 3), "uv_px": _rounded(res.uv_px),
                          "xyz_cam_mm": _rounded(res.xyz_cam_mm), "depth_source": res.depth_source})
    return lines


def evaluate_condition(name: str, detector, config, scenes: int, seed: int, bar, per_stem=None) -> dict:
    """One condition's row: its scenes detected, picked and scored (``per_stem``: a text file for the lines)."""
    from edge.picking import pick
    from edge.sim.conditions import condition
    from edge.sim.scene import render_scene

    totals = {"stems": 0, "picked": 0, "targets": 0, "good_targets": 0, "detections": 0, "stems_detected": 0}
    options = condition(name)
    for i in range(scenes):
        scene = render_scene(seed + i, options, seq=i)
        dets = detector.detect(scene.frame.bgr)
        results = pick(scene.frame, dets, config.picking, config.geometry)
        for key, value in score_scene(scene, results).items():
            totals[key] += value
        totals["detections"] += len(dets)
        totals["stems_detected"] += stems_detected(scene, dets)
        if per_stem is not None:
            for line in scene_records(scene, dets, results):
                per_stem.write(json.dumps({"condition": name, **line}) + "\n")
        bar.update()
    return {"condition": name, "scenes": scenes, **totals,
            "pick_success": share(totals["picked"], totals["stems"]),
            "target_precision": share(totals["good_targets"], totals["targets"]),
            "detected_share": share(totals["stems_detected"], totals["stems"])}


def main(args) -> int:
    from tqdm import tqdm

    from edge.detect import build_detector

    if args.scenes < 1:
        raise SystemExit("--scenes must be >= 1")
    names = requested_conditions(args)
    config = build_config(args)
    detector = build_detector(config.detector)
    t0 = time.perf_counter()
    bar = tqdm(total=args.scenes * len(names), file=sys.stderr, disable=args.no_progress, desc="eval end-to-end",
               unit="scene")
    with open_per_stem(args.per_stem) as per_stem:
        rows = [evaluate_condition(n, detector, config, args.scenes, args.scene_seed, bar, per_stem) for n in names]
    bar.close()
    out = {"pick_success": rows[0]["pick_success"], "target_precision": rows[0]["target_precision"],
           "detector": detector.source, "detector_sha256": detector.card.sha256[:12],
           "trained_on": detector.card.training_data,
           "input_size": detector.card.describe_input(),
           "input_normalisation": detector.input_normalisation,
           "scenes_per_condition": args.scenes,
           "scene_seed": args.scene_seed, "segmenter": "stem map" if config.picking.stem_map else "K-means",
           "models": learned_provenance(config.picking),
           "picking_settings_changed": changed_settings(config.picking),
           "detector_box_merge_iou": config.detector.box_merge_iou,
           "detector_test_time_flip": config.detector.test_time_flip,
           "conditions": rows, "wall_s": round(time.perf_counter() - t0, 1)}
    if args.per_stem:
        out["per_stem"] = args.per_stem
    if not args.json:
        for r in rows:
            print(f"{r['condition']:<18} stems {r['stems']:>4}  pick_success {r['pick_success']:.4f}  "
                  f"target precision {r['target_precision']:.4f}  detected {r['detected_share']:.4f}")
    print(json.dumps(out, sort_keys=True))
    return 0

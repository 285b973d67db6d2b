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
the last line on stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from tomato_edge_tools._condition_args import add_condition_arguments, requested_conditions
from tomato_edge_tools.eval_picking import (
    ON_MASK_PX,
    WITHIN_3D_MM,
    build_config,
    learned_provenance,
    mask_distance_px,
    share,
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


def score_scene(scene, results) -> dict[str, int]:
    """Counts of one scene: labelled stems, stems picked, targets sent and targets that picked a stem."""
    from edge.types import PickStatus

    stems = scene.labelled
    picked = [False] * len(stems)
    sent = good = 0
    for res in results:
        if res.status is not PickStatus.OK:
            continue
        sent += 1
        for i, truth in enumerate(stems):
            err = float(np.linalg.norm(np.asarray(res.xyz_cam_mm) - np.asarray(truth.pick_xyz_cam_mm)))
            if not picked[i] and mask_distance_px(truth.mask, *res.uv_px) <= ON_MASK_PX and err <= WITHIN_3D_MM:
                picked[i] = True
                good += 1
                break
    return {"stems": len(stems), "picked": sum(picked), "targets": sent, "good_targets": good}


def stems_detected(scene, dets) -> int:
    """Labelled stems of ``scene`` with a detection box of IoU >= MATCH_IOU."""
    from edge.detect.postprocess import box_iou

    if len(dets) == 0:
        return 0
    return sum(float(box_iou(np.asarray(s.box_xyxy_px, np.float32), dets.xyxy_px).max()) >= MATCH_IOU
               for s in scene.labelled)


def evaluate_condition(name: str, detector, config, scenes: int, seed: int, bar) -> dict:
    """One condition's row: its scenes detected, picked and scored."""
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
    rows = [evaluate_condition(n, detector, config, args.scenes, args.scene_seed, bar) for n in names]
    bar.close()
    out = {"pick_success": rows[0]["pick_success"], "target_precision": rows[0]["target_precision"],
           "detector": detector.source, "detector_sha256": detector.card.sha256[:12],
           "trained_on": detector.card.training_data,
           "input_size": detector.card.describe_input(),
           "input_normalisation": detector.input_normalisation,
           "scenes_per_condition": args.scenes,
           "scene_seed": args.scene_seed, "segmenter": "stem map" if config.picking.stem_map else "K-means",
           "models": learned_provenance(config.picking),
           "conditions": rows, "wall_s": round(time.perf_counter() - t0, 1)}
    if not args.json:
        for r in rows:
            print(f"{r['condition']:<18} stems {r['stems']:>4}  pick_success {r['pick_success']:.4f}  "
                  f"target precision {r['target_precision']:.4f}  detected {r['detected_share']:.4f}")
    print(json.dumps(out, sort_keys=True))
    return 0

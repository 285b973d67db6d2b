"""``tomato-edge run``: load the config, then run frames through the whole path.

This is the main job as far as it is built: frames from the synthetic D455 ->
stem detector -> picking path -> targets, reported one JSON line per frame on
stdout. ``--demo`` runs it on the embedded defaults: synthetic scenes and the
shipped model; where no model is shipped yet (or its runtime is missing) the demo
says so and falls back to the synthetic camera's ground-truth boxes.
The threaded appliance loop with the watchdog and the live link replaces the
body of :func:`main`; the command line stays.
"""

from __future__ import annotations

import argparse
import json
import logging
import time

from edge.config import AppConfig, load_config
from edge.errors import CameraError, ModelError
from edge.types import Detections, PickStatus, Target

logger = logging.getLogger(__name__)

DEMO_FRAMES = 20


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", metavar="FILE", help="YAML config (every key has a default)")
    p.add_argument("--demo", action="store_true",
                   help="embedded defaults: synthetic camera, shipped model, no serial port opened")
    p.add_argument("--frames", type=int, default=None,
                   help=f"stop after N frames (demo default {DEMO_FRAMES}; else service.max_frames)")


def _frames(cfg: AppConfig, limit: int | None):
    if cfg.camera.source != "synthetic":
        raise CameraError(f"camera source {cfg.camera.source!r} is not available in this build; "
                          "use camera.source: synthetic")
    from edge.sim.scene import render_scene

    i = 0
    while limit is None or i < limit:
        yield render_scene(cfg.camera.seed + i, seq=i, t_capture_s=time.monotonic())
        i += 1


def targets_of(results, frame) -> list[Target]:
    """Targets from measured picking points only (safety rule: nothing unmeasured)."""
    return [Target(frame.seq, frame.t_capture_s, r.xyz_base_mm, float(min(max(r.score, 0.0), 1.0)))
            for r in results if r.status is PickStatus.OK]


def main(args: argparse.Namespace) -> int:
    cfg = load_config(args.config)
    if args.frames is not None and args.frames < 1:
        raise SystemExit("tomato-edge run: --frames must be at least 1")
    limit = args.frames if args.frames is not None else (DEMO_FRAMES if args.demo else cfg.service.max_frames)
    logging.getLogger().setLevel(args.log_level or cfg.service.log_level)

    from edge.detect.registry import build_detector

    current: dict = {}

    def truth() -> Detections:
        return Detections.from_boxes([s.box_xyxy_px for s in current["scene"].labelled])

    try:
        detector = build_detector(cfg.detector, ground_truth=truth)
    except ModelError as e:
        if not args.demo:
            raise
        logger.warning("no usable %s model (%s); the demo uses the synthetic camera's ground-truth boxes",
                       cfg.detector.backend, e)
        cfg = cfg.model_copy(update={"detector": cfg.detector.model_copy(update={"backend": "oracle"})})
        detector = build_detector(cfg.detector, ground_truth=truth)

    from edge.picking import warm_up
    from firmware_link.api import open_link

    # The ranker only runs on the K-means path, which the stem map replaces.
    warm_up(cfg.picking.feature_space, stem_map=cfg.picking.stem_map,
            stem_ranker=cfg.picking.stem_ranker if cfg.picking.stem_map is None else None)

    totals = {"frames": 0, "detections": 0, "targets": 0}
    reasons: dict[str, int] = {}
    link = open_link(cfg.link)
    link.start()
    try:
        _loop(cfg, limit, detector, link, current, totals, reasons)
    finally:
        link.close()
    counters = link.counters()
    print(json.dumps({"summary": totals, "no_target_reasons": reasons, "backend": cfg.detector.backend,
                      # One TARGETS message per frame, an empty one included ("nothing to pick").
                      "link": {"protocol": cfg.link.protocol,
                               "target_messages_published": counters.targets_published}}))
    return 0


def _loop(cfg, limit, detector, link, current, totals, reasons) -> None:
    from edge.picking.pipeline import pick

    for scene in _frames(cfg, limit):
        current["scene"] = scene
        frame = scene.frame
        t0 = time.perf_counter()
        dets = detector.detect(frame.bgr)
        results = pick(frame, dets, cfg)
        targets = targets_of(results, frame)
        ms = (time.perf_counter() - t0) * 1e3
        for r in results:
            if r.status is not PickStatus.OK:
                reasons[r.status.value] = reasons.get(r.status.value, 0) + 1
        totals["frames"] += 1
        totals["detections"] += len(dets)
        totals["targets"] += len(targets)
        # The link takes at most 8 per frame; the best-scored go first.
        best = sorted(targets, key=lambda t: -t.score)[:8]
        link.publish(frame.seq, int(frame.t_capture_s * 1e6),
                     [(*t.xyz_base_mm, t.score, t.flags) for t in best])
        print(json.dumps({"seq": frame.seq, "detections": len(dets), "targets": [
            {"xyz_base_mm": [round(c, 1) for c in t.xyz_base_mm], "score": round(t.score, 3)} for t in targets],
            "ms": round(ms, 1)}), flush=True)

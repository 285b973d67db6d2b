"""``tomato-edge report``: one self-contained HTML page of how well the appliance does.

Source, one of:

* ``--data DATA_YAML``: a labelled YOLO data set (``--split``, default val); with
  the depth and ground truth ``tomato-edge synth`` writes beside the images, the
  picking path is scored too;
* ``--synthetic N``: N fresh synthetic scenes from ``--seed`` (full truth);
* ``--recording FILE``: a ``.db3`` or ``.bag`` recording (no truth: detections,
  the picking path's outcomes and the latency only).

``--out DIR`` receives ``report.html`` (plots as inline SVG, pictures as ``data:``
URIs, nothing fetched from a network) and ``report.json`` (the same figures, no
pictures), each written whole and then moved into place. A progress bar goes to
stderr and one JSON line to stdout. What is measured and how: :mod:`edge.operator.
report_data`; the page: :mod:`tomato_edge_tools._report_html`.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

from tqdm import tqdm

from edge.config import AppConfig, load_config
from edge.errors import UsageError
from edge.types import Detections
from tomato_edge_tools import _report_data as report_data
from tomato_edge_tools import _report_html as report_html

logger = logging.getLogger(__name__)

HTML_NAME, JSON_NAME = "report.html", "report.json"


def add_arguments(p: argparse.ArgumentParser) -> None:
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--data", metavar="DATA_YAML", help="labelled YOLO data set (synth's depth and gt used if there)")
    src.add_argument("--synthetic", type=int, metavar="N", help="N fresh synthetic scenes, with full ground truth")
    src.add_argument("--recording", metavar="FILE", help="a .db3 or .bag recording (no ground truth)")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for report.html and report.json")
    p.add_argument("--config", metavar="FILE", help="YAML config: detector, picking, geometry, camera sections")
    p.add_argument("--split", default="val", help="data set split (default: val)")
    p.add_argument("--limit", type=int, default=None, help="only the first N images of the split")
    p.add_argument("--seed", type=int, default=1000, help="first synthetic scene's seed (default 1000)")
    p.add_argument("--worst", type=int, default=6, help="frames in the gallery of worst misses (default 6)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def _check_args(args: argparse.Namespace) -> None:
    if args.synthetic is not None and args.synthetic < 1:
        raise UsageError(f"--synthetic must be at least 1, got {args.synthetic}")
    if args.limit is not None and args.limit < 1:
        raise UsageError(f"--limit must be at least 1, got {args.limit}")
    if not 0 <= args.worst <= 50:
        raise UsageError(f"--worst must be in 0..50, got {args.worst}")
    if args.recording is not None and not Path(args.recording).is_file():
        raise UsageError(f"--recording {args.recording}: no such file")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out} is a file; give a folder")


def _source(args: argparse.Namespace, cfg: AppConfig) -> tuple[str, int | None, object]:
    """(description, frame count or None, iterator of samples)."""
    if args.synthetic is not None:
        return (f"{args.synthetic} synthetic scenes from seed {args.seed}", args.synthetic,
                report_data.synthetic_samples(args.synthetic, args.seed))
    if args.data is not None:
        ds, images = report_data.dataset_images(args.data, args.split, args.limit)
        return (f"data set {ds.yaml_path}, split {args.split} ({len(images)} images)", len(images),
                report_data.dataset_samples(ds, images))
    return f"recording {args.recording}", None, report_data.recording_samples(Path(args.recording), cfg.camera)


def _detector(cfg: AppConfig, synthetic: bool, current: list):
    """The configured detector at evaluation thresholds; true boxes (oracle) only for synthetic scenes."""
    from edge.detect.registry import build_detector
    from tomato_edge_tools.evaluate import EVAL_CONF, EVAL_IOU, EVAL_MAX_DET

    if cfg.detector.backend == "oracle" and not synthetic:
        raise UsageError("detector.backend oracle has true boxes only for synthetic scenes; set detector.backend "
                         "to openvino or onnxruntime")
    if cfg.detector.backend == "openvino":
        from edge.detect.openvino_telemetry import disable_openvino_telemetry

        disable_openvino_telemetry()
    det_cfg = cfg.detector.model_copy(update={"conf_threshold": EVAL_CONF, "iou_threshold": EVAL_IOU,
                                              "max_detections": EVAL_MAX_DET, "box_merge_iou": None})
    return build_detector(det_cfg, ground_truth=lambda: Detections.from_boxes(current[0].labels_xyxy_px))


def _describe(cfg: AppConfig) -> tuple[str, str]:
    d = cfg.detector
    det = "true boxes (oracle)" if d.backend == "oracle" else (
        f"{d.backend}, {d.model_path or 'shipped model'} ({d.precision}), picking at conf >= {d.conf_threshold}")
    pick = (f"stem map {cfg.picking.stem_map}" if cfg.picking.stem_map is not None
            else f"K-means ({cfg.picking.feature_space})")
    return det, pick


def evaluate(args: argparse.Namespace, cfg: AppConfig, work: Path) -> tuple[dict, dict]:
    """Run the source through the detector and the picking path; (meta, summary)."""
    from edge.operator.detect_cmd import DetectRun
    from edge.picking import warm_up

    description, total, samples = _source(args, cfg)
    current: list = [None]
    detector = _detector(cfg, args.synthetic is not None, current)
    # As the appliance does before its first frame, so that frame's pick time is not the load's.
    warm_up(cfg.picking.feature_space, stem_map=cfg.picking.stem_map,
            stem_ranker=cfg.picking.stem_ranker if cfg.picking.stem_map is None else None)
    run = DetectRun(cfg, detector, work, figures=False)   # its pick keeps the images the gallery draws
    ev = report_data.Evaluation(detector, lambda frame, dets: run.pick(frame, dets, None),
                                (cfg.detector.conf_threshold, cfg.detector.iou_threshold,
                                 cfg.detector.max_detections, cfg.detector.box_merge_iou), worst=args.worst)
    with tqdm(total=total, unit="frame", file=sys.stderr, disable=args.no_progress, desc="report") as bar:
        t0 = time.perf_counter()
        for sample in samples:
            current[0] = sample
            ev.add(sample, (time.perf_counter() - t0) * 1e3)
            bar.update(1)
            t0 = time.perf_counter()
    det, pick = _describe(cfg)
    meta = {"source": description, "detector": det, "picking": pick,
            "written": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    return meta, ev.summary()


def _write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".partial", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)   # mkstemp makes it private; a report is for sharing
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def main(args: argparse.Namespace) -> int:
    _check_args(args)
    cfg = load_config(args.config)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    meta, summary = evaluate(args, cfg, out)
    if not summary["frames"]:
        raise UsageError(f"{meta['source']}: no frame to report on")
    _write(out / HTML_NAME, report_html.render(meta, summary))
    figures = {k: v for k, v in summary.items() if k != "worst"}
    figures["worst"] = [{k: v for k, v in w.items() if k != "jpeg_base64"} for w in summary["worst"]]
    _write(out / JSON_NAME, json.dumps({"meta": meta, **figures}, indent=1))
    det, pick = summary["detection"] or {}, summary["picking"] or {}
    print(json.dumps({"html": str(out / HTML_NAME), "json": str(out / JSON_NAME), "frames": summary["frames"],
                      "mAP50": det.get("mAP50"), "pick_success": pick.get("success"),
                      "depth_within_2_5mm": pick.get("depth_within_2_5mm")}), flush=True)
    return 0

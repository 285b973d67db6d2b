"""``tomato-edge detect``: the detector and the picking path on photos or recordings.

For each photo (with its aligned 16-bit depth PNG, or none) and each frame of each
recording (played through librealsense, as the service would see it), the
configured detector finds the stems and the picking path finds each one's point;
``--out`` receives one annotated image per photo or frame
(:mod:`edge.operator.annotate`: box, stem mask, skeleton, point, depth and
coordinates, as the paper's Fig. 9 and 10), with ``--figures`` the per-stem Fig. 8
and Fig. 9 panels (:mod:`edge.picking.debug`), and one row per stem in
``detections.csv`` and ``detections.json``. A line of totals goes to stdout and a
progress bar to stderr.

Inputs are checked before the model is loaded (:mod:`edge.operator.inputs`). The
run writes into a hidden folder inside ``--out`` and moves its files into place only
once every input has been processed, the JSON last: a run that stops half way (a bad
file, a damaged recording, Ctrl-C) leaves no results that look complete.
"""

from __future__ import annotations

import argparse
import csv
import json
import logging
import os
import shutil
import sys
import tempfile
from pathlib import Path

import cv2
from tqdm import tqdm

from edge.camera.protocol import EndOfRecording
from edge.config import AppConfig, load_config
from edge.errors import UsageError
from edge.operator.annotate import annotate
from edge.operator.inputs import (
    InputError,
    RecordingInput,
    StillInput,
    check_still,
    load_intrinsics,
    plan_inputs,
    still_frame,
)
from edge.picking import debug as debug_io
from edge.picking.geometry import check_rigid
from edge.picking.pipeline import pick_one
from edge.picking.segmenter import segmenter_for
from edge.types import Detections, Frame, PickResult, PickStatus

logger = logging.getLogger(__name__)

CSV_NAME, JSON_NAME = "detections.csv", "detections.json"
ANNOTATED, FIGURES = "annotated", "figures"
COLUMNS = ("source", "frame", "stem", "status", "reason", "score", "x1_px", "y1_px", "x2_px", "y2_px",
           "u_px", "v_px", "depth_mm", "depth_source", "x_cam_mm", "y_cam_mm", "z_cam_mm",
           "x_base_mm", "y_base_mm", "z_base_mm", "depth_given", "annotated")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("paths", nargs="+", metavar="PATH", help="photos (.jpg, .png, ...) and recordings (.db3, .bag)")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for the annotated images, CSV and JSON")
    p.add_argument("--depth", nargs="+", metavar="DEPTH",
                   help="aligned 16-bit depth PNGs in millimetres, one per photo in the same order")
    p.add_argument("--intrinsics", metavar="YAML",
                   help="colour intrinsics of the photos (fx, fy, cx, cy, width, height, optional coeffs); "
                        "default: the D455's, scaled to the photo")
    p.add_argument("--config", metavar="FILE", help="YAML config: detector, picking and geometry sections")
    p.add_argument("--figures", action="store_true", help="also write the per-stem Fig. 8 and Fig. 9 panels")


def _round(values, nd: int = 2):
    return [None] * 3 if values is None else [round(float(v), nd) for v in values]


def result_row(source: str, frame: int | None, stem: int, res: PickResult, depth_given: bool,
               annotated: str) -> dict:
    """One stem's result as a flat row (the CSV's columns; the JSON's entries)."""
    u, v = _round(res.uv_px, 1) if res.uv_px is not None else (None, None)
    cam, base = _round(res.xyz_cam_mm), _round(res.xyz_base_mm)
    values = (source, frame, stem, res.status.value, res.reason, round(res.score, 4), *_round(res.box_xyxy_px, 1),
              u, v, None if res.depth_mm is None else round(res.depth_mm, 2), res.depth_source, *cam, *base,
              depth_given, annotated)
    return dict(zip(COLUMNS, values, strict=True))


class DetectRun:
    """One run: the detector and picking settings, the work folder, and the rows so far."""

    def __init__(self, cfg: AppConfig, detector, work: Path, *, figures: bool) -> None:
        self.cfg = cfg
        self.detector = detector
        self.work = work
        self.figures = figures
        self.T = check_rigid(cfg.geometry.T_base_cam)
        self.segmenter = segmenter_for(cfg.picking)
        self.rows: list[dict] = []
        self.inputs: list[dict] = []
        self._names: set[str] = set()

    def _name(self, stem: str) -> str:
        name, n = stem, 1
        while name in self._names:
            n += 1
            name = f"{stem}-{n}"
        self._names.add(name)
        return name

    def pick(self, frame: Frame, dets: Detections, figures_dir: Path | None) -> list[PickResult]:
        """The picking path on every box, with the images kept for drawing.

        :func:`edge.picking.pipeline.pick` keeps them only when it writes debug
        figures, so its loop is run here with ``keep_images`` on.
        """
        results = []
        for i in range(len(dets)):
            res = pick_one(frame, dets.xyxy_px[i], float(dets.score[i]), self.cfg.picking, self.cfg.geometry,
                           self.T, segmenter=self.segmenter, keep_images=True)
            if figures_dir is not None:
                debug_io.write_figures(figures_dir, frame, i, res)
            results.append(res)
        return results

    def process(self, frame: Frame, source: Path, frame_no: int | None, depth_given: bool, depth: str | None) -> None:
        """Detect, pick, draw and record one frame."""
        stem = source.stem if frame_no is None else f"{source.stem}_{frame_no:06d}"
        name = self._name(stem)
        figures_dir = self.work / FIGURES / name if self.figures else None
        results = self.pick(frame, self.detector.detect(frame.bgr), figures_dir)
        title = source.name if frame_no is None else f"{source.name} frame {frame_no}"
        rel = f"{ANNOTATED}/{name}.png"
        (self.work / ANNOTATED).mkdir(exist_ok=True)
        if not cv2.imwrite(str(self.work / rel), annotate(frame, results, title=title, depth_given=depth_given)):
            raise UsageError(f"cannot write {self.work / rel}")
        if not results:
            logger.info("%s: no stems detected (the annotated image is written, with no rows)", title)
        self.rows += [result_row(str(source), frame_no, i, r, depth_given, rel) for i, r in enumerate(results)]
        intr = frame.intrinsics
        self.inputs.append({"source": str(source), "frame": frame_no, "depth": depth, "annotated": rel,
                            "stems": len(results), "intrinsics": {"width": intr.width_px, "height": intr.height_px,
                                                                  "fx": intr.fx_px, "fy": intr.fy_px,
                                                                  "cx": intr.cx_px, "cy": intr.cy_px,
                                                                  "coeffs": list(intr.coeffs), "model": intr.model}})

    def summary(self) -> dict:
        by_status: dict[str, int] = {}
        for row in self.rows:
            by_status[row["status"]] = by_status.get(row["status"], 0) + 1
        return {"images": len(self.inputs), "stems": len(self.rows), "targets": by_status.get(PickStatus.OK.value, 0),
                "by_status": by_status}

    def write_tables(self) -> None:
        with open(self.work / CSV_NAME, "w", newline="", encoding="utf-8") as fh:
            writer = csv.DictWriter(fh, fieldnames=COLUMNS)
            writer.writeheader()
            writer.writerows(self.rows)
        with open(self.work / JSON_NAME, "w", encoding="utf-8") as fh:
            json.dump({"summary": self.summary(), "inputs": self.inputs, "results": self.rows}, fh, indent=1)


def run_recording(run: DetectRun, item: RecordingInput, bar: tqdm) -> None:
    """Every frame of a recording, in order, through the playback camera."""
    from edge.camera.playback import PlaybackCamera

    cam_cfg = run.cfg.camera.model_copy(update={"playback_real_time": False})
    with PlaybackCamera(cam_cfg, path=item.path) as cam:
        while True:
            try:
                frame = cam.read(timeout_s=cam_cfg.open_timeout_s)
            except EndOfRecording:
                break
            run.process(frame, item.path, frame.seq, True, "recorded")
            bar.update(1)


def publish(work: Path, out: Path) -> None:
    """Move the finished run's files from ``work`` into ``out``: images, then CSV, JSON last."""
    for name in (JSON_NAME, CSV_NAME):
        (out / name).unlink(missing_ok=True)
    for sub in (ANNOTATED, FIGURES):
        for f in sorted((work / sub).rglob("*")) if (work / sub).is_dir() else []:
            if f.is_file():
                dst = out / sub / f.relative_to(work / sub)
                dst.parent.mkdir(parents=True, exist_ok=True)
                os.replace(f, dst)
    os.replace(work / CSV_NAME, out / CSV_NAME)
    os.replace(work / JSON_NAME, out / JSON_NAME)


def _out_dir(path: str) -> Path:
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} is a file; give a folder")
    out.mkdir(parents=True, exist_ok=True)
    return out


def _check_inputs(plan, given) -> None:
    for item in plan:
        if isinstance(item, StillInput):
            check_still(item, given)
        elif item.path.stat().st_size == 0:
            raise InputError(f"recording {item.path} is empty (0 bytes): it was interrupted before it wrote anything")


def main(args: argparse.Namespace) -> int:
    cfg = load_config(args.config)
    if cfg.detector.backend == "oracle":
        raise UsageError("detector.backend oracle has true boxes only for the synthetic camera; detect needs a "
                         "model: set detector.backend to openvino or onnxruntime")
    given = load_intrinsics(args.intrinsics) if args.intrinsics else None
    plan = plan_inputs(args.paths, args.depth)
    _check_inputs(plan, given)
    photos = [p for p in plan if isinstance(p, StillInput)]
    if given is not None and len(photos) < len(plan):
        logger.info("--intrinsics applies to the photos; recordings carry their own")
    if given is None and photos:
        logger.warning("no --intrinsics: the photos are taken to come from a D455's colour stream; the 3-D "
                       "coordinates are only as good as that guess")
    no_depth = sum(p.depth_path is None for p in photos)
    if no_depth:
        logger.warning("%d photo(s) without depth: their 2-D picking points are drawn, with no depth and no "
                       "3-D coordinates (status no_valid_depth)", no_depth)
    out = _out_dir(args.out)
    from edge.detect.registry import build_detector

    detector = build_detector(cfg.detector)
    work = Path(tempfile.mkdtemp(prefix=".detect-", suffix=".partial", dir=out))
    try:
        run = DetectRun(cfg, detector, work, figures=args.figures)
        total = len(plan) if len(photos) == len(plan) else None
        with tqdm(total=total, unit="frame", file=sys.stderr, disable=None, desc="detect") as bar:
            for seq, item in enumerate(plan):
                if isinstance(item, StillInput):
                    frame = still_frame(item, seq, given)
                    depth = None if item.depth_path is None else str(item.depth_path)
                    run.process(frame, item.path, None, depth is not None, depth)
                    bar.update(1)
                else:
                    run_recording(run, item, bar)
        run.write_tables()
        publish(work, out)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(json.dumps({"out": str(out), **run.summary(), "csv": str(out / CSV_NAME), "json": str(out / JSON_NAME)}),
          flush=True)
    return 0

"""What ``tomato-edge report`` measures: frames in, detection, picking and timing figures out.

Three sources hand over :class:`Sample` objects (a frame and whatever truth is known
about it): a labelled YOLO data set (depth and ground truth beside it when
``tomato-edge synth`` wrote them), fresh synthetic scenes (full truth, stem masks
included), or a recording (no truth). :class:`Evaluation` runs the configured
detector and the picking path on each and keeps the figures.

The detector runs once per frame with the evaluation thresholds of ``model eval``
(confidence 0.001, NMS IoU 0.7, up to 300 boxes), so the precision-recall curve
and mAP are those of :mod:`tomato_edge_tools.evaluate` (boxes in frame pixels, its
``--boxes image``). The picking path then gets what the appliance would: the boxes
at or above the runtime's ``conf_threshold``, after the runtime's own NMS and box
voting (``detector.box_merge_iou``, among the boxes the first pass kept). The
metric functions are the tools' own (``box_iou``, ``match_predictions``,
``DetectionStats``, the picking tolerances of ``eval picking``), imported from the
installed ``tomato_edge_tools``: the report stays comparable with ``model eval``
and ``eval picking`` instead of growing a second set of definitions.

A labelled stem counts as picked successfully when a kept box overlaps its label
with IoU 0.5 or more, the path measured a point there, that point lies within
``WITHIN_3D_MM`` of the true 3-D point and, where the stem's mask is known
(synthetic scenes), within ``ON_MASK_PX`` of the mask: the ``eval picking``
criterion, with the detector in front.
"""

from __future__ import annotations

import base64
import heapq
import itertools
import json
import logging
import time
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from edge.detect.postprocess import suppress
from edge.operator.annotate import annotate
from edge.operator.inputs import StillInput, still_frame
from edge.types import Detections, Frame, Intrinsics, PickResult, PickStatus
from tomato_edge_tools._eval_data import load_data_yaml, read_labels, xywhn_to_xyxy
from tomato_edge_tools._eval_metrics import DetectionStats, box_iou, match_predictions
from tomato_edge_tools.eval_picking import DZ_MM, ON_MASK_PX, WITHIN_3D_MM, mask_distance_px

logger = logging.getLogger(__name__)

MATCH_IOU = 0.5
#: Width of the pictures in the gallery of worst misses.
GALLERY_WIDTH_PX = 960
STAGES = ("read", "detect", "pick")


@dataclass(frozen=True)
class TruthStem:
    """What is known of one labelled stem: its box, its 3-D picking point, its mask if any."""

    box_xyxy_px: tuple[float, float, float, float]
    pick_xyz_cam_mm: tuple[float, float, float] | None
    mask: np.ndarray | None = None


@dataclass(frozen=True)
class Sample:
    """One frame and its truth: ``labels`` None means no boxes known, ``stems`` None no picking truth."""

    frame: Frame
    title: str
    labels_xyxy_px: np.ndarray | None
    stems: list[TruthStem] | None
    depth_given: bool = True


# -- sources ---------------------------------------------------------------------------
def synthetic_samples(count: int, seed: int, options=None) -> Iterator[Sample]:
    """``count`` fresh scenes from ``seed`` upwards, with every labelled stem's truth."""
    from edge.sim.scene import render_scene

    for i in range(count):
        scene = render_scene(seed + i, options, seq=i)
        stems = [TruthStem(tuple(s.box_xyxy_px), tuple(s.pick_xyz_cam_mm), s.mask) for s in scene.labelled]
        boxes = np.asarray([s.box_xyxy_px for s in stems], np.float64).reshape(-1, 4)
        yield Sample(scene.frame, f"scene seed {seed + i}", boxes, stems)


def _beside(image: Path, kind: str, suffix: str) -> Path:
    """The file of ``kind`` (depth, gt) that ``synth`` writes beside an image."""
    parts = list(image.parts)
    idx = len(parts) - 1 - parts[::-1].index("images") if "images" in parts else None
    if idx is None:
        return image.with_suffix(suffix)
    parts[idx] = kind
    return Path(*parts).with_suffix(suffix)


def _truth_of(gt: dict) -> tuple[Intrinsics | None, list[TruthStem]]:
    intr = gt.get("intrinsics")
    intrinsics = Intrinsics(**{**intr, "coeffs": tuple(intr.get("coeffs", (0.0,) * 5))}) if intr else None
    stems = [TruthStem(tuple(s["box_xyxy_px"]), tuple(s["pick_xyz_cam_mm"]) if s.get("pick_xyz_cam_mm") else None)
             for s in gt.get("stems", []) if s.get("labelled")]
    return intrinsics, stems


def dataset_images(data_yaml: str | Path, split: str, limit: int | None) -> tuple[object, list[Path]]:
    """The parsed data set and the images of ``split`` (the first ``limit``)."""
    ds = load_data_yaml(data_yaml)
    images = ds.images(split)
    return ds, images[:limit] if limit else images


def dataset_samples(ds, images: list[Path]) -> Iterator[Sample]:
    """The images of a YOLO data set with their labels, and depth and truth where ``synth`` left them."""
    for seq, image in enumerate(images):
        depth, gt = _beside(image, "depth", ".png"), _beside(image, "gt", ".json")
        intrinsics, stems = _truth_of(json.loads(gt.read_text())) if gt.is_file() else (None, None)
        frame = still_frame(StillInput(image, depth if depth.is_file() else None), seq, intrinsics)
        cls, xywhn = read_labels(image, len(ds.names))
        h, w = frame.bgr.shape[:2]
        yield Sample(frame, image.name, xywhn_to_xyxy(xywhn, w, h), stems, depth.is_file())


def recording_samples(path: Path, camera_cfg) -> Iterator[Sample]:
    """Every frame of a recording, through the playback camera, with no truth."""
    from edge.camera.playback import PlaybackCamera
    from edge.camera.protocol import EndOfRecording

    cfg = camera_cfg.model_copy(update={"playback_real_time": False})
    with PlaybackCamera(cfg, path=path) as cam:
        while True:
            try:
                frame = cam.read(timeout_s=cfg.open_timeout_s)
            except EndOfRecording:
                return
            yield Sample(frame, f"{path.name} frame {frame.seq}", None, None)


# -- evaluation ----------------------------------------------------------------------------
def runtime_subset(dets: Detections, conf: float, iou: float, max_det: int,
                   merge_iou: float | None = None) -> Detections:
    """The boxes the appliance would act on: score at or above ``conf``, then its NMS and box voting."""
    keep = np.flatnonzero(dets.score >= conf)
    if not keep.size:
        return Detections(dets.xyxy_px[keep], dets.score[keep], dets.class_id[keep])
    score, cls = dets.score[keep], dets.class_id[keep]
    boxes, kept = suppress(dets.xyxy_px[keep], score, cls, iou_threshold=iou, max_det=max_det, merge_iou=merge_iou)
    return Detections(boxes, score[kept], cls[kept])


def match_labels(truth_xyxy: np.ndarray, dets: Detections, iou_min: float = MATCH_IOU) -> dict[int, int]:
    """Label index -> detection index: each box, best score first, takes its best free label."""
    if not len(truth_xyxy) or not len(dets):
        return {}
    iou = box_iou(truth_xyxy, dets.xyxy_px)
    taken: dict[int, int] = {}
    for j in np.argsort(-dets.score, kind="stable"):
        free = [(iou[i, j], i) for i in range(len(truth_xyxy)) if i not in taken and iou[i, j] >= iou_min]
        if free:
            taken[max(free)[1]] = int(j)
    return taken


@dataclass
class StemOutcome:
    """One labelled stem's fate: ``kind`` is ok, not_detected, no_target or off."""

    kind: str
    note: str
    dz_mm: float | None = None


def stem_outcome(truth: TruthStem, res: PickResult | None) -> StemOutcome:
    """Compare the path's result on a stem's matched box with the stem's truth."""
    if res is None:
        return StemOutcome("not_detected", "not detected")
    if res.status is not PickStatus.OK:
        return StemOutcome("no_target", f"no target: {res.status.value}")
    if truth.pick_xyz_cam_mm is None:
        return StemOutcome("ok", "picked (no 3-D truth)")
    err = np.asarray(res.xyz_cam_mm) - np.asarray(truth.pick_xyz_cam_mm)
    dist = float(np.linalg.norm(err))
    on_mask = truth.mask is None or mask_distance_px(truth.mask, *res.uv_px) <= ON_MASK_PX
    kind = "ok" if on_mask and dist <= WITHIN_3D_MM else "off"
    note = f"{dist:.1f} mm off in 3-D, dz {err[2]:+.1f} mm" + ("" if on_mask else ", point off the stem")
    return StemOutcome(kind, note, float(err[2]))


#: How bad each outcome is, for ranking the gallery.
SEVERITY = {"not_detected": 3.0, "no_target": 2.0, "off": 1.0, "false_detection": 1.0, "ok": 0.0}


@dataclass
class Evaluation:
    """Accumulates every figure of the report over the samples given to :meth:`add`.

    Parameters
    ----------
    detector : object with ``detect(bgr) -> Detections``
        Built with the evaluation thresholds.
    pick_fn : callable
        ``pick_fn(frame, detections) -> list[PickResult]``, images kept for drawing.
    runtime : (conf, iou, max_det, merge_iou)
        The appliance's thresholds, for the boxes the picking path gets.
    worst : int
        Frames kept for the gallery of worst misses.
    """

    detector: object
    pick_fn: Callable
    runtime: tuple[float, float, int, float | None]
    worst: int = 6
    stats: DetectionStats = field(default_factory=DetectionStats)
    tp50: list = field(default_factory=list)
    conf: list = field(default_factory=list)
    n_labels: int = 0
    outcomes: Counter = field(default_factory=Counter)
    status: Counter = field(default_factory=Counter)
    dz_mm: list = field(default_factory=list)
    ms: dict = field(default_factory=lambda: {s: [] for s in STAGES})
    frames: int = 0
    labelled_frames: int = 0
    truth_frames: int = 0
    masks_known: bool = True
    _gallery: list = field(default_factory=list)
    _tie: Iterator[int] = field(default_factory=itertools.count)

    def add(self, sample: Sample, read_ms: float) -> None:
        """Detect, pick, score and time one sample."""
        t0 = time.perf_counter()
        dets = self.detector.detect(sample.frame.bgr)
        t1 = time.perf_counter()
        kept = runtime_subset(dets, *self.runtime)
        results = self.pick_fn(sample.frame, kept)
        t2 = time.perf_counter()
        for name, ms in zip(STAGES, (read_ms, (t1 - t0) * 1e3, (t2 - t1) * 1e3), strict=True):
            self.ms[name].append(ms)
        self.frames += 1
        self.status.update(r.status.value for r in results)
        if sample.labels_xyxy_px is not None:
            self._score_boxes(sample.labels_xyxy_px, dets)
        if sample.stems is not None:
            notes = self._score_stems(sample, kept, results)
        else:   # no picking truth: the boxes' misses where labels are known, and the path's refusals
            notes = [] if sample.labels_xyxy_px is None else _box_notes(
                match_labels(sample.labels_xyxy_px, kept), len(sample.labels_xyxy_px), kept)
            notes += [(SEVERITY["no_target"], f"box #{i}: no target: {r.status.value}")
                      for i, r in enumerate(results) if r.status is not PickStatus.OK]
        self._keep_if_worst(sample, results, notes)

    def _score_boxes(self, truth: np.ndarray, dets: Detections) -> None:
        self.labelled_frames += 1
        self.stats.add(dets.xyxy_px, dets.score, dets.class_id, truth, np.zeros(len(truth), np.int64))
        order = np.argsort(-dets.score, kind="stable")
        xyxy, score, cls = dets.xyxy_px[order], dets.score[order], dets.class_id[order]
        tp = match_predictions(cls, np.zeros(len(truth), np.int64), box_iou(truth, xyxy), np.array([MATCH_IOU]))
        self.tp50.append(tp[:, 0])
        self.conf.append(score.astype(np.float64))
        self.n_labels += len(truth)

    def _score_stems(self, sample: Sample, kept: Detections, results: list[PickResult]) -> list:
        self.truth_frames += 1
        truth_xyxy = np.asarray([s.box_xyxy_px for s in sample.stems], np.float64).reshape(-1, 4)
        matched = match_labels(truth_xyxy, kept)
        notes = []
        for i, stem in enumerate(sample.stems):
            self.masks_known &= stem.mask is not None
            j = matched.get(i)
            out = stem_outcome(stem, None if j is None else results[j])
            self.outcomes[out.kind] += 1
            if out.dz_mm is not None:
                self.dz_mm.append(out.dz_mm)
            if out.kind != "ok":
                notes.append((SEVERITY[out.kind], f"stem {i}: {out.note}"))
        false = _box_notes(matched, 0, kept)
        self.outcomes["false_detection"] += len(false)
        return notes + false

    def _keep_if_worst(self, sample: Sample, results: list[PickResult], notes: list) -> None:
        severity = sum(s for s, _ in notes)
        if severity <= 0 or self.worst < 1:
            return
        if len(self._gallery) >= self.worst and severity <= self._gallery[0][0]:
            return
        item = (severity, next(self._tie), {"title": sample.title, "severity": severity,
                                             "notes": [n for _, n in notes],
                                             "jpeg_base64": gallery_jpeg(sample, results)})
        heapq.heappush(self._gallery, item) if len(self._gallery) < self.worst else heapq.heapreplace(
            self._gallery, item)

    # -- results ----------------------------------------------------------------------
    def pr_curve(self, points: int = 300) -> dict | None:
        """Precision against recall at IoU 0.5, every prediction a step, thinned to ``points``."""
        if not self.labelled_frames or not self.n_labels:
            return None
        tp = np.concatenate(self.tp50) if self.tp50 else np.zeros(0, bool)
        conf = np.concatenate(self.conf) if self.conf else np.zeros(0)
        order = np.argsort(-conf, kind="stable")
        tpc = np.cumsum(tp[order])
        fpc = np.cumsum(~tp[order])
        recall = tpc / self.n_labels
        precision = tpc / np.maximum(tpc + fpc, 1)
        keep = np.unique(np.linspace(0, len(recall) - 1, min(points, len(recall))).astype(int)) if len(recall) else []
        return {"recall": [0.0, *recall[keep].round(4).tolist()],
                "precision": [1.0, *precision[keep].round(4).tolist()]}

    def picking(self) -> dict | None:
        """Picking figures over the labelled stems, or None without picking truth."""
        if not self.truth_frames:
            return None
        stems = sum(self.outcomes[k] for k in ("ok", "not_detected", "no_target", "off"))
        detected = stems - self.outcomes["not_detected"]
        dz = np.abs(np.asarray(self.dz_mm, np.float64))
        return {"stems": stems, "success": _share(self.outcomes["ok"], stems),
                "detected": _share(detected, stems), "success_of_detected": _share(self.outcomes["ok"], detected),
                "false_detections": self.outcomes["false_detection"],
                "outcomes": {k: self.outcomes[k] for k in ("ok", "off", "no_target", "not_detected")},
                "depth_within_2_5mm": _share(int(np.sum(dz <= DZ_MM)), dz.size),
                "depth_abs_err_mm_median": round(float(np.median(dz)), 3) if dz.size else None,
                "depth_abs_err_mm_p95": round(float(np.percentile(dz, 95)), 3) if dz.size else None,
                "on_mask_checked": self.masks_known, "within_3d_mm": WITHIN_3D_MM, "on_mask_px": ON_MASK_PX}

    def latency(self) -> dict:
        """p50, p90, p99 and mean of each stage, in ms, and the per-frame values."""
        out = {}
        for name, values in self.ms.items():
            a = np.asarray(values, np.float64)
            out[name] = {k: round(float(f(a)), 3) if a.size else None for k, f in (
                ("p50", np.median), ("p90", lambda x: np.percentile(x, 90)),
                ("p99", lambda x: np.percentile(x, 99)), ("mean", np.mean))}
        return out

    def summary(self) -> dict:
        """Every figure of the report, the gallery's pictures included (worst first)."""
        det = self.stats.summary() if self.labelled_frames else None
        return {"frames": self.frames, "detection": det, "pr_curve": self.pr_curve(), "picking": self.picking(),
                "depth_errors_mm": [round(v, 3) for v in self.dz_mm], "status_counts": dict(self.status),
                "latency_ms": self.latency(), "per_frame_ms": {k: [round(v, 3) for v in vs] for k, vs in self.ms.items()},
                "worst": [item for _, _, item in sorted(self._gallery, reverse=True)]}


def _box_notes(matched: dict[int, int], n_labels: int, kept: Detections) -> list[tuple[float, str]]:
    """Gallery notes: labels no box matched (of the first ``n_labels``), boxes on no label."""
    notes = [(SEVERITY["not_detected"], f"stem {i}: not detected") for i in range(n_labels) if i not in matched]
    notes += [(SEVERITY["false_detection"], f"box #{j} ({kept.score[j]:.2f}): no labelled stem there")
              for j in sorted(set(range(len(kept))) - set(matched.values()))]
    return notes


def _share(x: int, d: int) -> float | None:
    return round(x / d, 4) if d else None


def gallery_jpeg(sample: Sample, results: list[PickResult]) -> str:
    """The annotated frame with the true boxes drawn in cyan, downscaled, as base64 JPEG."""
    img = annotate(sample.frame, results, title=sample.title, depth_given=sample.depth_given)
    for x1, y1, x2, y2 in (sample.labels_xyxy_px if sample.labels_xyxy_px is not None else []):
        cv2.rectangle(img, (int(x1), int(y1)), (int(x2), int(y2)), (255, 255, 0), 1, cv2.LINE_AA)
    scale = GALLERY_WIDTH_PX / img.shape[1]
    if scale < 1:
        img = cv2.resize(img, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 82])
    if not ok:
        raise ValueError(f"JPEG encoding of {sample.title} failed")
    return base64.b64encode(buf.tobytes()).decode("ascii")

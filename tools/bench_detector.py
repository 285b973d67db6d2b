"""``tomato-edge bench detector``: detector latency per backend and precision.

Times each backend (ONNX Runtime, OpenVINO) at each precision (FP32, INT8) on the
same 1280x720 frame, split into preprocess, inference and postprocess, and compares
the end-to-end time with ultralytics' own PyTorch CPU ``predict`` of the same weights
on the same frame. The last stdout line is one JSON object::

    {"backends": [{"name", "precision", "pre_ms_p50", "infer_ms_p50", "post_ms_p50",
                   "total_ms_p50", "total_ms_p95"}, ...],
     "speedup_vs_ultralytics": <ultralytics p50 / fastest backend p50>, ...}

With ``--test-time-flip`` each detector is timed a second time with the flip on
(its row has ``"test_time_flip": true``), interleaved with the first, and
``test_time_flip_over_plain_p50`` gives the ratio of the two per backend and precision.

Which model: ``--model`` (an exported FP32 .onnx or an .xml with its card, a model
YAML, or an architecture name); by default the shipped artefacts when present, else
a random-weight FastMLCA-n (YOLOv8n when its YAML is not there). INT8 artefacts that
are not given are made on the fly: ONNX Runtime static QDQ per channel, OpenVINO
``nncf.quantize`` preset MIXED, both with the head's box decode kept float. Random
weights time like trained ones: the cost is in the graph, not the values.

Train-time tool: needs torch and ultralytics for the random model and the
comparison, onnx and nncf for the INT8 versions. Nothing is downloaded.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

from tomato_edge_tools._bench_models import (  # noqa: F401 - re-exported for the tests
    FRAME_HW,
    _head_prefix,
    _offline,
    build_random_yolo,
    calibration_tensors,
    card_for,
    decode_node_names,
    export_fp32,
    model_yaml,
    quantise_onnx,
    quantise_openvino,
    scene_frames,
    synthetic_frame,
)

logger = logging.getLogger(__name__)

BACKENDS = ("onnxruntime", "openvino")
PRECISIONS = ("fp32", "int8")


# --- timing ------------------------------------------------------------------------------

class Timer:
    """Collects per-frame stage times of one contender; ``run()`` does one frame.

    ``run`` returns ((pre_ms, infer_ms, post_ms), what it produced); the total is
    timed around it.
    """

    def __init__(self, run) -> None:
        self.run = run
        self.ms: dict[str, list[float]] = {"pre": [], "infer": [], "post": [], "total": []}
        self.last = None

    def step(self, record: bool = True) -> None:
        t0 = time.perf_counter()
        stages, self.last = self.run()
        total = (time.perf_counter() - t0) * 1e3
        if record:
            for key, ms in zip(self.ms, (*stages, total), strict=True):
                self.ms[key].append(ms)


def detector_timer(det, frame: np.ndarray) -> Timer:
    def run():
        clock = time.perf_counter
        t0 = clock()
        geo = det.preprocess(frame)
        t1 = clock()
        raw = det.infer()
        t2 = clock()
        dets = det.postprocess(raw, geo)
        t3 = clock()
        return ((t1 - t0) * 1e3, (t2 - t1) * 1e3, (t3 - t2) * 1e3), (raw, dets)

    return Timer(run)


def detector_summary(timer: Timer, det) -> dict:
    """Medians, and the boxes above the score threshold (``candidates``) and kept by NMS
    (``detections``): the postprocess time grows with both."""
    from edge.detect.postprocess import decode_yolov8

    raw, dets = timer.last
    candidates = decode_yolov8(raw, conf_threshold=det.config.conf_threshold)[1].size
    return {**_medians(timer.ms), "candidates": int(candidates), "detections": len(dets)}


def ultralytics_timer(yolo, frame: np.ndarray, *, imgsz: int, rect: bool) -> Timer:
    """ultralytics' own PyTorch CPU ``predict``. ``rect=True`` is its default: the frame
    is letterboxed to the smallest stride multiple (640x384 for 1280x720), less work
    than our square input; ``rect=False`` gives it the same square input as ours."""
    def run():
        r = yolo.predict(frame, imgsz=imgsz, device="cpu", conf=0.25, iou=0.45, rect=rect,
                         verbose=False)[0]
        return (r.speed["preprocess"], r.speed["inference"], r.speed["postprocess"]), r

    return Timer(run)


def ultralytics_summary(timer: Timer, *, rect: bool) -> dict:
    import torch

    return {"name": "ultralytics-pytorch", "precision": "fp32", "rect": rect, **_medians(timer.ms),
            "detections": len(timer.last.boxes), "torch": torch.__version__}


def _medians(ms: dict[str, list[float]]) -> dict[str, float]:
    total = np.asarray(ms["total"])
    return {"pre_ms_p50": float(np.median(ms["pre"])), "infer_ms_p50": float(np.median(ms["infer"])),
            "post_ms_p50": float(np.median(ms["post"])), "total_ms_p50": float(np.median(total)),
            "total_ms_p95": float(np.percentile(total, 95)), "total_ms_min": float(total.min())}


def run_interleaved(timers: list, *, iters: int, warmup: int, every: dict | None = None) -> None:
    """Step every timer once per round, ``warmup`` rounds untimed, then ``iters`` timed.

    Round-robin rather than one backend after the other, so that a load change on a
    shared machine hits every contender alike and their ratios stay fair. A timer in
    ``every`` (timer -> k) steps only every k-th round (slow references).
    """
    every = every or {}
    for i in range(warmup + iters):
        for t in timers:
            k = every.get(id(t), 1)
            if i < warmup:
                if i == 0 or k == 1:
                    t.step(record=False)
            elif (i - warmup) % k == 0:
                t.step()


# --- which artefacts ---------------------------------------------------------------------

def shipped_artefacts() -> dict[tuple[str, str], Path]:
    """(backend, precision) -> shipped artefact, for those present."""
    import importlib

    from edge.detect.registry import BACKENDS as REGISTRY
    from edge.detect.shipped import shipped_models_dir
    from edge.errors import ModelError

    try:
        root = shipped_models_dir()
    except ModelError:
        return {}
    found = {}
    for backend in BACKENDS:
        try:  # each backend names its own shipped files
            module = importlib.import_module(REGISTRY[backend].target.partition(":")[0])
        except ImportError:
            continue
        for precision, name in module.DEFAULT_MODELS.items():
            if (root / name).is_file():
                found[(backend, precision)] = root / name
    return found


def _torch_weights(args):
    if not args.weights:
        return None
    _offline()
    from ultralytics import YOLO

    return YOLO(args.weights)


def plan_artefacts(args, workdir: Path, frames: list[np.ndarray], notes: list[str]):
    """Decide the artefact of every (backend, precision), making what is missing.

    Returns
    -------
    artefacts : dict
        (backend, precision) -> path.
    yolo : ultralytics.YOLO or None
        The PyTorch model of the same weights, for the comparison.
    source : dict
        What the model is, for the JSON.
    """
    from edge.detect.card import load_card, sha256_of, write_card

    model = args.model
    if model and Path(model).suffix in (".onnx", ".xml"):
        path = Path(model)
        card = load_card(path)
        artefacts = {(b, card.precision): path for b in BACKENDS if b == "openvino" or path.suffix == ".onnx"}
        fp32_onnx = path if (path.suffix == ".onnx" and card.precision == "fp32") else None
        source = {"model": str(path), "arch": card.arch, "random_weights": False}
        yolo = _torch_weights(args)
    elif model is None and (shipped := shipped_artefacts()):
        artefacts = dict(shipped)
        fp32_onnx = shipped.get(("onnxruntime", "fp32"))
        source = {"model": "shipped", "files": sorted({p.name for p in shipped.values()}),
                  "random_weights": False}
        yolo = _torch_weights(args)
    else:
        yaml_path, scale = model_yaml(model)
        yolo = build_random_yolo(yaml_path, workdir, imgsz=args.imgsz, scale=scale, frames=frames)
        fp32_onnx = export_fp32(yolo, imgsz=args.imgsz)["onnx"]
        artefacts = {(b, "fp32"): fp32_onnx for b in BACKENDS}
        source = {"model": yaml_path.name, "scale": scale, "random_weights": True}
    if yolo is None:
        notes.append("no PyTorch weights (--weights) for this model: no ultralytics comparison")

    need_int8 = [b for b in BACKENDS if (b, "int8") not in artefacts]
    if "int8" not in args.precisions or not need_int8:
        return artefacts, yolo, source
    if fp32_onnx is None:
        notes.append(f"no FP32 ONNX to quantise: INT8 not benched on {need_int8}")
        return artefacts, yolo, source
    fp32_card = load_card(fp32_onnx)
    calib = calibration_tensors(fp32_card.network_hw, scene_frames(args.calib_images, seed=1000)[0])
    made = {"onnxruntime": (quantise_onnx, workdir / "int8_qdq.onnx"),
            "openvino": (quantise_openvino, workdir / "int8_nncf.xml")}
    for backend in need_int8:
        quantise, out = made[backend]
        try:
            quantise(fp32_onnx, out, calib)
        except ImportError as e:
            notes.append(f"INT8 for {backend} not made ({e.name} missing)")
            continue
        fmt = "openvino" if out.suffix == ".xml" else "onnx"
        write_card(out, fp32_card.model_copy(update={"precision": "int8", "format": fmt,
                                                     "sha256": sha256_of(out)}))
        artefacts[(backend, "int8")] = out
        notes.append(f"{backend} int8 made on the fly from {fp32_onnx.name} "
                     f"({len(calib)} calibration frames)")
    return artefacts, yolo, source


def _compared_detector(path: Path, threads: int):
    """A ``--compare`` artefact's detector (OpenVINO for .xml, ONNX Runtime for .onnx) and its row's labels."""
    from edge.detect import DetectorConfig, build_detector
    from edge.detect.card import load_card

    if path.suffix not in (".onnx", ".xml"):
        raise SystemExit(f"bench detector: --compare {str(path)!r} is not an .onnx or .xml artefact")
    card = load_card(path)   # a missing file, card or hash is a ModelConfigError, exit 78
    backend = "openvino" if path.suffix == ".xml" else "onnxruntime"
    det = build_detector(DetectorConfig(backend=backend, model_path=str(path), threads=threads,
                                        precision=card.precision))
    return det, {**_row_labels(det, backend, str(path)), "compared": True}


def _row_labels(det, backend: str, model: str) -> dict:
    """What a benched detector's row says it is: backend, precision, model, input, the runtime's precision."""
    row = {"name": backend, "precision": det.card.precision, "model": model, "input": det.card.describe_input()}
    if hasattr(det.engine, "precision"):
        row["runtime_precision"] = det.engine.precision
    return row


# --- command -----------------------------------------------------------------------------

def add_arguments(parser: argparse.ArgumentParser) -> None:
    arg = parser.add_argument
    arg("--json", action="store_true", help="print only the JSON object")
    arg("--model", default=None, help="FP32 .onnx or .xml with its card, a model YAML, or an arch name "
        "(default: the shipped artefacts, else a random-weight FastMLCA-n)")
    arg("--weights", default=None, help="PyTorch checkpoint of the same weights, for the ultralytics "
        "comparison when --model is an artefact")
    arg("--imgsz", type=int, default=640, help="network input size (default 640)")
    arg("--threads", type=int, default=2, help="runtime threads (default 2)")
    arg("--iters", type=int, default=100, help="timed frames per backend (default 100)")
    arg("--warmup", type=int, default=10, help="untimed frames first (default 10)")
    arg("--ultralytics-iters", type=int, default=30, help="timed frames of ultralytics predict (default 30)")
    arg("--backends", default=",".join(BACKENDS), help="comma list (default: both)")
    arg("--precisions", default=",".join(PRECISIONS), help="comma list (default: fp32,int8)")
    arg("--calib-images", type=int, default=16, help="INT8 calibration frames (default 16)")
    arg("--workdir", default=None, help="keep the made artefacts here (default: a temp dir)")
    arg("--compare", action="append", default=None, metavar="ARTEFACT",
        help="also time this .onnx (ONNX Runtime) or .xml (OpenVINO) artefact, interleaved with the others "
             "on the same frame, so that two models compare as a ratio of one run (repeatable); compare "
             "within one backend (--backends): two runtimes' thread pools in one process slow each other")
    arg("--test-time-flip", action="store_true",
        help="also time each detector with detector.test_time_flip on, interleaved with it, and give the ratio "
             "of the two (test_time_flip_over_plain_p50)")


def run_bench(args) -> dict:
    """Run the benchmark described by the parsed ``args``; the JSON object."""
    _offline()
    from edge.detect import DetectorConfig, build_detector
    from edge.errors import ModelError

    args.precisions = [p for p in str(args.precisions).split(",") if p]
    backends = [b for b in str(args.backends).split(",") if b]
    unknown = sorted(set(backends) - set(BACKENDS)) + sorted(set(args.precisions) - set(PRECISIONS))
    if unknown:
        raise SystemExit(f"bench detector: unknown backend or precision {unknown}; "
                         f"backends {list(BACKENDS)}, precisions {list(PRECISIONS)}")
    notes: list[str] = []
    load_before = os.getloadavg()[0]
    frames, frame_source = scene_frames(1)
    frame = frames[0]
    with tempfile.TemporaryDirectory(prefix="bench-detector-") as tmp:
        workdir = Path(args.workdir) if args.workdir else Path(tmp)
        workdir.mkdir(parents=True, exist_ok=True)
        artefacts, yolo, source = plan_artefacts(args, workdir, frames, notes)
        timers, metas = [], []
        for backend in backends:
            for precision in args.precisions:
                path = artefacts.get((backend, precision))
                if path is None:
                    notes.append(f"{backend} {precision}: no artefact, not benched")
                    continue
                cfg = DetectorConfig(backend=backend, model_path=str(path), threads=args.threads,
                                     precision=precision)
                try:
                    det = build_detector(cfg)
                except ModelError as e:
                    notes.append(f"{backend} {precision}: {e}")
                    continue
                timers.append(detector_timer(det, frame))
                metas.append((_row_labels(det, backend, path.name), det))
                if args.test_time_flip:
                    flip = build_detector(cfg.model_copy(update={"test_time_flip": True}))
                    timers.append(detector_timer(flip, frame))
                    metas.append(({**_row_labels(flip, backend, path.name), "test_time_flip": True,
                                   "compared": True}, flip))
        for path in args.compare or []:
            det, meta = _compared_detector(Path(path), args.threads)
            timers.append(detector_timer(det, frame))
            metas.append((meta, det))
        refs, every = [], {}
        if yolo is not None:
            import torch

            torch.set_num_threads(args.threads)
            # At the artefacts' own size (their card's imgsz), so that the comparison is like for like.
            ref_imgsz = metas[0][1].card.imgsz if metas else args.imgsz
            refs = [ultralytics_timer(yolo, frame, imgsz=ref_imgsz, rect=rect) for rect in (True, False)]
            k = max(1, args.iters // max(1, args.ultralytics_iters))
            every = {id(r): k for r in refs}
        run_interleaved(timers + refs, iters=args.iters, warmup=args.warmup, every=every)
        rows = [{**meta, **detector_summary(t, det)} for (meta, det), t in zip(metas, timers, strict=True)]
        ref, ref_square = ((ultralytics_summary(refs[0], rect=True), ultralytics_summary(refs[1], rect=False))
                           if refs else (None, None))
    own = [r for r in rows if not r.get("compared")]   # --compare rows are beside the speed-up, not in it
    fastest = min(own, key=lambda r: r["total_ms_p50"]) if own else None
    speedup = (ref["total_ms_p50"] / fastest["total_ms_p50"]) if (ref and fastest) else None
    flipped = {(r["name"], r["precision"]): r for r in rows if r.get("test_time_flip")}
    flip_ratio = {f"{r['name']} {r['precision']}": round(flipped[r["name"], r["precision"]]["total_ms_p50"]
                                                          / r["total_ms_p50"], 2)
                  for r in own if (r["name"], r["precision"]) in flipped}
    return {
        "backends": [_rounded(r) for r in rows],
        "speedup_vs_ultralytics": None if speedup is None else round(speedup, 2),
        "fastest": None if fastest is None else f"{fastest['name']} {fastest['precision']}",
        "ultralytics": None if ref is None else _rounded(ref),
        "ultralytics_square_input": None if ref_square is None else _rounded(ref_square),
        "speedup_vs_ultralytics_square_input": (
            None if not (ref_square and fastest) else round(ref_square["total_ms_p50"] / fastest["total_ms_p50"], 2)),
        "test_time_flip_over_plain_p50": flip_ratio or None,
        "model": source, "imgsz": args.imgsz, "threads": args.threads, "iters": args.iters,
        "frame_hw": list(frame.shape[:2]), "frame": frame_source, "machine": _machine(),
        "load_avg_1m": [round(load_before, 2), round(os.getloadavg()[0], 2)], "notes": notes,
    }


def _rounded(row: dict) -> dict:
    return {k: (round(v, 3) if isinstance(v, float) else v) for k, v in row.items()}


def _machine() -> dict:
    cpu = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            cpu = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), cpu)
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version()}


def main(args) -> int:
    result = run_bench(args)
    if not args.json:
        for r in result["backends"] + [r for r in (result["ultralytics"], result["ultralytics_square_input"]) if r]:
            name = r["name"] + {True: " rect", False: " square"}.get(r.get("rect"), "")
            print(f"{name:26s} {r['precision']:4s} pre {r['pre_ms_p50']:6.2f} infer {r['infer_ms_p50']:7.2f} "
                  f"post {r['post_ms_p50']:5.2f} total {r['total_ms_p50']:7.2f} (p95 {r['total_ms_p95']:7.2f}) ms")
        print(f"speed-up of {result['fastest']} over ultralytics predict: {result['speedup_vs_ultralytics']}x")
    print(json.dumps(result))
    return 0 if result["backends"] else 1

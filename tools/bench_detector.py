"""``tomato-edge bench detector``: detector latency per backend and precision.

Times each backend (ONNX Runtime, OpenVINO) at each precision (FP32, INT8) on the
same 1280x720 frame, split into preprocess, inference and postprocess, and compares
the end-to-end time with ultralytics' own PyTorch CPU ``predict`` of the same weights
on the same frame. The last stdout line is one JSON object::

    {"backends": [{"name", "precision", "pre_ms_p50", "infer_ms_p50", "post_ms_p50",
                   "total_ms_p50", "total_ms_p95"}, ...],
     "speedup_vs_ultralytics": <ultralytics p50 / fastest backend p50>, ...}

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
import re
import tempfile
import time
from pathlib import Path

import numpy as np

logger = logging.getLogger(__name__)

FRAME_HW = (720, 1280)
BACKENDS = ("onnxruntime", "openvino")
PRECISIONS = ("fp32", "int8")


# --- inputs ------------------------------------------------------------------------------

def synthetic_frame(seed: int, hw: tuple[int, int] = FRAME_HW) -> np.ndarray:
    """A frame-like BGR image: noisy background, red fruit, green stems.

    Parameters
    ----------
    seed : int
    hw : (int, int)
        Height and width in pixels.
    """
    import cv2

    h, w = hw
    rng = np.random.default_rng(seed)
    img = rng.integers(30, 110, (h, w, 3), dtype=np.uint8)
    img = cv2.GaussianBlur(img, (0, 0), 3)
    for _ in range(12):
        c = (int(rng.integers(0, w)), int(rng.integers(0, h)))
        r = int(rng.integers(max(2, h // 25), max(3, h // 8)))
        cv2.circle(img, c, r, tuple(int(v) for v in rng.integers((10, 10, 120), (80, 80, 255))), -1)
        cv2.line(img, (c[0], c[1] - r - h // 6), (c[0] + int(rng.integers(-20, 20)), c[1] - r),
                 (40, 150, 60), max(2, h // 150))
    return img


def scene_frames(n: int, seed: int = 0) -> tuple[list[np.ndarray], str]:
    """``n`` 1280x720 frames: rendered synthetic D455 scenes, else :func:`synthetic_frame`."""
    try:
        from edge.sim.scene import render_scene
    except ImportError:
        return [synthetic_frame(seed + i) for i in range(n)], "drawn"
    return [np.ascontiguousarray(render_scene(seed + i).frame.bgr) for i in range(n)], "edge.sim scenes"


# --- a random-weight model that still gives boxes -----------------------------------------

def _offline() -> None:
    # Set before ultralytics is imported: it then skips its online checks and events.
    os.environ.setdefault("YOLO_OFFLINE", "1")
    no_openvino_telemetry()


def no_openvino_telemetry() -> None:
    """Keep OpenVINO's usage telemetry from sending anything from this process.

    ``import openvino`` sends a usage event (from a worker thread) unless the user
    has a consent file saying no; there is no switch but that file, and a benchmark
    must not reach the network, so the sender is made a no-op here.
    """
    try:
        from openvino_telemetry.utils import sender
    except ImportError:
        return
    sender.TelemetrySender.send = lambda self, backend, message: None


def model_yaml(arch: str | None) -> tuple[Path, str]:
    """The model YAML and scale letter of an architecture.

    Parameters
    ----------
    arch : str or None
        "yolov8n" or "yolov8s" (ultralytics' own yolov8.yaml), a FastMLCA name known
        to ``tomato_edge_models`` ("fastmlca-n"), a path to a model YAML, or None:
        FastMLCA-n when ``tomato_edge_models`` has it, else YOLOv8n.
    """
    if arch is not None and Path(arch).suffix in (".yaml", ".yml"):
        m = re.search(r"yolov\d+([nslmx])", Path(arch).stem)
        return Path(arch), m.group(1) if m else "n"
    if arch is None or arch.startswith("fastmlca"):
        try:
            from tomato_edge_models.archs import arch_yaml

            return arch_yaml(arch or "fastmlca-n"), (arch or "fastmlca-n")[-1]
        except (ImportError, ValueError) as e:
            if arch is not None:
                raise SystemExit(f"bench detector: no architecture {arch!r}: {e}") from None
            logger.info("no FastMLCA-n YAML (%s): benching YOLOv8n", e)
            arch = "yolov8n"
    m = re.fullmatch(r"yolov8([nslmx])", arch)
    if m is None:
        raise SystemExit(f"bench detector: unknown architecture {arch!r}")
    _offline()
    import ultralytics

    return Path(ultralytics.__file__).parent / "cfg" / "models" / "v8" / "yolov8.yaml", m.group(1)


def build_random_yolo(yaml_path: str | Path, workdir: str | Path, *, imgsz: int, seed: int = 0,
                      scale: str = "n", frames: list[np.ndarray] | None = None):
    """Build an untrained single-class ultralytics YOLO whose outputs are not degenerate.

    A freshly initialised YOLOv8 gives the same score at every anchor: its activations
    shrink by about 4x per layer, so the head sees zeros. To get a model that "detects"
    something, deterministically: (1) calibrate every BatchNorm on a few synthetic
    frames (activations back to unit scale), (2) scale the class logits to a spread of 3
    and put the bias at their 99.5th percentile, so a few anchors per level score high,
    (3) sharpen the box-distribution logits so box sizes vary. Nothing is trained.

    Parameters
    ----------
    yaml_path : path
        An ultralytics model YAML (copied into ``workdir`` with nc=1, so exports land
        there and not beside the original).
    workdir : path
    imgsz : int
        Input size the calibration runs at.
    seed : int
        Seeds torch (weights) and the frames.
    scale : str
        Model scale letter, kept in the copied file's name (ultralytics reads it there).
    frames : list of ndarray, optional
        BGR frames to calibrate on; default four :func:`synthetic_frame`.

    Returns
    -------
    ultralytics.YOLO
    """
    _offline()
    import torch
    import yaml

    try:  # registers C2f_Faster and MLCA, needed only by FastMLCA YAMLs
        import tomato_edge_models.fastmlca  # noqa: F401
    except ImportError:
        logger.debug("tomato_edge_models.fastmlca not importable; plain YOLOv8 only")
    from ultralytics import YOLO

    cfg = yaml.safe_load(Path(yaml_path).read_text(encoding="utf-8"))
    cfg["nc"] = 1
    stem = Path(yaml_path).stem
    if re.search(r"yolov\d+[nslmx]", stem):
        name = stem
    elif re.search(r"yolov\d+$", stem):  # ultralytics' yolov8.yaml holds every scale
        name = f"{stem}{scale}"
    else:
        name = f"{stem}-yolov8{scale}"
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    local = workdir / f"{name}.yaml"
    local.write_text(yaml.safe_dump(cfg), encoding="utf-8")
    torch.manual_seed(seed)
    yolo = YOLO(str(local))
    net = yolo.model
    # Exports are named after pt_path; without it ultralytics writes into the cwd.
    net.pt_path = str(workdir / f"{name}.pt")
    if frames is None:
        frames = [synthetic_frame(seed + i) for i in range(4)]
    batch = torch.from_numpy(np.concatenate(calibration_tensors(imgsz, frames)))
    for m in net.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            m.reset_running_stats()
            m.momentum = None  # cumulative average over the calibration batch
    head = net.model[-1]
    feats: dict[int, torch.Tensor] = {}
    hooks = [branch[-1].register_forward_hook(lambda _m, _i, out, k=k: feats.__setitem__(k, out))
             for k, branch in enumerate(head.cv3)]
    with torch.no_grad():
        net.train()
        net(batch)
        net.eval()
        net(batch)
        for k, branch in enumerate(head.cv3):
            conv = branch[-1]
            raw = feats[k][:, :head.nc] - conv.bias[:head.nc].view(1, -1, 1, 1)
            gain = 3.0 / max(float(raw.std()), 1e-12)
            conv.weight.mul_(gain)
            conv.bias[:head.nc] = -torch.quantile((raw * gain).flatten().float(), 0.995)
        for branch in head.cv2:
            branch[-1].weight.mul_(4.0)
    for h in hooks:
        h.remove()
    return yolo


def export_fp32(yolo, *, imgsz: int, formats: tuple[str, ...] = ("onnx",)) -> dict[str, Path]:
    """Export ``yolo`` (static shape, FP32) and write a card beside each artefact.

    Returns
    -------
    dict
        Format ("onnx", "openvino") -> artefact path (.onnx, .xml).
    """
    _offline()
    from edge.detect.card import write_card

    out: dict[str, Path] = {}
    for fmt in formats:
        kwargs = {"opset": 17, "simplify": True} if fmt == "onnx" else {}
        f = Path(yolo.export(format=fmt, imgsz=imgsz, dynamic=False, half=False, device="cpu",
                             verbose=False, **kwargs))
        path = f if f.suffix == ".onnx" else next(f.glob("*.xml"))
        write_card(path, card_for(yolo, path, imgsz=imgsz, precision="fp32"))
        out[fmt] = path
    return out


def card_for(yolo, path: Path, *, imgsz: int, precision: str):
    """A model card for an artefact exported from ``yolo``."""
    from edge.detect.card import make_card

    names = [yolo.names[i] for i in range(len(yolo.names))]
    return make_card(path, name=Path(path).stem, arch=str(yolo.model.yaml.get("yaml_file", "?")),
                     precision=precision, imgsz=imgsz, class_names=names,
                     strides=[int(st) for st in yolo.model.model[-1].stride.tolist()],
                     notes="random weights, for tests and benchmarks only")


# --- INT8 on the fly ---------------------------------------------------------------------

def _head_prefix(names: list[str]) -> str:
    idx = [int(m.group(1)) for n in names if (m := re.search(r"/model\.(\d+)/", n))]
    if not idx:
        raise SystemExit("bench detector: cannot find the detection head in the graph (not an ultralytics export?)")
    return f"/model.{max(idx)}/"


def decode_node_names(names: list[str]) -> list[str]:
    """Nodes INT8 must leave float: the head's output convolutions and its box decode.

    The decode (DFL softmax, anchors, strides, class sigmoid) turns logits into
    pixels and scores; in INT8 one scale would span 0..640 px and 0..1 at once. The
    last 1x1 convolution of each box and class branch (``cv2.k.2``, ``cv3.k.2``) makes
    those logits: quantising its output would round them before the decode. Both are
    a small share of the time.
    """
    head = _head_prefix(names)
    return [n for n in names if head in n and (re.search(r"/cv[23]\.\d+\.2/", n)
                                               or ("/cv2." not in n and "/cv3." not in n))]


def calibration_tensors(imgsz: int, frames: list[np.ndarray]) -> list[np.ndarray]:
    """``frames`` letterboxed and normalised exactly as the detector does."""
    from edge.detect.preprocess import InputWriter

    out = []
    for bgr in frames:
        t = np.zeros((1, 3, imgsz, imgsz), np.float32)
        InputWriter(t).write(bgr)
        out.append(t)
    return out


def quantise_onnx(fp32: Path, out: Path, calib: list[np.ndarray]) -> Path:
    """ONNX Runtime static QDQ INT8, per-channel weights, the head decode kept float."""
    import onnx
    from onnxruntime.quantization import (
        CalibrationDataReader,
        QuantFormat,
        QuantType,
        quantize_static,
    )

    model = onnx.load(str(fp32))
    names = [n.name for n in model.graph.node]
    input_name = model.graph.input[0].name
    del model

    class Reader(CalibrationDataReader):
        def __init__(self):
            self._it = iter(calib)

        def get_next(self):
            t = next(self._it, None)
            return None if t is None else {input_name: t}

        def rewind(self):
            self._it = iter(calib)

    quantize_static(str(fp32), str(out), Reader(), quant_format=QuantFormat.QDQ, per_channel=True,
                    activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8,
                    nodes_to_exclude=decode_node_names(names))
    return out


def quantise_openvino(fp32: Path, out_xml: Path, calib: list[np.ndarray]) -> Path:
    """OpenVINO INT8 with ``nncf.quantize`` preset MIXED, the head decode kept float."""
    import nncf
    import openvino as ov

    model = ov.Core().read_model(str(fp32))
    names = [op.get_friendly_name() for op in model.get_ordered_ops()]
    ignored = nncf.IgnoredScope(names=decode_node_names(names), validate=False)
    q = nncf.quantize(model, nncf.Dataset(calib), preset=nncf.QuantizationPreset.MIXED,
                      subset_size=len(calib), ignored_scope=ignored)
    ov.save_model(q, str(out_xml), compress_to_fp16=False)
    return out_xml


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
    calib = calibration_tensors(args.imgsz, scene_frames(args.calib_images, seed=1000)[0])
    fp32_card = load_card(fp32_onnx)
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
                meta = {"name": backend, "precision": precision, "model": path.name}
                if hasattr(det.engine, "precision"):
                    meta["runtime_precision"] = det.engine.precision
                timers.append(detector_timer(det, frame))
                metas.append((meta, det))
        refs, every = [], {}
        if yolo is not None:
            import torch

            torch.set_num_threads(args.threads)
            refs = [ultralytics_timer(yolo, frame, imgsz=args.imgsz, rect=rect) for rect in (True, False)]
            k = max(1, args.iters // max(1, args.ultralytics_iters))
            every = {id(r): k for r in refs}
        run_interleaved(timers + refs, iters=args.iters, warmup=args.warmup, every=every)
        rows = [{**meta, **detector_summary(t, det)} for (meta, det), t in zip(metas, timers, strict=True)]
        ref, ref_square = ((ultralytics_summary(refs[0], rect=True), ultralytics_summary(refs[1], rect=False))
                           if refs else (None, None))
    fastest = min(rows, key=lambda r: r["total_ms_p50"]) if rows else None
    speedup = (ref["total_ms_p50"] / fastest["total_ms_p50"]) if (ref and fastest) else None
    return {
        "backends": [_rounded(r) for r in rows],
        "speedup_vs_ultralytics": None if speedup is None else round(speedup, 2),
        "fastest": None if fastest is None else f"{fastest['name']} {fastest['precision']}",
        "ultralytics": None if ref is None else _rounded(ref),
        "ultralytics_square_input": None if ref_square is None else _rounded(ref_square),
        "speedup_vs_ultralytics_square_input": (
            None if not (ref_square and fastest) else round(ref_square["total_ms_p50"] / fastest["total_ms_p50"], 2)),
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

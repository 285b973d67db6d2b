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


def bench_frame() -> tuple[np.ndarray, str]:
    """The timed frame: a rendered synthetic D455 scene (1280x720), else :func:`synthetic_frame`."""
    try:
        from edge.sim.scene import render_scene
    except ImportError:
        return synthetic_frame(0), "drawn"
    bgr = render_scene(0).frame.bgr
    return np.ascontiguousarray(bgr), "edge.sim scene 0"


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

    from edge.detect.preprocess import InputWriter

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
    tensors = []
    for bgr in frames:
        t = np.zeros((1, 3, imgsz, imgsz), np.float32)
        InputWriter(t).write(bgr)
        tensors.append(torch.from_numpy(t))
    batch = torch.cat(tensors)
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
    from edge.detect.card import make_card, write_card

    out: dict[str, Path] = {}
    for fmt in formats:
        kwargs = {"opset": 17, "simplify": True} if fmt == "onnx" else {}
        f = Path(yolo.export(format=fmt, imgsz=imgsz, dynamic=False, half=False, device="cpu",
                             verbose=False, **kwargs))
        path = f if f.suffix == ".onnx" else next(f.glob("*.xml"))
        write_card(path, card_for(yolo, path, imgsz=imgsz, precision="fp32", make=make_card))
        out[fmt] = path
    return out


def card_for(yolo, path: Path, *, imgsz: int, precision: str, make=None, notes: str = ""):
    """A model card for an artefact exported from ``yolo``."""
    from edge.detect.card import make_card

    make = make or make_card
    head = yolo.model.model[-1]
    names = [yolo.names[i] for i in range(len(yolo.names))]
    return make(path, name=Path(path).stem, arch=str(yolo.model.yaml.get("yaml_file", "?")),
                precision=precision, imgsz=imgsz, class_names=names,
                strides=[int(s) for s in head.stride.tolist()],
                notes=notes or "random weights, for tests and benchmarks only")


# --- INT8 on the fly ---------------------------------------------------------------------

def _head_prefix(names: list[str]) -> str:
    idx = [int(m.group(1)) for n in names if (m := re.search(r"/model\.(\d+)/", n))]
    if not idx:
        raise SystemExit("bench detector: cannot find the detection head in the graph (not an ultralytics export?)")
    return f"/model.{max(idx)}/"


def decode_node_names(names: list[str]) -> list[str]:
    """Nodes of the head's box decode: the head's nodes outside its cv2/cv3 conv branches.

    They turn distances into pixels (DFL softmax, anchors, strides) and apply the
    class sigmoid; in INT8 one scale would span 0..640 px and 0..1 scores at once.
    """
    head = _head_prefix(names)
    return [n for n in names if head in n and "/cv2." not in n and "/cv3." not in n]


def calibration_tensors(imgsz: int, n: int, seed: int = 100) -> list[np.ndarray]:
    """Letterboxed synthetic frames, preprocessed exactly as the detector does."""
    from edge.detect.preprocess import InputWriter

    out = []
    for i in range(n):
        t = np.zeros((1, 3, imgsz, imgsz), np.float32)
        InputWriter(t).write(synthetic_frame(seed + i))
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

def _stats(values_ms: list[float]) -> tuple[float, float]:
    a = np.asarray(values_ms)
    return float(np.percentile(a, 50)), float(np.percentile(a, 95))


def time_detector(detector, frame: np.ndarray, *, iters: int, warmup: int) -> dict[str, float]:
    """Median pre/infer/post and median/p95 total of ``detector`` on ``frame``, in ms."""
    pre, inf, post, total = [], [], [], []
    clock = time.perf_counter
    for i in range(warmup + iters):
        t0 = clock()
        geo = detector.preprocess(frame)
        t1 = clock()
        raw = detector.infer()
        t2 = clock()
        dets = detector.postprocess(raw, geo)
        t3 = clock()
        if i >= warmup:
            pre.append((t1 - t0) * 1e3)
            inf.append((t2 - t1) * 1e3)
            post.append((t3 - t2) * 1e3)
            total.append((t3 - t0) * 1e3)
    p50, p95 = _stats(total)
    return {"pre_ms_p50": _stats(pre)[0], "infer_ms_p50": _stats(inf)[0],
            "post_ms_p50": _stats(post)[0], "total_ms_p50": p50, "total_ms_p95": p95,
            "detections": len(dets)}


def time_ultralytics(yolo, frame: np.ndarray, *, imgsz: int, threads: int, iters: int,
                     warmup: int) -> dict[str, float]:
    """ultralytics' own PyTorch CPU ``predict`` on ``frame``, with its default arguments."""
    import torch

    torch.set_num_threads(threads)
    total, pre, inf, post = [], [], [], []
    for i in range(warmup + iters):
        t0 = time.perf_counter()
        r = yolo.predict(frame, imgsz=imgsz, device="cpu", conf=0.25, iou=0.45, verbose=False)[0]
        t1 = time.perf_counter()
        if i >= warmup:
            total.append((t1 - t0) * 1e3)
            pre.append(r.speed["preprocess"])
            inf.append(r.speed["inference"])
            post.append(r.speed["postprocess"])
    p50, p95 = _stats(total)
    return {"name": "ultralytics-pytorch", "precision": "fp32", "pre_ms_p50": _stats(pre)[0],
            "infer_ms_p50": _stats(inf)[0], "post_ms_p50": _stats(post)[0], "total_ms_p50": p50,
            "total_ms_p95": p95, "detections": len(r.boxes), "torch": torch.__version__}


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


def plan_artefacts(args, workdir: Path, frame: np.ndarray, notes: list[str]):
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
    from edge.detect.card import load_card, write_card

    yolo = None
    artefacts: dict[tuple[str, str], Path] = {}
    model = args.model
    if model and Path(model).suffix in (".onnx", ".xml"):
        path = Path(model)
        card = load_card(path)
        for backend in BACKENDS:
            if backend == "openvino" or path.suffix == ".onnx":
                artefacts[(backend, card.precision)] = path
        fp32_onnx = path if (path.suffix == ".onnx" and card.precision == "fp32") else None
        source = {"model": str(path), "arch": card.arch, "random_weights": False}
        if args.weights:
            _offline()
            from ultralytics import YOLO

            yolo = YOLO(args.weights)
    elif model is None and (shipped := shipped_artefacts()):
        artefacts.update(shipped)
        fp32_onnx = shipped.get(("onnxruntime", "fp32"))
        source = {"model": "shipped", "files": sorted({p.name for p in shipped.values()}),
                  "random_weights": False}
        if args.weights:
            _offline()
            from ultralytics import YOLO

            yolo = YOLO(args.weights)
    else:
        yaml_path, scale = model_yaml(model)
        yolo = build_random_yolo(yaml_path, workdir, imgsz=args.imgsz, scale=scale,
                                 frames=[frame])
        fp32_onnx = export_fp32(yolo, imgsz=args.imgsz)["onnx"]
        for backend in BACKENDS:
            artefacts[(backend, "fp32")] = fp32_onnx
        source = {"model": yaml_path.name, "scale": scale, "random_weights": True}
    if yolo is None:
        notes.append("no PyTorch weights (--weights) for this model: no ultralytics comparison")

    need_int8 = [b for b in BACKENDS if (b, "int8") not in artefacts]
    if "int8" in args.precisions and need_int8:
        if fp32_onnx is None:
            notes.append(f"no FP32 ONNX to quantise: INT8 not benched on {need_int8}")
        else:
            calib = calibration_tensors(args.imgsz, args.calib_images)
            fp32_card = load_card(fp32_onnx)
            made = {"onnxruntime": (quantise_onnx, workdir / "int8_qdq.onnx"),
                    "openvino": (quantise_openvino, workdir / "int8_nncf.xml")}
            for backend in need_int8:
                fn, out = made[backend]
                try:
                    fn(fp32_onnx, out, calib)
                except ImportError as e:
                    notes.append(f"INT8 for {backend} not made ({e.name} missing)")
                    continue
                card = fp32_card.model_copy(update={"precision": "int8", "format": "onnx" if out.suffix == ".onnx" else "openvino"})
                write_card(out, card.model_copy(update={"sha256": _sha(out)}))
                artefacts[(backend, "int8")] = out
                notes.append(f"{backend} int8 made on the fly from {fp32_onnx.name} "
                             f"({args.calib_images} synthetic calibration frames)")
    return artefacts, yolo, source


def _sha(path: Path) -> str:
    from edge.detect.card import sha256_of

    return sha256_of(path)


# --- command -----------------------------------------------------------------------------

def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print only the JSON object")
    parser.add_argument("--model", default=None,
                        help="FP32 .onnx or .xml with its card, a model YAML, or an arch name "
                             "(default: the shipped artefacts, else a random-weight FastMLCA-n)")
    parser.add_argument("--weights", default=None,
                        help="PyTorch checkpoint of the same weights, for the ultralytics comparison "
                             "when --model is an artefact")
    parser.add_argument("--imgsz", type=int, default=640, help="network input size (default 640)")
    parser.add_argument("--threads", type=int, default=2, help="runtime threads (default 2)")
    parser.add_argument("--iters", type=int, default=100, help="timed frames per backend (default 100)")
    parser.add_argument("--warmup", type=int, default=10, help="untimed frames first (default 10)")
    parser.add_argument("--ultralytics-iters", type=int, default=30,
                        help="timed frames of ultralytics predict (default 30)")
    parser.add_argument("--backends", default=",".join(BACKENDS), help="comma list (default: both)")
    parser.add_argument("--precisions", default=",".join(PRECISIONS), help="comma list (default: fp32,int8)")
    parser.add_argument("--calib-images", type=int, default=16, help="INT8 calibration frames (default 16)")
    parser.add_argument("--workdir", default=None, help="keep the made artefacts here (default: a temp dir)")


def run_bench(args) -> dict:
    """Run the benchmark described by the parsed ``args``; the JSON object."""
    _offline()
    from edge.detect import DetectorConfig, build_detector
    from edge.errors import ModelError

    args.precisions = [p for p in str(args.precisions).split(",") if p]
    backends = [b for b in str(args.backends).split(",") if b]
    notes: list[str] = []
    frame, frame_source = bench_frame()
    with tempfile.TemporaryDirectory(prefix="bench-detector-") as tmp:
        workdir = Path(args.workdir) if args.workdir else Path(tmp)
        artefacts, yolo, source = plan_artefacts(args, workdir, frame, notes)
        rows = []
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
                row = {"name": backend, "precision": precision, "model": path.name}
                row.update(time_detector(det, frame, iters=args.iters, warmup=args.warmup))
                if hasattr(det.engine, "precision"):
                    row["runtime_precision"] = det.engine.precision
                rows.append(row)
                logger.info("%s %s: %.2f ms p50", backend, precision, row["total_ms_p50"])
                del det
        ref = None
        if yolo is not None:
            ref = time_ultralytics(yolo, frame, imgsz=args.imgsz, threads=args.threads,
                                   iters=args.ultralytics_iters, warmup=3)
    fastest = min(rows, key=lambda r: r["total_ms_p50"]) if rows else None
    speedup = (ref["total_ms_p50"] / fastest["total_ms_p50"]) if (ref and fastest) else None
    return {
        "backends": [{k: (round(v, 3) if isinstance(v, float) else v) for k, v in r.items()} for r in rows],
        "speedup_vs_ultralytics": None if speedup is None else round(speedup, 2),
        "fastest": None if fastest is None else f"{fastest['name']} {fastest['precision']}",
        "ultralytics": None if ref is None else {k: (round(v, 3) if isinstance(v, float) else v)
                                                 for k, v in ref.items() if v is not None},
        "model": source, "imgsz": args.imgsz, "threads": args.threads, "iters": args.iters,
        "frame_hw": list(frame.shape[:2]), "frame": frame_source, "machine": _machine(), "notes": notes,
    }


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
        for r in result["backends"]:
            print(f"{r['name']:12s} {r['precision']:5s} pre {r['pre_ms_p50']:6.2f}  infer "
                  f"{r['infer_ms_p50']:7.2f}  post {r['post_ms_p50']:5.2f}  total {r['total_ms_p50']:7.2f} "
                  f"(p95 {r['total_ms_p95']:7.2f}) ms")
        if result["ultralytics"]:
            print(f"ultralytics  fp32  total {result['ultralytics']['total_ms_p50']:.2f} ms; speed-up "
                  f"of {result['fastest']}: {result['speedup_vs_ultralytics']}x")
    print(json.dumps(result))
    return 0 if result["backends"] else 1

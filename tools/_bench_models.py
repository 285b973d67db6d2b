"""Model and input helpers of ``tomato-edge bench detector``, shared with the tests.

Synthetic frames, a random-weight YOLO built from a model YAML and exported, and the
bench's on-the-fly INT8 versions (ONNX Runtime static QDQ, OpenVINO NNCF), with the
head's decode nodes kept float. Train-time only: torch, ultralytics, onnx and nncf
are imported inside the functions.
"""

from __future__ import annotations

import logging
import os
import re
from pathlib import Path

import numpy as np

from edge.detect.openvino_telemetry import disable_openvino_telemetry
from edge.errors import ModelError

logger = logging.getLogger(__name__)

FRAME_HW = (720, 1280)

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
    disable_openvino_telemetry()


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


def export_fp32(yolo, *, imgsz: int | tuple[int, int], formats: tuple[str, ...] = ("onnx",)) -> dict[str, Path]:
    """Export ``yolo`` (static shape, FP32) and write a card beside each artefact.

    ``imgsz`` is a square's side or a rectangular input's (height, width).

    Returns
    -------
    dict
        Format ("onnx", "openvino") -> artefact path (.onnx, .xml).
    """
    _offline()
    from edge.detect.card import write_card
    from edge.detect.preprocess import input_hw

    out: dict[str, Path] = {}
    for fmt in formats:
        kwargs = {"opset": 17, "simplify": True} if fmt == "onnx" else {}
        f = Path(yolo.export(format=fmt, imgsz=list(input_hw(imgsz)), dynamic=False, half=False, device="cpu",
                             verbose=False, **kwargs))
        path = f if f.suffix == ".onnx" else next(f.glob("*.xml"))
        write_card(path, card_for(yolo, path, imgsz=imgsz, precision="fp32"))
        out[fmt] = path
    return out


def card_for(yolo, path: Path, *, imgsz: int | tuple[int, int], precision: str):
    """A model card for an artefact exported from ``yolo`` at ``imgsz`` (a side or (height, width))."""
    from edge.detect.card import make_card
    from edge.detect.preprocess import input_hw

    names = [yolo.names[i] for i in range(len(yolo.names))]
    hw = input_hw(imgsz)
    return make_card(path, name=Path(path).stem, arch=str(yolo.model.yaml.get("yaml_file", "?")),
                     precision=precision, imgsz=max(hw), input_hw=hw, class_names=names,
                     strides=[int(st) for st in yolo.model.model[-1].stride.tolist()],
                     notes="random weights, for tests and benchmarks only")


# --- INT8 on the fly ---------------------------------------------------------------------

def _head_prefix(names: list[str]) -> str:
    idx = [int(m.group(1)) for n in names if (m := re.search(r"/model\.(\d+)/", n))]
    if not idx:
        raise ModelError("bench detector: cannot find the detection head in the graph (not an ultralytics export?)")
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


def calibration_tensors(imgsz: int | tuple[int, int], frames: list[np.ndarray]) -> list[np.ndarray]:
    """``frames`` letterboxed and normalised exactly as the detector does, at a side or (height, width)."""
    from edge.detect.preprocess import InputWriter, input_hw

    out = []
    for bgr in frames:
        t = np.zeros((1, 3, *input_hw(imgsz)), np.float32)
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

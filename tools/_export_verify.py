"""Checking an export against its reference: the check images, the raw outputs, their divergence.

:mod:`tomato_edge_tools.export` runs every export it writes through these before
its card is written (the ONNX against the PyTorch model, the IR against the ONNX),
and deletes an artefact that strays.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from edge.errors import ConfigError, ModelError

logger = logging.getLogger(__name__)

#: How far an export may stray from its reference, in input pixels and in score.
#: FP32 exports differ by ~1e-4 px (fused BatchNorm, other kernels); a broken
#: one by whole pixels.
MAX_BOX_DIFF_PX = 0.05
MAX_SCORE_DIFF = 1e-3
VERIFY_IMAGES = 4


@dataclass(frozen=True)
class Divergence:
    """Largest differences between an export's raw output and its reference's."""

    box_px: float
    score: float
    images: int

    def within(self, max_box_px: float, max_score: float) -> bool:
        return self.box_px <= max_box_px and self.score <= max_score


def verification_tensors(data_yaml: Path | None, split: str, count: int, imgsz: int | tuple[int, int],
                         pad_value: int = 114) -> list[np.ndarray]:
    """Network inputs to check an export on: letterboxed split images, else drawn frames.

    Drawn frames (noise with bright rectangles) are used when there is no data
    set; they exercise the same graph, only with less typical activations.
    """
    from tomato_edge_tools._quant_calib import calibration_tensor

    if data_yaml is not None:
        try:
            from tomato_edge_tools._eval_data import load_data_yaml

            images = load_data_yaml(data_yaml).images(split)
            step = max(1, len(images) // count)
            return [calibration_tensor(p, imgsz, pad_value) for p in images[::step][:count]]
        except ConfigError as e:
            logger.warning("check images: %s; using drawn frames", e)
    from edge.detect.preprocess import InputWriter, input_hw

    rng = np.random.default_rng(0)
    out = []
    for _ in range(count):
        h, w = 720, 1280
        bgr = rng.integers(0, 90, (h, w, 3), dtype=np.uint8)
        for _ in range(6):
            x, y = int(rng.integers(0, w - 100)), int(rng.integers(0, h - 200))
            bgr[y:y + int(rng.integers(40, 200)), x:x + int(rng.integers(10, 100))] = rng.integers(100, 255, 3)
        t = np.zeros((1, 3, *input_hw(imgsz)), np.float32)
        InputWriter(t, pad_value=pad_value).write(bgr)
        out.append(t)
    return out


def divergence(reference: list[np.ndarray], candidate: list[np.ndarray]) -> Divergence:
    """Largest |difference| of raw (1, 4 + nc, A) outputs: box rows in px, score rows."""
    box, score = 0.0, 0.0
    for a, b in zip(reference, candidate, strict=True):
        if a.shape != b.shape:
            raise ModelError(f"export output shape {b.shape} differs from the reference's {a.shape}")
        d = np.abs(a.astype(np.float64) - b.astype(np.float64))
        if not np.all(np.isfinite(d)):
            return Divergence(math.inf, math.inf, len(reference))
        box, score = max(box, float(d[:, :4].max())), max(score, float(d[:, 4:].max()))
    return Divergence(box, score, len(reference))


def torch_outputs(model, tensors: list[np.ndarray]) -> list[np.ndarray]:
    """Raw decoded outputs of the PyTorch model (eval mode) on ``tensors``."""
    import torch

    outs = []
    with torch.no_grad():
        for t in tensors:
            y = model(torch.from_numpy(t))
            y = y[0] if isinstance(y, (list, tuple)) else y
            outs.append(y.float().numpy())
    return outs


def runtime_outputs(path: Path, tensors: list[np.ndarray], *, threads: int) -> list[np.ndarray]:
    """Raw outputs of an .onnx (ONNX Runtime) or .xml (OpenVINO, f32) on ``tensors``."""
    if path.suffix == ".onnx":
        import onnxruntime as ort

        so = ort.SessionOptions()
        so.intra_op_num_threads = threads
        so.log_severity_level = 3
        sess = ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
        name = sess.get_inputs()[0].name
        return [sess.run(None, {name: t})[0] for t in tensors]
    from edge.detect.openvino_telemetry import disable_openvino_telemetry

    disable_openvino_telemetry()
    import openvino as ov

    compiled = ov.Core().compile_model(str(path), "CPU", {"INFERENCE_PRECISION_HINT": "f32",
                                                          "INFERENCE_NUM_THREADS": threads})
    request = compiled.create_infer_request()
    return [np.array(request.infer({0: t})[compiled.output(0)]) for t in tensors]


def refuse(paths: list[Path], what: str, d: Divergence, max_box: float, max_score: float) -> None:
    for p in paths:
        p.unlink(missing_ok=True)
    raise ModelError(f"{what} diverges on {d.images} images: max |diff| {d.box_px:.4g} px in boxes "
                     f"(limit {max_box}), {d.score:.4g} in scores (limit {max_score}); artefact removed")

"""ONNX Runtime static INT8: QDQ, per-channel weights, the head's decode kept float.

``quantize_static`` inserts QuantizeLinear/DequantizeLinear pairs around every
quantisable node and calibrates their scales on images fed by a
``CalibrationDataReader``. Choices, and why:

- QDQ format: the graph stays a plain ONNX graph that any ONNX Runtime build
  (and OpenVINO) can run, and the CPU provider fuses the pairs into int8 kernels.
- Per-channel weights: YOLOv8's fused Conv-BN weights differ in range by orders
  of magnitude from channel to channel; one scale per tensor loses the small ones.
- uint8 activations, int8 weights (U8S8): the fast path of ONNX Runtime's x86
  kernels.
- The decode subgraph (:mod:`tomato_edge_tools._quant_decode`) is excluded:
  quantised, boxes and scores share one scale and mAP is 0.
- MinMax calibration: its augmented model reduces every tensor to its min and
  max inside the graph, so 300 images cost little memory. (Its
  ``CalibMaxIntermediateOutputs`` option is not used: in this ONNX Runtime it
  drops the collected ranges instead of folding them.)
"""

from __future__ import annotations

import logging
from pathlib import Path

from edge.errors import ModelError
from tomato_edge_tools._quant_calib import iter_tensors
from tomato_edge_tools._quant_decode import DecodeScope, name_unnamed_nodes, onnx_decode_scope

logger = logging.getLogger(__name__)


def prepare_onnx(fp32: Path, out: Path) -> DecodeScope:
    """Shape-infer and optimise ``fp32`` for quantisation into ``out``; its decode scope.

    ONNX Runtime recommends this pre-processing (``quant_pre_process``); the decode
    subgraph is looked up on its result, since optimisation may fuse nodes.
    """
    import onnx
    from onnxruntime.quantization.shape_inference import quant_pre_process

    model = onnx.load(str(fp32))
    source = fp32
    if name_unnamed_nodes(model):
        logger.debug("named the unnamed nodes of %s so they can be excluded by name", fp32.name)
        source = out.with_name(out.stem + "_named.onnx")
        onnx.save(model, str(source))
    del model
    # A path, not the ModelProto: this ONNX Runtime's pre-processing mishandles the
    # weights of an in-memory model (it looks for them as external data).
    quant_pre_process(str(source), str(out), skip_symbolic_shape=True)
    return onnx_decode_scope(onnx.load(str(out)))


def quantise_onnxruntime(fp32: Path, out: Path, images: list[Path], *, imgsz: int | tuple[int, int], pad_value: int,
                         workdir: Path, progress: bool = True,
                         balance_bgr: tuple[float, float, float] | None = None) -> DecodeScope:
    """Write the INT8 QDQ model of ``fp32`` to ``out``.

    Parameters
    ----------
    fp32 : Path
        The exported FP32 ONNX.
    out : Path
        Where the INT8 ONNX goes.
    images : list of Path
        Calibration images.
    imgsz : int or (int, int)
        The network input: a square's side, or the card's (height, width).
    pad_value : int
        From the FP32 card: the letterbox the runtime applies.
    balance_bgr : three floats, optional
        From the FP32 card: the grey-world target of its frames (None: plain).
    workdir : Path
        Scratch folder (pre-processed and augmented models).
    progress : bool
        Progress bar over the calibration images.

    Returns
    -------
    DecodeScope
        The nodes that were kept float.

    Raises
    ------
    ModelError
        The decode subgraph cannot be found, or quantisation fails.
    """
    from onnxruntime.quantization import (
        CalibrationDataReader,
        CalibrationMethod,
        QuantFormat,
        QuantType,
        quantize_static,
    )

    prepared = workdir / "prepared.onnx"
    scope = prepare_onnx(fp32, prepared)
    logger.info("ONNX Runtime INT8: %d decode nodes kept float (%s); quantised up to %s",
                len(scope.names), ", ".join(sorted({t for t in scope.types.values()})),
                ", ".join(sorted(scope.boundary)))
    input_name = _input_name(prepared)

    class Reader(CalibrationDataReader):
        """Feeds the letterboxed calibration tensors one image at a time."""

        def __init__(self) -> None:
            self._it = None

        def get_next(self):
            if self._it is None:
                self._it = iter_tensors(images, imgsz, pad_value, desc="calibration (onnxruntime)",
                                        progress=progress, balance_bgr=balance_bgr)
            t = next(self._it, None)
            return None if t is None else {input_name: t}

        def rewind(self) -> None:
            self._it = None

    try:
        quantize_static(str(prepared), str(out), Reader(), quant_format=QuantFormat.QDQ,
                        per_channel=True, activation_type=QuantType.QUInt8,
                        weight_type=QuantType.QInt8, nodes_to_exclude=list(scope.names),
                        calibrate_method=CalibrationMethod.MinMax)
    except (RuntimeError, ValueError) as e:
        raise ModelError(f"ONNX Runtime quantisation of {fp32} failed: {e}") from None
    check_decode_float(out, scope)
    return scope


def _input_name(path: Path) -> str:
    import onnx

    model = onnx.load(str(path), load_external_data=False)
    inits = {t.name for t in model.graph.initializer}
    names = [i.name for i in model.graph.input if i.name not in inits]
    if len(names) != 1:
        raise ModelError(f"{path} has inputs {names}; an exported detector has one")
    return names[0]


def check_decode_float(path: Path, scope: DecodeScope) -> None:
    """Refuse an INT8 ONNX in which a decode node reads a dequantised tensor.

    A DequantizeLinear feeding the DFL softmax or the class sigmoid means the
    exclusion did not take, and the artefact would score mAP 0.

    Raises
    ------
    ModelError
    """
    import onnx

    model = onnx.load(str(path))
    producer_type = {o: n.op_type for n in model.graph.node for o in n.output}
    keep = set(scope.names)
    bad = [n.name for n in model.graph.node if n.name in keep and n.op_type in ("Softmax", "Sigmoid")
           and any(producer_type.get(i) == "DequantizeLinear" for i in n.input)]
    if bad:
        raise ModelError(f"INT8 model {path} quantises decode nodes {bad}: boxes and scores would "
                         f"share one int8 scale")

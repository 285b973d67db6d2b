"""OpenVINO: ONNX to IR conversion and NNCF INT8 post-training quantisation.

NNCF choices, and why:

- ``preset=MIXED``: symmetric int8 weights, asymmetric activations. SiLU
  activations are far from symmetric (down to -0.28, up to tens), so a symmetric
  activation scale would waste about half its codes.
- The head's decode subgraph (:mod:`tomato_edge_tools._quant_decode`) goes into
  ``ignored_scope`` by name, found from the graph: boxes in pixels and scores in
  0..1 must not share an int8 scale.
- The IR is saved with ``compress_to_fp16=False``: the float parts (the decode)
  stay FP32 in the file, as the FP32 artefact does.
- ``import openvino`` sends a usage event unless a consent file says no; the
  tools run offline, so the telemetry is turned off first
  (:func:`edge.detect.openvino_telemetry.disable_openvino_telemetry`); NNCF's own
  telemetry goes through the same library.
"""

from __future__ import annotations

import logging
from pathlib import Path

from edge.detect.openvino_telemetry import disable_openvino_telemetry
from edge.errors import ModelError
from tomato_edge_tools._quant_calib import calibration_tensor
from tomato_edge_tools._quant_decode import DecodeScope, openvino_decode_scope

logger = logging.getLogger(__name__)


def onnx_to_ir(onnx_path: Path, xml_path: Path) -> Path:
    """Convert an ONNX model to OpenVINO IR (.xml + .bin), weights kept FP32.

    Raises
    ------
    ModelError
        The conversion fails.
    """
    disable_openvino_telemetry()
    import openvino as ov

    try:
        model = ov.convert_model(str(onnx_path))
        ov.save_model(model, str(xml_path), compress_to_fp16=False)
    except (RuntimeError, ov.exceptions.OVError) as e:
        raise ModelError(f"OpenVINO cannot convert {onnx_path}: {e}") from None
    return xml_path


def quantise_openvino(fp32: Path, out_xml: Path, images: list[Path], *, imgsz: int | tuple[int, int], pad_value: int,
                      progress: bool = True, balance_bgr: tuple[float, float, float] | None = None) -> DecodeScope:
    """Write the NNCF INT8 IR of ``fp32`` (ONNX or IR) to ``out_xml``.

    Parameters
    ----------
    fp32 : Path
        The exported FP32 ONNX (or its IR).
    out_xml : Path
        Where the INT8 .xml goes (its .bin beside it).
    images : list of Path
        Calibration images.
    imgsz : int or (int, int)
        The network input: a square's side, or the card's (height, width).
    pad_value : int
        From the FP32 card: the letterbox the runtime applies.
    balance_bgr : three floats, optional
        From the FP32 card: the grey-world target of its frames (None: plain).
    progress : bool
        Unused: NNCF draws its own progress bars (statistics collection, bias
        correction) and has no switch for them.

    Returns
    -------
    DecodeScope
        The nodes kept float.

    Raises
    ------
    ModelError
        The decode subgraph cannot be found, or NNCF fails.
    """
    disable_openvino_telemetry()
    import nncf
    import nncf.errors
    import openvino as ov

    # NNCF logs a line per node it leaves alone; its progress bars say what matters.
    nncf.set_log_level(logging.WARNING)
    # convert_model folds constants (e.g. a convolution's bias becomes one Constant),
    # which the decode walk relies on to tell a biased convolution from decode maths.
    model = ov.convert_model(str(fp32)) if fp32.suffix == ".onnx" else ov.Core().read_model(str(fp32))
    scope = openvino_decode_scope(model)
    logger.info("OpenVINO INT8: %d decode nodes kept float (%s)", len(scope.names),
                ", ".join(sorted(set(scope.types.values()))))
    dataset = nncf.Dataset(images, lambda path: calibration_tensor(path, imgsz, pad_value, balance_bgr))
    try:
        quantised = nncf.quantize(
            model, dataset, preset=nncf.QuantizationPreset.MIXED, target_device=nncf.TargetDevice.CPU,
            subset_size=len(images), ignored_scope=nncf.IgnoredScope(names=list(scope.names), validate=True))
    except (RuntimeError, ValueError, nncf.errors.ValidationError, nncf.errors.InternalError) as e:
        raise ModelError(f"NNCF quantisation of {fp32} failed: {e}") from None
    ov.save_model(quantised, str(out_xml), compress_to_fp16=False)
    check_decode_float_ir(quantised, scope)
    return scope


def check_decode_float_ir(model, scope: DecodeScope) -> None:
    """Refuse an INT8 model in which the DFL softmax or the class sigmoid reads a FakeQuantize.

    Raises
    ------
    ModelError
    """
    keep = set(scope.names)
    bad = []
    for op in model.get_ordered_ops():
        if op.get_friendly_name() in keep and op.get_type_name().lower() in ("softmax", "sigmoid"):
            sources = [i.get_source_output().get_node().get_type_name() for i in op.inputs()]
            if "FakeQuantize" in sources:
                bad.append(op.get_friendly_name())
    if bad:
        raise ModelError(f"INT8 model quantises decode nodes {bad}: boxes and scores would share one "
                         f"int8 scale")

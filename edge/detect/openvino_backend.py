"""OpenVINO backend: the fastest on Intel CPUs, iGPUs and NPUs.

Imported only when ``detector.backend`` is ``openvino`` (see the registry), so a
machine without OpenVINO fails with one clear error naming the extra to install.
Reads OpenVINO IR (.xml + .bin) or ONNX directly.

Compile properties, and why:

- ``PERFORMANCE_HINT=LATENCY``: one frame at a time, as the loop runs.
- ``INFERENCE_PRECISION_HINT``: the CPU plugin picks bf16 by itself on CPUs with
  AMX/AVX512-BF16, which would make an FP32 model not FP32 and round the boxes of
  the float decode subgraph to bf16's 8-bit mantissa (about 2 px at 640). 'auto'
  therefore means f32.
- ``INFERENCE_NUM_THREADS`` from ``detector.threads``: the appliance shares its
  cores with the picking path.
- ``CACHE_DIR``: the compiled blob is cached, so the second start-up is fast.

OpenVINO's usage telemetry is turned off before it loads
(:mod:`edge.detect.openvino_telemetry`).
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from edge.detect.artefact import check_model_file, runtime_message
from edge.detect.card import ModelCard, check_card_against_io
from edge.detect.openvino_telemetry import disable_openvino_telemetry
from edge.detect.settings import DetectorConfig
from edge.detect.yolo import YoloDetector, open_yolo_detector
from edge.errors import ModelError

disable_openvino_telemetry()   # before openvino loads: it reports usage on import

import openvino as ov  # noqa: E402

logger = logging.getLogger(__name__)

#: Shipped default artefact per precision (in ``tomato_edge_models``); OpenVINO reads
#: the FP32 ONNX as it is.
# The IR is named apart from the INT8 ONNX: a card is named after its artefact's stem.
DEFAULT_MODELS = {"int8": "stem_fastmlca_n_int8_ov.xml", "fp32": "stem_fastmlca_n_fp32.onnx"}

#: Virtual devices that take a list of real ones and have no precision of their own.
_VIRTUAL = ("AUTO", "MULTI", "HETERO", "BATCH")


def _dims(partial_shape) -> tuple:
    return tuple(d.get_length() if d.is_static else None for d in partial_shape)


def compile_properties(core: ov.Core, config: DetectorConfig) -> dict[str, object]:
    """The properties ``compile_model`` gets for ``config`` on this machine.

    Raises
    ------
    ModelError
        The device is not present.
    """
    device = config.device
    base = device.split(":")[0].split(".")[0]
    available = core.available_devices  # e.g. ["CPU", "GPU.0", "GPU.1"]
    if base not in _VIRTUAL and device not in available and base not in {d.split(".")[0] for d in available}:
        raise ModelError(f"OpenVINO device {device!r} is not present here (have {core.available_devices}); "
                         f"set detector.device")
    precision = "f32" if config.inference_precision == "auto" else config.inference_precision
    props: dict[str, object] = {"PERFORMANCE_HINT": "LATENCY"}
    if base in _VIRTUAL:
        logger.warning("OpenVINO device %s: precision %s cannot be pinned through a virtual device; "
                       "name the device (CPU, GPU, NPU) to be sure", device, precision)
    else:
        supported = core.get_property(base, "SUPPORTED_PROPERTIES")
        if "INFERENCE_PRECISION_HINT" in supported:
            props["INFERENCE_PRECISION_HINT"] = precision
        else:
            logger.warning("OpenVINO device %s has no precision hint; it runs at its own precision", device)
        if "INFERENCE_NUM_THREADS" in supported:
            props["INFERENCE_NUM_THREADS"] = config.threads
    if config.cache_dir:
        cache = Path(config.cache_dir).expanduser()
        try:
            cache.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise ModelError(f"cannot create OpenVINO cache dir {cache}: {e.strerror}") from None
        props["CACHE_DIR"] = str(cache)
    return props


class OpenVinoEngine:
    """A compiled OpenVINO model whose input tensor shares memory with :attr:`input`.

    Parameters
    ----------
    path : path
        .xml (IR) or .onnx artefact, already checked against its card's hash.
    card : ModelCard
    config : DetectorConfig
        ``device``, ``inference_precision``, ``threads`` and ``cache_dir`` are used.

    Raises
    ------
    ModelError
        Corrupt files, a missing device, load or compile failure, or tensors that
        disagree with the card.
    """

    def __init__(self, path: Path, card: ModelCard, config: DetectorConfig) -> None:
        check_model_file(path)
        core = ov.Core()
        try:
            model = core.read_model(str(path))
        except Exception as e:  # the runtime's errors carry no common class; all mean "bad model"
            raise ModelError(f"OpenVINO cannot read {path}: {runtime_message(e)}") from None
        if len(model.inputs) != 1 or len(model.outputs) != 1:
            raise ModelError(f"model {path} has {len(model.inputs)} inputs and {len(model.outputs)} outputs; "
                             f"an exported YOLOv8 detector has one of each")
        if model.input().get_element_type() != ov.Type.f32:
            raise ModelError(f"model {path} input is {model.input().get_element_type()}; its card says "
                             f"{card.input_dtype}")
        in_ps = model.input().get_partial_shape()
        out_ps = model.output().get_partial_shape()
        check_card_against_io(card, _dims(in_ps), _dims(out_ps) if out_ps.rank.is_static else None,
                              source=path)
        shape = [1, 3, *card.network_hw]
        if in_ps.is_dynamic:
            model.reshape({model.input(): ov.PartialShape(shape)})
        props = compile_properties(core, config)
        try:
            compiled = core.compile_model(model, config.device, props)
        except Exception as e:  # as above
            raise ModelError(f"OpenVINO cannot compile {path} for {config.device}: "
                             f"{runtime_message(e)}") from None
        self._request = compiled.create_infer_request()
        self.input = np.zeros(shape, np.float32)
        self._request.set_input_tensor(ov.Tensor(self.input, shared_memory=True))
        self.precision = self._compiled_precision(compiled)
        self.name = f"openvino {config.device} {self.precision}"
        self._path = path
        logger.info("OpenVINO %s: %s on %s, precision %s, %s", ov.__version__, path.name,
                    config.device, self.precision, {k: v for k, v in props.items() if k != "CACHE_DIR"})

    @staticmethod
    def _compiled_precision(compiled) -> str:
        try:
            value = compiled.get_property("INFERENCE_PRECISION_HINT")
            return value.to_string() if hasattr(value, "to_string") else str(value)
        except RuntimeError:  # virtual devices do not report one
            return "device default"

    def run(self) -> np.ndarray:
        """Infer on :attr:`input`; a view of the runtime's output tensor."""
        try:
            # share_outputs: without it infer() copies every output into a new array.
            self._request.infer(share_outputs=True)
        except RuntimeError as e:
            raise ModelError(f"OpenVINO failed on {self._path.name}: {runtime_message(e)}") from None
        return self._request.get_output_tensor(0).data


def create(config: DetectorConfig, **_context) -> YoloDetector:
    """Registry entry: the YOLO detector on OpenVINO, warmed up."""
    return open_yolo_detector(config, OpenVinoEngine, DEFAULT_MODELS)

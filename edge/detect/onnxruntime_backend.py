"""ONNX Runtime backend: runs everywhere, CPU provider by default.

Imported only when ``detector.backend`` is ``onnxruntime`` (see the registry).
The input and output are bound once with IO binding to numpy buffers this module
owns, so a frame is preprocessed straight into the runtime's input and the output
lands in a fixed buffer: no allocation per frame.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import onnxruntime as ort

from edge.detect.artefact import check_onnx_file, runtime_message
from edge.detect.card import ModelCard, check_card_against_io
from edge.detect.settings import DetectorConfig
from edge.detect.yolo import YoloDetector, open_yolo_detector
from edge.errors import ModelError

logger = logging.getLogger(__name__)

#: Shipped default artefact per precision (in ``tomato_edge_models``).
DEFAULT_MODELS = {"int8": "stem_fastmlca_n_int8.onnx", "fp32": "stem_fastmlca_n_fp32.onnx"}

_CPU = "CPUExecutionProvider"


def _dims(shape) -> tuple:
    """ORT shapes hold ints, or str/None for dynamic axes; keep ints, None for the rest."""
    return tuple(d if isinstance(d, int) else None for d in shape)


def choose_providers(wanted: list[str]) -> list[str]:
    """The wanted providers this build has, in order, with CPU last as the fallback."""
    available = set(ort.get_available_providers())
    chosen = []
    for p in wanted:
        if p in available:
            if p not in chosen:
                chosen.append(p)
        else:
            logger.warning("ONNX Runtime provider %s is not in this build (have %s); skipped",
                           p, sorted(available))
    if _CPU not in chosen:
        chosen.append(_CPU)
    return chosen


class OrtEngine:
    """An ONNX Runtime session bound to a preallocated input and output.

    Parameters
    ----------
    path : path
        The .onnx artefact (already checked against its card's hash).
    card : ModelCard
    config : DetectorConfig
        ``threads``, ``inter_op_threads`` and ``providers`` are used.

    Raises
    ------
    ModelError
        Corrupt file, runtime load failure, or tensors that disagree with the card.
    """

    def __init__(self, path: Path, card: ModelCard, config: DetectorConfig) -> None:
        check_onnx_file(path)
        so = ort.SessionOptions()
        so.intra_op_num_threads = config.threads
        so.inter_op_num_threads = config.inter_op_threads
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        so.log_severity_level = 3  # errors only; warnings about unused initialisers are noise
        providers = choose_providers(config.providers)
        try:
            self._session = ort.InferenceSession(str(path), sess_options=so, providers=providers)
        except Exception as e:  # its own classes, none shared; all mean "bad model"
            raise ModelError(f"ONNX Runtime cannot load {path}: "
                             f"{runtime_message(e)}") from None
        inputs, outputs = self._session.get_inputs(), self._session.get_outputs()
        if len(inputs) != 1 or len(outputs) != 1:
            raise ModelError(f"model {path} has {len(inputs)} inputs and {len(outputs)} outputs; an "
                             f"exported YOLOv8 detector has one of each")
        if inputs[0].type != "tensor(float)":
            raise ModelError(f"model {path} input is {inputs[0].type}; its card says {card.input_dtype}")
        check_card_against_io(card, _dims(inputs[0].shape), _dims(outputs[0].shape), source=path)
        self._in_name, self._out_name = inputs[0].name, outputs[0].name
        self.input = np.zeros((1, 3, *card.network_hw), np.float32)
        # One plain run learns the output shape (it may be dynamic in the file).
        try:
            first = self._session.run([self._out_name], {self._in_name: self.input})[0]
        except Exception as e:  # as above
            raise ModelError(f"ONNX Runtime cannot run {path}: {runtime_message(e)}") from None
        if not isinstance(first, np.ndarray) or first.dtype != np.float32:
            raise ModelError(f"model {path} output is {getattr(first, 'dtype', type(first))}, expected float32")
        check_card_against_io(card, self.input.shape, first.shape, source=path)
        self._output = np.empty_like(first)
        self._binding = self._session.io_binding()
        self._binding.bind_cpu_input(self._in_name, self.input)
        self._binding.bind_output(self._out_name, "cpu", 0, np.float32, list(self._output.shape),
                                  self._output.ctypes.data)
        self.name = f"onnxruntime {self._session.get_providers()[0]}"
        self._path = path
        logger.info("ONNX Runtime %s: %s, providers %s, %d intra-op / %d inter-op threads",
                    ort.__version__, path.name, self._session.get_providers(), config.threads,
                    config.inter_op_threads)

    def run(self) -> np.ndarray:
        """Infer on :attr:`input`; returns the bound output buffer."""
        try:
            self._session.run_with_iobinding(self._binding)
        except Exception as e:  # as above
            raise ModelError(f"ONNX Runtime failed on {self._path.name}: "
                             f"{runtime_message(e)}") from None
        return self._output


def create(config: DetectorConfig, **_context) -> YoloDetector:
    """Registry entry: the YOLO detector on ONNX Runtime, warmed up."""
    return open_yolo_detector(config, OrtEngine, DEFAULT_MODELS)

"""The two small interfaces of the detector: what the service sees, what a runtime gives.

A :class:`Detector` turns a BGR frame into :class:`~edge.types.Detections` in that
frame's pixels. The YOLO detector is one implementation built on an
:class:`InferenceEngine`, which is all a runtime backend (ONNX Runtime, OpenVINO)
has to provide: a preallocated input tensor and a call that fills the output.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from edge.types import Detections


@runtime_checkable
class Detector(Protocol):
    """Finds stems in one frame.

    Implementations warm up in their constructor, so the first :meth:`detect`
    is as fast as the rest and the service may report ready once one is built.
    """

    def detect(self, bgr: np.ndarray) -> Detections:
        """Detect in a BGR uint8 (H, W, 3) frame; boxes in that frame's pixels."""
        ...


@runtime_checkable
class InferenceEngine(Protocol):
    """One compiled network bound to its input buffer.

    Attributes
    ----------
    input : ndarray, shape (1, 3, S, S), float32
        The buffer the runtime reads its input from; the caller writes each frame
        into it in place, so there is no copy and no allocation per frame.
    name : str
        Backend and device, for logs ("onnxruntime CPUExecutionProvider").
    """

    input: np.ndarray
    name: str

    def run(self) -> np.ndarray:
        """Infer on :attr:`input`; the raw output, valid until the next call."""
        ...

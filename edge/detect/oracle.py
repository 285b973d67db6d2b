"""The ``oracle`` backend slot: ground-truth boxes instead of a network.

It lets the picking path be evaluated on the synthetic camera's scenes without any
detector error. It cannot work on a live camera, so building it without a source
of ground truth is an error.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import numpy as np

from edge.detect.settings import DetectorConfig
from edge.errors import ModelError
from edge.types import Detections

logger = logging.getLogger(__name__)


class OracleDetector:
    """Returns what ``ground_truth()`` says is in the current frame."""

    def __init__(self, ground_truth: Callable[[], Detections], *, max_det: int) -> None:
        self._ground_truth = ground_truth
        self._max_det = max_det

    def detect(self, bgr: np.ndarray) -> Detections:
        dets = self._ground_truth()
        if not isinstance(dets, Detections):
            raise ModelError(f"oracle ground truth gave {type(dets).__name__}, expected Detections")
        if len(dets) > self._max_det:
            dets = Detections(dets.xyxy_px[:self._max_det], dets.score[:self._max_det],
                              dets.class_id[:self._max_det])
        return dets


def create(config: DetectorConfig, *, ground_truth: Callable[[], Detections] | None = None,
           **_context) -> OracleDetector:
    """Registry entry of the ``oracle`` backend.

    Raises
    ------
    ModelError
        No ground truth was given (a live camera has none).
    """
    if ground_truth is None:
        raise ModelError("detector backend 'oracle' returns the synthetic camera's ground-truth boxes and "
                         "has none here: use it only with camera.source=synthetic (the caller must pass "
                         "ground_truth=...), or choose backend onnxruntime or openvino")
    return OracleDetector(ground_truth, max_det=config.max_detections)

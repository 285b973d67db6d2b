"""Stem detector: one ``Detector`` protocol, backends by name, shared NumPy pre/postprocessing.

Importing this package imports no runtime; :func:`build_detector` imports the one
``detector.backend`` names.
"""

from edge.detect.protocol import Detector, InferenceEngine
from edge.detect.registry import BACKENDS, build_detector
from edge.detect.settings import DetectorConfig

__all__ = ["BACKENDS", "Detector", "DetectorConfig", "InferenceEngine", "build_detector"]

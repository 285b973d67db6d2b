"""Backends by name, imported only when asked for.

``detector.backend`` picks one entry; its module is imported then and only then,
so a machine without, say, OpenVINO runs the ONNX Runtime backend untouched, and
asking for OpenVINO there is one clear :class:`ModelRuntimeMissingError` naming
what to install.
Core code never tests a backend's name: everything a backend needs to say lives
in its entry and its module.
"""

from __future__ import annotations

import importlib
import logging
from collections.abc import Callable
from dataclasses import dataclass

from edge.detect.protocol import Detector
from edge.detect.settings import DetectorConfig
from edge.errors import ModelConfigError, ModelRuntimeMissingError
from edge.types import Detections

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class BackendEntry:
    """Where a backend lives and what it needs.

    Attributes
    ----------
    target : str
        ``"module:function"``; the function takes ``(config, **context)`` and
        returns a warmed-up :class:`Detector`.
    runtime : str or None
        Top-level module of the runtime the backend imports.
    install : str
        How to get that runtime, for the error message.
    """

    target: str
    runtime: str | None = None
    install: str = ""


BACKENDS: dict[str, BackendEntry] = {
    "onnxruntime": BackendEntry("edge.detect.onnxruntime_backend:create", "onnxruntime",
                                'pip install "tomato-edge" (onnxruntime is a core dependency)'),
    "openvino": BackendEntry("edge.detect.openvino_backend:create", "openvino",
                             'pip install "tomato-edge[appliance]"'),
    # Ground-truth boxes of the synthetic camera: the picking path's evaluation only.
    "oracle": BackendEntry("edge.detect.oracle:create"),
}


def load_backend(name: str) -> Callable[..., Detector]:
    """Import backend ``name`` and return its factory.

    Raises
    ------
    ModelConfigError
        Unknown name (a config error).
    ModelRuntimeMissingError
        The backend's runtime is not installed (or broken).
    """
    try:
        entry = BACKENDS[name]
    except KeyError:
        raise ModelConfigError(f"unknown detector backend {name!r}; choose one of {sorted(BACKENDS)}") from None
    module_name, _, attr = entry.target.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        missing = (getattr(e, "name", None) or "").split(".")[0]
        if entry.runtime is not None and (missing == entry.runtime or entry.runtime in str(e)):
            what = "is not installed" if isinstance(e, ModuleNotFoundError) else f"cannot be imported ({e})"
            raise ModelRuntimeMissingError(f"detector backend {name!r} needs {entry.runtime}, which {what}: "
                             f"{entry.install}") from None
        raise
    return getattr(module, attr)


def build_detector(config: DetectorConfig, *,
                   ground_truth: Callable[[], Detections] | None = None) -> Detector:
    """Build the detector ``config`` describes, warmed up and ready.

    Parameters
    ----------
    config : DetectorConfig
    ground_truth : callable, optional
        Only for the ``oracle`` backend: returns the true boxes of the frame being
        processed (the synthetic camera provides it). Other backends ignore it.

    Returns
    -------
    Detector

    Raises
    ------
    ModelConfigError
        Unknown backend; missing model or card; an artefact that disagrees with
        its card or a card with the config (a config error, exit status 78).
    ModelRuntimeMissingError
        The backend's runtime is not installed.
    ModelError
        A model that passes its card but cannot run (corrupt weights, bad layout).
    """
    factory = load_backend(config.backend)
    detector = factory(config, ground_truth=ground_truth)
    logger.info("detector backend %s ready", config.backend)
    return detector

"""Install's check: the model loads on the configured backend and runs in budget here.

A card says what an artefact is; only running it on this machine says that it
works here. The check builds the detector exactly as the service would (through
:func:`edge.detect.registry.build_detector`, whose warm-up refuses an output that
is not the card's layout), runs it on one fixed synthetic scene, and holds the
median of a few timed runs against ``deploy.latency_budget_ms``.
"""

from __future__ import annotations

import logging
import platform
import statistics
import time
from pathlib import Path

from edge.deploy.settings import DeployConfig
from edge.detect.registry import build_detector
from edge.detect.settings import DetectorConfig
from edge.errors import ModelConfigError, ModelError

logger = logging.getLogger(__name__)


def check_model(artefact: Path, detector: DetectorConfig, deploy: DeployConfig) -> dict:
    """Load ``artefact`` with the configured detector settings and time it on the check scene.

    Parameters
    ----------
    artefact : Path
        The artefact inside the store (its card beside it).
    detector : DetectorConfig
        The configured backend and thresholds; ``model_path`` is replaced.
    deploy : DeployConfig
        ``check_seed``, ``check_runs`` and ``latency_budget_ms``.

    Returns
    -------
    dict
        ``backend``, ``host``, ``scene_seed``, ``runs``, ``median_ms``,
        ``detections`` (on the check scene), ``budget_ms``.

    Raises
    ------
    ModelConfigError
        The configured backend runs no model file, or the artefact is not one it reads.
    ModelError
        The model does not load or warm up, or its median is over the budget.
    """
    if detector.backend == "oracle":
        raise ModelConfigError("detector.backend 'oracle' runs no model file: install checks a model on "
                               "the backend the service uses (onnxruntime or openvino)")
    from edge.sim.scene import render_scene

    built = build_detector(detector.model_copy(update={"model_path": str(artefact)}))
    bgr = render_scene(deploy.check_seed).frame.bgr
    times_ms, found = [], 0
    for _ in range(deploy.check_runs):
        t0 = time.perf_counter()
        found = len(built.detect(bgr))
        times_ms.append((time.perf_counter() - t0) * 1e3)
    median_ms = statistics.median(times_ms)
    result = {"backend": detector.backend, "host": platform.node(), "scene_seed": deploy.check_seed,
              "runs": deploy.check_runs, "median_ms": round(median_ms, 1), "detections": found,
              "budget_ms": deploy.latency_budget_ms}
    if median_ms > deploy.latency_budget_ms:
        raise ModelError(f"model {artefact.name} takes {median_ms:.0f} ms (median of {deploy.check_runs} runs "
                         f"on {detector.backend}) on the check scene, over deploy.latency_budget_ms="
                         f"{deploy.latency_budget_ms:g} on this machine: too slow to install here")
    logger.info("check passed: %s on %s, median %.0f ms (budget %g), %d detections on scene %d",
                artefact.name, detector.backend, median_ms, deploy.latency_budget_ms, found, deploy.check_seed)
    return result

"""The shipped artefacts (models/*.onnx, the OpenVINO IR, their cards) load and work.

Each is loaded as the appliance loads it, through its card and the card checks (no
model_path, the shipped defaults), and run on one fixed synthetic scene: the
detector must find a stem where the truth has one, on each backend and
precision; the picking path's learned models must put the picking point on a true
stem. No train extra is needed.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from edge.config import parse_config
from edge.detect import DetectorConfig, build_detector
from edge.detect.openvino_telemetry import disable_openvino_telemetry
from edge.detect.postprocess import box_iou
from edge.picking import pick
from edge.types import Detections, PickStatus

pytest.importorskip("edge.sim.scene", reason="the scene generator (edge.sim.scene) is not importable yet")
# Before anything imports openvino: its import sends a usage event otherwise.
disable_openvino_telemetry()

#: A scene with two labelled stems in plain view, which the shipped detector finds.
SCENE_SEED = 2
#: A found box matches a true one from this IoU (the detection benchmarks' mAP50).
MATCH_IOU = 0.5
#: A picking point on a stem lies this close to its true mask (eval picking's own).
ON_MASK_PX = 2.0


@pytest.fixture(scope="module")
def scene():
    from edge.sim.scene import render_scene

    sc = render_scene(SCENE_SEED)
    assert sc.labelled, "the fixed scene must hold labelled stems, or these tests prove nothing"
    return sc


@pytest.mark.parametrize("backend, precision, artefact", [
    ("onnxruntime", "int8", "stem_fastmlca_n_int8.onnx"),
    ("onnxruntime", "fp32", "stem_fastmlca_n_fp32.onnx"),
    ("openvino", "int8", "stem_fastmlca_n_int8_ov.xml"),    # the IR
    ("openvino", "fp32", "stem_fastmlca_n_fp32.onnx"),      # OpenVINO reads the ONNX as it is
])
def test_the_shipped_detector_finds_a_true_stem(scene, backend, precision, artefact):
    if backend == "openvino" and importlib.util.find_spec("openvino") is None:
        pytest.skip("the appliance extra's OpenVINO is not installed")
    det = build_detector(DetectorConfig(backend=backend, precision=precision, threads=1))
    assert det.source.endswith(artefact) and det.card.precision == precision
    found = det.detect(scene.frame.bgr)
    assert len(found) >= 1, f"{backend} {precision}: no stem found"
    truth = np.asarray([s.box_xyxy_px for s in scene.labelled], np.float32)
    best = max(float(box_iou(t, found.xyxy_px).max()) for t in truth)
    assert best >= MATCH_IOU, f"{backend} {precision}: best IoU with a true stem is {best:.2f}"


def _distance_px(mask: np.ndarray, u: float, v: float) -> float:
    rows, cols = np.nonzero(mask)
    return float(np.sqrt(np.min((rows - v) ** 2 + (cols - u) ** 2)))


@pytest.mark.parametrize("picking", [
    {},                                        # the shipped stem map
    {"stem_map": None},                        # K-means and the shipped stem ranker
])
def test_the_shipped_picking_models_put_the_point_on_a_true_stem(scene, picking):
    cfg = parse_config({"picking": picking})
    stems = scene.labelled
    results = pick(scene.frame, Detections.from_boxes([s.box_xyxy_px for s in stems]), cfg.picking, cfg.geometry)
    on_stem = [r.status is PickStatus.OK and _distance_px(s.mask, *r.uv_px) <= ON_MASK_PX
               for s, r in zip(stems, results, strict=True)]
    assert all(on_stem), [(r.status.value, r.reason) for r in results]
    assert {r.debug["segmenter"] for r in results} == {"stem_map" if not picking else "kmeans"}

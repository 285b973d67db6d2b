"""ONNX Runtime FP32, OpenVINO FP32 and ultralytics' own predict agree on the same weights."""

from __future__ import annotations

import subprocess
import sys
import tracemalloc

import numpy as np
import pytest

from edge.detect import DetectorConfig, build_detector
from edge.detect.postprocess import box_iou
from edge.types import Detections

CONF, IOU, MAX_DET = 0.25, 0.45, 100


def _config(backend, path, **kw):
    """Plain NMS, as ultralytics' predict (box voting moves boxes: ``test_detect_postprocess``)."""
    return DetectorConfig(backend=backend, model_path=str(path), precision="fp32",
                          conf_threshold=CONF, iou_threshold=IOU, max_detections=MAX_DET,
                          threads=1, **{"box_merge_iou": None, **kw})


def _ultralytics(tiny, bgr):
    r = tiny.yolo.predict(bgr, imgsz=tiny.imgsz, rect=False, conf=CONF, iou=IOU, max_det=MAX_DET,
                          device="cpu", verbose=False)[0]
    return r.boxes.xyxy.numpy(), r.boxes.conf.numpy()


def _assert_same(ours, ref_xyxy, ref_score, what):
    assert len(ours) == len(ref_xyxy), f"{what}: {len(ours)} boxes, ultralytics {len(ref_xyxy)}"
    for box, score in zip(ref_xyxy, ref_score, strict=True):
        iou = box_iou(box, ours.xyxy_px)
        assert iou.max() >= 0.95, f"{what}: no box matches {box} (best IoU {iou.max():.3f})"
        # Boxes that reach into the padding are clipped to the frame after NMS, so two of them
        # can coincide there: of the boxes that match, the one nearest in score is its twin.
        near = np.nonzero(iou >= 0.95)[0]
        j = int(near[np.argmin(np.abs(ours.score[near] - score))])
        assert abs(float(ours.score[j]) - float(score)) < 1e-3, f"{what}: score {ours.score[j]} vs {score}"


@pytest.fixture(scope="module")
def detectors(tiny_model):
    return {
        "onnxruntime": build_detector(_config("onnxruntime", tiny_model.onnx)),
        "openvino-ir": build_detector(_config("openvino", tiny_model.openvino)),
        "openvino-onnx": build_detector(_config("openvino", tiny_model.onnx)),
    }


def test_backends_match_ultralytics_predict(tiny_model, detectors, frames):
    total = 0
    for hw, bgr in frames.items():
        ref_xyxy, ref_score = _ultralytics(tiny_model, bgr)
        total += len(ref_xyxy)
        for name, det in detectors.items():
            ours = det.detect(bgr)
            _assert_same(ours, ref_xyxy, ref_score, f"{name} on {hw}")
            assert ours.xyxy_px.max(initial=0) <= max(hw) and ours.xyxy_px.min(initial=0) >= 0
    assert total >= 10, "the tiny model must give boxes, or this test proves nothing"


def test_detect_is_its_three_stages_and_gives_boxes_in_the_frame_s_pixels(detectors, frames):
    """What the service relies on of any Detector: Detections in the frame's own pixels."""
    n = 0
    for name, det in detectors.items():
        for (h, w), bgr in frames.items():
            ours = det.detect(bgr)
            assert type(ours) is Detections, name
            staged = det.postprocess(det.infer(), det.preprocess(bgr))
            np.testing.assert_array_equal(ours.xyxy_px, staged.xyxy_px)
            np.testing.assert_array_equal(ours.score, staged.score)
            assert len(ours) <= MAX_DET and np.all(ours.score >= CONF) and np.all(ours.class_id == 0), name
            assert np.all(ours.xyxy_px[:, [0, 2]] <= w) and np.all(ours.xyxy_px[:, [1, 3]] <= h), (name, h, w)
            n += len(ours)
    assert n > 0, "no detector gave a box, so nothing above was checked"


def test_buffers_are_reused_and_results_repeat(detectors, frames):
    """The input is written in place each frame; a frame gives the same boxes every time."""
    a, b = frames[(720, 1280)], frames[(640, 360)]
    for name, det in detectors.items():
        ptr = det.engine.input.ctypes.data
        first = det.detect(a)
        other = det.detect(b)
        again = det.detect(a)
        assert det.engine.input.ctypes.data == ptr, name
        np.testing.assert_array_equal(first.xyxy_px, again.xyxy_px)
        assert not np.array_equal(first.xyxy_px, other.xyxy_px[: len(first)]), f"{name} ignores its input"


def test_no_per_frame_allocation(detectors, frames):
    """Beyond the runtime's own: no new input, resize or output buffers per frame.

    At 320 the input tensor is 1.2 MB, the resized 720p frame 170 kB, the raw output
    42 kB and a uint8-to-float cast buffer 32 kB; the small arrays of the candidate
    boxes are all a frame may allocate.
    """
    bgr = frames[(720, 1280)]
    for name, det in detectors.items():
        det.detect(bgr)   # the first frame of a size prepares the letterbox buffers
        tracemalloc.start()
        try:
            for _ in range(3):
                det.detect(bgr)
            _, peak = tracemalloc.get_traced_memory()
        finally:
            tracemalloc.stop()
        assert peak < 24 * 1024, f"{name}: {peak} bytes allocated per frame"


def test_openvino_fp32_really_runs_f32(detectors):
    for name in ("openvino-ir", "openvino-onnx"):
        assert detectors[name].engine.precision == "f32", name


def test_openvino_bf16_hint_is_applied_where_supported(tiny_model):
    ov = pytest.importorskip("openvino")
    if "BF16" not in ov.Core().get_property("CPU", "OPTIMIZATION_CAPABILITIES"):
        pytest.skip("this CPU has no bf16")
    det = build_detector(_config("openvino", tiny_model.openvino, inference_precision="bf16"))
    assert det.engine.precision == "bf16"


def test_openvino_cache_dir_is_filled(tiny_model, tmp_path):
    cache = tmp_path / "ov_cache"
    build_detector(_config("openvino", tiny_model.openvino, cache_dir=str(cache)))
    assert any(cache.iterdir()), "OpenVINO wrote nothing to its cache dir"


def test_onnxruntime_skips_missing_providers_with_cpu_fallback(tiny_model, caplog):
    det = build_detector(_config("onnxruntime", tiny_model.onnx,
                                 providers=["NoSuchExecutionProvider", "CPUExecutionProvider"]))
    assert det.engine.name == "onnxruntime CPUExecutionProvider"
    assert "NoSuchExecutionProvider" in caplog.text


def test_runtime_path_imports_no_torch(tiny_model):
    """edge/ never imports torch or ultralytics, even to build and run a detector."""
    code = (
        "import socket, sys, numpy as np\n"
        "def refuse(*a, **k): raise OSError('network access')\n"
        "socket.socket.connect = refuse\n"
        "socket.getaddrinfo = refuse\n"
        "from edge.detect import DetectorConfig, build_detector\n"
        f"for be in ('onnxruntime', 'openvino'):\n"
        f"    d = build_detector(DetectorConfig(backend=be, model_path={str(tiny_model.onnx)!r}, precision='fp32'))\n"
        "    d.detect(np.zeros((720, 1280, 3), np.uint8))\n"
        "bad = [m for m in ('torch', 'ultralytics', 'torchvision') if m in sys.modules]\n"
        "print('imported:', bad)\n"
        "sys.exit(1 if bad else 0)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.train
def test_a_rectangular_input_matches_ultralytics_predict(frames, tmp_path):
    """A random YOLOv8n exported at (height, width) = (160, 320): every backend letterboxes, runs and
    decodes it as ultralytics' predict does at that size. (A model of its own: an export writes beside
    the weights, and the session's tiny model must stay as it is.)"""
    pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    from edge.detect.card import load_card
    from tomato_edge_tools._bench_models import build_random_yolo, export_fp32, model_yaml

    yaml_path, scale = model_yaml("yolov8n")
    yolo = build_random_yolo(yaml_path, tmp_path, imgsz=320, scale=scale)
    rect = export_fp32(yolo, imgsz=(160, 320), formats=("onnx", "openvino"))
    card = load_card(rect["onnx"])
    assert card.imgsz == 320 and card.network_hw == (160, 320) and card.describe_input() == "320x160"
    dets = {"onnxruntime": build_detector(_config("onnxruntime", rect["onnx"])),
            "openvino-ir": build_detector(_config("openvino", rect["openvino"]))}
    total = 0
    for hw, bgr in frames.items():
        r = yolo.predict(bgr, imgsz=[160, 320], rect=False, conf=CONF, iou=IOU, max_det=MAX_DET,
                         device="cpu", verbose=False)[0]
        total += len(r.boxes)
        for name, det in dets.items():
            assert det.engine.input.shape == (1, 3, 160, 320)
            _assert_same(det.detect(bgr), r.boxes.xyxy.numpy(), r.boxes.conf.numpy(), f"{name} on {hw}")
    assert total >= 5, "the random model must give boxes, or this test proves nothing"

"""Test-time flip: the anchor mirror, the fusion, and the shipped detector run with it."""

import numpy as np
import pytest

from edge.detect.card import expected_anchors
from edge.detect.flip import fuse_mirrored, mirror_input, mirror_order
from edge.errors import ModelConfigError

STRIDES = [8, 16, 32]


def _anchor_centres(input_hw, strides):
    h, w = input_hw
    xs, ys = [], []
    for s in strides:
        gy, gx = np.mgrid[0:h // s, 0:w // s]
        xs.append(((gx + 0.5) * s).ravel())
        ys.append(((gy + 0.5) * s).ravel())
    return np.concatenate(xs), np.concatenate(ys)


@pytest.mark.parametrize("input_hw", [(480, 800), (640, 640), (384, 640)])
def test_each_anchor_goes_to_its_mirror_position_and_back(input_hw):
    order = mirror_order(input_hw, STRIDES)
    assert order.shape == (expected_anchors(input_hw, STRIDES),)
    assert np.array_equal(order[order], np.arange(order.size))   # an involution
    x, y = _anchor_centres(input_hw, STRIDES)
    assert np.array_equal(x[order], input_hw[1] - x) and np.array_equal(y[order], y)


def test_an_input_a_grid_does_not_cover_whole_is_refused():
    with pytest.raises(ModelConfigError, match="multiples of every stride.*480x808.*stride 16"):
        mirror_order((480, 808), STRIDES)


def test_fusing_an_output_with_its_own_mirror_image_changes_nothing():
    rng = np.random.default_rng(0)
    order = mirror_order((64, 96), STRIDES)
    raw = rng.uniform(0, 1, (1, 5, order.size)).astype(np.float32)
    raw[:, 0] *= 96
    mirrored = raw[:, :, order].copy()
    mirrored[:, 0] = 96 - mirrored[:, 0]
    np.testing.assert_allclose(fuse_mirrored(raw, mirrored, order, 96), raw, atol=1e-5)


def test_mirroring_the_input_twice_gives_it_back():
    t = np.random.default_rng(1).random((1, 3, 4, 6)).astype(np.float32)
    m = t.copy()
    mirror_input(m)
    assert np.array_equal(m, t[..., ::-1])
    mirror_input(m)
    assert np.array_equal(m, t)


@pytest.fixture(scope="module")
def flipping_detector():
    from edge.detect import build_detector
    from edge.detect.settings import DetectorConfig

    return build_detector(DetectorConfig(backend="onnxruntime", precision="fp32", threads=1, test_time_flip=True))


@pytest.fixture(scope="module")
def frame():
    from edge.sim.scene import render_scene

    return render_scene(20000).frame.bgr


def test_the_flip_sees_a_mirrored_frame_as_the_mirror_of_the_frame(flipping_detector, frame):
    dets = flipping_detector.detect(frame)
    mirrored = flipping_detector.detect(np.ascontiguousarray(frame[:, ::-1]))
    assert len(dets) >= 1 and len(mirrored) == len(dets)
    w = frame.shape[1]
    back = mirrored.xyxy_px[:, [2, 1, 0, 3]] * np.array([-1, 1, -1, 1], np.float32) + np.array([w, 0, w, 0])
    i = np.argsort(dets.xyxy_px[:, 0])
    j = np.argsort(back[:, 0])
    np.testing.assert_allclose(back[j], dets.xyxy_px[i], atol=0.05)
    np.testing.assert_allclose(mirrored.score[j], dets.score[i], atol=1e-4)


def test_the_flip_leaves_the_input_as_it_was_and_changes_the_output(flipping_detector, frame):
    flipping_detector.preprocess(frame)
    before = flipping_detector.engine.input.copy()
    fused = flipping_detector.infer()
    assert np.array_equal(flipping_detector.engine.input, before)
    plain = np.array(flipping_detector.engine.run(), copy=True)   # the buffer's own run, unflipped
    assert fused.shape == plain.shape and not np.allclose(fused, plain)


def test_the_flip_finds_the_stems_the_plain_run_finds_where_it_finds_them(flipping_detector, frame):
    from edge.detect import build_detector
    from edge.detect.postprocess import box_iou
    from edge.detect.settings import DetectorConfig

    plain = build_detector(DetectorConfig(backend="onnxruntime", precision="fp32", threads=1)).detect(frame)
    fused = flipping_detector.detect(frame)
    assert len(plain) >= 1
    best = [float(box_iou(b, fused.xyxy_px).max()) for b in plain.xyxy_px[plain.score >= 0.5]]
    assert best and min(best) > 0.8   # a wrongly mirrored anchor grid puts its boxes elsewhere

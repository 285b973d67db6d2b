"""Typed records say what shape they got."""

from __future__ import annotations

import numpy as np
import pytest

from edge.sim.camera_model import D455_COLOUR_1280x720 as INTR
from edge.types import Detections, Frame, Intrinsics, PickResult, PickStatus, Target


def _frame(**kw):
    args = dict(seq=0, t_capture_s=0.0, bgr=np.zeros((720, 1280, 3), np.uint8),
                depth_mm=np.zeros((720, 1280), np.uint16), intrinsics=INTR)
    args.update(kw)
    return Frame(**args)


@pytest.mark.parametrize("kw, msg", [
    (dict(bgr=np.zeros((720, 1280), np.uint8)), "bgr must be"),               # grey, not BGR
    (dict(bgr=np.zeros((720, 1280, 3), np.float32)), "bgr must be"),          # float image
    (dict(depth_mm=np.zeros((720, 1280), np.float32)), "uint16"),             # metres as float
    (dict(depth_mm=np.zeros((480, 848), np.uint16)), "aligned"),              # not aligned
    (dict(bgr=np.zeros((480, 640, 3), np.uint8), depth_mm=np.zeros((480, 640), np.uint16)), "intrinsics"),
    (dict(seq=-1), "seq"),
])
def test_frame_rejects(kw, msg):
    with pytest.raises(ValueError, match=msg):
        _frame(**kw)


def test_detections_shapes():
    d = Detections.from_boxes([[1, 2, 3, 4]], [0.9])
    assert len(d) == 1 and d.xyxy_px.dtype == np.float32
    with pytest.raises(ValueError, match=r"xyxy_px must be \(N, 4\), got \(3,\)"):
        Detections(np.zeros(3, np.float32), np.zeros(0, np.float32), np.zeros(0, np.int64))
    with pytest.raises(ValueError, match="score must be"):
        Detections(np.zeros((2, 4), np.float32), np.zeros(1, np.float32), np.zeros(2, np.int64))
    with pytest.raises(ValueError, match="x2 >= x1"):
        Detections.from_boxes([[5, 0, 1, 4]])
    assert len(Detections.empty()) == 0


def test_intrinsics_checks():
    with pytest.raises(ValueError, match="focal"):
        Intrinsics(640, 480, 0.0, 600.0, 320.0, 240.0)
    with pytest.raises(ValueError, match="distortion model"):
        Intrinsics(640, 480, 600.0, 600.0, 320.0, 240.0, model="fisheye")
    assert INTR.K[0, 0] == INTR.fx_px


def test_ok_pick_needs_a_measured_point_and_target_is_finite():
    with pytest.raises(ValueError, match="OK PickResult"):
        PickResult(PickStatus.OK, (0, 0, 1, 1), 0.9)
    PickResult(PickStatus.NO_VALID_DEPTH, (0, 0, 1, 1), 0.9, reason="all depth invalid")
    with pytest.raises(ValueError, match="finite"):
        Target(1, 0.0, (float("nan"), 0.0, 0.0), 0.5)
    with pytest.raises(ValueError, match="score"):
        Target(1, 0.0, (0.0, 0.0, 0.0), 1.5)

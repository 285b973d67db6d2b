"""Decode, NMS and rescale: hand-made cases, invariants, and a recorded raw output."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from edge.detect.postprocess import (
    box_iou,
    decode_yolov8,
    merge_boxes,
    nms,
    pairwise_iou,
    postprocess,
    scale_boxes,
)
from edge.detect.preprocess import letterbox_geometry

FIXTURE = Path(__file__).parent / "data" / "yolov8n_raw_320.npz"


def _raw(columns, nc=1):
    """A (1, 4+nc, A) output from rows of (cx, cy, w, h, score_0, ..., score_nc-1)."""
    return np.asarray(columns, np.float32).T[None].reshape(1, 4 + nc, -1).copy()


# --- decode ------------------------------------------------------------------------------

def test_decode_xywh_to_xyxy_and_threshold_is_strict():
    raw = _raw([[50, 40, 20, 10, 0.9],
                [10, 10, 4, 4, 0.25],     # exactly at the threshold: dropped, as ultralytics' ">"
                [100, 100, 50, 30, 0.3]])
    xyxy, score, cls = decode_yolov8(raw, conf_threshold=0.25)
    np.testing.assert_array_equal(xyxy, [[40, 35, 60, 45], [75, 85, 125, 115]])
    np.testing.assert_allclose(score, [0.9, 0.3])
    assert cls.tolist() == [0, 0] and cls.dtype == np.int64


def test_decode_multiclass_takes_best_class():
    raw = _raw([[10, 10, 2, 2, 0.1, 0.8, 0.3],
                [20, 20, 2, 2, 0.6, 0.2, 0.1],
                [30, 30, 2, 2, 0.1, 0.1, 0.2]], nc=3)
    xyxy, score, cls = decode_yolov8(raw, conf_threshold=0.25)
    assert cls.tolist() == [1, 0]
    np.testing.assert_allclose(score, [0.8, 0.6])


def test_decode_caps_candidates_by_score():
    raw = _raw([[i, i, 2, 2, 0.3 + i / 100] for i in range(10)])
    _, score, _ = decode_yolov8(raw, conf_threshold=0.25, max_candidates=3)
    np.testing.assert_allclose(score, [0.39, 0.38, 0.37], rtol=1e-6)


def test_decode_empty_and_bad_shapes():
    xyxy, score, cls = decode_yolov8(_raw([[1, 1, 1, 1, 0.1]]), conf_threshold=0.25)
    assert xyxy.shape == (0, 4) and score.shape == (0,) and cls.shape == (0,)
    with pytest.raises(ValueError, match="4 \\+ nc"):
        decode_yolov8(np.zeros((1, 4, 10), np.float32), conf_threshold=0.25)   # no class row
    with pytest.raises(ValueError, match="anchors"):
        decode_yolov8(np.zeros((2, 5, 10), np.float32), conf_threshold=0.25)   # batch of two


# --- NMS ---------------------------------------------------------------------------------

def test_nms_hand_made_table():
    b = np.array([[0, 0, 10, 10],       # 0 best
                  [1, 1, 11, 11],       # 1 IoU 0.68 with 0: suppressed at 0.5, kept at 0.7
                  [20, 20, 30, 30],     # 2 disjoint
                  [0, 0, 10, 10]],      # 3 duplicate of 0, other class
                 np.float32)
    s = np.array([0.9, 0.8, 0.7, 0.6], np.float32)
    c = np.array([0, 0, 0, 1])
    assert nms(b, s, c, iou_threshold=0.5).tolist() == [0, 2, 3]
    assert nms(b, s, c, iou_threshold=0.7).tolist() == [0, 1, 2, 3]
    assert nms(b, s, None, iou_threshold=0.5).tolist() == [0, 2]          # class-agnostic
    assert nms(b, s, c, iou_threshold=0.5, max_det=2).tolist() == [0, 2]
    assert nms(b[:0], s[:0], c[:0], iou_threshold=0.5).tolist() == []
    assert nms(b[:1], s[:1], c[:1], iou_threshold=0.5).tolist() == [0]


def test_nms_equal_scores_keep_input_order():
    b = np.array([[0, 0, 10, 10], [0, 0, 10, 10], [0, 0, 10, 10]], np.float32)
    assert nms(b, np.array([0.5, 0.5, 0.5]), iou_threshold=0.5).tolist() == [0]


def test_nms_zero_area_boxes_do_not_divide_by_zero():
    b = np.array([[5, 5, 5, 5], [5, 5, 5, 5], [0, 0, 1, 1]], np.float32)
    with np.errstate(all="raise"):
        keep = nms(b, np.array([0.9, 0.8, 0.7]), iou_threshold=0.5)
    assert keep.tolist() == [0, 1, 2]   # IoU of empty boxes is 0: nothing suppressed


def _random_boxes(rng, k):
    c = rng.uniform(0, 320, (k, 2))
    wh = rng.uniform(1, 150, (k, 2))
    return (np.concatenate([c - wh / 2, c + wh / 2], 1).astype(np.float32),
            rng.uniform(0.25, 1, k).astype(np.float32), rng.integers(0, 3, k))


@pytest.mark.parametrize("seed", range(5))
def test_nms_invariants(seed):
    rng = np.random.default_rng(seed)
    b, s, c = _random_boxes(rng, 150)
    keep = nms(b, s, c, iou_threshold=0.45)
    assert np.all(np.diff(s[keep]) <= 0), "kept boxes must come best first"
    for i, k in enumerate(keep):
        same = keep[i + 1:][c[keep[i + 1:]] == c[k]]
        if same.size:
            assert box_iou(b[k], b[same]).max() <= 0.45 + 1e-6, "two kept boxes of one class overlap"
    dropped = np.setdiff1d(np.arange(len(s)), keep)
    for d in dropped:   # every dropped box is covered by a better kept box of its class
        cover = keep[(c[keep] == c[d]) & (s[keep] >= s[d])]
        assert cover.size and box_iou(b[d], b[cover]).max() > 0.45 - 1e-6


def test_nms_matches_torchvision():
    torch = pytest.importorskip("torch")
    torchvision = pytest.importorskip("torchvision")
    rng = np.random.default_rng(42)
    for _ in range(200):
        b, s, c = _random_boxes(rng, int(rng.integers(1, 200)))
        thr = float(rng.uniform(0.1, 0.9))
        offset = torch.from_numpy(c.astype(np.float32) * 7680)[:, None]
        theirs = torchvision.ops.nms(torch.from_numpy(b) + offset, torch.from_numpy(s), thr).numpy()
        np.testing.assert_array_equal(nms(b, s, c, iou_threshold=thr, max_det=1000), theirs)


# --- rescale -----------------------------------------------------------------------------

def test_scale_boxes_undoes_letterbox_and_clips():
    geo = letterbox_geometry((720, 1280), 640)          # gain 0.5, 140 px padding on top
    boxes = np.array([[100, 240, 200, 340],             # inside
                      [-10, 100, 700, 600]], np.float32)  # beyond every edge
    out = scale_boxes(boxes, geo)
    np.testing.assert_allclose(out[0], [200, 200, 400, 400])
    np.testing.assert_allclose(out[1], [0, 0, 1280, 720])
    assert out is boxes   # in place


# --- the recorded raw output of a real exported head -------------------------------------

@pytest.fixture(scope="module")
def recorded():
    if not FIXTURE.is_file():
        pytest.fail(f"missing fixture {FIXTURE}; run tests/edge/detect/make_fixtures.py")
    return dict(np.load(FIXTURE))


def _settings(rec):
    return [(k, float(c), float(i), int(m)) for k, (c, i, m) in enumerate(rec["settings"])]


def test_recorded_raw_matches_ultralytics_boxes(recorded):
    """Our decode + NMS + rescale reproduce ultralytics' on a real head output."""
    raw = recorded["raw"]
    assert raw.shape == (1, 5, 2100) and raw.dtype == np.float32
    geo = letterbox_geometry(tuple(recorded["src_hw"]), int(recorded["imgsz"]))
    for k, conf, iou, max_det in _settings(recorded):
        dets = postprocess(raw, geo, conf_threshold=conf, iou_threshold=iou, max_det=max_det)
        expected = recorded[f"xyxy_{k}"]
        assert len(dets) == len(expected) > 0, f"setting {k}"
        np.testing.assert_allclose(dets.xyxy_px, expected, rtol=0, atol=1e-3)
        np.testing.assert_allclose(dets.score, recorded[f"score_{k}"], rtol=0, atol=1e-6)
        np.testing.assert_array_equal(dets.class_id, recorded[f"class_{k}"])


def test_recorded_raw_matches_ultralytics_live(recorded):
    """The same, against ultralytics' functions now (other thresholds than recorded)."""
    torch = pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    from ultralytics.utils import ops
    from ultralytics.utils.nms import non_max_suppression

    raw = recorded["raw"]
    hw, imgsz = tuple(int(v) for v in recorded["src_hw"]), int(recorded["imgsz"])
    geo = letterbox_geometry(hw, imgsz)
    for conf, iou, max_det in [(0.1, 0.3, 100), (0.5, 0.45, 5), (0.01, 0.9, 300)]:
        det = non_max_suppression(torch.from_numpy(raw.copy()), conf_thres=conf, iou_thres=iou,
                                  max_det=max_det)[0]
        theirs = ops.scale_boxes((imgsz, imgsz), det[:, :4].clone(), hw).numpy()
        ours = postprocess(raw, geo, conf_threshold=conf, iou_threshold=iou, max_det=max_det)
        assert len(ours) == len(theirs)
        np.testing.assert_allclose(ours.xyxy_px, theirs, rtol=0, atol=1e-3)


def test_postprocess_empty_gives_empty_detections(recorded):
    geo = letterbox_geometry((720, 1280), 320)
    dets = postprocess(recorded["raw"], geo, conf_threshold=1.0, iou_threshold=0.45, max_det=32)
    assert len(dets) == 0 and dets.xyxy_px.shape == (0, 4)


# --- box voting ----------------------------------------------------------------------------

def test_pairwise_iou_agrees_with_box_iou_row_by_row():
    rng = np.random.default_rng(3)
    a = np.sort(rng.uniform(0, 50, (5, 2, 2)), axis=1).transpose(0, 2, 1).reshape(5, 4)[:, [0, 2, 1, 3]]
    b = np.sort(rng.uniform(0, 50, (7, 2, 2)), axis=1).transpose(0, 2, 1).reshape(7, 4)[:, [0, 2, 1, 3]]
    m = pairwise_iou(a, b)
    assert m.shape == (5, 7)
    for i in range(5):
        np.testing.assert_allclose(m[i], box_iou(a[i], b), rtol=0, atol=1e-12)


def test_merge_moves_each_kept_box_to_the_score_weighted_mean_of_its_voters():
    boxes = np.array([[0, 0, 10, 20], [0, 4, 10, 24], [1, 0, 11, 20],    # one stem, three anchors (IoU 0.67, 0.82)
                      [0, 15, 10, 35],                                   # another stem below (IoU 0.14)
                      [0, 2, 10, 22]], np.float32)                       # another class (IoU 0.82)
    score = np.array([0.9, 0.3, 0.6, 0.8, 0.7], np.float32)
    cls = np.array([0, 0, 0, 0, 1])
    keep = nms(boxes, score, cls, iou_threshold=0.45)
    assert keep.tolist() == [0, 3, 4]
    merged = merge_boxes(boxes, score, cls, keep, iou_threshold=0.6)
    w = np.array([0.9, 0.3, 0.6])
    np.testing.assert_allclose(merged[0], (w[:, None] * boxes[:3]).sum(0) / w.sum(), rtol=0, atol=1e-5)
    # nothing overlaps the stem below, nor the other class's box, by more than 0.6: each keeps its own place
    np.testing.assert_array_equal(merged[1:], boxes[[3, 4]])


def test_merge_with_no_voter_but_itself_leaves_the_boxes_as_nms_kept_them():
    boxes = np.array([[0, 0, 10, 10], [30, 30, 40, 40]], np.float32)
    score = np.array([0.5, 0.9], np.float32)
    keep = nms(boxes, score, None, iou_threshold=0.45)
    np.testing.assert_array_equal(merge_boxes(boxes, score, None, keep, iou_threshold=0.6), boxes[keep])
    assert merge_boxes(boxes, score, None, keep[:0], iou_threshold=0.6).shape == (0, 4)


def test_merge_matches_the_torch_formulation(recorded):
    """Against YOLOv5's merge-NMS written with torchvision's IoU: weights = (iou > t) * score, boxes = w @ b / sum w."""
    torch = pytest.importorskip("torch")
    tv = pytest.importorskip("torchvision")
    xyxy, score, cls = decode_yolov8(recorded["raw"], conf_threshold=0.05)
    keep = nms(xyxy, score, cls, iou_threshold=0.45)
    assert keep.size > 1
    b, s = torch.from_numpy(xyxy).double(), torch.from_numpy(score).double()
    weights = (tv.ops.box_iou(b[torch.from_numpy(keep)], b) > 0.6).double() * s[None]
    theirs = (weights @ b / weights.sum(1, keepdim=True)).numpy()
    np.testing.assert_allclose(merge_boxes(xyxy, score, cls, keep, iou_threshold=0.6), theirs, rtol=0, atol=1e-3)


def test_postprocess_merges_only_when_asked(recorded):
    geo = letterbox_geometry(tuple(recorded["src_hw"]), int(recorded["imgsz"]))
    common = dict(conf_threshold=0.05, iou_threshold=0.45, max_det=32)
    plain = postprocess(recorded["raw"], geo, **common)
    voted = postprocess(recorded["raw"], geo, **common, merge_iou=0.6)
    np.testing.assert_array_equal(plain.score, voted.score)
    assert not np.allclose(plain.xyxy_px, voted.xyxy_px)          # some boxes had voters
    assert np.abs(plain.xyxy_px - voted.xyxy_px).max() < 0.5 * np.median(plain.xyxy_px[:, 2] - plain.xyxy_px[:, 0])

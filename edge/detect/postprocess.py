"""Decode, NMS and rescale of the exported YOLOv8 output, shared by every backend.

The exported ultralytics YOLOv8 head gives one array of shape (1, 4 + nc, anchors):
rows 0..3 are the box centre and size (cx, cy, w, h) in network-input pixels, rows
4.. the class scores after the sigmoid. The steps below follow ultralytics'
``non_max_suppression`` (best class per anchor, ``score > conf``, class-aware NMS
by a per-class coordinate offset, at most ``max_nms`` candidates, ``max_det`` kept)
and ``scale_boxes`` (per-axis gain, padding rounded the same way, clipped to the
image), so the boxes agree with ultralytics' predictions. Pure NumPy.

One step goes beyond ultralytics' default: with ``merge_iou`` set, NMS is followed
by box voting (:func:`merge_boxes`, YOLOv5's "merge-NMS"): each kept box moves to
the score-weighted mean of the candidates that overlap it. The network places a
stem's box a few pixels high or low, differently from anchor to anchor; the picking
point sits on the box's centre row, so the mean of the overlapping candidates puts
it nearer the stem's true middle than the best-scored candidate alone does.
"""

from __future__ import annotations

import logging

import numpy as np

from edge.detect.preprocess import LetterboxGeometry
from edge.types import Detections

logger = logging.getLogger(__name__)

#: Per-class offset of the boxes in class-aware NMS, in pixels (ultralytics' max_wh).
CLASS_OFFSET_PX = 7680.0
#: Candidates kept by score before NMS, as ultralytics' max_nms.
MAX_NMS = 30000


def decode_yolov8(raw: np.ndarray, *, conf_threshold: float, nc: int | None = None,
                  max_candidates: int = MAX_NMS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Turn a raw (1, 4 + nc, anchors) output into candidate boxes.

    Parameters
    ----------
    raw : ndarray, shape (1, 4 + nc, A) or (4 + nc, A), float32
        Exported YOLOv8 output: cx, cy, w, h in input pixels, then class scores.
    conf_threshold : float
        Candidates need a best class score strictly above this.
    nc : int, optional
        Number of classes; default ``raw.shape[-2] - 4``.
    max_candidates : int, optional
        Keep only this many of the best candidates (by score).

    Returns
    -------
    xyxy : ndarray, shape (K, 4), float32
        Boxes [x1, y1, x2, y2] in network-input pixels.
    score : ndarray, shape (K,), float32
        Best class score of each box.
    class_id : ndarray, shape (K,), int64
        Class of the best score.

    Examples
    --------
    >>> raw = np.zeros((1, 5, 3), np.float32)
    >>> raw[0, :, 1] = [50, 40, 20, 10, 0.9]
    >>> xyxy, score, cls = decode_yolov8(raw, conf_threshold=0.25)
    >>> xyxy.tolist(), [round(float(s), 2) for s in score], cls.tolist()
    ([[40.0, 35.0, 60.0, 45.0]], [0.9], [0])
    """
    pred = raw[0] if raw.ndim == 3 else raw
    if pred.ndim != 2 or raw.ndim not in (2, 3) or (raw.ndim == 3 and raw.shape[0] != 1):
        raise ValueError(f"raw must be (1, 4+nc, anchors), got {raw.shape}")
    nc = pred.shape[0] - 4 if nc is None else nc
    if nc < 1 or pred.shape[0] < 4 + nc:
        raise ValueError(f"raw has {pred.shape[0]} rows, need 4 + nc with nc >= 1 (nc={nc})")
    cls_scores = pred[4:4 + nc]
    if nc == 1:
        best = cls_scores[0]
        keep = np.flatnonzero(best > conf_threshold)
        class_id = np.zeros(keep.size, np.int64)
    else:
        best = cls_scores.max(axis=0)
        keep = np.flatnonzero(best > conf_threshold)
        class_id = cls_scores[:, keep].argmax(axis=0).astype(np.int64)
    score = best[keep].astype(np.float32, copy=False)
    if keep.size > max_candidates:
        top = np.argsort(-score, kind="stable")[:max_candidates]
        keep, score, class_id = keep[top], score[top], class_id[top]
    cxcywh = pred[:4, keep].astype(np.float32, copy=False)
    xyxy = np.empty((keep.size, 4), np.float32)
    half_w, half_h = cxcywh[2] / 2, cxcywh[3] / 2
    xyxy[:, 0] = cxcywh[0] - half_w
    xyxy[:, 1] = cxcywh[1] - half_h
    xyxy[:, 2] = cxcywh[0] + half_w
    xyxy[:, 3] = cxcywh[1] + half_h
    return xyxy, score, class_id


def box_iou(box: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """IoU of one box (4,) against many (N, 4), all [x1, y1, x2, y2].

    Examples
    --------
    >>> box_iou(np.array([0, 0, 2, 2.]), np.array([[1, 0, 3, 2.], [5, 5, 6, 6]])).round(3).tolist()
    [0.333, 0.0]
    """
    return pairwise_iou(np.asarray(box)[None], boxes)[0]


def nms(xyxy: np.ndarray, score: np.ndarray, class_id: np.ndarray | None = None, *,
        iou_threshold: float, max_det: int = 300) -> np.ndarray:
    """Greedy class-aware non-maximum suppression.

    Parameters
    ----------
    xyxy : ndarray, shape (K, 4), float
        Boxes [x1, y1, x2, y2].
    score : ndarray, shape (K,)
        Their scores.
    class_id : ndarray, shape (K,), optional
        Their classes; boxes of different classes never suppress each other.
        None: one class (class-agnostic).
    iou_threshold : float
        A box whose IoU with a kept, better box is above this is dropped.
    max_det : int, optional
        Stop after keeping this many.

    Returns
    -------
    keep : ndarray, shape (M,), int64
        Indices into the inputs, best score first.

    Notes
    -----
    Classes are separated as ultralytics does, by shifting each box by
    ``class_id * 7680`` px, so one pass over all boxes is class-aware. The loop runs
    once per kept box, at most ``max_det`` times, each pass vectorised. Equal
    scores keep their input order (stable sort).

    Examples
    --------
    >>> b = np.array([[0, 0, 10, 10], [1, 1, 10, 10], [20, 20, 30, 30]], np.float32)
    >>> nms(b, np.array([0.9, 0.8, 0.7]), iou_threshold=0.5).tolist()
    [0, 2]
    >>> nms(b, np.array([0.9, 0.8, 0.7]), np.array([0, 1, 0]), iou_threshold=0.5).tolist()
    [0, 1, 2]
    """
    n = xyxy.shape[0]
    if xyxy.ndim != 2 or xyxy.shape[1] != 4:
        raise ValueError(f"xyxy must be (K, 4), got {xyxy.shape}")
    if score.shape != (n,) or (class_id is not None and class_id.shape != (n,)):
        raise ValueError(f"score and class_id must be ({n},), got {score.shape} and "
                         f"{None if class_id is None else class_id.shape}")
    if n == 0 or max_det < 1:
        return np.zeros(0, np.int64)
    boxes = xyxy
    if class_id is not None and class_id.max() > 0:
        boxes = xyxy + (class_id.astype(xyxy.dtype) * CLASS_OFFSET_PX)[:, None]
    order = np.argsort(-score, kind="stable")
    boxes = boxes[order]
    area = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    # Positions in the sorted arrays still in play; each pass keeps the best of them
    # and drops those it overlaps. Few NumPy calls per pass: their overhead, not the
    # arithmetic, is the cost at tens to hundreds of candidates.
    alive = np.arange(n)
    keep = []
    while alive.size and len(keep) < max_det:
        i = alive[0]
        keep.append(i)
        rest = alive[1:]
        if not rest.size:
            break
        others = boxes[rest]
        wh = np.minimum(others[:, 2:], boxes[i, 2:]) - np.maximum(others[:, :2], boxes[i, :2])
        np.maximum(wh, 0, out=wh)
        inter = wh[:, 0] * wh[:, 1]
        # iou <= t  <=>  inter <= t * union, without dividing (and no 0/0 for empty boxes).
        alive = rest[inter <= iou_threshold * (area[i] + area[rest] - inter)]
    return order[np.asarray(keep, np.int64)]


def pairwise_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of every box of ``a`` (M, 4) with every box of ``b`` (K, 4); (M, K), 0 where a union is empty.

    Examples
    --------
    >>> pairwise_iou(np.array([[0, 0, 2, 2.]]), np.array([[1, 0, 3, 2.], [0, 0, 2, 2]])).round(3).tolist()
    [[0.333, 1.0]]
    """
    wh = np.minimum(a[:, None, 2:], b[None, :, 2:]) - np.maximum(a[:, None, :2], b[None, :, :2])
    inter = np.clip(wh, 0, None).prod(axis=2)
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    union = area_a[:, None] + area_b[None, :] - inter
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(union > 0, inter / union, 0.0)


def merge_boxes(xyxy: np.ndarray, score: np.ndarray, class_id: np.ndarray | None, keep: np.ndarray, *,
                iou_threshold: float) -> np.ndarray:
    """Box voting: each kept box as the score-weighted mean of the candidates that overlap it.

    Parameters
    ----------
    xyxy, score, class_id : ndarray, shapes (K, 4), (K,), (K,) or None
        All candidates, as :func:`nms` took them.
    keep : ndarray, shape (M,), int
        The indices :func:`nms` kept.
    iou_threshold : float
        A candidate of the kept box's class votes where its IoU with the kept box is
        above this; the kept box always votes for itself.

    Returns
    -------
    ndarray, shape (M, 4), float32
        The merged boxes, in ``keep``'s order. Scores are left as they were: voting
        moves a box, it does not make it surer.

    Examples
    --------
    >>> b = np.array([[0, 0, 10, 10], [0, 2, 10, 12], [50, 50, 60, 60]], np.float32)
    >>> merge_boxes(b, np.array([0.6, 0.2, 0.9]), None, np.array([2, 0]), iou_threshold=0.5).tolist()
    [[50.0, 50.0, 60.0, 60.0], [0.0, 0.5, 10.0, 10.5]]
    """
    if not keep.size:
        return np.zeros((0, 4), np.float32)
    vote = pairwise_iou(xyxy[keep], xyxy) > iou_threshold
    if class_id is not None:
        vote &= class_id[keep][:, None] == class_id[None, :]
    vote[np.arange(keep.size), keep] = True
    weight = vote * score.astype(np.float64)[None, :]
    return ((weight @ xyxy.astype(np.float64)) / weight.sum(axis=1, keepdims=True)).astype(np.float32)


def suppress(xyxy: np.ndarray, score: np.ndarray, class_id: np.ndarray | None, *, iou_threshold: float,
             max_det: int, merge_iou: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """NMS, then box voting where ``merge_iou`` is set: ``(boxes, keep)``, the kept boxes (moved by the
    vote) and their indices into the candidates, best score first. The one place the runtime, ``model
    eval`` and the report turn candidates into detections."""
    keep = nms(xyxy, score, class_id, iou_threshold=iou_threshold, max_det=max_det)
    if merge_iou is None:
        return xyxy[keep], keep
    return merge_boxes(xyxy, score, class_id, keep, iou_threshold=merge_iou), keep


def scale_boxes(xyxy: np.ndarray, geometry: LetterboxGeometry) -> np.ndarray:
    """Map boxes from the letterboxed input back to the source image, in place.

    Parameters
    ----------
    xyxy : ndarray, shape (N, 4), float32
        Boxes in network-input pixels; overwritten.
    geometry : LetterboxGeometry
        The letterbox the input was made with.

    Returns
    -------
    ndarray, shape (N, 4)
        The same array, in source pixels, clipped to [0, W] x [0, H].

    Examples
    --------
    >>> from edge.detect.preprocess import letterbox_geometry
    >>> g = letterbox_geometry((720, 1280), 640)
    >>> scale_boxes(np.array([[0, 140, 320, 500]], np.float32), g).tolist()
    [[0.0, 0.0, 640.0, 720.0]]
    """
    h, w = geometry.src_hw
    xs, ys = xyxy[:, 0::2], xyxy[:, 1::2]  # views of (x1, x2) and (y1, y2)
    xs -= geometry.left
    ys -= geometry.top
    xs /= geometry.gain_x
    ys /= geometry.gain_y
    np.clip(xs, 0, w, out=xs)
    np.clip(ys, 0, h, out=ys)
    return xyxy


def postprocess(raw: np.ndarray, geometry: LetterboxGeometry, *, conf_threshold: float,
                iou_threshold: float, max_det: int, nc: int | None = None,
                merge_iou: float | None = None) -> Detections:
    """Decode, suppress and rescale one raw output into :class:`Detections`.

    Parameters
    ----------
    raw : ndarray, shape (1, 4 + nc, A), float32
        Exported YOLOv8 output.
    geometry : LetterboxGeometry
        Letterbox of the frame the output belongs to.
    conf_threshold, iou_threshold : float
        Score threshold and NMS IoU threshold.
    max_det : int
        Boxes kept at most, best first.
    nc : int, optional
        Number of classes; default from the shape of ``raw``.
    merge_iou : float, optional
        Box voting after NMS (:func:`merge_boxes`) at this IoU; None: plain NMS.

    Returns
    -------
    Detections
        Boxes in source-image pixels, best score first.
    """
    xyxy, score, class_id = decode_yolov8(raw, conf_threshold=conf_threshold, nc=nc)
    if not score.size:
        return Detections.empty()
    kept, keep = suppress(xyxy, score, class_id, iou_threshold=iou_threshold, max_det=max_det,
                          merge_iou=merge_iou)
    boxes = scale_boxes(kept, geometry)
    return Detections(boxes, score[keep], class_id[keep])

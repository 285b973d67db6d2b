"""Detection metrics computed the way ultralytics 8.4 computes them, in NumPy.

``tomato-edge model eval`` must report numbers that a YOLOv8 user can put beside
``yolo val``: the same matching of predictions to labels and the same P, R, mAP50
and mAP50-95. This module is a transcription of ``ultralytics.utils.metrics``
(``box_iou``, ``compute_ap``, ``ap_per_class``, ``smooth``, ``Metric``) and of
``BaseValidator.match_predictions`` (greedy, non-Hungarian), without torch, so
the evaluator runs on a machine with only the runtime installed.

What follows ultralytics, on purpose:

- IoU thresholds 0.50:0.95 in steps of 0.05; a prediction is a true positive at a
  threshold when it claims, in descending-confidence order, the best still
  unclaimed label of its class with IoU at least that threshold.
- AP is the area under the precision envelope sampled at 101 recall points
  (COCO's interpolation), integrated with the trapezoid rule.
- P and R are those of each class at the one confidence where the class-mean F1,
  smoothed with a box filter of 10 % of the 1000-point curve, is highest.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

logger = logging.getLogger(__name__)

#: IoU thresholds of mAP50-95 (ultralytics ``torch.linspace(0.5, 0.95, 10)``).
IOU_THRESHOLDS = np.linspace(0.5, 0.95, 10)
#: Recall points of the 101-point interpolated AP.
_AP_X = np.linspace(0.0, 1.0, 101)
#: Confidence axis of the P, R and F1 curves.
_CURVE_X = np.linspace(0.0, 1.0, 1000)
_EPS = 1e-16
_trapezoid = getattr(np, "trapezoid", None) or np.trapz  # np.trapz is gone from NumPy 2.x


def box_iou(boxes1: np.ndarray, boxes2: np.ndarray, eps: float = 1e-7) -> np.ndarray:
    """Pairwise IoU of two sets of [x1, y1, x2, y2] boxes.

    Parameters
    ----------
    boxes1 : ndarray, shape (M, 4)
    boxes2 : ndarray, shape (N, 4)
    eps : float
        Added to the union, as ultralytics does.

    Returns
    -------
    ndarray, shape (M, N), float64

    Examples
    --------
    >>> box_iou(np.array([[0, 0, 2, 2.]]), np.array([[1, 0, 3, 2.], [0, 0, 2, 2.]])).round(3).tolist()
    [[0.333, 1.0]]
    """
    a = np.asarray(boxes1, np.float64).reshape(-1, 4)
    b = np.asarray(boxes2, np.float64).reshape(-1, 4)
    lt = np.maximum(a[:, None, :2], b[None, :, :2])
    rb = np.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = np.clip(rb - lt, 0, None).prod(axis=2)
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return inter / (area_a[:, None] + area_b[None, :] - inter + eps)


def match_predictions(pred_cls: np.ndarray, true_cls: np.ndarray, iou: np.ndarray,
                      thresholds: np.ndarray = IOU_THRESHOLDS) -> np.ndarray:
    """Which predictions are true positives at each IoU threshold.

    Parameters
    ----------
    pred_cls : ndarray, shape (N,)
        Classes of the predictions, in descending confidence order.
    true_cls : ndarray, shape (M,)
        Classes of the labels.
    iou : ndarray, shape (M, N)
        IoU of every label (row) with every prediction (column).
    thresholds : ndarray, shape (T,)

    Returns
    -------
    ndarray, shape (N, T), bool

    Notes
    -----
    ``BaseValidator.match_predictions`` with ``use_scipy=False``: each
    prediction, best first, takes the unclaimed label of its class it overlaps
    most; a label is claimed at each threshold separately.

    Examples
    --------
    >>> iou = np.array([[0.9, 0.6]])  # one label, two predictions
    >>> match_predictions(np.array([0, 0]), np.array([0]), iou, np.array([0.5])).tolist()
    [[True], [False]]
    """
    n, t = len(pred_cls), len(thresholds)
    correct = np.zeros((n, t), bool)
    if n == 0 or len(true_cls) == 0:
        return correct
    iou = np.where(np.asarray(true_cls)[:, None] == np.asarray(pred_cls)[None, :], iou, 0.0)
    matched = np.zeros((iou.shape[0], t), bool)
    cols = np.arange(t)
    for j in np.flatnonzero((iou >= thresholds.min()).any(0)):
        available = np.where(matched, 0.0, iou[:, j, None])
        k = available.argmax(0)
        correct[j] = available[k, cols] >= thresholds
        matched[k, cols] |= correct[j]
    return correct


def compute_ap(recall: np.ndarray, precision: np.ndarray) -> float:
    """101-point interpolated average precision of one precision-recall curve.

    Examples
    --------
    >>> round(compute_ap(np.array([0.5, 1.0]), np.array([1.0, 1.0])), 3)
    1.0
    """
    last = recall[-1] if len(recall) else 1.0
    mrec = np.concatenate(([0.0], recall, [last], [1.0]))
    mpre = np.concatenate(([1.0], precision, [0.0], [0.0]))
    mpre = np.flip(np.maximum.accumulate(np.flip(mpre)))
    return float(_trapezoid(np.interp(_AP_X, mrec, mpre), _AP_X))


def smooth(y: np.ndarray, f: float = 0.05) -> np.ndarray:
    """Box-filter ``y`` with an odd width of about ``2 f len(y)`` samples, edges held."""
    nf = round(len(y) * f * 2) // 2 + 1
    p = np.ones(nf // 2)
    yp = np.concatenate((p * y[0], y, p * y[-1]), 0)
    return np.convolve(yp, np.ones(nf) / nf, mode="valid")


@dataclass(frozen=True)
class ClassMetrics:
    """Per-class results of :func:`ap_per_class`.

    Attributes
    ----------
    classes : ndarray, shape (C,), int
        Classes that have at least one label.
    precision, recall : ndarray, shape (C,)
        At the confidence of the best mean F1.
    ap : ndarray, shape (C, T)
        AP per class and IoU threshold.
    """

    classes: np.ndarray
    precision: np.ndarray
    recall: np.ndarray
    ap: np.ndarray


def ap_per_class(tp: np.ndarray, conf: np.ndarray, pred_cls: np.ndarray,
                 target_cls: np.ndarray) -> ClassMetrics:
    """Average precision per class, and P and R at the best mean-F1 confidence.

    Parameters
    ----------
    tp : ndarray, shape (N, T), bool
        True-positive flags of every prediction at each IoU threshold.
    conf : ndarray, shape (N,)
        Prediction confidences.
    pred_cls : ndarray, shape (N,)
        Prediction classes.
    target_cls : ndarray, shape (M,)
        Classes of all labels.

    Returns
    -------
    ClassMetrics
    """
    order = np.argsort(-conf, kind="stable")
    tp, conf, pred_cls = tp[order], conf[order], pred_cls[order]
    classes, nt = np.unique(target_cls, return_counts=True)
    nc = classes.shape[0]
    ap = np.zeros((nc, tp.shape[1]))
    p_curve, r_curve = np.zeros((nc, _CURVE_X.size)), np.zeros((nc, _CURVE_X.size))
    for ci, c in enumerate(classes):
        i = pred_cls == c
        n_l, n_p = nt[ci], int(i.sum())
        if n_p == 0 or n_l == 0:
            continue
        fpc = (1 - tp[i]).cumsum(0)
        tpc = tp[i].cumsum(0)
        recall = tpc / (n_l + _EPS)
        # Confidences fall along the curve, so interpolate on their negatives.
        r_curve[ci] = np.interp(-_CURVE_X, -conf[i], recall[:, 0], left=0)
        precision = tpc / (tpc + fpc)
        p_curve[ci] = np.interp(-_CURVE_X, -conf[i], precision[:, 0], left=1)
        for j in range(tp.shape[1]):
            ap[ci, j] = compute_ap(recall[:, j], precision[:, j])
    f1_curve = 2 * p_curve * r_curve / (p_curve + r_curve + _EPS)
    best = int(smooth(f1_curve.mean(0), 0.1).argmax()) if nc else 0
    return ClassMetrics(classes=classes.astype(int), precision=p_curve[:, best],
                        recall=r_curve[:, best], ap=ap)


@dataclass
class DetectionStats:
    """Accumulates per-image matches and gives the data-set metrics.

    Feed :meth:`add` one image at a time (predictions best first, any order is
    re-sorted by confidence later), then read :meth:`summary`.
    """

    thresholds: np.ndarray = field(default_factory=lambda: IOU_THRESHOLDS.copy())
    _tp: list = field(default_factory=list)
    _conf: list = field(default_factory=list)
    _pred_cls: list = field(default_factory=list)
    _target_cls: list = field(default_factory=list)
    images: int = 0

    def add(self, pred_xyxy: np.ndarray, pred_conf: np.ndarray, pred_cls: np.ndarray,
            true_xyxy: np.ndarray, true_cls: np.ndarray) -> None:
        """Match one image's predictions to its labels and keep the result.

        Parameters
        ----------
        pred_xyxy : ndarray, shape (N, 4)
            Predicted boxes, in the same pixels as ``true_xyxy``.
        pred_conf, pred_cls : ndarray, shape (N,)
        true_xyxy : ndarray, shape (M, 4)
        true_cls : ndarray, shape (M,)
        """
        pred_conf = np.asarray(pred_conf, np.float64).reshape(-1)
        pred_cls = np.asarray(pred_cls, np.int64).reshape(-1)
        true_cls = np.asarray(true_cls, np.int64).reshape(-1)
        order = np.argsort(-pred_conf, kind="stable")  # matching is greedy, best first
        pred_xyxy = np.asarray(pred_xyxy, np.float64).reshape(-1, 4)[order]
        pred_conf, pred_cls = pred_conf[order], pred_cls[order]
        if len(pred_cls) and len(true_cls):
            tp = match_predictions(pred_cls, true_cls, box_iou(true_xyxy, pred_xyxy), self.thresholds)
        else:
            tp = np.zeros((len(pred_cls), len(self.thresholds)), bool)
        self._tp.append(tp)
        self._conf.append(pred_conf)
        self._pred_cls.append(pred_cls)
        self._target_cls.append(true_cls)
        self.images += 1

    def summary(self) -> dict[str, float]:
        """Mean precision, recall, mAP50 and mAP50-95 over the classes that have labels.

        Returns
        -------
        dict
            ``precision``, ``recall``, ``mAP50``, ``mAP50_95`` (0 when there are no
            labels), ``images``, ``labels`` and ``predictions``.
        """
        t = len(self.thresholds)
        tp = np.concatenate(self._tp, 0) if self._tp else np.zeros((0, t), bool)
        conf = np.concatenate(self._conf) if self._conf else np.zeros(0)
        pred_cls = np.concatenate(self._pred_cls) if self._pred_cls else np.zeros(0, np.int64)
        target_cls = np.concatenate(self._target_cls) if self._target_cls else np.zeros(0, np.int64)
        m = ap_per_class(tp, conf, pred_cls, target_cls)
        have = len(m.classes) > 0
        return {
            "precision": float(m.precision.mean()) if have else 0.0,
            "recall": float(m.recall.mean()) if have else 0.0,
            "mAP50": float(m.ap[:, 0].mean()) if have else 0.0,
            "mAP50_95": float(m.ap.mean()) if have else 0.0,
            "images": self.images,
            "labels": int(target_cls.size),
            "predictions": int(conf.size),
        }

"""Step 2 of the picking path: cluster the ROI's pixels by colour (paper section 2.3.5).

The ROI is converted to the configured feature space, a jittered stratified sample
of its pixels is clustered by :func:`edge.picking.kmeans.cluster` (K-means++,
``n_init`` restarts, k by the largest mean silhouette), and every pixel is labelled
by its nearest centre.

The feature spaces:

* ``bgr``: the raw pixel values, as the paper clusters them.
* ``lab``: CIE L*a*b* as OpenCV stores it in 8 bits; distances follow perceived
  colour differences more closely than in BGR. The default.
* ``hsv``: the HSV cone ``(S cos H, S sin H, V)``. Hue is an angle, and the red of
  ripe tomatoes sits where OpenCV's 0..179 hue wraps round, so plain (H, S, V) would
  put two reds at opposite ends of the axis.

The three do about equally well (``tomato-edge eval picking --feature-space``): the
stem has the colour of what surrounds it, so no colour space separates it much
better, and its shape does the rest (:mod:`edge.picking.stem`). Depth is not a
feature: a thin stem's depth is largely holes and the background seen through it,
so depth would split the stem from itself.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass

import cv2
import numpy as np

from edge.picking import kmeans

logger = logging.getLogger(__name__)

FEATURE_SPACES = frozenset({"bgr", "lab", "hsv"})
_HUE_TO_RAD = np.float32(np.pi / 90.0)   # OpenCV's 8-bit hue is 0..179 for 0..358 degrees


@dataclass(frozen=True)
class Segmentation:
    """K-means result for one ROI.

    ``features`` is (H*W, 3) float32 (kept to label other k without recomputing);
    ``labels`` is (H, W) int32 for the chosen k; ``labels_by_k``, when given, is
    (m, H, W) int32 with the labels of every k tried, from ``k_min`` (else they are
    computed on the first :meth:`labels_for` of another k).
    """

    shape: tuple[int, int]
    features: np.ndarray
    clustering: kmeans.Clustering
    labels: np.ndarray
    labels_by_k: np.ndarray | None = None

    @functools.cached_property
    def features_aug(self) -> np.ndarray:
        """The features as columns with a row of ones, made once for every k labelled."""
        return kmeans.augment(self.features)

    def labels_for(self, k: int) -> np.ndarray:
        """Labels of every pixel by the best centres found for ``k`` clusters."""
        i = k - self.clustering.k_min
        if k == self.clustering.k:
            return self.labels
        if not 0 <= i < len(self.clustering.centres_by_k):
            raise ValueError(f"k={k} was not tried (tried {self.clustering.k_min}.."
                             f"{self.clustering.k_min + len(self.clustering.centres_by_k) - 1})")
        if self.labels_by_k is not None:
            return self.labels_by_k[i]
        return kmeans.predict(self.features, self.clustering.centres_by_k[i],
                              x_aug=self.features_aug).reshape(self.shape)

    def all_labels(self) -> np.ndarray:
        """(m, H, W) int32: the labels of every k tried, from ``k_min`` (the chosen k's included)."""
        if self.labels_by_k is not None:
            return self.labels_by_k
        m = len(self.clustering.centres_by_k)
        if m == 0:
            return self.labels[None]
        return np.stack([self.labels_for(self.clustering.k_min + i) for i in range(m)])


def roi_features(roi_bgr: np.ndarray, *, space: str = "lab") -> np.ndarray:
    """Pixel features of a BGR ROI, (H*W, 3) float32.

    Parameters
    ----------
    roi_bgr : (H, W, 3) uint8
    space : {"bgr", "lab", "hsv"}

    Examples
    --------
    >>> px = np.array([[[0, 0, 255]]], np.uint8)       # pure red
    >>> roi_features(px, space="hsv").round(1).tolist()
    [[255.0, 0.0, 255.0]]
    """
    if space not in FEATURE_SPACES:
        raise ValueError(f"space must be one of {sorted(FEATURE_SPACES)}, got {space!r}")
    if roi_bgr.ndim != 3 or roi_bgr.shape[2] != 3 or roi_bgr.dtype != np.uint8:
        raise ValueError(f"roi_bgr must be (H, W, 3) uint8, got {roi_bgr.shape} {roi_bgr.dtype}")
    h, w = roi_bgr.shape[:2]
    if space == "bgr":
        return roi_bgr.reshape(h * w, 3).astype(np.float32)
    if space == "lab":
        return cv2.cvtColor(roi_bgr, cv2.COLOR_BGR2Lab).reshape(h * w, 3).astype(np.float32)
    hsv = cv2.cvtColor(roi_bgr, cv2.COLOR_BGR2HSV).reshape(h * w, 3).astype(np.float32)
    out = np.empty_like(hsv)
    angle = hsv[:, 0] * _HUE_TO_RAD
    np.multiply(hsv[:, 1], np.cos(angle), out=out[:, 0])
    np.multiply(hsv[:, 1], np.sin(angle), out=out[:, 1])
    out[:, 2] = hsv[:, 2]
    return out


def warm_up(space: str = "lab") -> None:
    """Do the one-off work of the first ROI before the first frame.

    OpenCV builds its 8-bit colour-conversion tables on the first BGR to Lab (or
    HSV) call, which costs many times any later call. The service calls this at
    start-up so that the first stem does not pay it inside the loop.
    """
    roi_features(np.zeros((2, 2, 3), np.uint8), space=space)


def segment(roi_bgr: np.ndarray, *, space: str = "lab", k_min: int = 2, k_max: int = 6,
            n_init: int = 10, sample_px: int = 96, max_iter: int = 6, seed: int = 0) -> Segmentation:
    """Cluster a ROI's pixels and label every pixel (paper section 2.3.5).

    Parameters
    ----------
    roi_bgr : (H, W, 3) uint8
    space : {"bgr", "lab", "hsv"}
        Feature space, see the module notes.
    k_min, k_max, n_init, max_iter : int
        As :func:`edge.picking.kmeans.cluster`.
    sample_px : int
        Pixels sampled for the fit and the silhouettes.
    seed : int
        Seed of the sample offsets and the K-means++ draws.

    Returns
    -------
    Segmentation

    Examples
    --------
    >>> roi = np.zeros((8, 8, 3), np.uint8); roi[:, 3:5] = (40, 160, 60)
    >>> s = segment(roi, k_max=3)
    >>> s.clustering.k, int((s.labels == s.labels[0, 4]).sum())
    (2, 16)
    """
    h, w = roi_bgr.shape[:2]
    feats = roi_features(roi_bgr, space=space)
    u_sample, u_init = kmeans.random_table(seed, sample_px, n_init, k_max)
    x = feats[kmeans.sample_indices(h * w, sample_px, u_sample)]
    cl = kmeans.cluster(x, k_min=k_min, k_max=k_max, n_init=n_init, max_iter=max_iter, u_init=u_init)
    if cl.k < 2:
        return Segmentation((h, w), feats, cl, kmeans.predict(feats, cl.centres).reshape(h, w))
    # The stem's piece is searched for in the other k's clusterings too (most ROIs look
    # at several), so every k is labelled at once: one matrix product, not one per k.
    by_k = kmeans.predict_by_k(feats, cl.centres_by_k).reshape(-1, h, w)
    return Segmentation((h, w), feats, cl, by_k[cl.k - cl.k_min], by_k)

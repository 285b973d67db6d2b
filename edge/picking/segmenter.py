"""Step 2 of the picking path, the stem's mask, behind one small protocol.

The paper segments the ROI by K-means on colour and keeps "the stem cluster"
(section 2.3.5). This package has three ways of making that mask, and each is one
class that takes a :class:`~edge.picking.roi.Roi` and returns the same
:class:`Segmented` (a :class:`~edge.picking.stem.StemChoice`, or why there is none):

* :class:`StemMapSegmenter` (the default, beyond the paper): a small learned map of
  the box's colour and depth gives the mask (:mod:`edge.picking.stem_map`);
* :class:`RankedPieces`: the paper's K-means, then a small learned ranker chooses
  the stem among the best pieces by shape (:mod:`edge.picking.ranker`);
* :class:`ShapeScoredPieces`: the paper's K-means, then the best shape score wins
  (:mod:`edge.picking.stem`).

:func:`segmenter_for` chooses one from the ``picking`` settings, once, so the path
itself never asks which it runs; :data:`SEGMENTERS` is the registry. A segmenter
also names the thinning its mask is read with (``thin_fn``, None for the path's own
Zhang-Suen tables), so the benchmark's reference path (scikit-learn K-means,
skimage thinning) and the ranker's training, which runs every candidate piece
through the rest of the path, plug in as segmenters too.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from edge.picking.ranker import choose_stem, load_ranker
from edge.picking.roi import Roi
from edge.picking.segment import Segmentation, segment
from edge.picking.stem import StemChoice, select_stem
from edge.picking.stem_map import choose_stem_by_map, load_stem_map

if TYPE_CHECKING:
    from edge.picking.settings import PickingConfig

logger = logging.getLogger(__name__)

SINGLE_COLOUR = "the ROI has a single colour"


@dataclass(frozen=True)
class Segmented:
    """What a segmenter made of one ROI.

    Attributes
    ----------
    choice : StemChoice or None
        The stem's piece (an ROI-sized mask); None when there is none.
    reason : str
        Why there is no choice; empty when there is one.
    trace : dict
        What the result's debug record keeps of this step (``segmenter``, ``k``, ...).
    labels : (H, W) int32 or None
        The ROI's labelling for the debug figures (Fig. 8 A); only when asked for.
    """

    choice: StemChoice | None
    reason: str = ""
    trace: dict = field(default_factory=dict)
    labels: np.ndarray | None = None


class Segmenter(Protocol):
    """Makes the stem's mask for one ROI.

    Attributes
    ----------
    thin_fn : callable or None
        ``thin_fn(mask) -> skeleton`` replaces the path's Zhang-Suen thinning
        (:func:`edge.picking.morphology.skeletonize`); None keeps it.
    """

    thin_fn: Callable[[np.ndarray], np.ndarray] | None

    def choose(self, roi: Roi, *, keep_images: bool = False) -> Segmented:
        """The stem's piece in ``roi``; ``keep_images`` asks for :attr:`Segmented.labels`."""
        ...


def _single_colour(roi: Roi) -> bool:
    c0, r0, c1, r1 = roi.box
    in_box = roi.bgr[r0:r1, c0:c1]
    return bool(np.all(in_box == in_box[:1, :1]))


class StemMapSegmenter:
    """The mask from the learned stem map named by ``picking.stem_map``.

    Raises
    ------
    ModelError
        The model or its card is missing, corrupt or not this code's.
    """

    thin_fn = None

    def __init__(self, picking: PickingConfig) -> None:
        self.model = load_stem_map(picking.stem_map)
        self.threshold = picking.stem_map_threshold
        self.low_threshold = picking.stem_map_low_threshold
        self.window_mm = picking.depth_window_mm

    def choose(self, roi: Roi, *, keep_images: bool = False) -> Segmented:
        if _single_colour(roi):
            # Nothing in the box to see a stem by; the map would give its prior alone.
            return Segmented(None, SINGLE_COLOUR)
        choice, prob_box = choose_stem_by_map(roi.bgr, roi.depth_mm, roi.box, roi.centre_row, self.model,
                                              window_mm=self.window_mm, threshold=self.threshold,
                                              low_threshold=self.low_threshold)
        labels = None
        if keep_images:
            c0, r0, c1, r1 = roi.box
            labels = np.zeros(roi.bgr.shape[:2], np.int32)
            labels[r0:r1, c0:c1] = map_levels(prob_box, self.threshold, self.low_threshold)
        reason = "" if choice is not None else \
            f"no pixel of the stem map reaches stem_map_threshold={self.threshold}"
        return Segmented(choice, reason, {"k": None, "segmenter": "stem_map"}, labels)


def map_levels(prob_box: np.ndarray, threshold: float, low_threshold: float | None) -> np.ndarray:
    """The stem map's levels in the box, for the debug figures: 1 below every threshold, 2 at or above
    ``low_threshold`` (where the hysteresis may take the stem), 3 at or above ``threshold``.

    Without a low threshold there is no level 2.

    Examples
    --------
    >>> map_levels(np.array([[0.1, 0.35, 0.7]]), 0.5, 0.3).tolist()
    [[1, 2, 3]]
    >>> map_levels(np.array([[0.1, 0.35, 0.7]]), 0.5, None).tolist()
    [[1, 1, 3]]
    """
    levels = np.where(prob_box >= threshold, 3, 1).astype(np.int32)
    if low_threshold is not None:
        levels[(prob_box >= low_threshold) & (prob_box < threshold)] = 2
    return levels


class KMeansSegmenter:
    """The paper's K-means segmentation of the ROI (section 2.3.5), then :meth:`pick_piece`.

    Parameters
    ----------
    picking : PickingConfig
        ``feature_space``, ``k_min`` .. ``seed`` set the clustering; a subclass
        reads what its choice of piece needs.
    segment_fn : callable
        Called as :func:`edge.picking.segment.segment`; the benchmark's reference
        (scikit-learn on every pixel) goes in here.
    thin_fn : callable, optional
        See :class:`Segmenter`.
    """

    def __init__(self, picking: PickingConfig, *, segment_fn: Callable[..., Segmentation] = segment,
                 thin_fn: Callable[[np.ndarray], np.ndarray] | None = None) -> None:
        self.picking = picking
        self.segment_fn = segment_fn
        self.thin_fn = thin_fn

    def pick_piece(self, seg: Segmentation, roi: Roi) -> StemChoice | None:
        """The stem's piece among the clusters' pieces; None when no piece lies in the box."""
        raise NotImplementedError

    def choose(self, roi: Roi, *, keep_images: bool = False) -> Segmented:
        p = self.picking
        seg = self.segment_fn(roi.bgr, space=p.feature_space, k_min=p.k_min, k_max=p.k_max, n_init=p.n_init,
                              sample_px=p.sample_px, max_iter=p.max_iter, seed=p.seed)
        trace = {"k": seg.clustering.k, "silhouettes": seg.clustering.silhouettes.tolist(), "segmenter": "kmeans"}
        choice = self.pick_piece(seg, roi)
        reason = ""
        if choice is None:
            reason = SINGLE_COLOUR if seg.clustering.k < 2 else "no cluster has a piece inside the box"
        return Segmented(choice, reason, trace, seg.labels if keep_images else None)


class ShapeScoredPieces(KMeansSegmenter):
    """K-means, then the piece with the best shape score S (:func:`edge.picking.stem.select_stem`).

    With ``picking.stem_search_k`` the clusterings of the other k are searched when
    the silhouette's k has no piece scoring ``stem_min_score``; without it the
    paper's single clustering is kept.
    """

    def pick_piece(self, seg: Segmentation, roi: Roi) -> StemChoice | None:
        p = self.picking
        return select_stem(seg, roi.box, roi.centre_row, roi.centre_col,
                           min_score=p.stem_min_score if p.stem_search_k else -np.inf)


class RankedPieces(KMeansSegmenter):
    """K-means, then the learned ranker's choice among the best pieces of every k.

    Raises
    ------
    ModelError
        The ranker named by ``picking.stem_ranker`` is missing, corrupt or not this code's.
    """

    def __init__(self, picking: PickingConfig, **kwargs) -> None:
        super().__init__(picking, **kwargs)
        self.ranker = load_ranker(picking.stem_ranker)

    def pick_piece(self, seg: Segmentation, roi: Roi) -> StemChoice | None:
        return choose_stem(seg, roi.bgr, roi.depth_mm, roi.box, roi.centre_row, roi.centre_col, self.ranker,
                           window_mm=self.picking.depth_window_mm)


#: The segmenters by name; :func:`segmenter_name` says which the settings ask for.
SEGMENTERS: dict[str, type] = {
    "stem_map": StemMapSegmenter,
    "kmeans_ranker": RankedPieces,
    "kmeans_shape": ShapeScoredPieces,
}


def segmenter_name(picking: PickingConfig, *, kmeans: bool = False) -> str:
    """Which :data:`SEGMENTERS` entry the settings ask for; ``kmeans`` leaves the stem map out.

    ``stem_map`` set: the stem map; else ``stem_ranker`` set: K-means and the
    ranker; else K-means and the shape score.
    """
    if picking.stem_map is not None and not kmeans:
        return "stem_map"
    return "kmeans_ranker" if picking.stem_ranker is not None else "kmeans_shape"


def segmenter_for(picking: PickingConfig) -> Segmenter:
    """The segmenter the ``picking`` settings ask for, its model loaded.

    Raises
    ------
    ModelError
        The stem map or ranker it needs is missing, corrupt or not this code's.
    """
    return SEGMENTERS[segmenter_name(picking)](picking)


def kmeans_segmenter_for(picking: PickingConfig, *, segment_fn: Callable[..., Segmentation] = segment,
                         thin_fn: Callable[[np.ndarray], np.ndarray] | None = None) -> KMeansSegmenter:
    """The K-means segmenter the settings ask for, whatever ``stem_map`` says.

    ``segment_fn`` and ``thin_fn`` replace the clustering and the thinning (the
    benchmark's reference path); the choice of the piece is the settings'.
    """
    return SEGMENTERS[segmenter_name(picking, kmeans=True)](picking, segment_fn=segment_fn, thin_fn=thin_fn)

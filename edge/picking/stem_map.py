"""Step 2, beyond the paper: the stem's mask from a small learned stem map.

The paper finds the stem by K-means over pixel colour (:mod:`edge.picking.segment`)
and a rule for which cluster is the stem (:mod:`edge.picking.stem`, with the learned
ranker of :mod:`edge.picking.ranker` choosing among the candidates). Colour cannot
separate the stem from the vine, rachis and leaves of its own green, so on the
hardest stems no cluster has a piece that is the stem alone, and no choice among
the pieces can be right.

A stem map looks at the box as a whole. A small fully convolutional network sees
the box's colour and depth (:mod:`edge.picking.learned`: five channels, resampled to
24 x 24) and gives, for every patch pixel, the probability that it is stem. It is
trained on the true stem masks of synthetic scenes by ``tomato-edge model
train-stem-map`` and ships as ``models/stem_map.onnx`` with a card. Its dilated
convolutions see the whole patch, so it learns the same cues the shape score S
encodes (the stem spans its own box, is thin, crosses the centre line near the
middle) together with the colour and depth ones no hand-made feature caught.

The map is resized to the box (bilinear), thresholded at ``picking.stem_map_threshold``,
and the stem's mask is the 8-connected piece holding the most probable pixel of the
box's centre row; where that pixel is below the threshold, the piece with the most
probability mass. The rest of the path (thinning, picking point, secondary
extraction of depth, 3-D point) is unchanged.

A box whose pixels are all one colour gives no target ("the ROI has a single
colour"), as on the K-means path: the map would give its prior alone there.

Why a map rather than a better choice among the K-means pieces: on 1200 validation
stems (seeds from 60000) the best of the six pieces the ranker sees gave the right
result for 0.966 of them and the ranker's choice for 0.898 to 0.906 (two
architectures, two seeds each, with and without flipped copies or a second model
averaged in); the pieces themselves are the limit. The most probable pixel of a
prototype map's centre row lay on the true stem for 0.984 of the same stems.

Measured with ``tomato-edge eval picking --count 600`` on the true boxes, shipped
model / the K-means path with the shipped ranker (``picking.stem_map: null``):

====================== ============= ============= ================
                       seed 10000    seed 30000    seed 20000, 1200
====================== ============= ============= ================
pick_success           0.963 / 0.892 0.953 / 0.888 0.965 / 0.892
point on the stem      0.983 / 0.923 0.980 / 0.932 0.988
depth_within_2_5mm     0.928 / 0.852 0.924 / 0.817 0.917 / 0.838
depth error p95 (mm)   3.6 / 9.1     3.4 / 12.1    3.9
====================== ============= ============= ================

With every box edge moved at random by up to 15 % of the box's size
(``--box-jitter 0.15``), pick_success is 0.937 and 0.940 on seeds 10000 and 30000,
against 0.865 and 0.843 for the K-means path. The shipped model was trained on
boxes jittered so (``train-stem-map --box-jitter``, default 0.15): against a model
trained on the true boxes alone it gave the same on the true boxes (0.963 and 0.953
against 0.962 and 0.953) and more on jittered ones (0.937 and 0.940 against 0.933
and 0.928). ``tomato-edge bench picking --rois 100``: 1.85 to 1.92 ms per ROI p50
against 4.7 to 4.9 ms for the K-means path (0.39 times it, ROI by ROI), of which the
map's step (inputs, ONNX Runtime, mask) is 0.88 to 0.92 ms.

A narrower map (12 channels instead of 16, trained the same way) was both less
accurate (pick_success 0.958 and 0.945 on seeds 10000 and 30000) and slower in ONNX
Runtime (1.13 times the time per patch, median of 500 alternating runs: its channel
counts are not multiples of 16).

Why ONNX Runtime (the detector's runtime, a core dependency) and not OpenCV's DNN
module, which reads the same file: on one 24 x 24 patch, one thread, median of 300
runs, 0.38 ms against 0.89 ms, with outputs equal to 6e-7.

``picking.stem_map: null`` turns it off, and the K-means path runs as before.
"""

from __future__ import annotations

import functools
import logging
from pathlib import Path

import cv2
import numpy as np

from edge.errors import ModelError
from edge.picking.learned import PATCH_PX, LearnedCard, box_channels, model_path, open_checked
from edge.picking.stem import StemChoice

logger = logging.getLogger(__name__)

IN_CHANNELS = 5           # Lab (3), depth valid, relative depth
SHIPPED_STEM_MAP = "stem_map.onnx"
FEATURES_VERSION = 1      # bump when map_inputs changes: older models are refused


class StemMapCard(LearnedCard):
    """The stem map's card (a learned model's card, :class:`edge.picking.learned.LearnedCard`)."""


def map_inputs(roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int], *,
               window_mm: tuple[float, float] = (400, 1000)) -> np.ndarray:
    """The stem map's input for one box: (1, IN_CHANNELS, PATCH_PX, PATCH_PX) float32.

    Parameters
    ----------
    roi_bgr : (H, W, 3) uint8
    depth_roi_mm : (H, W) uint16
        The ROI's aligned depth, 0 = invalid.
    box : (c0, r0, c1, r1)
        The box in ROI pixels, ``c1``/``r1`` exclusive.
    window_mm : (lo, hi)
        Depths taken as valid (``picking.depth_window_mm``).

    Examples
    --------
    >>> map_inputs(np.zeros((10, 8, 3), np.uint8), np.full((10, 8), 600, np.uint16), (0, 0, 8, 10)).shape
    (1, 5, 24, 24)
    """
    return box_channels(roi_bgr, depth_roi_mm, box, window_mm)[None]


class StemMap:
    """A stem-map model checked against its card, run by ONNX Runtime on one thread.

    Raises
    ------
    ModelError
        The file or its card is missing or unreadable, the hash disagrees with the
        card, the card's features are not this code's, or the graph's input is not
        ``patches``.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.card, self.session = open_checked(
            self.path, StemMapCard, what="stem map", features_version=FEATURES_VERSION, input_names=["patches"],
            make_hint="make one with `tomato-edge model train-stem-map`, or set picking.stem_map: null")

    def probabilities(self, patches: np.ndarray) -> np.ndarray:
        """(n, PATCH_PX, PATCH_PX) float32 in [0, 1]: the stem probability of every patch pixel.

        Raises
        ------
        ModelError
            The model's output is not one finite probability per patch pixel.
        """
        out = np.asarray(self.session.run(None, {"patches": patches})[0], np.float32)
        n = len(patches)
        if out.size != n * PATCH_PX * PATCH_PX or not np.all(np.isfinite(out)) \
                or out.min(initial=0.0) < 0.0 or out.max(initial=0.0) > 1.0:
            raise ModelError(f"stem map {self.path} gave {out.shape} values, not {n} maps of "
                             f"{PATCH_PX}x{PATCH_PX} probabilities")
        return out.reshape(n, PATCH_PX, PATCH_PX)


def stem_map_path(setting: str | None) -> Path | None:
    """The model file a ``picking.stem_map`` setting names: "shipped", a path, or None (off)."""
    return model_path(setting, SHIPPED_STEM_MAP)


@functools.lru_cache(maxsize=8)
def load_stem_map(setting: str | None) -> StemMap | None:
    """The stem map a ``picking.stem_map`` setting names, loaded once per process (None: off)."""
    path = stem_map_path(setting)
    return None if path is None else StemMap(path.resolve())


def map_to_box(prob: np.ndarray, box_hw: tuple[int, int]) -> np.ndarray:
    """The (PATCH_PX, PATCH_PX) map resized (bilinear) to a box of ``box_hw`` = (rows, columns)."""
    return cv2.resize(prob, (box_hw[1], box_hw[0]), interpolation=cv2.INTER_LINEAR)


def centre_pixel(prob_box: np.ndarray, centre_row: int) -> tuple[int, int]:
    """(row, column) of the most probable pixel of the box's centre row (the row clipped to the box)."""
    row = min(max(centre_row, 0), prob_box.shape[0] - 1)
    return row, int(np.argmax(prob_box[row]))


def mask_from_map(prob_box: np.ndarray, centre_row: int, threshold: float) -> np.ndarray | None:
    """The stem's mask in a box-sized probability map, or None when no pixel reaches ``threshold``.

    The 8-connected piece of ``prob_box >= threshold`` that holds the most probable
    pixel of row ``centre_row``; when that pixel is below the threshold, the piece
    with the most probability mass.

    Examples
    --------
    >>> p = np.zeros((5, 6), np.float32); p[:, 1] = 0.9; p[:, 4] = 0.6
    >>> mask_from_map(p, 2, 0.5).nonzero()[1].tolist()
    [1, 1, 1, 1, 1]
    """
    above = (prob_box >= threshold).astype(np.uint8)
    n, labels = cv2.connectedComponents(above, connectivity=8)
    if n < 2:
        return None
    keep = labels[centre_pixel(prob_box, centre_row)]
    if keep == 0:
        mass = np.bincount(labels.ravel(), weights=prob_box.ravel(), minlength=n)
        keep = 1 + int(np.argmax(mass[1:]))
    return labels == keep


def choose_stem_by_map(roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int],
                       centre_row: float, model: StemMap, *, window_mm: tuple[float, float] = (400, 1000),
                       threshold: float = 0.5) -> tuple[StemChoice | None, np.ndarray]:
    """The stem's piece from the stem map, and the map resized to the box.

    Returns ``(choice, prob_box)``; ``choice`` is None when no pixel of the box
    reaches ``threshold``. The choice's mask is ROI-sized; its ``score`` is the mean
    probability under it, its ``k`` and ``cluster`` are 0 and -1 (no clustering).
    """
    c0, r0, c1, r1 = box
    prob = model.probabilities(map_inputs(roi_bgr, depth_roi_mm, box, window_mm=window_mm))[0]
    prob_box = map_to_box(prob, (r1 - r0, c1 - c0))
    piece = mask_from_map(prob_box, int(round(centre_row)) - r0, threshold)
    if piece is None:
        return None, prob_box
    mask = np.zeros(roi_bgr.shape[:2], bool)
    mask[r0:r1, c0:c1] = piece
    return StemChoice(mask, 0, -1, float(prob_box[piece].mean()), False), prob_box

"""Step 2, beyond the paper: the stem's mask from a small learned stem map.

The paper finds the stem by K-means over pixel colour (:mod:`edge.picking.segment`)
and a rule for which cluster is the stem (:mod:`edge.picking.stem`, with the learned
ranker of :mod:`edge.picking.ranker` choosing among the candidates). Colour cannot
separate the stem from the vine, rachis and leaves of its own green, so on the
hardest stems no cluster has a piece that is the stem alone, and no choice among
the pieces can be right: the pieces themselves are the limit.

A stem map looks at the box as a whole. A small fully convolutional network sees
the box's colour and depth (:mod:`edge.picking.learned`: five channels, resampled to
``PATCH_PX`` square) and gives, for every patch pixel, the probability that it is
stem. It is trained on the true stem masks of synthetic scenes, on boxes moved at
random as a detector's would be, by ``tomato-edge model train-stem-map``, and ships
as ``models/stem_map.onnx`` with a card. Its dilated convolutions see the whole
patch, so it learns the cues the shape score S encodes (the stem spans its own box,
is thin, crosses the centre line near the middle) together with colour and depth.

The map is resized to the box (bilinear), thresholded at ``picking.stem_map_threshold``,
and the stem's mask is the 8-connected piece holding the most probable pixel of the
box's centre row, taken at ``picking.stem_map_low_threshold`` where a thin stem's
map fades there (hysteresis; :func:`mask_from_map`). The rest of the path is the
same as on the K-means path.

It runs in ONNX Runtime, the detector's runtime and a core dependency, on one
thread. ``picking.stem_map: null`` turns it off and the K-means path runs;
``tomato-edge eval picking`` and ``bench picking`` measure both (see
``docs/results.md``).
"""

from __future__ import annotations

import functools
import logging
import math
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
MAKE_HINT = "make one with `tomato-edge model train-stem-map`, or set picking.stem_map: null"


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
            make_hint=MAKE_HINT)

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
    return model_path(setting, SHIPPED_STEM_MAP, make_hint=MAKE_HINT)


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


def mask_from_map(prob_box: np.ndarray, centre_row: int, threshold: float,
                  low_threshold: float | None = None) -> np.ndarray | None:
    """The stem's mask in a box-sized probability map, or None when no pixel reaches ``threshold``.

    The 8-connected piece of ``prob_box >= threshold`` that holds the most probable
    pixel of row ``centre_row``. When that pixel is below ``threshold`` but reaches
    ``low_threshold``, the same at ``low_threshold`` (hysteresis seeded on the centre
    row: a thin stem's map fades where it is thinnest, often right there); when it
    reaches neither, the piece (at ``threshold``) with the most probability mass.

    Examples
    --------
    >>> p = np.zeros((5, 6), np.float32); p[:, 1] = 0.9; p[:, 4] = 0.6
    >>> mask_from_map(p, 2, 0.5).nonzero()[1].tolist()
    [1, 1, 1, 1, 1]
    >>> p[2, 4] = 0.95; p[2, 1] = 0.4     # the centre row: one stem fades, the other peaks
    >>> mask_from_map(p, 2, 0.5).nonzero()[1].tolist()
    [4, 4, 4, 4, 4]
    >>> p[2, 4] = 0.35                    # both fade there; the brighter one is kept
    >>> mask_from_map(p, 2, 0.5, low_threshold=0.3).nonzero()[1].tolist()
    [1, 1, 1, 1, 1]
    """
    seed = centre_pixel(prob_box, centre_row)
    if low_threshold is not None and low_threshold <= prob_box[seed] < threshold:
        threshold = low_threshold
    above = (prob_box >= threshold).astype(np.uint8)
    n, labels = cv2.connectedComponents(above, connectivity=8)
    if n < 2:
        return None
    keep = labels[seed]
    if keep == 0:
        mass = np.bincount(labels.ravel(), weights=prob_box.ravel(), minlength=n)
        keep = 1 + int(np.argmax(mass[1:]))
    return labels == keep


def _piece_in_box(bgr: np.ndarray, depth_mm: np.ndarray, box: tuple[int, int, int, int], centre_row: float,
                  model: StemMap, window_mm: tuple[float, float], threshold: float,
                  low_threshold: float | None) -> tuple[np.ndarray | None, np.ndarray]:
    """The map of ``box`` (pixels of ``bgr``, ``c1``/``r1`` exclusive) resized to it, and the stem's piece
    through row ``centre_row`` in it (:func:`mask_from_map`; None where there is none): ``(piece, prob_box)``."""
    c0, r0, c1, r1 = box
    prob = model.probabilities(map_inputs(bgr, depth_mm, box, window_mm=window_mm))[0]
    prob_box = map_to_box(prob, (r1 - r0, c1 - c0))
    return mask_from_map(prob_box, int(round(centre_row)) - r0, threshold, low_threshold), prob_box


def choose_stem_by_map(roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int],
                       centre_row: float, model: StemMap, *, window_mm: tuple[float, float] = (400, 1000),
                       threshold: float = 0.5, low_threshold: float | None = None,
                       ) -> tuple[StemChoice | None, np.ndarray]:
    """The stem's piece from the stem map, and the map resized to the box.

    Returns ``(choice, prob_box)``; ``choice`` is None when no pixel of the box
    reaches ``threshold`` (nor, on the centre row, ``low_threshold``; see
    :func:`mask_from_map`). The choice's mask is ROI-sized; its ``score`` is the mean
    probability under it, its ``k`` and ``cluster`` are 0 and -1 (no clustering).
    """
    c0, r0, c1, r1 = box
    piece, prob_box = _piece_in_box(roi_bgr, depth_roi_mm, box, centre_row, model, window_mm, threshold,
                                    low_threshold)
    if piece is None:
        return None, prob_box
    mask = np.zeros(roi_bgr.shape[:2], bool)
    mask[r0:r1, c0:c1] = piece
    return StemChoice(mask, 0, -1, float(prob_box[piece].mean()), False), prob_box


def extend_box_rows(bgr: np.ndarray, depth_mm: np.ndarray, box_xyxy_px, model: StemMap, *, frac: float,
                    threshold: float = 0.5, low_threshold: float | None = None,
                    window_mm: tuple[float, float] = (400, 1000)) -> tuple[float, float, float, float]:
    """The box with its top and bottom moved out to where the stem map's stem ends.

    A detector's box often ends short of the stem at one end (where it runs into the
    calyx, the rachis or a leaf), and the picking point on the box's centre row moves
    along the stem with it. The stem map is run on the box grown by ``frac`` of its
    height at each end (clipped to the image); the rows of the piece through the
    centre row (:func:`mask_from_map`) extend the box where they run beyond it by
    more than one cell of the map (the resized map's edge is that uncertain, so a
    box that already ends where the stem does is left alone). The box never
    shrinks, its columns stay, and with no piece it is returned as it was.

    Parameters
    ----------
    bgr : (H, W, 3) uint8
    depth_mm : (H, W) uint16
        The frame's colour and aligned depth.
    box_xyxy_px : sequence of 4 float
        The detection box, full-image pixels, finite.
    model : StemMap
    frac : float
        Share of the box's height added above and below for the look.
    threshold, low_threshold, window_mm
        As the picking path's stem map uses them.

    Examples
    --------
    >>> class Band:   # a stand-in map: stem in the middle columns, all the way down
    ...     def probabilities(self, patches):
    ...         p = np.zeros((len(patches), PATCH_PX, PATCH_PX), np.float32); p[:, :, 10:14] = 0.9; return p
    >>> img, dep = np.zeros((100, 60, 3), np.uint8), np.full((100, 60), 600, np.uint16)
    >>> extend_box_rows(img, dep, (20.0, 40.0, 40.0, 60.0), Band(), frac=0.25)
    (20.0, 35.0, 40.0, 65.0)
    """
    x1, y1, x2, y2 = (float(b) for b in box_xyxy_px)
    img_h, img_w = bgr.shape[:2]
    grow = frac * (y2 - y1)
    r0, r1 = max(0, math.floor(y1 - grow)), min(img_h, math.ceil(y2 + grow))
    c0, c1 = max(0, math.floor(x1)), min(img_w, math.ceil(x2))
    if r1 - r0 < 2 or c1 - c0 < 2:
        return x1, y1, x2, y2
    piece, _ = _piece_in_box(bgr, depth_mm, (c0, r0, c1, r1), (y1 + y2) / 2, model, window_mm, threshold,
                             low_threshold)
    if piece is None:
        return x1, y1, x2, y2
    rows = np.flatnonzero(piece.any(axis=1))
    top, bottom = float(r0 + rows[0]), float(r0 + rows[-1] + 1)
    cell = (r1 - r0) / PATCH_PX
    return x1, (top if top < y1 - cell else y1), x2, (bottom if bottom > y2 + cell else y2)

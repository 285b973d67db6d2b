"""Step 2c, beyond the paper: a small learned model chooses the stem among the best pieces.

It runs on the K-means path, with ``picking.stem_map: null``; by default the stem's
mask comes from the stem map of :mod:`edge.picking.stem_map` instead.

The shape score S of :mod:`edge.picking.stem` puts the stem's piece first for most
stems; for nearly all the rest it is among the few best pieces, behind a vine or a
leaf edge of the same colour and a similar shape, which hand-made features do not
tell apart. So a small CNN looks at each of the ``top_n`` best pieces and scores
it. Its input, per piece, is the box resampled to ``PATCH_PX`` square:

* channels 0-2: the box's CIE L*a*b*, less the box's mean, divided by ``LAB_SCALE``
  (so the model sees colour differences within the box, not absolute colour);
* channel 3: the piece's mask (area-averaged);
* channel 4: where the depth is valid (inside ``picking.depth_window_mm``, so a model
  is retrained when the window changes; area-averaged);
* channel 5: the valid depth less the box's median valid depth, divided by
  ``DEPTH_SCALE_MM`` and clipped to +-``DEPTH_CLIP`` (0 where invalid; area-averaged),
  so the model sees what is in front of what, not how far the plant is: the stem is
  in front of the background, its neighbours of the same colour often are not, and
  even a stem whose own depth is lost shows as a gap in it;
* and three numbers: S, the piece's rank by S divided by ``RANK_SCALE``, and its k
  less ``k_min`` divided by ``LAYER_SCALE``.

The highest-scoring piece is the stem.

The model is trained on synthetic scenes by ``tomato-edge model train-ranker`` and
ships as ``models/stem_ranker.onnx`` with a card; it runs in ONNX Runtime (a core
dependency, the detector's runtime) on one thread. ``picking.stem_ranker: null``
turns it off and restores the S rule with its search over k.
"""

from __future__ import annotations

import functools
import logging
from pathlib import Path

import cv2
import numpy as np
from pydantic import Field

from edge.errors import ModelError
from edge.picking.learned import (  # noqa: F401  (PATCH_PX and the scales are part of this module's interface)
    DEPTH_CLIP,
    DEPTH_SCALE_MM,
    LAB_SCALE,
    PATCH_PX,
    LearnedCard,
    box_channels,
    model_path,
    open_checked,
)
from edge.picking.segment import Segmentation
from edge.picking.stem import StemChoice, candidate_pieces

logger = logging.getLogger(__name__)

RANK_SCALE = 12.0
LAYER_SCALE = 4.0
IN_CHANNELS = 6           # Lab (3), mask, depth valid, relative depth
N_SCALARS = 3
SHIPPED_RANKER = "stem_ranker.onnx"
FEATURES_VERSION = 2      # bump when piece_inputs changes: older models are refused
MAKE_HINT = "make one with `tomato-edge model train-ranker`, or set picking.stem_ranker: null"


class RankerCard(LearnedCard):
    """The ranker's card: a learned model's card and how many pieces it scores."""

    top_n: int = Field(ge=1, le=64, description="Pieces scored per stem, the best by S.")


def piece_inputs(roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int],
                 masks: np.ndarray, score: np.ndarray, layer: np.ndarray, *,
                 window_mm: tuple[float, float] = (400, 1000)) -> tuple[np.ndarray, np.ndarray]:
    """The model's inputs for the candidate pieces of one box (see the module notes).

    Parameters
    ----------
    roi_bgr : (H, W, 3) uint8
    depth_roi_mm : (H, W) uint16
        The ROI's aligned depth, 0 = invalid.
    box : (c0, r0, c1, r1)
        The box in ROI pixels, ``c1``/``r1`` exclusive.
    masks : (n, r1 - r0, c1 - c0) bool
        The pieces, best first.
    score, layer : (n,)
        Each piece's S and its k less ``k_min``.
    window_mm : (lo, hi)
        Depths taken as valid (``picking.depth_window_mm``).

    Returns
    -------
    patches : (n, IN_CHANNELS, PATCH_PX, PATCH_PX) float32
    scalars : (n, N_SCALARS) float32

    Examples
    --------
    >>> roi = np.zeros((10, 8, 3), np.uint8); m = np.zeros((1, 10, 8), bool); m[0, :, 3] = True
    >>> x, s = piece_inputs(roi, np.full((10, 8), 600, np.uint16), (0, 0, 8, 10), m, np.array([0.5]), np.array([2]))
    >>> x.shape, s.tolist()
    ((1, 6, 24, 24), [[0.5, 0.0, 0.5]])
    """
    c0, r0, c1, r1 = box
    n = masks.shape[0]
    if masks.shape[1:] != (r1 - r0, c1 - c0):
        raise ValueError(f"masks {masks.shape[1:]} must be the box's size {(r1 - r0, c1 - c0)}")
    box_image = box_channels(roi_bgr, depth_roi_mm, box, window_mm)
    size = (PATCH_PX, PATCH_PX)
    patches = np.empty((n, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float32)
    patches[:, :3] = box_image[:3]
    for i in range(n):
        patches[i, 3] = cv2.resize(masks[i].astype(np.float32), size, interpolation=cv2.INTER_AREA)
    patches[:, 4:] = box_image[3:]
    scalars = np.stack([np.asarray(score, np.float32), np.arange(n, dtype=np.float32) / RANK_SCALE,
                        np.asarray(layer, np.float32) / LAYER_SCALE], axis=1)
    return patches, scalars


class StemRanker:
    """A ranker model checked against its card, run by ONNX Runtime on one thread.

    Raises
    ------
    ModelError
        The file or its card is missing or unreadable, the hash disagrees with the
        card, or the card's features are not this code's.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.card, self.session = open_checked(
            self.path, RankerCard, what="stem ranker", features_version=FEATURES_VERSION,
            input_names=["patches", "scalars"],
            make_hint=MAKE_HINT)
        self.top_n = self.card.top_n

    def scores(self, patches: np.ndarray, scalars: np.ndarray) -> np.ndarray:
        """(n,) float32: one score per piece, higher is more stem-like.

        Raises
        ------
        ModelError
            The model gave a score per piece that is not one finite number each.
        """
        out = np.asarray(self.session.run(None, {"patches": patches, "scalars": scalars})[0], np.float32)
        if out.size != len(patches) or not np.all(np.isfinite(out)):
            raise ModelError(f"stem ranker {self.path} gave {out.size} scores, not {len(patches)} finite ones")
        return out.reshape(-1)


def ranker_path(setting: str | None) -> Path | None:
    """The model file a ``picking.stem_ranker`` setting names: "shipped", a path, or None (off)."""
    return model_path(setting, SHIPPED_RANKER, make_hint=MAKE_HINT)


@functools.lru_cache(maxsize=8)
def load_ranker(setting: str | None) -> StemRanker | None:
    """The ranker a ``picking.stem_ranker`` setting names, loaded once per process (None: off).

    Called once per ROI, so the setting's answer is kept too: resolving "shipped"
    goes through the installed package's resources.
    """
    path = ranker_path(setting)
    return None if path is None else StemRanker(path.resolve())


def choose_stem(seg: Segmentation, roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int],
                centre_row: float, centre_col: float, ranker: StemRanker, *,
                window_mm: tuple[float, float] = (400, 1000), min_area_px: int = 4) -> StemChoice | None:
    """The stem's piece by the ranker: the best-scoring of the ``top_n`` best pieces by S.

    Returns None when no cluster has a piece inside the box.
    """
    cands = candidate_pieces(seg, box, centre_row, centre_col, top_n=ranker.top_n, min_area_px=min_area_px)
    if cands is None:
        return None
    patches, scalars = piece_inputs(roi_bgr, depth_roi_mm, box, cands.masks, cands.score, cands.layer,
                                    window_mm=window_mm)
    return cands.choice(int(np.argmax(ranker.scores(patches, scalars))), seg, box)

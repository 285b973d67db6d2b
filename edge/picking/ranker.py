"""Step 2c, beyond the paper: a small learned model chooses the stem among the best pieces.

It runs on the K-means path, with ``picking.stem_map: null``; by default the stem's
mask comes from the stem map of :mod:`edge.picking.stem_map` instead.

The shape score S of :mod:`edge.picking.stem` puts the stem's piece first for about
nine stems in ten; for nearly all the rest it is among the six best pieces, behind a
vine or a leaf edge of the same colour and a similar shape. Hand-made features did
not tell these apart (see the notes in :mod:`edge.picking.stem`), so a small CNN
looks at each of the ``top_n`` best pieces and scores it. Its input, per piece, is
the box resampled to ``PATCH_PX`` square:

* channels 0-2: the box's CIE L*a*b*, less the box's mean, divided by ``LAB_SCALE``
  (so the model sees colour differences within the box, not absolute colour);
* channel 3: the piece's mask (area-averaged);
* channel 4: where the depth is valid (inside ``picking.depth_window_mm``, so a model
  is retrained when the window changes; area-averaged);
* channel 5: the valid depth less the box's median valid depth, divided by
  ``DEPTH_SCALE_MM`` and clipped to +-``DEPTH_CLIP`` (0 where invalid; area-averaged),
  so the model sees what is in front of what, not how far the plant is;
* and three numbers: S, the piece's rank by S divided by ``RANK_SCALE``, and its k
  less ``k_min`` divided by ``LAYER_SCALE``.

The highest-scoring piece is the stem.

Depth was added in features version 2. On the same training and validation stems
(8000 from seed 40000, 1200 from seed 60000) and the same 16-channel network, the
model's piece was right for 0.905 of the validation stems with the two depth
channels, against 0.875 with colour and mask alone (and 0.864 for S alone): the
stem is in front of the background and its neighbours of the same colour often are
not, and even a stem whose own depth is lost shows as a gap in it. Twice the
training stems (16000) gave 0.907, a network 32 channels wide 0.899.

The shipped model (features version 2, 16000 training stems) on 600 synthetic
stems each from seeds 10000 and 30000 (``tomato-edge eval picking``): pick_success
0.892 and 0.888, against 0.840 and 0.847 with the ranker off; the point on the stem
for 0.923 and 0.932 (0.877, 0.892 off); depth_within_2_5mm 0.852 and 0.817 (0.824,
0.812 off). The version-1 model (colour and mask alone, 8000 stems, before the
depth support check of :func:`edge.picking.depth.secondary_extraction`) gave 0.848
and 0.860. The ranker costs 0.6 to 0.8 ms per ROI: the choice of the piece took 1.05 to
1.35 ms against 0.44 to 0.54 ms without it (``bench picking --lean-only``,
alternating runs). Trained to find the piece whose point is on the stem (rather
than the piece whose result counts in pick_success), a version-1 model gave the
same pick_success and less depth agreement; one 24 channels wide was as accurate
and 0.2 ms slower.

The model is trained on synthetic scenes by
``tomato-edge model train-ranker`` and ships as ``models/stem_ranker.onnx`` with a
card; it runs in ONNX Runtime (a core dependency, the detector's runtime) on one
thread. It is the one step of the path that is not NumPy and OpenCV, and the one
that is learned: ``picking.stem_ranker: null`` turns it off and restores the S rule
with its search over k.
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
            make_hint="make one with `tomato-edge model train-ranker`, or set picking.stem_ranker: null")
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
    return model_path(setting, SHIPPED_RANKER)


@functools.lru_cache(maxsize=8)
def load_ranker(setting: str | None) -> StemRanker | None:
    """The ranker a ``picking.stem_ranker`` setting names, loaded once per process (None: off).

    Called once per ROI, so the setting's answer is kept too: resolving "shipped"
    through the installed package alone cost 0.04 ms.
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

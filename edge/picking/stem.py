"""Step 2b of the picking path: which cluster, and which piece of it, is the stem.

The paper keeps "the stem cluster" without saying how it is found. Colour alone
cannot say it: the peduncle has the green of the vine it grows from, of the rachis
it leads to, of the leaves and of the foliage behind. Its shape can, because the
detector's box is the stem's own bounding box:

* the stem runs through the box from its top edge to its bottom edge and from its
  left edge to its right edge, so its piece covers the box's full height and width;
* it is thin, so it fills little of the box;
* it crosses the box's horizontal centre line near the box's vertical centre line
  (exactly there for a straight stem, within about an eighth of its length for a
  bent one).

Every 8-connected piece of every cluster, clipped to the box, is scored

    S = (h / H) (w / W) - A / (H W) - 0.5 |u_x - u_c| / W - 0.5 |v_x - v_c| / H

with (w, h, A) its extent and area, (W, H) the box's, (u_c, v_c) the box centre and
(u_x, v_x) the piece's pixel nearest the centre on (or nearest to) the centre row.
The weights were set on synthetic scenes apart from those of the evaluation.
Richer hand-made features (distance to the box's diagonals, colour contrast and
gradients at the piece's boundary, depth against the box's, the skeleton's span
and straightness), whether weighted by hand or learned by logistic regression or
gradient boosting, did no better than S: the stem's piece is nearly always among
the few best by S, and what tells it from the rest is not in such features. That
is the ranker's job (below).

The clustering of the k with the best silhouette is searched first, as the paper
keeps it. When its best piece scores below ``min_score`` (typically because at
that k the stem shares its cluster with the vine or a leaf beside it), the other k
are searched in order of falling silhouette and the first good piece is taken, or
else the best piece of all. ``tomato-edge eval picking`` reports how often that
happens (``k_fallback``).

With ``picking.stem_ranker`` set (the default), S only shortlists:
:func:`candidate_pieces` hands the best pieces of every k by S to the learned ranker
of :mod:`edge.picking.ranker`, which sees each piece's mask on the box's colours and
depth and chooses among them.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import cv2
import numpy as np

from edge.picking.segment import Segmentation

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class StemChoice:
    """The piece chosen as the stem: its mask (ROI-sized bool), where it came from, its score."""

    mask: np.ndarray
    k: int
    cluster: int
    score: float
    k_fallback: bool


def _piece_scores(layers: np.ndarray, n_labels: int, box: tuple[int, int, int, int],
                  centre_row: float, centre_col: float, min_area_px: int):
    """Scores of every piece of every label of every layer in the box, as arrays.

    ``layers`` is (m, H, W): m labellings of the ROI (one per k), each with labels
    ``0 .. n_labels - 1`` at most. All pieces come from one connected-components
    pass: the box's one-hot masks, one per (layer, label), are laid side by side
    with a background column between them, so that no two masks touch. One OpenCV
    call instead of one per label and k: on these small boxes the calls, not the
    pixels, are the cost.

    Returns ``(score, layer, label, comp, columns_of)`` or None: per piece its score,
    layer and label; ``comp`` is the tiled component image, in which piece ``i`` has
    the value ``i + 1``, and ``columns_of(i)`` the slice of its columns holding that
    piece's tile (the box, as one labelling's components).
    """
    c0, r0, c1, r1 = box
    bh, bw = r1 - r0, c1 - c0
    if bh <= 0 or bw <= 0:
        return None
    m = layers.shape[0]
    pitch = bw + 1
    sub = layers[:, r0:r1, c0:c1]                                    # (m, bh, bw)
    # One tile per label a layer has in the box, up to its largest (a k-means labelling
    # of k has k labels): about a third fewer pixels than n_labels tiles for every layer.
    counts = np.minimum(sub.reshape(m, -1).max(axis=1) + 1, n_labels)
    tile_layer = np.repeat(np.arange(m), counts)
    tile_label = np.arange(tile_layer.size) - np.repeat(np.cumsum(counts) - counts, counts)
    n_tiles = tile_layer.size
    if n_tiles == 0:                                                 # no label is >= 0
        return None
    tiles = np.zeros((bh, n_tiles, pitch), np.uint8)
    np.equal(sub.transpose(1, 0, 2)[:, tile_layer, :], tile_label.astype(sub.dtype)[None, :, None],
             out=tiles[..., :bw], casting="unsafe")
    n, comp, stats, _ = cv2.connectedComponentsWithStats(tiles.reshape(bh, n_tiles * pitch), connectivity=8)
    if n <= 1:
        return None
    x, y, w, h, area = stats[1:].astype(np.float64).T
    tile = stats[1:, 0] // pitch
    x = x - tile * pitch
    v_c = int(np.floor(centre_row + 0.5)) - r0
    u_c = centre_col - c0
    # Nearest column to the centre of every piece on the centre row, in one pass.
    du = np.full(n, np.inf)
    if 0 <= v_c < bh:
        dist_col = np.empty((n_tiles, pitch))
        dist_col[:] = np.abs(np.arange(pitch) - u_c)
        np.minimum.at(du, comp[v_c], dist_col.reshape(-1))
    du = du[1:]
    on_row = np.isfinite(du)
    # Pieces off the centre row: how far their extent is from the row, and how far their
    # nearest column is from the centre column.
    dv = np.where(on_row, 0.0, np.maximum(np.maximum(y - v_c, v_c - (y + h - 1)), 1.0))
    du = np.where(on_row, du, np.maximum(np.maximum(x - u_c, u_c - (x + w - 1)), 0.0))
    score = (h / bh) * (w / bw) - area / float(bh * bw) - 0.5 * du / bw - 0.5 * dv / bh
    score[area < min_area_px] = -np.inf

    def columns_of(i: int) -> slice:
        return slice(int(tile[i]) * pitch, int(tile[i]) * pitch + bw)

    return score, tile_layer[tile], tile_label[tile], comp, columns_of


def score_pieces(labels: np.ndarray, n_labels: int, box: tuple[int, int, int, int],
                 centre_row: float, centre_col: float, *, min_area_px: int = 4):
    """Score every 8-connected piece of every label inside the box.

    Parameters
    ----------
    labels : (H, W) int
        Cluster label of each ROI pixel.
    n_labels : int
        Number of labels.
    box : (c0, r0, c1, r1)
        The detection box in ROI pixels, ``c1`` and ``r1`` exclusive.
    centre_row, centre_col : float
        Box centre lines in ROI pixel coordinates.
    min_area_px : int
        Smaller pieces are specks and are not scored.

    Returns
    -------
    list of (score, label, piece_id, piece_labels)
        ``piece_labels`` is the (h, w) int32 component image of that label inside the
        box (shared by the pieces of one label); best first.

    Examples
    --------
    >>> lab = np.zeros((10, 10), np.int32); lab[np.arange(10), np.arange(10)] = 1
    >>> best = score_pieces(lab, 2, (0, 0, 10, 10), 4.5, 4.5)[0]
    >>> int(best[1]), round(float(best[0]), 2)
    (1, 0.88)
    """
    res = _piece_scores(np.asarray(labels)[None], n_labels, box, centre_row, centre_col, min_area_px)
    if res is None:
        return []
    score, _, lab, comp, columns_of = res
    order = np.argsort(-score, kind="stable")
    return [(float(score[i]), int(lab[i]), int(i) + 1, comp[:, columns_of(i)])
            for i in order if np.isfinite(score[i])]


def _all_k_piece_scores(seg: Segmentation, box, centre_row: float, centre_col: float, min_area_px: int):
    """:func:`_piece_scores` over every k's labelling, or None for a one-colour ROI or no piece."""
    cl = seg.clustering
    if cl.k < 2:
        return None
    n_lab = cl.k_min + len(cl.silhouettes) - 1           # k_max: no labelling has more labels
    return _piece_scores(seg.all_labels(), n_lab, box, centre_row, centre_col, min_area_px)


@dataclass(frozen=True)
class Candidates:
    """The best-scoring pieces of every k, best first, as the learned ranker sees them.

    ``masks`` is (n, bh, bw) bool, each piece inside the box; ``score`` is its shape
    score S, ``layer`` its k less ``k_min``, ``label`` its cluster.
    """

    masks: np.ndarray
    score: np.ndarray
    layer: np.ndarray
    label: np.ndarray

    def choice(self, i: int, seg: Segmentation, box: tuple[int, int, int, int]) -> StemChoice:
        """Candidate ``i`` as the stem's piece, its mask placed in the ROI."""
        c0, r0, c1, r1 = box
        mask = np.zeros(seg.shape, bool)
        mask[r0:r1, c0:c1] = self.masks[i]
        k = seg.clustering.k_min + int(self.layer[i])
        return StemChoice(mask, k, int(self.label[i]), float(self.score[i]), k != seg.clustering.k)


def candidate_pieces(seg: Segmentation, box: tuple[int, int, int, int], centre_row: float,
                     centre_col: float, *, top_n: int, min_area_px: int = 4) -> Candidates | None:
    """The ``top_n`` pieces of all k with the highest S, best first (ties in piece order).

    Returns None when the ROI has one colour or no piece lies inside the box.
    """
    res = _all_k_piece_scores(seg, box, centre_row, centre_col, min_area_px)
    if res is None:
        return None
    score, layer, lab, comp, columns_of = res
    order = np.argsort(-score, kind="stable")
    order = order[np.isfinite(score[order])][:top_n]
    if order.size == 0:
        return None
    masks = np.stack([comp[:, columns_of(int(i))] == i + 1 for i in order])
    return Candidates(masks, score[order], layer[order], lab[order])


def select_stem(seg: Segmentation, box: tuple[int, int, int, int], centre_row: float,
                centre_col: float, *, min_score: float = 0.7, min_area_px: int = 4) -> StemChoice | None:
    """Choose the stem's piece (see the module notes for the rule).

    Parameters
    ----------
    seg : Segmentation
    box : (c0, r0, c1, r1)
        The detection box in ROI pixels.
    centre_row, centre_col : float
        Box centre lines in ROI pixel coordinates.
    min_score : float
        A piece scoring at least this ends the search over k.
    min_area_px : int
        Pieces smaller than this are ignored.

    Returns
    -------
    StemChoice or None
        None when no cluster has a piece inside the box.
    """
    cl = seg.clustering
    if cl.k < 2:
        return None
    sil = np.nan_to_num(np.asarray(cl.silhouettes, dtype=np.float64), nan=-np.inf)
    ks = [cl.k] + [cl.k_min + int(i) for i in np.argsort(-sil, kind="stable")
                   if cl.k_min + int(i) != cl.k and np.isfinite(sil[i])]
    # Every k's pieces are scored at once (most ROIs look at several k), then the
    # search runs over them in the order above.
    res = _all_k_piece_scores(seg, box, centre_row, centre_col, min_area_px)
    if res is None:
        return None
    score, layer, lab, comp, columns_of = res
    # The best piece of each layer: sorted by layer, then by falling score (stable, so
    # a tie goes to the first piece, as argmax would).
    order = np.lexsort((-score, layer))
    by_layer = layer[order]
    first = np.flatnonzero(np.concatenate(([True], by_layer[1:] != by_layer[:-1])))
    top_of = dict(zip(by_layer[first].tolist(), order[first].tolist(), strict=True))
    best = None
    for k in ks:
        i = top_of.get(k - cl.k_min)
        if i is None or not np.isfinite(score[i]):
            continue
        if best is None or score[i] > score[best]:
            best = i
        if score[i] >= min_score:
            break
    if best is None:
        return None
    k = cl.k_min + int(layer[best])
    c0, r0, c1, r1 = box
    mask = np.zeros(seg.shape, bool)
    mask[r0:r1, c0:c1] = comp[:, columns_of(best)] == best + 1
    return StemChoice(mask, k, int(lab[best]), float(score[best]), k != cl.k)

"""Step 1 of the picking path: the region of interest around one detected stem.

Paper section 2.3.4: each stem box found by the detector is cut out of the image
as the ROI that the segmentation works on. A small margin around the box keeps
the stem's ends and a little background in the ROI, which the clustering needs to
tell the stem from what surrounds it.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

logger = logging.getLogger(__name__)


def crop_bounds(box_xyxy_px, image_hw: tuple[int, int], *,
                margin_px: int = 0) -> tuple[int, int, int, int]:
    """Integer bounds of the ROI around a box, with a margin, clipped to the image.

    Parameters
    ----------
    box_xyxy_px : sequence of 4 float
        ``(x1, y1, x2, y2)`` in full-image pixels, ``x2`` and ``y2`` exclusive.
    image_hw : (int, int)
        Height and width of the image.
    margin_px : int, optional
        Pixels added on every side before clipping; must be >= 0.

    Returns
    -------
    (c0, r0, c1, r1) : tuple of int
        Column and row bounds, ``c1`` and ``r1`` exclusive, so that
        ``image[r0:r1, c0:c1]`` is the ROI (a view, no copy). Empty when the box lies
        outside the image (``c1 <= c0`` or ``r1 <= r0``).

    Notes
    -----
    The box is widened outwards: ``floor`` of the low corner and ``ceil`` of the high
    one, so a fractional box is never cut short.

    Examples
    --------
    >>> crop_bounds((10.2, 5.0, 20.0, 30.5), (40, 64), margin_px=4)
    (6, 1, 24, 35)
    >>> crop_bounds((-5, -5, 3, 3), (40, 64), margin_px=2)
    (0, 0, 5, 5)
    """
    if len(box_xyxy_px) != 4:
        raise ValueError(f"box_xyxy_px must have 4 values, got {len(box_xyxy_px)}")
    if margin_px < 0:
        raise ValueError(f"margin_px must be >= 0, got {margin_px}")
    x1, y1, x2, y2 = (float(v) for v in box_xyxy_px)
    if not all(math.isfinite(v) for v in (x1, y1, x2, y2)):
        raise ValueError(f"box_xyxy_px must be finite, got {tuple(box_xyxy_px)}")
    h, w = int(image_hw[0]), int(image_hw[1])
    c0 = min(max(math.floor(x1) - margin_px, 0), w)
    r0 = min(max(math.floor(y1) - margin_px, 0), h)
    c1 = min(math.ceil(x2) + margin_px, w)
    r1 = min(math.ceil(y2) + margin_px, h)
    return c0, r0, max(c1, c0), max(r1, r0)


def centre_row(box_xyxy_px) -> float:
    """The box's horizontal centre line, in full-image pixel-centre coordinates.

    With ``y2`` exclusive the box covers rows ``y1 .. y2 - 1``, whose middle is
    ``(y1 + y2 - 1) / 2`` (paper section 2.3.6: the picking point lies where the
    skeleton crosses this line).

    Examples
    --------
    >>> centre_row((0.0, 10.0, 5.0, 21.0))
    15.0
    """
    return (float(box_xyxy_px[1]) + float(box_xyxy_px[3]) - 1.0) / 2.0


def box_in_roi(box_xyxy_px, roi_bounds: tuple[int, int, int, int]) -> tuple[tuple[int, int, int, int], float, float]:
    """The box in ROI pixels, widened to whole pixels and clipped like the ROI, and its centre lines.

    Returns ``((c0, r0, c1, r1), centre_row, centre_col)`` in ROI coordinates, ``c1``
    and ``r1`` exclusive.

    Examples
    --------
    >>> box_in_roi((10.2, 5.0, 20.0, 30.5), (6, 1, 24, 35))
    ((4, 4, 14, 30), 16.25, 8.6)
    """
    c0, r0, c1, r1 = roi_bounds
    x1, y1, x2, y2 = (float(v) for v in box_xyxy_px)
    box = (max(math.floor(x1) - c0, 0), max(math.floor(y1) - r0, 0),
           min(math.ceil(x2) - c0, c1 - c0), min(math.ceil(y2) - r0, r1 - r0))
    return box, centre_row(box_xyxy_px) - r0, (x1 + x2 - 1.0) / 2.0 - c0


@dataclass(frozen=True)
class Roi:
    """One detection's region of interest, as every later step sees it.

    Attributes
    ----------
    bgr : (H, W, 3) uint8
        The ROI of the colour image (a view of the frame).
    depth_mm : (H, W) uint16
        The ROI of the aligned depth (a view), 0 = invalid.
    bounds : (c0, r0, c1, r1)
        Where the ROI lies in the full image, ``c1`` and ``r1`` exclusive.
    box : (c0, r0, c1, r1)
        The detection box in ROI pixels (:func:`box_in_roi`).
    centre_row, centre_col : float
        The box's horizontal and vertical centre lines in ROI pixel coordinates.
    """

    bgr: np.ndarray
    depth_mm: np.ndarray
    bounds: tuple[int, int, int, int]
    box: tuple[int, int, int, int]
    centre_row: float
    centre_col: float

    @property
    def width(self) -> int:
        return self.bounds[2] - self.bounds[0]

    @property
    def height(self) -> int:
        return self.bounds[3] - self.bounds[1]


def crop_roi(bgr: np.ndarray, depth_mm: np.ndarray, box_xyxy_px, *, margin_px: int = 0) -> Roi:
    """The ROI around a finite box (:func:`crop_bounds`), with the box in its pixels.

    Parameters
    ----------
    bgr : (H, W, 3) uint8
    depth_mm : (H, W) uint16
        Depth aligned to ``bgr``.
    box_xyxy_px : sequence of 4 float
        Full-image pixels, ``x2``/``y2`` exclusive.
    margin_px : int
        Pixels added on every side before clipping.

    Returns
    -------
    Roi
        Possibly empty (:attr:`Roi.width` or :attr:`Roi.height` 0) when the box lies
        outside the image.

    Examples
    --------
    >>> r = crop_roi(np.zeros((40, 64, 3), np.uint8), np.zeros((40, 64), np.uint16), (10.2, 5.0, 20.0, 30.5),
    ...              margin_px=4)
    >>> r.bounds, r.box, r.bgr.shape
    ((6, 1, 24, 35), (4, 4, 14, 30), (34, 18, 3))
    """
    bounds = crop_bounds(box_xyxy_px, bgr.shape[:2], margin_px=margin_px)
    c0, r0, c1, r1 = bounds
    box, v_c, u_c = box_in_roi(box_xyxy_px, bounds)
    return Roi(bgr[r0:r1, c0:c1], depth_mm[r0:r1, c0:c1], bounds, box, v_c, u_c)

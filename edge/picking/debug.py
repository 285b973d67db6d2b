"""Debug figures of the picking path, like the paper's Fig. 8 and Fig. 9.

``<seq>_<i>_fig8.png``: (A) the segmentation, every cluster in its own colour with
the chosen stem piece outlined in white (with the stem map: the ROI outside the
box, the box, its pixels at or above ``stem_map_low_threshold`` and those at or
above ``stem_map_threshold``, each in its own colour; see
:func:`edge.picking.segmenter.map_levels`), (B) the eroded stem mask, (C) the
pruned skeleton. ``<seq>_<i>_fig9.png``: the ROI with the box, its horizontal
centre line, the skeleton and the picking point, and the depth and coordinates
found. Written only when ``picking.debug_dir`` is set; never on the appliance's
hot path.
"""

from __future__ import annotations

import logging
from pathlib import Path

import cv2
import numpy as np

from edge.types import Frame, PickResult

logger = logging.getLogger(__name__)

_PALETTE = np.array([[180, 119, 31], [14, 127, 255], [44, 160, 44], [40, 39, 214], [189, 103, 148],
                     [75, 86, 140], [194, 119, 227], [127, 127, 127], [34, 189, 188], [207, 190, 23]],
                    np.uint8)
_TARGET_H = 240


def _scale(img: np.ndarray) -> np.ndarray:
    f = max(1, _TARGET_H // max(img.shape[0], 1))
    return cv2.resize(img, None, fx=f, fy=f, interpolation=cv2.INTER_NEAREST)


def _grey(mask: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(mask.astype(np.uint8) * 255, cv2.COLOR_GRAY2BGR)


def figure8(labels: np.ndarray, stem_mask: np.ndarray, eroded: np.ndarray, skeleton: np.ndarray) -> np.ndarray:
    """(A) segmentation | (B) erosion | (C) thinning, side by side, BGR uint8."""
    seg = _PALETTE[labels % len(_PALETTE)].copy()
    edge = stem_mask & ~cv2.erode(stem_mask.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    seg[edge] = 255
    gap = np.full((labels.shape[0], 2, 3), 255, np.uint8)
    return _scale(np.hstack([seg, gap, _grey(eroded), gap, _grey(skeleton)]))


def figure9(roi_bgr: np.ndarray, box_roi, centre_row: float, skeleton: np.ndarray | None,
            uv_roi: tuple[int, int] | None, text: str) -> np.ndarray:
    """The ROI with box, centre line, skeleton and picking point, BGR uint8."""
    img = roi_bgr.copy()
    if skeleton is not None:
        img[skeleton] = (0, 255, 255)
    img = _scale(img)
    f = img.shape[0] // roi_bgr.shape[0]
    c0, r0, c1, r1 = box_roi
    cv2.rectangle(img, (c0 * f, r0 * f), (c1 * f - 1, r1 * f - 1), (255, 255, 255), 1)
    y = int((centre_row + 0.5) * f)
    cv2.line(img, (c0 * f, y), (c1 * f - 1, y), (255, 0, 255), 1)
    if uv_roi is not None:
        cv2.circle(img, (int((uv_roi[0] + 0.5) * f), int((uv_roi[1] + 0.5) * f)), max(3, f), (0, 0, 255), 2)
    band = np.zeros((18, img.shape[1], 3), np.uint8)
    cv2.putText(band, text, (2, 13), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1, cv2.LINE_AA)
    return np.vstack([img, band])


def write_figures(debug_dir: str | Path, frame: Frame, index: int, result: PickResult) -> list[Path]:
    """Write the Fig. 8 and Fig. 9 images of one result; returns the paths written."""
    d = result.debug
    if "labels" not in d:
        return []
    out = Path(debug_dir)
    out.mkdir(parents=True, exist_ok=True)
    stem = f"{frame.seq:06d}_{index:02d}"
    paths = []
    c0, r0, c1, r1 = d["roi_xyxy"]
    if "skeleton" in d:
        p = out / f"{stem}_fig8.png"
        cv2.imwrite(str(p), figure8(d["labels"], d["stem_mask"], d["eroded"], d["skeleton"]))
        paths.append(p)
    uv = None
    if result.uv_px is not None:
        uv = (int(result.uv_px[0]) - c0, int(result.uv_px[1]) - r0)
    if result.xyz_cam_mm is not None:
        x, y, z = result.xyz_cam_mm
        text = f"{result.status.value} {result.depth_source}={result.depth_mm:.0f}mm ({x:.0f},{y:.0f},{z:.0f})"
    else:
        text = f"{result.status.value}: {result.reason}"
    p = out / f"{stem}_fig9.png"
    cv2.imwrite(str(p), figure9(frame.bgr[r0:r1, c0:c1], d["box_roi"], d["centre_roi"][1], d.get("skeleton"),
                                uv, text))
    paths.append(p)
    logger.debug("debug figures written: %s", ", ".join(str(q) for q in paths))
    return paths

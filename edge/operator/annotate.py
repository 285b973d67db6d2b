"""The annotated image of ``tomato-edge detect``, like the paper's Fig. 9 and Fig. 10.

On the full colour image, per detected stem: its box (green when a target was
measured, orange when only the depth is missing, red otherwise), the stem's mask
tinted, its pruned skeleton, the picking point, and a label with the score, the
status, the depth used (D or D1) and the camera and base coordinates. A banner
across the top names the source and says when there was no depth, or no stem.
The per-stem Fig. 8 and Fig. 9 panels stay in :mod:`edge.picking.debug`.
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

from edge.types import Frame, PickResult, PickStatus

logger = logging.getLogger(__name__)

_OK, _NO_DEPTH, _FAILED = (60, 200, 60), (0, 160, 255), (60, 60, 230)
_MASK, _SKELETON = np.array([255, 0, 255], np.float32), (0, 255, 255)
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def _colour(result: PickResult) -> tuple[int, int, int]:
    if result.status is PickStatus.OK:
        return _OK
    return _NO_DEPTH if result.status is PickStatus.NO_VALID_DEPTH else _FAILED


def _text(img: np.ndarray, text: str, org: tuple[int, int], colour, scale: float = 0.45) -> None:
    # A dark outline under the text keeps it legible on leaves and sky alike.
    cv2.putText(img, text, org, _FONT, scale, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(img, text, org, _FONT, scale, colour, 1, cv2.LINE_AA)


def _overlay_roi(img: np.ndarray, result: PickResult) -> None:
    d = result.debug
    if "roi_xyxy" not in d:
        return
    c0, r0, c1, r1 = d["roi_xyxy"]
    view = img[r0:r1, c0:c1]
    mask = d.get("stem_mask")
    if mask is not None and mask.shape == view.shape[:2]:
        view[mask] = (0.5 * view[mask] + 0.5 * _MASK).astype(np.uint8)
    skeleton = d.get("skeleton")
    if skeleton is not None and skeleton.shape == view.shape[:2]:
        view[skeleton] = _SKELETON


def label_lines(index: int, result: PickResult) -> list[str]:
    """The label of one stem: score and status, then depth, camera and base coordinates."""
    lines = [f"#{index} {result.score:.2f} {result.status.value}"]
    if result.depth_mm is not None:
        lines.append(f"{result.depth_source}={result.depth_mm:.0f} mm")
    if result.xyz_cam_mm is not None:
        lines.append("cam ({:.0f}, {:.0f}, {:.0f})".format(*result.xyz_cam_mm))
    if result.xyz_base_mm is not None:
        lines.append("base ({:.0f}, {:.0f}, {:.0f})".format(*result.xyz_base_mm))
    return lines


def annotate(frame: Frame, results: list[PickResult], *, title: str, depth_given: bool) -> np.ndarray:
    """The colour image with every result drawn on it, BGR uint8 of the frame's size.

    Parameters
    ----------
    frame : Frame
    results : list of PickResult
        From the picking path with ``keep_images`` on, so masks and skeletons are drawn.
    title : str
        Named in the banner (the source file and frame).
    depth_given : bool
        False draws the banner's "no depth" notice.
    """
    img = frame.bgr.copy()
    for i, res in enumerate(results):
        _overlay_roi(img, res)
        colour = _colour(res)
        x1, y1, x2, y2 = (int(round(v)) for v in res.box_xyxy_px)
        cv2.rectangle(img, (x1, y1), (max(x1, x2 - 1), max(y1, y2 - 1)), colour, 2)
        if res.uv_px is not None:
            u, v = (int(round(c)) for c in res.uv_px)
            cv2.circle(img, (u, v), 6, (0, 0, 255), 2)
            cv2.drawMarker(img, (u, v), (255, 255, 255), cv2.MARKER_CROSS, 10, 1)
        for k, line in enumerate(label_lines(i, res)):
            _text(img, line, (x2 + 4, max(12, y1 + 12 + 15 * k)), colour)
    ok = sum(r.status is PickStatus.OK for r in results)
    notes = [title, f"{len(results)} stem(s), {ok} target(s)"]
    if not results:
        notes.append("no stems detected")
    if not depth_given:
        notes.append("NO DEPTH GIVEN: 2-D points only")
    cv2.rectangle(img, (0, 0), (img.shape[1] - 1, 22), (0, 0, 0), -1)
    _text(img, " | ".join(notes), (6, 16), (255, 255, 255), 0.5)
    return img

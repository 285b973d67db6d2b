"""Pictures of a scene with its ground truth drawn on, for people to look at."""

from __future__ import annotations

import cv2
import numpy as np

from edge.sim.scene import Scene


def draw_truth(scene: Scene) -> np.ndarray:
    """Colour (left) and false-colour depth (right) with boxes and picking points.

    Green boxes are labelled stems, grey ones unlabelled; the red dot is the picking
    point and the blue line the box's horizontal centre line.
    """
    img = scene.frame.bgr.copy()
    depth = scene.frame.depth_mm.astype(np.float32)
    vis = np.clip((depth - 300) / 1700 * 255, 0, 255).astype(np.uint8)
    dcol = cv2.applyColorMap(255 - vis, cv2.COLORMAP_TURBO)
    dcol[scene.frame.depth_mm == 0] = 0
    for canvas in (img, dcol):
        for s in scene.stems:
            x1, y1, x2, y2 = (int(round(c)) for c in s.box_xyxy_px)
            colour = (0, 255, 0) if s.labelled else (160, 160, 160)
            cv2.rectangle(canvas, (x1, y1), (x2 - 1, y2 - 1), colour, 1)
            if s.labelled:
                vc = int(round((y1 + y2 - 1) / 2))
                cv2.line(canvas, (x1, vc), (x2 - 1, vc), (255, 128, 0), 1)
                u, v = s.pick_uv_px
                cv2.circle(canvas, (int(round(u)), int(round(v))), 3, (0, 0, 255), -1)
                cv2.putText(canvas, f"z={s.pick_xyz_cam_mm[2]:.0f}", (x2 + 3, y1 + 10),
                            cv2.FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv2.LINE_AA)
    return np.concatenate([img, dcol], axis=1)

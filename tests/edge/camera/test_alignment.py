"""Depth recorded in its own camera (other size, known extrinsic) comes back aligned to colour."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edge.camera import EndOfRecording
from edge.camera.playback import PlaybackCamera
from edge.camera.recorder import SoftwareRecording
from edge.camera.settings import CameraConfig
from edge.sim.scene import SceneOptions, render_scene
from edge.types import Intrinsics

pytest.importorskip("pyrealsense2", reason="pyrealsense2 does not import here; it needs libusb-1.0 (apt-get install libusb-1.0-0)")

pytestmark = pytest.mark.timeout(60)

# Pinhole colour (so the test's own warp is exact) and a smaller depth camera 59 mm
# to the side, as the D455's depth origin sits beside its colour sensor.
COLOUR = Intrinsics(424, 240, 213.7, 213.5, 212.1, 119.6, (0.0,) * 5, "none")
DEPTH = Intrinsics(320, 180, 160.2, 160.0, 159.4, 90.3, (0.0,) * 5, "none")
T_DEPTH_TO_COLOUR_M = np.array([0.059, 0.0, 0.0])   # p_colour = p_depth + t
UNITS_M = 0.0001                                    # 0.1 mm per unit, not the synthetic 1 mm


def depth_camera_view(z_colour_mm: np.ndarray) -> np.ndarray:
    """What the depth camera sees of the colour camera's surfaces (z-buffered), in depth units."""
    v, u = np.nonzero(z_colour_mm > 0)
    z = z_colour_mm[v, u].astype(np.float64)
    x = (u - COLOUR.cx_px) / COLOUR.fx_px * z
    y = (v - COLOUR.cy_px) / COLOUR.fy_px * z
    xd, yd = x - T_DEPTH_TO_COLOUR_M[0] * 1000, y - T_DEPTH_TO_COLOUR_M[1] * 1000
    zd = z - T_DEPTH_TO_COLOUR_M[2] * 1000
    ud = np.rint(xd / zd * DEPTH.fx_px + DEPTH.cx_px).astype(int)
    vd = np.rint(yd / zd * DEPTH.fy_px + DEPTH.cy_px).astype(int)
    keep = (ud >= 0) & (ud < DEPTH.width_px) & (vd >= 0) & (vd < DEPTH.height_px)
    out = np.full((DEPTH.height_px, DEPTH.width_px), np.inf)
    np.minimum.at(out, (vd[keep], ud[keep]), zd[keep])
    out[~np.isfinite(out)] = 0
    return np.clip(np.rint(out * 0.001 / UNITS_M), 0, 65535).astype(np.uint16)


def agreement(a_mm: np.ndarray, b_mm: np.ndarray) -> float:
    """Share of pixels valid in both that agree within 1 %."""
    both = (a_mm > 0) & (b_mm > 0)
    return float(np.mean(np.abs(a_mm[both].astype(float) - b_mm[both]) <= 0.01 * b_mm[both]))


def test_depth_from_another_camera_is_aligned_where_the_extrinsic_puts_it(tmp_path):
    scene = render_scene(3, SceneOptions(intrinsics=COLOUR, photometry=False))
    z_true = np.rint(scene.depth_true_mm).astype(np.uint16)
    raw = depth_camera_view(z_true)
    path = tmp_path / "offset.db3"
    ext = ((1, 0, 0, 0, 1, 0, 0, 0, 1), tuple(T_DEPTH_TO_COLOUR_M))
    with SoftwareRecording(path, COLOUR, 30, depth=DEPTH, depth_to_colour=ext, depth_units_m=UNITS_M) as rec:
        for i in range(2):
            rec.write(i, i * 33.3, scene.frame.bgr, raw)
    cam = PlaybackCamera(CameraConfig(source="playback"), path=path)
    with cam:
        frame = cam.read(2.0)
        assert cam.depth_scale_m == pytest.approx(UNITS_M, rel=1e-6)
        cam.read(2.0)
        with pytest.raises(EndOfRecording):
            cam.read(2.0)
    aligned = frame.depth_mm
    assert aligned.shape == (COLOUR.height_px, COLOUR.width_px)
    assert frame.intrinsics.fx_px == pytest.approx(COLOUR.fx_px)
    # Aligned, the depth lands on the colour pixels that see the same surface (but for
    # the depth camera's coarser pixels and what only one of the two cameras sees)...
    assert agreement(aligned, z_true) > 0.8
    # ...where the depth image merely resized to colour (the extrinsic ignored) does not.
    naive = np.rint(raw.astype(float) * UNITS_M * 1000).astype(np.uint16)
    naive = cv2.resize(naive, (COLOUR.width_px, COLOUR.height_px), interpolation=cv2.INTER_NEAREST)
    assert agreement(naive, z_true) < agreement(aligned, z_true) - 0.3

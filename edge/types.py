"""Typed records passed between the stages.

Conventions (ARCHITECTURE.md): arrays are [row, col]; pixels are (u, v) = (col, row);
colour is BGR uint8; depth is uint16 millimetres with 0 = invalid; 3-D points are
millimetres; times are ``time.monotonic()`` seconds. Every record checks its shapes
in ``__post_init__`` and says what it got, so a wrong adapter fails where it is wrong.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np


def _check(cond: bool, msg: str) -> None:
    if not cond:
        raise ValueError(msg)


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics plus Brown-Conrady distortion, as librealsense reports them.

    ``coeffs`` are (k1, k2, p1, p2, k3), librealsense's order. ``model`` names the
    distortion model: "brown_conrady" (the D455 colour stream), "inverse_brown_conrady"
    or "none".
    """

    width_px: int
    height_px: int
    fx_px: float
    fy_px: float
    cx_px: float
    cy_px: float
    coeffs: tuple[float, float, float, float, float] = (0.0, 0.0, 0.0, 0.0, 0.0)
    model: str = "brown_conrady"

    def __post_init__(self) -> None:
        _check(self.width_px > 0 and self.height_px > 0,
               f"image size must be positive, got {self.width_px}x{self.height_px}")
        _check(self.fx_px > 0 and self.fy_px > 0,
               f"focal lengths must be positive, got fx={self.fx_px}, fy={self.fy_px}")
        _check(len(self.coeffs) == 5, f"coeffs must have 5 values, got {len(self.coeffs)}")
        _check(self.model in ("brown_conrady", "inverse_brown_conrady", "none"),
               f"unknown distortion model {self.model!r}")

    @property
    def K(self) -> np.ndarray:  # noqa: N802 - the usual name of the camera matrix
        return np.array([[self.fx_px, 0.0, self.cx_px],
                         [0.0, self.fy_px, self.cy_px],
                         [0.0, 0.0, 1.0]])


@dataclass(frozen=True, eq=False)
class Frame:
    """One aligned RGB-D capture: depth is registered to the colour image."""

    seq: int
    t_capture_s: float
    bgr: np.ndarray
    depth_mm: np.ndarray
    intrinsics: Intrinsics

    def __post_init__(self) -> None:
        _check(self.bgr.ndim == 3 and self.bgr.shape[2] == 3 and self.bgr.dtype == np.uint8,
               f"bgr must be (H, W, 3) uint8, got {self.bgr.shape} {self.bgr.dtype}")
        _check(self.depth_mm.dtype == np.uint16,
               f"depth_mm must be uint16 millimetres, got {self.depth_mm.dtype}")
        _check(self.depth_mm.shape == self.bgr.shape[:2],
               f"depth_mm must be aligned to colour {self.bgr.shape[:2]}, got {self.depth_mm.shape}")
        h, w = self.bgr.shape[:2]
        _check((self.intrinsics.width_px, self.intrinsics.height_px) == (w, h),
               f"intrinsics are for {self.intrinsics.width_px}x{self.intrinsics.height_px}, "
               f"image is {w}x{h}")
        _check(self.seq >= 0, f"seq must be >= 0, got {self.seq}")


@dataclass(frozen=True, eq=False)
class Detections:
    """Detector output in original-image pixels.

    xyxy_px is (N, 4) float32 [x1, y1, x2, y2]; score and class_id are (N,).
    """

    xyxy_px: np.ndarray
    score: np.ndarray
    class_id: np.ndarray

    def __post_init__(self) -> None:
        _check(self.xyxy_px.ndim == 2 and self.xyxy_px.shape[1] == 4,
               f"xyxy_px must be (N, 4), got {self.xyxy_px.shape}")
        n = self.xyxy_px.shape[0]
        _check(self.score.shape == (n,), f"score must be ({n},), got {self.score.shape}")
        _check(self.class_id.shape == (n,), f"class_id must be ({n},), got {self.class_id.shape}")
        if n:
            _check(bool(np.all(self.xyxy_px[:, 2] >= self.xyxy_px[:, 0]))
                   and bool(np.all(self.xyxy_px[:, 3] >= self.xyxy_px[:, 1])),
                   "xyxy_px boxes must have x2 >= x1 and y2 >= y1")

    def __len__(self) -> int:
        return int(self.xyxy_px.shape[0])

    @classmethod
    def empty(cls) -> Detections:
        return cls(np.zeros((0, 4), np.float32), np.zeros(0, np.float32), np.zeros(0, np.int64))

    @classmethod
    def from_boxes(cls, xyxy_px, score=None, class_id=None) -> Detections:
        xyxy = np.asarray(xyxy_px, dtype=np.float32).reshape(-1, 4)
        n = xyxy.shape[0]
        sc = np.ones(n, np.float32) if score is None else np.asarray(score, np.float32)
        cid = np.zeros(n, np.int64) if class_id is None else np.asarray(class_id, np.int64)
        return cls(xyxy, sc, cid)


class PickStatus(str, enum.Enum):
    """Outcome of the picking path for one detected stem."""

    OK = "ok"
    NO_STEM_PIXELS = "no_stem_pixels"          # segmentation found no stem cluster
    NO_SKELETON = "no_skeleton"                # nothing left after erosion / thinning
    NO_VALID_DEPTH = "no_valid_depth"          # neither D nor D1 inside the depth window
    OUTSIDE_ENVELOPE = "outside_envelope"      # measured, but outside the work envelope
    ROI_TOO_SMALL = "roi_too_small"            # box too small to segment
    BAD_INPUT = "bad_input"                    # the box itself is unusable (not finite)


@dataclass(frozen=True, eq=False)
class PickResult:
    """What the picking path made of one detection.

    ``uv_px`` is the picking point in full-image pixels; ``xyz_cam_mm`` and
    ``xyz_base_mm`` are only set when status is OK. ``rule`` says which picking rule
    fired ("centre_crossing", "nearest_to_centre") and ``depth_source`` which depth
    was used ("D" direct or "D1" secondary extraction).
    """

    status: PickStatus
    box_xyxy_px: tuple[float, float, float, float]
    score: float
    uv_px: tuple[float, float] | None = None
    depth_mm: float | None = None
    depth_source: str | None = None
    xyz_cam_mm: tuple[float, float, float] | None = None
    xyz_base_mm: tuple[float, float, float] | None = None
    rule: str | None = None
    reason: str = ""
    debug: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        if self.status is PickStatus.OK:
            _check(self.xyz_base_mm is not None and self.xyz_cam_mm is not None,
                   "an OK PickResult must carry xyz_cam_mm and xyz_base_mm")
            _check(bool(np.all(np.isfinite(self.xyz_base_mm))),
                   f"xyz_base_mm must be finite, got {self.xyz_base_mm}")


@dataclass(frozen=True)
class Target:
    """A measured picking point ready for the arm, in the robot base frame.

    Only built from an OK PickResult; carries the frame it came from so that nothing
    from before a fault can be sent after it.
    """

    frame_seq: int
    t_capture_s: float
    xyz_base_mm: tuple[float, float, float]
    score: float
    flags: int = 0
    track_id: int | None = None       # the stem's track across frames, when tracked
    frames_fused: int = 1             # measurements the point rests on

    def __post_init__(self) -> None:
        _check(len(self.xyz_base_mm) == 3 and bool(np.all(np.isfinite(self.xyz_base_mm))),
               f"xyz_base_mm must be 3 finite values, got {self.xyz_base_mm}")
        _check(0.0 <= self.score <= 1.0, f"score must be in [0, 1], got {self.score}")

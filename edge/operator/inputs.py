"""What ``tomato-edge detect`` reads: photos with optional depth, their intrinsics, recordings.

Every input is checked before the model is loaded, so a typo in the last of fifty
paths costs seconds, not a run: the file is there, its kind is known from its
suffix, a photo decodes, its depth (when given) is a single-channel 16-bit image in
millimetres of the photo's own size, and the intrinsics fit the photo. Each refusal
is a :class:`InputError` (exit 64) naming the file and what to do.

A photo without depth gets an all-zero depth image (every pixel invalid), so the
picking path still finds the 2-D point and says that it has no depth. Without
``--intrinsics`` a photo is taken to come from the D455's colour stream
(:data:`edge.sim.camera_model.D455_COLOUR_1280x720`, scaled to the photo's size,
as the synthetic camera does).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import yaml

from edge.camera.playback import SUFFIXES as RECORDING_SUFFIXES
from edge.camera.synthetic import scaled_intrinsics
from edge.errors import UsageError
from edge.types import Frame, Intrinsics

logger = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff")
MAX_INTRINSICS_BYTES = 64 * 1024
_REQUIRED = ("fx", "fy", "cx", "cy", "width", "height")


class InputError(UsageError):
    """A path given to ``detect`` cannot be used as given."""


@dataclass(frozen=True)
class StillInput:
    """A photo and, optionally, its aligned depth image."""

    path: Path
    depth_path: Path | None


@dataclass(frozen=True)
class RecordingInput:
    """A librealsense recording; every frame is run."""

    path: Path


def _existing(path: str | Path, what: str) -> Path:
    p = Path(path)
    if not p.exists():
        raise InputError(f"{what} not found: {p}")
    if not p.is_file():
        raise InputError(f"{what} {p} is not a file")
    return p


def plan_inputs(paths: list[str], depths: list[str] | None) -> list[StillInput | RecordingInput]:
    """Sort the paths into photos (paired with ``depths`` in order) and recordings.

    Raises
    ------
    InputError
        A path is missing or of an unknown kind, or ``depths`` is given for
        recordings or in a number other than the photos'.
    """
    kinds = []
    for raw in paths:
        p = _existing(raw, "input")
        suffix = p.suffix.lower()
        if suffix in RECORDING_SUFFIXES:
            kinds.append(RecordingInput(p))
        elif suffix in IMAGE_SUFFIXES:
            kinds.append(p)
        else:
            raise InputError(f"{p}: not a photo ({', '.join(IMAGE_SUFFIXES)}) or a recording "
                             f"({', '.join(RECORDING_SUFFIXES)})")
    photos = [k for k in kinds if isinstance(k, Path)]
    if depths:
        if len(depths) != len(photos):
            raise InputError(f"{len(depths)} depth image(s) for {len(photos)} photo(s): give one --depth per photo, "
                             "in the same order (recordings carry their own depth)")
        pairs = dict(zip(photos, (_existing(d, "depth image") for d in depths), strict=True))
    else:
        pairs = dict.fromkeys(photos)
    return [StillInput(k, pairs[k]) if isinstance(k, Path) else k for k in kinds]


def read_colour(path: Path) -> np.ndarray:
    """The photo as BGR uint8 (H, W, 3); InputError when it does not decode."""
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise InputError(f"{path} cannot be read as an image (damaged, or not the format its suffix says)")
    return bgr


def read_depth(path: Path, shape: tuple[int, int], colour: Path) -> np.ndarray:
    """The depth image as uint16 millimetres (H, W), checked against the photo's size.

    Raises
    ------
    InputError
        Not decodable, not single-channel 16-bit, or another size than the photo.
    """
    depth = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if depth is None:
        raise InputError(f"depth image {path} cannot be read as an image")
    if depth.dtype != np.uint16 or depth.ndim != 2:
        channels = 1 if depth.ndim == 2 else depth.shape[2]
        raise InputError(f"depth image {path} is {depth.dtype} with {channels} channel(s); it must be a "
                         "single-channel 16-bit PNG in millimetres (0 = no depth), aligned to the colour image")
    if depth.shape != shape:
        raise InputError(f"depth image {path} is {depth.shape[1]}x{depth.shape[0]} but {colour} is "
                         f"{shape[1]}x{shape[0]}: the depth must be aligned to the colour image, pixel for pixel")
    return depth


def load_intrinsics(path: str | Path) -> Intrinsics:
    """Intrinsics from a small YAML: fx, fy, cx, cy, width, height, optional coeffs and model.

    ``coeffs`` are (k1, k2, p1, p2, k3) in librealsense's order; ``model`` is
    brown_conrady (the D455 colour stream, the default when coeffs are given),
    inverse_brown_conrady or none (the default without coeffs).

    Raises
    ------
    InputError
        Missing, not YAML, a key missing or unknown, or a value out of range.
    """
    p = _existing(path, "intrinsics file")
    text = p.read_bytes()[: MAX_INTRINSICS_BYTES + 1]
    if len(text) > MAX_INTRINSICS_BYTES:
        raise InputError(f"intrinsics file {p} is over {MAX_INTRINSICS_BYTES} bytes: not an intrinsics file")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise InputError(f"intrinsics file {p} is not valid YAML: {e}") from None
    if not isinstance(data, dict):
        raise InputError(f"intrinsics file {p} must be a mapping with {', '.join(_REQUIRED)}")
    missing = [k for k in _REQUIRED if k not in data]
    unknown = sorted(set(data) - {*_REQUIRED, "coeffs", "model"})
    if missing or unknown:
        raise InputError(f"intrinsics file {p}: " + "; ".join(
            ([f"missing {', '.join(missing)}"] if missing else []) + ([f"unknown {', '.join(unknown)}"] if unknown else [])))
    coeffs = data.get("coeffs") or [0.0] * 5
    model = data.get("model") or ("brown_conrady" if data.get("coeffs") else "none")
    try:
        return Intrinsics(width_px=int(data["width"]), height_px=int(data["height"]), fx_px=float(data["fx"]),
                          fy_px=float(data["fy"]), cx_px=float(data["cx"]), cy_px=float(data["cy"]),
                          coeffs=tuple(float(c) for c in coeffs), model=str(model))
    except (TypeError, ValueError) as e:
        raise InputError(f"intrinsics file {p}: {e}") from None


def intrinsics_for(path: Path, shape: tuple[int, int], given: Intrinsics | None) -> Intrinsics:
    """The given intrinsics if they fit the photo's size, else the D455 default scaled to it."""
    h, w = shape
    if given is None:
        return scaled_intrinsics(w, h)
    if (given.width_px, given.height_px) != (w, h):
        raise InputError(f"the intrinsics are for {given.width_px}x{given.height_px} but {path} is {w}x{h}; "
                         "give the intrinsics of the stream the photo was taken with")
    return given


def check_still(item: StillInput, given: Intrinsics | None) -> None:
    """Decode a photo and its depth once and check them, so a bad one fails before any work."""
    bgr = read_colour(item.path)
    if item.depth_path is not None:
        read_depth(item.depth_path, bgr.shape[:2], item.path)
    intrinsics_for(item.path, bgr.shape[:2], given)


def still_frame(item: StillInput, seq: int, given: Intrinsics | None) -> Frame:
    """The photo as a :class:`Frame`: its depth, or all zeros (no valid depth) without one."""
    bgr = read_colour(item.path)
    shape = bgr.shape[:2]
    depth = (read_depth(item.depth_path, shape, item.path) if item.depth_path is not None
             else np.zeros(shape, np.uint16))
    return Frame(seq=seq, t_capture_s=0.0, bgr=bgr, depth_mm=depth, intrinsics=intrinsics_for(item.path, shape, given))

"""What the picking path's two learned models share: the box patch and the checked ONNX file.

Both the stem ranker (:mod:`edge.picking.ranker`) and the stem map
(:mod:`edge.picking.stem_map`) look at the detection box resampled to ``PATCH_PX``
square:

* its CIE L*a*b* less the box's mean, divided by ``LAB_SCALE`` (so a model sees
  colour differences within the box, not absolute colour);
* where its depth is valid (inside ``picking.depth_window_mm``, so a model is
  retrained when the window changes);
* its valid depth less the box's median valid depth, divided by ``DEPTH_SCALE_MM``
  and clipped to +-``DEPTH_CLIP`` (0 where invalid), so a model sees what is in
  front of what, not how far the plant is.

Every channel is area-averaged (``cv2.INTER_AREA``). Each model ships as an ONNX
file with a JSON card beside it (``<model>.card.json``) that records its features'
version and the file's sha256. The fields the runtime reads are sealed by the
card's ``fields_sha256``, the detector card's mechanism
(:func:`edge.artefacts.write_card`, :func:`edge.artefacts.check_seal`), so an
edited card is refused rather than obeyed. :func:`open_checked` refuses a file its
card does not describe and runs it in ONNX Runtime on one thread.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import ClassVar, Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from edge.artefacts import card_path, check_seal, open_onnx_session, sha256_of, shipped_artefact
from edge.errors import ModelConfigError, short_repr, validation_summary

PATCH_PX = 24
LAB_SCALE = 32.0
DEPTH_SCALE_MM = 50.0
DEPTH_CLIP = 3.0


class LearnedCard(BaseModel):
    """What travels with a learned model of the picking path, beside it as ``<model>.card.json``."""

    model_config = ConfigDict(extra="forbid")

    #: Fields the runtime never reads; editing them by hand is allowed. The
    #: others (and a subclass's own fields) are under ``fields_sha256``.
    DESCRIPTIVE_FIELDS: ClassVar[frozenset[str]] = frozenset(
        {"name", "training_data", "training_command", "metrics", "notes"})

    name: str = Field(description="Model name.")
    format: Literal["onnx"] = Field("onnx", description="Artefact format.")
    features_version: int = Field(description="Version of the inputs the model was trained on.")
    patch_px: int = Field(gt=0, description="Side of the square patch each box is resampled to.")
    sha256: str = Field(description="sha256 of the .onnx file.")
    training_data: str = Field("", description="Where the training data came from.")
    training_command: str = Field("", description="The command that trained the model.")
    metrics: dict[str, float] = Field(default_factory=dict, description="Validation figures.")
    notes: str = Field("", description="Anything a user of the model must know.")
    fields_sha256: str = Field("", description="sha256 of the sealed fields (every field the runtime reads, "
                                               "sha256 included) as canonical JSON; stamped by write_card.")


def box_colour(roi_bgr: np.ndarray, box: tuple[int, int, int, int]) -> np.ndarray:
    """(3, PATCH_PX, PATCH_PX) float32: the box's Lab less its mean, over ``LAB_SCALE``."""
    c0, r0, c1, r1 = box
    lab = cv2.cvtColor(np.ascontiguousarray(roi_bgr[r0:r1, c0:c1]), cv2.COLOR_BGR2Lab).astype(np.float32)
    lab -= np.asarray(cv2.mean(lab)[:3], np.float32)       # cv2.mean: far cheaper than NumPy's mean here
    lab /= LAB_SCALE
    return cv2.resize(lab, (PATCH_PX, PATCH_PX), interpolation=cv2.INTER_AREA).transpose(2, 0, 1)


def box_depth(depth_box_mm: np.ndarray, window_mm: tuple[float, float]) -> np.ndarray:
    """(2, PATCH_PX, PATCH_PX) float32: where the box's depth is valid, and its depth against the median."""
    # On the integer depths, and masked after: cheaper than float depths indexed twice.
    valid = (depth_box_mm >= window_mm[0]) & (depth_box_mm <= window_mm[1])
    if valid.any():
        rel = depth_box_mm.astype(np.float32)
        rel -= np.float32(np.median(depth_box_mm[valid]))
        rel /= np.float32(DEPTH_SCALE_MM)
        np.clip(rel, -DEPTH_CLIP, DEPTH_CLIP, out=rel)
        rel[~valid] = 0.0
    else:
        rel = np.zeros(depth_box_mm.shape, np.float32)
    size = (PATCH_PX, PATCH_PX)
    return np.stack([cv2.resize(valid.astype(np.float32), size, interpolation=cv2.INTER_AREA),
                     cv2.resize(rel, size, interpolation=cv2.INTER_AREA)])


def box_channels(roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int],
                 window_mm: tuple[float, float]) -> np.ndarray:
    """(5, PATCH_PX, PATCH_PX) float32: :func:`box_colour` then :func:`box_depth` of the box.

    Raises
    ------
    ValueError
        As :func:`check_box_inputs`.
    """
    check_box_inputs(roi_bgr, depth_roi_mm, box)
    c0, r0, c1, r1 = box
    return np.concatenate([box_colour(roi_bgr, box), box_depth(depth_roi_mm[r0:r1, c0:c1], window_mm)])


def model_path(setting: str | None, shipped_name: str, *, make_hint: str) -> Path | None:
    """The model file a setting names: "shipped" (``models/<shipped_name>``), a path, or None (off).

    Raises
    ------
    ModelConfigError
        "shipped" and the shipped file is not there; ``make_hint`` says what to do.
    """
    if setting is None:
        return None
    if setting == "shipped":
        return shipped_artefact(shipped_name, how_to_make=make_hint)
    return Path(setting)


def check_box_inputs(roi_bgr: np.ndarray, depth_roi_mm: np.ndarray, box: tuple[int, int, int, int]) -> None:
    """Raise ValueError unless the depth is the ROI's size and the box a non-empty part of it."""
    if depth_roi_mm.shape != roi_bgr.shape[:2]:
        raise ValueError(f"depth {depth_roi_mm.shape} must be the ROI's size {roi_bgr.shape[:2]}")
    c0, r0, c1, r1 = box
    h, w = roi_bgr.shape[:2]
    if not (0 <= c0 < c1 <= w and 0 <= r0 < r1 <= h):
        raise ValueError(f"box {box} must be a non-empty part of the {w}x{h} ROI")


def open_checked(path: Path, card_model: type[LearnedCard], *, what: str, features_version: int,
                 input_names: list[str], make_hint: str):
    """Load ``path`` and its card, check them against each other and this code, open it in ONNX Runtime.

    Returns ``(card, session)``.

    Raises
    ------
    ModelConfigError
        The file or its card is missing or unreadable, the card is of another kind
        of model, the hash disagrees with the card, a sealed field of the card was
        edited, the card's features are not this code's, or the graph's inputs are
        not ``input_names``: the setting that names the model is to fix.
    ModelError
        ONNX Runtime cannot load the file.
    """
    if not path.is_file():
        raise ModelConfigError(f"{what} {path} does not exist ({make_hint})")
    cpath = card_path(path)
    try:
        raw = json.loads(cpath.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ModelConfigError(f"{what} {path} has no card {cpath.name}") from None
    except (OSError, ValueError) as e:
        raise ModelConfigError(f"{what} card {cpath} is unreadable: {short_repr(str(e), 200)}") from None
    try:
        card = card_model.model_validate(raw)
    except ValidationError as e:
        # One line: a card of another kind (the detector's) fails on a dozen fields.
        raise ModelConfigError(f"{what} card {cpath} is invalid: {validation_summary(e)}") from None
    if sha256_of(path) != card.sha256:
        raise ModelConfigError(f"{what} {path} does not match its card's sha256 (file changed or corrupt)")
    check_seal(card, cpath, what=what, again=make_hint)
    if card.features_version != features_version or card.patch_px != PATCH_PX:
        raise ModelConfigError(f"{what} {path} was trained on features v{card.features_version} at {card.patch_px} px; "
                               f"this code makes v{features_version} at {PATCH_PX} px ({make_hint})")
    session = open_onnx_session(path, what=what)
    names = [i.name for i in session.get_inputs()]
    if names != input_names:
        raise ModelConfigError(f"{what} {path} has inputs {names}, expected {input_names}")
    return card, session

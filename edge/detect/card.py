"""Model card: the JSON that travels with every model artefact.

The runtime trusts nothing about a model but its card, and the card only as far as
the artefact's sha256 agrees with it. Cards live beside the artefact as
``<artefact>.card.json`` (for OpenVINO IR the hash covers the .xml and the .bin).

Every field the runtime reads (input size, classes, padding, strides, ...) is
covered by a second hash, ``fields_sha256``, that :func:`write_card` stamps and
:func:`load_card` checks, so a card edited by hand is refused instead of changing
what the detector does. The descriptive fields (a card class's
``DESCRIPTIVE_FIELDS``) stay free to edit. The seal knows nothing of the detector
beyond that class attribute: the picking path's learned models
(:mod:`edge.picking.learned`) seal their cards with the same :func:`write_card` and
:func:`check_seal`.
"""

from __future__ import annotations

import json
import logging
import math
from pathlib import Path
from typing import ClassVar, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from edge.artefacts import (  # noqa: F401 - re-exported: the detector's card API in one place
    CARD_SUFFIX,
    artefact_files,
    card_path,
    check_seal,
    fields_sha256,
    sealed_fields,
    sha256_of,
    write_card,
)
from edge.detect.preprocess import input_hw
from edge.errors import ModelConfigError, ModelError, short_repr, validation_summary

logger = logging.getLogger(__name__)

__all__ = ["CARD_SUFFIX", "DESCRIPTIVE_FIELDS", "SEALED_FIELDS", "ModelCard", "artefact_files", "card_path",
           "check_card_against_config", "check_card_against_io", "check_seal", "expected_anchors",
           "fields_sha256", "load_card", "make_card", "sealed_fields", "sha256_of", "write_card"]


class ModelCard(BaseModel):
    """The detector's card, beside its artefact as ``<artefact>.card.json``."""

    model_config = ConfigDict(extra="forbid", protected_namespaces=())

    #: Fields the runtime never reads; editing them by hand is allowed.
    DESCRIPTIVE_FIELDS: ClassVar[frozenset[str]] = frozenset(
        {"name", "arch", "training_data", "training_command", "metrics", "notes"})

    name: str = Field(description="Model name, e.g. fastmlca-n.")
    arch: str = Field(description="Architecture the weights belong to.")
    format: Literal["onnx", "openvino"] = Field(description="Artefact format.")
    precision: Literal["fp32", "fp16", "int8"] = Field(description="Numeric precision of the artefact.")
    imgsz: int = Field(gt=0, description="Network input size in pixels (letterboxed): the side of a square "
                                         "input, or the longest side of the input_hw rectangle.")
    input_hw: tuple[int, int] | None = Field(
        None, description="Network input (height, width) in pixels when it is not the imgsz square: a rectangle "
                          "of the camera's aspect, so that no computation goes to padding; its longest side is "
                          "imgsz. Unset: imgsz x imgsz.")
    input_layout: Literal["NCHW"] = Field("NCHW", description="Input tensor layout.")
    input_dtype: Literal["float32"] = Field("float32", description="Input tensor dtype.")
    colour_order: Literal["RGB"] = Field("RGB", description="Channel order the network expects (frames arrive BGR).")
    normalisation: str = Field("x/255", description="Pixel normalisation applied before the network.")
    letterbox_pad_value: int = Field(114, description="Grey level of letterbox padding.")
    class_names: list[str] = Field(description="Class names by id.")
    strides: list[int] = Field(description="Detection strides of the head.")
    output_layout: str = Field("(1, 4+nc, anchors) xywh in input pixels, class scores after sigmoid",
                               description="How to read the raw output.")
    sha256: str = Field(description="sha256 of the artefact (.onnx, or .xml followed by .bin).")
    training_data: str = Field("", description="Where the training data came from.")
    training_command: str = Field("", description="The command that trained the weights.")
    metrics: dict[str, float] = Field(default_factory=dict, description="Validation metrics of this artefact.")
    notes: str = Field("", description="Anything a user of the model must know.")
    fields_sha256: str = Field("", description="sha256 of the sealed fields (every field the runtime reads, "
                                               "sha256 included) as canonical JSON; stamped by write_card.")

    @model_validator(mode="after")
    def _input_rectangle(self) -> ModelCard:
        if self.input_hw is not None:
            h, w = self.input_hw
            if h <= 0 or w <= 0 or max(h, w) != self.imgsz:
                raise ValueError(f"input_hw {list(self.input_hw)} must be positive with its longest side "
                                 f"equal to imgsz {self.imgsz}")
        return self

    @property
    def network_hw(self) -> tuple[int, int]:
        """The network input's (height, width) in pixels: ``input_hw``, or the imgsz square."""
        return tuple(self.input_hw) if self.input_hw is not None else (self.imgsz, self.imgsz)

    def describe_input(self) -> str:
        """The input size as people read it: "640" for a square, "800x480" (width x height) otherwise."""
        return describe_input(self.imgsz, self.input_hw)


def describe_input(imgsz, input_hw=None) -> str:
    """A card's network input as people read it, from its ``imgsz`` and ``input_hw`` fields (also a
    recorded card's raw values): "640" for a square, "800x480" (width x height) for a rectangle.

    Examples
    --------
    >>> describe_input(640), describe_input(800, [480, 800])
    ('640', '800x480')
    """
    if input_hw is None or input_hw[0] == input_hw[1]:
        return str(imgsz)
    return f"{input_hw[1]}x{input_hw[0]}"


#: The detector card's descriptive fields, free to edit.
DESCRIPTIVE_FIELDS = ModelCard.DESCRIPTIVE_FIELDS
#: Fields under the detector card's ``fields_sha256``: all the others.
SEALED_FIELDS = sealed_fields(ModelCard)


def load_card(artefact: str | Path, *, verify_hash: bool = True) -> ModelCard:
    """Read the card beside ``artefact`` and check the artefact and the card against it.

    Parameters
    ----------
    artefact : path
    verify_hash : bool
        Check the artefact's sha256 and the card's ``fields_sha256``; only a tool
        that rewrites the card skips them.

    Raises
    ------
    ModelConfigError
        The artefact or card is missing, unreadable or invalid, the artefact's
        sha256 differs, or a sealed field was edited after the card was written.
    """
    artefact = Path(artefact)
    if not artefact.is_file():
        raise ModelConfigError(f"model file not found: {artefact}")
    cpath = card_path(artefact)
    card = _read_card(cpath)
    expected_format = "openvino" if artefact.suffix == ".xml" else "onnx"
    if card.format != expected_format:
        raise ModelConfigError(f"model card {cpath} says format {card.format!r} but the artefact is "
                               f"{expected_format}")
    if verify_hash:
        actual = sha256_of(artefact)
        if actual != card.sha256:
            raise ModelConfigError(f"model file {artefact} does not match its card: sha256 {actual[:12]}... "
                                   f"!= card {card.sha256[:12]}... (corrupt, truncated or replaced)")
        check_seal(card, cpath, what="model", again="write it again with the command that made the artefact "
                                                   "(tomato-edge model export / quantise)")
    return card


def _read_card(cpath: Path) -> ModelCard:
    try:
        raw = json.loads(cpath.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ModelConfigError(f"model card not found: {cpath} (every artefact ships with its card)") from None
    except (OSError, ValueError) as e:
        raise ModelConfigError(f"model card {cpath} is unreadable: {short_repr(str(e), 200)}") from None
    try:
        return ModelCard.model_validate(raw)
    except ValidationError as e:
        raise ModelConfigError(f"model card {cpath} is invalid: {validation_summary(e)}") from None


def make_card(artefact: str | Path, *, name: str, arch: str, precision: str, imgsz: int,
              class_names: list[str], strides: list[int], input_hw: tuple[int, int] | None = None,
              **fields) -> ModelCard:
    """Build the card of an exported artefact: format from its suffix, sha256 from its bytes.

    Parameters
    ----------
    artefact : path
        The .onnx file or the OpenVINO .xml (its .bin beside it).
    name, arch, precision, imgsz, class_names, strides, input_hw
        The :class:`ModelCard` fields of the same names; an ``input_hw`` that is
        square is stored as unset.
    **fields
        Any other :class:`ModelCard` field (training_data, metrics, notes, ...).

    Returns
    -------
    ModelCard
        Not written yet; pass it to :func:`write_card`.
    """
    artefact = Path(artefact)
    fmt = "openvino" if artefact.suffix == ".xml" else "onnx"
    if input_hw is not None and input_hw[0] == input_hw[1]:
        input_hw = None
    try:
        return ModelCard(name=name, arch=arch, format=fmt, precision=precision, imgsz=imgsz, input_hw=input_hw,
                         class_names=list(class_names), strides=list(strides),
                         sha256=sha256_of(artefact), **fields)
    except ValidationError as e:
        raise ModelError(f"cannot make a card for {artefact}: {validation_summary(e)}") from None


def expected_anchors(size: int | tuple[int, int], strides: list[int]) -> int:
    """Anchors of a YOLOv8 head at input ``size``: one per cell of each stride's grid.

    ``size`` is a square's side or a (height, width). Each stride-2 convolution
    rounds up, so a level has ``ceil(side / stride)`` cells along each side.

    Examples
    --------
    >>> expected_anchors(640, [8, 16, 32])
    8400
    >>> expected_anchors((480, 800), [8, 16, 32])
    7875
    """
    h, w = input_hw(size)
    return sum(math.ceil(h / s) * math.ceil(w / s) for s in strides)


def check_card_against_config(card: ModelCard, config, *, source: str | Path) -> None:
    """Refuse a card that does not say what the config asks for.

    Parameters
    ----------
    card : ModelCard
    config : DetectorConfig
        Its ``imgsz`` and ``class_names``, when set, must equal the card's.
    source : path
        The artefact, named in the error.

    Raises
    ------
    ModelConfigError
        The config's detector.imgsz or detector.class_names is not the card's.
    """
    if config.imgsz is not None and config.imgsz != card.imgsz:
        raise ModelConfigError(f"model {source} has input size {card.imgsz} (card) but the config "
                         f"asks for detector.imgsz={config.imgsz}")
    if config.class_names is not None and list(config.class_names) != card.class_names:
        raise ModelConfigError(f"model {source} has classes {card.class_names} (card) but the config "
                         f"asks for detector.class_names={list(config.class_names)}")


def check_card_against_io(card: ModelCard, input_shape: tuple, output_shape: tuple | None, *,
                          source: str | Path) -> None:
    """Refuse an artefact whose tensors disagree with its card.

    Parameters
    ----------
    card : ModelCard
    input_shape : tuple
        The artefact's input shape; a dimension that is not an int >= 0 is dynamic
        and accepted as anything.
    output_shape : tuple or None
        The artefact's output shape, same convention; None when the runtime can
        only tell after a first inference.
    source : path
        The artefact, named in the error.

    Raises
    ------
    ModelError
        Input not (1, 3, H, W) NCHW with (H, W) = card.network_hw, or output not
        (1, 4 + nc, anchors) with nc = len(card.class_names) and anchors
        consistent with card.network_hw and card.strides.
    """
    def known(d):
        return isinstance(d, int) and d >= 0

    ins = tuple(input_shape)
    if len(ins) != 4:
        raise ModelError(f"model {source} has a {len(ins)}-D input {ins}; the card says {card.input_layout} (4-D)")
    if known(ins[1]) and ins[1] != 3:
        raise ModelError(f"model {source} input {ins} is not {card.input_layout} with 3 channels "
                         f"(a channels-last export?)")
    for axis, d, want in zip(("height", "width"), ins[2:], card.network_hw, strict=True):
        if known(d) and d != want:
            raise ModelError(f"model {source} input {axis} is {d} but its card says {want} "
                             f"(input {card.describe_input()})")
    if output_shape is None:
        return
    outs = tuple(output_shape)
    nc = len(card.class_names)
    if len(outs) != 3:
        raise ModelError(f"model {source} output {outs} is not (1, 4+nc, anchors): not an exported "
                         f"YOLOv8 detection head")
    if known(outs[1]) and outs[1] != 4 + nc:
        raise ModelError(f"model {source} output has {outs[1]} rows, i.e. {outs[1] - 4} classes, but its "
                         f"card lists {nc}: {card.class_names}")
    anchors = expected_anchors(card.network_hw, card.strides)
    if known(outs[2]) and outs[2] != anchors:
        raise ModelError(f"model {source} output has {outs[2]} anchors but input {card.describe_input()} with strides "
                         f"{card.strides} gives {anchors} (card and model disagree)")

"""What every model artefact shares, below the stages that load one.

A model reaches the runtime as a file (ONNX, or OpenVINO IR as an ``.xml`` with its
``.bin``) and a JSON card beside it, ``<artefact>.card.json``, that records the
file's sha256. The detector (:mod:`edge.detect`) and the picking path's learned
models (:mod:`edge.picking.learned`) both find, hash and open artefacts, so those
pieces live here, below both, and neither stage imports the other.

The shipped artefacts are in the repository's ``models/`` folder, installed as the
package ``tomato_edge_models`` (a generic name such as ``models`` must not land in
site-packages as it is).
"""

from __future__ import annotations

import hashlib
import importlib.resources
import json
import logging
from pathlib import Path

from pydantic import BaseModel

from edge.errors import ModelConfigError, ModelError

logger = logging.getLogger(__name__)

CARD_SUFFIX = ".card.json"
SHIPPED_PACKAGE = "tomato_edge_models"


def artefact_files(path: str | Path) -> list[Path]:
    """The files whose bytes an artefact's hash covers: the ``.xml`` and ``.bin`` of IR, else the file.

    Examples
    --------
    >>> [p.name for p in artefact_files("m.xml")]
    ['m.xml', 'm.bin']
    """
    path = Path(path)
    if path.suffix == ".xml":
        return [path, path.with_suffix(".bin")]
    return [path]


def sha256_of(path: str | Path) -> str:
    """Hex sha256 of an artefact's bytes (:func:`artefact_files`, in order).

    Raises
    ------
    ModelConfigError
        A file cannot be read.
    """
    h = hashlib.sha256()
    for f in artefact_files(path):
        try:
            with open(f, "rb") as fh:
                for chunk in iter(lambda: fh.read(1 << 20), b""):
                    h.update(chunk)
        except OSError as e:
            raise ModelConfigError(f"cannot read model file {f}: {e.strerror}") from None
    return h.hexdigest()


def card_path(artefact: str | Path) -> Path:
    """The card beside an artefact: its name with the suffix replaced by ``.card.json``.

    Examples
    --------
    >>> card_path("models/stem_map.onnx").as_posix()
    'models/stem_map.card.json'
    """
    artefact = Path(artefact)
    return artefact.with_name(artefact.stem + CARD_SUFFIX)


def shipped_models_dir() -> Path:
    """The folder of the installed ``tomato_edge_models`` package.

    Raises
    ------
    ModelConfigError
        The package is not installed.
    """
    try:
        root = importlib.resources.files(SHIPPED_PACKAGE)
    except ModuleNotFoundError:
        raise ModelConfigError(f"the shipped models package {SHIPPED_PACKAGE!r} is not installed "
                         f"(install tomato-edge from a checkout, or name a model file)") from None
    return Path(str(root))


def shipped_artefact(filename: str, *, how_to_make: str) -> Path:
    """Path of the shipped artefact ``filename``, which must exist.

    Parameters
    ----------
    filename : str
        File name inside the shipped models folder.
    how_to_make : str
        What the error tells a user to do when the file is not there.

    Raises
    ------
    ModelConfigError
        The file is not there.
    """
    path = shipped_models_dir() / filename
    if not path.is_file():
        raise ModelConfigError(f"no shipped model {filename} in {path.parent}: {how_to_make}")
    return path


def open_onnx_session(path: str | Path, *, what: str):
    """An ONNX Runtime session on one thread, sequential, CPU provider.

    The picking path's models are small and run once per box inside the main loop,
    which shares the cores with the detector: one thread each keeps them from
    competing.

    Raises
    ------
    ModelError
        ONNX Runtime cannot load the file.
    """
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    try:
        return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
    except Exception as e:   # ORT raises its own exception types for bad graphs
        raise ModelError(f"{what} {path} cannot be loaded by ONNX Runtime: {e}") from None


# -- cards sealed over the fields the runtime reads ------------------------------------
def sealed_fields(card_model: type[BaseModel]) -> tuple[str, ...]:
    """The fields of a card class under its ``fields_sha256``: all but its ``DESCRIPTIVE_FIELDS``.

    Parameters
    ----------
    card_model : type
        A pydantic card class with a ``fields_sha256`` field and a
        ``DESCRIPTIVE_FIELDS`` class attribute.

    Returns
    -------
    tuple of str
        In the class's field order; ``fields_sha256`` itself is never among them.
    """
    free = card_model.DESCRIPTIVE_FIELDS | {"fields_sha256"}
    return tuple(f for f in card_model.model_fields if f not in free)


def fields_sha256(card: BaseModel) -> str:
    """sha256 of the card's :func:`sealed_fields` as canonical JSON (sorted keys, no spaces).

    A sealed field that is unset (None) is left out, so that an optional field added
    to a card class later leaves the seal of every card written before it as it was.
    """
    sealed = card.model_dump(include=set(sealed_fields(type(card))), exclude_none=True)
    text = json.dumps(sealed, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode("ascii")).hexdigest()


def write_card(artefact: str | Path, card: BaseModel) -> Path:
    """Write ``card`` beside ``artefact``, stamped with its :func:`fields_sha256`; the card's path.

    ``card`` is a :class:`ModelCard` or any card class :func:`sealed_fields` accepts.
    """
    path = card_path(artefact)
    sealed = card.model_copy(update={"fields_sha256": fields_sha256(card)})
    path.write_text(json.dumps(sealed.model_dump(), indent=2) + "\n", encoding="utf-8")
    return path


def check_seal(card: BaseModel, cpath: Path, *, what: str, again: str) -> None:
    """Refuse a card whose sealed fields are not the ones :func:`write_card` stamped.

    Parameters
    ----------
    card : BaseModel
        A card read from ``cpath``.
    cpath : path
        The card file, named in the error.
    what : str
        What the card describes ("model", "stem map", ...), first word of the error.
    again : str
        How to write the card again, the end of the error.

    Raises
    ------
    ModelConfigError
        The card has no ``fields_sha256``, or a sealed field was edited after it
        was written.
    """
    if not card.fields_sha256:
        raise ModelConfigError(f"{what} card {cpath} has no fields_sha256 (written before the fields the "
                               f"runtime reads were sealed); {again}")
    if card.fields_sha256 != fields_sha256(card):
        raise ModelConfigError(f"{what} card {cpath} was edited after it was written: its fields_sha256 does "
                               f"not cover the values of {', '.join(sealed_fields(type(card)))} as they are "
                               f"now; {again}")

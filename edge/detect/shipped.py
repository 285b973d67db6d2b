"""Where the detector's shipped default models live.

They ship in the repository's ``models/`` folder, installed as the package
``tomato_edge_models`` (:func:`edge.artefacts.shipped_models_dir`). Each backend
names its default file per precision.
"""

from __future__ import annotations

import logging
from pathlib import Path

from edge.artefacts import shipped_artefact, shipped_models_dir
from edge.errors import ModelConfigError

logger = logging.getLogger(__name__)

__all__ = ["resolve_model_path", "shipped_model_path", "shipped_models_dir"]

_HOW_TO_MAKE = (
    "train and export one (pip install \"tomato-edge[train]\"; tomato-edge model train; "
    "tomato-edge model export; tomato-edge model quantise) and put it there with its card, "
    "or set detector.model_path to an exported .onnx or .xml")


def shipped_model_path(filename: str) -> Path:
    """Path of the shipped detector artefact ``filename``, which must exist.

    Raises
    ------
    ModelConfigError
        The file is not there; the message says how to make one.
    """
    return shipped_artefact(filename, how_to_make=_HOW_TO_MAKE)


def resolve_model_path(config, default_models: dict[str, str]) -> Path:
    """The artefact a config asks for: ``model_path``, else the backend's shipped default.

    Parameters
    ----------
    config : DetectorConfig
    default_models : dict
        Precision ("int8", "fp32") -> file name in the shipped models folder.

    Raises
    ------
    ModelConfigError
        No such file, or no shipped default for the precision.
    """
    if config.model_path is not None:
        path = Path(config.model_path).expanduser()
        if not path.is_file():
            raise ModelConfigError(f"model file not found: {path} (detector.model_path)")
        return path
    try:
        filename = default_models[config.precision]
    except KeyError:
        raise ModelConfigError(f"backend {config.backend!r} ships no {config.precision} model; "
                         f"set detector.model_path") from None
    return shipped_model_path(filename)

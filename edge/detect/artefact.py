"""Cheap checks of a model file before a runtime parses it.

A runtime handed a damaged file may fail with an unhelpful message, or read past
the end of a truncated weights file. These checks refuse such files up front with
a :class:`ModelError` that names the file; the runtime's own load errors are
wrapped by each backend as well. They run after the card's hash matched, so a
damaged file here is a model that passed its card (exit status 65), while a file
of a kind no backend reads is a config error.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from pathlib import Path

from edge.errors import ModelConfigError, ModelError

logger = logging.getLogger(__name__)

# An ONNX ModelProto is serialised in field order, so it opens with field 1
# (ir_version) as a varint: tag byte (1 << 3) | 0.
_ONNX_FIRST_BYTE = b"\x08"
_MIN_ONNX_BYTES = 64


def check_onnx_file(path: str | Path) -> None:
    """Refuse a file that cannot be an ONNX model.

    Raises
    ------
    ModelError
        Missing, empty, too short, or not starting like an ONNX protobuf.
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        with open(path, "rb") as fh:
            head = fh.read(1)
    except OSError as e:
        raise ModelError(f"cannot read model file {path}: {e.strerror}") from None
    if size < _MIN_ONNX_BYTES:
        raise ModelError(f"model file {path} is {size} bytes: empty or truncated")
    if head != _ONNX_FIRST_BYTE:
        raise ModelError(f"model file {path} is not an ONNX model (bad header {head!r}): corrupt or "
                         f"not an .onnx file")


def check_ir_files(xml_path: str | Path) -> None:
    """Refuse an OpenVINO IR whose .xml is broken or whose .bin is too short.

    Raises
    ------
    ModelError
        The .xml is not well-formed IR, the .bin is missing, or the .bin is shorter
        than the weights the .xml refers to (truncated).
    """
    xml_path = Path(xml_path)
    bin_path = xml_path.with_suffix(".bin")
    try:
        root = ET.parse(xml_path).getroot()
    except ET.ParseError as e:
        raise ModelError(f"model file {xml_path} is not valid XML ({e}): corrupt or truncated") from None
    except OSError as e:
        raise ModelError(f"cannot read model file {xml_path}: {e.strerror}") from None
    if root.tag != "net":
        raise ModelError(f"model file {xml_path} is not OpenVINO IR (root element <{root.tag}>, not <net>)")
    need = 0
    for data in root.iter("data"):
        offset, size = data.get("offset"), data.get("size")
        if offset is None or size is None:
            continue
        try:
            need = max(need, int(offset) + int(size))
        except ValueError:
            raise ModelError(f"model file {xml_path} has a weights reference offset={offset!r} "
                             f"size={size!r} that is not a number: corrupt") from None
    try:
        have = bin_path.stat().st_size
    except FileNotFoundError:
        raise ModelError(f"weights file {bin_path} of {xml_path.name} not found") from None
    except OSError as e:
        raise ModelError(f"cannot read weights file {bin_path}: {e.strerror}") from None
    if have < need:
        raise ModelError(f"weights file {bin_path} is {have} bytes but {xml_path.name} needs {need}: truncated")


def check_model_file(path: str | Path) -> None:
    """Run the check that fits the file's suffix (.onnx or .xml).

    Raises
    ------
    ModelConfigError
        Unknown suffix: the config names a file no backend reads.
    ModelError
        The file fails its check.
    """
    path = Path(path)
    if path.suffix == ".xml":
        check_ir_files(path)
    elif path.suffix == ".onnx":
        check_onnx_file(path)
    else:
        raise ModelConfigError(f"model file {path} is neither .onnx nor OpenVINO .xml")


def runtime_message(error: BaseException, limit: int = 300) -> str:
    """A runtime's exception as one short line: its class and first words.

    Runtime messages can run over many lines of C++ source locations; a log line and
    a ModelError need the gist.
    """
    text = " ".join(str(error).split())
    if len(text) > limit:
        text = text[:limit] + "..."
    return f"{type(error).__name__}: {text}"

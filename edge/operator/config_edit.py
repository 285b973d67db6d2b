"""Write ``geometry.T_base_cam`` into a config file and leave the rest of it as it was.

A config is edited by hand and carries comments; loading and dumping the YAML would
lose them and reorder keys. So the edit is made on the text: PyYAML's composer gives
the position of every node, the characters of the old ``T_base_cam`` entry are
replaced (or a new entry, or a new ``geometry`` section, is inserted), and nothing
else in the file is touched.

Block collections' end marks run on over the comments and blank lines after them,
so a node's end is taken from its last scalar or flow collection instead. The new
text is then loaded with :func:`edge.config.load_config`, the one loader, and must
give the new matrix and exactly the old values everywhere else before it replaces
the file, atomically (a temporary file in the same folder, fsync, ``os.replace``).
"""

from __future__ import annotations

import logging
import os
import tempfile
from pathlib import Path

import numpy as np
import yaml

from edge.config import AppConfig, load_config, read_config_text
from edge.errors import ConfigError

logger = logging.getLogger(__name__)

_KEY = "T_base_cam"
_SECTION = "geometry"
_INDENT = 2


def _number(x: float) -> str:
    text = f"{float(x):.10g}"
    return "0" if text == "-0" else text


def matrix_rows(T: np.ndarray) -> list[str]:
    """The four rows of ``T`` as YAML flow sequences: ``[r00, r01, r02, t0]``."""
    return ["[" + ", ".join(_number(x) for x in row) + "]" for row in np.asarray(T, dtype=np.float64)]


def _block_entry(T: np.ndarray, column: int) -> str:
    pad = " " * (column + _INDENT)
    return f"{_KEY}:\n" + "\n".join(f"{pad}- {row}" for row in matrix_rows(T))


def _flow_entry(T: np.ndarray) -> str:
    return f"{_KEY}: [" + ", ".join(matrix_rows(T)) + "]"


def _end(node: yaml.Node) -> int:
    """Index just after the node's own text (a block collection's end is its last child's)."""
    if isinstance(node, yaml.ScalarNode) or node.flow_style or not node.value:
        return node.end_mark.index
    last = node.value[-1]
    return _end(last[1] if isinstance(node, yaml.MappingNode) else last)


def _find(mapping: yaml.MappingNode, key: str):
    for k, v in mapping.value:
        if isinstance(k, yaml.ScalarNode) and k.value == key:
            return k, v
    return None


def _splice(text: str, start: int, end: int, new: str) -> str:
    return text[:start] + new + text[end:]


def set_T_base_cam(text: str, T: np.ndarray) -> str:  # noqa: N802 - the field's name
    """``text`` with ``geometry.T_base_cam`` set to ``T``, everything else unchanged.

    Parameters
    ----------
    text : str
        A config document (a mapping of sections, or empty).
    T : (4, 4) array_like

    Returns
    -------
    str

    Raises
    ------
    ConfigError
        The document is not a mapping, or ``geometry`` is neither a mapping nor empty.

    Examples
    --------
    >>> print(set_T_base_cam("link:\\n  protocol: none  # bench\\n", np.eye(4)), end="")
    link:
      protocol: none  # bench
    geometry:
      T_base_cam:
        - [1, 0, 0, 0]
        - [0, 1, 0, 0]
        - [0, 0, 1, 0]
        - [0, 0, 0, 1]
    """
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as e:
        raise ConfigError(f"the config is not valid YAML: {e}") from None
    if root is None or (isinstance(root, yaml.ScalarNode) and root.value == ""):
        return _append_section(text, T)
    if not isinstance(root, yaml.MappingNode):
        raise ConfigError("the config is not a mapping of sections; cannot add geometry.T_base_cam to it")
    found = _find(root, _SECTION)
    if found is None:
        if root.flow_style:
            raise ConfigError("the config is one flow mapping ({...}); write it in block style to add "
                              "geometry.T_base_cam, or set it by hand")
        return _append_section(text, T)
    key, section = found
    if isinstance(section, yaml.ScalarNode) and section.value in ("", "~", "null"):
        # `geometry:` with nothing under it: the section gets its first key.
        return _splice(text, key.start_mark.index, _end(section),
                       f"{_SECTION}:\n" + " " * (key.start_mark.column + _INDENT)
                       + _block_entry(T, key.start_mark.column + _INDENT))
    if not isinstance(section, yaml.MappingNode):
        raise ConfigError(f"geometry in the config is a {section.tag.rsplit(':', 1)[-1]}, not a mapping; "
                          "fix it by hand first (tomato-edge config --check FILE)")
    entry = _find(section, _KEY)
    if section.flow_style:
        new = _flow_entry(T)
        if entry is not None:
            return _splice(text, entry[0].start_mark.index, _end(entry[1]), new)
        at = section.start_mark.index + 1   # just after the "{"
        return _splice(text, at, at, new + (", " if section.value else ""))
    if entry is not None:
        k, v = entry
        return _splice(text, k.start_mark.index, _end(v), _block_entry(T, k.start_mark.column))
    first = section.value[0][0]
    line_start = text.rfind("\n", 0, first.start_mark.index) + 1
    column = first.start_mark.column
    return _splice(text, line_start, line_start, " " * column + _block_entry(T, column) + "\n")


def _append_section(text: str, T: np.ndarray) -> str:
    sep = "" if not text or text.endswith("\n") else "\n"
    return text + sep + f"{_SECTION}:\n" + " " * _INDENT + _block_entry(T, _INDENT) + "\n"


def _without_transform(cfg: AppConfig) -> dict:
    dump = cfg.model_dump(mode="json")
    dump[_SECTION].pop(_KEY)
    return dump


def write_T_base_cam(path: str | Path, T: np.ndarray) -> Path:  # noqa: N802 - the field's name
    """Set ``geometry.T_base_cam`` in the config file at ``path``, atomically.

    The file must already be a valid config; the edited text must load, carry ``T``
    and leave every other value as it was, or the file is left untouched.

    Parameters
    ----------
    path : str or Path
        The config; a symbolic link is followed, so the file it names is replaced.
    T : (4, 4) array_like
        A rigid transform (the config's own check decides).

    Returns
    -------
    Path
        The file written.

    Raises
    ------
    ConfigError
        The file is missing or invalid before the edit, the edit would change
        anything else, ``T`` fails the config's rigid-transform check, or the file
        cannot be written.
    """
    target = Path(path).resolve()
    if not target.is_file():
        raise ConfigError(f"config file not found: {path}; create it first (tomato-edge config --defaults > {path}) "
                          "or leave out --write")
    text = read_config_text(target)
    try:
        before = load_config(target)
    except ConfigError as e:
        raise ConfigError(f"the config to write into is not valid; fix it first:\n{e}") from None
    _replace_checked(target, set_T_base_cam(text, T), before, np.asarray(T, dtype=np.float64))
    logger.info("geometry.T_base_cam written to %s", target)
    return target


def _check_same(before: AppConfig, after: AppConfig, T: np.ndarray, path: Path) -> None:
    if _without_transform(before) != _without_transform(after):
        raise ConfigError(f"editing {path} would change other values; set geometry.T_base_cam by hand")
    if not np.allclose(np.asarray(after.geometry.T_base_cam), T, rtol=0, atol=1e-6):
        raise ConfigError(f"the edit of {path} does not give the new geometry.T_base_cam (is geometry an "
                          "alias or a merge?); set it by hand")


def _replace_checked(target: Path, new_text: str, before: AppConfig, T: np.ndarray) -> None:
    """Write ``new_text`` beside ``target``, check it loads as ``before`` with ``T``, move it over."""
    fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(new_text)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, target.stat().st_mode & 0o7777)
        try:
            after = load_config(tmp)
        except ConfigError as e:
            raise ConfigError(f"the edited config would not be valid, so {target} is left as it was:\n{e}") from None
        _check_same(before, after, T, target)
        os.replace(tmp, target)
        _sync_dir(target.parent)
    except OSError as e:
        raise ConfigError(f"cannot write {target}: {e.strerror}") from None
    finally:
        tmp.unlink(missing_ok=True)


def _sync_dir(folder: Path) -> None:
    # The rename itself reaches the disk only once the folder is synced.
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)

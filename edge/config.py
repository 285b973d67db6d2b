"""The one validated configuration of the appliance.

YAML in, a frozen tree of pydantic models out. Every field has a default, so
``tomato-edge run --demo`` needs no file. Each stage owns its section model (next to
its code); this module only composes them and is the single place that reads disk.
A bad config raises :class:`ConfigError` whose message names the field, the value
given (quoted short) and what is allowed; the CLI turns that into exit status 78
(``EX_CONFIG``, see :data:`edge.errors.EXIT_STATUS`).

The file is untrusted input: it must be UTF-8, at most :data:`MAX_CONFIG_BYTES`,
and its YAML is composed by :class:`BoundedLoader`, which refuses a document that
nests too deep, expands through aliases to more nodes than a config has, or
repeats a key (the last would win silently), before any Python object is built.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from edge.camera.settings import CameraConfig
from edge.deploy.settings import DeployConfig
from edge.detect.settings import DetectorConfig
from edge.errors import ConfigError, PickingError, short_repr
from edge.picking.geometry import check_rigid
from edge.picking.settings import PickingConfig
from edge.service.settings import ServiceConfig
from edge.track.settings import TrackingConfig
from firmware_link.settings import LinkConfig

logger = logging.getLogger(__name__)

#: Bounds of a config document; a real one is a few kilobytes and a few hundred nodes.
MAX_CONFIG_BYTES = 256 * 1024
MAX_YAML_NODES = 20_000      # after alias expansion: what a consumer walking the data sees
MAX_YAML_DEPTH = 32          # collections within collections
MAX_YAML_SCALAR_CHARS = 4096  # a path is at most 4096 bytes on Linux

_IDENTITY = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0))
_AXES = "xyz"


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class GeometryConfig(_Section):
    T_base_cam: tuple[tuple[float, float, float, float], ...] = Field(
        _IDENTITY, description="4x4 rigid transform from the camera frame to the robot base frame (hand-eye calibration), millimetres.")
    envelope_min_mm: tuple[float, float, float] = Field(
        (-2000.0, -2000.0, -2000.0), description="Lower corner of the work envelope in the base frame; points outside give no target.")
    envelope_max_mm: tuple[float, float, float] = Field(
        (2000.0, 2000.0, 2000.0), description="Upper corner of the work envelope in the base frame.")

    @field_validator("T_base_cam")
    @classmethod
    def _rigid(cls, v: tuple) -> tuple:
        # The picking path's own check, so the config refuses exactly what it would.
        try:
            check_rigid(v)
        except PickingError as e:
            raise ValueError(str(e)) from None
        return v

    @field_validator("envelope_max_mm")
    @classmethod
    def _envelope_not_empty(cls, v: tuple, info: ValidationInfo) -> tuple:
        # An inverted envelope would refuse every point: zero targets and exit 0.
        lo_corner = info.data.get("envelope_min_mm")
        if lo_corner is None:  # itself invalid, and reported so
            return v
        for axis, lo, hi in zip(_AXES, lo_corner, v, strict=True):
            if not lo < hi:
                raise ValueError(f"must be above envelope_min_mm on every axis; on {axis} it is {hi} "
                                 f"against {lo}")
        return v


class AppConfig(_Section):
    camera: CameraConfig = Field(default_factory=CameraConfig, description="Camera source.")
    detector: DetectorConfig = Field(default_factory=DetectorConfig, description="Stem detector.")
    picking: PickingConfig = Field(default_factory=PickingConfig, description="Picking-point path.")
    geometry: GeometryConfig = Field(default_factory=GeometryConfig, description="Hand-eye transform and work envelope.")
    tracking: TrackingConfig = Field(default_factory=TrackingConfig, description="Stem tracks across frames: stable ids and depth fused over frames.")
    link: LinkConfig = Field(default_factory=LinkConfig, description="Link to the arm controller.")
    service: ServiceConfig = Field(default_factory=ServiceConfig, description="Service loop and watchdog.")
    deploy: DeployConfig = Field(default_factory=DeployConfig, description="Model store, active model and automatic rollback.")

    @model_validator(mode="after")
    def _finite(self) -> AppConfig:
        # The sections live beside their stages; NaN or infinity in any number of
        # any of them is refused here, once.
        for path, value in _numbers(self, ()):
            if not math.isfinite(value):
                raise ValueError(f"'{'.'.join(path)}' must be a finite number (given {value!r})")
        return self


def _numbers(value: Any, path: tuple[str, ...]):
    """Every float in a validated config tree, with its dotted path."""
    if isinstance(value, BaseModel):
        for name in type(value).model_fields:
            yield from _numbers(getattr(value, name), (*path, name))
    elif isinstance(value, (tuple, list)):
        for i, item in enumerate(value):
            yield from _numbers(item, (*path, str(i)))
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _numbers(item, (*path, str(key)))
    elif isinstance(value, float):
        yield path, value


class _Refused(Exception):
    """A YAML document refused by :class:`BoundedLoader`."""


class BoundedLoader(yaml.SafeLoader):
    """PyYAML's SafeLoader with bounds on what a document may make.

    Aliases share one node, so a few hundred bytes of nested aliases compose fast
    but expand to billions of values in anything that walks the data (validation,
    an error message quoting it). The composed node graph is weighed first, each
    node once, and refused beyond :data:`MAX_YAML_NODES` nodes or
    :data:`MAX_YAML_DEPTH` levels once aliases are expanded,
    :data:`MAX_YAML_SCALAR_CHARS` per scalar, or with a key given twice in one
    mapping.
    """

    def __init__(self, stream) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        # Bounded while composing: the composer recurses once per level.
        self._depth += 1
        try:
            if self._depth > MAX_YAML_DEPTH:
                raise _Refused(f"it nests deeper than {MAX_YAML_DEPTH} levels "
                               f"(line {self.peek_event().start_mark.line + 1})")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def get_single_node(self):
        node = super().get_single_node()
        if node is not None:
            _weigh(node, (), {}, set())
        return node


def _line(node: yaml.Node) -> int:
    return node.start_mark.line + 1


def _children(node: yaml.Node, path: tuple[str, ...]):
    """(child, its path) of a collection node; a mapping's keys are checked for repeats."""
    if isinstance(node, yaml.SequenceNode):
        return [(child, (*path, str(i))) for i, child in enumerate(node.value)]
    seen: dict[tuple[str, str], yaml.Node] = {}
    out = []
    for key, value in node.value:
        if isinstance(key, yaml.ScalarNode) and key.tag != "tag:yaml.org,2002:merge":
            first = seen.setdefault((key.tag, key.value), key)
            if first is not key:
                name = short_repr(".".join((*path, key.value)), 80)
                raise _Refused(f"key {name} is given twice (lines {_line(first)} and {_line(key)}); "
                               f"the last would silently win")
        name = key.value if isinstance(key, yaml.ScalarNode) else "?"
        out += [(key, (*path, name)), (value, (*path, name))]
    return out


def _weigh(node: yaml.Node, path: tuple[str, ...], memo: dict[int, tuple[int, int]],
           open_: set[int]) -> tuple[int, int]:
    """(nodes, levels) under ``node`` once aliases are expanded; each node is weighed once."""
    key = id(node)
    if key in memo:
        return memo[key]
    if key in open_:
        raise _Refused(f"an alias at line {_line(node)} refers to a node that contains it")
    if isinstance(node, yaml.ScalarNode):
        if len(node.value) > MAX_YAML_SCALAR_CHARS:
            raise _Refused(f"a value at line {_line(node)} is over {MAX_YAML_SCALAR_CHARS} characters")
        weight, height = 1, 1
    else:
        open_.add(key)
        weight, below = 1, 0
        for child, child_path in _children(node, path):
            child_weight, child_height = _weigh(child, child_path, memo, open_)
            weight, below = weight + child_weight, max(below, child_height)
            if weight > MAX_YAML_NODES:
                break
        open_.discard(key)
        height = 1 + below
    if weight > MAX_YAML_NODES:
        raise _Refused(f"it expands to more than {MAX_YAML_NODES} values through aliases or size "
                       f"(at line {_line(node)}); a config has a few hundred")
    if height > MAX_YAML_DEPTH:
        # Aliases of nested nodes nest deeper than the text does.
        raise _Refused(f"it nests deeper than {MAX_YAML_DEPTH} levels through aliases (at line {_line(node)})")
    memo[key] = weight, height
    return weight, height


def _field(loc: tuple) -> str:
    return short_repr(".".join(str(p) for p in loc), 100).strip("'\"") or "(top level)"


#: Problems listed in one error message; the rest are counted.
MAX_LISTED_PROBLEMS = 20


def _describe(err: ValidationError) -> str:
    lines = []
    problems = err.errors()
    for e in problems[:MAX_LISTED_PROBLEMS]:
        field = _field(e["loc"])
        given = short_repr(e.get("input"))
        if e["type"] == "extra_forbidden":
            lines.append(f"unknown key '{field}' (given {given}); check the spelling against the config reference")
        elif e["type"] == "missing":
            lines.append(f"'{field}' is required")
        elif not e["loc"]:
            lines.append(e["msg"].removeprefix("Value error, "))
        else:
            lines.append(f"'{field}': {e['msg'].removeprefix('Value error, ')} (given {given})")
    if len(problems) > MAX_LISTED_PROBLEMS:
        lines.append(f"... and {len(problems) - MAX_LISTED_PROBLEMS} more")
    return "invalid config:\n  " + "\n  ".join(lines)


def parse_config(data: dict[str, Any] | None) -> AppConfig:
    """Validate a mapping (as read from YAML) into an :class:`AppConfig`."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"config must be a mapping of sections, got {type(data).__name__}")
    try:
        return AppConfig.model_validate(data)
    except ValidationError as e:
        raise ConfigError(_describe(e)) from None


def read_config_text(path: str | Path) -> str:
    """The text of the config file at ``path``: at most :data:`MAX_CONFIG_BYTES` of UTF-8.

    Raises
    ------
    ConfigError
        Missing, unreadable, too large, or not UTF-8.
    """
    p = Path(path)
    try:
        with open(p, "rb") as fh:
            raw = fh.read(MAX_CONFIG_BYTES + 1)
    except FileNotFoundError:
        raise ConfigError(f"config file not found: {p}") from None
    except OSError as e:
        raise ConfigError(f"cannot read config file {p}: {e.strerror}") from None
    if len(raw) > MAX_CONFIG_BYTES:
        raise ConfigError(f"config file {p} is over {MAX_CONFIG_BYTES} bytes: not a config")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw.count(b"\n", 0, e.start) + 1
        raise ConfigError(f"config file {p} is not UTF-8 text: byte {raw[e.start]:#04x} at line {line} "
                          f"(offset {e.start})") from None


def parse_yaml(text: str, *, source: str = "<string>") -> Any:
    """The data of one YAML document, composed within :class:`BoundedLoader`'s bounds.

    Raises
    ------
    ConfigError
        Not YAML, or refused by the bounds; the message names ``source``.
    """
    try:
        return yaml.load(text, Loader=BoundedLoader)  # noqa: S506 - a SafeLoader subclass
    except _Refused as e:
        raise ConfigError(f"config file {source} is refused: {e}") from None
    except yaml.YAMLError as e:
        raise ConfigError(f"config file {source} is not valid YAML: {e}") from None


def load_config(path: str | Path | None) -> AppConfig:
    """Load and validate the config at ``path``; ``None`` gives the defaults."""
    if path is None:
        return AppConfig()
    cfg = parse_config(parse_yaml(read_config_text(path), source=str(path)))
    logger.info("config loaded from %s", path)
    return cfg


def config_reference_markdown() -> str:
    """The README's config reference, generated from the field descriptions."""
    out = []
    for name, fld in AppConfig.model_fields.items():
        section = fld.annotation
        out.append(f"### `{name}`: {fld.description}\n")
        out.append("| key | default | description |\n|---|---|---|")
        for key, f in section.model_fields.items():
            default = f.default_factory() if f.default_factory is not None else f.default
            if hasattr(default, "model_dump"):
                default = default.model_dump()
            out.append(f"| `{key}` | `{default!r}` | {f.description} |")
        out.append("")
    return "\n".join(out)

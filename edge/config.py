"""The one validated configuration of the appliance.

YAML in, a frozen tree of pydantic models out. Every field has a default, so
``tomato-edge run --demo`` needs no file. Each stage owns its section model (next to
its code); this module only composes them and is the single place that reads disk.
A bad config raises :class:`ConfigError` whose message names the field, the value
given and what is allowed; the CLI turns that into exit status 78 (EX_CONFIG).
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from edge.camera.settings import CameraConfig
from edge.detect.settings import DetectorConfig
from edge.errors import ConfigError
from edge.picking.settings import PickingConfig
from edge.service.settings import ServiceConfig
from firmware_link.settings import LinkConfig

logger = logging.getLogger(__name__)

EX_CONFIG = 78  # sysexits.h: configuration error

_IDENTITY = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0))


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid")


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
        m = np.asarray(v, dtype=float)
        if m.shape != (4, 4):
            raise ValueError(f"must be a 4x4 matrix, got shape {m.shape}")
        r = m[:3, :3]
        if not np.allclose(r @ r.T, np.eye(3), atol=1e-4) or not np.isclose(np.linalg.det(r), 1.0, atol=1e-4):
            raise ValueError("rotation part is not orthonormal with det +1: not a rigid transform")
        if not np.allclose(m[3], (0, 0, 0, 1)):
            raise ValueError(f"last row must be 0 0 0 1, got {m[3].tolist()}")
        return v


class AppConfig(_Section):
    camera: CameraConfig = Field(default_factory=CameraConfig, description="Camera source.")
    detector: DetectorConfig = Field(default_factory=DetectorConfig, description="Stem detector.")
    picking: PickingConfig = Field(default_factory=PickingConfig, description="Picking-point path.")
    geometry: GeometryConfig = Field(default_factory=GeometryConfig, description="Hand-eye transform and work envelope.")
    link: LinkConfig = Field(default_factory=LinkConfig, description="Link to the arm controller.")
    service: ServiceConfig = Field(default_factory=ServiceConfig, description="Service loop and watchdog.")


def _describe(err: ValidationError) -> str:
    lines = []
    for e in err.errors():
        field = ".".join(str(p) for p in e["loc"]) or "(top level)"
        given = e.get("input")
        if e["type"] == "extra_forbidden":
            lines.append(f"unknown key '{field}' (given {given!r}); check the spelling against the config reference")
        elif e["type"] == "missing":
            lines.append(f"'{field}' is required")
        else:
            lines.append(f"'{field}': {e['msg']} (given {given!r})")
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


def load_config(path: str | Path | None) -> AppConfig:
    """Load and validate the config at ``path``; ``None`` gives the defaults."""
    if path is None:
        return AppConfig()
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"config file not found: {p}") from None
    except OSError as e:
        raise ConfigError(f"cannot read config file {p}: {e.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ConfigError(f"config file {p} is not valid YAML: {e}") from None
    cfg = parse_config(data)
    logger.info("config loaded from %s", p)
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

"""Architecture names, their YAML files and the input-size rule, without torch.

This module is imported by the CLI before any heavy import, so a bad ``--arch`` or
``--imgsz`` is reported in milliseconds rather than after torch has loaded.
"""

from __future__ import annotations

import logging
from pathlib import Path

import yaml

logger = logging.getLogger(__name__)

YAML_DIR = Path(__file__).resolve().parent / "yamls"

# Architecture name -> YAML file in YAML_DIR. The file names keep ultralytics' "yolov8<scale>"
# pattern because ultralytics reads the scale (n, s, ...) from the file name
# (ultralytics.nn.tasks.guess_model_scale); a name without it silently falls back to the
# first scale in the file.
ARCHS: dict[str, str] = {
    "fastmlca-n": "fastmlca-yolov8n.yaml",
    "fastmlca-s": "fastmlca-yolov8s.yaml",
    "yolov8n": "yolov8n.yaml",
    "yolov8s": "yolov8s.yaml",
}

# The detector's largest stride (P5/32).
MAX_STRIDE = 32
# MLCA pools the P5 map to a local_size x local_size grid (5 x 5) and upsamples the attention
# back with nearest interpolation. Both are exact and export to ONNX only when the P5 map is a
# multiple of 5 cells, i.e. the input is a multiple of 32 * 5 = 160 pixels.
MLCA_LOCAL_SIZE = 5
MLCA_IMGSZ_MULTIPLE = MAX_STRIDE * MLCA_LOCAL_SIZE


def arch_yaml(arch: str | Path) -> Path:
    """Resolve an architecture name (see ``ARCHS``) or a path to a model YAML.

    Parameters
    ----------
    arch : str or Path
        One of ``ARCHS`` (``"fastmlca-n"``) or the path of an ultralytics model YAML.

    Returns
    -------
    Path
        The YAML file, which exists.

    Raises
    ------
    ValueError
        If ``arch`` is neither a known name nor an existing ``.yaml`` file.
    """
    name = str(arch)
    if name in ARCHS:
        return YAML_DIR / ARCHS[name]
    path = Path(name)
    if path.suffix in {".yaml", ".yml"}:
        if not path.is_file():
            raise ValueError(f"model YAML {name!r} does not exist")
        return path
    raise ValueError(f"unknown arch {name!r}; choose one of {sorted(ARCHS)} or give a path to a model YAML")


def uses_mlca(yaml_path: str | Path) -> bool:
    """Whether a model YAML has an MLCA layer (which constrains the input size)."""
    with open(yaml_path, encoding="utf-8") as f:
        d = yaml.safe_load(f)
    rows = list(d.get("backbone") or []) + list(d.get("head") or [])
    return any(len(row) > 2 and row[2] == "MLCA" for row in rows)


def imgsz_multiple(yaml_path: str | Path) -> int:
    """The multiple every input side must be for this model: 160 with MLCA, else 32."""
    return MLCA_IMGSZ_MULTIPLE if uses_mlca(yaml_path) else MAX_STRIDE


def check_imgsz(imgsz: int, *, multiple: int = MLCA_IMGSZ_MULTIPLE) -> int:
    """Validate a square input size.

    Parameters
    ----------
    imgsz : int
        Input side in pixels.
    multiple : int
        Required multiple, from :func:`imgsz_multiple` (160 for FastMLCA, 32 for YOLOv8).

    Returns
    -------
    int
        ``imgsz``, unchanged. Ultralytics would silently round a bad size, and an exported
        model would then not be the size its user asked for, so this refuses instead.

    Raises
    ------
    ValueError
        If ``imgsz`` is not a positive multiple of ``multiple``.

    Examples
    --------
    >>> check_imgsz(640)
    640
    """
    if isinstance(imgsz, bool) or not isinstance(imgsz, int) or imgsz <= 0 or imgsz % multiple:
        why = (
            f" (MLCA pools the stride-{MAX_STRIDE} map to a {MLCA_LOCAL_SIZE}x{MLCA_LOCAL_SIZE} grid, "
            f"so the input must be a multiple of {MAX_STRIDE}x{MLCA_LOCAL_SIZE}={MLCA_IMGSZ_MULTIPLE}"
            " to export to ONNX)"
            if multiple == MLCA_IMGSZ_MULTIPLE
            else f" (the detector's largest stride is {MAX_STRIDE})"
        )
        lo = max(multiple, (imgsz // multiple) * multiple) if isinstance(imgsz, int) else multiple
        raise ValueError(
            f"imgsz must be a positive multiple of {multiple}, got {imgsz!r}{why}; "
            f"try {lo} or {lo + multiple}"
        )
    return imgsz

"""Build a detector from an architecture name and measure its size.

Train-time only (torch, ultralytics). Used by the tests, by ``tomato-edge model train``
to log what it is about to train, and for the params/GFLOPs columns of the model table.
"""

from __future__ import annotations

import copy
import logging
from dataclasses import dataclass
from pathlib import Path

import torch

# Imported for its side effect as well: it registers C2f_Faster and MLCA with ultralytics.
import tomato_edge_models.fastmlca  # noqa: F401
from tomato_edge_models.archs import arch_yaml

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class Complexity:
    """Size of a detector: trainable parameters and GFLOPs (multiply-adds x 2) at ``imgsz``."""

    params: int
    gflops: float
    imgsz: int


def build_model(arch: str | Path, *, nc: int = 1, verbose: bool = False):
    """Build an untrained ultralytics ``DetectionModel``.

    Parameters
    ----------
    arch : str or Path
        A name from :data:`tomato_edge_models.ARCHS` or a model YAML path.
    nc : int
        Number of classes (1: ``stem``).
    verbose : bool
        Print ultralytics' layer table.
    """
    from ultralytics.nn.tasks import DetectionModel

    return DetectionModel(str(arch_yaml(arch)), ch=3, nc=nc, verbose=verbose)


def complexity(model: torch.nn.Module, imgsz: int = 640) -> Complexity:
    """Parameters and GFLOPs of ``model`` for one ``imgsz`` x ``imgsz`` image.

    GFLOPs are thop's multiply-add count (ultralytics-thop, which ultralytics itself uses)
    times two, the convention of ultralytics' model summary and published YOLOv8 figures.
    They are counted on a full-size input: ultralytics' ``get_flops`` extrapolates from a
    32x32 proxy, which MLCA's 5x5 grid does not scale from (6.46 instead of 6.43 for
    FastMLCA-n). Parameter-free operations (pooling, interpolation, sigmoid) are not counted.
    """
    import thop

    params = sum(p.numel() for p in model.parameters())
    probe = copy.deepcopy(model).float().eval()  # thop adds counters to the modules it visits
    p = next(probe.parameters())
    im = torch.zeros((1, 3, imgsz, imgsz), device=p.device, dtype=p.dtype)
    with torch.no_grad():
        macs, _ = thop.profile(probe, inputs=(im,), verbose=False)
    return Complexity(params=params, gflops=2.0 * float(macs) / 1e9, imgsz=imgsz)


def _print_table(imgsz: int = 640) -> None:
    """Print params and GFLOPs of every architecture: ``python -m tomato_edge_models.build``.

    The paper reports 14.4 GFLOPs for FastMLCA-YOLOv8 at 640, which matches neither the n
    scale (6.4) nor the s scale (21.6) built from its description.
    """
    from tomato_edge_models.archs import ARCHS

    print(f"{'arch':<12}{'params':>12}{'GFLOPs@' + str(imgsz):>14}")
    for arch in ARCHS:
        c = complexity(build_model(arch), imgsz)
        print(f"{arch:<12}{c.params:>12,}{c.gflops:>14.2f}")


if __name__ == "__main__":
    _print_table()

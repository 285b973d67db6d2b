"""The two layers FastMLCA-YOLOv8 adds to YOLOv8: C2f_Faster and MLCA.

Paper section 2.3.2: "The bottleneck component of the c2f module has been substituted
with that of Fasternet, resulting in the c2f-faster module", and "the MLCA attention
mechanism is then added after the backbone network". The classes here are what a trained
checkpoint pickles, so their import path (``tomato_edge_models.fastmlca``) is part of the
checkpoint format: do not move them.

Importing this module registers the layers with ultralytics (see
:mod:`tomato_edge_models.register`), so ``torch.load`` of a checkpoint, which imports this
module to unpickle the layers, leaves ultralytics able to rebuild the model from its YAML
too (resume, fine-tuning).

References
----------
.. [Che23] J. Chen et al., "Run, Don't Walk: Chasing Higher FLOPS for Faster Neural
   Networks" (FasterNet), CVPR 2023.
.. [Wan23] D. Wan et al., "Mixed local channel attention for object detection",
   Engineering Applications of Artificial Intelligence 123 (2023) 106442.
"""

from __future__ import annotations

import logging
import math

import torch
import torch.nn.functional as F
from torch import nn
from ultralytics.nn.modules import C2f, Conv

from tomato_edge_models.archs import MLCA_IMGSZ_MULTIPLE

logger = logging.getLogger(__name__)

__all__ = ["PConv", "FasterBlock", "C2f_Faster", "MLCA", "eca_kernel_size"]


class PConv(nn.Module):
    """Partial convolution [Che23]: a 3x3 conv over the first ``dim // n_div`` channels only.

    The other channels pass through untouched ("split_cat" form: split, convolve, concat),
    which is what makes FasterNet cheap in FLOPs and memory access.

    Parameters
    ----------
    dim : int
        Channels in and out.
    n_div : int
        One channel in ``n_div`` is convolved; FasterNet uses 4.
    """

    def __init__(self, dim: int, n_div: int = 4):
        super().__init__()
        if dim < n_div:
            raise ValueError(f"PConv needs dim >= n_div, got dim={dim}, n_div={n_div}")
        self.dim_conv = dim // n_div
        self.dim_untouched = dim - self.dim_conv
        self.conv = nn.Conv2d(self.dim_conv, self.dim_conv, 3, 1, 1, bias=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x1, x2 = torch.split(x, [self.dim_conv, self.dim_untouched], dim=1)
        return torch.cat((self.conv(x1), x2), dim=1)


class FasterBlock(nn.Module):
    """FasterNet block [Che23]: PConv, 1x1 Conv-BN-SiLU to ``mlp_ratio * dim``, 1x1 conv back, residual.

    The second 1x1 conv has no BN and no activation, as in FasterNet, so the block ends in
    a plain sum. FasterNet's drop-path (stochastic depth) is left out: the paper does not
    mention it and YOLOv8's own bottlenecks have none.

    Parameters
    ----------
    dim : int
        Channels in and out.
    n_div : int
        PConv split, 4 as in FasterNet.
    mlp_ratio : float
        Expansion of the 1x1 "MLP", 2 as in FasterNet.
    """

    def __init__(self, dim: int, n_div: int = 4, mlp_ratio: float = 2.0):
        super().__init__()
        hidden = int(dim * mlp_ratio)
        self.spatial_mixing = PConv(dim, n_div)
        self.mlp = nn.Sequential(Conv(dim, hidden, 1), nn.Conv2d(hidden, dim, 1, bias=False))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x + self.mlp(self.spatial_mixing(x))


class C2f_Faster(C2f):  # noqa: N801 - the name is the one the paper and the YAMLs use
    """YOLOv8's C2f with its bottlenecks replaced by FasterNet blocks (paper 2.3.2, "C2f-Faster").

    It subclasses C2f so that everything ultralytics does to C2f (``forward_split`` at export,
    fusing the Conv-BN pairs) applies here too. The signature is C2f's, so the YAML rows and
    ultralytics' channel and depth scaling are unchanged.

    Parameters
    ----------
    c1, c2 : int
        Input and output channels.
    n : int
        Number of FasterNet blocks.
    shortcut : bool
        Accepted for C2f's signature; a FasterNet block always has its residual, so the
        head's ``shortcut=False`` rows still get one (as in the widely used C2f_Faster).
    g : int
        Accepted for C2f's signature; unused (PConv is dense over its channel slice).
    e : float
        Hidden-channel ratio, as in C2f.
    """

    def __init__(self, c1: int, c2: int, n: int = 1, shortcut: bool = False, g: int = 1, e: float = 0.5):
        # Not C2f.__init__: it would build n Bottlenecks only to throw them away.
        nn.Module.__init__(self)
        self.c = int(c2 * e)
        self.cv1 = Conv(c1, 2 * self.c, 1, 1)
        self.cv2 = Conv((2 + n) * self.c, c2, 1)
        self.m = nn.ModuleList(FasterBlock(self.c) for _ in range(n))


def eca_kernel_size(channels: int, gamma: int = 2, b: int = 1) -> int:
    """ECA's adaptive 1-D kernel size, k = odd(|log2(C) + b| / gamma), as MLCA uses it [Wan23].

    ``odd(t)`` is ``t`` if ``t`` is odd, else ``t + 1`` (the reference code's rounding).

    Examples
    --------
    >>> eca_kernel_size(256), eca_kernel_size(512), eca_kernel_size(64)
    (5, 5, 3)
    """
    t = int(abs(math.log2(channels) + b) / gamma)
    return t if t % 2 else t + 1


class MLCA(nn.Module):
    """Mixed Local Channel Attention [Wan23], after the SPPF layer (paper 2.3.2).

    How it works: the map is average-pooled to a ``local_size x local_size`` grid (local
    branch) and that grid to 1 x 1 (global branch). Each branch runs ECA's 1-D conv along
    the channels: the global one over the C channel means; the local one over the grid
    flattened position by position into one sequence of ``local_size**2 * C`` values, as in
    the reference code. The two sigmoid attentions are mixed with ``local_weight``, upsampled
    back to the map and multiply it.

    Two departures from the reference code, both needed on the appliance:

    - Every reshape keeps the batch axis first. The widely copied code transposes the global
      attention to (C, B, 1) and pools it with ``adaptive_avg_pool2d``, which averages across
      the batch, so an image's attention depends on the others in its batch.
    - The attention grid is upsampled with nearest interpolation. The reference upsamples
      with ``adaptive_avg_pool2d``, which ONNX cannot express. Nearest upsampling of a 5x5
      grid, and the exact 5x5 pooling in front of it, need the map to be a multiple of 5
      cells: an input that is a multiple of 160 pixels. Training with ``rect`` batches
      produces other sizes; they fall back to adaptive pooling in PyTorch, and exporting at
      such a size raises.

    Parameters
    ----------
    c1 : int
        Channels in.
    c2 : int, optional
        Channels out; must equal ``c1`` (attention keeps the channels). It is here because
        ultralytics passes ``(c1, c2, *args)`` to the layers whose channels it infers.
    local_size, gamma, b, local_weight
        MLCA's defaults [Wan23]: 5, 2, 1, 0.5.
    """

    def __init__(
        self,
        c1: int,
        c2: int | None = None,
        local_size: int = 5,
        gamma: int = 2,
        b: int = 1,
        local_weight: float = 0.5,
    ):
        super().__init__()
        if c2 is not None and c2 != c1:
            raise ValueError(f"MLCA keeps the channel count, got c1={c1}, c2={c2}")
        if not 0.0 <= local_weight <= 1.0:
            raise ValueError(f"MLCA local_weight must be in [0, 1], got {local_weight}")
        self.channels = c1
        self.local_size = local_size
        self.local_weight = local_weight
        k = eca_kernel_size(c1, gamma, b)
        self.conv = nn.Conv1d(1, 1, kernel_size=k, padding=(k - 1) // 2, bias=False)
        self.conv_local = nn.Conv1d(1, 1, kernel_size=k, padding=(k - 1) // 2, bias=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        # Python ints even while tracing for export: the pooling kernel and the upsampled size
        # must be ONNX constants, which also fixes the exported model's input size.
        h, w = int(x.shape[2]), int(x.shape[3])
        c, s = self.channels, self.local_size
        if h % s == 0 and w % s == 0:
            # Exact pooling with a fixed kernel: ONNX AveragePool.
            local = F.avg_pool2d(x, kernel_size=(h // s, w // s))
        elif torch.onnx.is_in_onnx_export() or torch.jit.is_tracing():
            raise ValueError(
                f"MLCA cannot export a {h}x{w} feature map: it must be a multiple of {s} cells, "
                f"so imgsz must be a multiple of {MLCA_IMGSZ_MULTIPLE}"
            )
        else:
            local = F.adaptive_avg_pool2d(x, s)  # rect batches in training only
        # The reference takes the global mean from the local grid; equal to the map's mean
        # when the grid is exact.
        glob = local.mean(dim=(2, 3))  # (B, C)

        # Local branch: (B, C, s, s) -> (B, s*s, C) -> (B, 1, s*s*C), position-major.
        seq = local.flatten(2).transpose(1, 2).reshape(-1, 1, s * s * c)
        att_local = self.conv_local(seq).reshape(-1, s * s, c).transpose(1, 2).reshape(-1, c, s, s)
        # Global branch: (B, 1, C), one sequence per image.
        att_global = self.conv(glob.unsqueeze(1)).reshape(-1, c, 1, 1)
        # Broadcasting the 1x1 global attention over the grid is what the reference's
        # adaptive_avg_pool2d(att_global, [s, s]) does.
        att = att_local.sigmoid() * self.local_weight + att_global.sigmoid() * (1.0 - self.local_weight)
        return x * F.interpolate(att, size=(h, w), mode="nearest")


# Last, once the classes exist: make them buildable from ultralytics YAMLs (and fail loudly on
# an ultralytics this patch does not know).
from tomato_edge_models.register import register  # noqa: E402

register()

"""Letterbox and input-tensor filling, shared by every detector backend.

The geometry follows ultralytics' ``LetterBox(auto=False, center=True)`` to the
pixel (same scale, same rounding of each side, same split of the padding), so that
our boxes match ultralytics' predictions on the same weights. Pure NumPy/OpenCV:
no runtime is needed to use or test this module.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import cv2
import numpy as np

from edge.detect.colour import grey_world_gains

logger = logging.getLogger(__name__)

_INV_255 = np.float32(1.0 / 255.0)


def input_hw(size: int | tuple[int, int]) -> tuple[int, int]:
    """A network input's (height, width): ``size`` is a square's side or the pair itself.

    Examples
    --------
    >>> input_hw(640), input_hw((480, 800))
    ((640, 640), (480, 800))
    """
    if isinstance(size, (int, np.integer)):
        h = w = int(size)
    else:
        h, w = (int(v) for v in size)
    if h <= 0 or w <= 0:
        raise ValueError(f"network input size must be positive, got {h}x{w} (height x width)")
    return h, w


@dataclass(frozen=True)
class LetterboxGeometry:
    """Where an image of ``src_hw`` lands inside a network input of ``input_hw``.

    ``resized_hw`` is the size of the scaled image (each side rounded, at least 1);
    ``top`` and ``left`` are the padding before it. Boxes go back to the source
    image as ``(x - left) / gain_x`` and ``(y - top) / gain_y``, where the gains are
    per axis because each side is rounded on its own (ultralytics' ``scale_boxes``).
    """

    src_hw: tuple[int, int]
    input_hw: tuple[int, int]
    resized_hw: tuple[int, int]
    top: int
    left: int

    @property
    def gain_x(self) -> float:
        return self.resized_hw[1] / self.src_hw[1]

    @property
    def gain_y(self) -> float:
        return self.resized_hw[0] / self.src_hw[0]


def letterbox_geometry(src_hw: tuple[int, int], size: int | tuple[int, int]) -> LetterboxGeometry:
    """Compute the letterbox of an image of size ``src_hw`` into the network input ``size``.

    Parameters
    ----------
    src_hw : tuple of int
        Source image (height, width) in pixels, both > 0.
    size : int or (int, int)
        The network input: a square's side, or (height, width) in pixels.

    Returns
    -------
    LetterboxGeometry

    Notes
    -----
    Mirrors ultralytics ``LetterBox.get_params`` with ``auto=False``,
    ``scale_fill=False``, ``scaleup=True``, ``center=True``: ``r = min(H/h, W/w)``,
    each side ``max(round(side * r), 1)``, padding halves ``round(d/2 - 0.1)`` before
    and ``round(d/2 + 0.1)`` after. Python's ``round`` (half to even) is used on
    purpose, as ultralytics does.

    Examples
    --------
    >>> g = letterbox_geometry((720, 1280), 640)
    >>> g.resized_hw, g.top, g.left
    ((360, 640), 140, 0)
    >>> g = letterbox_geometry((720, 1280), (480, 800))
    >>> g.resized_hw, g.top, g.left
    ((450, 800), 15, 0)
    """
    h, w = int(src_hw[0]), int(src_hw[1])
    if h <= 0 or w <= 0:
        raise ValueError(f"image size must be positive, got {h}x{w}")
    net_h, net_w = input_hw(size)
    r = min(net_h / h, net_w / w)
    new_w, new_h = max(round(w * r), 1), max(round(h * r), 1)
    dw, dh = (net_w - new_w) / 2, (net_h - new_h) / 2
    return LetterboxGeometry(src_hw=(h, w), input_hw=(net_h, net_w), resized_hw=(new_h, new_w),
                             top=round(dh - 0.1), left=round(dw - 0.1))


def _check_bgr(bgr: np.ndarray) -> None:
    if not isinstance(bgr, np.ndarray) or bgr.ndim != 3 or bgr.shape[2] != 3 or bgr.dtype != np.uint8:
        shape = getattr(bgr, "shape", None)
        dtype = getattr(bgr, "dtype", type(bgr).__name__)
        raise ValueError(f"bgr must be (H, W, 3) uint8, got {shape} {dtype}")


def letterbox(bgr: np.ndarray, size: int | tuple[int, int], *, pad_value: int = 114,
              out: np.ndarray | None = None) -> tuple[np.ndarray, LetterboxGeometry]:
    """Resize ``bgr`` into the network input's canvas, keeping its aspect ratio, and pad it.

    Parameters
    ----------
    bgr : ndarray, shape (H, W, 3), uint8
        Source image.
    size : int or (int, int)
        The canvas: a square's side, or (height, width).
    pad_value : int, optional
        Grey level of the padding (ultralytics: 114).
    out : ndarray, shape (height, width, 3), uint8, optional
        Canvas to write into; allocated when not given.

    Returns
    -------
    canvas : ndarray, shape (height, width, 3), uint8
        The letterboxed image, still BGR.
    geometry : LetterboxGeometry

    Notes
    -----
    Bilinear resize (``cv2.INTER_LINEAR``) and no resize at all when the size does
    not change, as ultralytics does, so both give byte-identical canvases.

    Examples
    --------
    >>> canvas, g = letterbox(np.zeros((720, 1280, 3), np.uint8), 640)
    >>> canvas.shape, int(canvas[0, 0, 0]), int(canvas[320, 320, 0])
    ((640, 640, 3), 114, 0)
    """
    _check_bgr(bgr)
    geo = letterbox_geometry(bgr.shape[:2], size)
    shape = (*geo.input_hw, 3)
    if out is None:
        out = np.empty(shape, np.uint8)
    elif out.shape != shape or out.dtype != np.uint8:
        raise ValueError(f"out must be {shape} uint8, got {out.shape} {out.dtype}")
    out[...] = pad_value
    rh, rw = geo.resized_hw
    roi = out[geo.top:geo.top + rh, geo.left:geo.left + rw]
    if (rh, rw) == geo.src_hw:
        roi[...] = bgr
    else:
        # dst is a view with a row stride: OpenCV writes into it in place.
        cv2.resize(bgr, (rw, rh), dst=roi, interpolation=cv2.INTER_LINEAR)
    return out, geo


class InputWriter:
    """Letterbox frames straight into a preallocated NCHW float32 RGB tensor.

    The tensor is usually the runtime's own input buffer, so a frame costs one
    resize and one scaled copy, and no allocation. The padding is written only when
    the frame size changes (a camera gives the same size every frame).

    Parameters
    ----------
    tensor : ndarray, shape (1, 3, H, W), float32, C-contiguous
        Network input to fill: RGB, ``x / 255``, letterboxed.
    pad_value : int, optional
        Grey level of the padding before normalisation.
    balance_bgr : three floats, optional
        Grey-world balance target (:mod:`edge.detect.colour`): each frame's channels
        are scaled to it as they are written (the gain folded into the x/255 scale,
        then saturated at 1). None: plain ``x/255``.
    """

    def __init__(self, tensor: np.ndarray, *, pad_value: int = 114,
                 balance_bgr: tuple[float, float, float] | None = None) -> None:
        if (tensor.ndim != 4 or tensor.shape[0] != 1 or tensor.shape[1] != 3 or min(tensor.shape[2:]) < 1
                or tensor.dtype != np.float32):
            raise ValueError(f"tensor must be (1, 3, H, W) float32, got {tensor.shape} {tensor.dtype}")
        if not tensor.flags.c_contiguous:
            raise ValueError("tensor must be C-contiguous")
        self.tensor = tensor
        self.input_hw = (int(tensor.shape[2]), int(tensor.shape[3]))
        self.pad_value = int(pad_value)
        self.balance_bgr = balance_bgr
        self._geometry: LetterboxGeometry | None = None
        self._resized: np.ndarray | None = None
        self._planes: list[np.ndarray] = []
        self._dst: list[np.ndarray] = []

    def _prepare(self, src_hw: tuple[int, int]) -> LetterboxGeometry:
        geo = letterbox_geometry(src_hw, self.input_hw)
        rh, rw = geo.resized_hw
        self.tensor[...] = np.float32(self.pad_value) * _INV_255
        self._resized = np.empty((rh, rw, 3), np.uint8)
        self._planes = [np.empty((rh, rw), np.uint8) for _ in range(3)]
        # Network channel c is RGB, i.e. BGR plane 2 - c.
        self._dst = [self.tensor[0, 2 - p, geo.top:geo.top + rh, geo.left:geo.left + rw] for p in range(3)]
        self._geometry = geo
        logger.debug("letterbox %s -> %s: resized %s, top %d, left %d",
                     src_hw, self.input_hw, geo.resized_hw, geo.top, geo.left)
        return geo

    def write(self, bgr: np.ndarray) -> LetterboxGeometry:
        """Fill the tensor from one BGR frame and return the geometry used.

        Parameters
        ----------
        bgr : ndarray, shape (H, W, 3), uint8

        Returns
        -------
        LetterboxGeometry
        """
        _check_bgr(bgr)
        geo = self._geometry
        if geo is None or geo.src_hw != bgr.shape[:2]:
            geo = self._prepare(bgr.shape[:2])
        rh, rw = geo.resized_hw
        src = bgr
        if (rh, rw) != geo.src_hw:
            cv2.resize(bgr, (rw, rh), dst=self._resized, interpolation=cv2.INTER_LINEAR)
            src = self._resized
        elif not bgr.flags.c_contiguous:
            np.copyto(self._resized, bgr)
            src = self._resized
        # Split to contiguous planes first: scaling a strided channel view is about
        # twice as slow. Then cast and scale in place: np.multiply(uint8, f32, out=)
        # would allocate a cast buffer on every call.
        scale = self._scales(src)
        cv2.split(src, self._planes)
        for plane, dst, s in zip(self._planes, self._dst, scale, strict=True):
            np.copyto(dst, plane)
            dst *= s
            if s > _INV_255:   # a gain above 1 saturates, as it does on the uint8 frames of training
                cv2.min(dst, 1.0, dst=dst)   # in place, strided views too; np.minimum is ~10x slower
        return geo

    def _scales(self, src: np.ndarray) -> tuple[np.float32, np.float32, np.float32]:
        """Per BGR plane, what its uint8 values are multiplied by: 1/255, times the balance's gain."""
        if self.balance_bgr is None:
            return (_INV_255,) * 3
        gains = grey_world_gains(src, self.balance_bgr)
        return tuple(np.float32(g) * _INV_255 for g in gains.tolist())

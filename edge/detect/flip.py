"""Test-time flip: the network run on the frame and on its mirror image, the two outputs fused.

A detector trained with left-right flips (ultralytics' ``fliplr``) should see a stem
and its mirror image alike; in practice the two runs err differently, and their
mean is a better estimate than either, as in test-time augmentation generally. The
fusion is anchor by anchor, before decoding: the mirrored run's anchor grid is read
back in the unmirrored order (each level's columns reversed), its box centres
reflected (``x -> W - x``), and the two raw outputs averaged, boxes and class
scores alike. Decoding, NMS and box voting then run once, on the fused output, as
without the flip; a stem seen in one view only keeps half its score, so the flip
does not add a second set of false positives.

The reflection is exact only where every level's grid covers the input's width
whole (the width a multiple of the largest stride), which :func:`mirror_order`
checks. It mirrors the input tensor itself, so the letterbox's padding is mirrored
with it and the fusion holds whatever the padding.
"""

from __future__ import annotations

import numpy as np

from edge.errors import ModelConfigError


def mirror_order(input_hw: tuple[int, int], strides: list[int]) -> np.ndarray:
    """For each anchor of a YOLOv8 head, the index of the anchor at its mirror position.

    The head's anchors are its levels in stride order, each a row-major grid of
    ``H / s`` by ``W / s`` cells; the mirror of cell (row, col) is (row, W / s - 1 - col).

    Raises
    ------
    ModelConfigError
        A level's grid does not cover the input's height or width whole.

    Examples
    --------
    >>> mirror_order((32, 64), [16, 32]).tolist()
    [3, 2, 1, 0, 7, 6, 5, 4, 9, 8]
    """
    h, w = input_hw
    parts, offset = [], 0
    for s in strides:
        if h % s or w % s:
            raise ModelConfigError(f"detector.test_time_flip needs an input whose sides are multiples of every "
                                   f"stride; {h}x{w} is not, at stride {s}")
        rows, cols = h // s, w // s
        parts.append(np.arange(rows * cols).reshape(rows, cols)[:, ::-1].ravel() + offset)
        offset += rows * cols
    return np.concatenate(parts)


def mirror_input(tensor: np.ndarray) -> None:
    """Mirror an (N, C, H, W) input tensor left to right, in place."""
    tensor[...] = tensor[..., ::-1].copy()


def fuse_mirrored(raw: np.ndarray, raw_mirrored: np.ndarray, order: np.ndarray, input_w: int) -> np.ndarray:
    """The mean of a raw (1, 4 + nc, A) output and its mirror image's, read back unmirrored (float32).

    ``raw_mirrored`` is the network's output on the mirrored input; ``order`` is
    :func:`mirror_order` of the input. Rows 0..3 are the boxes (cx, cy, w, h in
    input pixels; the mirrored centre is reflected), the rest the class scores.

    Examples
    --------
    Two anchors of a 64-pixel-wide input; the mirrored run saw the box at x = 48
    on the other anchor, which is x = 16 unmirrored:

    >>> raw = np.array([[[16.0, 0.0], [8, 8], [4, 4], [4, 4], [0.8, 0.0]]], np.float32)
    >>> mirrored = np.array([[[0.0, 48.0], [8, 8], [4, 4], [4, 4], [0.0, 0.6]]], np.float32)
    >>> fuse_mirrored(raw, mirrored, np.array([1, 0]), 64)[0, [0, 4]].astype(float).round(3).tolist()
    [[16.0, 32.0], [0.7, 0.0]]
    """
    out = raw_mirrored[:, :, order].astype(np.float32, copy=False)   # a new array: the indexing copies
    out[:, 0, :] = np.float32(input_w) - out[:, 0, :]
    out += raw
    out *= np.float32(0.5)
    return out

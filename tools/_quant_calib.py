"""Calibration images for INT8 quantisation, preprocessed exactly as the runtime does.

Activation ranges are only right when calibration sees the tensors the appliance
will feed: BGR frames letterboxed to the card's network input with the card's padding
grey, RGB, ``x / 255``, NCHW. :func:`calibration_tensor` therefore writes each
image through the runtime's own :class:`~edge.detect.preprocess.InputWriter`.
Images are read one at a time, so 300 calibration images at 640 never sit in
memory together (they would take 1.5 GB as float32).
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from edge.errors import ConfigError
from tomato_edge_tools._eval_data import DataSet

logger = logging.getLogger(__name__)

#: Calibration images by default (issue: "at least 300").
DEFAULT_CALIB_IMAGES = 300


def select_calibration_images(ds: DataSet, split: str, count: int, *, seed: int = 0) -> list[Path]:
    """A reproducible random sample of ``count`` images of ``split``.

    Parameters
    ----------
    ds : DataSet
    split : str
        Normally "train": the val split is what the accuracy gate measures on.
    count : int
        Wanted images; when the split has fewer, all of them are used with a warning.
    seed : int
        Seed of the sample.

    Returns
    -------
    list of Path
        Sorted, so the order does not depend on the seed.

    Raises
    ------
    ConfigError
        ``count`` below 1, or no such split.
    """
    if count < 1:
        raise ConfigError(f"--calib-images must be at least 1, got {count}")
    images = ds.images(split)
    if len(images) < count:
        logger.warning("split %r of %s has %d images, fewer than the %d calibration images asked for: "
                       "calibrating on all %d (ranges from few images may cost accuracy)",
                       split, ds.yaml_path.name, len(images), count, len(images))
        return images
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(images), size=count, replace=False)
    return sorted(images[i] for i in pick)


def calibration_tensor(image: str | Path, imgsz: int | tuple[int, int], pad_value: int = 114,
                       balance_bgr: tuple[float, float, float] | None = None) -> np.ndarray:
    """One image as the runtime's network input: (1, 3, H, W) float32.

    ``imgsz`` is a square's side or the input's (height, width) (the card's
    ``network_hw``); ``balance_bgr`` is the card's grey-world target (None: plain ``x/255``).

    Raises
    ------
    ConfigError
        The image cannot be read.
    """
    import cv2

    from edge.detect.preprocess import InputWriter, input_hw

    bgr = cv2.imread(str(image), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ConfigError(f"calibration image {image} cannot be read")
    tensor = np.zeros((1, 3, *input_hw(imgsz)), np.float32)
    InputWriter(tensor, pad_value=pad_value, balance_bgr=balance_bgr).write(bgr)
    return tensor


def iter_tensors(images: list[Path], imgsz: int | tuple[int, int], pad_value: int = 114, *, desc: str = "calibration",
                 progress: bool = True, balance_bgr: tuple[float, float, float] | None = None
                 ) -> Iterator[np.ndarray]:
    """Yield :func:`calibration_tensor` of each image, with a progress bar on stderr."""
    import sys

    from tqdm import tqdm

    for image in tqdm(images, desc=desc, unit="img", file=sys.stderr, disable=not progress,
                      dynamic_ncols=True):
        yield calibration_tensor(image, imgsz, pad_value, balance_bgr)

"""The ultralytics detection trainer, validating the way the appliance runs the model.

Stock ultralytics validates on rectangular batches: a 1280x720 image becomes 640x384
rather than 640x640. The appliance letterboxes every frame to the square ``imgsz`` the
model was exported at, and FastMLCA's MLCA layer is exact (and exportable) only there:
at 640x384 its 5x5 grid no longer divides the 12-row stride-32 map. So validation here,
which picks ``best.pt`` and reports the final metrics, uses square letterboxed images,
for FastMLCA and the plain YOLOv8 baseline alike.

Frames are grey-world balanced (:mod:`edge.detect.colour`) in training and validation
when the trainer's ``normalisation`` names a balance; the choice is written into the model's
own YAML dict (key ``normalisation``), which travels in every checkpoint, so that a
resumed run keeps it and ``model export`` writes it on the card.

The training log (``results.csv``) that each checkpoint carries is read with the
standard library, not polars, so that a run needs nothing beyond torch, ultralytics
and this project (a training machine without a network, set up from wheels brought
along, need not bring polars' 50 MB).

Imports ultralytics at module level: import this module only when training.
"""

from __future__ import annotations

import csv
import logging
from copy import copy
from unittest import mock

from ultralytics.data import YOLODataset, build, build_yolo_dataset
from ultralytics.models.yolo.detect import DetectionTrainer
from ultralytics.utils.torch_utils import unwrap_model

from edge.detect.colour import PLAIN, balance_target, grey_world, model_normalisation

logger = logging.getLogger(__name__)


class GreyWorldDataset(YOLODataset):
    """``YOLODataset`` whose images are grey-world balanced to ``target_bgr`` as they are read (and so cached)."""

    target_bgr: tuple[float, float, float]

    def load_image(self, i: int, rect_mode: bool = True, resize_short: bool = False):
        if self.ims[i] is not None:   # cached in RAM: balanced when it was read
            return super().load_image(i, rect_mode, resize_short)
        im, hw0, hw = super().load_image(i, rect_mode, resize_short)
        im = grey_world(im, self.target_bgr)
        if self.ims[i] is not None:   # kept in the mosaic buffer by the call above
            self.ims[i] = im
        return im, hw0, hw


class StemTrainer(DetectionTrainer):
    """``DetectionTrainer`` whose validation set is letterboxed to the square ``imgsz``.

    ``normalisation`` (a class attribute, see :func:`stem_trainer`) is that of a new
    run; a run resumed from a checkpoint keeps the checkpoint's.
    """

    normalisation: str = PLAIN

    def get_model(self, cfg=None, weights=None, verbose: bool = True):
        model = super().get_model(cfg, weights, verbose)
        if not (isinstance(cfg, dict) and "normalisation" in cfg):   # a resumed run's YAML has it
            model.yaml["normalisation"] = self.normalisation
        logger.info("input normalisation: %s", model.yaml["normalisation"])
        return model

    def read_results_csv(self) -> dict[str, list]:
        """The run's ``results.csv`` for its checkpoints (:func:`read_results`: no polars needed)."""
        return read_results(self.csv)

    def build_dataset(self, img_path: str, mode: str = "train", batch: int | None = None):
        target = balance_target(model_normalisation(unwrap_model(self.model).yaml))
        dataset_class = YOLODataset if target is None else type(
            "GreyWorldDataset", (GreyWorldDataset,), {"target_bgr": target})
        with mock.patch.object(build, "YOLODataset", dataset_class):
            if mode == "train":
                return super().build_dataset(img_path, mode, batch)
            gs = max(int(unwrap_model(self.model).stride.max()), 32)
            cfg = copy(self.args)
            cfg.rect = False  # ultralytics ORs cfg.rect in; --rect is for the training batches only
            return build_yolo_dataset(cfg, img_path, batch, self.data, mode=mode, rect=False, stride=gs)


def read_results(path) -> dict[str, list]:
    """``results.csv`` as ``{column: values}``, each column all int or all float; ``{}`` when unreadable.

    What ultralytics' own ``read_results_csv`` returns through polars (``read_csv(...)
    .to_dict(as_series=False)``), for its file of numbers.
    """
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
    except (OSError, csv.Error, UnicodeDecodeError):
        return {}
    try:
        return {name.strip(): _column([row[name] for row in rows]) for name in reader.fieldnames or []}
    except (TypeError, ValueError):   # a short row, or a cell that is not a number
        return {}


def _column(cells: list[str]) -> list[int] | list[float]:
    try:
        return [int(c) for c in cells]
    except ValueError:
        return [float(c) for c in cells]


def stem_trainer(normalisation: str) -> type[StemTrainer]:
    """A :class:`StemTrainer` class whose new runs train with ``normalisation``."""
    balance_target(normalisation, source="--colour-balance")
    return type("StemTrainer", (StemTrainer,), {"normalisation": normalisation})

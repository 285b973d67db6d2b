"""The ultralytics detection trainer, validating the way the appliance runs the model.

Stock ultralytics validates on rectangular batches: a 1280x720 image becomes 640x384
rather than 640x640. The appliance letterboxes every frame to the square ``imgsz`` the
model was exported at, and FastMLCA's MLCA layer is exact (and exportable) only there:
at 640x384 its 5x5 grid no longer divides the 12-row stride-32 map. So validation here,
which picks ``best.pt`` and reports the final metrics, uses square letterboxed images,
for FastMLCA and the plain YOLOv8 baseline alike.

Imports ultralytics at module level: import this module only when training.
"""

from __future__ import annotations

import logging
from copy import copy

from ultralytics.data import build_yolo_dataset
from ultralytics.models.yolo.detect import DetectionTrainer
from ultralytics.utils.torch_utils import unwrap_model

logger = logging.getLogger(__name__)


class StemTrainer(DetectionTrainer):
    """``DetectionTrainer`` whose validation set is letterboxed to the square ``imgsz``."""

    def build_dataset(self, img_path: str, mode: str = "train", batch: int | None = None):
        if mode == "train":
            return super().build_dataset(img_path, mode, batch)
        gs = max(int(unwrap_model(self.model).stride.max()), 32)
        cfg = copy(self.args)
        cfg.rect = False  # ultralytics ORs cfg.rect in; --rect is for the training batches only
        return build_yolo_dataset(cfg, img_path, batch, self.data, mode=mode, rect=False, stride=gs)

"""Write synthetic scenes as a YOLO data set, with depth and ground truth beside it.

Layout (ultralytics trains on it as it is)::

    DIR/data.yaml                       path, train/val/test, names {0: stem}
    DIR/images/{train,val,test}/NAME.jpg
    DIR/labels/{train,val,test}/NAME.txt   "0 cx cy w h", normalised, labelled stems only
    DIR/depth/{train,val,test}/NAME.png    16-bit depth in mm aligned to colour, 0 = invalid
    DIR/gt/{train,val,test}/NAME.json      every stem's truth, intrinsics, lighting, seed

Scene i goes to train, val or test by i mod 10 (8:1:1, as the paper splits).
Colour is stored as JPEG quality 95: the scene already carries its own camera
JPEG step, and PNG would make a 3,000-image set several GB.
"""

from __future__ import annotations

import json
import logging
from dataclasses import asdict
from pathlib import Path

import cv2
import numpy as np
import yaml

from edge.sim.scene import Scene, SceneOptions, render_scene

logger = logging.getLogger(__name__)

SPLITS = ("train", "val", "test")
CLASS_NAMES = {0: "stem"}


def split_of(index: int) -> str:
    r = index % 10
    return "train" if r < 8 else ("val" if r == 8 else "test")


def scene_seed(base_seed: int, index: int) -> int:
    """Independent, reproducible seed of scene ``index`` in the set made from ``base_seed``."""
    return int(np.random.SeedSequence([int(base_seed), int(index)]).generate_state(1)[0])


def yolo_label_lines(scene: Scene) -> list[str]:
    w, h = scene.frame.intrinsics.width_px, scene.frame.intrinsics.height_px
    lines = []
    for s in scene.labelled:
        x1, y1, x2, y2 = s.box_xyxy_px
        lines.append(f"0 {(x1 + x2) / 2 / w:.6f} {(y1 + y2) / 2 / h:.6f} {(x2 - x1) / w:.6f} {(y2 - y1) / h:.6f}")
    return lines


def truth_json(scene: Scene) -> dict:
    intr = scene.frame.intrinsics
    return {
        "seed": scene.seed,
        "intrinsics": asdict(intr),
        "lighting": asdict(scene.lighting) if scene.lighting else None,
        "stems": [
            {
                "box_xyxy_px": list(s.box_xyxy_px),
                "labelled": s.labelled,
                "reason": s.reason,
                "visible_fraction": round(s.visible_fraction, 4),
                "pick_uv_px": None if not s.labelled else list(s.pick_uv_px),
                "pick_xyz_cam_mm": None if not s.labelled else list(s.pick_xyz_cam_mm),
                "radius_mm": s.radius_mm,
                "length_mm": s.length_mm,
            }
            for s in scene.stems
        ],
    }


def write_scene(out: Path, index: int, base_seed: int, options: SceneOptions | None = None) -> int:
    """Render scene ``index`` and write its four files; returns its labelled-stem count."""
    split = split_of(index)
    name = f"scene_{index:06d}"
    scene = render_scene(scene_seed(base_seed, index), options, seq=index)
    cv2.imwrite(str(out / "images" / split / f"{name}.jpg"), scene.frame.bgr, [cv2.IMWRITE_JPEG_QUALITY, 95])
    cv2.imwrite(str(out / "depth" / split / f"{name}.png"), scene.frame.depth_mm)
    lines = yolo_label_lines(scene)
    (out / "labels" / split / f"{name}.txt").write_text("\n".join(lines) + ("\n" if lines else ""))
    (out / "gt" / split / f"{name}.json").write_text(json.dumps(truth_json(scene)))
    return len(lines)


def prepare(out: Path, *, made_by: dict | None = None) -> Path:
    """Create the data set's folders and its ``data.yaml``; ``made_by`` (the scenes' condition, seed and count)
    goes in it as ``synth``, so that a model card can say which scenes its training saw."""
    out = Path(out).resolve()
    for kind in ("images", "labels", "depth", "gt"):
        for split in SPLITS:
            (out / kind / split).mkdir(parents=True, exist_ok=True)
    data = {"path": str(out), "train": "images/train", "val": "images/val", "test": "images/test",
            "names": CLASS_NAMES}
    if made_by:
        data["synth"] = dict(made_by)
    (out / "data.yaml").write_text(
        "# Synthetic D455 stem data set (tomato-edge synth). 'path' is absolute:\n"
        "# edit it if you move the folder.\n" + yaml.safe_dump(data, sort_keys=False))
    return out


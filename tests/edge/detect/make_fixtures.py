"""Record the raw-output fixture of the decode/NMS tests (run once, by hand).

    .venv/bin/python tests/edge/detect/make_fixtures.py

Builds the same random-weight YOLOv8n the backend tests use, runs ultralytics' own
preprocessing and PyTorch forward on one synthetic 1280x720 frame, and stores the raw
(1, 5, anchors) output together with what ultralytics' ``non_max_suppression`` and
``scale_boxes`` make of it, for each threshold setting in ``SETTINGS``. The tests
then check our NumPy postprocess against those boxes with no runtime and no torch.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import numpy as np

os.environ.setdefault("YOLO_OFFLINE", "1")

OUT = Path(__file__).resolve().parent / "data" / "yolov8n_raw_320.npz"
IMGSZ = 320
FRAME_HW = (720, 1280)
#: (conf, iou, max_det) recorded
SETTINGS = [(0.25, 0.45, 32), (0.05, 0.7, 300)]


def main() -> int:
    import torch
    from ultralytics.data.augment import LetterBox
    from ultralytics.utils import ops
    from ultralytics.utils.nms import non_max_suppression

    from tomato_edge_tools.bench_detector import build_random_yolo, model_yaml, synthetic_frame

    yaml_path, scale = model_yaml("yolov8n")
    with tempfile.TemporaryDirectory() as tmp:
        yolo = build_random_yolo(yaml_path, tmp, imgsz=IMGSZ, scale=scale)
    frame = synthetic_frame(11, FRAME_HW)
    img = LetterBox((IMGSZ, IMGSZ), auto=False)(image=frame)
    x = torch.from_numpy(np.ascontiguousarray(img[..., ::-1].transpose(2, 0, 1)[None])).float() / 255
    with torch.no_grad():
        raw = yolo.model.eval()(x)[0]
    record = {"raw": raw.numpy().astype(np.float32), "src_hw": np.array(FRAME_HW), "imgsz": np.array(IMGSZ),
              "settings": np.array(SETTINGS, np.float64)}
    for k, (conf, iou, max_det) in enumerate(SETTINGS):
        det = non_max_suppression(raw.clone(), conf_thres=conf, iou_thres=iou, max_det=int(max_det))[0]
        boxes = ops.scale_boxes((IMGSZ, IMGSZ), det[:, :4].clone(), FRAME_HW).numpy()
        record[f"xyxy_{k}"] = boxes.astype(np.float32)
        record[f"score_{k}"] = det[:, 4].numpy().astype(np.float32)
        record[f"class_{k}"] = det[:, 5].numpy().astype(np.int64)
        print(f"conf {conf} iou {iou} max_det {max_det}: {len(det)} boxes")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(OUT, **record)
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

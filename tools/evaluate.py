"""``tomato-edge model eval``: P, R, mAP50 and mAP50-95 of an ONNX or OpenVINO artefact.

The model runs through the appliance's own detector (``edge.detect``: card check,
letterbox, runtime backend, decode, NMS, rescale), so the numbers are those of the
code that runs on the harvester, not of a PyTorch stand-in. Predictions are
matched to the labels and scored as ultralytics' ``val`` does
(:mod:`tomato_edge_tools._eval_metrics`), with its thresholds: confidence 0.001,
NMS IoU 0.7, at most 300 boxes per image. The runtime's own ``conf_threshold``
(0.25) is for picking, not for a precision-recall curve.

Where boxes are compared (``--boxes``):

- ``input`` (default): in the letterboxed network input, unclipped, as
  ultralytics' val does. The runtime's letterbox, inference, decode and NMS run
  unchanged; only its final rescale to the frame is left out, and the labels are
  letterboxed instead. Use ultralytics' val with ``rect=False`` (square
  letterbox, as here) to compare: the two agree to well within 0.01.
- ``image``: in frame pixels, exactly the :class:`~edge.types.Detections` the
  appliance reports, boxes clipped to the frame. A box that reaches past the
  frame edge overlaps its label more once clipped, so mAP can come out a little
  higher than ultralytics'.

The last stdout line is one JSON object with ``precision``, ``recall``, ``mAP50``,
``mAP50_95``, ``images``, ``backend``, ``model`` and ``split``. Needs no torch.

Held-out conditions (``--condition NAME``, repeatable, or ``--conditions all``; the
names of :data:`edge.sim.conditions.CONDITIONS`, plus ``default``) need no data
set: ``--scenes`` scenes of each condition are rendered on the fly from
``--scene-seed`` and scored apart, one row each under ``conditions`` in the JSON
(the top-level figures are the first row's).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import time
from pathlib import Path

import numpy as np

from edge.errors import ConfigError
from tomato_edge_tools._condition_args import add_condition_arguments, requested_conditions
from tomato_edge_tools._eval_data import DataSet, load_data_yaml, read_labels, xywhn_to_xyxy
from tomato_edge_tools._eval_metrics import DetectionStats

logger = logging.getLogger(__name__)

#: ultralytics' val defaults: a full precision-recall curve needs nearly every box.
EVAL_CONF = 0.001
EVAL_IOU = 0.7
EVAL_MAX_DET = 300

BOX_SPACES = ("input", "image")
#: ``--colour-balance`` choices: those of ``detector.colour_balance``.
COLOUR_BALANCES = ("model", "grey_world", "none")

#: Artefact suffix -> the backend that runs it when --backend is auto.
AUTO_BACKEND = {".onnx": "onnxruntime", ".xml": "openvino"}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add this command's options to ``parser`` (the CLI's ``model eval`` subparser)."""
    parser.add_argument("--model", required=True, type=Path,
                        help="the .onnx or OpenVINO .xml artefact, with its card beside it")
    parser.add_argument("--data", type=Path, default=None,
                        help="data set YAML (YOLO format); not needed with --condition")
    parser.add_argument("--split", default="val", help="split to evaluate on (default: val)")
    parser.add_argument("--backend", default="auto", choices=["auto", "onnxruntime", "openvino"],
                        help="runtime backend; auto: onnxruntime for .onnx, openvino for .xml")
    parser.add_argument("--threads", type=int, default=2, help="runtime intra-op threads (default: 2)")
    parser.add_argument("--device", default="CPU", help="OpenVINO device (default: CPU)")
    parser.add_argument("--colour-balance", choices=COLOUR_BALANCES, default="model",
                        help="detector.colour_balance: the card's normalisation (default), grey_world "
                             "(frames balanced to the simulator's, for a plain model too) or none (plain x/255)")
    parser.add_argument("--conf", type=float, default=EVAL_CONF,
                        help=f"score threshold (default: {EVAL_CONF}, as ultralytics val)")
    parser.add_argument("--iou", type=float, default=EVAL_IOU,
                        help=f"NMS IoU threshold (default: {EVAL_IOU}, as ultralytics val)")
    parser.add_argument("--max-det", type=int, default=EVAL_MAX_DET,
                        help=f"boxes kept per image (default: {EVAL_MAX_DET})")
    parser.add_argument("--box-merge-iou", type=float, default=None, metavar="IOU",
                        help="box voting after NMS at this IoU, as detector.box_merge_iou does at run time "
                             "(default: none, plain NMS as ultralytics val)")
    parser.add_argument("--test-time-flip", action="store_true",
                        help="run the network on each image and its mirror image and fuse the outputs, as "
                             "detector.test_time_flip does at run time (default: off)")
    parser.add_argument("--boxes", choices=BOX_SPACES, default="input",
                        help="compare boxes in the letterboxed input as ultralytics does (default), or "
                             "in frame pixels as the appliance reports them")
    parser.add_argument("--limit", type=int, default=None,
                        help="evaluate only the first N images of the split (quick checks)")
    add_condition_arguments(parser, scored="synthetic scenes, rendered on the fly,")
    parser.add_argument("--scenes", type=int, default=30, help="scenes per condition (default: 30)")
    parser.add_argument("--scene-seed", type=int, default=20000,
                        help="seed of each condition's first scene (default: 20000)")
    parser.add_argument("--json", action="store_true", help="print only the JSON result")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def resolve_backend(model: Path, backend: str) -> str:
    """The backend that runs ``model``: ``backend`` itself, or by suffix when "auto".

    Raises
    ------
    ConfigError
        Auto with a suffix that is neither .onnx nor .xml, or ONNX Runtime asked to
        run OpenVINO IR.
    """
    suffix = model.suffix.lower()
    if backend == "auto":
        try:
            return AUTO_BACKEND[suffix]
        except KeyError:
            raise ConfigError(f"--model {str(model)!r}: expected an .onnx or OpenVINO .xml artefact") from None
    if backend == "onnxruntime" and suffix != ".onnx":
        raise ConfigError(f"--backend onnxruntime runs .onnx artefacts, not {str(model)!r}")
    return backend


def _check_thresholds(conf: float, iou: float, max_det: int, threads: int, merge_iou: float | None = None) -> None:
    if not (math.isfinite(conf) and 0.0 <= conf <= 1.0):
        raise ConfigError(f"--conf must be in [0, 1], got {conf}")
    if not (math.isfinite(iou) and 0.0 <= iou <= 1.0):
        raise ConfigError(f"--iou must be in [0, 1], got {iou}")
    if merge_iou is not None and not (math.isfinite(merge_iou) and 0.0 <= merge_iou <= 1.0):
        raise ConfigError(f"--box-merge-iou must be in [0, 1], got {merge_iou}")
    if not 1 <= max_det <= EVAL_MAX_DET:
        raise ConfigError(f"--max-det must be in 1..{EVAL_MAX_DET}, got {max_det}")
    if not 1 <= threads <= 64:
        raise ConfigError(f"--threads must be in 1..64, got {threads}")


def open_detector(model: Path, backend: str, *, threads: int = 2, device: str = "CPU",
                  conf: float = EVAL_CONF, iou: float = EVAL_IOU, max_det: int = EVAL_MAX_DET,
                  colour_balance: str = "model", merge_iou: float | None = None, flip: bool = False):
    """The runtime's detector for ``model``, with evaluation thresholds (box voting at ``merge_iou``, the
    test-time flip with ``flip``).

    Raises
    ------
    ModelError
        Missing runtime, missing or mismatching card, corrupt artefact.
    """
    from edge.detect.registry import build_detector
    from edge.detect.settings import DetectorConfig

    if backend == "openvino":
        from edge.detect.openvino_telemetry import disable_openvino_telemetry

        disable_openvino_telemetry()
    cfg = DetectorConfig(backend=backend, model_path=str(model), threads=threads, device=device,
                         conf_threshold=conf, iou_threshold=iou, max_detections=max_det,
                         box_merge_iou=merge_iou, colour_balance=colour_balance, warmup_runs=1,
                         test_time_flip=flip)
    return build_detector(cfg)


def _first_images(ds: DataSet, split: str, limit: int | None) -> list[Path]:
    images = ds.images(split)
    if limit is None:
        return images
    if limit < 1:
        raise ConfigError(f"--limit must be at least 1, got {limit}")
    return images[:limit]


def _check_classes(card, ds: DataSet, model: Path) -> None:
    """The card's classes must be the data set's, in number; a differing name is only warned of."""
    if len(card.class_names) != len(ds.names):
        raise ConfigError(f"model {model} has {len(card.class_names)} classes {card.class_names} but "
                          f"data set {ds.yaml_path} has {len(ds.names)}: {ds.names}")
    if card.class_names != ds.names:
        logger.warning("class names differ: model %s, data set %s (matched by id)", card.class_names, ds.names)


def score_image(detector, stats: DetectionStats, bgr: np.ndarray, cls: np.ndarray, xywhn: np.ndarray, *,
                boxes: str, conf: float, iou: float, max_det: int, nc: int, merge_iou: float | None = None) -> None:
    """Detect on one image and add its predictions and labels to ``stats``, in the ``boxes`` space."""
    geometry = detector.preprocess(bgr)
    raw = detector.infer()
    if boxes == "image":
        dets = detector.postprocess(raw, geometry)
        h, w = bgr.shape[:2]
        stats.add(dets.xyxy_px, dets.score, dets.class_id, xywhn_to_xyxy(xywhn, w, h), cls)
    else:
        stats.add(*input_space_predictions(raw, conf=conf, iou=iou, max_det=max_det, nc=nc, merge_iou=merge_iou),
                  labels_in_input(xywhn, geometry), cls)


def evaluate_model(model: str | Path, data: DataSet | str | Path, *, split: str = "val",
                   backend: str = "auto", threads: int = 2, device: str = "CPU",
                   conf: float = EVAL_CONF, iou: float = EVAL_IOU, max_det: int = EVAL_MAX_DET,
                   boxes: str = "input", limit: int | None = None, progress: bool = True,
                   colour_balance: str = "model", merge_iou: float | None = None, flip: bool = False) -> dict:
    """Run ``model`` over a split with the runtime's detector and score it.

    Parameters
    ----------
    model : path
        .onnx or .xml artefact with its card.
    data : DataSet or path
        The data set, or its YAML.
    split : str
        "train", "val" or "test".
    backend : str
        "auto", "onnxruntime" or "openvino".
    threads, device, colour_balance
        Runtime settings (see ``DetectorConfig``).
    conf, iou, max_det
        Decode and NMS settings; the defaults are ultralytics' val defaults.
    merge_iou : float, optional
        Box voting after NMS at this IoU (``detector.box_merge_iou``); None: plain
        NMS, as ultralytics' val.
    flip : bool
        The test-time flip (``detector.test_time_flip``).
    boxes : str
        "input" (letterboxed, as ultralytics) or "image" (frame pixels, clipped).
    limit : int, optional
        Only the first ``limit`` images.
    progress : bool
        Show a progress bar on stderr.

    Returns
    -------
    dict
        ``precision``, ``recall``, ``mAP50``, ``mAP50_95``, ``images``, ``labels``,
        ``predictions``, ``backend``, ``model``, ``split``, ``imgsz``, ``seconds``.

    Raises
    ------
    ConfigError
        Bad data set or split, or classes that disagree with the card.
    ModelError
        The artefact cannot be loaded or run.
    """
    model = Path(model)
    if not model.is_file():
        raise ConfigError(f"--model {str(model)!r}: no such file")
    _check_thresholds(conf, iou, max_det, threads, merge_iou)
    if boxes not in BOX_SPACES:
        raise ConfigError(f"--boxes must be one of {BOX_SPACES}, got {boxes!r}")
    backend = resolve_backend(model, backend)
    ds = data if isinstance(data, DataSet) else load_data_yaml(data)
    images = _first_images(ds, split, limit)
    detector = open_detector(model, backend, threads=threads, device=device, conf=conf, iou=iou,
                             max_det=max_det, colour_balance=colour_balance, merge_iou=merge_iou, flip=flip)
    card = detector.card
    _check_classes(card, ds, model)

    t0 = time.perf_counter()
    stats, skipped = _score_images(detector, images, len(ds.names), desc=f"eval {model.name} ({backend})",
                                   progress=progress, boxes=boxes, conf=conf, iou=iou, max_det=max_det,
                                   merge_iou=merge_iou)
    seconds = time.perf_counter() - t0
    result = stats.summary()
    result.update({
        "backend": backend,
        "runtime": detector.engine.name,
        "model": str(model),
        "model_precision": card.precision,
        "split": split,
        "data": str(ds.yaml_path),
        "imgsz": card.imgsz,
        "input_hw": list(card.network_hw),
        "normalisation": card.normalisation,
        "colour_balance": colour_balance,
        "input_normalisation": detector.input_normalisation,
        "conf": conf,
        "iou": iou,
        "box_merge_iou": merge_iou,
        "test_time_flip": flip,
        "boxes": boxes,
        "skipped_images": skipped,
        "seconds": round(seconds, 2),
    })
    logger.info("%s on %s/%s (%d images): P %.4f R %.4f mAP50 %.4f mAP50-95 %.4f",
                model.name, ds.yaml_path.name, split, result["images"], result["precision"],
                result["recall"], result["mAP50"], result["mAP50_95"])
    return result


def _score_images(detector, images: list[Path], n_names: int, *, desc: str, progress: bool,
                  **score_kw) -> tuple[DetectionStats, int]:
    """Detect on each image file and score it against its labels; ``(stats, images that could not be read)``.

    ``score_kw``: :func:`score_image`'s box space and thresholds.
    """
    import cv2
    from tqdm import tqdm

    stats = DetectionStats()
    skipped = 0
    nc = len(detector.card.class_names)
    for image in tqdm(images, desc=desc, unit="img", file=sys.stderr, disable=not progress, dynamic_ncols=True):
        bgr = cv2.imread(str(image), cv2.IMREAD_COLOR)
        if bgr is None:
            logger.warning("cannot read image %s: skipped", image)
            skipped += 1
            continue
        cls, xywhn = read_labels(image, n_names)
        score_image(detector, stats, bgr, cls, xywhn, nc=nc, **score_kw)
    return stats, skipped


def input_space_predictions(raw: np.ndarray, *, conf: float, iou: float, max_det: int, nc: int,
                            merge_iou: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The runtime's decode and NMS (box voting at ``merge_iou``) of one raw output, boxes left in input pixels.

    Returns
    -------
    xyxy : ndarray, shape (K, 4)
    score : ndarray, shape (K,)
    class_id : ndarray, shape (K,)
        Best score first, as ultralytics' NMS gives them.
    """
    from edge.detect.postprocess import decode_yolov8, suppress

    xyxy, score, class_id = decode_yolov8(raw, conf_threshold=conf, nc=nc)
    if not score.size:
        return xyxy, score, class_id
    kept, keep = suppress(xyxy, score, class_id, iou_threshold=iou, max_det=max_det, merge_iou=merge_iou)
    return kept, score[keep], class_id[keep]


def labels_in_input(xywhn: np.ndarray, geometry) -> np.ndarray:
    """Normalised labels of a frame as [x1, y1, x2, y2] pixels of its letterboxed input.

    As ultralytics' val: scaled to the resized image, shifted by the padding.

    Examples
    --------
    >>> from edge.detect.preprocess import letterbox_geometry
    >>> g = letterbox_geometry((720, 1280), 640)
    >>> labels_in_input(np.array([[0.5, 0.5, 0.5, 0.5]]), g).tolist()
    [[160.0, 230.0, 480.0, 410.0]]
    """
    rh, rw = geometry.resized_hw
    xyxy = xywhn_to_xyxy(xywhn, rw, rh)
    xyxy[:, 0::2] += geometry.left
    xyxy[:, 1::2] += geometry.top
    return xyxy


def main(args: argparse.Namespace) -> int:
    """Evaluate; print the JSON result as the last stdout line; 0 on success."""
    model = Path(args.model)
    if not model.is_file():
        raise ConfigError(f"--model {str(model)!r}: no such file")
    _check_thresholds(args.conf, args.iou, args.max_det, args.threads, args.box_merge_iou)
    resolve_backend(model, args.backend)
    if args.condition or args.conditions:
        return _main_conditions(args)
    if args.data is None:
        raise ConfigError("--data is needed (or --condition NAME to score synthetic conditions)")
    data = load_data_yaml(args.data)
    result = evaluate_model(model, data, split=args.split, backend=args.backend,
                            threads=args.threads, device=args.device, conf=args.conf,
                            iou=args.iou, max_det=args.max_det, boxes=args.boxes, limit=args.limit,
                            progress=not args.no_progress, colour_balance=args.colour_balance,
                            merge_iou=args.box_merge_iou, flip=args.test_time_flip)
    if not args.json:
        print(f"{model.name} on {data.yaml_path.name}/{args.split}: {result['images']} images, "
              f"{result['labels']} labels | P {result['precision']:.4f}  R {result['recall']:.4f}  "
              f"mAP50 {result['mAP50']:.4f}  mAP50-95 {result['mAP50_95']:.4f} ({result['runtime']})")
    print(json.dumps({k: (round(v, 6) if isinstance(v, float) else v) for k, v in result.items()}))
    return 0


def metrics_for_card(result: dict) -> dict[str, float]:
    """The evaluation figures a model card keeps (``ModelCard.metrics``)."""
    keys = ("precision", "recall", "mAP50", "mAP50_95", "images")
    return {k: round(float(result[k]), 6) for k in keys if k in result and np.isfinite(result[k])}


def evaluate_conditions(model: str | Path, names: list[str], *, scenes: int = 30, seed: int = 20000,
                        backend: str = "auto", threads: int = 2, device: str = "CPU", conf: float = EVAL_CONF,
                        iou: float = EVAL_IOU, max_det: int = EVAL_MAX_DET, boxes: str = "input",
                        progress: bool = True, colour_balance: str = "model",
                        merge_iou: float | None = None, flip: bool = False) -> list[dict]:
    """Score ``model`` on ``scenes`` rendered scenes of each condition, apart.

    Parameters
    ----------
    model : path
        .onnx or .xml artefact with its card; one class.
    names : list of str
        Conditions of :mod:`edge.sim.conditions` ("default" for the default scenes).
    scenes, seed : int
        Scenes per condition, from seed ``seed`` upwards (the same scenes' layout for
        every condition).
    backend, threads, device, conf, iou, max_det, boxes, colour_balance, merge_iou, flip
        As :func:`evaluate_model`.
    progress : bool
        Show a progress bar on stderr.

    Returns
    -------
    list of dict
        One per condition: ``condition`` and the figures of :func:`evaluate_model`'s
        summary (``precision``, ``recall``, ``mAP50``, ``mAP50_95``, ``images``, ``labels``).
    """
    from tqdm import tqdm

    from edge.sim.conditions import condition
    from edge.sim.scene import render_scene
    from tomato_edge_tools._eval_data import scene_labels

    if scenes < 1:
        raise ConfigError(f"--scenes must be at least 1, got {scenes}")
    _check_thresholds(conf, iou, max_det, threads, merge_iou)
    options = {n: condition(n) for n in names}
    detector = open_detector(Path(model), resolve_backend(Path(model), backend), threads=threads, device=device,
                             conf=conf, iou=iou, max_det=max_det, colour_balance=colour_balance, merge_iou=merge_iou,
                             flip=flip)
    nc = len(detector.card.class_names)
    rows = []
    bar = tqdm(total=scenes * len(names), desc=f"eval {Path(model).name} conditions", unit="img",
               file=sys.stderr, disable=not progress)
    for name in names:
        stats = DetectionStats()
        for i in range(scenes):
            scene = render_scene(seed + i, options[name], seq=i)
            cls, xywhn = scene_labels(scene)
            score_image(detector, stats, scene.frame.bgr, cls, xywhn, boxes=boxes, conf=conf, iou=iou,
                        max_det=max_det, nc=nc, merge_iou=merge_iou)
            bar.update()
        rows.append({"condition": name, **stats.summary()})
    bar.close()
    return rows


def _main_conditions(args: argparse.Namespace) -> int:
    try:
        names = requested_conditions(args)
    except SystemExit as e:  # this command reports every bad option as a configuration error
        raise ConfigError(str(e.code)) from None
    t0 = time.perf_counter()
    rows = evaluate_conditions(args.model, names, scenes=args.scenes, seed=args.scene_seed, backend=args.backend,
                               threads=args.threads, device=args.device, conf=args.conf, iou=args.iou,
                               max_det=args.max_det, boxes=args.boxes, progress=not args.no_progress,
                               colour_balance=args.colour_balance, merge_iou=args.box_merge_iou,
                               flip=args.test_time_flip)
    out = {k: rows[0][k] for k in ("precision", "recall", "mAP50", "mAP50_95", "images", "labels")}
    from edge.detect.card import load_card

    card = load_card(args.model)
    out.update(model=str(args.model), model_sha256=card.sha256[:12], trained_on=card.training_data,
               input_size=card.describe_input(),
               backend=resolve_backend(Path(args.model), args.backend),
               normalisation=card.normalisation, colour_balance=args.colour_balance,
               input_normalisation=input_normalisation(card, args.colour_balance, args.model),
               scenes_per_condition=args.scenes, scene_seed=args.scene_seed, boxes=args.boxes,
               box_merge_iou=args.box_merge_iou, test_time_flip=args.test_time_flip, conditions=rows,
               seconds=round(time.perf_counter() - t0, 2))
    if not args.json:
        for r in rows:
            print(f"{r['condition']:<18} {r['images']:>4} images {r['labels']:>4} labels | P {r['precision']:.4f}  "
                  f"R {r['recall']:.4f}  mAP50 {r['mAP50']:.4f}  mAP50-95 {r['mAP50_95']:.4f}")
    print(json.dumps(_rounded(out)))
    return 0


def input_normalisation(card, colour_balance: str, source) -> str:
    """What the detector feeds its network for this card and ``--colour-balance``, as a card names it."""
    from edge.detect.colour import normalisation_name
    from edge.detect.settings import DetectorConfig
    from edge.detect.yolo import input_balance

    return normalisation_name(input_balance(card, DetectorConfig(colour_balance=colour_balance), source=source))


def _rounded(v):
    if isinstance(v, float):
        return round(v, 6)
    if isinstance(v, dict):
        return {k: _rounded(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_rounded(x) for x in v]
    return v

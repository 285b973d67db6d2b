"""``tomato-edge model train-stem-map``: train the stem map on synthetic scenes (train extra).

For every labelled stem of the training scenes the box is cropped as the picking
path crops it (:func:`edge.picking.roi.crop_bounds`, ``picking.roi_margin_px``) and
turned into the stem map's input (:func:`edge.picking.stem_map.map_inputs`); the
target is the stem's true mask in the box, area-averaged to the same 24 x 24 patch
(the share of each patch pixel that is stem). Each training box's edges are first
moved at random by up to ``--box-jitter`` of its size (default 0.15), as a
detector's boxes differ from the true ones; the validation boxes are the true ones.
A small fully convolutional network
(3x3 convolutions dilated 1, 2, 4 and 8, so that every output sees the whole patch)
is trained on the per-pixel binary cross-entropy; boxes are flipped left-right and
up-down at random, as the stem's geometry allows.

The validation scenes (``--val-seed``, far from the training seeds and from the
seeds the closing evaluations use) give the figures in the card:

* ``val_iou_median``: the median IoU of the stem's mask as the picking path takes
  it from the map (:func:`edge.picking.stem_map.mask_from_map`) with its true mask;
* ``val_centre_on_stem``: the share of stems whose most probable pixel on the
  box's centre row lies within 2 px of the true stem (where the picking point will
  be looked for).

The model is exported to ONNX (with the sigmoid, so it gives probabilities) and its
card, and read back through :class:`edge.picking.stem_map.StemMap`, whose maps must
agree with torch's. The last line on stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

import numpy as np

from edge.errors import ModelError, TomatoEdgeError
from tomato_edge_tools._learned_export import add_scene_arguments, collect_each, scene_options

logger = logging.getLogger(__name__)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--count", type=int, default=16000, help="training stems (default 16000)")
    parser.add_argument("--seed", type=int, default=40000, help="seed of the first training scene (default 40000)")
    parser.add_argument("--val-count", type=int, default=1200, help="validation stems (default 1200)")
    parser.add_argument("--val-seed", type=int, default=60000, help="seed of the first validation scene (default 60000)")
    parser.add_argument("--box-jitter", type=float, default=0.15,
                        help="move each edge of a training box by up to this share of the box's size, at random, "
                             "as a detector's boxes differ from the true ones (default 0.15; 0: the true boxes)")
    add_scene_arguments(parser)
    parser.add_argument("--curve", default="", metavar="N,N,...",
                        help="also train on the first N training stems for each N and report the held-out "
                             "figures of each (a learning curve by data size; the full set is the last point)")
    parser.add_argument("--curve-count", type=int, default=400,
                        help="stems per held-out condition scored for the learning curve (default 400)")
    parser.add_argument("--width", type=int, default=16, help="channels of the network's first layers (default 16)")
    parser.add_argument("--epochs", type=int, default=20, help="training epochs (default 20)")
    parser.add_argument("--batch", type=int, default=64, help="boxes per batch (default 64)")
    parser.add_argument("--lr", type=float, default=3e-3, help="peak learning rate of the one-cycle schedule")
    parser.add_argument("--threads", type=int, default=None, help="torch CPU threads (default: torch's choice)")
    parser.add_argument("--config", default=None, help="YAML config whose picking section is used")
    parser.add_argument("--out", default="stem_map.onnx", help="model file to write, with its card beside it")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars on stderr")


def _check_args(args) -> None:
    for name in ("count", "val_count", "width", "epochs", "batch"):
        if getattr(args, name) < 1:
            raise SystemExit(f"--{name.replace('_', '-')} must be >= 1, got {getattr(args, name)}")
    if not args.lr > 0:
        raise SystemExit(f"--lr must be > 0, got {args.lr}")
    if not 0.0 <= args.box_jitter <= 0.5:
        raise SystemExit(f"--box-jitter must be in [0, 0.5], got {args.box_jitter}")
    if args.threads is not None and args.threads < 1:
        raise SystemExit(f"--threads must be >= 1, got {args.threads}")
    if args.curve_count < 1:
        raise SystemExit(f"--curve-count must be >= 1, got {args.curve_count}")
    curve_sizes(args)
    if Path(args.out).suffix != ".onnx":
        raise SystemExit(f"--out must name an .onnx file, got {args.out!r}")


def curve_sizes(args) -> list[int]:
    """The training-set sizes of ``--curve``, below ``--count``, ascending; a usage error if malformed."""
    try:
        sizes = sorted({int(t) for t in args.curve.split(",") if t.strip()})
    except ValueError:
        raise SystemExit(f"--curve must be stem counts separated by commas, got {args.curve!r}") from None
    if any(n < 1 or n >= args.count for n in sizes):
        raise SystemExit(f"--curve sizes must lie between 1 and --count ({args.count}) exclusive, got {args.curve!r}")
    return sizes


def collect(count: int, seed: int, config, *, progress: bool = True, desc: str = "stems",
            box_jitter: float = 0.0, options=None) -> dict:
    """Inputs and targets of ``count`` labelled stems, cropped as the picking path crops them.

    With ``box_jitter`` > 0 each box is first moved by :func:`jitter_box` (drawn from
    ``seed``), so that the model learns to find the stem in boxes that are not its own.

    Returns ``patches`` (n, IN_CHANNELS, P, P) float16, ``target`` (n, P, P) float16
    (the stem's share of each patch pixel), and per stem its true mask in the box
    (``box_masks``, a list of bool arrays) and the box's centre row in box pixels
    (``centre_rows``), for the validation figures. Stems whose ROI the path would
    refuse as too small are left out. ``options`` are the scenes' (default: the
    default scene).
    """
    import cv2
    from tqdm import tqdm

    from edge.picking.learned import PATCH_PX
    from edge.picking.roi import box_in_roi, crop_bounds
    from edge.picking.stem_map import IN_CHANNELS, map_inputs
    from edge.sim.scene import SceneOptions
    from tomato_edge_tools.eval_picking import iter_stems, jitter_box

    pc = config.picking
    patches = np.zeros((count, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float16)
    target = np.zeros((count, PATCH_PX, PATCH_PX), np.float16)
    box_masks, centre_rows = [], []
    n = 0
    rng = np.random.default_rng(seed)
    bar = tqdm(total=count, file=sys.stderr, disable=not progress, desc=desc, unit="stem")
    for scene, stems in iter_stems(count, seed, options or SceneOptions()):
        frame = scene.frame
        for truth in stems:
            bar.update(1)
            box_xyxy = truth.box_xyxy_px
            if box_jitter > 0:
                box_xyxy = jitter_box(box_xyxy, frame.bgr.shape[:2], box_jitter, rng)
            bounds = crop_bounds(box_xyxy, frame.bgr.shape[:2], margin_px=pc.roi_margin_px)
            c0, r0, c1, r1 = bounds
            if c1 - c0 < pc.min_roi_px or r1 - r0 < pc.min_roi_px:
                continue
            box, v_c, _ = box_in_roi(box_xyxy, bounds)
            bc0, br0, bc1, br1 = box
            roi, depth_roi = frame.bgr[r0:r1, c0:c1], frame.depth_mm[r0:r1, c0:c1]
            patches[n] = map_inputs(roi, depth_roi, box, window_mm=pc.depth_window_mm)[0]
            # A copy: a view would keep the scene's whole-image mask alive for every stem.
            in_box = truth.mask[r0:r1, c0:c1][br0:br1, bc0:bc1].copy()
            target[n] = cv2.resize(in_box.astype(np.float32), (PATCH_PX, PATCH_PX), interpolation=cv2.INTER_AREA)
            box_masks.append(in_box)
            centre_rows.append(int(round(v_c)) - br0)
            n += 1
    bar.close()
    return {"patches": patches[:n], "target": target[:n], "box_masks": box_masks, "centre_rows": centre_rows}


def build_net(width: int):
    """The stem map's network: dilated 3x3 convolutions to a per-pixel logit (no sigmoid)."""
    from torch import nn

    from edge.picking.stem_map import IN_CHANNELS

    w = width
    return nn.Sequential(
        nn.Conv2d(IN_CHANNELS, w, 3, padding=1), nn.ReLU(),
        nn.Conv2d(w, w, 3, padding=2, dilation=2), nn.ReLU(),
        nn.Conv2d(w, 2 * w, 3, padding=4, dilation=4), nn.ReLU(),
        nn.Conv2d(2 * w, 2 * w, 3, padding=8, dilation=8), nn.ReLU(),
        nn.Conv2d(2 * w, w, 3, padding=1), nn.ReLU(),
        nn.Conv2d(w, 1, 1))


def train(data: dict, args, *, progress: bool = True):
    """Train the network on ``data``; returns it in eval mode."""
    import torch
    from tqdm import tqdm

    torch.manual_seed(0)
    if args.threads:
        torch.set_num_threads(args.threads)
    net = build_net(args.width)
    x = torch.from_numpy(data["patches"])
    y = torch.from_numpy(data["target"])
    steps = args.epochs * ((len(x) + args.batch - 1) // args.batch)
    opt = torch.optim.AdamW(net.parameters(), lr=args.lr / 1.5, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, args.lr, total_steps=max(steps, 1))
    bar = tqdm(total=args.epochs, file=sys.stderr, disable=not progress, desc="train stem map", unit="epoch")
    for _ in range(args.epochs):
        net.train()
        perm = torch.randperm(len(x))
        total = 0.0
        for i in range(0, len(x), args.batch):
            b = perm[i:i + args.batch]
            xb, yb = x[b].float(), y[b].float()
            for dim in (-1, -2):
                if torch.rand(1).item() < 0.5:
                    xb, yb = xb.flip(dim), yb.flip(dim)
            loss = torch.nn.functional.binary_cross_entropy_with_logits(net(xb).squeeze(1), yb)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total += loss.item() * len(b)
        bar.set_postfix(loss=f"{total / max(len(x), 1):.4f}")
        bar.update(1)
    bar.close()
    net.eval()
    return net


def predict(net, patches: np.ndarray, batch: int = 256) -> np.ndarray:
    """(n, P, P) float32 probabilities of ``patches`` by the torch network."""
    import torch

    out = []
    with torch.no_grad():
        for i in range(0, len(patches), batch):
            out.append(torch.sigmoid(net(torch.from_numpy(patches[i:i + batch]).float())).squeeze(1).numpy())
    return np.concatenate(out) if out else np.zeros((0,) + patches.shape[2:], np.float32)


def validation_metrics(prob: np.ndarray, val: dict, thresholds: tuple[float, float | None]) -> dict[str, float]:
    """The card's figures (see the module notes) from the validation maps ``prob`` (n, P, P).

    ``thresholds`` are the picking path's (stem_map_threshold, stem_map_low_threshold).
    """
    from edge.picking.stem_map import centre_pixel, map_to_box, mask_from_map
    from tomato_edge_tools.eval_picking import ON_MASK_PX, mask_distance_px

    ious, on_stem = [], []
    for p, truth, row in zip(prob, val["box_masks"], val["centre_rows"], strict=True):
        prob_box = map_to_box(p, truth.shape)
        mask = mask_from_map(prob_box, row, *thresholds)
        if mask is None:
            ious.append(0.0)
        else:
            union = (mask | truth).sum()
            ious.append(float((mask & truth).sum() / union) if union else 0.0)
        v, u = centre_pixel(prob_box, row)
        on_stem.append(mask_distance_px(truth, u, v) <= ON_MASK_PX)
    return {"val_iou_median": round(float(np.median(ious)), 4) if ious else 0.0,
            "val_centre_on_stem": round(float(np.mean(on_stem)), 4) if on_stem else 0.0,
            "val_stems": len(ious)}


def export(net, out: Path, card_fields: dict) -> Path:
    """Write the ONNX model (probabilities out) and its card; returns the card's path."""
    import torch

    from edge.detect.card import write_card
    from edge.picking.learned import PATCH_PX
    from edge.picking.stem_map import FEATURES_VERSION, IN_CHANNELS, StemMapCard
    from tomato_edge_tools._learned_export import export_with_card

    # The sigmoid goes into the graph, so that the appliance reads probabilities.
    card = export_with_card(torch.nn.Sequential(net, torch.nn.Sigmoid()).eval(),
                            (torch.zeros(1, IN_CHANNELS, PATCH_PX, PATCH_PX),), out, ["patches"],
                            "stem_probability", StemMapCard, features_version=FEATURES_VERSION, patch_px=PATCH_PX,
                            **card_fields)
    # Sealed by the writer the runtime checks against, or StemMap refuses the card.
    return write_card(out, StemMapCard.model_validate_json(card.read_text(encoding="utf-8")))


def _subset(data: dict, n: int) -> dict:
    return {k: v[:n] for k, v in data.items()}


def held_out_sets(args, config, *, progress: bool) -> dict[str, dict]:
    """``--curve-count`` validation stems of each held-out condition (edge.sim.conditions.HELD_OUT)."""
    from edge.sim.conditions import HELD_OUT, condition

    return {name: collect(args.curve_count, args.val_seed + 5000 * (i + 1), config, progress=progress,
                          desc=f"held-out {name}", options=condition(name))
            for i, name in enumerate(HELD_OUT)}


def held_out_metrics(net, sets: dict[str, dict], thresholds: tuple[float, float | None]) -> dict[str, dict]:
    """The card's validation figures of ``net`` on each held-out set."""
    return {name: validation_metrics(predict(net, v["patches"]), v, thresholds) for name, v in sets.items()}


def learning_curve(data: dict, sets: dict[str, dict], args, thresholds: tuple[float, float | None], *, progress: bool) -> list[dict]:
    """Held-out figures of a model trained on the first N training stems, for each ``--curve`` size."""
    points = []
    for n in curve_sizes(args):
        net = train(_subset(data, n), args, progress=progress)
        points.append({"train_stems": min(n, len(data["patches"])), "held_out": held_out_metrics(net, sets, thresholds)})
    return points


def main(args) -> int:
    from edge.config import load_config
    from edge.picking.stem_map import StemMap
    from tomato_edge_tools._learned_export import training_command

    _check_args(args)
    train_opts, val_opts = scene_options(args)
    config = load_config(args.config)
    thresholds = (config.picking.stem_map_threshold, config.picking.stem_map_low_threshold)
    progress = not args.no_progress
    t0 = time.perf_counter()
    data = collect_each(collect, args.count, args.seed, train_opts, config=config, progress=progress,
                        desc="training stems", box_jitter=args.box_jitter)
    val = collect_each(collect, args.val_count, args.val_seed, val_opts, config=config, progress=progress,
                       desc="validation stems")
    sets = held_out_sets(args, config, progress=progress) if args.curve else {}
    if len(data["patches"]) == 0:
        raise TomatoEdgeError("no training stem had a ROI the picking path would take; raise --count")
    t_data = time.perf_counter() - t0
    curve = learning_curve(data, sets, args, thresholds, progress=progress) if args.curve else []
    net = train(data, args, progress=progress)
    t_train = time.perf_counter() - t0 - t_data
    val_prob = predict(net, val["patches"])
    metrics = validation_metrics(val_prob, val, thresholds)
    metrics["train_stems"] = len(data["patches"])
    if curve:
        curve.append({"train_stems": metrics["train_stems"], "held_out": held_out_metrics(net, sets, thresholds)})
    out = Path(args.out)
    command = training_command("train-stem-map")
    card = export(net, out, {
        "name": f"stem-map-w{args.width}", "metrics": metrics, "training_command": command,
        "training_data": f"synthetic scenes ({args.condition}): {metrics['train_stems']} stems from seed {args.seed}"
                         f"{f' (boxes jittered by up to {args.box_jitter:g})' if args.box_jitter else ''}, "
                         f"validation {metrics['val_stems']} ({args.val_condition or args.condition}) "
                         f"from seed {args.val_seed}",
        "notes": "Per-pixel stem probability of one detection box's colour and depth patch."})
    # Read it back the way the appliance will, and check it maps as torch did.
    model = StemMap(out)
    m = min(len(val["patches"]), 64)
    if m:
        got = model.probabilities(val["patches"][:m].astype(np.float32))
        diff = float(np.max(np.abs(got - val_prob[:m])))
        if diff > 1e-4:
            raise ModelError(f"the exported model disagrees with torch by {diff:.2e}")
        metrics["onnx_max_abs_diff"] = diff
    summary = {"out": str(out), "card": str(card), **metrics, "data_s": round(t_data, 1), "train_s": round(t_train, 1)}
    if curve:
        summary["learning_curve"] = curve
    if not args.json:
        logger.info("stem map %s: validation IoU median %.3f, centre-row pixel on the stem %.4f", out,
                    metrics["val_iou_median"], metrics["val_centre_on_stem"])
    print(json.dumps(summary))
    return 0

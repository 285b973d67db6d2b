"""``tomato-edge model train-ranker``: train the stem ranker on synthetic scenes (train extra).

For every labelled stem of the training scenes, the picking path runs as configured
up to the choice of the stem's piece; the ``--candidates`` best pieces by shape score
S (:func:`edge.picking.stem.candidate_pieces`) are each taken through the rest of
the path, and a piece is right when its result would count in ``eval picking``'s
pick_success (see :func:`collect` for stems where none would). A small CNN is
trained to give the right pieces of a stem the highest score: a softmax over each
stem's pieces, maximising the probability of its right ones (stems with no right
piece teach nothing and are skipped). Boxes are flipped left-right and up-down at
random, which the rule's geometry allows.

The validation scenes (``--val-seed``, far from the training seeds and from the
seeds the closing evaluations use) give the figures in the card:

* ``val_top1``: the share of validation stems whose best piece by the model (among
  the card's ``top_n``) is right (by the labels of :func:`collect`);
* ``val_top1_shape_score``: the same for the best piece by S alone;
* ``val_any_in_top_n``: how often any of the ``top_n`` is right (the ceiling).

The model is exported to ONNX with its card and read back through
:class:`edge.picking.ranker.StemRanker`, whose scores must agree with torch's. The
last line on stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

import numpy as np

from edge.errors import ModelError
from tomato_edge_tools._learned_export import add_scene_arguments, collect_each, scene_options

logger = logging.getLogger(__name__)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--count", type=int, default=8000, help="training stems (default 8000)")
    parser.add_argument("--seed", type=int, default=40000, help="seed of the first training scene (default 40000)")
    parser.add_argument("--val-count", type=int, default=1200, help="validation stems (default 1200)")
    parser.add_argument("--val-seed", type=int, default=60000, help="seed of the first validation scene (default 60000)")
    parser.add_argument("--candidates", type=int, default=12, help="pieces per stem seen in training (default 12)")
    parser.add_argument("--top-n", type=int, default=6, help="pieces per stem the model scores at run time (default 6)")
    add_scene_arguments(parser)
    parser.add_argument("--channels", type=int, default=16, help="width of the CNN's first layer (default 16)")
    parser.add_argument("--epochs", type=int, default=20, help="training epochs (default 20)")
    parser.add_argument("--batch", type=int, default=64, help="stems per batch (default 64)")
    parser.add_argument("--lr", type=float, default=3e-3, help="peak learning rate of the one-cycle schedule")
    parser.add_argument("--threads", type=int, default=None, help="torch CPU threads (default: torch's choice)")
    parser.add_argument("--config", default=None, help="YAML config whose picking section is used")
    parser.add_argument("--out", default="stem_ranker.onnx", help="model file to write, with its card beside it")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars on stderr")


def _check_args(args) -> None:
    for name in ("count", "val_count", "candidates", "top_n", "channels", "epochs", "batch"):
        if getattr(args, name) < 1:
            raise SystemExit(f"--{name.replace('_', '-')} must be >= 1, got {getattr(args, name)}")
    if args.top_n > args.candidates:
        raise SystemExit(f"--top-n ({args.top_n}) must be <= --candidates ({args.candidates})")
    if not args.lr > 0:
        raise SystemExit(f"--lr must be > 0, got {args.lr}")
    if Path(args.out).suffix != ".onnx":
        raise SystemExit(f"--out must name an .onnx file, got {args.out!r}")


def collect(count: int, seed: int, config, candidates: int, *, progress: bool = True, desc: str = "stems",
            options=None) -> dict:
    """Inputs and right/wrong labels of the best ``candidates`` pieces of ``count`` labelled stems.

    Each piece is run through the rest of the picking path (thinning, point, depth,
    3-D point) as :func:`edge.picking.pick_one` runs it. A piece is right when the
    result would count in ``eval picking``'s pick_success: a target whose point is
    within 2 px of the true stem mask and within 10 mm in 3-D of the true point. On
    a stem where no piece does that (its depth is lost whatever the piece), the
    pieces whose point is on the stem are the right ones, so that such a stem still
    teaches which piece is the stem.

    Returns arrays ``patches`` (n, c, IN_CHANNELS, P, P) float16, ``scalars`` (n, c, N_SCALARS) float32,
    ``right`` (n, c) bool and ``used`` (n, c) bool (False where a stem had fewer pieces).
    """
    from tqdm import tqdm

    from edge.picking import geometry
    from edge.picking.pipeline import pick_one
    from edge.picking.ranker import IN_CHANNELS, N_SCALARS, PATCH_PX, piece_inputs
    from edge.picking.segment import segment
    from edge.picking.segmenter import KMeansSegmenter
    from edge.picking.stem import candidate_pieces
    from edge.sim.scene import SceneOptions
    from edge.types import PickStatus
    from tomato_edge_tools.eval_picking import (
        ON_MASK_PX,
        WITHIN_3D_MM,
        iter_stems,
        mask_distance_px,
    )

    picking, geo = config.picking, config.geometry
    T = geometry.check_rigid(geo.T_base_cam)
    patches = np.zeros((count, candidates, IN_CHANNELS, PATCH_PX, PATCH_PX), np.float16)
    scalars = np.zeros((count, candidates, N_SCALARS), np.float32)
    right = np.zeros((count, candidates), bool)
    used = np.zeros((count, candidates), bool)
    n = 0

    class Candidate(KMeansSegmenter):
        """One clustering per stem; the piece is the candidate set in ``choice`` (None: only the shortlist)."""

        def __init__(self):
            super().__init__(picking, segment_fn=self._segment_once)
            self.seg = self.roi = self.cands = self.choice = None

        def _segment_once(self, roi_bgr, **kwargs):
            if self.seg is None:
                self.seg = segment(roi_bgr, **kwargs)
            return self.seg

        def pick_piece(self, seg, roi):
            if self.cands is None:
                self.roi, self.cands = roi, candidate_pieces(seg, roi.box, roi.centre_row, roi.centre_col,
                                                             top_n=candidates)
            return self.choice

    bar = tqdm(total=count, file=sys.stderr, disable=not progress, desc=desc, unit="stem")
    for scene, stems in iter_stems(count, seed, options or SceneOptions()):
        for truth in stems:
            bar.update(1)
            cand = Candidate()
            pick_one(scene.frame, truth.box_xyxy_px, 1.0, picking, geo, T, segmenter=cand)
            cands = cand.cands
            if cands is None:
                continue
            m = len(cands.score)
            roi, seg = cand.roi, cand.seg
            x, s = piece_inputs(roi.bgr, roi.depth_mm, roi.box, cands.masks, cands.score, cands.layer,
                                window_mm=picking.depth_window_mm)
            patches[n, :m], scalars[n, :m], used[n, :m] = x, s, True
            on_stem = np.zeros(m, bool)
            success = np.zeros(m, bool)
            for j in range(m):
                cand.choice = cands.choice(j, seg, roi.box)
                res = pick_one(scene.frame, truth.box_xyxy_px, 1.0, picking, geo, T, segmenter=cand)
                if res.uv_px is None:
                    continue
                on_stem[j] = mask_distance_px(truth.mask, *res.uv_px) <= ON_MASK_PX
                if on_stem[j] and res.status is PickStatus.OK:
                    err = np.asarray(res.xyz_cam_mm) - np.asarray(truth.pick_xyz_cam_mm)
                    success[j] = float(np.linalg.norm(err)) <= WITHIN_3D_MM
            right[n, :m] = success if success.any() else on_stem
            n += 1
    bar.close()
    return {"patches": patches[:n], "scalars": scalars[:n], "right": right[:n], "used": used[:n]}


def build_net(channels: int):
    """The ranker CNN: three 3x3 conv layers on the patch, then a small head with the scalars."""
    import torch
    from torch import nn

    from edge.picking.ranker import IN_CHANNELS, N_SCALARS

    c = channels

    class RankerNet(nn.Module):
        def __init__(self):
            super().__init__()
            self.features = nn.Sequential(
                nn.Conv2d(IN_CHANNELS, c, 3, padding=1), nn.ReLU(), nn.MaxPool2d(2),
                nn.Conv2d(c, 2 * c, 3, padding=1), nn.ReLU(), nn.MaxPool2d(2),
                nn.Conv2d(2 * c, 2 * c, 3, padding=1), nn.ReLU(), nn.AdaptiveAvgPool2d(1), nn.Flatten())
            self.head = nn.Sequential(nn.Linear(2 * c + N_SCALARS, 32), nn.ReLU(), nn.Linear(32, 1))

        def forward(self, patches, scalars):
            """(n, IN_CHANNELS, P, P), (n, N_SCALARS) -> (n,) scores."""
            return self.head(torch.cat([self.features(patches), scalars], 1)).squeeze(1)

    return RankerNet()


def _stem_scores(net, patches, scalars):
    """(b, c, ...) stems of c pieces -> (b, c) scores."""
    b, c = patches.shape[:2]
    return net(patches.reshape(b * c, *patches.shape[2:]), scalars.reshape(b * c, scalars.shape[2])).reshape(b, c)


def listwise_loss(scores, right, used):
    """-log of the softmax probability of a stem's right pieces, over stems that have one."""
    import torch

    scores = scores.masked_fill(~used, -1e9)
    log_all = torch.logsumexp(scores, 1)
    log_right = torch.logsumexp(scores.masked_fill(~right, -1e9), 1)
    has = right.any(1)
    return (log_all - log_right)[has].mean()


def top1(scores: np.ndarray, right: np.ndarray, used: np.ndarray, top_n: int) -> float:
    """Share of stems whose best-scoring piece among the first ``top_n`` is right."""
    s = np.where(used[:, :top_n], scores[:, :top_n], -np.inf)
    return float(right[np.arange(len(s)), s.argmax(1)].mean()) if len(s) else 0.0


def train(data: dict, val: dict, args, *, progress: bool = True):
    """Train the ranker; returns the net (eval mode) and its validation scores."""
    import torch
    from tqdm import tqdm

    torch.manual_seed(0)
    if args.threads:
        torch.set_num_threads(args.threads)
    net = build_net(args.channels)
    x = torch.from_numpy(data["patches"])
    s = torch.from_numpy(data["scalars"])
    y = torch.from_numpy(data["right"])
    u = torch.from_numpy(data["used"])
    keep = y.any(1)                          # stems with no right piece teach nothing
    x, s, y, u = x[keep], s[keep], y[keep], u[keep]
    steps = args.epochs * ((len(x) + args.batch - 1) // args.batch)
    opt = torch.optim.AdamW(net.parameters(), lr=args.lr / 1.5, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, args.lr, total_steps=steps)
    bar = tqdm(total=args.epochs, file=sys.stderr, disable=not progress, desc="train ranker", unit="epoch")
    val_scores = None                        # the last epoch's; --epochs >= 1 (_check_args)
    for _ in range(args.epochs):
        net.train()
        perm = torch.randperm(len(x))
        total = 0.0
        for i in range(0, len(x), args.batch):
            b = perm[i:i + args.batch]
            xb = x[b].float()
            if torch.rand(1).item() < 0.5:
                xb = xb.flip(-1)
            if torch.rand(1).item() < 0.5:
                xb = xb.flip(-2)
            loss = listwise_loss(_stem_scores(net, xb, s[b]), y[b], u[b])
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total += loss.item() * len(b)
        val_scores = predict(net, val)
        bar.set_postfix(loss=f"{total / len(x):.3f}", val_top1=f"{top1(val_scores, val['right'], val['used'], args.top_n):.4f}")
        bar.update(1)
    bar.close()
    return net, val_scores                   # predict() left the net in eval mode


def predict(net, data: dict, batch: int = 256) -> np.ndarray:
    import torch

    net.eval()
    out = []
    with torch.no_grad():
        for i in range(0, len(data["patches"]), batch):
            out.append(_stem_scores(net, torch.from_numpy(data["patches"][i:i + batch]).float(),
                                    torch.from_numpy(data["scalars"][i:i + batch])).numpy())
    return np.concatenate(out) if out else np.zeros((0, data["patches"].shape[1]), np.float32)


def export(net, out: Path, card_fields: dict) -> Path:
    """Write the ONNX model and its card; returns the card's path."""
    import torch

    from edge.detect.card import write_card
    from edge.picking.ranker import FEATURES_VERSION, IN_CHANNELS, N_SCALARS, PATCH_PX, RankerCard
    from tomato_edge_tools._learned_export import export_with_card

    dummy = (torch.zeros(2, IN_CHANNELS, PATCH_PX, PATCH_PX), torch.zeros(2, N_SCALARS))
    card = export_with_card(net, dummy, out, ["patches", "scalars"], "scores", RankerCard,
                            features_version=FEATURES_VERSION, patch_px=PATCH_PX, **card_fields)
    # Sealed by the writer the runtime checks against, or StemRanker refuses the card.
    return write_card(out, RankerCard.model_validate_json(card.read_text(encoding="utf-8")))


def main(args) -> int:
    from edge.config import load_config
    from edge.picking.ranker import StemRanker
    from tomato_edge_tools._learned_export import training_command

    _check_args(args)
    train_opts, val_opts = scene_options(args)
    config = load_config(args.config)
    progress = not args.no_progress
    t0 = time.perf_counter()
    data = collect_each(collect, args.count, args.seed, train_opts, config=config, candidates=args.candidates,
                        progress=progress, desc="training stems")
    val = collect_each(collect, args.val_count, args.val_seed, val_opts, config=config, candidates=args.candidates,
                       progress=progress, desc="validation stems")
    t_data = time.perf_counter() - t0
    net, val_scores = train(data, val, args, progress=progress)
    t_train = time.perf_counter() - t0 - t_data
    n = args.top_n
    shape_rank = -np.tile(np.arange(args.candidates, dtype=np.float32), (len(val["right"]), 1))
    metrics = {
        "val_top1": round(top1(val_scores, val["right"], val["used"], n), 4),
        "val_top1_shape_score": round(top1(shape_rank, val["right"], val["used"], n), 4),
        "val_any_in_top_n": round(float((val["right"][:, :n] & val["used"][:, :n]).any(1).mean()), 4),
        "val_stems": len(val["right"]),
        "train_stems": len(data["right"]),
    }
    out = Path(args.out)
    command = training_command("train-ranker")
    card = export(net, out, {
        "name": f"stem-ranker-c{args.channels}", "top_n": n, "metrics": metrics, "training_command": command,
        "training_data": f"synthetic scenes ({args.condition}): {metrics['train_stems']} stems from seed {args.seed}, "
                         f"validation {metrics['val_stems']} ({args.val_condition or args.condition}) "
                         f"from seed {args.val_seed}",
        "notes": "Scores the top_n pieces by shape score of one stem box; the highest is the stem."})
    # Read it back the way the appliance will, and check it scores as torch did.
    ranker = StemRanker(out)
    m = min(len(val["patches"]), 64)
    if m:
        got = np.stack([ranker.scores(val["patches"][i, :n].astype(np.float32), val["scalars"][i, :n])
                        for i in range(m)])
        diff = float(np.max(np.abs(got - val_scores[:m, :n])))
        if diff > 1e-3:
            raise ModelError(f"the exported model disagrees with torch by {diff:.2e}")
        metrics["onnx_max_abs_diff"] = diff
    summary = {"out": str(out), "card": str(card), **metrics, "data_s": round(t_data, 1), "train_s": round(t_train, 1)}
    if not args.json:
        logger.info("stem ranker %s: val top-1 %.4f (shape score alone %.4f, ceiling %.4f)", out,
                    metrics["val_top1"], metrics["val_top1_shape_score"], metrics["val_any_in_top_n"])
    print(json.dumps(summary))
    return 0

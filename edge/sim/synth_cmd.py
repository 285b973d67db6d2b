"""``tomato-edge synth``: write a synthetic YOLO data set with depth and ground truth."""

from __future__ import annotations

import argparse
import logging
import os
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path

from tqdm import tqdm

from edge.sim.conditions import mix, mix_member
from edge.sim.dataset import prepare, scene_seed, write_scene
from edge.sim.scene import SceneOptions

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, type=Path, help="output folder (created)")
    p.add_argument("--count", required=True, type=int, help="number of scenes (split 8:1:1)")
    p.add_argument("--seed", type=int, default=0, help="base seed; the same seed gives the same set")
    p.add_argument("--workers", type=int, default=1, help="processes rendering in parallel (default 1)")
    p.add_argument("--preview", type=int, default=0, metavar="N",
                   help="also save the first N scenes as PNGs with the ground truth drawn on")
    p.add_argument("--condition", default="default", metavar="NAME",
                   help="scene profile: default, 'training' (what the shipped models learn from), or a "
                        "held-out condition or 'randomised' of edge.sim.conditions; profiles joined by '+' "
                        "(default+training) take turns in blocks of ten scenes, each split holding each alike")


def _options(profiles: list[SceneOptions], index: int) -> SceneOptions:
    return profiles[mix_member(index, len(profiles))]


def _one(out: Path, seed: int, profiles: list[SceneOptions], index: int) -> int:
    return write_scene(out, index, seed, _options(profiles, index))


def main(args: argparse.Namespace) -> int:
    if args.count < 1:
        raise SystemExit("tomato-edge synth: --count must be at least 1")
    if args.workers < 1:
        raise SystemExit("tomato-edge synth: --workers must be at least 1")
    try:
        profiles = mix(args.condition)
    except ValueError as e:
        raise SystemExit(f"tomato-edge synth: --condition: {e}") from None
    out = prepare(args.out, made_by={"condition": args.condition, "seed": args.seed, "count": args.count})
    work = partial(_one, out, args.seed, profiles)
    labelled = 0
    with tqdm(total=args.count, desc="synth", unit="scene") as bar:
        if args.workers == 1:
            for i in range(args.count):
                labelled += work(i)
                bar.update()
        else:
            os.environ.setdefault("OMP_NUM_THREADS", "1")
            with ProcessPoolExecutor(args.workers) as pool:
                for n in pool.map(work, range(args.count), chunksize=8):
                    labelled += n
                    bar.update()
    if args.preview:
        import cv2

        from edge.sim.preview import draw_truth
        from edge.sim.scene import render_scene

        pdir = out / "preview"
        pdir.mkdir(exist_ok=True)
        for i in range(min(args.preview, args.count)):
            scene = render_scene(scene_seed(args.seed, i), _options(profiles, i))
            cv2.imwrite(str(pdir / f"scene_{i:06d}.png"), draw_truth(scene))
    print(f"wrote {args.count} scenes with {labelled} labelled stems to {out} (data.yaml inside)")
    return 0

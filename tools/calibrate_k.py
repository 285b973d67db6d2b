"""``tomato-edge calibrate-k``: the secondary extraction's reference value k.

Paper section 3.3: k is set from stems whose depth is complete, as the mean of
|D1 - D| over them (Table 5: ten stems, mean 215.68 mm, min 174.47, max 247.89);
section 2.3.7 says the maximum. Here the stems come from synthetic scenes (oracle
boxes): the picking path runs as configured, and a stem counts as complete when D
and every pixel D1 is taken from hold a valid depth. D and D1 are computed exactly
as :func:`edge.picking.pick` computes them, so the k printed is the one to put in
``picking.secondary_k_mm`` for this camera and configuration.

Recordings (``--source recording``) are not read yet; the command says so and exits
with status 69 (EX_UNAVAILABLE).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys

logger = logging.getLogger(__name__)

EX_UNAVAILABLE = 69


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--source", choices=["synthetic", "recording"], default="synthetic",
                        help="where the stems come from (default synthetic)")
    parser.add_argument("--count", type=int, default=50,
                        help="stems with complete depth to use (default 50; the paper used 10)")
    parser.add_argument("--seed", type=int, default=3000, help="seed of the first synthetic scene")
    parser.add_argument("--rule", choices=["mean", "max"], default=None,
                        help="k = mean (section 3.3) or max (section 2.3.7) of |D1 - D|; default picking.secondary_k_rule")
    parser.add_argument("--config", default=None, help="YAML config whose picking section is used")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")


def complete_depth_pairs(count: int, seed: int, config, *, max_scenes: int = 5000):
    """(D, D1) of ``count`` synthetic stems whose depth is complete, and how many were looked at."""
    from edge.picking import geometry
    from edge.picking.pipeline import pick_one
    from edge.sim.scene import SceneOptions
    from tomato_edge_tools.eval_picking import iter_stems

    T = geometry.check_rigid(config.geometry.T_base_cam)
    pairs: list[tuple[float, float]] = []
    seen = 0
    for scene, stems in iter_stems(10 ** 9, seed, SceneOptions(), max_scenes=max_scenes):
        for s in stems:
            seen += 1
            d = pick_one(scene.frame, s.box_xyxy_px, 1.0, config.picking, config.geometry, T).debug
            if d.get("D_mm") is None or d.get("D1_mm") is None:
                continue
            if d.get("n_valid", 0) < d.get("d1_px", 1):
                continue
            pairs.append((float(d["D_mm"]), float(d["D1_mm"])))
            if len(pairs) >= count:
                return pairs, seen
    return pairs, seen


def main(args) -> int:
    from edge.picking.depth import calibrate_k
    from tomato_edge_tools.eval_picking import build_config

    if args.source == "recording":
        print("tomato-edge calibrate-k: reading stems from a recording is not implemented yet "
              "(it needs the playback camera and recorded detections); use --source synthetic, "
              "or set picking.secondary_k_mm by hand", file=sys.stderr)
        return EX_UNAVAILABLE
    if args.count < 1:
        print("tomato-edge calibrate-k: --count must be >= 1", file=sys.stderr)
        return 64
    config = build_config(argparse.Namespace(config=args.config, feature_space=None,
                                             no_surface_to_axis=False, set=[]))
    rule = args.rule or config.picking.secondary_k_rule
    pairs, seen = complete_depth_pairs(args.count, args.seed, config)
    if not pairs:
        print(f"tomato-edge calibrate-k: none of {seen} stems had complete depth", file=sys.stderr)
        return 1
    d, d1 = zip(*pairs, strict=True)
    out = calibrate_k(d, d1, rule=rule)
    out.update(rule=rule, source=args.source, stems_seen=seen, seed=args.seed,
               config_k_mm=config.picking.secondary_k_mm)
    if not args.json:
        print(f"stems with complete depth: {out['n']} of {seen}")
        print(f"|D1 - D| mean {out['mean_mm']:.2f} mm, min {out['min_mm']:.2f} mm, max {out['max_mm']:.2f} mm")
        print(f"k ({rule}) = {out['k_mm']:.2f} mm (configured: {config.picking.secondary_k_mm} mm)")
    print(json.dumps(out, sort_keys=True))
    return 0

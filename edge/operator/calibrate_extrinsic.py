"""``tomato-edge calibrate extrinsic``: T_base_cam from point pairs, optionally into the config.

Reads a pairs CSV (``cam_x,cam_y,cam_z,base_x,base_y,base_z``, millimetres; see
docs/calibration.md for how to collect it), fits the camera-to-base transform
robustly (:func:`edge.operator.extrinsic.fit_extrinsic`), and prints each pair's
residual and inlier flag, the RMS and the matrix on stdout (a table, or one JSON
object with ``--json``). The config is changed only with ``--write CONFIG``, and
then only ``geometry.T_base_cam`` (:mod:`edge.operator.config_edit`).

A file or a set of pairs that cannot give a transform exits 64 (``UsageError``)
with the reason; a config that cannot be written exits 78 (``ConfigError``).
"""

from __future__ import annotations

import argparse
import json
import logging

import numpy as np

from edge.errors import PickingError, UsageError
from edge.operator.config_edit import matrix_rows, write_T_base_cam
from edge.operator.extrinsic import RECOMMENDED_PAIRS, ExtrinsicFit, fit_extrinsic, read_pairs
from edge.picking.geometry import check_rigid

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--pairs", required=True, metavar="FILE",
                   help="CSV with the header cam_x,cam_y,cam_z,base_x,base_y,base_z (millimetres), one row per touch")
    p.add_argument("--write", metavar="CONFIG",
                   help="also set geometry.T_base_cam in this config file (nothing else in it changes)")
    p.add_argument("--inlier-mm", type=float, default=5.0, metavar="MM",
                   help="a pair within this distance of the fitted transform is an inlier (default 5)")
    p.add_argument("--iterations", type=int, default=1000, metavar="N",
                   help="random minimal samples tried when there are too many pairs to try all (default 1000)")
    p.add_argument("--seed", type=int, default=0, help="seed of that random choice (default 0)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")


def result_dict(fit: ExtrinsicFit, lines: list[int], written: str | None) -> dict:
    """The fit as plain data: the matrix, the RMS and one entry per pair."""
    return {
        "T_base_cam": [[float(x) for x in row] for row in fit.T_base_cam],
        "rms_mm": round(fit.rms_mm, 4),
        "inlier_mm": fit.inlier_mm,
        "pairs": len(lines),
        "inliers": fit.n_inliers,
        "residuals": [{"line": ln, "residual_mm": round(float(r), 4), "inlier": bool(i)}
                      for ln, r, i in zip(lines, fit.residual_mm, fit.inlier, strict=True)],
        "written_to": written,
    }


def format_table(result: dict) -> str:
    """The fit as text: one row per pair, the RMS, and the matrix in the config's YAML."""
    out = [f"{'line':>6}  {'residual_mm':>11}  inlier"]
    for r in result["residuals"]:
        out.append(f"{r['line']:>6}  {r['residual_mm']:>11.3f}  {'yes' if r['inlier'] else 'NO'}")
    out.append(f"RMS over {result['inliers']} of {result['pairs']} pairs (inliers within "
               f"{result['inlier_mm']} mm): {result['rms_mm']:.3f} mm")
    out.append("geometry:")
    out.append("  T_base_cam:")
    out += [f"    - {row}" for row in matrix_rows(np.asarray(result["T_base_cam"]))]
    if result["written_to"]:
        out.append(f"written to {result['written_to']}")
    return "\n".join(out)


def main(args: argparse.Namespace) -> int:
    if args.iterations < 1:
        raise UsageError(f"--iterations must be at least 1, got {args.iterations}")
    cam, base, lines = read_pairs(args.pairs)
    fit = fit_extrinsic(cam, base, inlier_mm=args.inlier_mm, iterations=args.iterations, seed=args.seed)
    try:
        check_rigid(fit.T_base_cam)
    except PickingError as e:  # a fit is a rotation by construction; this is the config's own check
        raise UsageError(f"the fitted transform fails the rigid-transform check: {e}") from None
    if len(lines) < RECOMMENDED_PAIRS:
        logger.warning("only %d pairs: the residuals of so few say little about the fit; collect %d or more",
                       len(lines), RECOMMENDED_PAIRS)
    outliers = [ln for ln, i in zip(lines, fit.inlier, strict=True) if not i]
    if outliers:
        logger.warning("pairs on line(s) %s are outliers (over %s mm) and were left out of the fit",
                       ", ".join(map(str, outliers)), args.inlier_mm)
    written = str(write_T_base_cam(args.write, fit.T_base_cam)) if args.write else None
    result = result_dict(fit, lines, written)
    print(json.dumps(result) if args.json else format_table(result), flush=True)
    return 0

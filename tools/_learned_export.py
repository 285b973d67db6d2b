"""What the two picking-path model trainers share: the ONNX export with its card, the command line."""

from __future__ import annotations

import json
import shlex
import sys
from pathlib import Path


def export_with_card(module, dummy_inputs: tuple, out: Path, input_names: list[str], output_name: str,
                     card_model, **card_fields) -> Path:
    """Export ``module`` to ONNX at ``out`` (batch axis dynamic) and write its card; returns the card's path."""
    import torch

    from edge.detect.card import card_path, sha256_of

    out.parent.mkdir(parents=True, exist_ok=True)
    names = [*input_names, output_name]
    torch.onnx.export(module, dummy_inputs, str(out), input_names=input_names, output_names=[output_name],
                      dynamic_axes={name: {0: "n"} for name in names}, opset_version=17, dynamo=False)
    card = card_model(sha256=sha256_of(out), **card_fields)
    path = card_path(out)
    path.write_text(json.dumps(card.model_dump(), indent=2) + "\n", encoding="utf-8")
    return path


def training_command(subcommand: str) -> str:
    """The ``tomato-edge model <subcommand> ...`` line that is running, for the card ("" if another)."""
    if sys.argv[1:3] != ["model", subcommand]:
        return ""
    return f"tomato-edge model {subcommand} " + " ".join(shlex.quote(a) for a in sys.argv[3:])


def add_scene_arguments(parser) -> None:
    """The trainers' ``--condition`` and ``--val-condition``: which scenes they learn from and validate on."""
    parser.add_argument("--condition", default="training", metavar="NAME[+NAME...]",
                        help="scene profile of the training stems: 'training' (default: randomised, with the "
                             "held-out conditions of edge.sim.conditions left out), 'default', a condition, or "
                             "several joined by '+' (e.g. default+training), the stems split evenly among them")
    parser.add_argument("--val-condition", default=None, metavar="NAME",
                        help="scene profile of the validation stems (default: the same as --condition)")


def scene_options(args) -> tuple[list, list]:
    """(training options, validation options), one per '+'-joined name of ``--condition`` and ``--val-condition``.

    A usage error names an unknown condition.
    """
    from edge.sim.conditions import mix

    try:
        return mix(args.condition), mix(args.val_condition or args.condition)
    except ValueError as e:
        raise SystemExit(f"--condition: {e}") from None


def collect_each(collect, count: int, seed: int, options: list, **kwargs) -> dict:
    """``collect(n, seed, options=o, **kwargs)`` for each of ``options``, ``count`` split evenly, joined.

    Each profile's scenes start at their own seed (``seed`` plus 100000 per profile
    after the first), so two profiles never share a scene. Arrays are concatenated
    and lists extended, in the order of ``options``.
    """
    import numpy as np

    parts = []
    for i, opts in enumerate(options):
        n = count // len(options) + (1 if i < count % len(options) else 0)
        parts.append(collect(n, seed + 100000 * i, options=opts, **kwargs))
    if len(parts) == 1:
        return parts[0]
    return {k: (np.concatenate([p[k] for p in parts]) if isinstance(parts[0][k], np.ndarray)
                else [x for p in parts for x in p[k]]) for k in parts[0]}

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
    parser.add_argument("--condition", default="training", metavar="NAME",
                        help="scene profile of the training stems: 'training' (default: randomised, with the "
                             "held-out conditions of edge.sim.conditions left out), 'default', or a condition")
    parser.add_argument("--val-condition", default=None, metavar="NAME",
                        help="scene profile of the validation stems (default: the same as --condition)")


def scene_options(args) -> tuple:
    """(training options, validation options) of ``--condition`` and ``--val-condition``; a usage error if unknown."""
    from edge.sim.conditions import condition

    try:
        return condition(args.condition), condition(args.val_condition or args.condition)
    except ValueError as e:
        raise SystemExit(f"--condition: {e}") from None

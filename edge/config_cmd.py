"""``tomato-edge config``: check a config file, print the defaults or the reference.

``--check`` goes as far as the files the config names without starting anything:
the model artefact at ``detector.model_path`` must exist and pass its card, so a
config that ``run`` would refuse is refused here first, with the same exit status.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml

from edge.config import AppConfig, config_reference_markdown, load_config


def add_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--check", metavar="FILE",
                   help="validate FILE and the model file it names; exit 78 naming the bad field")
    g.add_argument("--defaults", action="store_true", help="print the full default config as YAML")
    g.add_argument("--reference", action="store_true", help="print the config reference (Markdown)")


def check_named_files(cfg: AppConfig) -> None:
    """Check the files the config names, as the stages that open them will.

    Raises
    ------
    ModelConfigError
        ``detector.model_path`` is missing, has no valid card, disagrees with its
        card's hashes, or its card contradicts the detector section.
    """
    from edge.detect.card import check_card_against_config, load_card

    if cfg.detector.model_path is None or cfg.detector.backend == "oracle":
        return
    path = Path(cfg.detector.model_path).expanduser()
    check_card_against_config(load_card(path), cfg.detector, source=path)


def main(args: argparse.Namespace) -> int:
    if args.check:
        check_named_files(load_config(args.check))
        print(f"{args.check}: valid")
    elif args.defaults:
        print(yaml.safe_dump(AppConfig().model_dump(mode="json"), sort_keys=False), end="")
    else:
        print(config_reference_markdown())
    return 0

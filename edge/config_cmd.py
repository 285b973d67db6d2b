"""``tomato-edge config``: check a config file, print the defaults or the reference."""

from __future__ import annotations

import argparse

import yaml

from edge.config import AppConfig, config_reference_markdown, load_config


def add_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--check", metavar="FILE", help="validate FILE; exit 78 naming the bad field")
    g.add_argument("--defaults", action="store_true", help="print the full default config as YAML")
    g.add_argument("--reference", action="store_true", help="print the config reference (Markdown)")


def main(args: argparse.Namespace) -> int:
    if args.check:
        load_config(args.check)
        print(f"{args.check}: valid")
    elif args.defaults:
        print(yaml.safe_dump(AppConfig().model_dump(mode="json"), sort_keys=False), end="")
    else:
        print(config_reference_markdown())
    return 0

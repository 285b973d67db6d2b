"""``tomato-edge model rollback``: the previous model becomes the active one again.

The current and previous entries of ``active.json`` swap, so a second rollback
undoes the first. ``systemctl reload tomato-edge`` makes the running service load it.
"""

from __future__ import annotations

import argparse
import logging

from edge.deploy.commands import add_store_arguments, open_store
from edge.deploy.install import rollback_model

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--force", action="store_true", help="roll back even to a model marked bad")
    add_store_arguments(p)


def main(args: argparse.Namespace) -> int:
    """Swap the active and the previous model in ``active.json``."""
    _cfg, _deploy, store = open_store(args)
    store.ensure_writable()
    state = rollback_model(store, force=args.force)
    print(f"active: {state.current or 'the config model'} (previous: {state.previous or 'the config model'})")
    logger.info("systemctl reload tomato-edge switches the running service to it")
    return 0

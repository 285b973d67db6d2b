"""``tomato-edge model activate ID``: make an installed model the active one.

Only ``active.json`` changes (atomically); ``systemctl reload tomato-edge`` makes
the running service load it. A model marked bad (rolled back, or failed to load)
needs ``--force``.
"""

from __future__ import annotations

import argparse
import logging

from edge.deploy.commands import add_store_arguments, open_store
from edge.deploy.install import activate_model

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("id", metavar="ID", help="model ID from `tomato-edge model list` (a unique prefix will do)")
    p.add_argument("--force", action="store_true", help="activate a model even when it is marked bad")
    add_store_arguments(p)


def main(args: argparse.Namespace) -> int:
    """Switch ``active.json`` to ``args.id``; UsageError (64) for an unknown or bad model."""
    _cfg, _deploy, store = open_store(args)
    store.ensure_writable()
    state = activate_model(store, args.id, force=args.force, reason="activate")
    print(f"active: {state.current} (previous: {state.previous or 'the config model'})")
    logger.info("systemctl reload tomato-edge switches the running service to it")
    return 0

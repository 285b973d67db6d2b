"""``tomato-edge model install ARTEFACT``: verify, check on this machine and store a model.

The artefact (.onnx, or an OpenVINO IR's .xml with its .bin) and its card are
copied into ``<state_dir>/models/<sha256 prefix>/`` once the card, the hash and
the config's expectations agree and the model has run within
``deploy.latency_budget_ms`` on the configured backend (:mod:`edge.deploy.install`).
``--activate`` makes it the active model; ``systemctl reload tomato-edge`` then
switches the running service to it.
"""

from __future__ import annotations

import argparse
import logging

from edge.deploy.commands import add_store_arguments, open_store
from edge.deploy.install import install_model
from edge.deploy.list_cmd import format_record

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("artefact", metavar="ARTEFACT", help=".onnx, or OpenVINO .xml (with its .bin); its .card.json beside it")
    p.add_argument("--activate", action="store_true", help="make it the active model once installed")
    add_store_arguments(p)


def main(args: argparse.Namespace) -> int:
    """Install ``args.artefact`` into the store and print its listing (stdout).

    Refusals raise: ConfigError or ModelConfigError (exit 78) for the files, the
    config or the state directory, ModelError (65) for a model that does not run here.
    """
    cfg, deploy, store = open_store(args)
    record, new = install_model(args.artefact, cfg.detector, deploy, store, activate=args.activate)
    print(format_record(record, store.active()))
    if args.activate:
        logger.info("active model is %s: systemctl reload tomato-edge switches the service to it", record.id)
    elif new:
        logger.info("installed; tomato-edge model activate %s makes it the active model", record.id)
    return 0

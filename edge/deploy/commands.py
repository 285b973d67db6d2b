"""What the ``model install/list/activate/rollback`` commands share: options and the store."""

from __future__ import annotations

import argparse

from edge.config import AppConfig, load_config
from edge.deploy.settings import DeployConfig
from edge.deploy.store import ModelStore


def add_store_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", metavar="FILE", help="YAML config (deploy.state_dir, the detector backend)")
    p.add_argument("--state-dir", metavar="DIR", help="state directory of the store (default: deploy.state_dir)")


def deploy_config(cfg: AppConfig) -> DeployConfig:
    """The config's ``deploy:`` section."""
    return cfg.deploy


def open_store(args: argparse.Namespace) -> tuple[AppConfig, DeployConfig, ModelStore]:
    """The config, its deploy section (``--state-dir`` applied) and the store it names."""
    cfg = load_config(args.config)
    deploy = deploy_config(cfg)
    if args.state_dir:
        deploy = deploy.model_copy(update={"state_dir": args.state_dir})
    return cfg, deploy, ModelStore(deploy.state_dir)

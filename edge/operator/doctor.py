"""``tomato-edge doctor``: is this machine ready to run the appliance?

A pass/fail table on stdout (or one JSON object with ``--json``): the config, the
camera it names (a D455's presence, firmware and USB speed; a recording's file),
the arm's serial port, the detector built as the service builds it, the picking
path's models, the inference runtimes and OpenVINO's devices, the systemd watchdog
environment and the free disk for recordings (:mod:`edge.operator.checks`).

Without ``--config`` the service's own config is checked
(:data:`SERVICE_CONFIG`, as the unit runs it); where there is none, the defaults
are checked with a live D455 as the camera, since that is what the field
appliance needs. The exit status is 0 when nothing failed, else the status of the
first failed check's error family (78 config, 69 camera or runtime, 74 serial port
or disk, 65 a model that loads but does not run), as the service would exit.
"""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

from edge.config import AppConfig, load_config
from edge.errors import ConfigError
from edge.operator import checks
from edge.operator.checks import FAIL, Check

logger = logging.getLogger(__name__)

#: The config the systemd unit runs with (systemd/tomato-edge.service).
SERVICE_CONFIG = Path("/etc/tomato-edge/config.yaml")
#: Where recordings go by default: the service user's home (the unit's StateDirectory).
RECORDINGS_DIR = Path("/var/lib/tomato-edge")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", metavar="FILE",
                   help=f"config to check against (default {SERVICE_CONFIG} if it exists, else the defaults "
                        "with a live D455)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    p.add_argument("--recordings", metavar="DIR", default=str(RECORDINGS_DIR),
                   help=f"folder recordings are written to, for the free-disk check (default {RECORDINGS_DIR})")
    p.add_argument("--min-free-gb", type=float, default=20.0, metavar="GB",
                   help="free space below this fails the disk check (default 20)")


def resolve_config(path: str | None) -> tuple[AppConfig | None, str, ConfigError | None]:
    """The config to check, its path ("" for the defaults), and its error when it does not load."""
    if path is None and SERVICE_CONFIG.is_file():
        path = str(SERVICE_CONFIG)
    if path is None:
        cfg = AppConfig()
        cfg = cfg.model_copy(update={"camera": cfg.camera.model_copy(update={"source": "realsense"})})
        return cfg, "", None
    try:
        return load_config(path), path, None
    except ConfigError as e:
        return None, path, e


def run_checks(cfg: AppConfig | None, source: str, error: ConfigError | None, *, recordings: str,
               min_free_gb: float) -> list[Check]:
    """Every check, in the table's order; with an invalid config, those that need it are skipped."""
    rows = checks.config_checks(cfg, source, error)
    if not source:
        rows[0] = Check("config", checks.WARN, f"no --config and no {SERVICE_CONFIG}: the defaults were checked, "
                        "with a live D455 as the camera", f"the service runs with {SERVICE_CONFIG}; install one "
                        "(systemd/install.sh) or name one with --config")
    if cfg is None:
        skipped = ("camera", "serial port", "model", "picking models", "disk")
        return rows + [Check(n, checks.SKIP, "the config is invalid") for n in skipped] + [checks.watchdog_check()]
    rows += checks.camera_checks(cfg)
    rows.append(checks.serial_check(cfg))
    rows += checks.model_check(cfg)
    rows.append(checks.picking_models_check(cfg))
    rows += checks.runtime_checks(cfg)
    rows.append(checks.watchdog_check())
    rows.append(checks.disk_check(cfg, recordings, min_free_gb))
    return rows


def format_table(rows: list[Check]) -> str:
    """The rows as a fixed-width table, with the advice under each row that has some."""
    width = max(len(r.name) for r in rows)
    out = []
    for r in rows:
        out.append(f"{r.status:<4}  {r.name:<{width}}  {r.detail}")
        if r.advice and r.status != checks.PASS:
            out.append(f"{'':<4}  {'':<{width}}  -> {r.advice}")
    failed = [r.name for r in rows if r.status == FAIL]
    out.append(f"{len(failed)} failed: {', '.join(failed)}" if failed else "all checks passed")
    return "\n".join(out)


def exit_status(rows: list[Check]) -> int:
    """0 when no row failed, else the first failure's status."""
    return next((r.exit_status or 1 for r in rows if r.status == FAIL), 0)


def main(args: argparse.Namespace) -> int:
    cfg, source, error = resolve_config(args.config)
    rows = run_checks(cfg, source, error, recordings=args.recordings, min_free_gb=args.min_free_gb)
    status = exit_status(rows)
    if args.json:
        print(json.dumps({"ok": status == 0, "exit_status": status, "config": source or None,
                          "checks": [r.as_dict() for r in rows]}), flush=True)
    else:
        print(format_table(rows), flush=True)
    return status

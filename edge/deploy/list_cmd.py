"""``tomato-edge model list``: the installed models with their provenance, the active one marked.

Each model shows its card (what it is, what it was trained on and how, its
metrics and precision), its sha256, when and by whom it was installed, whether it
ever ran (install's check, the service's frames) and whether it was marked bad.
``--json`` prints the same as one JSON object, for scripts.
"""

from __future__ import annotations

import argparse
import json
import logging

from edge.deploy.commands import add_store_arguments, open_store
from edge.deploy.store import ActiveState, ModelRecord
from edge.detect.card import describe_input

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_store_arguments(p)
    p.add_argument("--json", action="store_true", help="one JSON object instead of the text listing")


def role_of(record_id: str | None, active: ActiveState) -> str:
    if record_id == active.current:
        return "active"
    return "previous" if record_id == active.previous else ""


def format_record(record: ModelRecord, active: ActiveState) -> str:
    """The text block of one model: its card, hash, install, runs and verdict."""
    card, check = record.card, record.check
    role = role_of(record.id, active)
    marker = "*" if role == "active" else " "
    metrics = ", ".join(f"{k} {v:g}" for k, v in card.get("metrics", {}).items()) or "none recorded"
    timing = (f": median {check['median_ms']:g} ms of {check['runs']} runs on scene {check['scene_seed']}, "
              f"{check['detections']} detections" if check else "")
    rows = [
        ("model", f"{card.get('name')} ({card.get('arch')}), {card.get('format')} {card.get('precision')}, "
                  f"input {describe_input(card.get('imgsz'), card.get('input_hw'))}, classes {', '.join(card.get('class_names', []))}"),
        ("sha256", record.sha256),
        ("installed", f"{record.installed_at} by {record.installed_by} from {record.source}"),
        ("ran", (f"yes, {record.ran_ok_how}" if record.ran_ok else "never") + timing),
        ("bad", f"yes: {record.bad_reason}" if record.bad else "no"),
        ("training data", card.get("training_data") or "not recorded"),
        ("training cmd", card.get("training_command") or "not recorded"),
        ("metrics", metrics),
    ]
    head = f"{marker} {record.id}  {record.artefact}" + (f"  ({role})" if role else "")
    return "\n".join([head, *(f"    {k:<14}{v}" for k, v in rows)])


def main(args: argparse.Namespace) -> int:
    """Print the store's models (text, or ``--json``) on stdout."""
    _cfg, _deploy, store = open_store(args)
    records = store.records()
    active = store.active()
    if args.json:
        print(json.dumps({"state_dir": str(store.root), "active": active.model_dump(),
                          "models": [r.model_dump() for r in records]}, indent=2))
        return 0
    print(f"model store {store.root}: {len(records)} installed")
    if active.current is None:
        print("* (the config's own detector.model_path, or the shipped default)  (active)")
    for record in records:
        print(format_record(record, active))
    if active.switched_at:
        print(f"last switch {active.switched_at} by {active.switched_by}: {active.reason}")
    return 0

"""The per-condition tables of ``docs/results.md``: picking and detection, held-out conditions apart.

A per-condition eval (``eval picking --conditions all``, ``model eval --conditions
all``) records, per row, the learned models it ran with (sha256 and the training
data from their cards). Each table has a row per condition and a column per model,
so a model before and after retraining stand side by side; a condition the model's
training profile never showed is marked, as the hold-out is the figure that says
how the model generalises.
"""

from __future__ import annotations

import re

from edge.sim.conditions import HELD_OUT, PROFILE_SHOWS


def trained_on_profile(training_data: str) -> str:
    """The scene profile a card's ``training_data`` names ("synthetic scenes (PROFILE)..."): "training",
    "default+training", ...; "default" where it names none (the cards from before profiles existed)."""
    m = re.search(r"synthetic scenes \(([^)]+)\)", training_data)
    return m.group(1) if m else "default"


def unseen(condition: str, profile: str) -> bool:
    """Whether a model trained on ``profile`` (names joined by '+') never saw ``condition``'s family of factors."""
    parts = profile.split("+")
    if condition == "default" or condition in parts or any(condition in PROFILE_SHOWS.get(p, ()) for p in parts):
        return False
    return condition in HELD_OUT if {"training", *PROFILE_SHOWS} & set(parts) else True


def _model_label(sha: str, training_data: str, input_normalisation: str = "x/255", input_size: str = "640") -> str:
    balanced = "" if input_normalisation == "x/255" else ", grey-world input"
    size = "" if input_size == "640" else f", {input_size} input"
    return f"{sha} ({trained_on_profile(training_data)} scenes{balanced}{size})"


def _picking_model(models: dict | None) -> tuple[str, str]:
    """(label, training profile) of the learned picking model an eval ran with (``models``: its provenance)."""
    model = next(iter((models or {}).values()), None)
    if model is None:
        return "no learned model", "default"
    return _model_label(model["sha256"], model["training_data"]), trained_on_profile(model["training_data"])


def picking_columns(results: list[dict]) -> dict[tuple[str, str], dict[str, dict]]:
    """{(segmenter and variant, model label): {condition: row}} over every per-condition eval picking result."""
    columns: dict[tuple[str, str], dict[str, dict]] = {}
    for result in results:
        for row in result.get("conditions", []):
            label, profile = _picking_model(row.get("models"))
            variant = row["segmenter"] if row.get("variant", "config") == "config" else \
                f"{row['segmenter']} ({row['variant']})"
            columns.setdefault((variant, label), {})[row["condition"]] = {**row, "_profile": profile}
    return columns


def _input_of(result: dict) -> str:
    """The detector's input normalisation in an eval result; older ones name only the mode, or nothing (plain)."""
    if "input_normalisation" in result:
        return result["input_normalisation"]
    mode = result.get("colour_balance", "model")
    if mode == "model":
        return result.get("normalisation", "x/255")
    return "grey_world" if mode == "grey_world" else "x/255"


def detection_columns(results: list[dict]) -> dict[str, dict[str, dict]]:
    """{model label: {condition: row}} over every per-condition model eval result."""
    columns: dict[str, dict[str, dict]] = {}
    for result in results:
        label = f"{result['model'].rsplit('/', 1)[-1]} {result['backend']}, " + _model_label(
            result.get("model_sha256", "?"), result.get("trained_on", ""), _input_of(result),
            str(result.get("input_size", "640"))) + _voting_note(result.get("box_merge_iou"), result.get("test_time_flip"))
        for row in result["conditions"]:
            columns.setdefault(label, {})[row["condition"]] = {**row, "_profile": trained_on_profile(
                result.get("trained_on", ""))}
    return columns


def _voting_note(merge_iou, flip=None) -> str:
    """A column's note of box voting after NMS and of the test-time flip, where a run used them (plain NMS
    and no flip, the runs before either existed, say nothing)."""
    return ("" if merge_iou is None else f", box voting IoU {merge_iou}") + (", test-time flip" if flip else "")


def _conditions(columns: dict) -> list[str]:
    seen: dict[str, None] = {}
    for rows in columns.values():
        seen.update(dict.fromkeys(rows))
    return list(seen)


def _mark(condition: str, profile: str) -> str:
    return " *" if unseen(condition, profile) else ""


def _cells(columns: dict, fmt) -> dict[str, list[str]]:
    """{condition: one cell per column}: ``fmt(row)`` and the unseen mark, or empty where a column lacks it."""
    return {condition: ["" if (r := rows.get(condition)) is None else fmt(r) + _mark(condition, r["_profile"])
                        for rows in columns.values()]
            for condition in _conditions(columns)}


def _table(title: str, intro: str, heads: list[str], cells: dict[str, list[str]]) -> list[str]:
    lines = [title, "", intro, "", "| condition | " + " | ".join(heads) + " |", "|" + "---|" * (len(heads) + 1)]
    for condition, row in cells.items():
        lines.append(f"| {condition} | " + " | ".join(row) + " |")
    return lines + [""]


def picking_table(results: list[dict]) -> list[str]:
    """Per condition: pick_success / depth within 2.5 mm of each (segmenter, model)."""
    columns = picking_columns(results)
    if not columns:
        return []
    cells = _cells(columns, lambda r: f"{r['pick_success']:.2f} / {r['depth_within_2_5mm']:.2f}")
    counts = sorted({r.get("count_per_condition") for r in results if r.get("conditions")})
    seeds = sorted({r.get("seed") for r in results if r.get("conditions")})
    intro = (f"`tomato-edge eval picking --conditions all --count {'/'.join(map(str, counts))} "
             f"--seed {'/'.join(map(str, seeds))}` on the true boxes: pick_success / depth within 2.5 mm. "
             "Columns are the segmenter and its learned model (sha256, and the scenes it was trained on); "
             "`*` marks a condition that model's training never showed. Held out of the training profile: "
             + ", ".join(HELD_OUT) + ".")
    heads = [f"{segmenter}, {label}" for segmenter, label in columns]
    return _table("## Picking by condition (`tomato-edge eval picking --conditions all`)", intro, heads, cells)


def detection_table(results: list[dict]) -> list[str]:
    """Per condition: mAP50 (P, R) of each detector."""
    columns = detection_columns(results)
    if not columns:
        return []
    cells = _cells(columns, lambda r: f"{r['mAP50']:.3f} ({r['precision']:.2f}, {r['recall']:.2f})")
    scenes = sorted({r["scenes_per_condition"] for r in results})
    seeds = sorted({r["scene_seed"] for r in results})
    intro = (f"`tomato-edge model eval --model M --conditions all --scenes {'/'.join(map(str, scenes))} "
             f"--scene-seed {'/'.join(map(str, seeds))}`: mAP50 (precision, recall) on scenes rendered per "
             "condition; `*` marks a condition the model's training never showed.")
    return _table("## Detection by condition (`tomato-edge model eval --conditions all`)", intro,
                  list(columns), cells)


def _settings_note(result: dict) -> str:
    """How a run's picking settings departed from its code's defaults, for its column; nothing where it did not
    record them (the runs from before they were recorded)."""
    changed = result.get("picking_settings_changed")
    if changed is None:
        return ""
    if not changed:
        return ", default picking settings"
    return ", picking " + ", ".join(f"{k}={'null' if v is None else v}" for k, v in sorted(changed.items()))


def end_to_end_table(results: list[dict]) -> list[str]:
    """Per condition: pick_success / target precision of each (detector, picking model) pair."""
    if not results:
        return []
    columns: dict[str, dict[str, dict]] = {}
    for result in results:
        det = _model_label(result.get("detector_sha256", "?"), result.get("trained_on", ""), _input_of(result),
                           str(result.get("input_size", "640")))
        pick, _ = _picking_model(result.get("models"))
        label = f"detector {det}{_voting_note(result.get('detector_box_merge_iou'), result.get('detector_test_time_flip'))}, {result['segmenter']} {pick}" \
                f"{_settings_note(result)}"
        profile = trained_on_profile(result.get("trained_on", ""))
        for row in result["conditions"]:
            columns.setdefault(label, {})[row["condition"]] = {**row, "_profile": profile}
    cells = _cells(columns, lambda r: f"{r['pick_success']:.2f} / {r['target_precision']:.2f}")
    scenes = sorted({r["scenes_per_condition"] for r in results})
    seeds = sorted({r["scene_seed"] for r in results})
    intro = (f"`tomato-edge eval end-to-end --conditions all --scenes {'/'.join(map(str, scenes))} --scene-seed "
             f"{'/'.join(map(str, seeds))}`: the detector's boxes into the picking path; pick_success (labelled "
             "stems picked) / target precision (targets sent that picked a stem). A column names the picking "
             "settings its run changed from the defaults of its day, where the run recorded them. `*`: a condition "
             "the detector's training never showed.")
    return _table("## End to end by condition (`tomato-edge eval end-to-end --conditions all`)", intro,
                  list(columns), cells)

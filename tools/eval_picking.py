"""``tomato-edge eval picking``: the picking path alone, on synthetic scenes, with oracle boxes.

Scenes from ``edge.sim.scene`` are rendered from ``--seed`` upwards until ``--count``
labelled stems are collected; the ground-truth boxes of the labelled stems go to
:func:`edge.picking.pick` as the detections (an oracle detector), so the figures
measure this path and nothing before it. The last line on stdout is one JSON object;
a progress bar goes to stderr.

Metrics (over the labelled stems unless said otherwise):

* ``pick_success``: OK, the point within 2 px of the true stem mask and within
  10 mm in 3-D of the true point on the stem's axis;
* ``point_on_mask`` and ``point_within_10mm``: the two halves of that;
* ``depth_abs_err_mm_median`` / ``_p95`` and ``depth_within_2_5mm``: |dz| of the
  picked (OK) stems against the true point's Z;
* ``secondary_used``: share of the stems given a depth where D1 was chosen;
* ``status_counts``: how many stems ended in each status (the no-target reasons).

Held-out conditions (``--condition NAME``, repeatable, or ``--conditions all``; the
names are :data:`edge.sim.conditions.CONDITIONS`, plus ``default``) score the same
count of stems on each condition's scenes apart, from the same seed; ``--variant
"LABEL: KEY=VALUE ..."`` (repeatable) adds another setting of the path, e.g.
``"kmeans: stem_map=null"``, run on every condition beside the configured one. The
JSON then carries ``conditions``, one row per (variant, condition) with the
metrics above; its top-level figures are those of the first row.

``--per-stem FILE`` adds one JSON line per stem (its scene seed, box, truth, status,
point, 3-D error, D and D1, the clustering's k), the place to start when a figure
moves: every stem can be re-rendered from its ``scene_seed``.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import sys
import time
from collections import Counter

import numpy as np

from tomato_edge_tools._condition_args import add_condition_arguments, requested_conditions

logger = logging.getLogger(__name__)

ON_MASK_PX = 2.0
WITHIN_3D_MM = 10.0
DZ_MM = 2.5


def share(count: int, of: int) -> float:
    """``count / of`` to 4 places; 0.0 for an empty set (no stems, no targets: nothing succeeded)."""
    return round(count / of, 4) if of else 0.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--count", type=int, default=500, help="labelled stems to evaluate (default 500)")
    parser.add_argument("--seed", type=int, default=1000, help="seed of the first scene (default 1000)")
    parser.add_argument("--config", default=None, help="YAML config whose picking/geometry sections are used")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")
    parser.add_argument("--feature-space", choices=["bgr", "lab", "hsv"], default=None,
                        help="override picking.feature_space")
    parser.add_argument("--no-surface-to-axis", action="store_true", help="set picking.surface_to_axis false")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a picking field, e.g. --set secondary_k_mm=4.2 (repeatable)")
    parser.add_argument("--no-depth-noise", action="store_true", help="scenes without depth noise")
    parser.add_argument("--no-holes", action="store_true", help="scenes without thin-stem depth loss")
    parser.add_argument("--no-flying", action="store_true", help="scenes without flying pixels")
    parser.add_argument("--box-jitter", type=float, default=0.0,
                        help="move each edge of the true boxes by up to this share of the box's size, at random, "
                             "as a detector's boxes would differ (default 0: the true boxes)")
    add_condition_arguments(parser, scored="the stems")
    parser.add_argument("--variant", action="append", default=[], metavar="'LABEL: KEY=VALUE ...'",
                        help="with conditions: also run the path with these picking overrides on top of the "
                             "configuration, e.g. 'kmeans: stem_map=null' (repeatable)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    parser.add_argument("--per-stem", metavar="FILE", default=None,
                        help="also write one JSON line per stem (truth, result, errors, debug) to FILE, "
                             "to see which stems fail and why")


def build_config(args):
    """The AppConfig of a run: file (or defaults) plus the command-line overrides."""
    import yaml

    from edge.config import load_config, parse_config

    base = load_config(args.config)
    data = base.model_dump()
    pick = data["picking"]
    if getattr(args, "feature_space", None):
        pick["feature_space"] = args.feature_space
    if getattr(args, "no_surface_to_axis", False):
        pick["surface_to_axis"] = False
    for item in getattr(args, "set", []) or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"--set wants KEY=VALUE, got {item!r}")
        pick[key.strip()] = yaml.safe_load(value)
    return parse_config(data)


def scene_options(args):
    from edge.sim.scene import SceneOptions

    return SceneOptions(depth_noise=not getattr(args, "no_depth_noise", False),
                        depth_holes_thin=not getattr(args, "no_holes", False),
                        flying_pixels=not getattr(args, "no_flying", False))


def iter_stems(count: int, seed: int, options, *, max_scenes: int | None = None):
    """Yield ``(scene, labelled_stems)`` from ``seed`` upwards until ``count`` stems are given."""
    from edge.sim.scene import render_scene

    given = 0
    s = seed
    limit = max_scenes if max_scenes is not None else 20 * count + 100
    while given < count and s < seed + limit:
        scene = render_scene(s, options, seq=s)
        stems = scene.labelled[: count - given]
        s += 1
        if stems:
            given += len(stems)
            yield scene, stems


def open_per_stem(path: str | None):
    """The ``--per-stem`` file opened for writing (a null context without one); a usage error if it cannot be."""
    if not path:
        return contextlib.nullcontext()
    try:
        return open(path, "w", encoding="utf-8")
    except OSError as e:
        raise SystemExit(f"--per-stem: cannot write {path}: {e.strerror}") from None


def target_outcome(px_from_mask: float, err_3d_mm: float, dz_mm: float | None = None) -> str:
    """What a target did for its stem.

    "picked" (within 2 px of its mask and 10 mm in 3-D of its picking point); "target
    off the stem"; else, on the stem but too far from its point, by the larger part
    of the error: "target depth off" (along the ray) or "target off the point" (across
    it: the point sits elsewhere on the stem, as when a box is set high or low). With
    ``dz_mm`` unknown every such target counts as "target depth off".

    Examples
    --------
    >>> target_outcome(0.0, 14.0, dz_mm=13.0), target_outcome(0.0, 14.0, dz_mm=2.0)
    ('target depth off', 'target off the point')
    """
    if px_from_mask > ON_MASK_PX:
        return "target off the stem"
    if err_3d_mm <= WITHIN_3D_MM:
        return "picked"
    if dz_mm is None or abs(dz_mm) ** 2 >= err_3d_mm ** 2 / 2.0:
        return "target depth off"
    return "target off the point"


def mask_distance_px(mask: np.ndarray, u: float, v: float) -> float:
    """Pixels from (u, v) to the nearest pixel of ``mask``; inf for an empty mask (the on-mask test)."""
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return float("inf")
    return float(np.sqrt(np.min((rows - v) ** 2 + (cols - u) ** 2)))


def _stem_record(scene, index: int, truth, res, near_px: float | None, err) -> dict:
    """One stem's line of ``--per-stem``: where it came from, what the path did, how far off."""
    keep = ("segmenter", "k", "stem_k", "stem_score", "k_fallback", "D_mm", "D1_mm", "n_valid", "width_px", "radius_mm",
            "t_ms")
    rec = {"scene_seed": scene.seed, "stem": index, "box_xyxy_px": [round(b, 2) for b in truth.box_xyxy_px],
           "seen_box_xyxy_px": [round(b, 2) for b in res.box_xyxy_px],
           "visible_fraction": round(truth.visible_fraction, 3), "radius_mm": round(truth.radius_mm, 3),
           "truth_uv_px": [round(c, 2) for c in truth.pick_uv_px],
           "truth_xyz_cam_mm": [round(c, 2) for c in truth.pick_xyz_cam_mm],
           "status": res.status.value, "reason": res.reason, "rule": res.rule, "depth_source": res.depth_source,
           "uv_px": None if res.uv_px is None else [round(c, 2) for c in res.uv_px],
           "xyz_cam_mm": None if res.xyz_cam_mm is None else [round(c, 2) for c in res.xyz_cam_mm],
           "debug": {k: res.debug[k] for k in keep if k in res.debug}}
    if err is not None:
        rec.update(px_from_mask=round(near_px, 3), err_3d_mm=round(float(np.linalg.norm(err)), 3),
                   dz_mm=round(float(err[2]), 3))
    return rec


def jitter_box(box, image_hw: tuple[int, int], share: float, rng: np.random.Generator) -> tuple[float, ...]:
    """``box`` (x1, y1, x2, y2) with each edge moved by up to ``share`` of the box's size, in the image.

    Examples
    --------
    >>> jitter_box((10.0, 20.0, 30.0, 60.0), (100, 100), 0.0, np.random.default_rng(0))
    (10.0, 20.0, 30.0, 60.0)
    """
    x1, y1, x2, y2 = box
    w, h = x2 - x1, y2 - y1
    d = rng.uniform(-share, share, 4) * np.array([w, h, w, h])
    x1, y1, x2, y2 = x1 + d[0], y1 + d[1], x2 + d[2], y2 + d[3]
    # Keep at least half the box, inside the image.
    x1, x2 = float(max(min(x1, x2 - w / 2), 0.0)), float(min(max(x2, x1 + w / 2), image_hw[1]))
    y1, y2 = float(max(min(y1, y2 - h / 2), 0.0)), float(min(max(y2, y1 + h / 2), image_hw[0]))
    return x1, y1, x2, y2


def evaluate(count: int, seed: int, config, options, *, progress: bool = True, per_stem=None,
             per_stem_tags: dict | None = None, box_jitter: float = 0.0) -> dict:
    """Run the picking path on ``count`` labelled synthetic stems and summarise it.

    ``per_stem``, an open text file, gets one JSON line per stem (:func:`_stem_record`),
    led by ``per_stem_tags`` when given (which condition and variant it came from).
    ``box_jitter`` > 0 moves each true box by :func:`jitter_box` (drawn from ``seed``)
    before the path sees it, as a detector's boxes would differ; the truth is unchanged.
    """
    from tqdm import tqdm

    from edge.picking import pick
    from edge.types import Detections, PickStatus

    tags = per_stem_tags or {}
    status = Counter()
    rules = Counter()
    n = success = on_mask = within = fallback = eroded_skip = with_depth = d1_used = 0
    dz: list[float] = []
    times: list[float] = []
    rng = np.random.default_rng(seed)
    bar = tqdm(total=count, file=sys.stderr, disable=not progress, desc="eval picking", unit="stem")
    for scene, stems in iter_stems(count, seed, options):
        boxes = [s.box_xyxy_px for s in stems]
        if box_jitter > 0:
            boxes = [jitter_box(b, scene.frame.bgr.shape[:2], box_jitter, rng) for b in boxes]
        results = pick(scene.frame, Detections.from_boxes(boxes), config.picking, config.geometry)
        for index, (truth, res) in enumerate(zip(stems, results, strict=True)):
            n += 1
            status[res.status.value] += 1
            times.append(res.debug.get("t_ms", float("nan")))
            fallback += bool(res.debug.get("k_fallback"))
            eroded_skip += bool(res.debug.get("erosion_skipped"))
            if res.depth_source is not None:
                with_depth += 1
                d1_used += res.depth_source == "D1"
            if res.status is not PickStatus.OK:
                if per_stem is not None:
                    per_stem.write(json.dumps({**tags, **_stem_record(scene, index, truth, res, None, None)}) + "\n")
                continue
            rules[res.rule] += 1
            near_px = mask_distance_px(truth.mask, *res.uv_px)
            near = near_px <= ON_MASK_PX
            err = np.asarray(res.xyz_cam_mm) - np.asarray(truth.pick_xyz_cam_mm)
            if per_stem is not None:
                per_stem.write(json.dumps({**tags, **_stem_record(scene, index, truth, res, near_px, err)}) + "\n")
            close = float(np.linalg.norm(err)) <= WITHIN_3D_MM
            on_mask += near
            within += close
            success += near and close
            dz.append(abs(float(err[2])))
        bar.update(len(stems))
    bar.close()
    dz_a = np.asarray(dz)
    t_a = np.asarray(times, dtype=np.float64)

    return {
        "n_stems": n,
        "pick_success": share(success, n),
        "point_on_mask": share(on_mask, n),
        "point_within_10mm": share(within, n),
        "picked": share(status.get("ok", 0), n),
        "depth_abs_err_mm_median": round(float(np.median(dz_a)), 3) if dz_a.size else None,
        "depth_abs_err_mm_p95": round(float(np.percentile(dz_a, 95)), 3) if dz_a.size else None,
        "depth_within_2_5mm": share(int(np.sum(dz_a <= DZ_MM)), dz_a.size),
        "secondary_used": share(d1_used, with_depth),
        "status_counts": {s.value: status.get(s.value, 0) for s in PickStatus},
        "rules": dict(rules),
        "k_fallback": share(fallback, n),
        "erosion_skipped": share(eroded_skip, n),
        "roi_ms_p50": round(float(np.nanmedian(t_a)), 3) if t_a.size else None,
        "seed": seed,
        "box_jitter": box_jitter,
        "config": {k: v for k, v in config.picking.model_dump().items() if k != "debug_dir"},
        "scene_options": {"depth_noise": options.depth_noise, "depth_holes_thin": options.depth_holes_thin,
                          "flying_pixels": options.flying_pixels},
    }


def main(args) -> int:
    if args.count < 1:
        print("tomato-edge eval picking: --count must be >= 1", file=sys.stderr)
        return 64
    if not 0.0 <= args.box_jitter <= 0.5:
        print(f"tomato-edge eval picking: --box-jitter must be in [0, 0.5], got {args.box_jitter}", file=sys.stderr)
        return 64
    if args.condition or args.conditions:
        return _main_conditions(args)
    config = build_config(args)
    options = scene_options(args)
    t0 = time.perf_counter()
    with open_per_stem(args.per_stem) as per_stem:
        out = evaluate(args.count, args.seed, config, options, progress=not args.no_progress, per_stem=per_stem,
                       box_jitter=args.box_jitter)
    if args.per_stem:
        out["per_stem"] = args.per_stem
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    if not args.json:
        for key in ("n_stems", "pick_success", "depth_within_2_5mm", "depth_abs_err_mm_median",
                    "depth_abs_err_mm_p95", "secondary_used", "status_counts"):
            print(f"{key}: {out[key]}")
    print(json.dumps(out, sort_keys=True))
    return 0


#: The figures a per-condition row keeps.
CONDITION_KEYS = ("n_stems", "pick_success", "point_on_mask", "point_within_10mm", "picked",
                  "depth_within_2_5mm", "depth_abs_err_mm_median", "depth_abs_err_mm_p95", "secondary_used",
                  "status_counts", "rules")


def parse_variant(text: str) -> tuple[str, list[str]]:
    """``"LABEL: KEY=VALUE KEY=VALUE"`` -> ``(LABEL, ["KEY=VALUE", ...])``.

    Examples
    --------
    >>> parse_variant("kmeans: stem_map=null d1_statistic=mean")
    ('kmeans', ['stem_map=null', 'd1_statistic=mean'])
    """
    label, sep, rest = text.partition(":")
    sets = rest.split()
    if not sep or not label.strip() or not sets or any("=" not in x for x in sets):
        raise SystemExit(f"--variant wants 'LABEL: KEY=VALUE ...', got {text!r}")
    return label.strip(), sets


def condition_options(name: str, args):
    """A condition's scene options, with the command's --no-* depth switches on top."""
    from dataclasses import replace

    from edge.sim.conditions import condition

    base = condition(name)
    return replace(base, depth_noise=base.depth_noise and not getattr(args, "no_depth_noise", False),
                   depth_holes_thin=base.depth_holes_thin and not getattr(args, "no_holes", False),
                   flying_pixels=base.flying_pixels and not getattr(args, "no_flying", False))


def evaluate_conditions(names: list[str], variants: list[tuple[str, object]], count: int, seed: int, args,
                        *, progress: bool = False, per_stem=None) -> list[dict]:
    """One row per (variant, condition): the condition's stems scored with the variant's config.

    ``per_stem``, an open text file, gets every stem's line (:func:`_stem_record`) with
    its ``condition`` and ``variant``.
    """
    rows = []
    for label, config in variants:
        for name in names:
            res = evaluate(count, seed, config, condition_options(name, args), progress=progress,
                           box_jitter=args.box_jitter, per_stem=per_stem,
                           per_stem_tags={"condition": name, "variant": label})
            row = {"variant": label, "condition": name, "segmenter": _segmenter(config.picking),
                   "models": learned_provenance(config.picking)}
            row.update({k: res[k] for k in CONDITION_KEYS})
            rows.append(row)
    return rows


def learned_provenance(picking) -> dict[str, dict[str, str]]:
    """Which learned models a picking config uses: each one's sha256 (first 12) and training data, from its card."""
    from edge.picking.ranker import load_ranker
    from edge.picking.stem_map import load_stem_map

    out = {}
    for what, model in (("stem_map", load_stem_map(picking.stem_map)),
                        ("stem_ranker", load_ranker(picking.stem_ranker) if picking.stem_map is None else None)):
        if model is not None:
            out[what] = {"sha256": model.card.sha256[:12], "training_data": model.card.training_data}
    return out


#: Picking fields that name a learned model: the models' provenance says which, not these.
_MODEL_FIELDS = frozenset({"stem_map", "stem_ranker"})


def changed_settings(picking) -> dict:
    """The picking settings of a run that differ from this code's defaults, {field: value} (models left out).

    An eval result records them, so that two runs of the same models under other
    settings never share a column of the generated tables.

    Examples
    --------
    >>> from edge.config import PickingConfig
    >>> changed_settings(PickingConfig())
    {}
    >>> changed_settings(PickingConfig(stem_map_low_threshold=None, stem_map=None))
    {'stem_map_low_threshold': None}
    """
    defaults = type(picking)().model_dump(mode="json")
    return {k: v for k, v in picking.model_dump(mode="json").items() if k not in _MODEL_FIELDS and v != defaults[k]}


def _segmenter(picking) -> str:
    if picking.stem_map is not None:
        return "stem map"
    return "K-means, ranker" if picking.stem_ranker is not None else "K-means, shape score"


def condition_table(rows: list[dict]) -> str:
    """The rows as a plain-text table, one line per (variant, condition)."""
    head = f"{'variant':<14} {'condition':<18} {'stems':>5} {'success':>8} {'on stem':>8} {'dz<=2.5':>8} {'dz p95':>8}"
    lines = [head]
    for r in rows:
        p95 = r["depth_abs_err_mm_p95"]
        lines.append(f"{r['variant']:<14} {r['condition']:<18} {r['n_stems']:>5} {r['pick_success']:>8.4f} "
                     f"{r['point_on_mask']:>8.4f} {r['depth_within_2_5mm']:>8.4f} "
                     f"{'' if p95 is None else round(p95, 2):>8}")
    return "\n".join(lines)


def _main_conditions(args) -> int:
    names = requested_conditions(args)
    config = build_config(args)
    variants = [("config", config)]
    for text in args.variant:
        label, sets = parse_variant(text)
        extra = argparse.Namespace(**{**vars(args), "set": list(args.set) + sets})
        variants.append((label, build_config(extra)))
    t0 = time.perf_counter()
    with open_per_stem(args.per_stem) as per_stem:
        rows = evaluate_conditions(names, variants, args.count, args.seed, args, progress=not args.no_progress,
                                   per_stem=per_stem)
    out = {k: rows[0][k] for k in CONDITION_KEYS}
    if args.per_stem:
        out["per_stem"] = args.per_stem
    out.update(seed=args.seed, box_jitter=args.box_jitter, count_per_condition=args.count,
               config={k: v for k, v in config.picking.model_dump().items() if k != "debug_dir"},
               variants={label: sets for label, sets in (parse_variant(t) for t in args.variant)},
               conditions=rows, wall_s=round(time.perf_counter() - t0, 1))
    if not args.json:
        print(condition_table(rows))
    print(json.dumps(out, sort_keys=True))
    return 0

"""``tomato-edge eval compare``: two ``--per-stem`` files paired stem by stem.

Two runs of ``eval end-to-end`` (or of ``eval picking``) on the same scenes, with two
detectors or two settings, differ on some stems each way. Whether the difference in
pick_success is more than chance is a question about those discordant stems only:
the exact McNemar test (a two-sided binomial test of the stems only A picked against
those only B picked). Per condition this prints both successes, the discordant
counts, the test's p-value and, for end-to-end files, how each stem's outcome moved
(``eval end-to-end``'s outcomes: picked, not detected, no target, target off the
stem, target depth off, target off the point). The last line on stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

from tomato_edge_tools.eval_picking import target_outcome

#: A p-value below this is reported as a difference beyond chance.
ALPHA = 0.05


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("a", metavar="A.jsonl", help="the first run's --per-stem file (the baseline)")
    parser.add_argument("b", metavar="B.jsonl", help="the second run's --per-stem file, on the same scenes")
    parser.add_argument("--variant-a", default=None, metavar="NAME",
                        help="take only this variant's lines of A (an eval picking --variant label, or config), "
                             "so two variants of one file can be paired: A.jsonl A.jsonl --variant-a config "
                             "--variant-b NAME")
    parser.add_argument("--variant-b", default=None, metavar="NAME", help="the same for B")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")


def stem_outcomes(path: Path, variant: str | None = None) -> dict[tuple, str]:
    """Each stem's outcome in a ``--per-stem`` file, keyed by (condition, variant, scene seed, stem).

    ``eval end-to-end`` lines carry their outcome; an ``eval picking`` line is
    "picked" when its target is on the stem and within 10 mm, else its status or
    "target off the stem" / "target depth off" / "target off the point". With ``variant`` only that
    variant's lines are kept, keyed without it.

    Raises
    ------
    ValueError
        A line is not a JSON object of either command's files.
    """
    out: dict[tuple, str] = {}
    with open(path, encoding="utf-8") as fh:
        for n, line in enumerate(fh, 1):
            try:
                rec = json.loads(line)
                if rec.get("kind", "stem") != "stem":
                    continue
                if variant is not None and rec.get("variant", "config") != variant:
                    continue
                key = (rec.get("condition", "default"), None if variant is not None else rec.get("variant"),
                       int(rec["scene_seed"]), int(rec["stem"]))
            except (ValueError, KeyError, TypeError, AttributeError) as e:
                raise ValueError(f"{path}:{n}: not a --per-stem line ({e})") from None
            out[key] = rec["outcome"] if "outcome" in rec else _picking_outcome(rec)
    return out


def _picking_outcome(rec: dict) -> str:
    if rec.get("status") != "ok":
        return str(rec.get("status"))
    return target_outcome(rec["px_from_mask"], rec["err_3d_mm"], rec.get("dz_mm"))


def mcnemar_p(only_a: int, only_b: int) -> float:
    """Exact two-sided McNemar p-value of ``only_a`` against ``only_b`` discordant pairs (1 when there are none).

    Examples
    --------
    >>> mcnemar_p(21, 17) > 0.5, mcnemar_p(20, 4) < 0.01, mcnemar_p(0, 0)
    (True, True, 1.0)
    """
    from scipy.stats import binomtest

    n = only_a + only_b
    return 1.0 if n == 0 else float(binomtest(only_a, n, 0.5).pvalue)


def compare(a: dict[tuple, str], b: dict[tuple, str]) -> list[dict]:
    """One row per (condition, variant) of the stems in both runs: successes, discordant stems, p, moves."""
    groups: dict[tuple, list[tuple]] = {}
    for key in sorted(a.keys() & b.keys(), key=str):
        groups.setdefault(key[:2], []).append(key)
    rows = []
    for (cond, variant), keys in groups.items():
        pa = sum(a[k] == "picked" for k in keys)
        pb = sum(b[k] == "picked" for k in keys)
        only_a = sum(a[k] == "picked" and b[k] != "picked" for k in keys)
        only_b = sum(b[k] == "picked" and a[k] != "picked" for k in keys)
        p = mcnemar_p(only_a, only_b)
        moves = Counter(f"{a[k]} -> {b[k]}" for k in keys if a[k] != b[k])
        rows.append({"condition": cond, "variant": variant, "stems": len(keys),
                     "pick_success_a": round(pa / len(keys), 4), "pick_success_b": round(pb / len(keys), 4),
                     "only_a": only_a, "only_b": only_b, "mcnemar_p": round(p, 4), "beyond_chance": p < ALPHA,
                     "moves": dict(moves.most_common())})
    return rows


def main(args: argparse.Namespace) -> int:
    try:
        a, b = stem_outcomes(Path(args.a), args.variant_a), stem_outcomes(Path(args.b), args.variant_b)
    except OSError as e:
        raise SystemExit(f"cannot read {e.filename}: {e.strerror}") from None
    except ValueError as e:
        raise SystemExit(str(e)) from None
    rows = compare(a, b)
    if not rows:
        raise SystemExit(f"{args.a} and {args.b} share no stem: were they run on the same scenes?")
    out = {"a": args.a, "b": args.b, "variant_a": args.variant_a, "variant_b": args.variant_b,
           "stems_only_in_a": len(a.keys() - b.keys()),
           "stems_only_in_b": len(b.keys() - a.keys()), "alpha": ALPHA, "conditions": rows}
    if not args.json:
        for r in rows:
            label = r["condition"] + (f" [{r['variant']}]" if r["variant"] else "")
            print(f"{label:<24} stems {r['stems']:>4}  A {r['pick_success_a']:.3f}  B {r['pick_success_b']:.3f}  "
                  f"only A {r['only_a']:>3}  only B {r['only_b']:>3}  p {r['mcnemar_p']:.3f}"
                  + ("  (beyond chance)" if r["beyond_chance"] else ""))
    print(json.dumps(out, sort_keys=True))
    return 0

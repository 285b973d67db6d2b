"""The page of ``tomato-edge report``: one self-contained HTML file from the figures.

Everything is inline: plots are SVG (:mod:`tomato_edge_tools._svg`), pictures are
``data:`` URIs, the style is one ``<style>`` block, and there is no script, so the
page opens from a USB stick on a machine with no network. Sections, each a
``<section>`` with a stable id: ``overview``, ``paper`` (the paper's figures beside
ours), ``detection`` (P, R, mAP, PR curve), ``picking`` (success, depth-error
histogram), ``misses`` (gallery of the worst frames) and ``latency`` (per-stage
breakdown). A section without the data it needs says why instead of plotting.
"""

from __future__ import annotations

import logging
from html import escape

import numpy as np

from tomato_edge_tools import _svg as svg

logger = logging.getLogger(__name__)

#: The paper's own figures (Frontiers in Plant Science 2024, Table 3 and section 3),
#: on its greenhouse images: detection of FastMLCA-YOLOv8, picking-point success,
#: and the depth error bound.
PAPER = {"precision": 0.902, "recall": 0.831, "mAP50": 0.913, "mAP50_95": 0.473,
         "pick_success": 0.913, "depth_bound_mm": 2.5}

_STYLE = """
body{font-family:system-ui,sans-serif;max-width:1180px;margin:1.5em auto;padding:0 1em;color:#222}
h1{margin-bottom:.2em}h2{border-bottom:2px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0}th,td{padding:3px 12px;border-bottom:1px solid #ddd;text-align:right}
th:first-child,td:first-child{text-align:left}.na{color:#955;font-style:italic}
.plots{display:flex;flex-wrap:wrap;gap:1em}.plots svg{border:1px solid #eee;background:#fff}
.gallery{display:grid;grid-template-columns:repeat(auto-fill,minmax(540px,1fr));gap:1em}
figure{margin:0;border:1px solid #ddd;padding:.5em}figure img{width:100%}figcaption ul{margin:.3em 0;padding-left:1.2em}
.small{color:#666;font-size:.9em}
"""


def _fmt(v, pct: bool = False, nd: int = 3) -> str:
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "n/a"
    return f"{100 * v:.1f} %" if pct else f"{v:.{nd}f}"


def _table(head: list[str], rows: list[list[str]]) -> str:
    h = "".join(f"<th>{escape(c)}</th>" for c in head)
    body = "".join("<tr>" + "".join(f"<td>{escape(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def _section(sid: str, title: str, body: str) -> str:
    return f'<section id="{sid}"><h2>{escape(title)}</h2>\n{body}\n</section>'


def _na(text: str) -> str:
    return f'<p class="na">{escape(text)}</p>'


def overview(meta: dict, s: dict) -> str:
    rows = [["source", meta["source"]], ["frames", str(s["frames"])], ["detector", meta["detector"]],
            ["picking path", meta["picking"]], ["written", meta["written"]]]
    return _section("overview", "Overview", _table(["", ""], rows))


def paper(s: dict) -> str:
    det, pick = s["detection"] or {}, s["picking"] or {}
    rows = [["precision", _fmt(PAPER["precision"]), _fmt(det.get("precision"))],
            ["recall", _fmt(PAPER["recall"]), _fmt(det.get("recall"))],
            ["mAP50", _fmt(PAPER["mAP50"]), _fmt(det.get("mAP50"))],
            ["mAP50-95", _fmt(PAPER["mAP50_95"]), _fmt(det.get("mAP50_95"))],
            ["picking-point success", _fmt(PAPER["pick_success"], True), _fmt(pick.get("success"), True)],
            ["depth error within +-2.5 mm", "all (the paper's bound)", _fmt(pick.get("depth_within_2_5mm"), True)],
            ["median |depth error|", "-", "n/a" if pick.get("depth_abs_err_mm_median") is None
             else f"{pick['depth_abs_err_mm_median']:.2f} mm"]]
    groups = {"P": {"paper": PAPER["precision"], "ours": det.get("precision")},
              "R": {"paper": PAPER["recall"], "ours": det.get("recall")},
              "mAP50": {"paper": PAPER["mAP50"], "ours": det.get("mAP50")},
              "mAP50-95": {"paper": PAPER["mAP50_95"], "ours": det.get("mAP50_95")},
              "picking": {"paper": PAPER["pick_success"], "ours": pick.get("success")}}
    body = (_table(["figure", "paper (Table 3, section 3)", "this report"], rows)
            + '<div class="plots">' + svg.grouped_bars(groups, title="The paper's figures beside ours",
                                                        y_label="share") + "</div>"
            + '<p class="small">The paper measured FastMLCA-YOLOv8 on its own 10,180 greenhouse images; '
              "these figures come from the source named above, so they compare the method, not the data.</p>")
    return _section("paper", "The paper beside this run", body)


def detection(s: dict) -> str:
    det, pr = s["detection"], s["pr_curve"]
    if det is None:
        return _section("detection", "Detection", _na("No labels in this source: precision, recall and mAP "
                                                      "need a labelled data set or synthetic scenes."))
    rows = [["precision", _fmt(det["precision"])], ["recall", _fmt(det["recall"])], ["mAP50", _fmt(det["mAP50"])],
            ["mAP50-95", _fmt(det["mAP50_95"])], ["images", str(det["images"])], ["labels", str(det["labels"])],
            ["predictions (conf >= 0.001)", str(det["predictions"])]]
    plot = svg.line_plot({"PR at IoU 0.5": (pr["recall"], pr["precision"])}, title="Precision-recall curve",
                         x_label="recall", y_label="precision", x_range=(0.0, 1.0), y_range=(0.0, 1.0))
    body = (_table(["", ""], rows) + f'<div class="plots">{plot}</div>'
            + '<p class="small">Matched as <code>tomato-edge model eval --boxes image</code> does (ultralytics\' '
              "rules, boxes in frame pixels); P and R at the confidence of the best F1.</p>")
    return _section("detection", "Detection", body)


def picking(s: dict) -> str:
    p = s["picking"]
    counts = _table(["status of the picking path (every kept box)", "boxes"],
                    [[k, str(v)] for k, v in sorted(s["status_counts"].items())]) if s["status_counts"] else ""
    if p is None:
        return _section("picking", "Picking", _na("No ground truth in this source: picking success and depth "
                                                  "errors need synthetic scenes or a data set written by "
                                                  "tomato-edge synth.") + counts)
    o = p["outcomes"]
    rows = [["labelled stems", str(p["stems"])], ["picked successfully", _fmt(p["success"], True)],
            ["detected (IoU >= 0.5)", _fmt(p["detected"], True)],
            ["success among detected", _fmt(p["success_of_detected"], True)],
            ["measured but off", str(o["off"])], ["detected, no target", str(o["no_target"])],
            ["not detected", str(o["not_detected"])], ["boxes on no labelled stem", str(p["false_detections"])],
            ["depth error within +-2.5 mm", _fmt(p["depth_within_2_5mm"], True)],
            ["median / p95 |depth error|", f"{_fmt(p['depth_abs_err_mm_median'], nd=2)} / "
                                           f"{_fmt(p['depth_abs_err_mm_p95'], nd=2)} mm"]]
    errs = s["depth_errors_mm"]
    plot = (svg.histogram(errs, title="Depth error of the measured points", x_label="measured - true depth (mm)",
                          edges=np.linspace(-10, 10, 41), marks=(-2.5, 2.5))
            if errs else "")
    crit = (f"Success: a kept box on the stem (IoU >= 0.5), a measured point within {p['within_3d_mm']:g} mm "
            "in 3-D of the true one" + (f" and within {p['on_mask_px']:g} px of the stem's mask" if
                                        p["on_mask_checked"] else " (no masks here: the on-stem check is left out)")
            + ". Errors beyond +-10 mm are drawn in the end bins; the dashed lines are the paper's +-2.5 mm.")
    body = (_table(["", ""], rows) + (f'<div class="plots">{plot}</div>' if plot else _na("No measured point."))
            + f'<p class="small">{escape(crit)}</p>' + counts)
    return _section("picking", "Picking", body)


def misses(s: dict) -> str:
    items = s["worst"]
    if not items:
        return _section("misses", "Worst misses", _na("No frame with a miss."))
    figs = []
    for it in items:
        notes = "".join(f"<li>{escape(n)}</li>" for n in it["notes"])
        figs.append(f'<figure><img alt="{escape(it["title"])}" src="data:image/jpeg;base64,{it["jpeg_base64"]}">'
                    f"<figcaption><b>{escape(it['title'])}</b><ul>{notes}</ul></figcaption></figure>")
    legend = ('<p class="small">Boxes: green a target, orange no depth, red no target; cyan the labels. '
              "Worst first (not detected counts most, then no target, then off, then a box on nothing).</p>")
    return _section("misses", "Worst misses", legend + '<div class="gallery">' + "".join(figs) + "</div>")


def latency(s: dict) -> str:
    lat, per = s["latency_ms"], s["per_frame_ms"]
    if not s["frames"]:
        return _section("latency", "Latency per stage", _na("No frame was processed."))
    rows = [[k, *(_fmt(v[q], nd=2) for q in ("p50", "p90", "p99", "mean"))] for k, v in lat.items()]
    bar = svg.stacked_bar({"detect": lat["detect"]["p50"], "pick": lat["pick"]["p50"]},
                          title="Median time per frame, by stage", x_label="ms")
    n = len(per["detect"])
    line = svg.line_plot({"detect": (range(n), per["detect"]), "pick": (range(n), per["pick"]),
                          "read": (range(n), per["read"])}, title="Time per frame", x_label="frame",
                         y_label="ms")
    body = (_table(["stage (ms)", "p50", "p90", "p99", "mean"], rows) + f'<div class="plots">{bar}{line}</div>'
            + '<p class="small">read: loading or rendering the frame (not an appliance stage); detect: the '
              "detector at evaluation thresholds; pick: the picking path on the kept boxes, drawing images kept. "
              "On this machine, at this run; the loop's own figures come from tomato-edge bench loop.</p>")
    return _section("latency", "Latency per stage", body)


def render(meta: dict, s: dict) -> str:
    """The whole page for ``s`` (:meth:`Evaluation.summary`) and ``meta`` (source, detector, ...)."""
    sections = [overview(meta, s), paper(s), detection(s), picking(s), misses(s), latency(s)]
    return ("<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>tomato-edge report: {escape(meta['source'])}</title><style>{_STYLE}</style></head>"
            f"<body><h1>tomato-edge report</h1><p class=\"small\">{escape(meta['source'])}</p>\n"
            + "\n".join(sections) + "\n</body></html>\n")

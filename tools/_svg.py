"""Plots as plain inline SVG text, for pages that must carry everything in one file.

The report (:mod:`tomato_edge_tools.report_cmd`) draws a few simple plots: curves, a
histogram, horizontal and grouped bars. Writing the SVG here keeps matplotlib out
of the appliance's dependencies, and the output is small, sharp at any size, and
testable as text. Every plot is one ``<svg>`` element with a ``<title>``, axes with
ticks, and its data as ``<path>`` or ``<rect>`` elements with a ``data-series``
attribute naming the series it draws.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from html import escape

import numpy as np

logger = logging.getLogger(__name__)

#: Series colours, colour-blind safe (Okabe and Ito).
PALETTE = ("#0072b2", "#e69f00", "#009e73", "#d55e00", "#cc79a7", "#56b4e9", "#f0e442")
_W, _H = 560, 320
_LEFT, _RIGHT, _TOP, _BOTTOM = 62, 16, 30, 48


@dataclass(frozen=True)
class _Frame:
    """The plot area and the data ranges mapped onto it."""

    x0: float
    x1: float
    y0: float
    y1: float
    width: int = _W
    height: int = _H

    def px(self, x: float) -> float:
        span = (self.x1 - self.x0) or 1.0
        return _LEFT + (x - self.x0) / span * (self.width - _LEFT - _RIGHT)

    def py(self, y: float) -> float:
        span = (self.y1 - self.y0) or 1.0
        return self.height - _BOTTOM - (y - self.y0) / span * (self.height - _TOP - _BOTTOM)


def nice_ticks(lo: float, hi: float, n: int = 5) -> list[float]:
    """About ``n`` round tick values covering [lo, hi].

    Examples
    --------
    >>> nice_ticks(0.0, 1.0)
    [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    """
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        return [lo]
    raw = (hi - lo) / max(n, 1)
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    first = math.ceil(lo / step - 1e-9) * step
    return [round(first + i * step, 10) for i in range(int((hi - first) / step + 1e-9) + 1)]


def _label(v: float) -> str:
    return f"{v:g}"


def _open(title: str, f: _Frame) -> list[str]:
    return [f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {f.width} {f.height}" width="{f.width}" '
            f'height="{f.height}" role="img" font-family="sans-serif" font-size="12">',
            f"<title>{escape(title)}</title>",
            f'<text x="{f.width / 2:.0f}" y="18" text-anchor="middle" font-size="14">{escape(title)}</text>']


def _axes(f: _Frame, x_label: str, y_label: str, *, x_ticks: bool = True) -> list[str]:
    out = [f'<g class="axes" stroke="#444" fill="none"><path d="M{_LEFT},{_TOP} V{f.height - _BOTTOM} '
           f'H{f.width - _RIGHT}"/></g>']
    for y in nice_ticks(f.y0, f.y1):
        yy = f.py(y)
        out.append(f'<path d="M{_LEFT - 4},{yy:.1f} H{f.width - _RIGHT}" stroke="#ddd"/>'
                   f'<text x="{_LEFT - 7}" y="{yy + 4:.1f}" text-anchor="end">{_label(y)}</text>')
    if x_ticks:
        for x in nice_ticks(f.x0, f.x1):
            xx = f.px(x)
            out.append(f'<path d="M{xx:.1f},{f.height - _BOTTOM} v4" stroke="#444"/>'
                       f'<text x="{xx:.1f}" y="{f.height - _BOTTOM + 17}" text-anchor="middle">{_label(x)}</text>')
    out.append(f'<text x="{(_LEFT + f.width - _RIGHT) / 2:.0f}" y="{f.height - 10}" '
               f'text-anchor="middle">{escape(x_label)}</text>')
    out.append(f'<text transform="translate(14 {(f.height - _BOTTOM + _TOP) / 2:.0f}) rotate(-90)" '
               f'text-anchor="middle">{escape(y_label)}</text>')
    return out


def _legend(names: Sequence[str], f: _Frame) -> list[str]:
    out = []
    for i, name in enumerate(names):
        y = _TOP + 8 + 16 * i
        out.append(f'<rect x="{f.width - _RIGHT - 150}" y="{y - 8}" width="10" height="10" '
                   f'fill="{PALETTE[i % len(PALETTE)]}"/><text x="{f.width - _RIGHT - 135}" y="{y + 1}">'
                   f"{escape(name)}</text>")
    return out


def line_plot(series: dict[str, tuple[Sequence[float], Sequence[float]]], *, title: str, x_label: str,
              y_label: str, x_range: tuple[float, float] | None = None,
              y_range: tuple[float, float] | None = None) -> str:
    """Curves as one SVG; ``series`` maps a name to its (x, y) values.

    Parameters
    ----------
    series : dict of str to (x, y)
        Each x and y a sequence of the same length; non-finite points are left out.
    title, x_label, y_label : str
    x_range, y_range : (float, float), optional
        Axis ranges; default: the data's.

    Returns
    -------
    str
        An ``<svg>`` element.
    """
    pts = {k: _finite_xy(x, y) for k, (x, y) in series.items()}
    every = [p for v in pts.values() for p in v] or [(0.0, 0.0), (1.0, 1.0)]
    xs, ys = [p[0] for p in every], [p[1] for p in every]
    (x0, x1), (y0, y1) = x_range or (min(xs), max(xs)), y_range or (min(0.0, min(ys)), max(ys) * 1.05 or 1.0)
    f = _Frame(x0, x1, y0, y1)
    out = _open(title, f) + _axes(f, x_label, y_label)
    for i, (name, p) in enumerate(pts.items()):
        if not p:
            continue
        d = "M" + " L".join(f"{f.px(x):.1f},{f.py(y):.1f}" for x, y in p)
        out.append(f'<path data-series="{escape(name)}" d="{d}" fill="none" stroke="{PALETTE[i % len(PALETTE)]}" '
                   'stroke-width="2"/>')
    out += _legend(list(pts), f) + ["</svg>"]
    return "\n".join(out)


def _finite_xy(x: Sequence[float], y: Sequence[float]) -> list[tuple[float, float]]:
    return [(float(a), float(b)) for a, b in zip(x, y, strict=True) if math.isfinite(a) and math.isfinite(b)]


def histogram(values: Sequence[float], *, title: str, x_label: str, edges: Sequence[float],
              marks: Sequence[float] = ()) -> str:
    """A histogram of ``values`` over ``edges``; values beyond them go to the end bins.

    ``marks`` are x positions drawn as dashed vertical lines (tolerances).
    """
    e = np.asarray(edges, np.float64)
    v = np.clip(np.asarray(values, np.float64), e[0], e[-1])
    counts, _ = np.histogram(v[np.isfinite(v)], bins=e)
    # Counts are whole: a top of at least 5 keeps the ticks on integers.
    f = _Frame(float(e[0]), float(e[-1]), 0.0, float(max(math.ceil(counts.max(initial=0) * 1.1), 5)))
    out = _open(title, f) + _axes(f, x_label, "stems")
    for lo, hi, c in zip(e[:-1], e[1:], counts, strict=True):
        if c:
            out.append(f'<rect data-series="count" x="{f.px(lo) + 0.5:.1f}" y="{f.py(c):.1f}" '
                       f'width="{max(f.px(hi) - f.px(lo) - 1, 0.5):.1f}" height="{f.py(0) - f.py(c):.1f}" '
                       f'fill="{PALETTE[0]}"><title>{lo:g} to {hi:g}: {c}</title></rect>')
    for m in marks:
        out.append(f'<path data-series="mark" d="M{f.px(m):.1f},{_TOP} V{f.height - _BOTTOM}" '
                   f'stroke="{PALETTE[3]}" stroke-dasharray="5 4" stroke-width="1.5"/>')
    out.append("</svg>")
    return "\n".join(out)


def grouped_bars(groups: dict[str, dict[str, float | None]], *, title: str, y_label: str,
                 y_max: float = 1.0) -> str:
    """Bars per group (x) and series (colour); ``groups[g][s]`` is a height, None for no bar."""
    names = list(dict.fromkeys(s for g in groups.values() for s in g))
    f = _Frame(0.0, float(max(len(groups), 1)), 0.0, y_max)
    out = _open(title, f) + _axes(f, "", y_label, x_ticks=False)
    slot = (f.px(1) - f.px(0)) * 0.8 / max(len(names), 1)
    for gi, (group, bars) in enumerate(groups.items()):
        left = f.px(gi) + (f.px(1) - f.px(0)) * 0.1
        for si, name in enumerate(names):
            h = bars.get(name)
            if h is None or not math.isfinite(h):
                continue
            out.append(f'<rect data-series="{escape(name)}" x="{left + si * slot:.1f}" y="{f.py(h):.1f}" '
                       f'width="{slot - 2:.1f}" height="{f.py(0) - f.py(h):.1f}" fill="{PALETTE[si % len(PALETTE)]}">'
                       f"<title>{escape(group)} {escape(name)}: {h:.3f}</title></rect>")
        out.append(f'<text x="{f.px(gi + 0.5):.1f}" y="{f.height - _BOTTOM + 17}" '
                   f'text-anchor="middle">{escape(group)}</text>')
    out += _legend(names, f) + ["</svg>"]
    return "\n".join(out)


def stacked_bar(parts: dict[str, float], *, title: str, x_label: str) -> str:
    """One horizontal bar split into ``parts`` (name to a non-negative length), labelled."""
    total = sum(v for v in parts.values() if math.isfinite(v)) or 1.0
    f = _Frame(0.0, total, 0.0, 1.0, height=150)
    out = _open(title, f)
    x = 0.0
    for i, (name, v) in enumerate(parts.items()):
        if not math.isfinite(v) or v <= 0:
            continue
        colour = PALETTE[i % len(PALETTE)]
        out.append(f'<rect data-series="{escape(name)}" x="{f.px(x):.1f}" y="{_TOP + 10}" '
                   f'width="{f.px(x + v) - f.px(x):.1f}" height="40" fill="{colour}">'
                   f"<title>{escape(name)}: {v:.2f}</title></rect>")
        out.append(f'<text x="{f.px(x):.1f}" y="{_TOP + 68 + 14 * (i % 2)}" fill="{colour}">'
                   f"{escape(name)} {v:.1f}</text>")
        x += v
    for t in nice_ticks(0.0, total):
        out.append(f'<text x="{f.px(t):.1f}" y="{_TOP + 106}" text-anchor="middle" fill="#666">{_label(t)}</text>')
    out.append(f'<text x="{f.width / 2:.0f}" y="{f.height - 6}" text-anchor="middle">{escape(x_label)}</text>')
    out.append("</svg>")
    return "\n".join(out)

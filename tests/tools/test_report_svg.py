"""The report's SVG plots and its measuring functions, as text and numbers."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from edge.types import Detections, PickResult, PickStatus
from tomato_edge_tools import _svg as svg
from tomato_edge_tools._report_data import TruthStem, match_labels, runtime_subset, stem_outcome

NS = "{http://www.w3.org/2000/svg}"


@pytest.mark.parametrize("lo, hi, expected", [
    (0.0, 1.0, [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]),   # unit range: fifths
    (-10.0, 10.0, [-10, -5, 0, 5, 10]),            # symmetric
    (0.0, 1234.0, [0, 250, 500, 750, 1000]),       # steps of 2.5 x 10^k
    (3.0, 3.0, [3.0]),                             # empty range: one tick
])
def test_nice_ticks(lo, hi, expected):
    assert svg.nice_ticks(lo, hi) == pytest.approx(expected)


def _parse(text: str) -> ET.Element:
    return ET.fromstring(text)   # well-formed XML, or this raises


def test_line_plot_leaves_non_finite_points_out_and_escapes_its_title():
    root = _parse(svg.line_plot({"a<b": ([0, 1, 2], [0.0, float("nan"), 1.0])}, title="x & y", x_label="x",
                                y_label="y"))
    assert root.find(f"{NS}title").text == "x & y"
    (path,) = [p for p in root.iter(f"{NS}path") if p.get("data-series") == "a<b"]
    assert len(re.findall(r"[ML]", path.get("d"))) == 2


def test_histogram_puts_values_beyond_the_edges_in_the_end_bins():
    root = _parse(svg.histogram([-50.0, 0.2, 0.3, 50.0], title="h", x_label="mm", edges=[-1, 0, 1],
                                marks=(0.5,)))
    bars = [r for r in root.iter(f"{NS}rect") if r.get("data-series") == "count"]
    counts = sorted(int(r.find(f"{NS}title").text.rsplit(": ", 1)[1]) for r in bars)
    assert counts == [1, 3]    # -50 in the first bin; 0.2, 0.3 and 50 in the last
    assert [p for p in root.iter(f"{NS}path") if p.get("data-series") == "mark"]


def test_grouped_bars_skip_missing_values():
    root = _parse(svg.grouped_bars({"P": {"paper": 0.9, "ours": None}, "R": {"paper": 0.8, "ours": 0.7}},
                                   title="g", y_label="share"))
    drawn = [r.get("data-series") for r in root.iter(f"{NS}rect") if r.get("data-series")]
    assert sorted(drawn) == ["ours", "paper", "paper"]


def _dets(boxes, scores) -> Detections:
    return Detections.from_boxes(boxes, score=scores)


def test_runtime_subset_keeps_what_the_appliance_would():
    d = _dets([[0, 0, 10, 10], [1, 1, 10, 10], [50, 50, 60, 60], [70, 70, 80, 80]], [0.9, 0.8, 0.6, 0.1])
    kept = runtime_subset(d, conf=0.25, iou=0.45, max_det=32)
    # the second overlaps the first (IoU 0.81) and goes; the last is below the threshold
    assert kept.score.tolist() == pytest.approx([0.9, 0.6])


def test_runtime_subset_votes_as_the_appliance_does():
    d = _dets([[0, 0, 10, 10], [0, 2, 10, 12], [50, 50, 60, 60], [0, 4, 10, 14]], [0.6, 0.2, 0.9, 0.1])
    kept = runtime_subset(d, conf=0.15, iou=0.45, max_det=32, merge_iou=0.6)
    assert kept.score.tolist() == pytest.approx([0.9, 0.6])
    # the box below the threshold does not vote; the second (IoU 0.67) does, with a quarter of the weight
    np.testing.assert_allclose(kept.xyxy_px, [[50, 50, 60, 60], [0, 0.5, 10, 10.5]], rtol=0, atol=1e-5)
    assert runtime_subset(d, conf=0.15, iou=0.45, max_det=32).xyxy_px[1].tolist() == pytest.approx([0, 0, 10, 10])


def test_match_labels_gives_each_label_one_box_best_score_first():
    truth = np.array([[0, 0, 10, 10], [100, 100, 110, 110]], np.float64)
    d = _dets([[0, 0, 10, 9], [0, 0, 10, 10], [300, 300, 310, 310]], [0.5, 0.9, 0.8])
    assert match_labels(truth, d) == {0: 1}     # box 1 (0.9) takes label 0; box 0 finds it taken


def _ok(xyz, uv=(5.0, 5.0)) -> PickResult:
    return PickResult(PickStatus.OK, (0, 0, 10, 10), 0.9, uv_px=uv, depth_mm=xyz[2], depth_source="D",
                      xyz_cam_mm=xyz, xyz_base_mm=xyz)


@pytest.mark.parametrize("res, mask, kind", [
    (None, None, "not_detected"),                                                  # no box on the stem
    (PickResult(PickStatus.NO_VALID_DEPTH, (0, 0, 10, 10), 0.9), None, "no_target"),  # box, no point
    (_ok((0.0, 0.0, 803.0)), None, "ok"),                                          # 3 mm off: within 10
    (_ok((0.0, 0.0, 812.0)), None, "off"),                                         # 12 mm off
    (_ok((0.0, 0.0, 801.0), uv=(9.0, 9.0)), "corner", "off"),                     # close, but off the stem
])
def test_stem_outcome(res, mask, kind):
    m = None
    if mask == "corner":
        m = np.zeros((12, 12), bool)
        m[0, 0] = True
    truth = TruthStem((0, 0, 10, 10), (0.0, 0.0, 800.0), m)
    assert stem_outcome(truth, res).kind == kind

"""``tomato-edge eval end-to-end``: the detector's boxes through the picking path, each target matched once."""

from __future__ import annotations

import json

import pytest

from edge import cli
from edge.types import PickResult, PickStatus

pytest.importorskip("onnxruntime")


def _target(truth, du_px: float = 0.0, dz_mm: float = 0.0, dy_mm: float = 0.0) -> PickResult:
    u, v = truth.pick_uv_px
    x, y, z = truth.pick_xyz_cam_mm
    return PickResult(PickStatus.OK, truth.box_xyxy_px, 0.9, uv_px=(u + du_px, v), xyz_cam_mm=(x, y + dy_mm, z + dz_mm),
                      xyz_base_mm=(x, y + dy_mm, z + dz_mm))


@pytest.fixture(scope="module")
def scene():
    from edge.sim.scene import render_scene

    sc = render_scene(2)
    assert len(sc.labelled) >= 2
    return sc


def test_a_target_on_the_true_point_picks_its_stem_once(scene):
    from tomato_edge_tools.eval_end_to_end import score_scene

    first, second = scene.labelled[:2]
    counts = score_scene(scene, [_target(first), _target(first), _target(second, dz_mm=25.0),
                                 PickResult(PickStatus.NO_VALID_DEPTH, first.box_xyxy_px, 0.5)])
    # The repeat on the first stem and the second stem's target 25 mm off pick nothing; no-target results send none.
    assert counts == {"stems": len(scene.labelled), "picked": 1, "targets": 3, "good_targets": 1}


def test_a_target_off_the_stem_picks_nothing(scene):
    from tomato_edge_tools.eval_end_to_end import score_scene

    counts = score_scene(scene, [_target(scene.labelled[0], du_px=40.0)])
    assert counts["picked"] == 0 and counts["targets"] == 1 and counts["good_targets"] == 0


def test_a_run_reports_shares_that_agree_with_its_counts(capsys):
    assert cli.main(["eval", "end-to-end", "--scenes", "2", "--condition", "led_cast", "--json", "--no-progress"]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    (row,) = out["conditions"]
    assert row["condition"] == "led_cast" and row["scenes"] == 2 and row["stems"] >= 1
    assert row["pick_success"] == round(row["picked"] / row["stems"], 4)
    assert row["good_targets"] <= row["targets"] and row["picked"] == row["good_targets"]
    assert row["stems_detected"] <= row["stems"] and out["detector"].endswith(".xml")
    assert out["picking_settings_changed"] == {}
    assert out["detector_box_merge_iou"] == 0.6        # the runtime's box voting, as shipped


def test_a_run_records_the_picking_settings_it_changed(capsys):
    assert cli.main(["eval", "end-to-end", "--scenes", "1", "--condition", "default", "--json", "--no-progress",
                     "--set", "stem_map_low_threshold=null", "--set", "roi_margin_px=6"]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["picking_settings_changed"] == {"roi_margin_px": 6, "stem_map_low_threshold": None}


@pytest.mark.parametrize("detector_yaml, merge_iou, flip", [
    ("box_merge_iou: null", None, False),      # plain NMS
    ("test_time_flip: true", 0.6, True),
])
def test_a_run_records_how_its_detector_ran(capsys, tmp_path, detector_yaml, merge_iou, flip):
    config = tmp_path / "detector.yaml"
    config.write_text(f"detector:\n  {detector_yaml}\n")
    assert cli.main(["eval", "end-to-end", "--scenes", "1", "--condition", "default", "--json", "--no-progress",
                     "--config", str(config)]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["detector_box_merge_iou"] == merge_iou and out["detector_test_time_flip"] is flip


def test_per_stem_lines_say_where_each_stem_was_lost(scene):
    import numpy as np

    from edge.types import Detections
    from tomato_edge_tools.eval_end_to_end import scene_records

    first, second = scene.labelled[:2]
    results = [_target(first), _target(second, dz_mm=25.0), _target(first, du_px=300.0),
               PickResult(PickStatus.NO_VALID_DEPTH, first.box_xyxy_px, 0.5)]
    dets = Detections.from_boxes([first.box_xyxy_px, second.box_xyxy_px, (0.0, 0.0, 5.0, 5.0), first.box_xyxy_px])
    lines = scene_records(scene, dets, results)
    stems = [ln for ln in lines if ln["kind"] == "stem"]
    assert len(stems) == len(scene.labelled)
    assert stems[0]["outcome"] == "picked" and stems[0]["err_3d_mm"] == 0.0 and stems[0]["best_iou"] == 1.0
    assert stems[1]["outcome"] == "target depth off" and stems[1]["dz_mm"] == pytest.approx(25.0, abs=0.01)
    # The stems no box covers were not detected.
    assert all(ln["outcome"] == "not detected" for ln in stems[2:])
    # Two targets picked nothing: the second stem's (25 mm off) and the one 300 px away.
    strays = [ln for ln in lines if ln["kind"] == "stray_target"]
    assert len(strays) == 2 and all(np.isfinite(ln["xyz_cam_mm"]).all() for ln in strays)


def test_a_target_on_the_stem_but_away_from_its_point_is_off_the_point(scene):
    from edge.types import Detections
    from tomato_edge_tools.eval_end_to_end import scene_records

    first = scene.labelled[0]
    # On the stem's mask (the same pixel) and at its depth, but 14 mm away across the ray: a box set high or low.
    lines = scene_records(scene, Detections.from_boxes([first.box_xyxy_px]), [_target(first, dy_mm=14.0, dz_mm=1.0)])
    assert lines[0]["outcome"] == "target off the point" and lines[0]["err_3d_mm"] > 10.0


def test_per_stem_file_agrees_with_the_row(tmp_path, capsys):
    path = tmp_path / "stems.jsonl"
    assert cli.main(["eval", "end-to-end", "--scenes", "2", "--condition", "default", "--json", "--no-progress",
                     "--per-stem", str(path)]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    (row,) = out["conditions"]
    lines = [json.loads(ln) for ln in path.read_text().splitlines()]
    stems = [ln for ln in lines if ln["kind"] == "stem"]
    assert out["per_stem"] == str(path) and len(stems) == row["stems"]
    assert sum(ln["outcome"] == "picked" for ln in stems) == row["picked"]
    assert sum(ln["kind"] == "stray_target" for ln in lines) == row["targets"] - row["good_targets"]
    assert {ln["condition"] for ln in lines} == {"default"}


@pytest.mark.parametrize(("argv", "message"), [
    (["--scenes", "0"], "--scenes must be >= 1"),
    (["--condition", "dusk"], "no condition 'dusk'"),
    (["--scenes", "1", "--per-stem", "/nonexistent/dir/stems.jsonl"], "--per-stem: cannot write"),
])
def test_bad_arguments_are_usage_errors(argv, message, capsys):
    assert cli.main(["eval", "end-to-end", *argv]) == 64
    assert message in capsys.readouterr().err

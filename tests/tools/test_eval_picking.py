"""`tomato-edge eval picking`, `bench picking` and `calibrate-k` on a handful of synthetic stems."""

from __future__ import annotations

import json

import pytest

from edge.cli import main

pytest.importorskip("edge.sim.scene", reason="the scene generator (edge.sim.scene) is not importable yet")


def last_json(out: str) -> dict:
    return json.loads(out.strip().splitlines()[-1])


def test_eval_picking_json(capsys):
    assert main(["eval", "picking", "--count", "4", "--seed", "4000", "--json"]) == 0
    cap = capsys.readouterr()
    d = last_json(cap.out)
    assert d["n_stems"] == 4
    for key in ("pick_success", "point_on_mask", "depth_within_2_5mm", "secondary_used", "picked"):
        assert 0.0 <= d[key] <= 1.0
    assert d["pick_success"] <= min(d["point_on_mask"], d["point_within_10mm"])
    assert sum(d["status_counts"].values()) == 4
    assert set(d["status_counts"]) >= {"ok", "no_valid_depth", "no_stem_pixels", "roi_too_small"}
    if d["status_counts"]["ok"]:
        assert d["depth_abs_err_mm_median"] <= d["depth_abs_err_mm_p95"]
    assert "eval picking" in cap.err                  # the progress bar goes to stderr


def test_eval_picking_overrides_reach_the_config(capsys):
    assert main(["eval", "picking", "--count", "2", "--seed", "4000", "--json", "--no-progress",
                 "--feature-space", "bgr", "--no-surface-to-axis", "--set", "secondary_k_mm=12.5",
                 "--no-holes"]) == 0
    d = last_json(capsys.readouterr().out)
    assert d["config"]["feature_space"] == "bgr" and d["config"]["surface_to_axis"] is False
    assert d["config"]["secondary_k_mm"] == 12.5 and d["scene_options"]["depth_holes_thin"] is False


def test_eval_picking_with_jittered_boxes_moves_the_boxes_and_not_the_truth(capsys, tmp_path):
    runs = []
    for jitter in ("0", "0.2"):
        lines = tmp_path / f"j{jitter}.jsonl"
        assert main(["eval", "picking", "--count", "4", "--seed", "4000", "--json", "--no-progress",
                     "--box-jitter", jitter, "--per-stem", str(lines)]) == 0
        d = last_json(capsys.readouterr().out)
        assert d["box_jitter"] == float(jitter) and d["n_stems"] == 4
        runs.append([json.loads(line) for line in lines.read_text().splitlines()])
    # The truth of each stem is the same; what the path saw is not.
    assert [r["truth_uv_px"] for r in runs[0]] == [r["truth_uv_px"] for r in runs[1]]
    assert all(r["seen_box_xyxy_px"] == r["box_xyxy_px"] for r in runs[0])
    assert all(r["seen_box_xyxy_px"] != r["box_xyxy_px"] for r in runs[1])
    assert main(["eval", "picking", "--count", "1", "--box-jitter", "0.7"]) == 64
    assert "--box-jitter" in capsys.readouterr().err


def test_eval_picking_bad_override_is_a_config_error(capsys):
    assert main(["eval", "picking", "--count", "1", "--no-progress", "--set", "sample_px=3"]) == 78
    assert "sample_px" in capsys.readouterr().err


def test_eval_picking_with_a_missing_stem_ranker_is_a_clear_error(capsys, tmp_path):
    missing = tmp_path / "ranker.onnx"
    assert main(["eval", "picking", "--count", "1", "--no-progress", "--set", "stem_map=null",
                 "--set", f"stem_ranker={missing}"]) == 78      # EX_CONFIG: the setting is to fix
    err = capsys.readouterr().err
    assert str(missing) in err and "train-ranker" in err


def test_eval_picking_with_a_missing_stem_map_is_a_clear_error(capsys, tmp_path):
    missing = tmp_path / "map.onnx"
    assert main(["eval", "picking", "--count", "1", "--no-progress", "--set", f"stem_map={missing}"]) == 78
    err = capsys.readouterr().err
    assert str(missing) in err and "train-stem-map" in err


def test_bench_picking_json(capsys):
    assert main(["bench", "picking", "--rois", "2", "--repeat", "1", "--seed", "4000", "--json"]) == 0
    d = last_json(capsys.readouterr().out)
    assert d["n_rois"] == 2 and d["threads"] == "1"
    assert 0 < d["lean_ms_p50"] <= d["lean_ms_p95"]
    assert d["reference_ms_p50"] > 0 and d["speedup_p50"] == pytest.approx(
        d["reference_ms_p50"] / d["lean_ms_p50"], rel=0.05)
    assert 0.0 <= d["same_k_as_reference"] <= 1.0
    # The default path is the stem map's; the K-means path is timed beside it.
    assert d["segmenter"] == "stem_map" and 0 < d["kmeans_ms_p50"] <= d["kmeans_ms_p95"]
    assert d["speedup_kmeans_p50"] == pytest.approx(d["reference_ms_p50"] / d["kmeans_ms_p50"], rel=0.05)
    assert d["lean_over_kmeans_p50"] > 0
    steps = d["lean_steps_ms_p50"]
    assert set(steps) == {"mask", "thin_point", "depth_geometry"}
    assert all(v > 0 for v in steps.values())
    assert sum(steps.values()) <= d["lean_ms_p95"] * 1.5   # parts of the whole, from other runs


def test_calibrate_k_synthetic(capsys):
    assert main(["calibrate-k", "--count", "3", "--seed", "4000"]) == 0
    out = capsys.readouterr().out
    d = last_json(out)
    assert d["n"] == 3 and d["min_mm"] <= d["mean_mm"] <= d["max_mm"] and d["k_mm"] == round(d["mean_mm"], 2)
    assert "mean" in out and "min" in out and "max" in out


def test_calibrate_k_max_rule(capsys):
    assert main(["calibrate-k", "--count", "3", "--seed", "4000", "--rule", "max", "--json"]) == 0
    d = last_json(capsys.readouterr().out)
    assert d["k_mm"] == round(d["max_mm"], 2) and d["rule"] == "max"


def test_calibrate_k_from_a_recording_says_it_is_not_there_yet(capsys):
    assert main(["calibrate-k", "--source", "recording"]) == 69
    assert "not implemented yet" in capsys.readouterr().err


def test_eval_picking_per_stem_lines_add_up_to_the_summary(capsys, tmp_path):
    path = tmp_path / "stems.jsonl"
    assert main(["eval", "picking", "--count", "4", "--seed", "4000", "--json", "--per-stem", str(path)]) == 0
    d = last_json(capsys.readouterr().out)
    lines = [json.loads(s) for s in path.read_text().splitlines()]
    assert len(lines) == d["n_stems"] == 4 and d["per_stem"] == str(path)
    assert sum(r["status"] == "ok" for r in lines) == d["status_counts"]["ok"]
    ok = [r for r in lines if r["status"] == "ok"]
    success = sum(r["px_from_mask"] <= 2.0 and r["err_3d_mm"] <= 10.0 for r in ok)
    assert success / 4 == pytest.approx(d["pick_success"], abs=1e-4)
    for r in lines:
        assert {"scene_seed", "box_xyxy_px", "truth_xyz_cam_mm", "status", "debug"} <= set(r)


def test_results_doc_tables_the_figures_of_the_eval_and_bench_json(capsys, tmp_path):
    from tomato_edge_tools import results_doc

    assert main(["eval", "picking", "--count", "2", "--seed", "4000", "--json", "--no-progress",
                 "--set", "stem_map=null", "--no-holes"]) == 0
    evaluated = last_json(capsys.readouterr().out)
    (tmp_path / "eval.json").write_text(json.dumps(evaluated))
    bench = {"n_rois": 3, "repeat": 1, "segmenter": "stem_map", "lean_ms_p50": 1.234, "lean_ms_p95": 2.5,
             "cpu": "x86_64", "load_avg_1m": 0.5}
    (tmp_path / "bench.json").write_text(json.dumps(bench))
    out = tmp_path / "docs" / "results.md"
    assert results_doc.main([str(tmp_path), "--out", str(out)]) == 0
    page = out.read_text()
    row = next(line for line in page.splitlines() if line.startswith("| K-means, ranker"))
    assert f"| {evaluated['pick_success']:.3f}".rstrip("0").rstrip(".") in row
    # The row's command reproduces the run: the settings that differ from the defaults.
    assert "`tomato-edge eval picking --count 2 --seed 4000 --set stem_map=null --no-holes --json`" in row
    assert "| stem_map | 3 | 1.234 | 2.5 |" in page
    # A run by condition goes to the per-condition table only, not as a plain run of its first row.
    assert main(["eval", "picking", "--count", "2", "--seed", "4000", "--json", "--no-progress",
                 "--set", "stem_map=null", "--condition", "thin_stems"]) == 0
    (tmp_path / "by_condition.json").write_text(json.dumps(last_json(capsys.readouterr().out)))
    assert results_doc.main([str(tmp_path), "--out", str(out)]) == 0
    page = out.read_text()
    flat = page.split("## Picking accuracy")[1].split("\n## ")[0]
    assert sum(line.startswith("| K-means") for line in flat.splitlines()) == 1
    assert "thin_stems" in page.split("## Picking accuracy")[1]
    (tmp_path / "other.json").write_text(json.dumps({"something": 1}))
    assert results_doc.main([str(tmp_path), "--out", str(out)]) == 65
    assert "other.json" in capsys.readouterr().err


def test_docs_results_is_generated_from_the_results_folder():
    from pathlib import Path

    from tomato_edge_tools import results_doc

    root = Path(__file__).resolve().parents[2]
    page = results_doc.render(results_doc.load_results([root / "results", root / "results" / "conditions"]))
    assert (root / "docs" / "results.md").read_text(encoding="utf-8") == page, (
        "docs/results.md is stale: run `python -m tomato_edge_tools.results_doc`")


def test_eval_picking_scores_conditions_apart_for_each_variant(capsys):
    assert main(["eval", "picking", "--count", "2", "--seed", "4000", "--json", "--no-progress",
                 "--condition", "hps_cast", "--condition", "thin_stems", "--condition", "hps_cast",
                 "--variant", "kmeans: stem_map=null"]) == 0
    d = last_json(capsys.readouterr().out)
    rows = d["conditions"]
    assert [(r["variant"], r["condition"]) for r in rows] == [
        ("config", "hps_cast"), ("config", "thin_stems"), ("kmeans", "hps_cast"), ("kmeans", "thin_stems")]
    assert [r["segmenter"] for r in rows] == ["stem map", "stem map", "K-means, ranker", "K-means, ranker"]
    assert all(r["n_stems"] == 2 and sum(r["status_counts"].values()) == 2 for r in rows)
    assert d["variants"] == {"kmeans": ["stem_map=null"]} and d["count_per_condition"] == 2
    # The top-level figures are the first row's, so the summary reads as a plain eval.
    assert d["pick_success"] == rows[0]["pick_success"] and d["n_stems"] == 2


def test_eval_picking_condition_errors(capsys):
    assert main(["eval", "picking", "--count", "1", "--condition", "moonlight", "--no-progress"]) == 64
    assert "backlit" in capsys.readouterr().err          # the known names are listed
    assert main(["eval", "picking", "--count", "1", "--condition", "backlit", "--variant", "stem_map=null",
                 "--no-progress"]) == 64
    assert "LABEL: KEY=VALUE" in capsys.readouterr().err


def test_an_unknown_condition_is_a_usage_error_naming_the_known_ones(capsys):
    assert main(["eval", "picking", "--condition", "dusk", "--count", "1"]) == 64
    err = capsys.readouterr().err
    assert "no condition 'dusk'" in err and "backlit" in err


def test_eval_picking_per_stem_with_conditions_tags_every_line(capsys, tmp_path):
    path = tmp_path / "stems.jsonl"
    assert main(["eval", "picking", "--count", "2", "--seed", "4000", "--json", "--no-progress",
                 "--condition", "default", "--condition", "thin_stems",
                 "--variant", "kmeans: stem_map=null", "--per-stem", str(path)]) == 0
    d = last_json(capsys.readouterr().out)
    lines = [json.loads(s) for s in path.read_text().splitlines()]
    assert d["per_stem"] == str(path)
    tags = [(r["variant"], r["condition"]) for r in lines]
    assert sorted(set(tags)) == [("config", "default"), ("config", "thin_stems"),
                                 ("kmeans", "default"), ("kmeans", "thin_stems")]
    for row in d["conditions"]:
        mine = [r for r in lines if (r["variant"], r["condition"]) == (row["variant"], row["condition"])]
        assert len(mine) == row["n_stems"]
        assert sum(r["status"] == "ok" for r in mine) == row["status_counts"]["ok"]


@pytest.mark.parametrize("extra", [[], ["--condition", "default"]])
def test_an_unwritable_per_stem_file_is_a_usage_error(extra, capsys):
    from edge.cli import main

    assert main(["eval", "picking", "--count", "1", "--no-progress", *extra,
                 "--per-stem", "/nonexistent/dir/stems.jsonl"]) == 64
    assert "--per-stem: cannot write /nonexistent/dir/stems.jsonl" in capsys.readouterr().err

"""The per-condition tables of docs/results.md: a column per model, the hold-out marked."""

from __future__ import annotations

from tomato_edge_tools._results_conditions import (
    detection_table,
    end_to_end_table,
    picking_table,
    trained_on_profile,
    unseen,
)


def _pick_row(condition, success, sha, data):
    return {"condition": condition, "segmenter": "stem map", "pick_success": success, "depth_within_2_5mm": 0.5,
            "models": {"stem_map": {"sha256": sha, "training_data": data}}}


def test_profiles_and_unseen_conditions():
    assert trained_on_profile("synthetic scenes (training): 16000 stems") == "training"
    assert trained_on_profile("synthetic scenes: 16000 stems from seed 40000") == "default"
    assert trained_on_profile("x.yaml (synthetic scenes (default+training), 10 from seed 1; images") == "default+training"
    assert unseen("led_cast", "default+training") and not unseen("hps_cast", "default+training")
    assert unseen("backlit", "training") and not unseen("hps_cast", "training")
    assert unseen("hps_cast", "default") and not unseen("default", "default")
    # A profile that shows a held-out family: its condition is seen, the rest stay held out.
    assert unseen("stereo_depth", "default+training")
    assert not unseen("stereo_depth", "default+training+training_stereo")
    assert unseen("backlit", "default+training+training_stereo")
    assert not unseen("hps_cast", "training_stereo")
    assert not unseen("row_behind", "default+training+training_row_behind")
    assert unseen("row_behind", "default+training+training_stereo")


def test_picking_table_puts_two_models_side_by_side_and_marks_what_each_never_saw():
    old = {"count_per_condition": 100, "seed": 10000, "conditions": [
        _pick_row("default", 0.98, "aaa", "synthetic scenes: 10 stems"),
        _pick_row("hps_cast", 0.9, "aaa", "synthetic scenes: 10 stems")]}
    new = {"count_per_condition": 100, "seed": 10000, "conditions": [
        _pick_row("default", 0.97, "bbb", "synthetic scenes (training): 10 stems"),
        _pick_row("hps_cast", 0.95, "bbb", "synthetic scenes (training): 10 stems"),
        _pick_row("backlit", 0.93, "bbb", "synthetic scenes (training): 10 stems")]}
    lines = picking_table([old, new])
    text = "\n".join(lines)
    assert "stem map, aaa (default scenes)" in text and "stem map, bbb (training scenes)" in text
    assert "| default | 0.98 / 0.50 | 0.97 / 0.50 |" in lines
    assert "| hps_cast | 0.90 / 0.50 * | 0.95 / 0.50 |" in lines      # unseen by the old, seen by the new
    assert "| backlit |  | 0.93 / 0.50 * |" in lines                  # held out of the new; the old not run


def test_detection_table_has_a_column_per_model():
    result = {"model": "models/m.xml", "backend": "openvino", "model_sha256": "ccc",
              "trained_on": "synthetic scenes (training)", "scenes_per_condition": 40, "scene_seed": 20000,
              "conditions": [{"condition": "led_cast", "mAP50": 0.5, "precision": 0.6, "recall": 0.7}]}
    lines = detection_table([result])
    assert "| led_cast | 0.500 (0.60, 0.70) * |" in lines
    assert "--scenes 40 --scene-seed 20000" in "\n".join(lines)


def test_a_detector_fed_grey_world_balanced_frames_is_a_column_of_its_own():
    plain = {"model": "models/m.xml", "backend": "openvino", "model_sha256": "ccc",
             "trained_on": "synthetic scenes (training)", "scenes_per_condition": 40, "scene_seed": 20000,
             "conditions": [{"condition": "led_cast", "mAP50": 0.5, "precision": 0.6, "recall": 0.7}]}
    balanced = {**plain, "input_normalisation": "grey_world(0.835:1.234:0.931),x/255",
                "conditions": [{"condition": "led_cast", "mAP50": 0.8, "precision": 0.8, "recall": 0.8}]}
    head = detection_table([plain, balanced])[4]
    assert "ccc (training scenes) |" in head and "ccc (training scenes, grey-world input) |" in head
    assert "| led_cast | 0.500 (0.60, 0.70) * | 0.800 (0.80, 0.80) * |" in detection_table([plain, balanced])
    older = {k: v for k, v in balanced.items() if k != "input_normalisation"} | {"colour_balance": "grey_world"}
    assert "ccc (training scenes, grey-world input) |" in detection_table([plain, older])[4]   # named by its mode


def test_a_detector_with_a_rectangular_input_says_so_in_its_column():
    square = {"model": "models/m.xml", "backend": "openvino", "model_sha256": "ccc",
              "trained_on": "synthetic scenes (training)", "scenes_per_condition": 40, "scene_seed": 20000,
              "input_normalisation": "grey_world(0.835:1.234:0.931),x/255",
              "conditions": [{"condition": "thin_stems", "mAP50": 0.6, "precision": 0.6, "recall": 0.6}]}
    rect = {**square, "model_sha256": "ddd", "input_size": "800x480",
            "conditions": [{"condition": "thin_stems", "mAP50": 0.7, "precision": 0.7, "recall": 0.7}]}
    head = detection_table([square, rect])[4]
    assert "ccc (training scenes, grey-world input) |" in head            # older results: the 640 square
    assert "ddd (training scenes, grey-world input, 800x480 input) |" in head
    e2e = {"detector_sha256": "ddd", "trained_on": "synthetic scenes (training)", "input_size": "800x480",
           "scenes_per_condition": 40, "scene_seed": 20000, "segmenter": "stem map",
           "conditions": [{"condition": "thin_stems", "pick_success": 0.5, "target_precision": 0.6}]}
    assert "800x480 input" in "\n".join(end_to_end_table([e2e]))


def test_no_per_condition_result_gives_no_table():
    assert picking_table([{"n_stems": 3}]) == [] and detection_table([]) == []


def test_a_page_gets_the_tables_between_its_markers_and_nothing_else_changes():
    from tomato_edge_tools.results_doc import EMBED_BEGIN, EMBED_END, embedded

    page = f"# Title\n\nbefore\n{EMBED_BEGIN}\nold table\n{EMBED_END}\nafter\n"
    new = embedded(page, "### table\n| a |\n")
    assert new == f"# Title\n\nbefore\n{EMBED_BEGIN}\n### table\n| a |\n{EMBED_END}\nafter\n"
    assert embedded(new, "### table\n| a |\n") == new            # idempotent
    assert embedded("no markers here\n", "x") == "no markers here\n"


def test_the_readmes_carry_the_tables_of_the_results_folder():
    from pathlib import Path

    from tomato_edge_tools import results_doc

    root = Path(__file__).resolve().parents[2]
    section = results_doc.condition_section(results_doc.load_results([root / "results", root / "results" / "conditions"]))
    for page in results_doc.EMBED_PAGES:
        text = (root / page).read_text(encoding="utf-8")
        assert results_doc.EMBED_BEGIN in text, f"{page} lacks the per-condition tables' markers"
        assert results_doc.embedded(text, section) == text, (
            f"{page}'s per-condition tables are stale: run `python -m tomato_edge_tools.results_doc`")


def test_end_to_end_table_pairs_the_detector_with_the_picking_model():
    from tomato_edge_tools._results_conditions import end_to_end_table

    result = {"detector_sha256": "ddd", "trained_on": "d.yaml (synthetic scenes (training), 5 from seed 1; images",
              "segmenter": "stem map", "models": {"stem_map": {"sha256": "mmm", "training_data": "synthetic scenes: 9"}},
              "scenes_per_condition": 40, "scene_seed": 20000,
              "conditions": [{"condition": "film_background", "pick_success": 0.4, "target_precision": 0.6}]}
    lines = end_to_end_table([result])
    assert "detector ddd (training scenes), stem map mmm (default scenes)" in "\n".join(lines)
    assert "| film_background | 0.40 / 0.60 * |" in lines


def test_a_run_on_other_inputs_leaves_the_pages_alone(tmp_path, monkeypatch):
    import json

    from tomato_edge_tools import results_doc

    page = tmp_path / "README.md"
    page.write_text(f"x\n{results_doc.EMBED_BEGIN}\nkept\n{results_doc.EMBED_END}\n")
    monkeypatch.chdir(tmp_path)
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "b.json").write_text(json.dumps({"n_rois": 1, "repeat": 1, "lean_ms_p50": 1.0}))
    assert results_doc.main([str(tmp_path / "in"), "--out", str(tmp_path / "r.md")]) == 0
    assert "kept" in page.read_text()                                  # not named, not touched
    assert results_doc.main([str(tmp_path / "in"), "--out", str(tmp_path / "r.md"), "--embed", str(page)]) == 0
    assert "kept" not in page.read_text()                              # named: updated


def test_end_to_end_runs_under_other_picking_settings_get_columns_of_their_own():
    from tomato_edge_tools._results_conditions import end_to_end_table

    base = {"detector_sha256": "ddd", "trained_on": "", "segmenter": "stem map",
            "models": {"stem_map": {"sha256": "mmm", "training_data": "synthetic scenes: 9"}},
            "scenes_per_condition": 40, "scene_seed": 20000}
    runs = [{**base, "picking_settings_changed": changes,
             "conditions": [{"condition": "default", "pick_success": p, "target_precision": 0.7}]}
            for changes, p in (({}, 0.5), ({"stem_map_low_threshold": None}, 0.4))]
    header = next(line for line in end_to_end_table(runs) if line.startswith("| condition"))
    assert "stem map mmm (default scenes), default picking settings |" in header
    assert "stem map mmm (default scenes), picking stem_map_low_threshold=null |" in header
    assert "| default | 0.50 / 0.70 | 0.40 / 0.70 |" in end_to_end_table(runs)


def test_a_detector_scored_with_box_voting_is_a_column_of_its_own():
    plain = {"model": "models/m.xml", "backend": "openvino", "model_sha256": "ccc",
             "trained_on": "synthetic scenes (training)", "scenes_per_condition": 40, "scene_seed": 20000,
             "box_merge_iou": None,
             "conditions": [{"condition": "led_cast", "mAP50": 0.5, "precision": 0.6, "recall": 0.7}]}
    voted = {**plain, "box_merge_iou": 0.6,
             "conditions": [{"condition": "led_cast", "mAP50": 0.4, "precision": 0.6, "recall": 0.7}]}
    flipped = {**voted, "test_time_flip": True}
    head = detection_table([plain, voted, flipped])[4]
    assert "ccc (training scenes) |" in head and "ccc (training scenes), box voting IoU 0.6 |" in head
    assert "ccc (training scenes), box voting IoU 0.6, test-time flip |" in head
    assert "| led_cast | 0.500 (0.60, 0.70) * | 0.400 (0.60, 0.70) * |" in detection_table([plain, voted])


def test_end_to_end_runs_with_and_without_box_voting_get_columns_of_their_own():
    base = {"detector_sha256": "ddd", "trained_on": "", "segmenter": "stem map",
            "models": {"stem_map": {"sha256": "mmm", "training_data": "synthetic scenes: 9"}},
            "scenes_per_condition": 40, "scene_seed": 20000, "picking_settings_changed": {}}
    runs = [{**base, "detector_box_merge_iou": merge,
             "conditions": [{"condition": "default", "pick_success": p, "target_precision": 0.7}]}
            for merge, p in ((None, 0.5), (0.6, 0.6))]
    header = next(line for line in end_to_end_table(runs) if line.startswith("| condition"))
    assert "detector ddd (default scenes), stem map mmm (default scenes), default picking settings |" in header
    assert "detector ddd (default scenes), box voting IoU 0.6, stem map mmm" in header
    assert "| default | 0.50 / 0.70 | 0.60 / 0.70 |" in end_to_end_table(runs)

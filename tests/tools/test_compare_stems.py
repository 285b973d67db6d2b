"""``tomato-edge eval compare``: two per-stem files paired stem by stem, with an exact McNemar test."""

from __future__ import annotations

import json

import pytest

from edge import cli


def _write(path, lines):
    path.write_text("".join(json.dumps(ln) + "\n" for ln in lines))
    return str(path)


def _e2e(seed, stem, outcome, condition="hps_cast"):
    return {"condition": condition, "kind": "stem", "scene_seed": seed, "stem": stem, "outcome": outcome}


def test_discordant_stems_decide_the_test(tmp_path, capsys):
    # 30 stems: 10 picked by both, 12 only by A, 1 only by B, 7 by neither; a stray target line is skipped.
    a, b = [], []
    outcomes = [("picked", "picked")] * 10 + [("picked", "target depth off")] * 12 + \
               [("not detected", "picked")] + [("not detected", "not detected")] * 7
    for i, (oa, ob) in enumerate(outcomes):
        a.append(_e2e(100 + i, 0, oa))
        b.append(_e2e(100 + i, 0, ob))
    b.append({"condition": "hps_cast", "kind": "stray_target", "scene_seed": 100})
    assert cli.main(["eval", "compare", _write(tmp_path / "a.jsonl", a), _write(tmp_path / "b.jsonl", b),
                     "--json"]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    (row,) = out["conditions"]
    assert (row["stems"], row["only_a"], row["only_b"]) == (30, 12, 1)
    assert row["pick_success_a"] == round(22 / 30, 4) and row["pick_success_b"] == round(11 / 30, 4)
    assert row["mcnemar_p"] < 0.01 and row["beyond_chance"] is True
    assert row["moves"] == {"picked -> target depth off": 12, "not detected -> picked": 1}


def test_eval_picking_lines_get_their_outcome_and_only_shared_stems_count(tmp_path, capsys):
    def pk(seed, status="ok", px=0.0, err=3.0):
        return {"condition": "thin_stems", "variant": "config", "scene_seed": seed, "stem": 0, "status": status,
                "px_from_mask": px, "err_3d_mm": err}
    a = [pk(1), pk(2), pk(3, px=5.0), pk(4, status="no_valid_depth"), pk(9)]
    b = [pk(1), pk(2, err=14.0), pk(3), pk(4)]
    assert cli.main(["eval", "compare", _write(tmp_path / "a.jsonl", a), _write(tmp_path / "b.jsonl", b)]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    (row,) = out["conditions"]
    assert row["variant"] == "config" and row["stems"] == 4 and out["stems_only_in_a"] == 1
    assert row["moves"] == {"picked -> target depth off": 1, "target off the stem -> picked": 1,
                            "no_valid_depth -> picked": 1}
    assert (row["only_a"], row["only_b"], row["beyond_chance"]) == (1, 2, False)


def test_eval_picking_lines_with_dz_tell_depth_from_point(tmp_path, capsys):
    def pk(seed, err, dz):
        return {"condition": "default", "variant": "config", "scene_seed": seed, "stem": 0, "status": "ok",
                "px_from_mask": 0.0, "err_3d_mm": err, "dz_mm": dz}
    a = [pk(1, 3.0, 1.0), pk(2, 3.0, 1.0)]
    b = [pk(1, 14.0, -13.0), pk(2, 14.0, 2.0)]
    assert cli.main(["eval", "compare", _write(tmp_path / "a.jsonl", a), _write(tmp_path / "b.jsonl", b), "--json"]) == 0
    (row,) = json.loads(capsys.readouterr().out.strip().splitlines()[-1])["conditions"]
    assert row["moves"] == {"picked -> target depth off": 1, "picked -> target off the point": 1}


def test_two_variants_of_one_file_are_paired(tmp_path, capsys):
    lines = []
    for seed in range(6):
        lines.append({"condition": "thin_stems", "variant": "config", "scene_seed": seed, "stem": 0, "status": "ok",
                      "px_from_mask": 0.0, "err_3d_mm": 3.0})
        lines.append({"condition": "thin_stems", "variant": "trust", "scene_seed": seed, "stem": 0,
                      "status": "ok" if seed < 4 else "no_valid_depth", "px_from_mask": 0.0, "err_3d_mm": 3.0})
    f = _write(tmp_path / "v.jsonl", lines)
    assert cli.main(["eval", "compare", f, f, "--variant-a", "config", "--variant-b", "trust", "--json"]) == 0
    (row,) = json.loads(capsys.readouterr().out.strip().splitlines()[-1])["conditions"]
    assert (row["stems"], row["only_a"], row["only_b"]) == (6, 2, 0)
    assert row["moves"] == {"picked -> no_valid_depth": 2}


@pytest.mark.parametrize(("content_b", "message"), [
    ([_e2e(7, 0, "picked")], "share no stem"),
    (["{not json"], "b.jsonl:1: not a --per-stem line"),
])
def test_files_that_cannot_be_paired_are_usage_errors(tmp_path, capsys, content_b, message):
    pa = _write(tmp_path / "a.jsonl", [_e2e(1, 0, "picked")])
    pb = tmp_path / "b.jsonl"
    pb.write_text("".join((c if isinstance(c, str) else json.dumps(c)) + "\n" for c in content_b))
    assert cli.main(["eval", "compare", pa, str(pb)]) == 64
    assert message in capsys.readouterr().err


def test_a_missing_file_is_named(tmp_path, capsys):
    assert cli.main(["eval", "compare", str(tmp_path / "none.jsonl"), str(tmp_path / "none.jsonl")]) == 64
    err = capsys.readouterr().err
    assert "cannot read" in err and "none.jsonl" in err

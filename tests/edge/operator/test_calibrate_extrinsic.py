"""calibrate extrinsic: the fit, RANSAC, refusals, the surgical config edit, exit statuses."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from edge.cli import main as cli
from edge.config import load_config
from edge.errors import EX_CONFIG, EX_USAGE, ConfigError
from edge.operator.config_edit import set_T_base_cam, write_T_base_cam
from edge.operator.extrinsic import PairsError, check_pairs, fit_extrinsic, kabsch, read_pairs
from edge.picking.geometry import check_rigid

HEADER = "cam_x,cam_y,cam_z,base_x,base_y,base_z"


def rotation(axis, angle_rad):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle_rad) * k + (1 - math.cos(angle_rad)) * k @ k


def true_transform():
    t = np.eye(4)
    t[:3, :3] = rotation([0.3, -1.0, 0.4], 2.2)   # a large rotation, not near the identity
    t[:3, 3] = [412.0, -153.0, 870.0]
    return t


def pairs(n=10, noise_mm=0.3, seed=0):
    rng = np.random.default_rng(seed)
    cam = rng.uniform([-250, -200, 450], [250, 200, 950], (n, 3))
    T = true_transform()
    base = cam @ T[:3, :3].T + T[:3, 3] + rng.normal(0, noise_mm, (n, 3))
    return cam, base


def write_pairs(path, cam, base, extra=""):
    rows = [",".join(f"{x:.4f}" for x in (*c, *b)) for c, b in zip(cam, base, strict=True)]
    path.write_text(HEADER + "\n" + "\n".join(rows) + "\n" + extra)
    return path


def test_kabsch_recovers_an_exact_transform_and_never_a_reflection():
    cam, _ = pairs(noise_mm=0)
    T = true_transform()
    mirrored = cam * [1, 1, -1]   # the best orthogonal map here is a reflection
    for target in (cam @ T[:3, :3].T + T[:3, 3], mirrored):
        R = kabsch(cam, target)[:3, :3]
        assert np.linalg.det(R) == pytest.approx(1.0)
    np.testing.assert_allclose(kabsch(cam, cam @ T[:3, :3].T + T[:3, 3]), T, atol=1e-9)


def test_known_transform_recovered_from_noisy_pairs():
    cam, base = pairs(n=12, noise_mm=0.3)
    fit = fit_extrinsic(cam, base, inlier_mm=5.0)
    T = true_transform()
    assert fit.inlier.all()
    angle = math.acos(np.clip((np.trace(fit.T_base_cam[:3, :3] @ T[:3, :3].T) - 1) / 2, -1, 1))
    assert math.degrees(angle) < 0.2
    assert np.linalg.norm(fit.T_base_cam[:3, 3] - T[:3, 3]) < 2.0
    # The RMS of the residuals is the noise (3 axes of 0.3 mm, less the 6 fitted parameters).
    assert 0.2 < fit.rms_mm < 0.8
    check_rigid(fit.T_base_cam)


def test_one_outlier_is_rejected_by_ransac_and_the_fit_is_unharmed():
    cam, base = pairs(n=8, noise_mm=0.3, seed=3)
    base[5] += [0.0, 40.0, -25.0]   # a touch that slipped
    fit = fit_extrinsic(cam, base, inlier_mm=5.0)
    assert fit.inlier.tolist() == [True] * 5 + [False] + [True] * 2
    assert fit.residual_mm[5] > 40
    assert np.linalg.norm(fit.T_base_cam[:3, 3] - true_transform()[:3, 3]) < 2.0
    plain = kabsch(cam, base)   # a least-squares fit on every pair is pulled by it
    assert np.linalg.norm(plain[:3, 3] - true_transform()[:3, 3]) > np.linalg.norm(
        fit.T_base_cam[:3, 3] - true_transform()[:3, 3])


@pytest.mark.parametrize("make, why", [
    # two pairs cannot fix a rotation
    (lambda c, b: (c[:2], b[:2]), "too few"),
    # every touch at the same place (or two places)
    (lambda c, b: (np.repeat(c[:2], 3, axis=0), np.repeat(b[:2], 3, axis=0)), "coincident"),
    # the marker moved along one line only
    (lambda c, b: (np.outer(np.arange(6), [50.0, 10, 5]) + 500, np.outer(np.arange(6), [50.0, 10, 5]) + 10),
     "collinear"),
    # the base column in metres
    (lambda c, b: (c, b / 1000.0 * 50), "millimetres"),
])
def test_degenerate_sets_are_refused_with_the_reason(make, why):
    cam, base = make(*pairs(n=8))
    with pytest.raises(PairsError, match=why):
        check_pairs(cam, base)
    with pytest.raises(PairsError, match=why):
        fit_extrinsic(cam, base)


def test_a_set_that_no_transform_fits_is_refused():
    cam, base = pairs(n=8)
    base = np.roll(base, 1, axis=0)   # every row paired with the wrong touch
    with pytest.raises(PairsError, match="no transform agrees"):
        fit_extrinsic(cam, base, inlier_mm=5.0)


@pytest.mark.parametrize("text, where", [
    (HEADER + "\n1,2,3,4,5,6\n1,2,x3,4,5,6\n", "line 3, column cam_z: 'x3'"),
    (HEADER + "\n1,2,3,4,5,nan\n", "line 2, column base_z"),
    (HEADER + "\n1,2,3,4,5\n", "line 2: 5 fields"),
    ("x,y,z,a,b,c\n1,2,3,4,5,6\n", "line 1: the header"),
    ("", "empty"),
])
def test_a_bad_pairs_file_is_refused_naming_line_and_column(tmp_path, text, where):
    path = tmp_path / "pairs.csv"
    path.write_text(text)
    with pytest.raises(PairsError) as err:
        read_pairs(path)
    assert where in str(err.value)


def test_comments_and_blank_lines_are_skipped_and_lines_are_the_files(tmp_path):
    path = tmp_path / "pairs.csv"
    path.write_text(f"# touches of 3 May\n{HEADER}\n\n1,2,3,4,5,6\n# moved\n7,8,9,10,11,12\n")
    cam, base, lines = read_pairs(path)
    assert lines == [4, 6]
    assert cam.tolist() == [[1, 2, 3], [7, 8, 9]] and base[1].tolist() == [10, 11, 12]


CONFIG = """\
# Field config, row 7 of the north house.
camera:
  source: synthetic   # until the D455 is back
geometry:
  # calibrated by hand, old
  T_base_cam:
    - [1, 0, 0, 0]
    - [0, 1, 0, 0]   # row two
    - [0, 0, 1, 0]
    - [0, 0, 0, 1]
  # the arm's reach
  envelope_min_mm: [-900, -900, -100]
  envelope_max_mm: [900, 900, 1500]
link:
  protocol: none
"""


def test_write_keeps_other_keys_and_comments(tmp_path):
    path = tmp_path / "config.yaml"
    path.write_text(CONFIG)
    before = load_config(path)
    T = true_transform()
    write_T_base_cam(path, T)
    text = path.read_text()
    for line in CONFIG.splitlines():
        if not line.startswith("    - ["):
            assert line in text.splitlines()
    after = load_config(path)
    np.testing.assert_allclose(after.geometry.T_base_cam, T, atol=1e-8)
    assert after.geometry.envelope_min_mm == before.geometry.envelope_min_mm
    assert after.camera == before.camera and after.link == before.link
    assert "[1, 0, 0, 0]" not in text


@pytest.mark.parametrize("text", [
    "",                                            # no file content at all
    "link:\n  protocol: none  # bench\n",          # no geometry section
    "geometry:\n",                                 # an empty section
    "geometry: {envelope_min_mm: [-1, -1, -1]}\n",  # a flow mapping
    "geometry:\n    envelope_max_mm: [9, 9, 9]  # far\n",  # a section without the key, indented 4
    "geometry:\n  T_base_cam: [[1,0,0,0],[0,1,0,0],\n    [0,0,1,0],[0,0,0,1]]  # flow, two lines\n",
])
def test_the_edit_gives_the_matrix_in_every_layout(tmp_path, text):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    T = true_transform()
    edited = set_T_base_cam(text, T)
    path.write_text(edited)
    np.testing.assert_allclose(load_config(path).geometry.T_base_cam, T, atol=1e-8)
    for comment in (part.split("#", 1)[1] for part in text.splitlines() if "#" in part):
        assert comment in edited


def test_write_refuses_a_missing_or_invalid_config_and_leaves_it(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        write_T_base_cam(tmp_path / "none.yaml", np.eye(4))
    bad = tmp_path / "bad.yaml"
    bad.write_text("geometry:\n  envelope_min_mm: [1, 1]\n")
    with pytest.raises(ConfigError, match="fix it first"):
        write_T_base_cam(bad, np.eye(4))
    assert bad.read_text() == "geometry:\n  envelope_min_mm: [1, 1]\n"
    good = tmp_path / "good.yaml"
    good.write_text(CONFIG)
    skew = np.eye(4)
    skew[0, 1] = 0.2   # not a rotation: the config's own rigid check refuses it
    with pytest.raises(ConfigError, match="left as it was"):
        write_T_base_cam(good, skew)
    assert good.read_text() == CONFIG
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "good.yaml"]   # no temporary left


def test_cli_fits_writes_and_prints_json(tmp_path, capsys):
    cam, base = pairs(n=8, seed=2)
    base[2] += [25.0, 0.0, 0.0]
    pfile = write_pairs(tmp_path / "pairs.csv", cam, base)
    cfg = tmp_path / "config.yaml"
    cfg.write_text(CONFIG)
    assert cli(["calibrate", "extrinsic", "--pairs", str(pfile), "--write", str(cfg), "--json",
                "--inlier-mm", "5"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [r["inlier"] for r in out["residuals"]] == [True, True, False] + [True] * 5
    assert [r["line"] for r in out["residuals"]] == list(range(2, 10))
    assert out["inliers"] == 7 and out["rms_mm"] < 1.0 and out["written_to"] == str(cfg.resolve())
    np.testing.assert_allclose(load_config(cfg).geometry.T_base_cam, out["T_base_cam"], atol=1e-8)


def test_cli_table_and_no_write_without_the_flag(tmp_path, capsys):
    cam, base = pairs(n=6)
    pfile = write_pairs(tmp_path / "pairs.csv", cam, base)
    assert cli(["calibrate", "extrinsic", "--pairs", str(pfile)]) == 0
    out = capsys.readouterr().out
    assert "RMS over 6 of 6 pairs" in out and "T_base_cam:" in out and "written to" not in out


@pytest.mark.parametrize("case, status, message", [
    ("missing", EX_USAGE, "pairs file not found"),        # no such file
    ("two_pairs", EX_USAGE, "too few"),                   # fewer than three pairs
    ("not_a_number", EX_USAGE, "column base_x"),          # a typo in the file
    ("bad_config", EX_CONFIG, "fix it first"),            # --write into an invalid config
    ("bad_threshold", EX_USAGE, "positive distance"),     # --inlier-mm 0
])
def test_cli_exit_statuses(tmp_path, capsys, case, status, message):
    cam, base = pairs(n=6)
    pfile = write_pairs(tmp_path / "pairs.csv", cam, base)
    argv = ["calibrate", "extrinsic", "--pairs", str(pfile)]
    if case == "missing":
        argv[3] = str(tmp_path / "nope.csv")
    elif case == "two_pairs":
        write_pairs(pfile, cam[:2], base[:2])
    elif case == "not_a_number":
        pfile.write_text(HEADER + "\n1,2,3,1O4,5,6\n")
    elif case == "bad_config":
        cfg = tmp_path / "c.yaml"
        cfg.write_text("link:\n  protocol: carrier-pigeon\n")
        argv += ["--write", str(cfg)]
    else:
        argv += ["--inlier-mm", "0"]
    assert cli(argv) == status
    assert message in capsys.readouterr().err

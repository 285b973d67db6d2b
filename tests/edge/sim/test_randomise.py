"""Domain randomisation and held-out conditions: off by default, exact truth when on."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from edge.sim import d455
from edge.sim.camera_model import project_points
from edge.sim.conditions import CONDITIONS, condition, condition_names
from edge.sim.depth_model import DepthModel, ThinStructure, apply_depth_model
from edge.sim.scene import SceneOptions, render_scene

RANDOMISATION_FIELDS = [f.name for f in dataclasses.fields(SceneOptions)][8:]


def test_every_randomisation_factor_is_off_by_default():
    d = SceneOptions()
    assert not d.randomising
    for name in RANDOMISATION_FIELDS:
        assert getattr(d, name) in (False, None, 0.0), name


def test_randomised_turns_every_factor_on_and_overrides_win():
    r = SceneOptions.randomised()
    assert r.randomising
    off = [n for n in RANDOMISATION_FIELDS if getattr(r, n) in (False, None, 0.0)]
    # Left to the row_behind, camera_pitch, heavy_depth_loss, misregistered_depth and stereo_depth conditions.
    assert off == ["row_behind", "camera_pitch_deg", "depth_thin_loss", "depth_misregister_px",
                   "depth_stereo_matching"]
    assert SceneOptions.randomised(colour_cast=None).colour_cast is None


@pytest.mark.parametrize("name", list(CONDITIONS))
def test_condition_truth_is_exact(name):
    # The same invariants as the default scenes: the truth point projects onto its
    # pixel, lies on the box's centre line and on the visible mask.
    n = 0
    for seed in (3, 11):
        sc = render_scene(seed, CONDITIONS[name])
        assert sc.frame.bgr.shape == (720, 1280, 3) and sc.frame.depth_mm.dtype == np.uint16
        for s in sc.labelled:
            uv = project_points(np.array([s.pick_xyz_cam_mm]), sc.frame.intrinsics)[0]
            assert np.allclose(uv, s.pick_uv_px, atol=0.25)
            x1, y1, x2, y2 = s.box_xyxy_px
            assert abs(s.pick_uv_px[1] - (y1 + y2 - 1) / 2) < 1e-6
            r, c = int(round(s.pick_uv_px[1])), int(round(s.pick_uv_px[0]))
            assert s.mask[r - 1:r + 2, c - 1:c + 2].any()
            n += 1
    assert n >= 2


def test_randomised_scene_is_deterministic():
    a, b = render_scene(5, SceneOptions.randomised()), render_scene(5, SceneOptions.randomised())
    assert np.array_equal(a.frame.bgr, b.frame.bgr) and np.array_equal(a.frame.depth_mm, b.frame.depth_mm)
    assert a.effects == b.effects


@pytest.mark.parametrize(("name", "same_colour", "same_depth"), [
    ("hps_cast", False, True),           # light only: plants, truth and depth as the default scene's
    ("backlit", False, True),
    ("film_background", False, True),
    ("heavy_depth_loss", True, False),   # depth only: the colour image is the default one
    ("misregistered_depth", True, False),
    ("stereo_depth", True, False),
])
def test_a_condition_changes_only_its_own_factor(name, same_colour, same_depth):
    base, cond = render_scene(11), render_scene(11, CONDITIONS[name])
    assert [s.box_xyxy_px for s in base.stems] == [s.box_xyxy_px for s in cond.stems]
    assert np.array_equal(base.depth_true_mm, cond.depth_true_mm)
    assert np.array_equal(base.frame.bgr, cond.frame.bgr) == same_colour
    assert np.array_equal(base.frame.depth_mm, cond.frame.depth_mm) == same_depth


def test_thin_stems_and_stem_colours_restyle_the_peduncles():
    radii = [s.radius_mm for seed in range(4) for s in render_scene(seed, CONDITIONS["thin_stems"]).stems]
    assert radii and all(0.5 <= r <= 1.0 for r in radii)
    sc = render_scene(3, CONDITIONS["stem_colours"])
    base = render_scene(3, SceneOptions(photometry=False))
    off = render_scene(3, dataclasses.replace(CONDITIONS["stem_colours"], photometry=False))
    s = base.labelled[0]
    # Yellow-green to brown: more red than the green peduncle had, on the same pixels.
    assert off.frame.bgr[s.mask][:, 2].mean() > base.frame.bgr[s.mask][:, 2].mean() + 15
    assert sc.labelled


def test_unknown_condition_names_the_known_ones():
    with pytest.raises(ValueError, match="backlit"):
        condition("moonlight")
    assert condition_names(None, all_=True) == list(CONDITIONS)
    assert condition("default") == SceneOptions()


def test_stereo_occlusion_band_is_the_disparity_step():
    t = np.full((3, 200), 1200.0, np.float32)
    t[:, 150:] = 600.0
    z = t.copy()
    d455.stereo_occlusion(z, t, 640.0, 95.0)
    step = 640.0 * 95.0 * (1 / 600 - 1 / 1200)
    hidden = np.nonzero(z[1] == 0)[0]
    assert abs(hidden.size - step) <= 1.5 and hidden.max() == 149
    assert np.all(z[:, 150:] == 600.0)        # the near object itself keeps its depth


def test_correlated_noise_grows_with_z_squared_and_is_smooth():
    rng = np.random.default_rng(0)
    near = np.full((240, 320), 500.0, np.float32)
    far = np.full((240, 320), 1000.0, np.float32)
    d455.correlated_noise(near, 1e-5, np.random.default_rng(1))
    d455.correlated_noise(far, 1e-5, np.random.default_rng(1))
    ratio = np.std(far - 1000.0) / np.std(near - 500.0)
    assert 3.5 < ratio < 4.5
    dn = near - 500.0
    assert np.corrcoef(dn[:, :-1].ravel(), dn[:, 1:].ravel())[0, 1] > 0.8
    assert rng is not None


def test_thin_patches_lose_depth_in_stretches():
    true = np.full((60, 60), 1500.0, np.float32)
    true[:, 29:31] = 600.0
    ids = np.zeros((60, 60), np.int32)
    ids[:, 29:31] = 7
    thin = [ThinStructure(7, (0, 60, 20, 40), np.full((60, 20), 1500.0, np.float32), 2.0)]
    model = DepthModel(noise=False, flying_pixels=False, thin_patches=True, thin_loss_probability=1.0)
    z = apply_depth_model(true, ids, thin, model, np.random.default_rng(2), np.random.default_rng(3))
    lost = z[:, 29] != 600
    assert 0 < lost.sum() < 60
    # Stretches, not single pixels: far fewer runs than lost pixels.
    runs = int(np.count_nonzero(np.diff(lost.astype(int)) == 1)) + int(lost[0])
    assert runs < lost.sum() / 3


def test_bench_synth_reports_its_condition_and_cpu_time(capsys):
    import json

    from edge.cli import main

    assert main(["bench", "synth", "--count", "1", "--condition", "hps_cast", "--json"]) == 0
    d = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert d["condition"] == "hps_cast" and d["scenes"] == 1
    assert d["cpu_ms_p50"] > 0 and d["cpu_scenes_per_s"] > 0
    assert main(["bench", "synth", "--count", "1", "--condition", "moonlight"]) != 0
    assert "moonlight" in capsys.readouterr().err


def test_synth_writes_a_conditions_scenes(tmp_path, capsys):
    import json

    from edge.cli import main
    from edge.sim.dataset import scene_seed

    assert main(["synth", "--out", str(tmp_path), "--count", "1", "--seed", "5", "--condition", "thin_stems",
                 "--preview", "1"]) == 0
    gt = json.loads((tmp_path / "gt" / "train" / "scene_000000.json").read_text())
    truth = render_scene(scene_seed(5, 0), CONDITIONS["thin_stems"])
    assert [s["radius_mm"] for s in gt["stems"]] == [s.radius_mm for s in truth.stems]
    assert (tmp_path / "preview" / "scene_000000.png").is_file()


def test_misregistration_shifts_depth_by_whole_pixels_and_blanks_the_border():
    true = np.zeros((40, 50), np.float32)
    true[10:30, 20:24] = 600.0
    ids = np.zeros((40, 50), np.int32)
    model = DepthModel(noise=False, flying_pixels=False, thin_structures=False, misregister_px=2)
    shifts = set()
    for seed in range(40):
        z = apply_depth_model(true, ids, [], model, np.random.default_rng(0), np.random.default_rng(seed))
        rows, cols = np.nonzero(z)
        dy, dx = int(rows.min()) - 10, int(cols.min()) - 20
        assert z.sum() == true.sum() and abs(dx) <= 2 and abs(dy) <= 2   # moved whole, nothing lost
        shifts.add((dx, dy))
    assert (0, 0) in shifts and len(shifts) > 10


def test_misregistration_leaves_the_other_artefacts_draws_alone():
    sc = render_scene(11, CONDITIONS["heavy_depth_loss"])
    both = render_scene(11, dataclasses.replace(CONDITIONS["heavy_depth_loss"], depth_misregister_px=1))
    z, m = sc.frame.depth_mm.astype(int), both.frame.depth_mm.astype(int)
    matches = [np.array_equal(np.roll(z, (dy, dx), axis=(0, 1))[2:-2, 2:-2], m[2:-2, 2:-2])
               for dy in (-1, 0, 1) for dx in (-1, 0, 1)]
    assert sum(matches) == 1


def test_misregister_blanks_what_it_uncovers():
    z = np.ones((4, 5), np.float32)

    class Fixed:
        def integers(self, lo, hi, size):
            return np.array([-2, 1])

    assert d455.misregister(z, Fixed(), 2) == (-2, 1)
    assert z[0].sum() == 0 and z[:, 3:].sum() == 0 and z[1:, :3].all()


def test_pitch_orbits_the_row_and_moves_each_items_depth_key():
    from edge.sim import plants, randomise

    tube = plants.Tube(np.array([[0.0, -100.0, 700.0], [0.0, 100.0, 700.0]]), 2.0, (0, 0, 0), "peduncle")
    fruit = plants.Fruit(np.array([0.0, 0.0, 800.0]), 30.0, (0, 0, 0))
    (k_tube, _, t), (k_fruit, _, f) = randomise.pitched([(700.0, "stem", tube), (800.0, "fruit", fruit)],
                                                         np.deg2rad(20.0), 700.0)
    # From above, looking down: the top (negative y) comes nearer, the bottom goes farther.
    assert t.axis_mm[0, 2] < 700.0 < t.axis_mm[1, 2]
    assert np.allclose(np.linalg.norm(t.axis_mm[1] - t.axis_mm[0]), 200.0)   # a rigid motion
    assert np.isclose(k_tube, t.axis_mm[:, 2].mean()) and np.isclose(k_fruit, f.centre_mm[2])
    assert f.centre_mm[1] < 0.0          # a fruit behind the pivot swings up


def test_a_pitched_scene_moves_its_stems_in_the_image():
    base, tilted = render_scene(4), render_scene(4, CONDITIONS["camera_pitch"])
    assert base.stems and tilted.stems
    assert [s.box_xyxy_px for s in base.stems] != [s.box_xyxy_px for s in tilted.stems]


def test_the_row_behind_adds_a_row_in_3d_and_leaves_the_first_rows_truth_alone():
    for seed in (3, 11):
        base, behind = render_scene(seed), render_scene(seed, CONDITIONS["row_behind"])
        assert [s.box_xyxy_px for s in base.stems] == [s.box_xyxy_px for s in behind.stems]
        assert all(np.array_equal(a.mask, b.mask) for a, b in zip(base.stems, behind.stems, strict=True))
        # Where the row shows, nearer than the flat background and beyond the first row's leaves.
        new = (behind.depth_true_mm != base.depth_true_mm) & (behind.depth_true_mm > 0)
        assert new.mean() > 0.04
        z0 = float(np.median([s.pick_xyz_cam_mm[2] for s in base.labelled]))
        assert np.mean(behind.depth_true_mm[new] > z0 + 350) > 0.9   # the rest: pipes now drawn at their depth


def test_the_row_behind_moves_no_other_factors_draws():
    opts = SceneOptions(distractors=True, textures=True, camera_roll_deg=10.0)
    a = render_scene(5, opts)
    b = render_scene(5, dataclasses.replace(opts, row_behind=True))
    assert [s.box_xyxy_px for s in a.stems] == [s.box_xyxy_px for s in b.stems]


def _farther_with_row_behind(seed: int) -> int:
    """How many pixels nearer than the background picture (whose foliage starts near
    1050 mm, and is pushed behind the row) get farther with the row behind on."""
    base, behind = render_scene(seed), render_scene(seed, CONDITIONS["row_behind"])
    had = (base.depth_true_mm > 0) & (base.depth_true_mm < 1000)
    return int(np.count_nonzero(had & (behind.depth_true_mm > base.depth_true_mm + 1e-3)))


# Scenes whose heating pipes the row behind overlaps.
PIPE_SEEDS = (6, 11, 22)


def test_the_row_behind_never_paints_over_anything_nearer():
    # Drawn far to near, the row behind may only cover what lies farther, the heating
    # pipes included: they go down with the background picture, so they are drawn
    # again at their own depth, over the row.
    for seed in (*PIPE_SEEDS, 0, 3):
        assert _farther_with_row_behind(seed) == 0


def test_without_drawing_the_pipes_again_the_row_behind_would_cover_them(monkeypatch):
    import edge.sim.scene as scene_mod

    real = scene_mod._background
    monkeypatch.setattr(scene_mod, "_background", lambda *a, **k: (real(*a, **k), [])[1])
    assert all(_farther_with_row_behind(seed) > 500 for seed in PIPE_SEEDS)

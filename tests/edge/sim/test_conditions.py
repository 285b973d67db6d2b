"""The shipped models' training profile: randomised, with the held-out conditions' families never drawn."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from edge.sim import randomise
from edge.sim.conditions import (
    CONDITIONS,
    HELD_OUT,
    PROFILE_SHOWS,
    PROFILES,
    TRAINING,
    TRAINING_ROW_BEHIND,
    TRAINING_STEREO,
    condition,
    condition_names,
)
from edge.sim.optics import relight
from edge.sim.photometry import sample_lighting
from edge.sim.scene import SceneOptions, render_scene


def test_training_is_a_profile_not_a_condition_to_score():
    assert condition("training") is TRAINING and "training" in PROFILES
    assert "training" not in condition_names(None, all_=True)
    assert set(HELD_OUT) <= set(CONDITIONS)


def test_a_tuple_of_choices_draws_only_from_it():
    rng = np.random.default_rng(0)
    lights, casts = set(), set()
    for _ in range(300):
        _, fx = relight(sample_lighting(rng), rng, light_kind=("overcast", "hard_sun"), cast=(None, "hps"),
                        exposure_range=None, optics=False)
        lights.add(fx.light)
        casts.add(fx.cast)
    assert lights == {"overcast", "hard_sun"} and casts == {None, "hps"}


def test_a_bad_choice_in_a_tuple_is_refused():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="light must be one of"):
        relight(sample_lighting(rng), rng, light_kind=("dusk",), cast=None, exposure_range=None, optics=False)


def test_training_scenes_never_show_a_held_out_light_cast_or_background(monkeypatch):
    families = []
    real = randomise.recolour_background

    def spy(cv, family, rng):
        families.append(family)
        real(cv, family, rng)

    monkeypatch.setattr(randomise, "recolour_background", spy)
    effects = [render_scene(seed, TRAINING).effects for seed in range(24)]
    assert {fx.light for fx in effects} <= {"overcast", "sun", "hard_sun"}
    assert {fx.cast for fx in effects} <= {None, "hps"}
    assert "film" not in families and families                     # some scenes do get another background
    # The held-out conditions themselves do draw them.
    assert render_scene(0, CONDITIONS["backlit"]).effects.light == "backlit"
    assert render_scene(0, CONDITIONS["led_cast"]).effects.cast == "led"


def test_a_training_scene_is_deterministic_and_not_the_randomised_one():
    a, b = render_scene(7, TRAINING), render_scene(7, TRAINING)
    assert np.array_equal(a.frame.bgr, b.frame.bgr)
    assert TRAINING != SceneOptions.randomised()


def test_the_stereo_training_profile_is_the_training_profile_with_matched_depth():
    assert condition("training_stereo") is TRAINING_STEREO
    assert TRAINING_STEREO.depth_stereo_matching and not TRAINING.depth_stereo_matching
    assert dataclasses.replace(TRAINING_STEREO, depth_stereo_matching=False) == TRAINING
    assert set(PROFILE_SHOWS) <= set(PROFILES) and {c for cs in PROFILE_SHOWS.values() for c in cs} <= set(HELD_OUT)
    a, b = render_scene(4, TRAINING), render_scene(4, TRAINING_STEREO)
    assert np.array_equal(a.frame.bgr, b.frame.bgr) and not np.array_equal(a.frame.depth_mm, b.frame.depth_mm)


def test_the_row_behind_training_profile_is_the_training_profile_with_the_row_behind():
    assert condition("training_row_behind") is TRAINING_ROW_BEHIND
    assert dataclasses.replace(TRAINING_ROW_BEHIND, row_behind=False) == TRAINING
    assert PROFILE_SHOWS["training_row_behind"] == ("row_behind",)
    a, b = render_scene(4, TRAINING), render_scene(4, TRAINING_ROW_BEHIND)
    # The first row and its truth stay the training scene's; what lies behind it changes.
    assert [s.box_xyxy_px for s in a.stems] == [s.box_xyxy_px for s in b.stems]
    assert not np.array_equal(a.frame.bgr, b.frame.bgr)

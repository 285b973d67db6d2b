"""Held-out conditions: named scene profiles that the shipped models were never trained on.

Each condition is the default scene (:class:`~edge.sim.scene.SceneOptions`) with one
family of factors pushed outside what training saw, so a figure measured on it says
how the path generalises to that change alone, scored apart from the rest:

========================  ===============================================================
``backlit``               facing the sun: plants in their own shadow, glowing glass, glare
``hps_cast``              high-pressure sodium top light: an orange cast
``led_cast``              red-blue LED interlighting: a magenta cast
``film_background``       white floor film and whitewashed glass behind the row
``thin_stems``            peduncles under 2 mm thick (radius 0.5 to 1 mm)
``stem_colours``          peduncles from yellow-green to brown, not the vine's green
``heavy_depth_loss``      every thin stem loses depth in stretches; occlusion bands, fattening
``distractors``           petioles, knuckled pedicels, loose twine and clips near the trusses
``row_behind``            the next crop row in 3-D behind the first, not a flat picture
``randomised``            every randomisation factor at once (SceneOptions.randomised())
``misregistered_depth``   the depth off the colour by up to 2 px each way (drifted extrinsics)
``camera_pitch``          the camera looking up or down at the row, by up to 25 degrees
``stereo_depth``          depth matched from an infrared pair of the scene, not modelled per effect
========================  ===============================================================

A model trained on :meth:`SceneOptions.randomised` scenes has seen all of these
factors. The shipped models are trained on :data:`TRAINING` instead: every factor
randomised except the families of :data:`HELD_OUT`, which no training scene shows,
so their rows measure generalisation to a change never seen. The other conditions
lie inside the training ranges (``thin_stems`` only in part: training radii start
at 0.75 mm) and measure robustness to what was seen.
"""

from __future__ import annotations

from dataclasses import replace

from edge.sim.scene import SceneOptions

CONDITIONS: dict[str, SceneOptions] = {
    "backlit": SceneOptions(light="backlit"),
    "hps_cast": SceneOptions(colour_cast="hps"),
    "led_cast": SceneOptions(colour_cast="led"),
    "film_background": SceneOptions(background="film"),
    "thin_stems": SceneOptions(stem_radius_mm=(0.5, 1.0)),
    "stem_colours": SceneOptions(stem_colour="off_green"),
    "heavy_depth_loss": SceneOptions(depth_thin_loss=1.0, depth_thin_patches=True, depth_stereo_occlusion=True,
                                     depth_edge_fattening=True, depth_correlated_noise=True),
    "distractors": SceneOptions(distractors=True),
    "row_behind": SceneOptions(row_behind=True),
    "randomised": SceneOptions.randomised(),
    "misregistered_depth": SceneOptions(depth_misregister_px=2),
    "camera_pitch": SceneOptions(camera_pitch_deg=25.0),
    "stereo_depth": SceneOptions(depth_stereo_matching=True),
}


#: The conditions no training scene of :data:`TRAINING` shows (the row behind,
#: misregistration, pitch and matched depth are not among
#: :meth:`SceneOptions.randomised`'s factors at all).
HELD_OUT = ("backlit", "led_cast", "film_background", "row_behind", "misregistered_depth", "camera_pitch",
            "stereo_depth")

#: The shipped models' training profile: :meth:`SceneOptions.randomised` without the
#: light, cast and background of :data:`HELD_OUT` (``tomato-edge synth --condition training``).
TRAINING = SceneOptions.randomised(light=("overcast", "sun", "hard_sun"), colour_cast=(None, None, "hps"),
                                   background=(None, "dense", "dark"))

#: The training profile with its depth matched from an infrared pair (``stereo_depth``'s
#: way) instead of the modelled artefacts: a second depth model to train on, so that a
#: model learns depth as more than one simulation of a D455 gives it.
TRAINING_STEREO = replace(TRAINING, depth_stereo_matching=True)

#: The training profile with the next crop row in 3-D behind the first (``row_behind``'s
#: way) instead of the flat background picture alone: a structured background to
#: train a detector on, so that it learns not to fire on the row behind.
TRAINING_ROW_BEHIND = replace(TRAINING, row_behind=True)

#: Profiles a command may name besides the conditions: scenes to train on, not to score.
PROFILES: dict[str, SceneOptions] = {"training": TRAINING, "training_stereo": TRAINING_STEREO,
                                     "training_row_behind": TRAINING_ROW_BEHIND}

#: The held-out conditions whose family a profile does show (a model trained on it has seen them).
PROFILE_SHOWS: dict[str, tuple[str, ...]] = {"training_stereo": ("stereo_depth",),
                                             "training_row_behind": ("row_behind",)}


def condition(name: str) -> SceneOptions:
    """The scene options of condition or profile ``name``; "default" is the default scene.

    Raises
    ------
    ValueError
        No such condition; the message lists them.

    Examples
    --------
    >>> condition("hps_cast").colour_cast
    'hps'
    """
    if name == "default":
        return SceneOptions()
    if name in PROFILES:
        return PROFILES[name]
    if name not in CONDITIONS:
        raise ValueError(f"no condition {name!r}; known: default, {', '.join([*CONDITIONS, *PROFILES])}")
    return CONDITIONS[name]


def mix(name: str) -> list[SceneOptions]:
    """The profiles of ``name`` joined by ``+`` (``"default+training"``), each resolved by :func:`condition`.

    A mixed set takes its scenes from each profile in turn (:func:`mix_member`).

    Examples
    --------
    >>> [o.colour_cast for o in mix("default+hps_cast")]
    [None, 'hps']
    """
    names = name.split("+")
    if "" in names:
        raise ValueError(f"empty profile name in {name!r}")
    return [condition(n) for n in names]


def mix_member(index: int, profiles: int) -> int:
    """Which of ``profiles`` mixed profiles scene ``index`` of a data set is drawn from.

    Blocks of ten scenes take turns, so that every split of the 8:1:1 train/val/test
    cut (``index % 10``) holds each profile in the same share.

    Examples
    --------
    >>> [mix_member(i, 2) for i in (0, 9, 10, 19, 20)]
    [0, 0, 1, 1, 0]
    """
    return (index // 10) % profiles


def condition_names(requested: list[str] | None, *, all_: bool = False) -> list[str]:
    """The conditions a command asked for: every one with ``all_``, else ``requested`` in order, once each.

    Examples
    --------
    >>> condition_names(["backlit", "hps_cast", "backlit"])
    ['backlit', 'hps_cast']
    """
    names = list(CONDITIONS) if all_ else list(dict.fromkeys(requested or []))
    for n in names:
        condition(n)
    return names

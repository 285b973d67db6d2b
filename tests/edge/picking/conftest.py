"""Fixtures of the picking-path tests: small synthetic scenes when the generator is there."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="package")
def sim_scenes():
    """A few synthetic scenes with labelled stems; skips when edge.sim.scene is missing."""
    try:
        from edge.sim.scene import render_scene
    except ImportError as e:   # the generator is developed alongside; its tests gate on it
        pytest.skip(f"edge.sim.scene is not importable yet ({e}); scene-based checks skipped")
    scenes = []
    seed = 4000
    while sum(len(s.labelled) for s in scenes) < 30 and seed < 4100:
        sc = render_scene(seed)
        if sc.labelled:
            scenes.append(sc)
        seed += 1
    return scenes

"""The one-point projection is the many-point one, bit for bit."""

from __future__ import annotations

import math

import numpy as np

from edge.sim.camera_model import D455_COLOUR_1280x720, project_point, project_points


def test_one_point_projection_is_bit_identical_to_the_array_one():
    rng = np.random.default_rng(3)
    pts = rng.normal(size=(500, 3)) * [300.0, 200.0, 300.0] + [0.0, 0.0, 700.0]
    uv = project_points(pts, D455_COLOUR_1280x720)
    for p, (u, v) in zip(pts, uv, strict=True):
        pu, pv = project_point(float(p[0]), float(p[1]), float(p[2]), D455_COLOUR_1280x720)
        if math.isnan(u):
            assert math.isnan(pu) and math.isnan(pv)
        else:
            assert (pu, pv) == (float(u), float(v))


def test_points_at_or_behind_the_camera_are_nan_in_both():
    pts = np.array([[10.0, 5.0, 1.0], [10.0, 5.0, 0.0], [10.0, 5.0, -300.0], [10.0, 5.0, 500.0]])
    uv = project_points(pts)
    assert np.isnan(uv[:3]).all() and np.isfinite(uv[3]).all()
    assert all(math.isnan(c) for p in pts[:3] for c in project_point(*p))

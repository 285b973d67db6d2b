"""Deprojection (as librealsense), the rigid-transform check, surface to axis, envelope."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from edge.config import parse_config
from edge.errors import ConfigError, PickingError
from edge.picking import geometry as geo
from edge.types import Intrinsics

D455_COEFFS = (-0.0556, 0.0652, -0.0003, 0.0007, -0.0209)


def _rot(axis: str, deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    r = {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
    T = np.eye(4)
    T[:3, :3] = r
    return T


@pytest.mark.parametrize("model", ["none", "brown_conrady", "inverse_brown_conrady"])
def test_deproject_equals_pyrealsense2(model):
    rs = pytest.importorskip("pyrealsense2")
    intr = Intrinsics(1280, 720, 641.2, 640.4, 643.9, 362.1, D455_COEFFS, model)
    ri = rs.intrinsics()
    ri.width, ri.height, ri.fx, ri.fy, ri.ppx, ri.ppy = 1280, 720, 641.2, 640.4, 643.9, 362.1
    ri.model = getattr(rs.distortion, model)
    ri.coeffs = list(D455_COEFFS)
    rng = np.random.default_rng(0)
    uv = rng.uniform([0, 0], [1280, 720], (300, 2))
    z = rng.uniform(300, 2000, 300)
    ours = geo.deproject(intr, uv[:, 0], uv[:, 1], z)
    ref = np.array([rs.rs2_deproject_pixel_to_point(ri, [float(a), float(b)], float(d))
                    for (a, b), d in zip(uv, z, strict=True)])
    assert np.max(np.abs(ours - ref)) <= 1e-4          # float32 throughout, as librealsense
    one = geo.deproject(intr, float(uv[0, 0]), float(uv[0, 1]), float(z[0]))
    assert one.shape == (3,) and np.allclose(one, ref[0], atol=1e-3)


def test_deproject_pinhole_golden():
    intr = Intrinsics(640, 480, 500.0, 500.0, 320.0, 240.0, model="none")
    assert geo.deproject(intr, 320.0, 240.0, 800.0).tolist() == [0.0, 0.0, 800.0]
    assert np.allclose(geo.deproject(intr, 420.0, 140.0, 500.0), [100.0, -100.0, 500.0])


def test_distortion_moves_the_point_outwards_at_the_corner():
    a = geo.deproject(Intrinsics(1280, 720, 641.2, 640.4, 643.9, 362.1, D455_COEFFS, "none"), 5.0, 5.0, 700.0)
    b = geo.deproject(Intrinsics(1280, 720, 641.2, 640.4, 643.9, 362.1, D455_COEFFS, "brown_conrady"), 5.0, 5.0, 700.0)
    # k1 < 0 (barrel): the undistorted ray lies further from the axis than the pixel's.
    assert abs(b[0]) > abs(a[0]) and abs(b[1]) > abs(a[1])


def test_deproject_rejects_unknown_models():
    fake = SimpleNamespace(model="kannala_brandt4", fx_px=1.0, fy_px=1.0, cx_px=0.0, cy_px=0.0, coeffs=(0,) * 5)
    with pytest.raises(ValueError, match="kannala_brandt4"):
        geo.deproject(fake, 0.0, 0.0, 1.0)


@pytest.mark.parametrize("T", [np.eye(4), _rot("z", 30), _rot("x", -75) @ _rot("z", 10)])
def test_check_rigid_accepts_rotations_and_translations(T):
    T = T.copy()
    T[:3, 3] = (120.0, -40.0, 900.0)
    assert np.array_equal(geo.check_rigid(T), T)


@pytest.mark.parametrize("T, match", [
    (np.diag([2.0, 1.0, 1.0, 1.0]), "not a rigid transform"),                  # scale
    (np.diag([-1.0, 1.0, 1.0, 1.0]), "not a rigid transform"),                 # reflection, det -1
    (np.array([[1, 0.2, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]), "not a rigid transform"),  # shear
    (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]), "last row"),
    (np.eye(3), "4x4"),
    (np.full((4, 4), np.nan), "non-finite"),
])
def test_check_rigid_rejects(T, match):
    with pytest.raises(PickingError, match=match):
        geo.check_rigid(T)


def test_config_rejects_a_non_rigid_T_base_cam():
    T = np.diag([1.0, 1.0, 1.1, 1.0]).tolist()
    with pytest.raises(ConfigError, match="T_base_cam"):
        parse_config({"geometry": {"T_base_cam": T}})


def test_to_base_applies_rotation_then_translation():
    T = _rot("z", 90)
    T[:3, 3] = (10.0, 20.0, 30.0)
    assert np.allclose(geo.to_base(T, (1.0, 0.0, 5.0)), [10.0, 21.0, 35.0])


def test_surface_to_axis_moves_along_the_ray_by_the_radius():
    p = np.array([300.0, -100.0, 600.0])
    q = geo.surface_to_axis(p, 2.0)
    assert np.linalg.norm(q) - np.linalg.norm(p) == pytest.approx(2.0)
    assert np.allclose(np.cross(p, q), 0.0, atol=1e-9)        # same ray
    assert np.array_equal(geo.surface_to_axis(p, 0.0), p)


def test_radius_from_width():
    assert geo.radius_from_width(4.0, 641.2, 641.2) == pytest.approx(2.0)
    assert geo.radius_from_width(0.0, 600.0, 640.0) == 0.0


@pytest.mark.parametrize("p, inside", [((0, 0, 0), True), ((1, 1, 1), True), ((1.01, 0, 0), False),
                                       ((0, -2, 0), False), ((np.nan, 0, 0), False)])
def test_in_envelope(p, inside):
    assert geo.in_envelope(p, (-1, -1, -1), (1, 1, 1)) is inside

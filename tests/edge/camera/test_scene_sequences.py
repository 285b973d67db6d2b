"""render_scene's additions for sequences, and the pin on its old output."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from edge.sim.scene import SceneOptions, render_scene
from edge.types import Intrinsics

SMALL = Intrinsics(424, 240, 213.7, 213.5, 214.6, 120.7, (-0.0556, 0.0652, -0.0003, 0.0007, -0.0209))


def scene_digest(scene) -> str:
    """Everything render_scene returns: images, true depth, every stem's truth, lighting."""
    h = hashlib.sha256()
    for a in (scene.frame.bgr, scene.frame.depth_mm, scene.depth_true_mm):
        h.update(np.ascontiguousarray(a).tobytes())
    for s in scene.stems:
        h.update(np.ascontiguousarray(s.mask).tobytes())
        h.update(repr((s.box_xyxy_px, s.visible_fraction, s.labelled, s.pick_uv_px,
                       s.pick_xyz_cam_mm, s.radius_mm, s.length_mm, s.reason)).encode())
    h.update(repr(scene.lighting).encode())
    return h.hexdigest()


# Digests computed with render_scene as it was before noise_seed and camera_offset_mm
# existed: existing callers (and every accuracy figure) must see the same bytes. The
# default 1280x720 scenes are the same on every host measured; the small frames'
# float arithmetic follows the SIMD level OpenCV dispatches to, so they carry one
# digest per level seen (AVX-512 Xeon, AVX2 EPYC). A change to the bytes still fails
# on either host.
@pytest.mark.parametrize(("seed", "kwargs", "digests"), [
    # the default D455 scene
    (0, {}, {"18126c48c4b7891d81fc2b4bc6671909343657f7ea6314d6af03cac6916058a6"}),
    # seq and time are only copied into the frame
    (12345, {"seq": 3, "t_capture_s": 1.5}, {"9a520538060d3cbad1eec0503919413e4a02281e66e2cbb3b5d2ac4d54f7cdd8"}),
    # small frame, no photometry
    (7, {"options": SceneOptions(photometry=False, intrinsics=SMALL)},
     {"b429d7db1dc0eecac90ed9b819eb17169300b0ea97887891f7f8285444317e38",
      "acfe140be2f4ff50e8c5464edc295d4c6750373e38bddbf100904065f24a537b"}),
    # small frame, with photometry
    (21, {"options": SceneOptions(intrinsics=SMALL)},
     {"c26bd3eb6ae9071b45122d9fae8f64d6ca999b686836ce3e7e8e13f277ff3ba1",
      "7ee2c6faab74467b45ddc1c2a035b565ca91c1b794bf08dfe033a6864bbda855"}),
])
def test_existing_callers_get_the_same_bytes(seed, kwargs, digests):
    assert scene_digest(render_scene(seed, **kwargs)) in digests


def test_noise_seed_keeps_the_scene_and_changes_the_noise():
    opts = SceneOptions(intrinsics=SMALL)
    a, b = render_scene(5, opts, noise_seed=0), render_scene(5, opts, noise_seed=1)
    assert np.array_equal(a.depth_true_mm, b.depth_true_mm)
    assert a.lighting == b.lighting
    assert [s.box_xyxy_px for s in a.stems] == [s.box_xyxy_px for s in b.stems]
    assert not np.array_equal(a.frame.depth_mm, b.frame.depth_mm)
    assert not np.array_equal(a.frame.bgr, b.frame.bgr)
    # Same noise seed, same frame: the sequence is reproducible.
    assert scene_digest(render_scene(5, opts, noise_seed=1)) == scene_digest(b)
    # Fresh noise is noise, not a different picture.
    diff = np.abs(a.frame.bgr.astype(np.int16) - b.frame.bgr.astype(np.int16))
    assert float(diff.mean()) < 8.0


def test_camera_offset_moves_the_truth_with_the_camera():
    opts = SceneOptions(intrinsics=SMALL, depth_noise=False, flying_pixels=False, depth_holes_thin=False)
    a = render_scene(5, opts, noise_seed=0)
    b = render_scene(5, opts, noise_seed=0, camera_offset_mm=(0.0, 0.0, 40.0))
    both = (a.depth_true_mm > 0) & (b.depth_true_mm > 0)
    # Every surface the camera sees is 40 mm nearer (the same rays, a camera 40 mm on).
    centre = both.copy()
    centre[:, :100] = centre[:, -100:] = False
    assert np.median(a.depth_true_mm[centre] - b.depth_true_mm[centre]) == pytest.approx(40.0, abs=1.0)
    near = [s for s in a.stems if np.isfinite(s.pick_xyz_cam_mm[2])]
    moved = [s for s in b.stems if np.isfinite(s.pick_xyz_cam_mm[2])]
    assert near and len(near) == len(moved)
    for s, m in zip(near, moved, strict=True):
        # The picking point is re-derived on the new image, so it slides along the
        # stem a little; its depth follows the camera.
        assert s.pick_xyz_cam_mm[2] - m.pick_xyz_cam_mm[2] == pytest.approx(40.0, abs=5.0)

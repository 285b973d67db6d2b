"""Domain randomisation of a scene's content: stems, distractors, the row behind, textures, backgrounds, roll, pitch.

Every function here acts on a scene that :func:`edge.sim.scene.render_scene` has
already laid out, and draws from its own generator (seeded from the scene's seed
apart from the layout's), so a randomised scene keeps the default scene's plants
and the default scenes, with every factor off, keep their bytes. The ground truth
stays exact: stems are restyled and the camera rolled or pitched in 3-D, before rendering,
and the textures change colour only, never the object ids the truth is read from.
"""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np

from edge.sim import plants
from edge.sim.photometry import bank_crop, smooth_upsample
from edge.sim.render import Canvas

#: Stem colours (BGR) from fresh green through yellow-green to an old, brown peduncle.
STEM_PALETTE = np.array([[62.0, 128.0, 88.0], [60.0, 165.0, 150.0], [45.0, 85.0, 125.0]])
#: Where on the palette each stem-colour choice may fall: 0 green, 0.5 yellow-green, 1 brown.
STEM_COLOUR_RANGES = {"wide": (0.0, 1.0), "off_green": (0.45, 1.0)}
BACKGROUNDS = ("film", "dense", "dark")
#: Texture amplitude by object kind: (mottle, grain), as shares of the colour.
TEXTURE = {"leaf": (0.30, 0.10), "tube": (0.12, 0.14), "stem": (0.12, 0.16), "thin": (0.05, 0.05),
           "fruit": (0.06, 0.03), "background": (0.18, 0.06)}

Items = list[tuple[float, str, object]]


def stem_colour(rng: np.random.Generator, choice: str) -> tuple[float, float, float]:
    """A stem colour from :data:`STEM_PALETTE`, at a random place in ``STEM_COLOUR_RANGES[choice]``."""
    if choice not in STEM_COLOUR_RANGES:
        raise ValueError(f"stem colour must be one of {sorted(STEM_COLOUR_RANGES)}, got {choice!r}")
    lo, hi = STEM_COLOUR_RANGES[choice]
    t = float(rng.uniform(lo, hi)) * 2.0
    i = min(int(t), 1)
    c = STEM_PALETTE[i] + (t - i) * (STEM_PALETTE[i + 1] - STEM_PALETTE[i])
    return plants.jitter_colour(rng, c, 0.06)


def restyle_trusses(items: Items, rng: np.random.Generator, *, colour: str | None,
                    radius_mm: tuple[float, float] | None) -> Items:
    """Give each truss (peduncle, rachis, pedicels) a new colour and each peduncle a new radius.

    A truss's parts follow its peduncle in ``items``, so each takes the colour last
    drawn for a peduncle.
    """
    out: Items = []
    current = None
    for key, kind, g in items:
        if isinstance(g, plants.Tube) and g.kind == "peduncle":
            current = stem_colour(rng, colour) if colour else g.bgr
            r = float(rng.uniform(*radius_mm)) if radius_mm else g.radius_mm
            g = replace(g, bgr=current, radius_mm=r)
        elif isinstance(g, plants.Tube) and g.kind in ("rachis", "pedicel") and current is not None:
            g = replace(g, bgr=current)
        out.append((key, kind, g))
    return out


def _tube(kind: str, axis: np.ndarray, radius: float, bgr) -> tuple[float, str, plants.Tube]:
    return (float(axis[:, 2].mean()), kind, plants.Tube(axis, radius, tuple(float(c) for c in bgr), "distractor"))


def distractors(rng: np.random.Generator, z0_mm: float, half_h_mm: float) -> Items:
    """Things that look like peduncles: petioles, knuckled pedicels, loose twine, truss clips."""
    out: Items = []
    for _ in range(int(rng.integers(2, 7))):
        start = np.array([rng.uniform(-0.6, 0.6) * z0_mm, rng.uniform(-0.8, 0.6) * half_h_mm,
                          z0_mm + rng.uniform(-120, 60)])
        ang = rng.uniform(np.deg2rad(20), np.deg2rad(160))
        what = rng.choice(["petiole", "pedicel", "twine", "clip"], p=[0.4, 0.3, 0.15, 0.15])
        if what == "petiole":   # a leaf stalk: green, a little thicker than a peduncle, curved
            length = rng.uniform(40, 130)
            end = start + length * np.array([np.cos(ang), np.sin(ang), rng.uniform(-0.3, 0.3)])
            ctrl = 0.5 * (start + end) + rng.uniform(-0.2, 0.2, 3) * length
            out.append(_tube("tube", plants.bezier(start, ctrl, end, 10), rng.uniform(1.2, 3.0),
                             plants.jitter_colour(rng, plants.VINE_BGR, 0.15)))
        elif what == "pedicel":   # a pedicel with its knuckle (abscission zone) half way
            length = rng.uniform(20, 45)
            mid = start + 0.5 * length * np.array([np.cos(ang), np.sin(ang), 0.0])
            end = mid + 0.5 * length * np.array([np.cos(ang + 0.6), np.sin(ang + 0.6), 0.1])
            col = stem_colour(rng, "wide")
            r = rng.uniform(0.9, 1.6)
            out.append(_tube("tube", np.stack([start, mid, end]), r, col))
            out.append((float(mid[2]) - 0.5, "fruit", plants.Fruit(mid, float(r * 1.7), col)))
        elif what == "twine":   # loose polypropylene twine
            end = start + rng.uniform(60, 200) * np.array([np.cos(ang), np.sin(ang), 0.0])
            out.append(_tube("thin", np.linspace(start, end, 5), rng.uniform(0.7, 1.2),
                             plants.jitter_colour(rng, np.array([175.0, 205.0, 215.0]), 0.1)))
        else:   # a plastic truss clip or support hook
            end = start + rng.uniform(12, 25) * np.array([np.cos(ang), np.sin(ang), 0.0])
            bgr = [(235, 235, 235), (60, 160, 70), (40, 200, 230), (200, 120, 40)][int(rng.integers(0, 4))]
            out.append(_tube("tube", np.stack([start, end]), rng.uniform(2.5, 4.0), bgr))
    return out


def row_behind(rng: np.random.Generator, z_mm: float, z0_mm: float, half_h_mm: float) -> Items:
    """The next crop row at depth ``z_mm``, behind the first at ``z0_mm``, in 3-D: vines, trusses, leaves.

    Its peduncles are plain tubes, not stems: they lie beyond the arm's reach and the
    picking path's depth window, so no truth is made for them, and a box on one is a
    false positive, as it would be in a greenhouse. With ``z_mm`` at least 600 mm
    behind ``z0_mm`` everything of the row lies behind the first row's deepest leaf
    (350 mm behind it), so the first row's stems and their truth stay as they were.
    """
    z = float(z_mm)
    half_h = half_h_mm * z / z0_mm
    out: Items = []
    for x in rng.uniform(-0.6, 0.6, int(rng.integers(2, 5))) * z:
        vine = plants.main_vine(rng, float(x), z + float(rng.uniform(-40, 40)), half_h)
        out.append((float(vine.axis_mm[:, 2].mean()), "tube", vine))
        for y in rng.uniform(-0.55, 0.3, int(rng.integers(1, 4))) * half_h:
            out.extend(plants.truss_items(plants.truss(rng, vine, float(y)), peduncle_kind="tube"))
    for _ in range(int(rng.integers(40, 80))):
        anchor = np.array([rng.uniform(-0.9, 0.9) * z, rng.uniform(-1.0, 1.0) * half_h, z + rng.uniform(-80, 150)])
        out.extend((float(lf.poly_mm[:, 2].mean()), "leaf", lf) for lf in plants.leaf(rng, anchor))
    return out


def rolled(items: Items, angle_rad: float) -> Items:
    """The items seen by a camera rolled by ``angle_rad`` about its optical axis."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return _rotated(items, np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]), np.zeros(3))


def pitched(items: Items, angle_rad: float, pivot_z_mm: float) -> Items:
    """The items seen by a camera that has swung by ``angle_rad`` about the row at ``pivot_z_mm``.

    The camera orbits a point on its optical axis at the plants' depth, as an arm
    looking up or down at a truss does, so the plants stay in view but their tops
    come nearer than their bottoms (or the other way), and each item's depth, which
    orders the drawing, moves with it. Positive: from above, looking down (the tops nearer).
    """
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return _rotated(items, np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]), np.array([0.0, 0.0, pivot_z_mm]))


def _rotated(items: Items, rot: np.ndarray, pivot: np.ndarray) -> Items:
    """The items turned by ``rot`` about ``pivot`` (camera mm); each depth key moves with its item's depth."""
    out: Items = []
    for key, kind, g in items:
        field = "centre_mm" if isinstance(g, plants.Fruit) else "poly_mm" if isinstance(g, plants.Leaflet) else "axis_mm"
        before = np.asarray(getattr(g, field), np.float64)
        after = (before - pivot) @ rot.T + pivot
        out.append((key + float(np.mean(after[..., 2]) - np.mean(before[..., 2])), kind, replace(g, **{field: after})))
    return out


def recolour_background(cv: Canvas, family: str, rng: np.random.Generator) -> None:
    """Repaint the far background (drawn before any plant) as another greenhouse's, in place.

    ``film``: white floor film and whitewashed glass, bright gaps and pale rows;
    ``dense``: the rows behind close up into dark foliage; ``dark``: a night or
    screened house, the background nearly black.
    """
    if family not in BACKGROUNDS:
        raise ValueError(f"background must be one of {BACKGROUNDS}, got {family!r}")
    h, w = cv.depth_mm.shape
    gaps = cv.depth_mm == 0
    if family == "film":
        level = rng.uniform(215, 250)
        # cv2.copyTo under a mask: what ``bgr[gaps] = level`` does, at a twentieth of its time.
        cv2.copyTo(np.full_like(cv.bgr, np.uint8(level)), gaps.view(np.uint8), cv.bgr)
        # 0.6 of the scene and 0.4 of a pale wash that brightens towards the floor.
        rows = np.clip(level * np.linspace(0.75, 1.05, h), 0, 255).astype(np.uint8)
        wash = np.ascontiguousarray(np.broadcast_to(rows[:, None, None], cv.bgr.shape))
        cv2.addWeighted(cv.bgr, 0.6, wash, 0.4, 0.0, dst=cv.bgr)
    elif family == "dense":
        tone = smooth_upsample(rng.random((18, 32)).astype(np.float32), (w, h))
        leaf = np.array([30, 75, 40], np.float32) * rng.uniform(0.6, 1.1)
        at = np.flatnonzero(gaps)   # flat indices: half the time of a boolean mask over three channels
        pixels = cv.bgr.reshape(-1, 3)
        if not np.shares_memory(pixels, cv.bgr):   # a copy would take the write and drop it
            raise ValueError("the canvas's colour image must be C-contiguous")
        pixels[at] = np.clip((0.5 + np.take(tone, at))[:, None] * leaf, 0, 255).astype(np.uint8)
    else:
        cv2.convertScaleAbs(cv.bgr, dst=cv.bgr, alpha=float(rng.uniform(0.08, 0.25)))


def texture(cv: Canvas, kind_of_id: list[str], rng: np.random.Generator) -> None:
    """Modulate every surface's flat colour with mottle and grain by its kind, in place.

    Leaves get strong low-frequency mottling (veins, wilting, light through them),
    stems and vines a fine grain (trichomes), fruit a faint blush; amplitudes are
    :data:`TEXTURE`. Ids index ``kind_of_id`` (0 is the background).
    """
    h, w = cv.depth_mm.shape
    lut_m = np.array([TEXTURE.get(k, (0.0, 0.0))[0] for k in kind_of_id], np.float32)
    lut_g = np.array([TEXTURE.get(k, (0.0, 0.0))[1] for k in kind_of_id], np.float32)
    mottle = smooth_upsample(rng.random((45, 80)).astype(np.float32), (w, h))
    grain = bank_crop(rng, h, w, 1).astype(np.float32)
    by_kind = _per_pixel(cv.ids, len(kind_of_id))
    # factor = 1 + 2 m (mottle - 0.5) + g (grain - 128) / 32, with m and g by each pixel's kind.
    factor = cv2.multiply(by_kind(2.0 * lut_m), mottle - np.float32(0.5))
    factor += cv2.multiply(by_kind(lut_g / 32.0), grain - np.float32(128.0))
    factor += np.float32(1.0)
    # The gain in 64ths, in uint8 (it stays well inside 0..4), so the full-colour step runs in uint8.
    gain = cv2.cvtColor(cv2.convertScaleAbs(factor, alpha=64.0), cv2.COLOR_GRAY2BGR)
    cv2.multiply(cv.bgr, gain, dst=cv.bgr, scale=1.0 / 64.0)


def _per_pixel(ids: np.ndarray, n_ids: int):
    """A function mapping a float32 table indexed by id to an image: ``table[ids]``.

    With at most 256 ids (nearly every scene) it runs through ``cv2.LUT`` on the ids
    as uint8, faster than ``np.take`` on a full frame; the values are the same.
    """
    if n_ids > 256:
        return lambda table: np.take(table, ids)
    ids8 = ids.astype(np.uint8)

    def lookup(table: np.ndarray) -> np.ndarray:
        lut = np.zeros(256, np.float32)
        lut[:table.size] = table
        return cv2.LUT(ids8, lut)

    return lookup

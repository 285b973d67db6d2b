"""Shapes of a high-wire tomato crop, in the camera frame (mm; X right, Y down, Z ahead).

Each builder returns plain NumPy geometry: 3-D polylines for vines, stems and
twine, centres and radii for fruit, 3-D polygons for leaflets. Sizes follow the
issue's brief and the paper's photographs: peduncles 2-5 mm thick and 30-90 mm
long, 6-16 fruit of 12-20 mm radius per truss, green to red.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

VINE_BGR = np.array([62.0, 128.0, 88.0])   # a mid green of stems and vines


def jitter_colour(rng: np.random.Generator, base: np.ndarray, spread: float) -> tuple[float, float, float]:
    return tuple(min(max(float(c), 0.0), 255.0) for c in base * rng.uniform(1 - spread, 1 + spread, 3))


def bezier(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, n: int) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)[:, None]
    return (1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t * t * p2


@dataclass
class Tube:
    axis_mm: np.ndarray
    radius_mm: float
    bgr: tuple[float, float, float]
    kind: str                 # vine, lateral, twine, peduncle, rachis, pedicel


@dataclass
class Fruit:
    centre_mm: np.ndarray
    radius_mm: float
    bgr: tuple[float, float, float]


@dataclass
class Leaflet:
    poly_mm: np.ndarray
    bgr: tuple[float, float, float]
    vein_bgr: tuple[float, float, float]


@dataclass
class Truss:
    peduncle: Tube
    rachis: Tube
    pedicels: list[Tube] = field(default_factory=list)
    fruit: list[Fruit] = field(default_factory=list)
    calyces: list[Fruit] = field(default_factory=list)


def main_vine(rng: np.random.Generator, x_mm: float, z_mm: float, half_h_mm: float) -> Tube:
    ys = np.linspace(-half_h_mm, half_h_mm, 28)
    ph, amp = rng.uniform(0, 2 * np.pi), rng.uniform(5, 25)
    lean = rng.uniform(-0.12, 0.12)
    xs = x_mm + lean * ys + amp * np.sin(ys / rng.uniform(150, 400) + ph)
    zs = z_mm + rng.uniform(-15, 15) * np.sin(ys / 300 + ph)
    return Tube(np.stack([xs, ys, zs], 1), float(rng.uniform(4.5, 7.0)),
                jitter_colour(rng, VINE_BGR, 0.12), "vine")


def axis_at_y(tube: Tube, y_mm: float) -> np.ndarray:
    a = tube.axis_mm
    i = int(np.clip(np.searchsorted(a[:, 1], y_mm), 1, len(a) - 1))
    t = (y_mm - a[i - 1, 1]) / max(a[i, 1] - a[i - 1, 1], 1e-6)
    return a[i - 1] + t * (a[i] - a[i - 1])


def twine(rng: np.random.Generator, vine: Tube, half_h_mm: float) -> Tube:
    top = axis_at_y(vine, -half_h_mm) + np.array([rng.uniform(-12, 12), 0, 8])
    bot = axis_at_y(vine, half_h_mm) + np.array([rng.uniform(-12, 12), 0, 8])
    pts = np.linspace(top, bot, 6)
    colour = jitter_colour(rng, np.array([175.0, 205.0, 215.0]), 0.1)
    return Tube(pts, float(rng.uniform(0.8, 1.3)), colour, "twine")


def lateral(rng: np.random.Generator, vine: Tube, y_mm: float) -> Tube:
    start = axis_at_y(vine, y_mm)
    side = rng.choice([-1.0, 1.0])
    length = rng.uniform(80, 260)
    end = start + np.array([side * length, -rng.uniform(0.1, 0.8) * length, rng.uniform(-60, 40)])
    ctrl = 0.5 * (start + end) + np.array([0, rng.uniform(-40, 10), rng.uniform(-20, 20)])
    return Tube(bezier(start, ctrl, end, 12), float(rng.uniform(2.8, 4.5)),
                jitter_colour(rng, VINE_BGR, 0.15), "lateral")


def leaf(rng: np.random.Generator, anchor: np.ndarray) -> list[Leaflet]:
    """A compound leaf: a few serrated leaflets around a petiole."""
    out = []
    base = np.array([48.0, 118.0, 60.0]) * rng.uniform(0.7, 1.2)
    n = int(rng.integers(2, 6))
    direction = rng.uniform(0, 2 * np.pi)
    for k in range(n):
        ang = direction + rng.uniform(-0.9, 0.9)
        dist = rng.uniform(20, 110) * (k + 1) / n
        c = anchor + np.array([np.cos(ang) * dist, np.sin(ang) * dist, rng.uniform(-30, 30)])
        a, b = rng.uniform(25, 70), rng.uniform(12, 30)
        m = 18
        t = np.linspace(0, 2 * np.pi, m, endpoint=False)
        serr = 1.0 + 0.08 * (np.arange(m) % 2)
        rot = ang + rng.uniform(-0.5, 0.5)
        lx = a * np.cos(t) * serr
        ly = b * np.sin(t) * serr
        px = c[0] + lx * np.cos(rot) - ly * np.sin(rot)
        py = c[1] + lx * np.sin(rot) + ly * np.cos(rot)
        tilt = rng.uniform(-0.4, 0.4)
        pz = c[2] + tilt * lx
        colour = jitter_colour(rng, base, 0.1)
        vein = tuple(min(255.0, ch * 1.35) for ch in colour)
        out.append(Leaflet(np.stack([px, py, pz], 1), colour, vein))
    return out


def fruit_colour(rng: np.random.Generator, ripeness: float) -> tuple[float, float, float]:
    green = np.array([60.0, 150.0, 105.0])
    orange = np.array([40.0, 120.0, 220.0])
    red = np.array([38.0, 40.0, 190.0])
    r = float(np.clip(ripeness, 0, 1))
    c = green + (orange - green) * (r / 0.5) if r < 0.5 else orange + (red - orange) * ((r - 0.5) / 0.5)
    return jitter_colour(rng, c, 0.06)


def truss(rng: np.random.Generator, vine: Tube, y_mm: float) -> Truss:
    """A truss hanging from the vine: peduncle, rachis, pedicels and fruit.

    The peduncle leaves the vine towards the camera-side row (the side a robot
    works from) at a varied angle: the paper's 45, 90 and 135 degree views become
    a spread of in-plane angles and a tilt in depth.
    """
    root = axis_at_y(vine, y_mm)
    side = rng.choice([-1.0, 1.0])
    theta = np.deg2rad(rng.uniform(8, 60)) * side           # from straight down
    length = rng.uniform(30, 90)
    toward = rng.uniform(0.05, 0.6)                          # share of length towards the camera
    d = np.array([np.sin(theta), np.cos(theta), 0.0])
    d = d * np.sqrt(max(1 - toward ** 2, 0.05))
    d[2] = -toward
    d /= np.linalg.norm(d)
    start = root + np.array([np.sin(theta) * vine.radius_mm, 0.0, -vine.radius_mm * 0.8])
    end = start + d * length
    bend = np.cross(d, [0, 0, 1.0])
    ctrl = 0.5 * (start + end) + bend * rng.uniform(-0.25, 0.25) * length
    colour = jitter_colour(rng, VINE_BGR * rng.uniform(0.95, 1.12, 3), 0.08)
    ped = Tube(bezier(start, ctrl, end, 14), float(rng.uniform(1.0, 2.5)), colour, "peduncle")

    # The rachis carries on from the peduncle's end, arching over and down.
    rlen = rng.uniform(80, 180)
    rd = d.copy()
    rd[1] = abs(rd[1]) + 0.8
    rd /= np.linalg.norm(rd)
    rend = end + rd * rlen + np.array([0, rlen * 0.3, 0])
    rctrl = end + d * rlen * 0.4
    rach = Tube(bezier(end, rctrl, rend, 12), float(rng.uniform(1.8, 2.8)), colour, "rachis")

    t = Truss(ped, rach)
    n_fruit = int(rng.integers(6, 17))
    ripeness = rng.uniform(0.3, 1.0)
    r_fruit = rng.uniform(12, 20)
    for k in range(n_fruit):
        s = (k + 0.5) / n_fruit
        j = min(int(s * (len(rach.axis_mm) - 1)), len(rach.axis_mm) - 2)
        on = rach.axis_mm[j] + (s * (len(rach.axis_mm) - 1) - j) * (rach.axis_mm[j + 1] - rach.axis_mm[j])
        alt = (-1) ** k
        pl = rng.uniform(10, 25)
        pdir = np.array([alt * rng.uniform(0.3, 0.9), rng.uniform(0.4, 1.0), rng.uniform(-0.6, 0.3)])
        pdir /= np.linalg.norm(pdir)
        pend = on + pdir * pl
        t.pedicels.append(Tube(np.stack([on, pend]), float(rng.uniform(0.8, 1.3)), colour, "pedicel"))
        r = r_fruit * rng.uniform(0.88, 1.1)
        centre = pend + pdir * r * 0.9
        # Fruit near the peduncle ripen first (acropetal ripening along the truss).
        t.fruit.append(Fruit(centre, float(r), fruit_colour(rng, ripeness - 0.35 * s)))
        calyx_c = centre - pdir * r * 0.75 + np.array([0, 0, -r * 0.3])
        t.calyces.append(Fruit(calyx_c, float(r * 0.32), jitter_colour(rng, np.array([40.0, 105.0, 55.0]), 0.1)))
    return t


def truss_items(t: Truss, *, peduncle_kind: str = "stem") -> list[tuple[float, str, object]]:
    """A truss as scene items (depth key, kind, geometry), in drawing order for equal keys.

    The peduncle is a ``"stem"`` (one with ground truth) unless ``peduncle_kind`` says
    otherwise; a calyx's key sits half a millimetre nearer than its centre, so that
    it is drawn over its fruit.
    """
    items: list[tuple[float, str, object]] = [(float(t.peduncle.axis_mm[:, 2].mean()), peduncle_kind, t.peduncle)]
    items.extend((float(tube.axis_mm[:, 2].mean()), "tube", tube) for tube in (t.rachis, *t.pedicels))
    items.extend((float(f.centre_mm[2]), "fruit", f) for f in t.fruit)
    items.extend((float(c.centre_mm[2]) - 0.5, "fruit", c) for c in t.calyces)
    return items

"""Synthetic greenhouse RGB-D scenes with exact ground truth for every stem.

``render_scene(seed)`` builds a high-wire tomato crop in front of a synthetic D455:
main vines with their support twine, lateral vines, compound leaves, hanging trusses
(peduncle, rachis, pedicels, 6-16 fruit with calyces), background rows of foliage
and the greenhouse's structure; it renders colour and depth aligned to colour,
applies the D455's depth artefacts and the colour sensor's photometry, and
returns the frame with one :class:`StemTruth` per peduncle. The same seed always
gives the same scene.

Ground truth follows the paper's definitions (sections 2.1.2 and 2.3.6):

* the box is the bounding box of the peduncle's *visible* pixels (x2, y2 exclusive);
* the picking point is where the peduncle's centre line crosses the box's
  horizontal centre line, ``v = (y1 + y2 - 1) / 2`` in pixel-centre coordinates;
* ``pick_xyz_cam_mm`` is the point on the stem's axis there, in camera mm.

As in the paper, a stem is labelled only when it is long and visible enough to be
picked: at least ``min_visible_fraction`` of it visible, at least
``min_length_px`` long on the image, and its picking point itself not hidden.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import cv2
import numpy as np

from edge.sim import plants, randomise, stereo
from edge.sim.camera_model import D455_COLOUR_1280x720, project_points
from edge.sim.depth_model import DepthModel, ThinStructure, apply_depth_model, as_stream
from edge.sim.optics import Effects, camera_effects, relight
from edge.sim.photometry import Lighting, apply_lighting, bank_crop, sample_lighting
from edge.sim.render import Canvas, draw_polygon, draw_sphere, draw_tube, tube_mask
from edge.types import Frame, Intrinsics

#: How far behind the first row the row behind stands (mm, drawn per scene), and how far
#: behind the row behind the flat background picture then lies at least.
ROW_BEHIND_MM = (600.0, 1200.0)
ROW_BEHIND_PICTURE_MM = 300.0

#: One choice, "random" over all of them, a tuple to draw from evenly, or None (off).
Choice = str | tuple[str | None, ...] | None


@dataclass(frozen=True)
class SceneOptions:
    """Switches for everything random about a scene; the defaults are the realistic ones.

    The fields after ``intrinsics`` are domain randomisation (:mod:`edge.sim.randomise`,
    :mod:`edge.sim.optics`, :mod:`edge.sim.d455`), each independently switchable and
    all off by default, so ``render_scene(seed)`` gives the same bytes as before they
    existed; :meth:`randomised` turns them all on, and :mod:`edge.sim.conditions` names
    held-out profiles built from them.
    """

    depth_noise: bool = True
    depth_holes_thin: bool = True     # thin stems lose their depth (hole or background)
    flying_pixels: bool = True
    photometry: bool = True           # lighting, white balance, blur, noise, JPEG
    occluding_leaves: bool = True
    min_visible_fraction: float = 0.6
    min_length_px: float = 15.0
    intrinsics: Intrinsics = D455_COLOUR_1280x720
    textures: bool = False                       # procedural mottle and grain instead of flat colours
    stem_colour: str | None = None               # "wide" (green to brown), "off_green" (yellow-green to brown)
    stem_radius_mm: tuple[float, float] | None = None   # peduncle radius range; None: the plant model's
    distractors: bool = False                    # petioles, knuckled pedicels, loose twine, truss clips
    row_behind: bool = False                     # the next crop row in 3-D, 0.6 to 1.2 m behind the first
    background: Choice = None                    # "film", "dense", "dark", "random"; None: the default rows
    light: Choice = None                         # "overcast", "sun", "hard_sun", "backlit", "random"
    colour_cast: Choice = None                   # "hps", "led", "random"
    # (background, light and colour_cast also take a tuple of choices, None among
    # them, drawn evenly: a training profile that holds some out, see conditions.py)
    exposure_range: tuple[float, float] | None = None   # global gain range (under- and over-exposure)
    camera_roll_deg: float = 0.0                 # roll drawn in +-this, about the optical axis
    camera_pitch_deg: float = 0.0                # pitch drawn in +-this, orbiting the plants
    optics: bool = False                         # defocus, motion blur, chroma noise, JPEG down to 35
    depth_correlated_noise: bool = False         # stereo matching error smooth over its window
    depth_stereo_occlusion: bool = False         # invalid bands left of near objects
    depth_edge_fattening: bool = False           # near surfaces grow into the background
    depth_thin_patches: bool = False             # thin structures lose depth in stretches
    depth_thin_loss: float | None = None         # fixed chance a thin structure loses depth
    depth_misregister_px: int = 0                # depth off the colour by up to this many pixels each way
    depth_stereo_matching: bool = False          # depth matched from an infrared pair of the scene (stereo.py)

    def depth_model(self) -> DepthModel:
        return DepthModel(noise=self.depth_noise, flying_pixels=self.flying_pixels,
                          thin_structures=self.depth_holes_thin, focal_px=self.intrinsics.fx_px,
                          correlated_noise=self.depth_correlated_noise,
                          stereo_occlusion=self.depth_stereo_occlusion,
                          edge_fattening=self.depth_edge_fattening, thin_patches=self.depth_thin_patches,
                          thin_loss_probability=self.depth_thin_loss,
                          misregister_px=self.depth_misregister_px)

    @property
    def randomising(self) -> bool:
        """Whether any content or light factor is on (they draw from a generator of their own)."""
        return bool(self.textures or self.stem_colour or self.stem_radius_mm or self.distractors
                    or self.row_behind or self.background or self.light or self.colour_cast or self.exposure_range
                    or self.camera_roll_deg or self.camera_pitch_deg or self.optics)

    @classmethod
    def randomised(cls, **overrides) -> SceneOptions:
        """Every randomisation factor on, over its whole range; ``overrides`` on top.

        All but five: ``depth_thin_loss`` (the ``heavy_depth_loss`` condition's), and
        ``row_behind``, ``camera_pitch_deg``, ``depth_misregister_px`` and
        ``depth_stereo_matching``, scored as the ``row_behind``, ``camera_pitch``,
        ``misregistered_depth`` and ``stereo_depth`` conditions instead: the shipped
        models' training profile is built from these scenes and the tables'
        ``randomised`` rows are measured on them, so both stay the scenes those
        models and rows describe.
        """
        wide = dict(textures=True, stem_colour="wide", stem_radius_mm=(0.75, 2.0), distractors=True,
                    background="random", light="random", colour_cast="random", exposure_range=(0.5, 1.8),
                    camera_roll_deg=15.0, optics=True, depth_correlated_noise=True,
                    depth_stereo_occlusion=True, depth_edge_fattening=True, depth_thin_patches=True)
        return cls(**{**wide, **overrides})


@dataclass(frozen=True, eq=False)
class StemTruth:
    """Ground truth of one peduncle."""

    box_xyxy_px: tuple[float, float, float, float]
    mask: np.ndarray = field(repr=False)   # bool (H, W): visible peduncle pixels
    visible_fraction: float
    labelled: bool
    pick_uv_px: tuple[float, float]
    pick_xyz_cam_mm: tuple[float, float, float]
    radius_mm: float
    length_mm: float
    reason: str = ""                        # why it is not labelled, when it is not


@dataclass(frozen=True, eq=False)
class Scene:
    seed: int
    frame: Frame
    stems: list[StemTruth]
    depth_true_mm: np.ndarray = field(repr=False)   # float32 (H, W), 0 = no surface
    lighting: Lighting | None = None
    effects: Effects | None = None   # the randomised camera effects, when any were drawn

    @property
    def labelled(self) -> list[StemTruth]:
        return [s for s in self.stems if s.labelled]


def _background(cv: Canvas, rng: np.random.Generator, z0: float, offset_mm: np.ndarray | None = None,
                behind_mm: float | None = None) -> list[plants.Tube]:
    """Glass roof and far structure (no depth return), then rows of foliage behind; the heating pipes drawn.

    Rendered at quarter resolution and scaled up: at 1.3 m and more the background is
    out of focus anyway, and this is the largest area of the image. The pipes, drawn
    over it, are returned as drawn, for a scene that puts more behind them; with
    ``behind_mm`` (a row drawn later in front of the picture) the picture's foliage
    lies no nearer than that, so that the row covers it in depth as well.
    """
    h, w = cv.depth_mm.shape
    hs, ws = h // 4, w // 4
    sky = np.array([rng.uniform(190, 245), rng.uniform(185, 235), rng.uniform(165, 225)], np.float32)
    grad = np.linspace(1.0, 0.7, hs, dtype=np.float32)[:, None, None]
    small = np.empty((hs, ws, 3), np.float32)
    small[:] = sky[None, None, :] * grad
    depth = np.zeros((hs, ws), np.float32)
    # Greenhouse frame: aluminium posts and gutters, beyond the D455's range.
    for _ in range(int(rng.integers(1, 4))):
        x = int(rng.integers(0, ws))
        cv2.line(small, (x, 0), (x + int(rng.integers(-15, 15)), hs), (150, 150, 145), int(rng.integers(1, 4)))
    for _ in range(int(rng.integers(0, 3))):
        y = int(rng.integers(0, hs // 2))
        cv2.line(small, (0, y), (ws, y + int(rng.integers(-8, 8))), (160, 160, 150), int(rng.integers(1, 3)))
    # Background crop rows: textured foliage whose depth lies past the working window.
    coarse = cv2.resize(rng.random((12, 20)).astype(np.float32), (ws, hs), interpolation=cv2.INTER_CUBIC)
    fine = cv2.resize(rng.random((60, 100)).astype(np.float32), (ws, hs), interpolation=cv2.INTER_LINEAR)
    cover = coarse * 0.6 + fine * 0.4 > rng.uniform(0.2, 0.5)
    z_bg = rng.uniform(1300, 2600) + (coarse - 0.5) * 500
    leaf_bgr = np.array([40, 95, 55], np.float32) * rng.uniform(0.6, 1.2)
    tone = (0.35 + 0.65 * fine)[..., None] * leaf_bgr[None, None, :]
    # copyto with a mask: the same pixels as boolean indexing, without gathering them first.
    np.copyto(small, tone, where=cover[..., None])
    np.copyto(depth, z_bg if offset_mm is None else z_bg - offset_mm[2], where=cover)
    if behind_mm is not None:
        np.maximum(depth, np.float32(behind_mm), out=depth, where=cover)
    cv2.resize(np.clip(small, 0, 255).astype(np.uint8), (w, h), dst=cv.bgr, interpolation=cv2.INTER_LINEAR)
    cv2.resize(depth, (w, h), dst=cv.depth_mm, interpolation=cv2.INTER_NEAREST)
    # Heating pipes low in the view, between the rows (kept inside the field of view,
    # where the distortion polynomial is valid).
    pipes = []
    for _ in range(int(rng.integers(0, 3))):
        zp = z0 + rng.uniform(150, 450)
        y = rng.uniform(0.3, 0.5) * zp
        xs = np.linspace(-1.05, 1.05, 9) * zp
        axis = np.stack([xs, np.full(9, y), np.full(9, zp)], 1)
        if offset_mm is not None:
            axis = axis - offset_mm
        pipes.append(plants.Tube(axis, 25.0, (195.0, 195.0, 190.0), "pipe"))
        draw_tube(cv, pipes[-1].axis_mm, pipes[-1].radius_mm, pipes[-1].bgr, 0)
    return pipes


def _crossing(axis_mm: np.ndarray, intr: Intrinsics, v_c: float, visible: np.ndarray):
    """First point along the stem where its projected centre line meets row v_c and is visible."""
    seg = np.linspace(0.0, 1.0, 8, endpoint=False)
    dense = np.concatenate([a + seg[:, None] * (b - a) for a, b in zip(axis_mm[:-1], axis_mm[1:], strict=True)] + [axis_mm[-1:]])
    uv = project_points(dense, intr)
    dv = uv[:, 1] - v_c
    h, w = visible.shape
    for i in np.nonzero(dv[:-1] * dv[1:] <= 0)[0]:
        t = 0.0 if dv[i] == dv[i + 1] else dv[i] / (dv[i] - dv[i + 1])
        p_uv = uv[i] + t * (uv[i + 1] - uv[i])
        p_xyz = dense[i] + t * (dense[i + 1] - dense[i])
        c, r = int(round(p_uv[0])), int(round(p_uv[1]))
        if visible[max(r - 1, 0):min(r + 2, h), max(c - 1, 0):min(c + 2, w)].any():
            return p_uv, p_xyz
    return None


def _truth(cv: Canvas, obj_id: int, tube: plants.Tube, window: tuple[int, int, int, int],
           opts: SceneOptions) -> StemTruth | None:
    r0, r1, c0, c1 = window
    vis_win = cv.ids[r0:r1, c0:c1] == obj_id
    full_win = tube_mask(cv.intr, tube.axis_mm, tube.radius_mm, window)
    n_vis, n_full = int(np.count_nonzero(vis_win)), int(np.count_nonzero(full_win))
    length = float(np.linalg.norm(np.diff(tube.axis_mm, axis=0), axis=1).sum())
    if n_full == 0:
        return None   # entirely outside the image
    rows, cols = np.nonzero(vis_win if n_vis else full_win)
    box = (float(cols.min() + c0), float(rows.min() + r0), float(cols.max() + 1 + c0), float(rows.max() + 1 + r0))
    visible = np.zeros(cv.ids.shape, bool)
    visible[r0:r1, c0:c1] = vis_win
    frac = n_vis / n_full
    uv_all = project_points(tube.axis_mm, cv.intr)
    length_px = float(np.linalg.norm(np.diff(uv_all, axis=0), axis=1).sum())
    v_c = (box[1] + box[3] - 1) / 2
    hit = _crossing(tube.axis_mm, cv.intr, v_c, visible) if n_vis else None
    reason = ""
    if frac < opts.min_visible_fraction:
        reason = f"visible fraction {frac:.2f} < {opts.min_visible_fraction}"
    elif length_px < opts.min_length_px:
        reason = f"length {length_px:.1f} px < {opts.min_length_px}"
    elif hit is None:
        reason = "picking point hidden"
    elif box[0] <= 0 or box[1] <= 0 or box[2] >= cv.intr.width_px or box[3] >= cv.intr.height_px:
        reason = "cut by the image border"
    uv, xyz = hit if hit is not None else (np.full(2, np.nan), np.full(3, np.nan))
    return StemTruth(box, visible, frac, reason == "", (float(uv[0]), float(uv[1])),
                     (float(xyz[0]), float(xyz[1]), float(xyz[2])), tube.radius_mm, length, reason)


def _moved(items: list[tuple[float, str, object]], offset_mm: np.ndarray) -> list[tuple[float, str, object]]:
    """The scene's objects seen from a camera moved by ``offset_mm`` (camera frame)."""
    out = []
    for key, kind, g in items:
        if kind == "fruit":
            g = replace(g, centre_mm=g.centre_mm - offset_mm)
        elif kind == "leaf":
            g = replace(g, poly_mm=g.poly_mm - offset_mm)
        else:
            g = replace(g, axis_mm=g.axis_mm - offset_mm)
        out.append((key - float(offset_mm[2]), kind, g))
    return out


def _sensor_noise(bgr: np.ndarray, light: Lighting, rng: np.random.Generator) -> np.ndarray:
    """The colour sensor's noise and JPEG step of :func:`apply_lighting`, drawn from ``rng``."""
    h, w = bgr.shape[:2]
    if light.noise_sigma > 0:
        a = light.noise_sigma / 16.0   # photometry's noise bank has std 16
        bgr = cv2.addWeighted(bgr, 1.0, bank_crop(rng, h, w, 3), a, -128.0 * a)
    if light.jpeg_quality < 100:
        ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, light.jpeg_quality])
        if ok:
            bgr = cv2.imdecode(buf, cv2.IMREAD_COLOR)
    return bgr


def render_scene(seed: int, options: SceneOptions | None = None, *, seq: int = 0,
                 t_capture_s: float = 0.0, noise_seed: int | None = None,
                 camera_offset_mm: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> Scene:
    """Render one scene; the same ``seed`` and ``options`` always give the same scene.

    Parameters
    ----------
    seed : int
        Seed of everything in the scene: plants, lighting and, unless ``noise_seed``
        is given, the sensors' noise.
    options : SceneOptions, optional
        Switches and the camera's intrinsics.
    seq, t_capture_s : int, float
        Copied into the frame.
    noise_seed : int, optional
        Seed of the depth noise, depth drop-outs and colour noise only, so the same
        scene can be served over several frames with fresh sensor noise in each
        (a sequence). The default draws them from ``seed`` as always.
    camera_offset_mm : (3,) float
        Where the camera is, in the unmoved camera's frame (mm); +z is towards the
        plants. The ground truth follows. The far background, a flat picture, only
        comes nearer in depth.
    """
    opts = options or SceneOptions()
    offset = np.asarray(camera_offset_mm, dtype=np.float64)
    moved = bool(np.any(offset != 0.0))
    rng = np.random.default_rng(seed)
    cv2.setRNGSeed(int(seed) & 0x7FFFFFFF)   # cv2.randn draws from OpenCV's own RNG
    intr = opts.intrinsics
    cv = Canvas.new(intr)
    z0 = float(rng.uniform(470, 980))        # the crop row: stems end up in 400..1000 mm
    half_h = 0.62 * z0 * intr.height_px / intr.fx_px
    behind = _row_behind_depth(seed, z0) if opts.row_behind else None
    pipes = _background(cv, rng, z0, offset if moved else None,
                        None if behind is None else behind[1] + ROW_BEHIND_PICTURE_MM - float(offset[2]))
    # Randomisation draws from a generator of its own, so the layout below stays the
    # default scene's and the default scene's bytes stay as they were.
    rr = np.random.default_rng([int(seed), 0x5D0]) if opts.randomising else None

    items: list[tuple[float, str, object]] = []   # (depth key, kind, geometry)
    n_vines = int(rng.choice([1, 1, 2]))
    xs = rng.uniform(-0.35, 0.35, n_vines) * z0
    if n_vines == 2 and abs(xs[0] - xs[1]) < 0.3 * z0:
        xs[1] = xs[0] + np.sign(xs[1] - xs[0] + 1e-9) * 0.3 * z0
    for x in xs:
        zv = z0 + rng.uniform(-20, 60)
        vine = plants.main_vine(rng, float(x), zv, half_h)
        items.append((zv, "tube", vine))
        tw = plants.twine(rng, vine, half_h)
        items.append((float(tw.axis_mm[:, 2].mean()), "thin", tw))
        for _ in range(int(rng.integers(0, 3))):
            lat = plants.lateral(rng, vine, float(rng.uniform(-0.9, 0.6) * half_h))
            items.append((float(lat.axis_mm[:, 2].mean()), "tube", lat))
        ys = np.sort(rng.uniform(-0.55, 0.2, int(rng.integers(1, 4))) * half_h)
        for y in ys:
            items.extend(plants.truss_items(plants.truss(rng, vine, float(y))))
    n_leaves = int(rng.integers(5, 14))
    for _ in range(n_leaves):
        near = opts.occluding_leaves and rng.random() < 0.3
        dz = rng.uniform(-180, -40) if near else rng.uniform(40, 350)
        anchor = np.array([rng.uniform(-0.7, 0.7) * z0, rng.uniform(-0.9, 0.9) * half_h, z0 + dz])
        for lf in plants.leaf(rng, anchor):
            items.append((float(lf.poly_mm[:, 2].mean()), "leaf", lf))

    if rr is not None:
        items = _randomised_items(items, opts, rr, z0, half_h, behind)
        _randomised_background(cv, opts, rr)
    if moved:
        items = _moved(items, offset)
    if opts.row_behind:
        # The pipes went down with the flat background; the row behind lies farther, so
        # they are drawn again at their own depth, over it (and under everything nearer).
        items = items + [(float(p.axis_mm[:, 2].mean()), "tube", p) for p in pipes]
    light_dir = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.8, -0.2), 0.6])
    light_dir /= np.linalg.norm(light_dir)
    thin, stems, kind_of_id = _draw_items(cv, items, intr, light_dir)
    truths = [t for t in (_truth(cv, oid, tube, win, opts) for oid, tube, win in stems) if t is not None]
    if opts.textures and rr is not None:
        randomise.texture(cv, kind_of_id, rr)
    depth_true = cv.depth_mm
    noise_rng = rng if noise_seed is None else np.random.default_rng([int(seed), int(noise_seed)])
    depth = _depth(depth_true, cv.ids, thin, opts, noise_rng, seed, noise_seed)
    # The scene's own rng still draws the lighting and its illumination field, so
    # they stay the same over a sequence; the noise comes from noise_rng.
    light = sample_lighting(rng, enabled=opts.photometry)
    bgr, light, fx = _photometry(cv.bgr, depth_true, light, opts, rng, rr, noise_rng, noise_seed)
    if opts.depth_stereo_matching:
        depth = _matched_depth(bgr, depth_true, opts, seed, noise_seed)
    frame = Frame(seq=seq, t_capture_s=t_capture_s, bgr=bgr, depth_mm=depth, intrinsics=intr)
    return Scene(seed, frame, truths, depth_true, light if opts.photometry else None, fx)


def _draw_items(cv: Canvas, items: list, intr: Intrinsics, light_dir: np.ndarray):
    """Draw the scene's items far to near; the thin structures, the stems and each id's kind."""
    thin: list[ThinStructure] = []
    stems: list[tuple[int, plants.Tube, tuple[int, int, int, int]]] = []
    next_id = 1
    kind_of_id = ["background"]
    h, w = cv.depth_mm.shape
    for _, kind, g in sorted(items, key=lambda it: -it[0]):   # far to near
        oid = next_id
        next_id += 1
        kind_of_id.append(kind)
        if kind in ("stem", "thin"):
            uv = project_points(g.axis_mm, intr)
            if np.all(np.isfinite(uv)):
                pad = 4 + int(2 * g.radius_mm * intr.fx_px / g.axis_mm[:, 2].min())
                c0 = int(np.clip(np.floor(uv[:, 0].min()) - pad, 0, w))
                c1 = int(np.clip(np.ceil(uv[:, 0].max()) + pad, 0, w))
                r0 = int(np.clip(np.floor(uv[:, 1].min()) - pad, 0, h))
                r1 = int(np.clip(np.ceil(uv[:, 1].max()) + pad, 0, h))
                width_px = 2 * g.radius_mm * intr.fx_px / float(g.axis_mm[:, 2].mean())
                thin.append(ThinStructure(oid, (r0, r1, c0, c1), cv.depth_mm[r0:r1, c0:c1].copy(), width_px))
                if kind == "stem":
                    stems.append((oid, g, (r0, r1, c0, c1)))
            draw_tube(cv, g.axis_mm, g.radius_mm, g.bgr, oid)
        elif kind == "tube":
            draw_tube(cv, g.axis_mm, g.radius_mm, g.bgr, oid)
        elif kind == "fruit":
            draw_sphere(cv, g.centre_mm, g.radius_mm, g.bgr, oid, light_dir)
        else:
            draw_polygon(cv, g.poly_mm, g.bgr, oid, g.vein_bgr)
    return thin, stems, kind_of_id


def _photometry(bgr_raw: np.ndarray, depth_true: np.ndarray, light: Lighting, opts: SceneOptions,
                rng: np.random.Generator, rr, noise_rng: np.random.Generator, noise_seed: int | None):
    """The colour image as the camera sees it: lighting, optics and sensor noise; (bgr, light, fx)."""
    fx = None
    if not opts.photometry:
        bgr = bgr_raw
    elif rr is not None:
        light, fx = relight(light, rr, light_kind=opts.light, cast=opts.colour_cast,
                            exposure_range=opts.exposure_range, optics=opts.optics)
        quiet = replace(light, noise_sigma=0.0, jpeg_quality=100)
        lit = camera_effects(apply_lighting(bgr_raw, depth_true, quiet, rng, fast=True), depth_true, fx, rr)
        bgr = _sensor_noise(lit, light, noise_rng)
    elif noise_seed is None:
        bgr = apply_lighting(bgr_raw, depth_true, light, rng)
    else:
        quiet = replace(light, noise_sigma=0.0, jpeg_quality=100)
        bgr = _sensor_noise(apply_lighting(bgr_raw, depth_true, quiet, rng), light, noise_rng)
    return bgr, light, fx


def _depth(depth_true, ids, thin, opts: SceneOptions, rng: np.random.Generator, seed: int,
           noise_seed: int | None) -> np.ndarray:
    """The sensor's depth: the base model from ``rng``, the further D455 artefacts from a generator of their own."""
    extra = np.random.default_rng([int(seed), 0xDE] + ([] if noise_seed is None else [int(noise_seed)]))
    return apply_depth_model(depth_true, ids, thin, opts.depth_model(), rng, extra)


def _matched_depth(bgr: np.ndarray, depth_true: np.ndarray, opts: SceneOptions, seed: int,
                   noise_seed: int | None) -> np.ndarray:
    """The sensor's depth matched from an infrared pair (:mod:`edge.sim.stereo`), in the depth model's range.

    It takes the place of the depth model's result, which is still drawn first, so
    that the colour image and every other draw stay the scene's own. The projector's
    pattern and the sensors' noise level are the scene's; with ``noise_seed`` (a frame
    of a sequence) the images' noise is the frame's own.
    """
    rng = np.random.default_rng([int(seed), 0x57E])
    frame_rng = None if noise_seed is None else np.random.default_rng([int(seed), 0x57E, int(noise_seed)])
    return as_stream(stereo.matched_depth(bgr, depth_true, opts.intrinsics.fx_px, rng, noise_rng=frame_rng),
                     opts.depth_model())


def _row_behind_depth(seed: int, z0: float) -> tuple[np.random.Generator, float]:
    """The row behind's own generator (no other factor's draws move) and its depth, drawn first from it."""
    rng = np.random.default_rng([int(seed), 0xB0])
    return rng, z0 + float(rng.uniform(*ROW_BEHIND_MM))


def _randomised_items(items, opts: SceneOptions, rr: np.random.Generator, z0: float, half_h: float,
                      behind: tuple[np.random.Generator, float] | None):
    """The scene's objects with the content factors of ``opts`` applied (edge.sim.randomise)."""
    if opts.stem_colour or opts.stem_radius_mm:
        items = randomise.restyle_trusses(items, rr, colour=opts.stem_colour, radius_mm=opts.stem_radius_mm)
    if opts.distractors:
        items = items + randomise.distractors(rr, z0, half_h)
    if behind is not None:
        items = items + randomise.row_behind(behind[0], behind[1], z0, half_h)
    if opts.camera_roll_deg:
        items = randomise.rolled(items, float(np.deg2rad(rr.uniform(-1, 1) * opts.camera_roll_deg)))
    if opts.camera_pitch_deg:   # after the other content factors, so their draws stay as they were
        items = randomise.pitched(items, float(np.deg2rad(rr.uniform(-1, 1) * opts.camera_pitch_deg)), z0)
    return items


def _randomised_background(cv: Canvas, opts: SceneOptions, rr: np.random.Generator) -> None:
    if opts.background == "random":
        family = [None, *randomise.BACKGROUNDS][int(rr.integers(0, len(randomise.BACKGROUNDS) + 1))]
    elif isinstance(opts.background, tuple):
        family = opts.background[int(rr.integers(0, len(opts.background)))]
    else:
        family = opts.background
    if family is not None:
        randomise.recolour_background(cv, family, rr)

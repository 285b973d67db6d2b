"""What a D455 makes of the true depth: the sensor's artefacts, each switchable.

The D455 is an active stereo camera (baseline 95 mm). Its error model, used here:

* **Noise that grows with z squared**: RMS error = z^2 * s / (f * B) for subpixel
  disparity error s (about 0.08 px), focal length f in px and baseline B in mm.
* **Invalid (0)** nearer than min-Z and beyond the maximum range, and where no
  surface returns anything (open sky above the greenhouse).
* **Flying pixels**: at depth edges, stereo matching blends foreground and
  background, giving points between the two surfaces.
* **Thin structures** a few pixels wide are often not matched at all: the depth
  there is a hole, or the disparity of the background behind them is read through.
  This is the failure the paper's secondary extraction (section 2.3.7, Table 5)
  corrects.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from edge.sim import d455


@dataclass(frozen=True)
class DepthModel:
    noise: bool = True
    subpixel_px: float = 0.08
    baseline_mm: float = 95.0
    focal_px: float = 640.0
    min_z_mm: float = 380.0   # D455 min-Z at 848x480 depth, the stream aligned to colour
    max_z_mm: float = 6000.0
    flying_pixels: bool = True
    flying_fraction: float = 0.35
    flying_edge_mm: float = 40.0
    thin_structures: bool = True
    thin_width_px: float = 6.0  # structures narrower than this may be lost
    # Beyond the base model (edge.sim.d455), all off so the default scenes stay as they were.
    correlated_noise: bool = False   # the noise smooth over the matching window, not white
    stereo_occlusion: bool = False   # invalid bands left of near objects (95 mm baseline)
    edge_fattening: bool = False     # near surfaces grow a few pixels into the background
    thin_patches: bool = False       # thin structures lose depth in stretches, not pixel by pixel
    thin_loss_probability: float | None = None   # fixed chance a thin structure is hit; None: by width
    misregister_px: int = 0          # depth shifted against colour by up to this many pixels each way

    def sigma_mm(self, z_mm: np.ndarray | float) -> np.ndarray | float:
        """RMS depth error at z, in mm."""
        return np.asarray(z_mm) ** 2 * self.subpixel_px / (self.focal_px * self.baseline_mm)


@dataclass(frozen=True)
class ThinStructure:
    """One thin object: its id, and the depth behind it captured just before it was drawn.

    ``behind_mm`` is the depth patch under ``window`` (row0, row1, col0, col1) at that
    moment; the object's visible pixels are found at the end from the id image.
    """

    obj_id: int
    window: tuple[int, int, int, int]
    behind_mm: np.ndarray
    width_px: float


def apply_depth_model(true_mm: np.ndarray, ids: np.ndarray, thin: list[ThinStructure],
                      model: DepthModel, rng: np.random.Generator,
                      extra_rng: np.random.Generator | None = None) -> np.ndarray:
    """Turn true depth (float32 mm, 0 = nothing) into a D455-like uint16 depth image.

    The base artefacts draw from ``rng`` exactly as they always have; the further ones
    (:mod:`edge.sim.d455`), when on, act on the base model's result and draw from
    ``extra_rng`` (``rng`` when it is None), so switching one on changes nothing else
    in the scene.
    """
    z = true_mm.copy()
    if model.thin_structures:
        for t in thin:
            _lose_thin(z, ids, t, model, rng)
    if model.flying_pixels:
        _flying(z, model, rng)
    if model.noise:
        from edge.sim.photometry import bank_crop

        h, w = z.shape
        unit = bank_crop(rng, h, w, 1).astype(np.float32)
        unit -= 128.0
        unit *= np.float32(model.subpixel_px / (model.focal_px * model.baseline_mm) / 16.0)
        unit *= z
        unit *= z
        z += unit
    if _has_extras(model):
        _out_of_range(z, model)
        _extras(z, true_mm, ids, thin, model, rng if extra_rng is None else extra_rng)
    return as_stream(z, model)


def as_stream(z: np.ndarray, model: DepthModel) -> np.ndarray:
    """Depth in mm (float32, changed in place) as the camera streams it: uint16 mm, 0 outside its range.

    Examples
    --------
    >>> as_stream(np.array([300.0, 600.4, 7000.0], np.float32), DepthModel()).tolist()
    [0, 600, 0]
    """
    _out_of_range(z, model)
    np.round(z, out=z)
    return np.clip(z, 0, 65535, out=z).astype(np.uint16)


def _out_of_range(z: np.ndarray, model: DepthModel) -> None:
    """Zero, in place, what lies nearer than min-Z or beyond the range."""
    np.copyto(z, np.float32(0.0), where=(z < model.min_z_mm) | (z > model.max_z_mm))


def _has_extras(model: DepthModel) -> bool:
    return bool(model.correlated_noise or model.stereo_occlusion or model.edge_fattening
                or model.thin_patches or model.thin_loss_probability is not None or model.misregister_px)


def _extras(z: np.ndarray, true_mm: np.ndarray, ids: np.ndarray, thin: list[ThinStructure],
            model: DepthModel, rng: np.random.Generator) -> None:
    """The further D455 artefacts, on top of the base model's depth, in place."""
    if model.thin_patches or model.thin_loss_probability is not None:
        field = d455.patch_field(rng, z.shape) if model.thin_patches else None
        for t in thin:
            _lose_more(z, ids, t, model, rng, field)
    if model.edge_fattening:
        d455.edge_fattening(z, rng)
    if model.stereo_occlusion:
        d455.stereo_occlusion(z, true_mm, model.focal_px, model.baseline_mm)
    if model.correlated_noise:
        d455.correlated_noise(z, model.subpixel_px / (model.focal_px * model.baseline_mm), rng)
    if model.misregister_px:
        # Last, so that switching it on leaves every other artefact's draws as they were.
        d455.misregister(z, rng, model.misregister_px)


def _lose_more(z: np.ndarray, ids: np.ndarray, t: ThinStructure, model: DepthModel,
               rng: np.random.Generator, field: np.ndarray | None) -> None:
    """A thin structure's further loss: at a fixed chance, and in stretches when ``field`` is given."""
    p = model.thin_loss_probability
    if p is None:
        p = 0.15 + 0.8 * float(np.clip((model.thin_width_px - t.width_px) / model.thin_width_px, 0.0, 1.0))
    if rng.random() >= p:
        return
    r0, r1, c0, c1 = t.window
    rows, cols = np.nonzero(ids[r0:r1, c0:c1] == t.obj_id)
    if rows.size == 0:
        return
    frac = rng.uniform(0.4, 1.0)
    patch = z[r0:r1, c0:c1]
    if field is not None:
        _lose_in_patches(patch, t, rows, cols, field[r0:r1, c0:c1], frac, rng)
        return
    hit = rng.random(rows.size) < frac
    patch[rows[hit], cols[hit]] = np.where(rng.random() < 0.5, np.float32(0.0), t.behind_mm[rows[hit], cols[hit]])


def _lose_thin(z: np.ndarray, ids: np.ndarray, t: ThinStructure, model: DepthModel,
               rng: np.random.Generator) -> None:
    # How likely the object is lost grows as it gets thinner than the matcher's window.
    p_lost = float(np.clip((model.thin_width_px - t.width_px) / model.thin_width_px, 0.0, 1.0))
    p_lost = 0.15 + 0.8 * p_lost
    if rng.random() > p_lost:
        return
    r0, r1, c0, c1 = t.window
    rows, cols = np.nonzero(ids[r0:r1, c0:c1] == t.obj_id)
    if rows.size == 0:
        return
    frac = rng.uniform(0.4, 1.0)            # share of the object's pixels affected
    hit = rng.random(rows.size) < frac
    r, c = rows[hit], cols[hit]
    patch = z[r0:r1, c0:c1]
    if rng.random() < 0.5:
        patch[r, c] = 0.0                    # a hole
    else:
        patch[r, c] = t.behind_mm[r, c]      # the background read through


def _lose_in_patches(patch: np.ndarray, t: ThinStructure, rows: np.ndarray, cols: np.ndarray,
                     field: np.ndarray, frac: float, rng: np.random.Generator) -> None:
    """Lose about ``frac`` of the object's pixels in stretches: holes in some, see-through in others."""
    f = field[rows, cols]
    hit = f < np.quantile(f, frac) if f.size > 1 else np.ones(f.size, bool)
    # A second field value splits the lost stretches into holes and background read through.
    through = ((f * 7.0) % 1.0) < rng.uniform(0.2, 0.8)
    r, c = rows[hit], cols[hit]
    patch[r, c] = np.where(through[hit], t.behind_mm[r, c], np.float32(0.0))


def _flying(z: np.ndarray, model: DepthModel, rng: np.random.Generator) -> None:
    k = np.ones((3, 3), np.uint8)
    valid = z > 0
    zmax = cv2.dilate(z, k)
    big = np.where(valid, z, np.float32(1e9))
    zmin = cv2.erode(big, k)
    edge = valid & (zmax - zmin > model.flying_edge_mm) & (zmin < 1e8)
    # Flat indices, in the row-major order np.nonzero gives, at a tenth of its time.
    at = np.flatnonzero(edge)
    if at.size == 0:
        return
    at = at[rng.random(at.size) < model.flying_fraction]
    t = rng.random(at.size).astype(np.float32)
    lo, hi = np.take(zmin, at), np.take(zmax, at)
    np.put(z, at, lo + t * (hi - lo))

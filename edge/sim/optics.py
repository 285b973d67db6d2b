"""Randomised light and camera: casts, exposure, hard sun, backlight glare, blur, chroma noise.

:func:`relight` widens the :class:`~edge.sim.photometry.Lighting` that the scene
drew (the scene's own draws are untouched, so the plants stay where they were);
:func:`camera_effects` then acts on the lit image before the sensor's noise and
JPEG step, in the order light meets them: hard shadows and glare in the scene,
then the lens (defocus), the motion of the arm, and the colour sensor's chroma
noise. Every choice is drawn from the generator passed in.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import cv2
import numpy as np

from edge.sim.photometry import Lighting, smooth_upsample

#: White-balance gains (B, G, R) of grow lights the camera's auto white balance
#: only half corrects: high-pressure sodium is orange, red-blue LED magenta.
CASTS = {"hps": (0.55, 0.85, 1.35), "led": (1.3, 0.62, 1.3)}
LIGHTS = ("overcast", "sun", "hard_sun", "backlit")


@dataclass(frozen=True)
class Effects:
    """What :func:`camera_effects` does to one image (recorded in the scene)."""

    light: str = "as drawn"
    cast: str | None = None
    glare: float = 0.0            # veiling glare, grey levels added
    hard_shadows: bool = False
    defocus_px: float = 0.0       # disc radius
    motion_px: float = 0.0        # streak length
    chroma_sigma: float = 0.0     # grey levels of the low-frequency colour noise


def relight(light: Lighting, rng: np.random.Generator, *, light_kind: str | None, cast: str | None,
            exposure_range: tuple[float, float] | None, optics: bool) -> tuple[Lighting, Effects]:
    """A wider lighting than the base model draws, and the camera effects to apply with it.

    ``light_kind`` is one of :data:`LIGHTS`, "random", a tuple of them to draw from
    evenly (a training set that holds one out), or None (as drawn); ``cast`` a key of
    :data:`CASTS`, "random" (none, HPS or LED), a tuple of keys and None, or None; ``exposure_range``
    the gain's range (under- and over-exposure) or None (as drawn); ``optics``
    draws defocus, motion blur, chroma noise and a JPEG quality down to 35.
    """
    if isinstance(light_kind, tuple):
        light_kind = light_kind[int(rng.integers(0, len(light_kind)))]
    kind = str(rng.choice(LIGHTS, p=[0.3, 0.3, 0.2, 0.2])) if light_kind == "random" else light_kind
    if kind is not None and kind not in LIGHTS:
        raise ValueError(f"light must be one of {LIGHTS}, 'random' or None, got {light_kind!r}")
    if isinstance(cast, tuple):
        cast = cast[int(rng.integers(0, len(cast)))]
    elif cast == "random":
        cast = [None, "hps", "led"][int(rng.choice(3, p=[0.6, 0.2, 0.2]))]
    if cast is not None and cast not in CASTS:
        raise ValueError(f"colour cast must be one of {sorted(CASTS)}, 'random' or None, got {cast!r}")
    fx = Effects(light=kind or "as drawn", cast=cast)
    if kind is not None:
        light = replace(light, sunny=kind != "overcast", backlight=kind == "backlit")
        fx = replace(fx, hard_shadows=kind == "hard_sun",
                     glare=float(rng.uniform(15, 60)) if kind == "backlit" else 0.0)
    if cast is not None:
        gains = np.asarray(CASTS[cast]) * rng.uniform(0.93, 1.07, 3)
        light = replace(light, wb_gain_bgr=tuple(float(g) for g in gains))
    if exposure_range is not None:
        light = replace(light, exposure=float(rng.uniform(*exposure_range)))
    if optics:
        fx = replace(fx, defocus_px=float(rng.choice([0.0, 0.0, 1.5, 2.5])),
                     motion_px=float(rng.choice([0.0, 0.0, 0.0, 4.0, 8.0])),
                     chroma_sigma=float(rng.uniform(0.0, 6.0)))
        light = replace(light, jpeg_quality=int(rng.integers(35, 96)))
    return light, fx


def camera_effects(bgr: np.ndarray, depth_true_mm: np.ndarray, fx: Effects, rng: np.random.Generator) -> np.ndarray:
    """Apply ``fx`` to a lit uint8 BGR image; returns a new image."""
    out = bgr
    if fx.hard_shadows:
        out = _hard_shadows(out, rng)
    if fx.glare > 0:
        out = _glare(out, depth_true_mm, fx.glare)
    if fx.defocus_px > 0:
        r = int(np.ceil(fx.defocus_px))
        k = np.zeros((2 * r + 1, 2 * r + 1), np.float32)
        cv2.circle(k, (r, r), r, 1.0, -1)
        out = _filter_u8(out, k / k.sum())
    if fx.motion_px > 0:
        out = _motion_blur(out, fx.motion_px, float(rng.uniform(0, np.pi)))
    if fx.chroma_sigma > 0:
        out = _chroma_noise(out, fx.chroma_sigma, rng)
    return out


def _chroma_noise(bgr: np.ndarray, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Low-frequency noise in the colour (Cr, Cb) only, luma untouched, added in BGR.

    Drawn on a grid of a quarter of the image's side and upsampled, as YCrCb noise
    whose BGR effect is the inverse of OpenCV's YCrCb transform (B = 1.773 Cb,
    R = 1.403 Cr, G = -0.714 Cr - 0.344 Cb), so the image is never converted.
    """
    h, w = bgr.shape[:2]
    ycc = rng.standard_normal((h // 4, w // 4, 3)).astype(np.float32) * np.float32(sigma)
    cr, cb = ycc[..., 1], ycc[..., 2]   # the luma draw is not used: luma keeps its own noise
    delta = np.stack([1.773 * cb, -0.714 * cr - 0.344 * cb, 1.403 * cr], axis=-1).astype(np.float32)
    delta = cv2.resize(delta, (w, h), interpolation=cv2.INTER_LINEAR)
    return cv2.add(bgr, delta, dtype=cv2.CV_8U)


def _hard_shadows(bgr: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Sharp-edged patches of sun and shade: the canopy's shadows in direct sun.

    The gain (0.45 in shade, 1.25 in sun, blurred over 1.5 px at the edges) is held
    in hundredths in uint8, so every full-size step runs in uint8.
    """
    h, w = bgr.shape[:2]
    field = smooth_upsample(rng.random((12, 20)).astype(np.float32), (w, h))
    shade = np.where(field < rng.uniform(0.35, 0.6), np.uint8(45), np.uint8(125))
    shade = cv2.GaussianBlur(shade, (0, 0), 1.5)
    return cv2.multiply(bgr, cv2.cvtColor(shade, cv2.COLOR_GRAY2BGR), scale=0.01)


def _glare(bgr: np.ndarray, depth_true_mm: np.ndarray, veil: float) -> np.ndarray:
    """Veiling glare and bloom around the bright sky, as when the camera faces the sun.

    The bloom is smooth, so it is made at an eighth of the image's side, rounded to
    grey levels there and upsampled in uint8.
    """
    h, w = bgr.shape[:2]
    small = cv2.resize(bgr, (w // 8, h // 8), interpolation=cv2.INTER_AREA).astype(np.float32)
    bright = np.clip(small - 180.0, 0.0, None)
    bloom = cv2.GaussianBlur(bright, (0, 0), 6.0) * 1.5 + np.float32(veil)
    bloom = cv2.resize(cv2.convertScaleAbs(bloom), (w, h), interpolation=cv2.INTER_LINEAR)
    return cv2.add(bgr, bloom)


def _motion_blur(bgr: np.ndarray, length_px: float, angle_rad: float) -> np.ndarray:
    n = int(np.ceil(length_px)) | 1
    k = np.zeros((n, n), np.float32)
    c = n // 2
    dx, dy = np.cos(angle_rad) * c, np.sin(angle_rad) * c
    cv2.line(k, (int(round(c - dx)), int(round(c - dy))), (int(round(c + dx)), int(round(c + dy))), 1.0, 1)
    return _filter_u8(bgr, k / k.sum())


def _filter_u8(bgr: np.ndarray, kernel: np.ndarray) -> np.ndarray:
    """``cv2.filter2D`` of a uint8 image through float32, about twice as fast as in uint8.

    OpenCV's uint8 path for kernels of 5x5 and more is slower than converting,
    filtering in float32 (vectorised) and converting back; results agree to one
    grey level (rounding).
    """
    return cv2.convertScaleAbs(cv2.filter2D(bgr.astype(np.float32), -1, kernel))

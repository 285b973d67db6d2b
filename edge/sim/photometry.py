"""What the colour sensor makes of the rendered scene: light, exposure, noise, JPEG.

Applied after rendering, in this order (the order light passes through a camera):
illumination (sun or cloud, front or back light, soft shadows), exposure, white
balance, optical blur, sensor noise, JPEG compression. All in place on uint8 BGR.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class Lighting:
    sunny: bool
    backlight: bool
    exposure: float                 # global gain
    wb_gain_bgr: tuple[float, float, float]
    blur_sigma_px: float            # 0 = sharp
    noise_sigma: float              # grey levels
    jpeg_quality: int               # 100 = no compression step


def sample_lighting(rng: np.random.Generator, *, enabled: bool = True) -> Lighting:
    if not enabled:
        return Lighting(False, False, 1.0, (1.0, 1.0, 1.0), 0.0, 0.0, 100)
    sunny = bool(rng.random() < 0.52)          # paper: 5320 sunny / 4860 cloudy
    backlight = bool(rng.random() < 0.25)      # paper: 2540 backlit of 10180
    exposure = float(rng.uniform(0.75, 1.3) * (0.8 if backlight else 1.0))
    wb = tuple(float(g) for g in rng.uniform(0.88, 1.12, 3))
    blur = float(rng.choice([0.0, 0.0, 0.6, 1.0, 1.5]))
    noise = float(rng.uniform(1.0, 5.0))
    q = int(rng.integers(60, 96))
    return Lighting(sunny, backlight, exposure, wb, blur, noise, q)


_NOISE_BANK: dict[tuple[int, int], np.ndarray] = {}
_BANK_PAD = 64
_BANK_STD = 16.0


def noise_bank(h: int, w: int, channels: int) -> np.ndarray:
    """A fixed field of Gaussian noise, uint8 centred on 128 with std 16, drawn once.

    Drawing 2.7 M normals per frame would cost more than rendering the scene; a
    random crop of a fixed bank is as good a sensor noise and deterministic by seed.
    """
    key = (h, w, channels)
    if key not in _NOISE_BANK:
        g = np.random.default_rng(12345).standard_normal((h + _BANK_PAD, w + _BANK_PAD, channels))
        _NOISE_BANK[key] = np.clip(128 + _BANK_STD * g, 0, 255).astype(np.uint8).squeeze()
    return _NOISE_BANK[key]


def bank_crop(rng: np.random.Generator, h: int, w: int, channels: int) -> np.ndarray:
    bank = noise_bank(h, w, channels)
    r, c = (int(v) for v in rng.integers(0, _BANK_PAD, 2))
    return bank[r:r + h, c:c + w]


def smooth_upsample(small: np.ndarray, size_wh: tuple[int, int]) -> np.ndarray:
    """A small random field upsampled smoothly to ``size_wh``: bicubic to a quarter, then bilinear.

    OpenCV's bicubic resize from a grid of a few cells to a full frame costs several
    times the bilinear; past a quarter of the frame's side bilinear is as smooth to
    the eye. The default scenes' own lighting field keeps its one bicubic step.
    """
    w, h = size_wh
    quarter = cv2.resize(small, (max(w // 4, 1), max(h // 4, 1)), interpolation=cv2.INTER_CUBIC)
    return cv2.resize(quarter, (w, h), interpolation=cv2.INTER_LINEAR)


def apply_lighting(bgr: np.ndarray, depth_true_mm: np.ndarray, light: Lighting,
                   rng: np.random.Generator, *, fast: bool = False) -> np.ndarray:
    """``bgr`` as the colour sensor records it under ``light``; a new uint8 image.

    ``fast`` (the randomised scenes) upsamples the illumination field with
    :func:`smooth_upsample` and applies the gain in 64ths in uint8; the default,
    every scene with randomisation off, keeps the float steps whose bytes are pinned.
    Both draw the same numbers from ``rng``.
    """
    h, w = bgr.shape[:2]
    # Low-frequency illumination field: sun gives contrasty patches of light and
    # shade through the canopy, cloud a flat, dimmer light.
    small = rng.random((9, 16)).astype(np.float32)
    small = (0.65 + 0.7 * small) if light.sunny else (0.85 + 0.2 * small)
    field = smooth_upsample(small, (w, h)) if fast else cv2.resize(small, (w, h), interpolation=cv2.INTER_CUBIC)
    if light.backlight:
        # Against the light, the plants are in their own shadow and the glass glows.
        near = (depth_true_mm > 0) & (depth_true_mm < 1500)
        field = np.where(near, field * np.float32(0.55), np.float32(1.6))
    gain = np.asarray(light.wb_gain_bgr, np.float32) * light.exposure
    if fast:
        # Gains past 255/64 (about 4) saturate, far beyond any light drawn here.
        field3 = cv2.merge([cv2.convertScaleAbs(field, alpha=64.0 * float(g)) for g in gain])
        out = cv2.multiply(bgr, field3, scale=1.0 / 64.0)
    else:
        field3 = cv2.merge([field * gain[0], field * gain[1], field * gain[2]])
        out = cv2.multiply(bgr, field3, dtype=cv2.CV_8U)
    if light.blur_sigma_px > 0:
        cv2.GaussianBlur(out, (0, 0), light.blur_sigma_px, dst=out)
    if light.noise_sigma > 0:
        a = light.noise_sigma / _BANK_STD
        out = cv2.addWeighted(out, 1.0, bank_crop(rng, h, w, 3), a, -128.0 * a)
    if light.jpeg_quality < 100:
        ok, buf = cv2.imencode(".jpg", out, [cv2.IMWRITE_JPEG_QUALITY, light.jpeg_quality])
        if ok:
            out = cv2.imdecode(buf, cv2.IMREAD_COLOR)
    return out

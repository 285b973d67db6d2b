"""Grey-world colour balance of the detector's input: the same in training and at run time.

A colour cast (sodium top light, LED interlighting, a camera whose white balance
differs from the training images') multiplies each channel by its own gain. A
detector that has only seen the training set's balance then misses stems it finds
in neutral light. The grey-world balance divides the cast out and puts a reference
balance back: each channel is scaled so that the frame's channel means stand in the
reference's ratio (``target_bgr``, mean 1), keeping the frame's overall brightness.
Every gain stays within ``1 / MAX_GAIN`` and ``MAX_GAIN``, so that a frame filled by
one colour (a close fruit, the sky) is not pushed far.

The reference is written into the model card's ``normalisation``
(``grey_world(B:G:R),x/255``), so a model trained with it is run with it. A model
trained on plain frames (``x/255``, the paper's way) can be run with it too
(``detector.colour_balance: grey_world``, :data:`SIM_BALANCE_BGR`).
"""

from __future__ import annotations

import re

import cv2
import numpy as np

#: The card's ``normalisation`` of a model trained on plain frames.
PLAIN = "x/255"
#: Mean channel balance (B:G:R, mean 1) of 60 default ``edge.sim`` scenes from seed
#: 700000: the balance the shipped detectors were trained on; ``mean_balance`` measures it.
SIM_BALANCE_BGR = (0.835, 1.234, 0.931)
#: No channel is scaled by more than this, or by less than its inverse.
MAX_GAIN = 2.5
_GREY_WORLD = re.compile(r"grey_world\(([0-9.]+):([0-9.]+):([0-9.]+)\),x/255")


def grey_world_name(target_bgr=SIM_BALANCE_BGR) -> str:
    """The card's ``normalisation`` for a grey-world balance to ``target_bgr``.

    >>> grey_world_name((0.835, 1.234, 0.931))
    'grey_world(0.835:1.234:0.931),x/255'
    """
    return "grey_world({:.3f}:{:.3f}:{:.3f}),x/255".format(*_check_target(target_bgr))


def normalisation_name(target_bgr) -> str:
    """The card's ``normalisation`` of frames balanced to ``target_bgr``; None: plain ``x/255``."""
    return PLAIN if target_bgr is None else grey_world_name(target_bgr)


def model_normalisation(model_yaml: dict, *, source: object = "the model") -> str:
    """The ``normalisation`` a detection model's YAML dict records (``model train`` writes it).

    Raises
    ------
    ValueError
        One this code does not implement.

    >>> model_normalisation({}), model_normalisation({"normalisation": NORMALISATIONS["grey_world"]})
    ('x/255', 'grey_world(0.835:1.234:0.931),x/255')
    """
    name = model_yaml.get("normalisation", PLAIN)
    balance_target(name, source=source)
    return name


def balance_target(normalisation: str, *, source: object = "the model card") -> tuple[float, float, float] | None:
    """The grey-world target a card's ``normalisation`` names; None for plain ``x/255``.

    Raises
    ------
    ValueError
        A normalisation this code does not implement.

    >>> balance_target("x/255") is None
    True
    >>> balance_target("grey_world(0.835:1.234:0.931),x/255")
    (0.835, 1.234, 0.931)
    """
    if normalisation == PLAIN:
        return None
    m = _GREY_WORLD.fullmatch(normalisation)
    if m is None:
        raise ValueError(f"{source} asks for normalisation {normalisation!r}; this runtime implements "
                         f"{PLAIN!r} and 'grey_world(B:G:R),x/255'")
    return _check_target(tuple(float(g) for g in m.groups()))


def _check_target(target_bgr) -> tuple[float, float, float]:
    t = tuple(float(x) for x in target_bgr)
    if len(t) != 3 or not all(np.isfinite(t)) or min(t) <= 0.0 or abs(sum(t) / 3.0 - 1.0) > 0.01:
        raise ValueError(f"a grey-world target is three positive channel ratios of mean 1, got {target_bgr!r}")
    return t


#: ``model train --colour-balance`` names, as the card's ``normalisation``.
NORMALISATIONS = {"none": PLAIN, "grey_world": grey_world_name(SIM_BALANCE_BGR)}


def grey_world_gains(bgr: np.ndarray, target_bgr=SIM_BALANCE_BGR) -> np.ndarray:
    """Per-channel gains (B, G, R) that give the frame ``target_bgr``'s channel ratios.

    Parameters
    ----------
    bgr : ndarray, shape (H, W, 3), uint8
    target_bgr : three floats of mean 1

    Returns
    -------
    ndarray, shape (3,), float32
        Within ``[1 / MAX_GAIN, MAX_GAIN]``; all ones for a black frame.

    >>> img = np.zeros((2, 2, 3), np.uint8); img[..., 0], img[..., 1], img[..., 2] = 50, 100, 150
    >>> [round(g, 3) for g in grey_world_gains(img, (1.0, 1.0, 1.0)).tolist()]
    [2.0, 1.0, 0.667]
    """
    # sumElems, not cv2.mean: the same sums, several times faster.
    means = np.asarray(cv2.sumElems(bgr)[:3], np.float64) / max(1, bgr.shape[0] * bgr.shape[1])
    if means.max() <= 0.0:
        return np.ones(3, np.float32)
    gains = np.asarray(target_bgr, np.float64) * means.mean() / np.maximum(means, 1e-6)
    return np.clip(gains, 1.0 / MAX_GAIN, MAX_GAIN).astype(np.float32)


def grey_world(bgr: np.ndarray, target_bgr=SIM_BALANCE_BGR) -> np.ndarray:
    """The frame with :func:`grey_world_gains` applied, uint8 (what training sees).

    >>> img = np.zeros((2, 2, 3), np.uint8); img[..., 0], img[..., 1], img[..., 2] = 50, 100, 150
    >>> grey_world(img, (1.0, 1.0, 1.0))[0, 0].tolist()
    [100, 100, 100]
    """
    gains = grey_world_gains(bgr, target_bgr)
    return cv2.multiply(bgr, (*gains.tolist(), 0.0), dtype=cv2.CV_8U)  # a tuple: an OpenCV scalar


def mean_balance(frames) -> tuple[float, float, float]:
    """The mean channel ratio (B:G:R, mean 1) of BGR frames: how :data:`SIM_BALANCE_BGR` is measured.

    >>> img = np.zeros((2, 2, 3), np.uint8); img[..., 0], img[..., 1], img[..., 2] = 50, 100, 150
    >>> mean_balance([img])
    (0.5, 1.0, 1.5)
    """
    means = np.mean([cv2.mean(f)[:3] for f in frames], axis=0)
    return tuple(round(float(m), 3) for m in means / means.mean())

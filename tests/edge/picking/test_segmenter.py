"""The segmenters behind the picking path's step 2: what they hand the debug figures."""

from __future__ import annotations

import numpy as np
import pytest

from edge.config import parse_config
from edge.picking.learned import PATCH_PX
from edge.picking.roi import crop_roi
from edge.picking.segmenter import StemMapSegmenter


class _BandedMap:
    """A stand-in stem map: three vertical bands of probability 0.1, 0.4 and 0.8 over the box."""

    def probabilities(self, patches: np.ndarray) -> np.ndarray:
        prob = np.full((len(patches), PATCH_PX, PATCH_PX), 0.1, np.float32)
        prob[:, :, PATCH_PX // 3:2 * PATCH_PX // 3] = 0.4
        prob[:, :, 2 * PATCH_PX // 3:] = 0.8
        return prob


def _roi():
    rng = np.random.default_rng(0)
    bgr = rng.integers(40, 200, (60, 60, 3), dtype=np.uint8)
    depth = np.full((60, 60), 700, np.uint16)
    return crop_roi(bgr, depth, (15.0, 10.0, 45.0, 50.0), margin_px=4)


@pytest.mark.parametrize("low, middle_level", [
    (0.3, 2),      # the shipped hysteresis: the middle band lies between the two thresholds
    (None, 1),     # no low threshold: the middle band is below the only one
])
def test_stem_map_debug_labels_show_both_thresholds(low, middle_level):
    picking = parse_config({"picking": {"stem_map_low_threshold": low}}).picking
    seg = StemMapSegmenter(picking)
    seg.model = _BandedMap()
    roi = _roi()
    labels = seg.choose(roi, keep_images=True).labels
    c0, r0, c1, r1 = roi.box
    assert not labels[:r0].any() and not labels[:, :c0].any()          # outside the box: 0
    row = (r0 + r1) // 2
    width = c1 - c0
    left, middle, right = (labels[row, c0 + width * f // 6] for f in (1, 3, 5))
    assert (left, middle, right) == (1, middle_level, 3)

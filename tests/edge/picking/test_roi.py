"""ROI crop (paper section 2.3.4): margin, clipping, bad boxes."""

from __future__ import annotations

import math

import pytest

from edge.picking.roi import centre_row, crop_bounds


@pytest.mark.parametrize("box, margin, expected", [
    ((10.0, 20.0, 30.0, 40.0), 0, (10, 20, 30, 40)),        # integer box, no margin
    ((10.0, 20.0, 30.0, 40.0), 4, (6, 16, 34, 44)),         # margin on every side
    ((10.2, 20.7, 29.1, 39.5), 0, (10, 20, 30, 40)),        # fractional box widened outwards
    ((-5.0, -3.0, 8.0, 9.0), 4, (0, 0, 12, 13)),            # clipped at the top-left corner
    ((90.0, 50.0, 120.0, 70.0), 4, (86, 46, 100, 60)),      # clipped at the bottom-right corner
    ((200.0, 10.0, 210.0, 20.0), 2, (100, 8, 100, 22)),     # entirely right of the image: empty
    ((5.0, 5.0, 5.0, 5.0), 0, (5, 5, 5, 5)),                # zero-size box stays empty
])
def test_crop_bounds(box, margin, expected):
    assert crop_bounds(box, (60, 100), margin_px=margin) == expected


def test_crop_bounds_gives_a_view_of_the_right_pixels():
    import numpy as np
    img = np.arange(60 * 100).reshape(60, 100)
    c0, r0, c1, r1 = crop_bounds((10, 20, 30, 40), img.shape, margin_px=1)
    roi = img[r0:r1, c0:c1]
    assert roi.shape == (22, 22) and roi[0, 0] == img[19, 9] and np.shares_memory(roi, img)


@pytest.mark.parametrize("box, margin, match", [
    ((1.0, 2.0, 3.0), 0, "4 values"),
    ((0.0, 0.0, math.nan, 5.0), 0, "finite"),
    ((0.0, 0.0, math.inf, 5.0), 0, "finite"),
    ((0.0, 0.0, 5.0, 5.0), -1, "margin_px"),
])
def test_crop_bounds_rejects(box, margin, match):
    with pytest.raises(ValueError, match=match):
        crop_bounds(box, (60, 100), margin_px=margin)


def test_centre_row_is_the_middle_of_the_rows_covered():
    # Rows 10..20 (y2 = 21 exclusive): the middle row is 15.
    assert centre_row((0, 10, 5, 21)) == 15.0
    assert centre_row((0, 10, 5, 20)) == 14.5

"""Letterbox and input tensor: the same pixels as ultralytics' LetterBox."""

from __future__ import annotations

import numpy as np
import pytest

from edge.detect.preprocess import InputWriter, letterbox, letterbox_geometry

# (height, width) of source images, each a case the rounding must get right
SHAPES = [
    (720, 1280),   # the D455 colour stream: downscale, pad top and bottom
    (480, 640),    # VGA
    (301, 517),    # odd sides: padding does not split evenly
    (640, 360),    # portrait: pad left and right
    (100, 100),    # square, upscaled
    (320, 320),    # exactly the input size: no resize at all
    (7, 3000),     # very thin: the short side rounds to a few pixels
    (1, 2000),     # one row: kept at least one pixel high
]


def _image(hw, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (*hw, 3), dtype=np.uint8)


@pytest.mark.parametrize("imgsz", [160, 320, 640])
@pytest.mark.parametrize("hw", SHAPES)
def test_letterbox_matches_ultralytics_byte_for_byte(hw, imgsz):
    pytest.importorskip("ultralytics")
    from ultralytics.data.augment import LetterBox

    img = _image(hw)
    ours, _ = letterbox(img, imgsz)
    theirs = LetterBox((imgsz, imgsz), auto=False, center=True, padding_value=114)(image=img)
    assert ours.shape == theirs.shape == (imgsz, imgsz, 3)
    np.testing.assert_array_equal(ours, theirs)


@pytest.mark.parametrize("net_hw", [(480, 800), (160, 320), (320, 160)])
@pytest.mark.parametrize("hw", SHAPES)
def test_rectangular_letterbox_matches_ultralytics_byte_for_byte(hw, net_hw):
    """A rectangular input (the camera's aspect, no padding computed) is ultralytics' LetterBox too."""
    pytest.importorskip("ultralytics")
    from ultralytics.data.augment import LetterBox

    img = _image(hw)
    ours, geo = letterbox(img, net_hw)
    theirs = LetterBox(net_hw, auto=False, center=True, padding_value=114)(image=img)
    assert ours.shape == theirs.shape == (*net_hw, 3) and geo.input_hw == net_hw
    np.testing.assert_array_equal(ours, theirs)


@pytest.mark.parametrize("net", [320, (160, 320)])
@pytest.mark.parametrize("hw", SHAPES)
def test_geometry_matches_ultralytics_scale_boxes(hw, net):
    """Mapping a box through our geometry gives what ultralytics' scale_boxes gives."""
    torch = pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    from ultralytics.utils import ops

    from edge.detect.postprocess import scale_boxes

    geo = letterbox_geometry(hw, net)
    boxes = np.array([[10.5, 20.25, 300.0, 150.0], [0.0, 0.0, 320.0, 160.0], [150, 150, 151, 152]],
                     np.float32)
    ours = scale_boxes(boxes.copy(), geo)
    theirs = ops.scale_boxes(geo.input_hw, torch.from_numpy(boxes.copy()), hw).numpy()
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-4)


def test_geometry_golden_values():
    g = letterbox_geometry((720, 1280), 640)
    assert (g.resized_hw, g.top, g.left) == ((360, 640), 140, 0)
    g = letterbox_geometry((301, 517), 320)   # r = 320/517: 186.3 -> 186 rows, pad 134 = 67 + 67
    assert (g.resized_hw, g.top, g.left) == ((186, 320), 67, 0)
    g = letterbox_geometry((1, 2000), 320)
    assert g.resized_hw == (1, 320)            # never zero rows
    assert g.gain_x == pytest.approx(320 / 2000) and g.gain_y == pytest.approx(1.0)
    g = letterbox_geometry((720, 1280), (480, 800))   # the D455 frame into 800x480: 450 rows, 15 + 15 pad
    assert (g.input_hw, g.resized_hw, g.top, g.left) == ((480, 800), (450, 800), 15, 0)
    with pytest.raises(ValueError, match="positive"):
        letterbox_geometry((720, 1280), (0, 800))


@pytest.mark.parametrize("bad", [
    np.zeros((10, 10), np.uint8),          # no channel axis
    np.zeros((10, 10, 4), np.uint8),       # BGRA
    np.zeros((10, 10, 3), np.float32),     # float image
    np.zeros((0, 10, 3), np.uint8),        # empty
])
def test_letterbox_rejects_bad_images(bad):
    with pytest.raises(ValueError):
        letterbox(bad, 320)


def test_writer_fills_tensor_like_ultralytics_preprocess():
    """RGB, CHW, x/255 of the letterboxed image: ultralytics' predictor preprocessing."""
    pytest.importorskip("ultralytics")
    from ultralytics.data.augment import LetterBox

    tensor = np.zeros((1, 3, 320, 320), np.float32)
    writer = InputWriter(tensor)
    for hw in [(720, 1280), (640, 360), (320, 320)]:
        img = _image(hw, seed=hw[0])
        writer.write(img)
        lb = LetterBox((320, 320), auto=False)(image=img)
        expected = np.ascontiguousarray(lb[..., ::-1].transpose(2, 0, 1)[None]).astype(np.float32) / 255
        np.testing.assert_allclose(tensor, expected, rtol=0, atol=1e-7)


def test_writer_fills_a_rectangular_tensor_like_ultralytics_preprocess():
    pytest.importorskip("ultralytics")
    from ultralytics.data.augment import LetterBox

    tensor = np.zeros((1, 3, 160, 320), np.float32)
    writer = InputWriter(tensor)
    assert writer.input_hw == (160, 320)
    for hw in [(720, 1280), (640, 360)]:
        img = _image(hw, seed=hw[0])
        geo = writer.write(img)
        assert geo.input_hw == (160, 320)
        lb = LetterBox((160, 320), auto=False)(image=img)
        expected = np.ascontiguousarray(lb[..., ::-1].transpose(2, 0, 1)[None]).astype(np.float32) / 255
        np.testing.assert_allclose(tensor, expected, rtol=0, atol=1e-7)


def test_writer_writes_in_place_and_repads_on_size_change():
    tensor = np.full((1, 3, 160, 160), -1.0, np.float32)
    ptr = tensor.ctypes.data
    writer = InputWriter(tensor)
    geo = writer.write(np.zeros((160, 80, 3), np.uint8))      # portrait: pads left/right
    assert writer.tensor is tensor and tensor.ctypes.data == ptr
    assert geo.left == 40 and np.allclose(tensor[..., :40], 114 / 255)
    geo = writer.write(np.full((80, 160, 3), 255, np.uint8))  # landscape: the old image area must be pad now
    assert geo.top == 40 and geo.left == 0
    np.testing.assert_allclose(tensor[0, :, :40], 114 / 255)
    np.testing.assert_allclose(tensor[0, :, 40:120], 1.0)
    np.testing.assert_allclose(tensor[0, :, 120:], 114 / 255)


def test_writer_channel_order_is_rgb():
    tensor = np.zeros((1, 3, 32, 32), np.float32)
    bgr = np.zeros((32, 32, 3), np.uint8)
    bgr[..., 0] = 255  # pure blue
    InputWriter(tensor).write(bgr)
    assert tensor[0, 2].min() == 1.0 and tensor[0, 0].max() == 0.0 and tensor[0, 1].max() == 0.0


def test_writer_accepts_non_contiguous_frames():
    tensor = np.zeros((1, 3, 64, 64), np.float32)
    big = _image((128, 128))
    view = big[::2, ::2]                                     # 64x64, strided: no resize path
    InputWriter(tensor).write(view)
    np.testing.assert_allclose(tensor[0, 0], view[..., 2] / 255, atol=1e-7)


@pytest.mark.parametrize("shape,dtype", [
    ((3, 160, 160), np.float32),     # no batch axis
    ((1, 3, 0, 128), np.float32),    # no rows
    ((1, 160, 160, 3), np.float32),  # NHWC
    ((1, 3, 160, 160), np.float16),  # half
])
def test_writer_rejects_bad_tensors(shape, dtype):
    with pytest.raises(ValueError):
        InputWriter(np.zeros(shape, dtype))

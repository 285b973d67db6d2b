"""Every YAML builds through ultralytics, with the expected layers, shapes and size."""

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("ultralytics")

from ultralytics.nn.modules import SPPF, C2f, Detect  # noqa: E402
from ultralytics.nn.tasks import guess_model_scale, yaml_model_load  # noqa: E402

from tomato_edge_models import ARCHS, arch_yaml  # noqa: E402
from tomato_edge_models.build import build_model, complexity  # noqa: E402
from tomato_edge_models.fastmlca import MLCA, C2f_Faster  # noqa: E402

pytestmark = pytest.mark.train

NC = 1
REG_MAX = 16


@pytest.fixture(scope="module")
def models():
    torch.manual_seed(0)
    return {arch: build_model(arch, nc=NC) for arch in ARCHS}


@pytest.mark.parametrize("arch", list(ARCHS))
def test_scale_comes_from_the_file_name(arch):
    # ultralytics falls back to the first scale, with only a warning, when the name has none.
    d = yaml_model_load(arch_yaml(arch))
    assert guess_model_scale(arch_yaml(arch)) == arch[-1]
    assert list(d["scales"]) == [arch[-1]]


@pytest.mark.parametrize("arch", list(ARCHS))
@pytest.mark.parametrize("imgsz", [160, 320])
def test_forward_shapes(models, arch, imgsz):
    model = models[arch]
    x = torch.zeros(2, 3, imgsz, imgsz)
    cells = [(imgsz // s) ** 2 for s in (8, 16, 32)]
    model.train()
    with torch.no_grad():
        out = model(x)
    # Training output (ultralytics 8.4): raw box bins (4 * reg_max) and class logits per anchor,
    # and the three neck maps the head read, at strides 8, 16, 32.
    assert tuple(out["boxes"].shape) == (2, 4 * REG_MAX, sum(cells))
    assert tuple(out["scores"].shape) == (2, NC, sum(cells))
    assert [tuple(f.shape[2:]) for f in out["feats"]] == [(imgsz // s, imgsz // s) for s in (8, 16, 32)]
    model.eval()
    with torch.no_grad():
        y = model(x)
    pred = y[0] if isinstance(y, (list, tuple)) else y
    assert tuple(pred.shape) == (2, 4 + NC, sum(cells))  # decoded xywh + class scores per anchor
    assert model.stride.tolist() == [8.0, 16.0, 32.0]


@pytest.mark.parametrize("arch", ["fastmlca-n", "fastmlca-s"])
def test_fastmlca_layers(models, arch):
    layers = list(models[arch].model)
    assert not any(type(m) is C2f for m in layers)  # every C2f replaced
    assert sum(isinstance(m, C2f_Faster) for m in layers) == 8
    # one MLCA, right after SPPF (the end of the backbone), with SPPF's channels
    mlca = [i for i, m in enumerate(layers) if isinstance(m, MLCA)]
    assert mlca == [10]
    assert isinstance(layers[9], SPPF)
    assert layers[10].channels == layers[9].cv2.conv.out_channels
    assert isinstance(layers[-1], Detect) and layers[-1].f == [16, 19, 22]


@pytest.mark.parametrize("arch", ["yolov8n", "yolov8s"])
def test_baseline_is_plain_yolov8(models, arch):
    layers = list(models[arch].model)
    assert sum(type(m) is C2f for m in layers) == 8
    assert not any(isinstance(m, (C2f_Faster, MLCA)) for m in layers)


@pytest.mark.parametrize(
    ("arch", "params", "gflops"),
    [
        ("fastmlca-n", 2_305_853, 6.43),  # issue 4: 2.31 M, 6.4 GFLOPs
        ("fastmlca-s", 8_315_197, 21.6),  # issue 4: 8.32 M, 21.6
        ("yolov8n", 3_011_043, 8.19),  # ultralytics: 3.0 M, 8.2 with one class
        ("yolov8s", 11_135_987, 28.6),  # issue 4: 11.1 M, 28.6
    ],
)
def test_size_at_640(models, arch, params, gflops):
    c = complexity(models[arch], 640)
    assert c.params == params
    assert c.gflops == pytest.approx(gflops, abs=0.05)

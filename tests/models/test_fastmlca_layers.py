"""C2f_Faster (FasterNet blocks) and MLCA, layer by layer."""

import io
import math

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("ultralytics")

import torch.nn.functional as F  # noqa: E402
from ultralytics.nn.modules import Bottleneck, C2f  # noqa: E402

from tomato_edge_models.fastmlca import MLCA, C2f_Faster, FasterBlock, PConv, eca_kernel_size  # noqa: E402

pytestmark = pytest.mark.train


@pytest.fixture(autouse=True)
def _seed():
    torch.manual_seed(0)


@pytest.mark.parametrize(
    ("channels", "k"),
    [
        (16, 3),  # t = int(5 / 2) = 2 -> even -> 3
        (64, 3),  # t = int(7 / 2) = 3
        (128, 5),  # t = int(8 / 2) = 4 -> 5
        (256, 5),  # FastMLCA-n after SPPF
        (512, 5),  # FastMLCA-s after SPPF: t = int(10 / 2) = 5
        (1024, 5),  # t = int(11 / 2) = 5
    ],
)
def test_eca_kernel_size(channels, k):
    assert eca_kernel_size(channels) == k
    assert MLCA(channels).conv.kernel_size == (k,)


def test_pconv_touches_a_quarter_of_the_channels():
    m = PConv(16, n_div=4)
    x = torch.randn(2, 16, 8, 8)
    y = m(x)
    assert m.conv.in_channels == m.conv.out_channels == 4
    assert torch.equal(y[:, 4:], x[:, 4:])  # the untouched 3/4 pass through
    assert torch.allclose(y[:, :4], m.conv(x[:, :4]))


def test_faster_block_is_pconv_mlp_residual():
    m = FasterBlock(16).eval()
    conv_bn_act, pw = m.mlp
    assert conv_bn_act.conv.out_channels == 32  # 1x1 Conv-BN-SiLU to 2c
    assert isinstance(conv_bn_act.act, torch.nn.SiLU)
    assert (pw.in_channels, pw.out_channels, pw.bias) == (32, 16, None)  # 1x1 back to c, no BN/act
    x = torch.randn(2, 16, 8, 8)
    expected = x + pw(conv_bn_act(m.spatial_mixing(x)))
    assert torch.allclose(m(x), expected)
    with torch.no_grad():
        pw.weight.zero_()
    assert torch.equal(m(x), x)  # with the last conv at zero only the residual is left


@pytest.mark.parametrize(("c1", "c2", "n"), [(32, 32, 1), (48, 32, 2), (64, 128, 3)])
def test_c2f_faster_shapes_and_blocks(c1, c2, n):
    m = C2f_Faster(c1, c2, n, shortcut=False)
    assert isinstance(m, C2f)  # ultralytics' export and fuse treat it as a C2f
    assert len(m.m) == n and all(isinstance(b, FasterBlock) for b in m.m)
    assert not any(isinstance(b, Bottleneck) for b in m.modules())
    x = torch.randn(2, c1, 16, 16)
    y = m(x)
    assert y.shape == (2, c2, 16, 16)
    m.eval()
    assert torch.allclose(m.forward_split(x), m(x))  # the form ultralytics exports


def _reference_mlca(m: MLCA, x):
    """The MLCA reference forward [Wan23] with its global branch as published.

    It is only correct for a batch of one: with more, the transpose to (C, B, 1) and the
    pooling over it average the global attention across the batch.
    """
    b, c, h, w = x.shape
    s = m.local_size
    local_arv = F.adaptive_avg_pool2d(x, s)
    global_arv = F.adaptive_avg_pool2d(local_arv, 1)
    temp_local = local_arv.view(b, c, -1).transpose(-1, -2).reshape(b, 1, -1)
    temp_global = global_arv.view(b, c, -1).transpose(-1, -2)
    y_local = m.conv_local(temp_local)
    y_global = m.conv(temp_global)
    y_local_t = y_local.reshape(b, s * s, c).transpose(-1, -2).view(b, c, s, s)
    y_global_t = y_global.view(b, -1).transpose(-1, -2).unsqueeze(-1)
    att_local = y_local_t.sigmoid()
    att_global = F.adaptive_avg_pool2d(y_global_t.sigmoid(), [s, s])
    att_all = F.adaptive_avg_pool2d(att_global * (1 - m.local_weight) + att_local * m.local_weight, [h, w])
    return x * att_all


def _randomise(m):
    with torch.no_grad():
        for p in m.parameters():
            p.uniform_(-1.0, 1.0)
    return m


def test_mlca_matches_reference_for_one_image():
    m = _randomise(MLCA(64))
    x = torch.randn(1, 64, 20, 20)  # the P5 map of a 640 input
    assert torch.allclose(m(x), _reference_mlca(m, x), atol=1e-6)


@pytest.mark.parametrize("hw", [(20, 20), (10, 15), (12, 20)])  # 12: a rect batch, adaptive fallback
def test_mlca_never_mixes_the_batch(hw):
    m = _randomise(MLCA(64))
    x = torch.randn(4, 64, *hw) * torch.arange(1, 5).view(4, 1, 1, 1)  # very different images
    batched = m(x)
    one_by_one = torch.cat([m(x[i : i + 1]) for i in range(4)])
    assert torch.allclose(batched, one_by_one, atol=1e-6)


def test_reference_code_does_mix_the_batch():
    # Guards the test above: the published code really does differ for a batch.
    m = _randomise(MLCA(64))
    x = torch.randn(4, 64, 20, 20) * torch.arange(1, 5).view(4, 1, 1, 1)
    one_by_one = torch.cat([_reference_mlca(m, x[i : i + 1]) for i in range(4)])
    assert not torch.allclose(_reference_mlca(m, x), one_by_one, atol=1e-4)


@pytest.mark.parametrize(("local_weight", "branch"), [(1.0, "local"), (0.0, "global")])
def test_mlca_local_weight_selects_branch(local_weight, branch):
    m = _randomise(MLCA(32, local_weight=local_weight))
    x = torch.randn(1, 32, 10, 10)
    y = m(x)
    ratio = y / x
    if branch == "global":  # one attention value per channel, the same everywhere
        assert torch.allclose(ratio, ratio[..., :1, :1].expand_as(ratio), atol=1e-5)
    else:  # constant on each 2x2 block of the 5x5 grid, not over the whole map
        blocks = ratio.unfold(2, 2, 2).unfold(3, 2, 2)
        assert torch.allclose(blocks, blocks[..., :1, :1].expand_as(blocks), atol=1e-5)
        assert not torch.allclose(ratio, ratio[..., :1, :1].expand_as(ratio), atol=1e-3)


def test_mlca_checks_its_arguments():
    with pytest.raises(ValueError, match="keeps the channel count"):
        MLCA(64, 128)
    with pytest.raises(ValueError, match="local_weight"):
        MLCA(64, local_weight=1.5)
    assert MLCA(64, 64).channels == 64


def test_mlca_exports_to_onnx_at_multiples_of_five_cells():
    onnx = pytest.importorskip("onnx")
    ort = pytest.importorskip("onnxruntime")
    m = _randomise(MLCA(64)).eval()
    buf = io.BytesIO()
    torch.onnx.export(m, torch.randn(1, 64, 20, 20), buf, opset_version=17, dynamo=False,
                      input_names=["x"], dynamic_axes={"x": {0: "batch"}})
    ops = {n.op_type for n in onnx.load_from_string(buf.getvalue()).graph.node}
    assert "AveragePool" in ops and "Resize" in ops
    sess = ort.InferenceSession(buf.getvalue(), providers=["CPUExecutionProvider"])
    x = torch.randn(3, 64, 20, 20)
    got = sess.run(None, {"x": x.numpy()})[0]
    assert torch.allclose(torch.from_numpy(got), m(x).detach(), atol=1e-5)


def test_mlca_export_refuses_other_sizes_with_the_rule():
    pytest.importorskip("onnx")
    m = MLCA(64).eval()
    with pytest.raises(ValueError, match="imgsz must be a multiple of 160"):
        torch.onnx.export(m, torch.randn(1, 64, 12, 20), io.BytesIO(), opset_version=17, dynamo=False)


def test_kernel_formula_is_odd_of_log2():
    for c in (8, 24, 100, 300, 2048):
        t = int(abs(math.log2(c) + 1) / 2)
        k = eca_kernel_size(c)
        assert k % 2 == 1 and k in (t, t + 1)

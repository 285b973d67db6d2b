"""Architecture names, YAML paths and the input-size rule (no torch needed)."""

import re

import pytest

import tomato_edge_models
from tomato_edge_models import ARCHS, MLCA_IMGSZ_MULTIPLE, arch_yaml, check_imgsz, imgsz_multiple


def test_every_arch_has_its_yaml():
    for arch, file in ARCHS.items():
        path = arch_yaml(arch)
        assert path.is_file(), arch
        assert path.name == file


@pytest.mark.parametrize(
    ("arch", "multiple"),
    [
        ("fastmlca-n", 160),  # MLCA after SPPF: 32 * 5
        ("fastmlca-s", 160),
        ("yolov8n", 32),  # plain YOLOv8: the largest stride only
        ("yolov8s", 32),
    ],
)
def test_imgsz_multiple_follows_mlca(arch, multiple):
    assert imgsz_multiple(arch_yaml(arch)) == multiple


@pytest.mark.parametrize("imgsz", [160, 320, 480, 640, 1280])
def test_multiples_of_160_pass(imgsz):
    assert check_imgsz(imgsz) == imgsz


@pytest.mark.parametrize(
    "imgsz",
    [
        608,  # a multiple of 32, fine for YOLOv8, not for MLCA's 5x5 grid
        600,
        0,
        -160,
        640.0,  # not an int
        True,  # bool is an int subclass; refuse it
    ],
)
def test_other_sizes_say_why(imgsz):
    with pytest.raises(ValueError, match="multiple of 160") as e:
        check_imgsz(imgsz)
    assert "MLCA" in str(e.value)


def test_error_suggests_neighbours():
    with pytest.raises(ValueError, match=re.escape("try 480 or 640")):
        check_imgsz(600)


def test_plain_yolo_needs_only_stride_multiple():
    assert check_imgsz(608, multiple=32) == 608
    with pytest.raises(ValueError, match="multiple of 32"):
        check_imgsz(600, multiple=32)


def test_unknown_arch_lists_choices():
    with pytest.raises(ValueError, match="fastmlca-n"):
        arch_yaml("fastmlca-x")


def test_yaml_path_is_accepted(tmp_path):
    custom = tmp_path / "mine.yaml"
    custom.write_text("backbone: []\nhead: [[-1, 1, MLCA, [1024]]]\n")
    assert arch_yaml(custom) == custom
    assert imgsz_multiple(custom) == MLCA_IMGSZ_MULTIPLE
    with pytest.raises(ValueError, match="does not exist"):
        arch_yaml(tmp_path / "missing.yaml")


def test_package_import_is_light():
    # The package itself must not pull torch in; the CLI imports it before deciding anything.
    import subprocess
    import sys

    code = "import sys, tomato_edge_models; print('torch' in sys.modules, 'ultralytics' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
    assert tomato_edge_models.__name__ == "tomato_edge_models"

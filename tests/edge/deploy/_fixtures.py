"""Real artefacts for the deploy tests: the shipped models, copies of them, and variants.

A variant is a real file with a real, sealed card (written by :func:`write_card`,
so its hashes agree); only what the test is about differs: a card for another
input size or class list, a truncated copy, or a model that is genuinely slower
(:func:`slow_onnx`: the shipped network behind extra convolutions whose result
is multiplied by zero, so it loads, gives the card's layout and the same boxes,
and simply takes longer).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from edge.detect.card import artefact_files, card_path, load_card, make_card, write_card

MODELS = Path(__file__).resolve().parents[3] / "models"
OV_INT8 = MODELS / "stem_fastmlca_n_int8_ov.xml"
ORT_INT8 = MODELS / "stem_fastmlca_n_int8.onnx"
ORT_FP32 = MODELS / "stem_fastmlca_n_fp32.onnx"


def copy_artefact(src: Path, folder: Path, name: str | None = None) -> Path:
    """Copy an artefact, its .bin if IR, and its card into ``folder``; the copy's path."""
    folder.mkdir(parents=True, exist_ok=True)
    stem = name or src.stem
    for f in [*artefact_files(src), card_path(src)]:
        suffix = ".card.json" if f.name.endswith(".card.json") else f.suffix
        shutil.copyfile(f, folder / f"{stem}{suffix}")
    return folder / f"{stem}{src.suffix}"


def with_card(src: Path, folder: Path, name: str, **changes) -> Path:
    """A copy of ``src`` whose card, sealed again, says ``changes`` (imgsz, class_names, ...)."""
    dst = copy_artefact(src, folder, name)
    write_card(dst, load_card(dst).model_copy(update=changes))
    return dst


def slow_onnx(src: Path, folder: Path, name: str = "stem_slow", *, convs: int = 12,
              channels: int = 16) -> Path:
    """The ONNX ``src`` behind ``convs`` full-resolution 3x3 convolutions that add zero.

    The extra branch depends on the input, so no runtime can fold it away, and its
    sum is multiplied by zero before it is added to the image: the network sees the
    same input and gives the same output, more slowly.
    """
    import numpy as np
    import onnx
    from onnx import helper, numpy_helper

    model = onnx.load(str(src))
    graph = model.graph
    image = graph.input[0].name
    rng = np.random.default_rng(0)
    inits, nodes, x, c_in = [], [], image, 3
    for i in range(convs):
        w = numpy_helper.from_array((rng.standard_normal((channels, c_in, 3, 3)) * 0.1).astype(np.float32),
                                    f"slow_w{i}")
        inits.append(w)
        nodes.append(helper.make_node("Conv", [x, w.name], [f"slow_c{i}"], pads=[1, 1, 1, 1]))
        x, c_in = f"slow_c{i}", channels
    zero = numpy_helper.from_array(np.zeros((1,), np.float32), "slow_zero")
    nodes += [helper.make_node("ReduceMean", [x], ["slow_mean"], keepdims=1),
              helper.make_node("Mul", ["slow_mean", zero.name], ["slow_nothing"]),
              helper.make_node("Add", [image, "slow_nothing"], ["slow_image"])]
    for node in graph.node:
        node.input[:] = ["slow_image" if n == image else n for n in node.input]
    original = list(graph.node)
    del graph.node[:]
    graph.node.extend([*nodes, *original])
    graph.initializer.extend([*inits, zero])
    folder.mkdir(parents=True, exist_ok=True)
    dst = folder / f"{name}.onnx"
    onnx.save(model, str(dst))
    card = load_card(src)
    fields = card.model_dump(exclude={"sha256", "format", "fields_sha256", "name", "arch", "precision",
                                      "imgsz", "class_names", "strides"})
    fields["notes"] = f"{src.name} behind {convs} extra convolutions that add zero: slow on purpose"
    write_card(dst, make_card(dst, name=name, arch=card.arch, precision=card.precision, imgsz=card.imgsz,
                              class_names=card.class_names, strides=card.strides, **fields))
    return dst


def write_config(path: Path, *, state_dir: Path, backend: str = "openvino", service: dict | None = None,
                 detector: dict | None = None, deploy: dict | None = None, camera: dict | None = None) -> Path:
    """A config for the deploy tests: synthetic camera, no link, the store at ``state_dir``."""
    data = {
        "camera": {"source": "synthetic", "fps": 2, "synthetic_bank": 4, "seed": 7, **(camera or {})},
        "detector": {"backend": backend, **(detector or {})},
        "link": {"protocol": "none"},
        "service": {"stage_deadline_s": 30.0, "detect_deadline_s": 30.0, "frame_age_deadline_s": 30.0,
                    "summary_period_s": 3600.0, **(service or {})},
        # A budget no model misses on a loaded test machine: timings decide no test but the
        # one that sets a budget nothing can meet.
        "deploy": {"state_dir": str(state_dir), "latency_budget_ms": 60000, "check_runs": 2, **(deploy or {})},
    }
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def snapshot(state_dir: Path) -> dict[str, bytes]:
    """Every file of the store, by relative path: to show a refusal left it as it was."""
    if not state_dir.exists():
        return {}
    return {str(p.relative_to(state_dir)): p.read_bytes() for p in sorted(state_dir.rglob("*")) if p.is_file()}

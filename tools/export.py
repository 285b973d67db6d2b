"""``tomato-edge model export``: a trained checkpoint to ONNX and OpenVINO IR, with model cards.

What the runtime gets, and why:

- **ONNX**, opset 17, static 1x3xSxS input, slimmed with onnxslim, through
  ultralytics' own exporter (the TorchScript-based ``torch.onnx.export`` with
  ``dynamo=False``): the graph every YOLOv8 user's tools already understand.
- **OpenVINO IR**, FP32, converted from that ONNX with ``openvino.convert_model``
  and saved with ``compress_to_fp16=False`` (so FP32 really is FP32), in
  ``OUT/openvino/``: a card is named after its artefact's stem, so an IR beside an
  ONNX of the same name would overwrite its card.
- **A model card** beside each (:mod:`edge.detect.card`): input size, layout,
  colour order, normalisation, class names, strides, output layout, precision,
  sha256, the training data and command (from the checkpoint's ``train_args``),
  and metrics measured on the artefact itself with ``tomato-edge model eval``.

Every export is checked before its card is written: the ONNX against the PyTorch
model, the IR against the ONNX, on letterboxed images, box by box and score by
score (:mod:`tomato_edge_tools._export_verify`). An artefact that diverges is
deleted and the command fails. torch and ultralytics are imported only inside
:func:`main`.
"""

from __future__ import annotations

import argparse
import copy
import json
import logging
import math
import shlex
import tempfile
from pathlib import Path

import numpy as np
import yaml

from edge.detect.colour import NORMALISATIONS, model_normalisation
from edge.errors import ConfigError, ModelError
from tomato_edge_tools._export_verify import (
    MAX_BOX_DIFF_PX,
    MAX_SCORE_DIFF,
    VERIFY_IMAGES,
    Divergence,
    divergence,
    refuse,
    runtime_outputs,
    torch_outputs,
    verification_tensors,
)

logger = logging.getLogger(__name__)

FORMATS = ("onnx", "openvino")
DEFAULT_OPSET = 17

# train_args that say where and how a run was kept, not how the model was trained.
_BOOKKEEPING = frozenset({
    "task", "mode", "model", "data", "project", "name", "exist_ok", "save", "save_period", "device",
    "workers", "verbose", "val", "plots", "resume", "save_dir", "cfg", "tracker", "format", "source",
    "split", "save_json", "conf", "iou", "max_det", "half", "dnn", "vid_stride", "stream_buffer",
    "visualize", "augment", "agnostic_nms", "classes", "retina_masks", "embed", "show", "save_frames",
    "save_txt", "save_conf", "save_crop", "show_labels", "show_conf", "show_boxes", "line_width",
    "optimize", "dynamic", "simplify", "opset", "workspace", "nms", "keras", "int8", "batch_size",
    "profile", "time", "quantize",
})
# train_args that `tomato-edge model train` has its own option for.
_TRAIN_FLAGS = {"imgsz": "--imgsz", "epochs": "--epochs", "batch": "--batch", "seed": "--seed",
                "patience": "--patience"}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add this command's options to ``parser`` (the CLI's ``model export`` subparser)."""
    parser.add_argument("--weights", required=True, type=Path, help="trained checkpoint (best.pt)")
    parser.add_argument("--imgsz", type=int, default=None,
                        help="square input size; a multiple of 160 for FastMLCA (default: the training size)")
    parser.add_argument("--input-hw", type=_hw, default=None, metavar="HxW",
                        help="a rectangular input instead, height x width, each a multiple of 160 for "
                             "FastMLCA: 480x800 takes the D455's 16:9 frames at 800 px wide for about the "
                             "computation of a 640 square, which spends 44 %% of it on padding")
    parser.add_argument("--out", required=True, type=Path, help="output folder")
    parser.add_argument("--formats", default=",".join(FORMATS),
                        help="comma list of onnx, openvino (default: both; openvino needs onnx)")
    parser.add_argument("--name", default=None,
                        help="artefact name without suffix (default: stem_<arch>_fp32, e.g. "
                             "stem_fastmlca_n_fp32, the shipped default's name)")
    parser.add_argument("--opset", type=int, default=DEFAULT_OPSET, help="ONNX opset (default: 17)")
    parser.add_argument("--data", type=Path, default=None,
                        help="data set YAML for the card's metrics and the check images (default: "
                             "the checkpoint's training data, when it is still there)")
    parser.add_argument("--split", default="val", help="split the metrics are measured on (default: val)")
    parser.add_argument("--no-eval", action="store_true",
                        help="skip measuring metrics (the card then carries the checkpoint's own)")
    parser.add_argument("--verify-images", type=int, default=VERIFY_IMAGES,
                        help=f"images the export is checked on against PyTorch (default: {VERIFY_IMAGES})")
    parser.add_argument("--max-box-diff", type=float, default=MAX_BOX_DIFF_PX,
                        help=f"largest box difference accepted, input pixels (default: {MAX_BOX_DIFF_PX})")
    parser.add_argument("--max-score-diff", type=float, default=MAX_SCORE_DIFF,
                        help=f"largest class-score difference accepted (default: {MAX_SCORE_DIFF})")
    parser.add_argument("--threads", type=int, default=2, help="torch and runtime threads (default: 2)")


def _formats(text: str) -> list[str]:
    wanted = [f.strip() for f in str(text).split(",") if f.strip()]
    bad = [f for f in wanted if f not in FORMATS]
    if bad or not wanted:
        raise ConfigError(f"--formats {text!r}: choose from {', '.join(FORMATS)}")
    if "openvino" in wanted and "onnx" not in wanted:
        # The IR is converted from the ONNX, which is then kept: it is the
        # artefact the IR was checked against and the input of `model quantise`.
        wanted.insert(0, "onnx")
    return [f for f in FORMATS if f in wanted]


def _hw(text: str) -> tuple[int, int]:
    """``--input-hw`` as (height, width): "480x800"."""
    h, sep, w = str(text).lower().partition("x")
    try:
        hw = (int(h), int(w)) if sep else None
    except ValueError:
        hw = None
    if hw is None:
        raise argparse.ArgumentTypeError(f"want HEIGHTxWIDTH such as 480x800, got {text!r}")
    return hw


def export_size(args: argparse.Namespace, train_imgsz: int | None, multiple: int) -> tuple[int, tuple[int, int]]:
    """The export's (imgsz, (height, width)): ``--input-hw``, else the ``--imgsz`` square or the training size.

    Raises
    ------
    ConfigError
        A side that is not a multiple of ``multiple``, or an ``--imgsz`` that is not
        the rectangle's longest side.
    """
    if args.input_hw is None:
        imgsz = int(args.imgsz or train_imgsz or 640)
        hw = (imgsz, imgsz)
    else:
        hw = tuple(args.input_hw)
        imgsz = max(hw)
        if args.imgsz is not None and args.imgsz != imgsz:
            raise ConfigError(f"--imgsz {args.imgsz} with --input-hw {hw[0]}x{hw[1]}: imgsz is the "
                              f"rectangle's longest side, {imgsz}; give one of them")
    for side in hw:
        if side <= 0 or side % multiple:
            what = f"--input-hw {hw[0]}x{hw[1]}" if args.input_hw is not None else f"--imgsz {imgsz}"
            raise ConfigError(f"{what}: this model needs a multiple of {multiple} on each side"
                              + (" (MLCA's 5x5 grid on the stride-32 map must export exactly)" if multiple > 32 else ""))
    return imgsz, hw


def check_args(args: argparse.Namespace) -> list[str]:
    """Validate the options before torch loads; returns the formats.

    Raises
    ------
    ConfigError
    """
    if not Path(args.weights).is_file():
        raise ConfigError(f"--weights {str(args.weights)!r}: no such file")
    formats = _formats(args.formats)
    if args.imgsz is not None and (args.imgsz < 32 or args.imgsz % 32):
        raise ConfigError(f"--imgsz must be a positive multiple of 32 (160 for FastMLCA), got {args.imgsz}")
    hw = getattr(args, "input_hw", None)
    if hw is not None and (min(hw) < 32 or hw[0] % 32 or hw[1] % 32):
        raise ConfigError(f"--input-hw sides must be positive multiples of 32 (160 for FastMLCA), "
                          f"got {hw[0]}x{hw[1]}")
    if not 11 <= args.opset <= 21:
        raise ConfigError(f"--opset must be in 11..21, got {args.opset}")
    if args.verify_images < 1:
        raise ConfigError(f"--verify-images must be at least 1, got {args.verify_images}")
    for opt in ("max_box_diff", "max_score_diff"):
        v = getattr(args, opt)
        if not (math.isfinite(v) and v > 0):
            raise ConfigError(f"--{opt.replace('_', '-')} must be a positive number, got {v}")
    if args.name is not None and (not args.name or "/" in args.name or args.name.endswith((".onnx", ".xml"))):
        raise ConfigError(f"--name {args.name!r}: a file name without folder or suffix")
    if not 1 <= args.threads <= 64:
        raise ConfigError(f"--threads must be in 1..64, got {args.threads}")
    if args.data is not None and not Path(args.data).is_file():
        raise ConfigError(f"--data {str(args.data)!r}: no such file")
    return formats


# --- the checkpoint ----------------------------------------------------------------------

def load_checkpoint(weights: Path):
    """Load an ultralytics detection checkpoint with our layers registered.

    Returns
    -------
    ultralytics.YOLO

    Raises
    ------
    ModelError
        Not loadable, or not a YOLOv8-style detection model.
    """
    from ultralytics import YOLO
    from ultralytics.nn.modules.head import Detect

    import tomato_edge_models.fastmlca  # noqa: F401 - registers C2f_Faster and MLCA

    try:
        yolo = YOLO(str(weights), task="detect")
    except (RuntimeError, OSError, KeyError, AttributeError, TypeError, ValueError) as e:
        raise ModelError(f"cannot load checkpoint {weights}: {e}") from None
    head = yolo.model.model[-1]
    if yolo.task != "detect" or type(head) is not Detect:
        raise ModelError(f"{weights} is a {yolo.task} model with a {type(head).__name__} head; "
                         f"export handles YOLOv8 detection (Detect) heads")
    if getattr(head, "end2end", False):
        raise ModelError(f"{weights} has an end-to-end (NMS-free) head; the runtime decodes YOLOv8 "
                         f"outputs and runs its own NMS")
    return yolo


def arch_name(yolo) -> str:
    """Our architecture name for the checkpoint's YAML ("fastmlca-n"), else the YAML's stem."""
    from tomato_edge_models.archs import ARCHS

    yaml_file = Path(str(yolo.model.yaml.get("yaml_file", "") or "model.yaml")).name
    for name, file in ARCHS.items():
        if file == yaml_file:
            return name
    return Path(yaml_file).stem


def imgsz_multiple(yolo) -> int:
    """Input sides must be multiples of this: 160 with an MLCA layer, else 32."""
    from tomato_edge_models.archs import MAX_STRIDE, MLCA_IMGSZ_MULTIPLE

    has_mlca = any(type(m).__name__ == "MLCA" for m in yolo.model.modules())
    return MLCA_IMGSZ_MULTIPLE if has_mlca else MAX_STRIDE


def training_command(train_args: dict) -> str:
    """A ``tomato-edge model train`` command that reproduces ``train_args``.

    Options equal to ultralytics' defaults are left out; those our command has no
    flag for become ``--hyp KEY=VALUE``.
    """
    from ultralytics.cfg import DEFAULT_CFG_DICT

    if not train_args:
        return ""
    model = str(train_args.get("model", ""))
    from tomato_edge_models.archs import ARCHS

    arch = next((n for n, f in ARCHS.items() if Path(model).name == f), model)
    parts = ["tomato-edge", "model", "train", "--data", str(train_args.get("data", "?")), "--arch", arch]
    for key, flag in _TRAIN_FLAGS.items():
        if key in train_args:
            parts += [flag, str(train_args[key])]
    if isinstance(train_args.get("pretrained"), str):
        parts += ["--init-weights", train_args["pretrained"]]
    if train_args.get("rect"):
        parts.append("--rect")
    if train_args.get("cache") not in (None, False, "none"):
        parts += ["--cache", "ram" if train_args["cache"] is True else str(train_args["cache"])]
    for key in sorted(train_args):
        if key in _BOOKKEEPING or key in _TRAIN_FLAGS or key in ("rect", "cache", "pretrained", "amp",
                                                                "deterministic"):
            continue
        if key in DEFAULT_CFG_DICT and train_args[key] != DEFAULT_CFG_DICT[key]:
            parts += ["--hyp", f"{key}={train_args[key]}"]
    return shlex.join(parts)


def _synth_scenes(data_yaml: str) -> str:
    """"synthetic scenes (CONDITION), N from seed S; " when ``tomato-edge synth`` made the set, else ""."""
    try:
        made_by = (yaml.safe_load(Path(data_yaml).read_text(encoding="utf-8")) or {}).get("synth")
    except (OSError, yaml.YAMLError, AttributeError):
        return ""
    if not isinstance(made_by, dict):
        return ""
    return (f"synthetic scenes ({made_by.get('condition', 'default')}), {made_by.get('count', '?')} from seed "
            f"{made_by.get('seed', '?')}; ")


def training_data(train_args: dict) -> str:
    """Where the training data came from, for the card."""
    data = str(train_args.get("data", "")) if train_args else ""
    if not data:
        return "unknown (the checkpoint records no training data)"
    try:
        from tomato_edge_tools._eval_data import load_data_yaml

        ds = load_data_yaml(data)
        counts = []
        for split in ("train", "val", "test"):
            try:
                counts.append(f"{split} {len(ds.images(split))}")
            except ConfigError:
                continue
        return f"{data} ({_synth_scenes(data)}images: {', '.join(counts)}; classes: {', '.join(ds.names)})"
    except ConfigError:
        return f"{data} (no longer readable here)"


# --- cards -------------------------------------------------------------------------------

def check_card_slot(artefact: Path) -> None:
    """Refuse to write a card over another artefact's card (same stem, other suffix).

    Raises
    ------
    ConfigError
    """
    from edge.detect.card import card_path

    card = card_path(artefact)
    siblings = [artefact.with_suffix(s) for s in (".onnx", ".xml") if s != artefact.suffix]
    taken = [s for s in siblings if s.is_file()]
    if card.exists() and taken:
        raise ConfigError(f"{card} already belongs to {taken[0].name}: a card is named after its "
                          f"artefact's stem, so {artefact.name} needs another name or folder")


def trained_normalisation(yolo) -> str:
    """The input normalisation the weights were trained with (``model train --colour-balance``).

    Raises
    ------
    ConfigError
        A normalisation this code does not implement.
    """
    try:
        return model_normalisation(getattr(yolo.model, "yaml", {}), source="the checkpoint")
    except ValueError as e:
        raise ConfigError(str(e)) from None


def card_fields(yolo, *, imgsz: int, weights: Path, input_hw: tuple[int, int] | None = None) -> dict:
    """The card fields an export of ``yolo`` shares across formats (all but sha256 and format)."""
    ckpt = getattr(yolo, "ckpt", None) or {}
    train_args = ckpt.get("train_args") or {}
    head = yolo.model.model[-1]
    names = yolo.model.names
    epoch = ckpt.get("epoch", "?")
    epoch = "final" if epoch == -1 else f"epoch {epoch}"  # ultralytics sets -1 on a finished run
    size = f"imgsz {imgsz}" if input_hw is None or input_hw[0] == input_hw[1] else \
        f"input {input_hw[1]}x{input_hw[0]} (width x height)"
    notes = [f"exported from {weights.name} (ultralytics {ckpt.get('version', '?')}, {epoch} "
             f"weights) at {size}"]
    if train_args.get("imgsz") not in (None, imgsz):
        notes.append(f"trained at imgsz {train_args.get('imgsz')}, exported at {imgsz}")
    normalisation = trained_normalisation(yolo)
    command = training_command(train_args)
    flag = {v: k for k, v in NORMALISATIONS.items()}.get(normalisation)
    if command and flag not in (None, "none"):
        command += f" --colour-balance {flag}"
    return {
        "name": None,
        "arch": arch_name(yolo),
        "imgsz": imgsz,
        "input_hw": input_hw,
        "normalisation": normalisation,
        "class_names": [str(names[i]) for i in range(len(names))],
        "strides": [int(s) for s in head.stride.tolist()],
        "training_data": training_data(train_args),
        "training_command": command,
        "notes": "; ".join(notes),
    }


def checkpoint_metrics(yolo) -> dict[str, float]:
    """The last validation metrics ultralytics stored in the checkpoint, renamed."""
    tm = (getattr(yolo, "ckpt", None) or {}).get("train_metrics") or {}
    keys = {"metrics/precision(B)": "precision", "metrics/recall(B)": "recall",
            "metrics/mAP50(B)": "mAP50", "metrics/mAP50-95(B)": "mAP50_95"}
    return {v: round(float(tm[k]), 6) for k, v in keys.items() if k in tm}


def write_artefact_card(path: Path, fields: dict, *, metrics: dict, extra_note: str = "") -> Path:
    from edge.detect.card import make_card, write_card

    f = dict(fields)
    if extra_note:
        f["notes"] = f"{f['notes']}; {extra_note}" if f.get("notes") else extra_note
    f["name"] = f["name"] or path.stem
    card = make_card(path, precision="fp32", metrics=metrics, **f)
    return write_card(path, card)


# --- the command -------------------------------------------------------------------------

def export_onnx(yolo, *, imgsz: int | tuple[int, int], opset: int, dest: Path) -> Path:
    """ONNX export through ultralytics' exporter, into ``dest``.

    The exporter writes next to the model's ``pt_path``; a scratch folder takes it,
    so nothing is written beside the user's checkpoint.
    """
    from edge.detect.preprocess import input_hw

    with tempfile.TemporaryDirectory(prefix="tomato-export-") as tmp:
        yolo.model.pt_path = str(Path(tmp) / f"{dest.stem}.pt")
        try:
            f = yolo.export(format="onnx", imgsz=list(input_hw(imgsz)), opset=opset, simplify=True, dynamic=False,
                            nms=False, batch=1, device="cpu", verbose=False)
        except (RuntimeError, ValueError, AssertionError, ImportError) as e:
            raise ModelError(f"ONNX export failed: {e}") from None
        Path(f).replace(dest)
    return dest


def _evaluate(path: Path, data: Path | None, split: str, threads: int) -> tuple[dict, str]:
    from tomato_edge_tools.evaluate import evaluate_model, metrics_for_card

    result = evaluate_model(path, data, split=split, threads=threads)
    note = (f"metrics: tomato-edge model eval on split {split} of {data} "
            f"({result['images']} images, {result['backend']})")
    return metrics_for_card(result), note


def _check_export(path: Path, expected: list[np.ndarray], tensors: list[np.ndarray], *,
                  what: str, args: argparse.Namespace) -> Divergence:
    """Compare an export with the PyTorch outputs; delete it (and any old card) if it strays."""
    from edge.detect.card import artefact_files, card_path

    d = divergence(expected, runtime_outputs(path, tensors, threads=args.threads))
    logger.info("%s vs PyTorch on %d images: max |diff| %.3g px (boxes), %.3g (scores)",
                what, d.images, d.box_px, d.score)
    if not d.within(args.max_box_diff, args.max_score_diff):
        refuse([*artefact_files(path), card_path(path)], f"{what} {path.name} vs the PyTorch model",
                d, args.max_box_diff, args.max_score_diff)
    return d


def main(args: argparse.Namespace) -> int:
    """Export; print a JSON summary as the last stdout line; 0 on success."""
    formats = check_args(args)
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ConfigError(f"--out {str(out)!r}: cannot create it: {e.strerror}") from None

    from tomato_edge_tools._ultralytics_offline import offline_ultralytics, set_offline_env

    set_offline_env()  # before ultralytics is imported
    import torch

    torch.set_num_threads(args.threads)
    with offline_ultralytics(threads=args.threads):
        yolo = load_checkpoint(Path(args.weights))
        train_args = (getattr(yolo, "ckpt", None) or {}).get("train_args") or {}
        imgsz, hw = export_size(args, train_args.get("imgsz"), imgsz_multiple(yolo))
        name = args.name or f"stem_{arch_name(yolo).replace('-', '_')}_fp32"
        data = Path(args.data) if args.data else (Path(train_args["data"]) if train_args.get("data") else None)
        if data is not None and not data.is_file():
            logger.warning("training data %s is not here: no metrics measured, drawn check images", data)
            data = None
        targets = {"onnx": out / f"{name}.onnx", "openvino": out / "openvino" / f"{name}.xml"}
        for fmt in formats:
            check_card_slot(targets[fmt])

        reference = copy.deepcopy(yolo.model).float().eval()  # the exporter fuses yolo.model in place
        fields = card_fields(yolo, imgsz=imgsz, weights=Path(args.weights), input_hw=hw)
        fields["name"] = name
        tensors = verification_tensors(data, args.split, args.verify_images, hw)
        expected = torch_outputs(reference, tensors)
        export_onnx(yolo, imgsz=hw, opset=args.opset, dest=targets["onnx"])

    checks: dict[str, Divergence] = {}
    checks["onnx"] = _check_export(targets["onnx"], expected, tensors, what="exported ONNX", args=args)
    if "openvino" in formats:
        from tomato_edge_tools._quant_openvino import onnx_to_ir

        targets["openvino"].parent.mkdir(parents=True, exist_ok=True)
        onnx_to_ir(targets["onnx"], targets["openvino"])
        checks["openvino"] = _check_export(targets["openvino"], expected, tensors, what="OpenVINO IR",
                                           args=args)

    summary: dict = {"imgsz": imgsz, "input_hw": list(hw), "arch": fields["arch"]}
    for fmt, d in checks.items():
        path = targets[fmt]
        check_note = (f"{'ONNX' if fmt == 'onnx' else 'IR'} vs PyTorch max |diff| {d.box_px:.2g} px, "
                      f"{d.score:.2g} score on {d.images} images")
        # The checkpoint's own metrics first: the evaluator opens the artefact through its card.
        card = write_artefact_card(path, fields, metrics=checkpoint_metrics(yolo),
                                   extra_note=f"{check_note}; metrics: ultralytics val at training time")
        entry = {"path": str(path), "box_diff_px": d.box_px, "score_diff": d.score}
        if data is not None and not args.no_eval:
            metrics, eval_note = _evaluate(path, data, args.split, args.threads)
            card = write_artefact_card(path, fields, metrics=metrics, extra_note=f"{check_note}; {eval_note}")
            entry["metrics"] = metrics
        entry["card"] = str(card)
        summary[fmt] = entry
        logger.info("wrote %s and %s", path, card.name)
    print(json.dumps(summary))
    return 0

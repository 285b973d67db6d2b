"""``tomato-edge model quantise``: INT8 post-training quantisation with an accuracy gate.

Two paths from the same exported FP32 ONNX (``tomato-edge model export``):

- ``--backend onnxruntime``: ONNX Runtime static QDQ, per-channel weights
  (:mod:`tomato_edge_tools._quant_ort`); the result is an .onnx.
- ``--backend openvino``: NNCF post-training quantisation, preset MIXED
  (:mod:`tomato_edge_tools._quant_openvino`); the result is OpenVINO IR.

Both keep the detection head's decode (DFL softmax and expectation, box maths,
class sigmoid) in float, found from the graph (:mod:`tomato_edge_tools._quant_decode`),
and both calibrate on images of the train split (300 by default) letterboxed
exactly as the runtime letterboxes frames.

The gate: FP32 and INT8 are evaluated on the val split through the runtime's
own backend (``tomato-edge model eval``). When INT8 mAP50 falls more than
``--max-drop`` points (percentage points, default 1.0) below FP32, the command
refuses: it exits 1, says by how much, and writes no artefact at ``--out``
(``--keep-rejected`` keeps it, named ``<stem>.rejected``, with a card that says
so). An accepted artefact gets a card with precision int8 and the measured
metrics, FP32's beside them.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import tempfile
from pathlib import Path

from edge.detect.colour import balance_target
from edge.errors import ConfigError
from tomato_edge_tools._quant_calib import DEFAULT_CALIB_IMAGES

logger = logging.getLogger(__name__)

BACKENDS = ("onnxruntime", "openvino")
SUFFIX = {"onnxruntime": ".onnx", "openvino": ".xml"}
DEFAULT_MAX_DROP = 1.0
#: Exit status of a result the gate refused (not a crash, not a bad argument).
EXIT_REFUSED = 1


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add this command's options to ``parser`` (the CLI's ``model quantise`` subparser)."""
    parser.add_argument("--model", required=True, type=Path,
                        help="the FP32 .onnx from `tomato-edge model export`, with its card")
    parser.add_argument("--data", required=True, type=Path,
                        help="data set YAML: calibration images from --calib-split, the gate on --eval-split")
    parser.add_argument("--backend", required=True, choices=BACKENDS,
                        help="onnxruntime: static QDQ .onnx; openvino: NNCF INT8 IR (.xml + .bin)")
    parser.add_argument("--out", type=Path, default=None,
                        help="the INT8 artefact (.onnx for onnxruntime, .xml for openvino) or a folder "
                             "for it (default: beside --model, openvino/ for IR; the name with "
                             "_fp32 replaced by _int8)")
    parser.add_argument("--calib-images", type=int, default=DEFAULT_CALIB_IMAGES,
                        help=f"calibration images (default: {DEFAULT_CALIB_IMAGES}; all of the split, "
                             f"with a warning, when it has fewer)")
    parser.add_argument("--calib-split", default="train", help="calibration split (default: train)")
    parser.add_argument("--eval-split", default="val", help="split the gate evaluates on (default: val)")
    parser.add_argument("--max-drop", type=float, default=DEFAULT_MAX_DROP,
                        help="largest accepted fall of mAP50 below FP32, in points (default: 1.0; a "
                             "negative value demands that INT8 beat FP32)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the calibration sample (default: 0)")
    parser.add_argument("--threads", type=int, default=2, help="runtime threads for the evaluation (default: 2)")
    parser.add_argument("--keep-rejected", action="store_true",
                        help="keep a refused artefact as <stem>.rejected.<suffix>, with its card")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars")


def int8_name(fp32: Path) -> str:
    """The INT8 artefact's stem: ``_fp32`` becomes ``_int8``, else ``_int8`` is appended.

    Examples
    --------
    >>> int8_name(Path("models/stem_fastmlca_n_fp32.onnx"))
    'stem_fastmlca_n_int8'
    """
    stem = fp32.stem
    return stem[: -len("_fp32")] + "_int8" if stem.endswith("_fp32") else f"{stem}_int8"


def resolve_out(args: argparse.Namespace) -> Path:
    """Where the INT8 artefact goes.

    Raises
    ------
    ConfigError
        ``--out`` has the other backend's suffix.
    """
    suffix = SUFFIX[args.backend]
    model = Path(args.model)
    if args.out is None:
        folder = model.parent / "openvino" if args.backend == "openvino" else model.parent
        return folder / f"{int8_name(model)}{suffix}"
    out = Path(args.out)
    if out.suffix.lower() in (".onnx", ".xml"):
        if out.suffix.lower() != suffix:
            raise ConfigError(f"--out {str(out)!r}: --backend {args.backend} writes a {suffix} artefact")
        return out
    return out / f"{int8_name(model)}{suffix}"


def check_args(args: argparse.Namespace) -> None:
    """Validate the options before anything heavy loads.

    Raises
    ------
    ConfigError
    """
    model = Path(args.model)
    if not model.is_file():
        raise ConfigError(f"--model {str(model)!r}: no such file")
    if model.suffix.lower() != ".onnx":
        raise ConfigError(f"--model {str(model)!r}: quantise the FP32 .onnx from `tomato-edge model export`")
    if not Path(args.data).is_file():
        raise ConfigError(f"--data {str(args.data)!r}: no such file")
    if args.calib_images < 1:
        raise ConfigError(f"--calib-images must be at least 1, got {args.calib_images}")
    if not math.isfinite(args.max_drop):
        raise ConfigError(f"--max-drop must be a number of mAP50 points, got {args.max_drop}")
    if not 1 <= args.threads <= 64:
        raise ConfigError(f"--threads must be in 1..64, got {args.threads}")


def gate(fp32_map50: float, int8_map50: float, max_drop_points: float) -> tuple[bool, float]:
    """Whether INT8 passes, and its drop in mAP50 points (positive: worse than FP32).

    Examples
    --------
    >>> gate(0.80, 0.795, 1.0)
    (True, 0.5)
    >>> gate(0.80, 0.70, 1.0)
    (False, 10.0)
    """
    drop = round((fp32_map50 - int8_map50) * 100.0, 6)
    return drop <= max_drop_points, drop


def _files(artefact: Path) -> list[Path]:
    return [artefact, artefact.with_suffix(".bin")] if artefact.suffix == ".xml" else [artefact]


def _move(artefact: Path, dest: Path) -> Path:
    """Move an artefact (an .xml with its .bin) to ``dest``, file by file."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    for src, dst in zip(_files(artefact), _files(dest), strict=True):
        src.replace(dst)
    return dest


def _quantise(backend: str, fp32: Path, out: Path, images: list[Path], *, imgsz: int | tuple[int, int], pad: int,
              balance_bgr, workdir: Path, progress: bool):
    if backend == "onnxruntime":
        from tomato_edge_tools._quant_ort import quantise_onnxruntime

        return quantise_onnxruntime(fp32, out, images, imgsz=imgsz, pad_value=pad, workdir=workdir,
                                    progress=progress, balance_bgr=balance_bgr)
    from tomato_edge_tools._quant_openvino import quantise_openvino

    return quantise_openvino(fp32, out, images, imgsz=imgsz, pad_value=pad, progress=progress,
                             balance_bgr=balance_bgr)


def _int8_card(fp32_card, artefact: Path, *, metrics: dict, notes: str):
    from edge.detect.card import ModelCard, sha256_of

    fields = fp32_card.model_dump()
    fields.update(name=artefact.stem, format="openvino" if artefact.suffix == ".xml" else "onnx",
                  precision="int8", sha256=sha256_of(artefact), metrics=metrics, notes=notes)
    return ModelCard.model_validate(fields)


def main(args: argparse.Namespace) -> int:
    """Quantise, gate, write; print a JSON summary as the last stdout line.

    Returns 0 when the INT8 artefact passed the gate and was written, 1 when the
    gate refused it.
    """
    check_args(args)
    from edge.detect.card import load_card, write_card
    from tomato_edge_tools._eval_data import load_data_yaml
    from tomato_edge_tools._quant_calib import select_calibration_images
    from tomato_edge_tools.evaluate import evaluate_model, metrics_for_card
    from tomato_edge_tools.export import check_card_slot

    fp32 = Path(args.model)
    card = load_card(fp32)  # ModelError when the card is missing or the hash differs
    try:
        balance = balance_target(card.normalisation, source=f"model card of {fp32}")
    except ValueError as e:
        raise ConfigError(str(e)) from None
    if card.precision != "fp32":
        raise ConfigError(f"--model {str(fp32)!r} is an {card.precision} artefact (its card says so); "
                          f"quantise the FP32 export")
    ds = load_data_yaml(args.data)
    if len(ds.names) != len(card.class_names):
        raise ConfigError(f"--data {str(args.data)!r} has {len(ds.names)} classes {ds.names}; the model "
                          f"has {len(card.class_names)}: {card.class_names}")
    ds.images(args.eval_split)  # fail on a missing gate split before the slow part
    out = resolve_out(args)
    check_card_slot(out)
    images = select_calibration_images(ds, args.calib_split, args.calib_images, seed=args.seed)
    progress = not args.no_progress
    out.parent.mkdir(parents=True, exist_ok=True)
    logger.info("quantising %s for %s on %d calibration images of %s/%s", fp32.name, args.backend,
                len(images), ds.yaml_path.name, args.calib_split)

    with tempfile.TemporaryDirectory(dir=out.parent, prefix=f".{out.stem}-") as tmp:
        tmp_art = Path(tmp) / out.name
        scope = _quantise(args.backend, fp32, tmp_art, images, imgsz=card.network_hw,
                          pad=card.letterbox_pad_value, balance_bgr=balance,
                          workdir=Path(tmp), progress=progress)
        how = ("ONNX Runtime static QDQ, per-channel int8 weights, uint8 activations, MinMax"
               if args.backend == "onnxruntime" else "NNCF post-training quantisation, preset MIXED")
        base_notes = (f"INT8 from {fp32.name} (sha256 {card.sha256[:12]}): {how}; {len(scope.names)} "
                      f"decode nodes of the head kept float; calibrated on {len(images)} images of "
                      f"split {args.calib_split} of {ds.yaml_path}")
        write_card(tmp_art, _int8_card(card, tmp_art, metrics={}, notes=base_notes))

        common = dict(split=args.eval_split, backend=args.backend, threads=args.threads, progress=progress)
        fp32_res = evaluate_model(fp32, ds, **common)
        int8_res = evaluate_model(tmp_art, ds, **common)
        accepted, drop = gate(fp32_res["mAP50"], int8_res["mAP50"], args.max_drop)
        metrics = metrics_for_card(int8_res)
        metrics.update({"fp32_mAP50": round(fp32_res["mAP50"], 6),
                        "fp32_mAP50_95": round(fp32_res["mAP50_95"], 6), "mAP50_drop_points": drop})
        verdict = (f"INT8 mAP50 {int8_res['mAP50']:.4f} vs FP32 {fp32_res['mAP50']:.4f} on "
                   f"{int8_res['images']} images of split {args.eval_split} ({args.backend}): "
                   f"drop {drop:.2f} points, limit {args.max_drop:g}")
        final = None
        if accepted:
            final = _move(tmp_art, out)
            write_card(final, _int8_card(card, final, metrics=metrics,
                                         notes=f"{base_notes}; gate passed: {verdict}"))
            logger.info("accepted: %s; wrote %s", verdict, final)
        elif args.keep_rejected:
            final = _move(tmp_art, out.with_name(f"{out.stem}.rejected{out.suffix}"))
            write_card(final, _int8_card(card, final, metrics=metrics,
                                         notes=f"REJECTED by the accuracy gate, do not deploy: {verdict}; "
                                               f"{base_notes}"))

    summary = {"accepted": accepted, "backend": args.backend, "model": str(final) if final else None,
               "fp32": {k: fp32_res[k] for k in ("precision", "recall", "mAP50", "mAP50_95", "images")},
               "int8": {k: int8_res[k] for k in ("precision", "recall", "mAP50", "mAP50_95", "images")},
               "mAP50_drop_points": drop, "max_drop": args.max_drop, "calib_images": len(images),
               "decode_nodes_float": len(scope.names)}
    if not accepted:
        if final:
            kept = f"; kept as {final}"
        elif out.exists():
            kept = f"; nothing written: {out} is still the one an earlier run wrote"
        else:
            kept = f"; nothing written at {out}"
        print(f"tomato-edge model quantise: REFUSED: {verdict}{kept}", file=sys.stderr)
        logger.error("refused: %s", verdict)
    print(json.dumps(summary))
    return 0 if accepted else EXIT_REFUSED

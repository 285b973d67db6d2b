"""``tomato-edge model train``: train a FastMLCA-YOLOv8 or plain YOLOv8 stem detector.

A thin wrapper over ultralytics' detection trainer. It adds what the appliance needs:
the FastMLCA layers registered, the paper's defaults (Table 2: 640 x 640, 200 epochs,
batch 64, SiLU), an input size MLCA can export, no pretrained weights, and a run that
downloads and uploads nothing. torch and ultralytics are imported only inside
:func:`main`, so building the CLI parser stays cheap.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
from pathlib import Path

import yaml

from edge.detect.colour import NORMALISATIONS
from edge.errors import ConfigError
from tomato_edge_models.archs import ARCHS, arch_yaml, check_imgsz, imgsz_multiple

logger = logging.getLogger(__name__)

# Paper, Table 2 (and section 2.3.3: "epochs modified to 200 and batch-size to 64").
PAPER_IMGSZ = 640
PAPER_EPOCHS = 200
PAPER_BATCH = 64
PAPER_WORKERS = 16

EPILOG = """\
Outputs: PROJECT/NAME/ holds args.yaml, results.csv and weights/{last,best}.pt; last.pt is
rewritten after every epoch, so an interrupted run continues with --resume. Validation,
which picks best.pt, letterboxes to the square imgsz the appliance runs. The last line
printed is a JSON summary (paths, precision, recall, mAP50, mAP50_95).

On a CPU (no GPU):
  * on an idle two-core x86 machine, fastmlca-n trains at about 20 images/s at --imgsz 320
    --batch 8 and about 4x slower at 640; fastmlca-s is about 3x slower than fastmlca-n;
  * use --batch 8 to 16: the paper's 64 is a GPU batch;
  * --cache ram decodes every image once (needs RAM for the whole training set);
  * --rect trains on letterboxed rectangles: fewer pixels for 16:9 images, but ultralytics
    then turns off shuffling and mosaic, and FastMLCA learns its MLCA grid on maps it never
    sees after export; prefer square batches unless time is short;
  * --threads N sets torch's threads (default: all cores; ultralytics alone would use
    cores - 1, i.e. one thread on a two-core machine); leave a core free if the machine
    must do other work;
  * --workers is ignored: ultralytics loads data in the main process on a CPU;
  * AMP is GPU-only and does nothing here.
On a GPU the same command runs unchanged (--device 0 to pick one; one GPU only).
The input size must be a multiple of 160 for FastMLCA (MLCA's 5x5 grid on the stride-32
map must export to ONNX) and of 32 for plain YOLOv8; train and export at the same size.

Example (background; give the baseline the same options and another --name):
  nohup tomato-edge model train --data data/synth/data.yaml --arch fastmlca-n \\
      --epochs 30 --batch 16 --cache ram --project runs/stem --name fastmlca-n \\
      > runs/fastmlca-n.log 2>&1 &
"""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add this command's options to ``parser`` (the CLI's ``model train`` subparser)."""
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = EPILOG
    parser.add_argument("--data", required=True, type=Path,
                        help="data set YAML in ultralytics/YOLO format (train, val, names)")
    parser.add_argument("--arch", default="fastmlca-n",
                        help=f"architecture: one of {', '.join(ARCHS)}, or a model YAML path (default: fastmlca-n)")
    parser.add_argument("--imgsz", type=int, default=PAPER_IMGSZ,
                        help="square training size in pixels; a multiple of 160 for FastMLCA (default: 640, paper)")
    parser.add_argument("--epochs", type=int, default=PAPER_EPOCHS, help="epochs (default: 200, paper)")
    parser.add_argument("--batch", type=int, default=PAPER_BATCH, help="batch size (default: 64, paper)")
    parser.add_argument("--seed", type=int, default=0, help="random seed; training is deterministic (default: 0)")
    parser.add_argument("--project", type=Path, default=Path("runs/stem"),
                        help="directory that holds the runs (default: runs/stem)")
    parser.add_argument("--name", default=None, help="run name under PROJECT (default: the arch name)")
    parser.add_argument("--exist-ok", action="store_true",
                        help="reuse PROJECT/NAME instead of creating NAME2, NAME3, ...")
    parser.add_argument("--workers", type=int, default=PAPER_WORKERS,
                        help="data-loader workers on a GPU, capped at the core count (default: 16, paper)")
    parser.add_argument("--cache", choices=["none", "ram", "disk"], default="none",
                        help="cache decoded images in RAM or as .npy files beside them (default: none)")
    parser.add_argument("--rect", action="store_true",
                        help="rectangular batches (no shuffle, no mosaic); for non-square images")
    parser.add_argument("--resume", nargs="?", const="auto", default=None, metavar="LAST_PT",
                        help="continue an interrupted run from LAST_PT, or, with no value, from "
                             "PROJECT/NAME/weights/last.pt; the run's own settings are kept")
    parser.add_argument("--init-weights", type=Path, default=None, metavar="PT",
                        help="start from this checkpoint's weights (a best.pt of the same arch, e.g. the "
                             "synthetic-scene model before real images) instead of from scratch; a new "
                             "schedule of --epochs runs")
    parser.add_argument("--device", default=None,
                        help="'cpu', or a CUDA index such as 0 (default: a GPU if there is one, else cpu)")
    parser.add_argument("--threads", type=int, default=None,
                        help="torch CPU threads (default: all cores)")
    parser.add_argument("--patience", type=int, default=100,
                        help="stop after this many epochs without val improvement (default: 100)")
    parser.add_argument("--plots", action="store_true",
                        help="write ultralytics' plots (labels, batches, curves); off by default, costs time")
    parser.add_argument("--amp", action=argparse.BooleanOptionalAction, default=True,
                        help="mixed precision on a GPU (default: on; ignored on a CPU)")
    parser.add_argument("--colour-balance", choices=sorted(NORMALISATIONS), default="none",
                        help="colour balance of the input of a new run: none (the paper's x/255) or "
                             "grey_world (each frame's channel means brought to the simulator's balance "
                             "first, which divides a colour cast out); written into the checkpoint and the "
                             "exported card, which the runtime follows (default: none)")
    parser.add_argument("--hyp", action="append", default=[], metavar="KEY=VALUE",
                        help="any other ultralytics training argument, e.g. --hyp nbs=16 "
                             "--hyp warmup_epochs=0.5 (repeatable; unknown keys are refused)")


def _check_data(path: Path) -> Path:
    if not path.is_file():
        raise ConfigError(f"--data {str(path)!r}: no such file")
    try:
        with open(path, encoding="utf-8") as f:
            d = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ConfigError(f"--data {str(path)!r} is not valid YAML: {e}") from e
    if not isinstance(d, dict):
        raise ConfigError(f"--data {str(path)!r} must be a mapping with train, val and names")
    missing = [k for k in ("train", "val", "names") if k not in d]
    if missing:
        raise ConfigError(f"--data {str(path)!r} lacks {', '.join(missing)}")
    return path.resolve()


def _resume_path(args: argparse.Namespace, name: str) -> Path | None:
    if args.resume is None:
        return None
    path = Path(args.project) / name / "weights" / "last.pt" if args.resume == "auto" else Path(args.resume)
    if not path.is_file():
        raise ConfigError(f"--resume: no checkpoint at {str(path)!r} (a run writes weights/last.pt each epoch)")
    return path.resolve()


def _init_weights(args: argparse.Namespace) -> Path | None:
    path = getattr(args, "init_weights", None)
    if path is None:
        return None
    if args.resume is not None:
        raise ConfigError("--init-weights starts a new run; --resume continues one: give one of them")
    if path.suffix != ".pt" or not path.is_file():
        raise ConfigError(f"--init-weights {str(path)!r}: no such PyTorch checkpoint (a run's weights/best.pt)")
    return path.resolve()


def _overrides(args: argparse.Namespace, data: Path, name: str) -> dict:
    """The ultralytics train arguments. Both models of a comparison get the same ones."""
    return {
        "data": str(data),
        "imgsz": args.imgsz,
        "epochs": args.epochs,
        "batch": args.batch,
        "seed": args.seed,
        "deterministic": True,
        # Ultralytics puts a relative project under its own runs_dir; keep it where asked.
        "project": str(Path(args.project).resolve()),
        "name": name,
        "exist_ok": args.exist_ok,
        "workers": args.workers,
        "cache": False if args.cache == "none" else args.cache,
        "rect": args.rect,
        "device": args.device,
        "patience": args.patience,
        "plots": args.plots,
        "amp": args.amp,
        # From scratch unless --init-weights: nothing is downloaded, and the paper trains so.
        "pretrained": str(init) if (init := _init_weights(args)) else False,
        "save": True,
        "save_period": -1,  # last.pt is still written every epoch
        "val": True,
        "verbose": True,
    }


def _summary(trainer, metrics) -> dict:
    res = getattr(metrics, "results_dict", None) or {}
    keys = {
        "precision": "metrics/precision(B)",
        "recall": "metrics/recall(B)",
        "mAP50": "metrics/mAP50(B)",
        "mAP50_95": "metrics/mAP50-95(B)",
    }
    return {
        "save_dir": str(trainer.save_dir),
        "best": str(trainer.best) if trainer.best.exists() else None,
        "last": str(trainer.last) if trainer.last.exists() else None,
        "epochs": trainer.epochs,
        **{k: (float(res[v]) if v in res else None) for k, v in keys.items()},
    }


def _extra_hyp(pairs: list[str]) -> dict:
    """``--hyp KEY=VALUE`` pairs as typed values, checked against ultralytics' own keys."""
    from ultralytics.cfg import DEFAULT_CFG_DICT

    out = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise ConfigError(f"--hyp {pair!r}: expected KEY=VALUE")
        if key not in DEFAULT_CFG_DICT:
            raise ConfigError(f"--hyp {pair!r}: {key!r} is not an ultralytics training argument")
        out[key] = yaml.safe_load(value)
    return out


def main(args: argparse.Namespace) -> int:
    """Train; return 0 on success. Bad options raise :class:`ConfigError` before torch loads."""
    try:
        yaml_path = arch_yaml(args.arch)
        check_imgsz(args.imgsz, multiple=imgsz_multiple(yaml_path))
    except ValueError as e:
        raise ConfigError(f"--arch/--imgsz: {e}") from e
    for opt in ("epochs", "batch"):
        if getattr(args, opt) < 1:
            raise ConfigError(f"--{opt} must be at least 1, got {getattr(args, opt)}")
    data = _check_data(Path(args.data))
    name = args.name or (Path(args.arch).stem if str(args.arch) not in ARCHS else str(args.arch))
    resume = _resume_path(args, name)
    _init_weights(args)   # checked before torch loads
    threads = args.threads or os.cpu_count() or 1

    if args.rect and imgsz_multiple(yaml_path) != 32:
        logger.warning("--rect: MLCA trains on non-square maps it never sees after a square export")

    from tomato_edge_tools._ultralytics_offline import offline_ultralytics, set_offline_env

    set_offline_env()  # before ultralytics is imported
    import torch

    torch.set_num_threads(threads)
    from ultralytics import YOLO

    import tomato_edge_models.fastmlca  # noqa: F401 - registers C2f_Faster and MLCA
    from tomato_edge_tools._ultralytics_trainer import stem_trainer

    overrides = _overrides(args, data, name)
    overrides.update(_extra_hyp(args.hyp))
    if resume is not None:
        logger.info("resuming %s", resume)
        model = YOLO(str(resume), task="detect")
        # ultralytics lets imgsz, batch, device and close_mosaic given on resume override
        # the run's own; pass only what was asked for, or this command's defaults (batch
        # 64, say) would silently change an interrupted run.
        keep = {"data", "project", "name", "exist_ok", "plots"}
        overrides = {k: v for k, v in overrides.items() if k in keep}
        overrides.update(_extra_hyp(args.hyp))
        if args.device is not None:
            overrides["device"] = args.device
        overrides["resume"] = str(resume)
    else:
        logger.info("training %s (%s) at %d px for %d epochs, batch %d, seed %d",
                    args.arch, yaml_path.name, args.imgsz, args.epochs, args.batch, args.seed)
        model = YOLO(str(yaml_path), task="detect")
    with offline_ultralytics(threads=threads):
        metrics = model.train(trainer=stem_trainer(NORMALISATIONS[args.colour_balance]), **overrides)
    summary = _summary(model.trainer, metrics)
    logger.info("best checkpoint: %s", summary["best"])
    print(json.dumps(summary))
    return 0

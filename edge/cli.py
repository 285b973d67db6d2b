"""The ``tomato-edge`` command.

Subcommands are listed here by import path and imported only when invoked, so
``tomato-edge run`` never loads the train-time tools (torch, ultralytics) and a
missing optional extra is a clear error, not an ImportError at start-up.
A command module provides ``add_arguments(parser)`` and ``main(args) -> int``.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys

from edge.errors import ConfigError, TomatoEdgeError

logger = logging.getLogger(__name__)

EX_CONFIG = 78   # sysexits.h
EX_USAGE = 64
EX_SOFTWARE = 70

# (group, name) -> (module, one-line help). group None is a top-level command.
COMMANDS: dict[tuple[str | None, str], tuple[str, str]] = {
    (None, "run"): ("edge.service.run_cmd", "Run the appliance loop (--demo: synthetic camera, shipped model, simulated controller)."),
    (None, "record"): ("edge.camera.record_cmd", "Record the camera (a D455 or the synthetic one) to a librealsense .db3 file."),
    (None, "synth"): ("edge.sim.synth_cmd", "Write a synthetic YOLO data set with depth and ground truth."),
    (None, "calibrate-k"): ("tomato_edge_tools.calibrate_k", "Compute the secondary-extraction reference k from stems with complete depth."),
    (None, "config"): ("edge.config_cmd", "Check a config file, or print the defaults or the config reference."),
    ("model", "train"): ("tomato_edge_tools.train", "Train a FastMLCA-YOLOv8 or YOLOv8 stem detector (train extra)."),
    ("model", "export"): ("tomato_edge_tools.export", "Export a trained checkpoint to ONNX and OpenVINO IR with model cards (train extra)."),
    ("model", "quantise"): ("tomato_edge_tools.quantise", "INT8 post-training quantisation with an accuracy gate (train extra)."),
    ("model", "train-ranker"): ("tomato_edge_tools.train_ranker", "Train the stem ranker of the picking path on synthetic scenes (train extra)."),
    ("model", "train-stem-map"): ("tomato_edge_tools.train_stem_map", "Train the stem map of the picking path on synthetic scenes (train extra)."),
    ("model", "eval"): ("tomato_edge_tools.evaluate", "P, R, mAP50, mAP50-95 of an ONNX or OpenVINO artefact on a data split."),
    ("eval", "picking"): ("tomato_edge_tools.eval_picking", "Picking-point success and depth error on synthetic scenes (oracle boxes)."),
    ("bench", "picking"): ("tomato_edge_tools.bench_picking", "Per-ROI time of the lean picking path against the reference path."),
    ("bench", "detector"): ("tomato_edge_tools.bench_detector", "Detector latency per backend and precision."),
    ("bench", "camera"): ("edge.camera.bench_cmd", "Frames per second of each camera source and the cost of alignment and each depth filter."),
    ("bench", "loop"): ("edge.service.bench_loop", "The appliance loop end to end: fps, latency per stage, CPU and memory."),
    ("bench", "synth"): ("edge.sim.bench", "Synthetic scenes per second on one core."),
    ("bench", "link"): ("firmware_link.bench", "Encode/decode time and wire size of the arm-controller protocol."),
}

GROUP_HELP = {
    "model": "Train, export, quantise and evaluate stem detectors.",
    "eval": "Accuracy evaluations.",
    "bench": "Speed benchmarks; each prints one JSON object as its last line.",
}


def setup_logging(level: str = "INFO") -> None:
    """Log to stdout, one line per record, which journald timestamps itself."""
    root = logging.getLogger()
    if not root.handlers:
        h = logging.StreamHandler(sys.stdout)
        h.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
        root.addHandler(h)
    root.setLevel(level)


def _load(module: str):
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as e:
        missing = e.name or "?"
        hint = ""
        if missing.split(".")[0] in {"torch", "torchvision", "ultralytics", "onnx", "onnxslim", "nncf"}:
            hint = ' (install the train extra: pip install "tomato-edge[train]")'
        elif missing.split(".")[0] in {"openvino", "pyrealsense2", "pymodbus"}:
            hint = ' (install the appliance extra: pip install "tomato-edge[appliance]")'
        elif missing.startswith("tomato_edge_"):
            hint = " (train-time tools ship with the source tree; install from a checkout)"
        raise SystemExit(f"tomato-edge: this command needs {missing!r}, which is not installed{hint}") from None


def build_parser(only: tuple[str | None, str] | None = None) -> argparse.ArgumentParser:
    """Build the parser; with ``only``, import just that command's module."""
    parser = argparse.ArgumentParser(prog="tomato-edge", description=__doc__.split("\n")[0])
    parser.add_argument("--log-level", default=None, choices=["DEBUG", "INFO", "WARNING", "ERROR"],
                        help="override the config's logging level")
    top = parser.add_subparsers(dest="command", metavar="COMMAND")
    groups: dict[str, argparse._SubParsersAction] = {}
    for (group, name), (module, help_) in COMMANDS.items():
        if group is None:
            sub = top.add_parser(name, help=help_, description=help_)
        else:
            if group not in groups:
                gp = top.add_parser(group, help=GROUP_HELP[group], description=GROUP_HELP[group])
                groups[group] = gp.add_subparsers(dest="subcommand", metavar="SUBCOMMAND")
            sub = groups[group].add_parser(name, help=help_, description=help_)
        sub.set_defaults(_key=(group, name))
        if only == (group, name):
            _load(module).add_arguments(sub)
    return parser


def _which(argv: list[str]) -> tuple[str | None, str] | None:
    words = [a for a in argv if not a.startswith("-")]
    if not words:
        return None
    if (None, words[0]) in COMMANDS:
        return (None, words[0])
    if len(words) > 1 and (words[0], words[1]) in COMMANDS:
        return (words[0], words[1])
    return None


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    key = _which(argv)
    parser = build_parser(only=key)
    args = parser.parse_args(argv)
    if getattr(args, "_key", None) is None:
        # `tomato-edge` or `tomato-edge model` alone: show what there is.
        if args.command in GROUP_HELP:
            parser.parse_args([args.command, "--help"])
        parser.print_help()
        return EX_USAGE
    setup_logging(args.log_level or "INFO")
    module = _load(COMMANDS[args._key][0])
    try:
        return int(module.main(args) or 0)
    except ConfigError as e:
        print(f"tomato-edge: {e}", file=sys.stderr)
        return EX_CONFIG
    except TomatoEdgeError as e:
        print(f"tomato-edge: {type(e).__name__}: {e}", file=sys.stderr)
        return EX_SOFTWARE
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())

"""The ``tomato-edge`` command.

Subcommands are listed here by import path and imported only when invoked, so
``tomato-edge run`` never loads the train-time tools (torch, ultralytics) and a
missing optional extra is a clear error, not an ImportError at start-up.
A command module provides ``add_arguments(parser)`` and ``main(args) -> int``.
Every error a command raises on purpose ends here, as one line on stderr and the
exit status :data:`edge.errors.EXIT_STATUS` gives its family. Logs go to stderr
and data to stdout, so ``tomato-edge run | jq`` sees only data.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys

from edge.errors import EX_PIPE, EX_USAGE, ConfigError, DependencyError, UsageError, exit_status_of

logger = logging.getLogger(__name__)

# (group, name) -> (module, one-line help). group None is a top-level command.
COMMANDS: dict[tuple[str | None, str], tuple[str, str]] = {
    (None, "run"): ("edge.service.run_cmd", "Run the appliance loop (--demo: synthetic camera, shipped model, simulated controller)."),
    (None, "record"): ("edge.camera.record_cmd", "Record the camera (a D455 or the synthetic one) to a librealsense .db3 file."),
    (None, "synth"): ("edge.sim.synth_cmd", "Write a synthetic YOLO data set with depth and ground truth."),
    (None, "calibrate-k"): ("tomato_edge_tools.calibrate_k", "Compute the secondary-extraction reference k from stems with complete depth."),
    (None, "detect"): ("edge.operator.detect_cmd", "Run the detector and the picking path on photos (optionally with depth) or a recording; annotated images, CSV and JSON."),
    (None, "report"): ("tomato_edge_tools.report_cmd", "One self-contained HTML page: detection and picking figures, worst misses, latency."),
    (None, "doctor"): ("edge.operator.doctor", "Check this machine before the season: camera, USB, serial port, model, runtime, watchdog, disk, config."),
    ("calibrate", "extrinsic"): ("edge.operator.calibrate_extrinsic", "Camera-to-base transform (T_base_cam) from point pairs measured in both frames."),
    (None, "config"): ("edge.config_cmd", "Check a config file, or print the defaults or the config reference."),
    ("model", "train"): ("tomato_edge_tools.train", "Train a FastMLCA-YOLOv8 or YOLOv8 stem detector (train extra)."),
    ("model", "export"): ("tomato_edge_tools.export", "Export a trained checkpoint to ONNX and OpenVINO IR with model cards (train extra)."),
    ("model", "quantise"): ("tomato_edge_tools.quantise", "INT8 post-training quantisation with an accuracy gate (train extra)."),
    ("model", "train-ranker"): ("tomato_edge_tools.train_ranker", "Train the stem ranker of the picking path on synthetic scenes (train extra)."),
    ("model", "train-stem-map"): ("tomato_edge_tools.train_stem_map", "Train the stem map of the picking path on synthetic scenes (train extra)."),
    ("model", "install"): ("edge.deploy.install_cmd", "Install a model artefact into the appliance's versioned store, verified on this machine."),
    ("model", "list"): ("edge.deploy.list_cmd", "List the installed models with their provenance; marks the active one."),
    ("model", "activate"): ("edge.deploy.activate_cmd", "Make an installed model the active one (the service picks it up on reload)."),
    ("model", "rollback"): ("edge.deploy.rollback_cmd", "Return to the previously active model."),
    ("model", "eval"): ("tomato_edge_tools.evaluate", "P, R, mAP50, mAP50-95 of an ONNX or OpenVINO artefact on a data split."),
    ("eval", "picking"): ("tomato_edge_tools.eval_picking", "Picking-point success and depth error on synthetic scenes (oracle boxes)."),
    ("eval", "end-to-end"): ("tomato_edge_tools.eval_end_to_end", "The detector's boxes into the picking path: pick success and target precision per condition."),
    ("eval", "compare"): ("tomato_edge_tools.compare_stems", "Pair two --per-stem files stem by stem: what changed, and whether it is beyond chance (exact McNemar)."),
    ("eval", "tracking"): ("tomato_edge_tools.eval_tracking", "Single-frame against fused depth and id stability of the stem tracker on synthetic sequences."),
    ("bench", "picking"): ("tomato_edge_tools.bench_picking", "Per-ROI time of the lean picking path against the reference path."),
    ("bench", "detector"): ("tomato_edge_tools.bench_detector", "Detector latency per backend and precision."),
    ("bench", "camera"): ("edge.camera.bench_cmd", "Frames per second of each camera source and the cost of alignment and each depth filter."),
    ("bench", "openvino-async"): ("tomato_edge_tools.bench_openvino_async", "The shipped IR's throughput: one synchronous request against two asynchronous ones."),
    ("bench", "loop"): ("edge.service.bench_loop", "The appliance loop end to end: fps, latency per stage, CPU and memory."),
    ("bench", "synth"): ("edge.sim.bench", "Synthetic scenes per second on one core."),
    ("bench", "link"): ("firmware_link.bench", "Encode/decode time and wire size of the arm-controller protocol."),
}

GROUP_HELP = {
    "model": "Train, export, quantise and evaluate stem detectors.",
    "eval": "Accuracy evaluations.",
    "calibrate": "Calibrations of the camera against the robot.",
    "bench": "Speed benchmarks; each prints one JSON object as its last line.",
}


# sd-daemon.h: a "<N>" line prefix is the syslog priority journald files the line under.
_SYSLOG_PRIORITY = ((logging.CRITICAL, 2), (logging.ERROR, 3), (logging.WARNING, 4), (logging.INFO, 6))
_SYSLOG_DEBUG = 7


def syslog_priority(levelno: int) -> int:
    """The syslog priority of a logging level: 3 error, 4 warning, 6 info, 7 debug.

    Examples
    --------
    >>> syslog_priority(logging.WARNING), syslog_priority(logging.DEBUG)
    (4, 7)
    """
    for level, priority in _SYSLOG_PRIORITY:
        if levelno >= level:
            return priority
    return _SYSLOG_DEBUG


def stderr_is_journal(stream=None, environ=None) -> bool:
    """Whether ``stream`` (default: sys.stderr) is systemd's journal stream.

    systemd sets ``JOURNAL_STREAM=<device>:<inode>`` for a service whose output
    goes to the journal; a child whose stderr was redirected elsewhere inherits the
    variable, so the stream's own device and inode are compared with it.
    """
    stream = sys.stderr if stream is None else stream
    value = (os.environ if environ is None else environ).get("JOURNAL_STREAM", "")
    try:
        device, inode = (int(part) for part in value.split(":"))
        st = os.fstat(stream.fileno())
    except (ValueError, OSError, AttributeError):
        return False
    return (st.st_dev, st.st_ino) == (device, inode)


class JournalFormatter(logging.Formatter):
    """Each line of a record prefixed with its syslog priority; journald adds the time."""

    def __init__(self) -> None:
        super().__init__("%(name)s: %(message)s")

    def format(self, record: logging.LogRecord) -> str:
        prefix = f"<{syslog_priority(record.levelno)}>"
        return "\n".join(prefix + line for line in super().format(record).split("\n"))


class _StderrHandler(logging.StreamHandler):
    """Writes to whatever ``sys.stderr`` is when a record comes (as logging.lastResort)."""

    def __init__(self) -> None:
        super().__init__(sys.stderr)

    @property
    def stream(self):
        return sys.stderr

    @stream.setter
    def stream(self, _value) -> None:
        pass


def setup_logging(level: str = "INFO") -> None:
    """Log to stderr, one line per record; under journald with the priority, else with the time."""
    root = logging.getLogger()
    handler = next((h for h in root.handlers if isinstance(h, _StderrHandler)), None)
    if handler is None:
        handler = _StderrHandler()
        root.addHandler(handler)
    if stderr_is_journal():
        handler.setFormatter(JournalFormatter())
    else:
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root.setLevel(level)


def report(message: str) -> None:
    """A command's final error on stderr, each line at error priority under journald."""
    prefix = f"<{syslog_priority(logging.ERROR)}>" if stderr_is_journal() else ""
    if not message.startswith("tomato-edge"):
        message = f"tomato-edge: {message}"
    print("\n".join(prefix + line for line in message.split("\n")), file=sys.stderr, flush=True)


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
        raise DependencyError(f"this command needs {missing!r}, which is not installed{hint}") from None


class _Parser(argparse.ArgumentParser):
    """argparse's parser, but a bad command line exits EX_USAGE (64), not 2."""

    def error(self, message: str):
        self.print_usage(sys.stderr)
        self.exit(EX_USAGE, f"{self.prog}: error: {message}\n")


def _add_global_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--log-level", default=None, choices=["DEBUG", "INFO", "WARNING", "ERROR"],
                        help="override the config's logging level")


def build_parser(only: tuple[str | None, str] | None = None) -> argparse.ArgumentParser:
    """Build the parser; with ``only``, import just that command's module."""
    parser = _Parser(prog="tomato-edge", description=__doc__.split("\n")[0])
    _add_global_options(parser)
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


def _global_options_with_a_value() -> list[str]:
    parser = argparse.ArgumentParser(add_help=False)
    _add_global_options(parser)
    return [s for a in parser._actions if a.nargs != 0 for s in a.option_strings]


def _takes_a_value(arg: str, options: list[str]) -> bool:
    """``arg`` is a global option, or an abbreviation argparse accepts, whose value follows it."""
    if "=" in arg or not arg.startswith("--"):
        return arg in options
    return any(o.startswith(arg) for o in options)


def _which(argv: list[str]) -> tuple[str | None, str] | None:
    """The (group, name) of the command ``argv`` asks for, without parsing its options.

    The values of the global options before the command word are skipped, so that
    ``--log-level DEBUG run`` finds ``run``, not ``DEBUG``.
    """
    options = _global_options_with_a_value()
    words: list[str] = []
    skip = False
    for arg in argv:
        if skip:
            skip = False
        elif arg == "--":
            break
        elif arg.startswith("-"):
            skip = not words and _takes_a_value(arg, options)
        else:
            words.append(arg)
    if not words:
        return None
    if (None, words[0]) in COMMANDS:
        return (None, words[0])
    if len(words) > 1 and (words[0], words[1]) in COMMANDS:
        return (words[0], words[1])
    return None


def _run(key: tuple[str | None, str], args: argparse.Namespace) -> int:
    """Run a command; an error of a family in the exit-status table becomes its status."""
    try:
        return int(_load(COMMANDS[key][0]).main(args) or 0)
    except SystemExit as e:
        # A command refuses its arguments with SystemExit("message"), as argparse does.
        if not isinstance(e.code, str):
            raise
        report(e.code)
        return EX_USAGE
    except BaseException as e:
        status = exit_status_of(e)
        if status is None:
            raise
        if isinstance(e, (UsageError, ConfigError, DependencyError)):  # the message says it all
            report(str(e))
        elif isinstance(e, Exception):
            report(f"{type(e).__name__}: {e}")
        return status


def main(argv: list[str] | None = None) -> int:
    """Run one command line; its exit status (the families of :data:`edge.errors.EXIT_STATUS`).

    A reader that closes stdout early (``| head``) ends the command quietly with the
    status a SIGPIPE would give (141), not a traceback: the data it wanted has gone.
    """
    try:
        status = _main(argv)
        sys.stdout.flush()
        return status
    except BrokenPipeError:
        # Point stdout at /dev/null so the interpreter's last flush does not fail again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EX_PIPE


def _main(argv: list[str] | None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        parser = build_parser(only=_which(argv))
    except DependencyError as e:
        report(str(e))
        return exit_status_of(e)
    args = parser.parse_args(argv)
    if getattr(args, "_key", None) is None:
        # `tomato-edge` or `tomato-edge model` alone: show what there is.
        if args.command in GROUP_HELP:
            parser.parse_args([args.command, "--help"])
        parser.print_help()
        return EX_USAGE
    setup_logging(args.log_level or "INFO")
    return _run(args._key, args)


if __name__ == "__main__":
    sys.exit(main())

"""``tomato-edge run``: the appliance, from the config or on the embedded demo defaults.

``--config FILE`` runs what the file says (under systemd, ``/etc/tomato-edge/config.yaml``).
``--demo`` runs the same loop with the synthetic camera, the shipped model and a
simulated controller on a pseudo-terminal pair that prints the targets it decodes.
Per-frame JSON lines (``--demo`` or ``--frame-lines``) and the closing summary go to
stdout; logs go to stderr. SIGTERM and SIGINT stop the loop after the frame in hand.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib.util
import json
import logging
import signal
import threading

from edge.config import AppConfig, load_config
from edge.errors import UsageError
from edge.service.loop import Appliance, FrameRecord
from edge.types import Detections
from firmware_link.messages import State

logger = logging.getLogger(__name__)

DEMO_FRAMES = 20


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", metavar="FILE", help="YAML config (every key has a default)")
    p.add_argument("--demo", action="store_true",
                   help="synthetic camera, shipped model and a simulated controller on a pty pair")
    p.add_argument("--frames", type=int, default=None,
                   help=f"stop after N frames (demo default {DEMO_FRAMES}; else service.max_frames)")
    p.add_argument("--frame-lines", action="store_true",
                   help="print one JSON line per frame on stdout (always on with --demo)")


class _Printer:
    """Writes JSON lines to stdout from the loop and the controller threads, whole."""

    def __init__(self) -> None:
        self._lock = threading.Lock()

    def __call__(self, obj: dict) -> None:
        with self._lock:
            print(json.dumps(obj), flush=True)


def _frame_line(rec: FrameRecord) -> dict:
    return {"seq": rec.seq, "detections": rec.detections, "state": rec.state, "published": rec.published,
            "targets": [{"id": t.track_id, "xyz_base_mm": [round(c, 1) for c in t.xyz_base_mm],
                         "score": round(t.score, 3), "frames_fused": t.frames_fused} for t in rec.targets],
            "ms": round(rec.latency_ms, 1)}


def _demo_config(cfg: AppConfig, port: str) -> AppConfig:
    """The demo's parts: the synthetic camera (each scene held for 10 frames, as the arm
    approaches, so tracks confirm) and a framed link to the simulated controller."""
    camera = cfg.camera.model_copy(update={"source": "synthetic", "synthetic_sequence_frames": 10,
                                           "synthetic_approach_mm_per_frame": 1.0})
    link = cfg.link.model_copy(update={"protocol": "framed", "port": port})
    return cfg.model_copy(update={"camera": camera, "link": link})


def _detector(cfg: AppConfig, camera, holder: list[Appliance], demo: bool):
    """Build the detector; the demo alone may fall back to true boxes, and only without a runtime."""
    from edge.detect.registry import BACKENDS, build_detector

    def truth() -> Detections:
        frame = holder[0].current_frame if holder else None
        scene = camera.scene_of(frame.seq) if frame is not None else None
        return Detections.from_boxes([s.box_xyxy_px for s in scene.labelled] if scene else [])

    runtime = BACKENDS.get(cfg.detector.backend)
    if demo and runtime is not None and runtime.runtime and importlib.util.find_spec(runtime.runtime) is None:
        logger.warning("the %s runtime is not installed (%s); the demo uses the synthetic camera's "
                       "true boxes instead of the model", runtime.runtime, runtime.install)
        cfg = cfg.model_copy(update={"detector": cfg.detector.model_copy(update={"backend": "oracle"})})
    return cfg, build_detector(cfg.detector, ground_truth=truth)


def _install_signals(app: Appliance) -> None:
    def stop(signum, _frame):
        app.request_stop(f"signal {signal.Signals(signum).name}")

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    # systemctl reload sends SIGHUP: switch to the active model (edge.deploy), never die of it.
    signal.signal(signal.SIGHUP, lambda *_: app.request_reload())


def _summary(app: Appliance, cfg: AppConfig, controller) -> dict:
    t = app.totals
    counters = app.link.counters()
    out = {"summary": {"frames": t.frames, "detections": t.detections, "measured": t.measured, "targets": t.targets,
                       "targets_published": t.targets_published, "faults": t.faults,
                       "frames_not_published": t.frames_not_published},
           "no_target_reasons": t.no_target_reasons, "backend": cfg.detector.backend,
           "stop": app.stop_reason, "loop": app.summary(),
           "link": {"protocol": cfg.link.protocol, "up_at_end": app.link.is_up,
                    "target_messages_published": counters.targets_published,
                    "target_messages_sent": counters.targets_sent, "reconnects": counters.reconnects,
                    "commands_received": counters.commands_received}}
    for name in ("port_open", "port_open_failures", "last_port_error"):
        if hasattr(counters, name):
            out["link"][name] = getattr(counters, name)
    if controller is not None:
        last = controller.last_status
        out["controller"] = {"targets_messages_received": controller.targets_frames,
                             "last_status_state": State(last.state).name.lower() if last else None}
    return out


def main(args: argparse.Namespace) -> int:
    cfg = load_config(args.config)
    if args.frames is not None and args.frames < 1:
        raise UsageError(f"--frames must be at least 1, got {args.frames}")
    limit = args.frames if args.frames is not None else (DEMO_FRAMES if args.demo else cfg.service.max_frames)
    logging.getLogger().setLevel(args.log_level or cfg.service.log_level)
    printer = _Printer()
    with contextlib.ExitStack() as stack:
        controller = None
        if args.demo:
            from edge.service.sim_controller import SimulatedController

            controller = stack.enter_context(SimulatedController(
                lambda seq, _t, pts, _r: printer({"controller_received": {
                    "frame_seq": seq, "targets_mm": [[round(c, 1) for c in p[:3]] for p in pts],
                    "track_ids": [p[4] for p in pts]}})))
            cfg = _demo_config(cfg, controller.port)
        on_frame = (lambda rec: printer(_frame_line(rec))) if args.demo or args.frame_lines else None
        app = build_appliance(cfg, demo=args.demo, on_frame=on_frame, stack=stack)
        _install_signals(app)
        app.run(limit)
        printer(_summary(app, app.config, controller))
    return 0


def build_appliance(cfg: AppConfig, *, demo: bool, on_frame, stack: contextlib.ExitStack) -> Appliance:
    """Build and open every part the config names; ``stack`` closes the camera and notifier."""
    from edge.camera import open_camera
    from edge.picking import warm_up
    from edge.picking.pipeline import pick
    from edge.service.notify import Notifier
    from firmware_link.api import open_link

    holder: list[Appliance] = []
    camera = open_camera(cfg.camera)
    source = None
    if not demo:   # the demo runs the shipped model; a service the store's active one
        from edge.deploy.source import StoreDetectorSource

        source = StoreDetectorSource(cfg.detector, cfg.deploy)
        cfg = cfg.model_copy(update={"detector": source.active_detector_config()})
    cfg, detector = _detector(cfg, camera, holder, demo)
    detector = source.track(detector) if source is not None else detector
    # The ranker only runs on the K-means path, which the stem map replaces.
    warm_up(cfg.picking.feature_space, stem_map=cfg.picking.stem_map,
            stem_ranker=cfg.picking.stem_ranker if cfg.picking.stem_map is None else None)
    link = open_link(cfg.link)
    camera.open()
    stack.callback(camera.close)
    notifier = stack.enter_context(Notifier.from_env())
    app = Appliance(cfg, camera=camera, detector=detector, link=link, notifier=notifier,
                    pick_fn=lambda frame, dets: pick(frame, dets, cfg.picking, cfg.geometry), on_frame=on_frame,
                    detector_source=source)
    holder.append(app)
    if cfg.service.status_http is not None:   # the read-only live view, off by default
        from edge.service.live_view import attach

        attach(app, stack)
    return app

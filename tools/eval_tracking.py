"""``tomato-edge eval tracking``: single-frame against fused depth, and id stability, on synthetic sequences.

The synthetic camera serves each scene (of ``--condition``, the default scenes
unless named) for ``--frames`` frames with fresh sensor noise in each, the camera
``--approach-mm-per-frame`` nearer the plants each frame (the arm approaching).
Each frame's labelled stems' true boxes go to :func:`edge.picking.pick` (an oracle
detector), and the results to two trackers:

* ``fused``: told the camera's pose per frame as ``T_base_cam`` (the configured
  hand-eye transform times the camera's travel, as the arm reports it), so a stem
  stands still in the base frame;
* ``nopose_fused``: not told it, taking the picking path's ``xyz_base_mm`` (fixed
  hand-eye transform), so the approach looks like the stems moving; with
  ``tracking.motion: auto`` such frames are fused by the constant-velocity fit.

Scoring, at the last frame of each sequence, over the stems labelled there, with
:mod:`tomato_edge_tools.eval_picking`'s criteria: the single-frame result against
the fused point of the stem's track (the last track the stem was associated with,
if still live and confirmed), brought back into that frame's camera with the pose
its tracker used and projected for the on-mask test. ``*_depth_within_2_5mm`` is
over the stems given a point, as ``eval picking`` counts it; ``*_of_all`` over
all stems. ``*_no_valid_depth`` is the share of stems that reached the depth step
(OK or no valid depth) and got no point.

Id metrics over every frame: the truth identity of a stem within a sequence is
found by matching its true base-frame point to the sequence's stems; an id switch
is a stem's track id changing from its previous one, a fragment each track id of a
stem beyond its first, a merge each true stem of a track beyond its first; all per
100 stem-frames (labelled stems over frames).
Sequences are a gap of more than ``tracking.max_age_s`` apart in capture time, so
one tracker runs over all of them. ``tracker_ms_p50`` is the median CPU time
(``time.thread_time``) of one ``update`` of the posed tracker. The last stdout
line is one JSON object; a progress bar goes to stderr.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np

from tomato_edge_tools.eval_picking import (
    DZ_MM,
    ON_MASK_PX,
    WITHIN_3D_MM,
    mask_distance_px,
)

TRUTH_GATE_MM = 30.0   # a stem's true picking point moves along it as its visible extent changes


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--count", type=int, default=200, help="stems to score at sequences' last frames (default 200)")
    parser.add_argument("--seed", type=int, default=7000, help="seed of the first scene (default 7000)")
    parser.add_argument("--frames", type=int, default=10, help="frames per sequence (default 10)")
    parser.add_argument("--approach-mm-per-frame", type=float, default=1.0,
                        help="camera travel towards the plants per frame (default 1.0: a slow approach)")
    parser.add_argument("--condition", default="default", metavar="NAME",
                        help="scene condition of every sequence (default: the default scenes; names: edge.sim.conditions)")
    parser.add_argument("--config", default=None, help="YAML config whose camera, picking, geometry (and tracking) are used")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a tracking field, e.g. --set min_confirmations=2 (repeatable)")
    parser.add_argument("--json", action="store_true", help="print only the JSON summary on stdout")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def tracking_config(config, overrides: list[str]):
    """The tracking section of ``config`` (defaults where it has none) with ``overrides`` applied."""
    import pydantic
    import yaml

    from edge.errors import ConfigError
    from edge.track import TrackingConfig

    base = getattr(config, "tracking", None) or TrackingConfig()
    data = base.model_dump()
    for item in overrides:
        key, sep, value = item.partition("=")
        if not sep:
            raise ConfigError(f"--set wants KEY=VALUE, got {item!r}")
        data[key.strip()] = yaml.safe_load(value)
    try:
        return TrackingConfig(**data)
    except pydantic.ValidationError as e:
        raise ConfigError(f"tracking override refused: {e}") from None


def travel(T_cfg: np.ndarray, offset_mm: float) -> np.ndarray:
    """The camera's pose after moving ``offset_mm`` along its own +z from the pose ``T_cfg``."""
    step = np.eye(4)
    step[2, 3] = offset_mm
    return T_cfg @ step


def apply(T: np.ndarray, xyz) -> np.ndarray:
    """The point ``xyz`` moved by the 4x4 transform ``T``."""
    return T[:3, :3] @ np.asarray(xyz, dtype=np.float64) + T[:3, 3]


def score(truth, uv, xyz_cam) -> tuple[bool, bool, float]:
    """(on mask, within 10 mm, |dz|) of one point against its stem, as ``eval picking`` scores it."""
    err = np.asarray(xyz_cam, dtype=np.float64) - np.asarray(truth.pick_xyz_cam_mm)
    near = mask_distance_px(truth.mask, float(uv[0]), float(uv[1])) <= ON_MASK_PX
    return near, float(np.linalg.norm(err)) <= WITHIN_3D_MM, abs(float(err[2]))


@dataclass
class Tally:
    """One variant's scores over the stems."""

    n: int = 0
    success: int = 0
    no_depth: int = 0
    dz: list[float] = field(default_factory=list)

    def add(self, truth, point, reached_depth: bool) -> None:
        """``point``: (uv, xyz_cam) or None."""
        self.n += 1
        if point is None:
            self.no_depth += reached_depth
            return
        near, close, dz = score(truth, *point)
        self.success += near and close
        self.dz.append(dz)

    def summary(self, prefix: str) -> dict:
        dz = np.asarray(self.dz)
        within = int(np.sum(dz <= DZ_MM))
        return {f"{prefix}_depth_within_2_5mm": round(within / dz.size, 4) if dz.size else 0.0,
                f"{prefix}_depth_within_2_5mm_of_all": round(within / self.n, 4) if self.n else 0.0,
                f"{prefix}_pick_success": round(self.success / self.n, 4) if self.n else 0.0,
                f"{prefix}_no_valid_depth": round(self.no_depth / self.n, 4) if self.n else 0.0,
                f"{prefix}_depth_abs_err_mm_median": round(float(np.median(dz)), 3) if dz.size else None}


@dataclass
class IdLog:
    """Track ids given to each true stem, frame by frame, for switches and fragments."""

    stem_frames: int = 0
    ids: dict = field(default_factory=lambda: defaultdict(list))

    def add(self, truth_id, track_id) -> None:
        if track_id is not None:
            self.ids[truth_id].append(track_id)

    def summary(self, prefix: str) -> dict:
        switches = sum(sum(a != b for a, b in zip(v[:-1], v[1:], strict=True)) for v in self.ids.values())
        fragments = sum(len(set(v)) - 1 for v in self.ids.values())
        stems_of: dict = defaultdict(set)
        for g, v in self.ids.items():
            for tid in v:
                stems_of[tid].add(g)
        merges = sum(len(g) - 1 for g in stems_of.values())
        per = 100.0 / self.stem_frames if self.stem_frames else 0.0
        return {f"{prefix}id_switches_per_100": round(switches * per, 3),
                f"{prefix}fragmented_per_100": round(fragments * per, 3),
                f"{prefix}merged_per_100": round(merges * per, 3)}


def match_truth(known: list[np.ndarray], points: list[np.ndarray]) -> list[int]:
    """Truth ids of ``points`` (base frame): the known stem each is, new ones appended to ``known``."""
    from scipy.optimize import linear_sum_assignment

    ids = [-1] * len(points)
    if known and points:
        cost = np.array([[float(np.linalg.norm(p - k)) for k in known] for p in points])
        for r, c in zip(*linear_sum_assignment(cost), strict=True):
            if cost[r, c] <= TRUTH_GATE_MM:
                ids[r] = int(c)
    for i, p in enumerate(points):
        if ids[i] < 0:
            known.append(p)
            ids[i] = len(known) - 1
    return ids


class _Variant:
    """A tracker, how it is fed, what it has given each stem, and its scores."""

    def __init__(self, name: str, tracker, posed: bool) -> None:
        self.name, self.tracker, self.posed = name, tracker, posed
        self.tally, self.idlog = Tally(), IdLog()
        self.last_track: dict = {}
        self.targets: dict = {}
        self.by_result: dict = {}

    def update(self, seq: int, t_s: float, results, T_k) -> float:
        # This thread's CPU time: the wall clock of a shared machine counts other processes, and
        # the process's CPU time counts the picking path's runtime threads still spinning.
        t0 = time.thread_time()
        out = self.tracker.update(seq, t_s, results, T_base_cam=T_k if self.posed else None)
        dt_ms = (time.thread_time() - t0) * 1e3
        self.targets = {t.track_id: t for t in out}
        self.by_result = {t.result_index: t.track_id for t in out if t.result_index is not None}
        return dt_ms

    def log_ids(self, truth_keys) -> None:
        """Log the track of each of a frame's stems, ``truth_keys[i]`` being result i's true stem."""
        self.idlog.stem_frames += len(truth_keys)
        for i, g in enumerate(truth_keys):
            tid = self.by_result.get(i)
            self.idlog.add(g, tid)
            if tid is not None:
                self.last_track[g] = tid

    def fused_point(self, g, T_used: np.ndarray, intr):
        """(uv, xyz_cam) of stem ``g``'s fused point in the current camera, or None."""
        from edge.sim.camera_model import project_points

        t = self.targets.get(self.last_track.get(g))
        if t is None or t.xyz_base_mm is None:
            return None
        cam = apply(np.linalg.inv(T_used), t.xyz_base_mm)
        uv = project_points(cam[None, :], intr)[0]
        return uv, cam


@dataclass(frozen=True)
class SeqFrame:
    """One frame of a sequence as the evaluation sees it."""

    seq: int
    t_capture_s: float
    T_base_cam: np.ndarray       # the camera's true pose
    intrinsics: object
    stems: list                  # the labelled StemTruths, also the oracle's boxes
    results: list                # pick's results, one per stem


def iter_sequences(config, options, *, seed: int, frames: int, approach_mm: float, gap_s: float):
    """Yield each synthetic sequence as a list of :class:`SeqFrame`, picked, for ever."""
    from edge.camera.synthetic import SyntheticCamera
    from edge.picking import pick
    from edge.types import Detections

    cam_cfg = config.camera.model_copy(update={"seed": seed, "synthetic_sequence_frames": frames,
                                               "synthetic_approach_mm_per_frame": approach_mm, "synthetic_bank": 0})
    period_s = 1.0 / cam_cfg.fps
    T_cfg = np.asarray(config.geometry.T_base_cam, dtype=np.float64)
    n_seq = 0
    with SyntheticCamera(cam_cfg, options, pace=False) as cam:
        while True:
            out = []
            for k in range(frames):
                frame = cam.read()
                stems = cam.scene_of(frame.seq).labelled
                results = pick(frame, Detections.from_boxes([s.box_xyxy_px for s in stems]),
                               config.picking, config.geometry) if stems else []
                # Capture times as the camera's rate gives them, not as slow rendering does.
                t_s = n_seq * (frames * period_s + gap_s) + k * period_s
                out.append(SeqFrame(frame.seq, t_s, travel(T_cfg, k * approach_mm), frame.intrinsics, stems, results))
            n_seq += 1
            yield out


def evaluate(count: int, seed: int, config, tracking, options, *, frames: int, approach_mm: float,
             progress: bool = True, sequences=None) -> dict:
    """Run both trackers on synthetic sequences until ``count`` stems are scored.

    ``sequences``, an iterable of lists of :class:`SeqFrame`, replaces the rendered
    ones (to rerun the trackers on sequences kept from an earlier run).
    """
    from tqdm import tqdm

    from edge.track import Tracker
    from edge.types import PickStatus

    period_s = 1.0 / config.camera.fps
    T_cfg = np.asarray(config.geometry.T_base_cam, dtype=np.float64)
    if sequences is None:
        sequences = iter_sequences(config, options, seed=seed, frames=frames, approach_mm=approach_mm,
                                   gap_s=2.0 * tracking.max_age_s + 1.0)
    variants = [_Variant("fused", Tracker(tracking), True), _Variant("nopose_fused", Tracker(tracking), False)]
    single = Tally()
    times_ms: list[float] = []
    n_frames = n_seq = 0
    bar = tqdm(total=count, file=sys.stderr, disable=not progress, desc="eval tracking", unit="stem")
    for seq_frames in sequences:
        if single.n >= count:
            break
        known: list[np.ndarray] = []
        for v in variants:
            v.last_track = {}
        for f in seq_frames:
            truth_ids = match_truth(known, [apply(f.T_base_cam, s.pick_xyz_cam_mm) for s in f.stems])
            keys = [(n_seq, g) for g in truth_ids]
            for v in variants:
                dt = v.update(f.seq, f.t_capture_s, f.results, f.T_base_cam)
                if v.posed:
                    times_ms.append(dt)
                v.log_ids(keys)
            n_frames += 1
        last = seq_frames[-1]
        for s, r, g in zip(last.stems, last.results, truth_ids, strict=True):
            reached = r.status in (PickStatus.OK, PickStatus.NO_VALID_DEPTH)
            single.add(s, (r.uv_px, r.xyz_cam_mm) if r.status is PickStatus.OK else None, reached)
            for v in variants:
                v.tally.add(s, v.fused_point((n_seq, g), last.T_base_cam if v.posed else T_cfg, last.intrinsics), reached)
        n_seq += 1
        bar.update(len(last.stems))
    bar.close()
    out = {"stems": single.n, "frames": n_frames, "sequences": n_seq, "frames_per_sequence": frames,
           "approach_mm_per_frame": approach_mm, "scored_at": "last frame of each sequence",
           "tracker_ms_p50": round(float(np.median(times_ms)), 4) if times_ms else None,
           "tracker_ms_p95": round(float(np.percentile(times_ms, 95)), 4) if times_ms else None,
           "fusion_latency_ms": round(tracking.min_confirmations * period_s * 1e3, 1),
           "stem_frames": variants[0].idlog.stem_frames, "seed": seed,
           "tracking": tracking.model_dump(), "counters": vars(variants[0].tracker.counters())}
    out.update(single.summary("single"))
    for v in variants:
        out.update(v.tally.summary(v.name))
        out.update(v.idlog.summary("" if v.name == "fused" else "nopose_"))
    return out


def main(args) -> int:
    from edge.sim.conditions import condition
    from tomato_edge_tools.eval_picking import build_config

    if args.count < 1 or args.frames < 1:
        print("tomato-edge eval tracking: --count and --frames must be >= 1", file=sys.stderr)
        return 64
    if not 0.0 <= args.approach_mm_per_frame <= 50.0:
        print(f"tomato-edge eval tracking: --approach-mm-per-frame must be in [0, 50], got "
              f"{args.approach_mm_per_frame}", file=sys.stderr)
        return 64
    try:
        options = condition(args.condition)
    except ValueError as e:
        print(f"tomato-edge eval tracking: --condition: {e}", file=sys.stderr)
        return 64
    config = build_config(argparse.Namespace(config=args.config))
    tracking = tracking_config(config, args.set)
    t0 = time.perf_counter()
    out = evaluate(args.count, args.seed, config, tracking, options,
                   frames=args.frames, approach_mm=args.approach_mm_per_frame, progress=not args.no_progress)
    out["condition"] = args.condition
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    if not args.json:
        for key in ("stems", "single_depth_within_2_5mm", "fused_depth_within_2_5mm", "single_pick_success",
                    "fused_pick_success", "single_no_valid_depth", "fused_no_valid_depth",
                    "id_switches_per_100", "fragmented_per_100", "tracker_ms_p50"):
            print(f"{key}: {out[key]}")
    print(json.dumps(out, sort_keys=True))
    return 0

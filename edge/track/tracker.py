"""The tracker of picking targets: stable ids and depth fused over frames.

Each frame's picking results are associated with live tracks (see
:mod:`edge.track.associate`); each track keeps its recent measured points with
their depth source and fuses them (:mod:`edge.track.fusion`). A stem whose depth is
missing in a frame keeps its fused point, flagged ``depth_fresh=False``, while its
last depth is younger than ``max_age_s``; a point is published only once the track
has ``min_confirmations`` frames with a measured depth.

Frames of reference. Tracks live in the robot base frame. When the arm reports the
camera's pose for a frame, pass it as ``T_base_cam``: each measurement is then
``T_base_cam @ xyz_cam_mm``, and a stem standing still stays where it is however the
camera moves. Without it, the tracker takes ``xyz_base_mm`` as the picking path
computed it with the configured (fixed) hand-eye transform, so any motion of the
camera looks like motion of the stems. That is tolerated as far as the gates allow:
a stem keeps its id while, between two sightings, the unreported motion moves its
point by less than ``gate_mm`` (translation plus rotation times range) or leaves its
box an IoU of at least ``iou_min`` with the last one. A point beyond the gate is
taken for a depth outlier (the background read behind a thin stem) and left out;
after ``reseed_after`` such direct (D) depths in a row the track restarts its fusion
from the new points. A mean over the window would lag a drifting point by half
the window's travel, so frames without a pose are fused by a constant-velocity fit
(``tracking.motion: auto``), which follows the drift at some cost in noise; the
pose, where the arm reports it, is still the better answer.

Bad input never raises out of :meth:`Tracker.update`; it is counted in
:class:`TrackerCounters` and handled so: a frame whose ``frame_seq`` is not above the
last one's, or whose capture time is earlier or not finite, is refused and gives no
targets; a non-finite point or an unusable ``T_base_cam`` leaves the frame's
measurements without depth (associated by their boxes); a result that is no
PickResult or has an unusable box is dropped; a measurement that would open a
track in a full table is dropped.
"""

from __future__ import annotations

import logging
import math
from collections import deque
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from edge.track.associate import assign
from edge.track.fusion import fuse_points, fuse_points_moving
from edge.track.settings import TrackingConfig
from edge.types import PickResult, PickStatus, Target

logger = logging.getLogger(__name__)

Box = tuple[float, float, float, float]
Point = tuple[float, float, float]

#: Tolerance on the pose's orthonormality, det(R) = +1 and last row (as check_rigid's).
RIGID_ATOL = 1e-4


class SourceCounts(NamedTuple):
    """Frames of a track by the depth they had: direct (D), secondary (D1), none."""

    d: int = 0
    d1: int = 0
    none: int = 0


class TrackedTarget(NamedTuple):
    """One live track after a frame (a named tuple: one is made per track and frame, cheaply).

    ``xyz_base_mm`` is the fused point, set only once the track is ``confirmed`` and
    its last depth is younger than ``max_age_s``; ``depth_fresh`` says whether this
    frame itself measured the stem's depth. ``result_index`` is the position of the
    frame's result this track was associated with (None when unseen this frame).
    """

    track_id: int
    frame_seq: int
    t_capture_s: float
    xyz_base_mm: Point | None
    frames_fused: int
    confirmations: int
    confirmed: bool
    depth_fresh: bool
    result_index: int | None
    sources: SourceCounts
    box_xyxy_px: Box
    score: float
    t_last_seen_s: float


@dataclass
class TrackerCounters:
    """What the tracker did and refused, counted since it was made."""

    frames: int = 0
    stale_frames: int = 0         # frame_seq not above the last one, or capture time going back
    empty_frames: int = 0         # no usable measurement in the frame
    non_finite_points: int = 0    # a point that is not finite, kept as a measurement without depth
    bad_transforms: int = 0       # a T_base_cam that is not rigid; the frame's points go unused
    bad_results: int = 0          # not a PickResult, or a box that is not finite and ordered
    ignored_results: int = 0      # a result with no picking point (status neither OK nor no depth)
    table_full: int = 0           # a measurement that found no room for a new track
    gated_points: int = 0         # a point beyond gate_mm of its track (associated by the box), left out
    reseeds: int = 0              # tracks whose fusion restarted after reseed_after gated D points in a row
    tracks_created: int = 0
    tracks_dropped: int = 0       # aged out
    associations: int = 0


@dataclass(frozen=True)
class _Measurement:
    index: int
    box: Box
    xyz: Point | None
    source: str            # "D", "D1" or "none"
    score: float


class _Track:
    """A track's state; mutable, owned by the tracker."""

    __slots__ = ("track_id", "points", "weights", "box", "score", "t_seen", "t_depth", "confirmations",
                 "counts", "fused", "n_fused", "last_xyz", "seq_depth", "gated", "times")

    def __init__(self, track_id: int, window: int) -> None:
        self.track_id = track_id
        self.points: deque[Point] = deque(maxlen=window)
        self.weights: deque[float] = deque(maxlen=window)
        self.times: deque[float] = deque(maxlen=window)
        self.box: Box = (0.0, 0.0, 0.0, 0.0)
        self.score = 0.0
        self.t_seen = self.t_depth = -math.inf
        self.confirmations = 0
        self.counts = {"D": 0, "D1": 0, "none": 0}
        self.fused: Point | None = None
        self.n_fused = 0
        self.last_xyz: Point | None = None
        self.seq_depth = -1      # frame_seq of the last measured depth
        self.gated = 0           # points beyond the gate in a row

    def reference(self) -> Point | None:
        """The point new measurements are gated against."""
        return self.fused if self.fused is not None else self.last_xyz


def _box_of(res: PickResult) -> Box | None:
    try:
        b = tuple(float(c) for c in res.box_xyxy_px)
    except (TypeError, ValueError):
        return None
    if len(b) != 4 or not all(math.isfinite(c) for c in b) or b[2] < b[0] or b[3] < b[1]:
        return None
    return b  # type: ignore[return-value]


class Tracker:
    """Follows picking targets over frames; see the module notes.

    Parameters
    ----------
    config : TrackingConfig
        The ``tracking:`` section.

    Examples
    --------
    >>> from edge.types import PickResult, PickStatus
    >>> r = PickResult(PickStatus.OK, (10.0, 10.0, 20.0, 40.0), 0.9, uv_px=(15.0, 25.0), depth_mm=500.0,
    ...                depth_source="D", xyz_cam_mm=(1.0, 2.0, 500.0), xyz_base_mm=(1.0, 2.0, 500.0))
    >>> tr = Tracker(TrackingConfig(min_confirmations=2))
    >>> [t.confirmed for t in tr.update(0, 0.0, [r])], [t.confirmed for t in tr.update(1, 0.033, [r])]
    ([False], [True])
    """

    def __init__(self, config: TrackingConfig | None = None) -> None:
        self.config = config or TrackingConfig()
        self._tracks: list[_Track] = []
        self._next_id = 1
        self._last_seq: int | None = None
        self._last_t = -math.inf
        self._counters = TrackerCounters()
        self._moving = False          # this frame's points are fused by a constant-velocity fit

    def counters(self) -> TrackerCounters:
        """A snapshot of the counters."""
        return replace(self._counters)

    def __len__(self) -> int:
        return len(self._tracks)

    def reset(self) -> None:
        """Forget every track (after a fault, so nothing from before it is fused after it)."""
        self._tracks.clear()
        self._last_seq = None
        self._last_t = -math.inf

    def update(self, frame_seq: int, t_capture_s: float, results, T_base_cam=None) -> list[TrackedTarget]:
        """Fold one frame's picking results into the tracks; the live tracks after it.

        Parameters
        ----------
        frame_seq : int
            The frame's sequence number; must rise from frame to frame.
        t_capture_s : float
            Its capture time (``time.monotonic()`` seconds); must not go back.
        results : sequence of PickResult
            The picking path's results for the frame; OK ones and those with no
            valid depth are used, others are counted and left out.
        T_base_cam : (4, 4) array_like, optional
            The camera's pose in the base frame for this frame (arm pose times
            hand-eye transform). None takes each result's ``xyz_base_mm``.

        Returns
        -------
        list of TrackedTarget
            Every live track, in track-id order; empty for a refused frame.
        """
        c = self._counters
        c.frames += 1
        if not self._in_order(frame_seq, t_capture_s):
            c.stale_frames += 1
            logger.debug("tracker: frame %s at %s s refused (last %s at %s s)", frame_seq, t_capture_s,
                         self._last_seq, self._last_t)
            return []
        self._last_seq, self._last_t = int(frame_seq), float(t_capture_s)
        self._age_out(self._last_t)
        T = self._transform(T_base_cam)
        motion = self.config.motion
        self._moving = motion == "constant_velocity" or (motion == "auto" and T_base_cam is None)
        meas = self._measurements(results, T)
        if not meas:
            c.empty_frames += 1
        seen = self._associate(meas, self._last_seq, self._last_t)
        return [self._target(t, self._last_seq, self._last_t, seen.get(t.track_id)) for t in self._tracks]

    # -- steps of update ----------------------------------------------------------------
    def _in_order(self, frame_seq, t_capture_s) -> bool:
        try:
            seq, t = int(frame_seq), float(t_capture_s)
        except (TypeError, ValueError):
            return False
        if not math.isfinite(t):
            return False
        return self._last_seq is None or (seq > self._last_seq and t >= self._last_t)

    def _associate(self, meas: list[_Measurement], seq: int, t_now: float) -> dict[int, int]:
        """Fold the measurements into their tracks, opening tracks for the rest; track id -> result index."""
        cfg, c = self.config, self._counters
        pairs = assign([m.xyz for m in meas], [m.box for m in meas], [t.reference() for t in self._tracks],
                       [t.box for t in self._tracks], gate_mm=cfg.gate_mm, iou_min=cfg.iou_min,
                       iou_weight=cfg.iou_weight)
        c.associations += len(pairs)
        seen: dict[int, int] = {}
        for mi, ti in pairs:
            self._observe(self._tracks[ti], meas[mi], seq, t_now)
            seen[self._tracks[ti].track_id] = meas[mi].index
        matched = {mi for mi, _ in pairs}
        for mi, m in enumerate(meas):
            if mi in matched:
                continue
            if len(self._tracks) >= cfg.max_tracks:
                c.table_full += 1
                continue
            track = _Track(self._next_id, cfg.window)
            self._next_id += 1
            c.tracks_created += 1
            self._tracks.append(track)
            self._observe(track, m, seq, t_now)
            seen[track.track_id] = m.index
        return seen

    def _transform(self, T_base_cam) -> list[list[float]] | None | bool:
        """The checked pose as rows, None when not given, False when unusable (counted)."""
        if T_base_cam is None:
            return None
        try:
            rows = rigid_rows(T_base_cam)
        except (TypeError, ValueError):
            rows = None
        if rows is None:
            self._counters.bad_transforms += 1
            return False
        return rows

    def _measurements(self, results, T) -> list[_Measurement]:
        c = self._counters
        out: list[_Measurement] = []
        try:
            items = list(results or ())
        except TypeError:          # not a sequence at all: nothing in it can be used
            c.bad_results += 1
            return out
        for i, r in enumerate(items):
            if not isinstance(r, PickResult):
                c.bad_results += 1
                continue
            if r.status not in (PickStatus.OK, PickStatus.NO_VALID_DEPTH):
                c.ignored_results += 1
                continue
            box = _box_of(r)
            if box is None:
                c.bad_results += 1
                continue
            xyz = self._point_of(r, T) if r.status is PickStatus.OK else None
            source = r.depth_source if xyz is not None and r.depth_source in ("D", "D1") else "none"
            out.append(_Measurement(i, box, xyz if source != "none" else None, source, float(r.score)))
        return out

    def _point_of(self, r: PickResult, T) -> Point | None:
        if T is False:
            return None
        try:
            if T is None:
                p = tuple(float(v) for v in r.xyz_base_mm)
            else:
                x, y, z = (float(v) for v in r.xyz_cam_mm)
                p = tuple(a * x + b * y + c * z + d for a, b, c, d in T[:3])
        except (TypeError, ValueError, IndexError):
            p = ()
        if len(p) != 3 or not all(math.isfinite(v) for v in p):
            self._counters.non_finite_points += 1
            return None
        return p  # type: ignore[return-value]

    def _age_out(self, t_now: float) -> None:
        keep = [t for t in self._tracks if t_now - t.t_seen <= self.config.max_age_s]
        self._counters.tracks_dropped += len(self._tracks) - len(keep)
        self._tracks = keep

    def _observe(self, track: _Track, m: _Measurement, seq: int, t_now: float) -> None:
        cfg = self.config
        track.box, track.score, track.t_seen = m.box, m.score, t_now
        if m.xyz is not None and not self._within_gate(track, m.xyz, m.source):
            m = replace(m, xyz=None, source="none")
        track.counts[m.source] += 1
        if m.xyz is None:
            return
        track.last_xyz, track.t_depth, track.seq_depth = m.xyz, t_now, seq
        track.confirmations += 1
        if cfg.mode == "off":
            track.fused, track.n_fused = m.xyz, 1
            return
        track.points.append(m.xyz)
        track.weights.append(1.0 if m.source == "D" else cfg.d1_weight)
        track.times.append(t_now)
        if self._moving:
            track.fused, track.n_fused = fuse_points_moving(track.points, track.weights, track.times, t_now,
                                                            outlier_mm=cfg.outlier_mm)
        else:
            track.fused, track.n_fused = fuse_points(track.points, track.weights, outlier_mm=cfg.outlier_mm)

    def _within_gate(self, track: _Track, xyz: Point, source: str) -> bool:
        """Whether ``xyz`` may join ``track``'s points; restarts the track after too many D that may not.

        Only direct depths count towards a restart: a D1 beyond the gate is most often
        the secondary extraction's bias on a thin stem, not a stem that moved.
        """
        ref = track.reference()
        if ref is None or math.dist(ref, xyz) <= self.config.gate_mm:
            track.gated = 0
            return True
        self._counters.gated_points += 1
        track.gated += source == "D"
        if track.gated < self.config.reseed_after:
            return False
        # The stem has moved for good (or the camera, unreported): start the fusion afresh.
        track.points.clear()
        track.weights.clear()
        track.times.clear()
        track.fused, track.n_fused, track.last_xyz, track.gated = None, 0, None, 0
        track.confirmations = 0
        self._counters.reseeds += 1
        return True

    def _target(self, t: _Track, seq: int, t_now: float, index: int | None) -> TrackedTarget:
        cfg = self.config
        fresh = t.seq_depth == seq
        if cfg.mode == "off":
            confirmed = fresh
        else:
            confirmed = t.confirmations >= cfg.min_confirmations and t_now - t.t_depth <= cfg.max_age_s
        return TrackedTarget(
            track_id=t.track_id, frame_seq=seq, t_capture_s=t_now,
            xyz_base_mm=t.fused if confirmed else None, frames_fused=t.n_fused if confirmed else 0,
            confirmations=t.confirmations, confirmed=confirmed, depth_fresh=fresh, result_index=index,
            sources=SourceCounts(t.counts["D"], t.counts["D1"], t.counts["none"]), box_xyxy_px=t.box,
            score=t.score, t_last_seen_s=t.t_seen)


def rigid_rows(T_base_cam) -> list[list[float]] | None:
    """``T_base_cam`` as four lists of floats if it is a finite rigid transform, else None.

    The tolerance is :func:`edge.picking.geometry.check_rigid`'s; written out on the
    lists, since a pose that changes every frame is checked every frame.

    Examples
    --------
    >>> rigid_rows(np.eye(4))[3]
    [0.0, 0.0, 0.0, 1.0]
    >>> rigid_rows(np.diag([2.0, 1.0, 1.0, 1.0])) is None
    True
    """
    m = T_base_cam if isinstance(T_base_cam, np.ndarray) else np.asarray(T_base_cam, dtype=np.float64)
    if m.shape != (4, 4):
        return None
    rows = m.tolist()
    if not all(math.isfinite(v) for row in rows for v in row):
        return None
    r0, r1, r2 = (row[:3] for row in rows[:3])
    tol = RIGID_ATOL
    for i, a in enumerate((r0, r1, r2)):
        for j, b in enumerate((r0, r1, r2)):
            dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
            if abs(dot - (1.0 if i == j else 0.0)) > tol:
                return None
    det = (r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0])
           + r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]))
    if abs(det - 1.0) > tol or any(abs(v - w) > tol for v, w in zip(rows[3], (0.0, 0.0, 0.0, 1.0), strict=True)):
        return None
    return rows


def as_targets(tracked: list[TrackedTarget]) -> list[Target]:
    """Targets for the link from the confirmed tracks, each stamped with the frame it was updated in.

    A target's point may rest on earlier frames only (``depth_fresh`` False, within
    ``max_age_s``); a caller that wants this frame's measurements alone filters on it.
    """
    return [Target(t.frame_seq, t.t_capture_s, t.xyz_base_mm, float(min(max(t.score, 0.0), 1.0)),
                   track_id=t.track_id, frames_fused=t.frames_fused)
            for t in tracked if t.xyz_base_mm is not None]

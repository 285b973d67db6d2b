"""Targets across frames: stable ids, depth fused over frames (:class:`Tracker`)."""

from edge.track.settings import TrackingConfig
from edge.track.tracker import SourceCounts, TrackedTarget, Tracker, TrackerCounters, as_targets

__all__ = ["SourceCounts", "TrackedTarget", "Tracker", "TrackerCounters", "TrackingConfig", "as_targets"]

"""Camera sources behind one protocol: synthetic scenes, a live D455, a recording.

:func:`open_camera` builds the source ``camera.source`` names from :data:`SOURCES`,
a table of lazy import paths, so pyrealsense2 is imported only when a RealSense
source is configured, and a missing runtime is one clear error at start-up rather
than a failure at the first frame. Building does not open: the caller opens (or
uses the camera as a context manager), so it decides when the device is claimed.
"""

from __future__ import annotations

import importlib
import logging
from dataclasses import dataclass

from edge.camera.protocol import Camera, CameraCounters, EndOfRecording
from edge.camera.settings import CameraConfig
from edge.errors import CameraError

logger = logging.getLogger(__name__)

__all__ = ["SOURCES", "Camera", "CameraCounters", "EndOfRecording", "SourceEntry", "open_camera"]


@dataclass(frozen=True)
class SourceEntry:
    """Where a source's class lives and what it needs installed."""

    path: str                 # "module:Class"
    runtime: str | None       # module that must import, or None


SOURCES: dict[str, SourceEntry] = {
    "synthetic": SourceEntry("edge.camera.synthetic:SyntheticCamera", None),
    "realsense": SourceEntry("edge.camera.realsense:RealSenseCamera", "pyrealsense2"),
    "playback": SourceEntry("edge.camera.playback:PlaybackCamera", "pyrealsense2"),
}


def open_camera(cfg: CameraConfig) -> Camera:
    """Build (not open) the source ``cfg.source`` names.

    Raises
    ------
    CameraError
        The source is unknown or its runtime cannot be imported; the message says
        what to install.
    """
    entry = SOURCES.get(cfg.source)
    if entry is None:
        raise CameraError(f"unknown camera source {cfg.source!r}; known: {sorted(SOURCES)}")
    if entry.runtime is not None:
        from edge.camera.rsframes import import_rs

        import_rs()
    module, cls = entry.path.split(":")
    return getattr(importlib.import_module(module), cls)(cfg)

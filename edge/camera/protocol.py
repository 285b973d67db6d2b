"""What every camera source offers the loop, so that the loop cannot tell them apart.

A source is opened once, read frame by frame, and closed; it is a context manager.
``read`` returns an aligned :class:`edge.types.Frame` (depth registered to colour,
uint16 millimetres) or raises :class:`edge.errors.CameraError` when no frame came
within ``timeout_s``. Sources are built by :func:`edge.camera.open_camera` from the
``camera:`` section, through a table of lazy import paths, so pyrealsense2 is
imported only when a RealSense source is configured.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from edge.errors import CameraError
from edge.types import Frame, Intrinsics

# How a source's ``t_capture_s`` was obtained (its ``timestamp_domain`` attribute).
# Device clocks are mapped to time.monotonic() by an offset fixed at the first frame
# after each open; "host_monotonic" is time.monotonic() taken when the frame arrived.
TIMESTAMP_DOMAINS = ("hardware_clock", "global_time", "host_monotonic")


class EndOfRecording(CameraError):
    """A recording (or a finite synthetic sequence) has no more frames: an end, not a fault."""


@dataclass(frozen=True, slots=True)
class CameraCounters:
    """A snapshot of a source's counters since it was built (reopens included)."""

    frames: int = 0        # frames handed to the caller
    timeouts: int = 0      # reads that raised CameraError for want of a frame
    reconnects: int = 0    # successful reopens after a loss
    dropped: int = 0       # frames the source had but nobody read (superseded)
    hardware_timestamps: int = 0  # frames whose time came from the device's clock
    host_timestamps: int = 0      # frames stamped with time.monotonic() on arrival

    @classmethod
    def of(cls, counts: dict[str, int]) -> CameraCounters:
        """From a source's running counts (``frames``, ``timeouts``, ``reconnects``, ``dropped``,
        ``hardware``, ``host``; a missing key is 0)."""
        return cls(frames=counts.get("frames", 0), timeouts=counts.get("timeouts", 0),
                   reconnects=counts.get("reconnects", 0), dropped=counts.get("dropped", 0),
                   hardware_timestamps=counts.get("hardware", 0), host_timestamps=counts.get("host", 0))


class OpensAsContext:
    """``with source:`` opens the source and closes it however the block ends."""

    def __enter__(self):
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class Camera(Protocol):
    """One RGB-D source: synthetic scenes, a live D455, or a recording."""

    def open(self) -> None:
        """Start streaming; raises CameraError with what was found and what to do."""

    def read(self, timeout_s: float = 1.0) -> Frame:
        """The next aligned frame; CameraError if none came within ``timeout_s``."""

    def close(self) -> None:
        """Stop streaming and release the device; idempotent."""

    @property
    def intrinsics(self) -> Intrinsics:
        """Intrinsics of the colour stream that frames are aligned to."""

    @property
    def timestamp_domain(self) -> str:
        """Where the last frame's time came from: one of :data:`TIMESTAMP_DOMAINS`."""

    def counters(self) -> CameraCounters:
        """Counters snapshot."""

    def __enter__(self) -> Camera: ...

    def __exit__(self, *exc: object) -> None: ...

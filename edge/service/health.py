"""The appliance's health: stage beats, deadlines, and the state they add up to.

Two questions are kept apart:

* *Is every thread alive?* Each stage (the capture thread, the main loop) beats when
  it makes progress, and a stage that has not beaten within ``stage_deadline_s`` is
  hung. Only then does the watchdog ping stop, so systemd restarts a service that
  is stuck, and not one that is busy recovering a camera.
* *Can the appliance measure right now?* Frame age, detector deadline misses and the
  link decide between running, degraded and fault, with fault bits for the link's
  STATUS message. In fault the loop clears every published target.

All times are ``time.monotonic()`` seconds, passed in so that tests can drive them.
"""

from __future__ import annotations

import enum
import logging
import threading

from edge.service.settings import ServiceConfig
from firmware_link.messages import FaultBits, State

logger = logging.getLogger(__name__)


class Verdict(enum.Enum):
    OK = "ok"
    DEGRADED = "degraded"
    FAULT = "fault"


class Health:
    """Collects beats and outcomes from the stages and says what state they make."""

    def __init__(self, config: ServiceConfig, now_s: float) -> None:
        self.config = config
        self._lock = threading.Lock()
        self._beats: dict[str, float] = {}
        self._last_frame_s = now_s
        self._detect_misses = 0
        self._camera_error = ""
        self._link_up = True
        self._link_why = ""
        self._ended = False
        self.paused = False
        self.started = False
        self.state = State.STARTING
        self.fault_bits = 0
        self.reason = "starting"

    # -- what the stages report ------------------------------------------------------
    def beat(self, stage: str, now_s: float, allow_s: float | None = None) -> None:
        """``stage`` made progress at ``now_s``; its next beat is due within ``allow_s``
        (default ``stage_deadline_s``), for a step known to take long (a back-off wait,
        opening a camera)."""
        with self._lock:
            self._beats[stage] = now_s + (allow_s or 0.0)

    def frame_arrived(self, now_s: float) -> None:
        with self._lock:
            self._last_frame_s = now_s
            self._camera_error = ""

    def source_ended(self) -> None:
        """A recording ended: no more frames is expected, not a camera fault."""
        with self._lock:
            self._ended = True

    def camera_failed(self, message: str) -> None:
        with self._lock:
            self._camera_error = message

    def detect_took(self, seconds: float) -> None:
        with self._lock:
            self._detect_misses = self._detect_misses + 1 if seconds > self.config.detect_deadline_s else 0

    def link_seen(self, up: bool, why: str = "") -> None:
        """Whether the controller is heard; ``why`` says what is wrong when it is not."""
        with self._lock:
            self._link_up = up
            self._link_why = why

    # -- what the loop asks ------------------------------------------------------------
    def hung_stages(self, now_s: float) -> list[str]:
        """Stages that have not beaten within ``stage_deadline_s`` (plus what they announced)."""
        with self._lock:
            return [s for s, t in self._beats.items() if now_s - t > self.config.stage_deadline_s]

    def evaluate(self, now_s: float) -> bool:
        """Update ``state``, ``fault_bits`` and ``reason``; True when the state changed."""
        bits, reason = self._conditions(now_s)
        if self.paused and not bits & _FAULT_BITS:
            state = State.PAUSED
        elif bits & _FAULT_BITS:
            state = State.FAULT
        elif bits:
            state = State.DEGRADED
        elif not self.started:
            state = State.STARTING
        else:
            state = State.RUNNING
        changed = (state, bits) != (self.state, self.fault_bits)
        if changed:
            log = logger.warning if state in (State.FAULT, State.DEGRADED) else logger.info
            log("health: %s -> %s (%s)", self.state.name.lower(), state.name.lower(), reason or "all stages within deadline")
        self.state, self.fault_bits, self.reason = state, bits, reason
        return changed

    def _conditions(self, now_s: float) -> tuple[int, str]:
        cfg = self.config
        bits, reasons = 0, []
        with self._lock:
            age = now_s - self._last_frame_s
            if age > cfg.frame_age_deadline_s and not self._ended:
                bits |= FaultBits.CAMERA
                reasons.append(f"no frame for {age:.1f} s" + (f": {self._camera_error}" if self._camera_error else ""))
            if self._detect_misses >= cfg.detect_misses_to_fault:
                bits |= FaultBits.DETECTOR
                reasons.append(f"detector missed its deadline {self._detect_misses} times in a row")
            elif self._detect_misses:
                bits |= _DETECT_SLOW
                reasons.append("detector slower than its deadline")
            if cfg.link_down_degrades and not self._link_up:
                bits |= FaultBits.LINK
                reasons.append("controller not heard" + (f" ({self._link_why})" if self._link_why else ""))
        for stage in self.hung_stages(now_s):
            bits |= FaultBits.WATCHDOG
            reasons.append(f"stage {stage} hung")
        return int(bits), "; ".join(reasons)

    @property
    def hard_fault_bits(self) -> int:
        """The fault bits without the slow-detector marker: what is failing, not merely slow."""
        return self.fault_bits & ~_DETECT_SLOW

    @property
    def wire_fault_bits(self) -> int:
        """The fault bits as the link carries them (the slow-detector marker folded in)."""
        bits = self.fault_bits
        return (bits & ~_DETECT_SLOW) | (FaultBits.DETECTOR if bits & _DETECT_SLOW else 0)


# A detector that is slow but not failing degrades; one that keeps missing faults.
# The slow marker lives above the wire's bits and is folded into DETECTOR on the wire.
_DETECT_SLOW = 1 << 31
_FAULT_BITS = int(FaultBits.CAMERA | FaultBits.DETECTOR | FaultBits.WATCHDOG)

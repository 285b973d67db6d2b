"""Health: beats, deadlines and the state they add up to, driven by explicit times."""

from __future__ import annotations

import pytest

from edge.service.health import Health
from edge.service.settings import ServiceConfig
from firmware_link.messages import FaultBits, State

CFG = ServiceConfig(stage_deadline_s=2.0, frame_age_deadline_s=1.0, detect_deadline_s=0.5,
                    detect_misses_to_fault=3)


def _running(now: float = 0.0) -> Health:
    h = Health(CFG, now)
    h.started = True
    h.frame_arrived(now)
    h.evaluate(now)
    return h


def test_starts_in_starting_then_runs():
    h = Health(CFG, 0.0)
    h.evaluate(0.1)
    assert h.state is State.STARTING
    h.started = True
    assert h.evaluate(0.2) is True
    assert h.state is State.RUNNING and h.fault_bits == 0


@pytest.mark.parametrize("age_s, state", [
    (0.9, State.RUNNING),     # within the frame-age deadline
    (1.1, State.FAULT),       # past it: camera fault
])
def test_frame_age_deadline(age_s, state):
    h = _running()
    h.evaluate(age_s)
    assert h.state is state
    assert bool(h.fault_bits & FaultBits.CAMERA) is (state is State.FAULT)


def test_camera_error_is_named_and_recovery_clears_it():
    h = _running()
    h.camera_failed("frame timeout")
    h.evaluate(1.5)
    assert h.state is State.FAULT and "frame timeout" in h.reason
    h.frame_arrived(1.6)
    h.evaluate(1.6)
    assert h.state is State.RUNNING and h.reason == ""


def test_slow_detector_degrades_then_faults_after_misses_in_a_row():
    h = _running()
    h.detect_took(0.6)
    h.frame_arrived(0.1)
    h.evaluate(0.1)
    assert h.state is State.DEGRADED and h.wire_fault_bits == FaultBits.DETECTOR
    h.detect_took(0.6)
    h.detect_took(0.6)
    h.evaluate(0.2)
    assert h.state is State.FAULT and h.wire_fault_bits == FaultBits.DETECTOR
    h.detect_took(0.1)   # one call within the deadline resets the run of misses
    h.evaluate(0.3)
    assert h.state is State.RUNNING


def test_hung_stage_is_a_fault_and_named():
    h = _running()
    h.beat("capture", 0.0)
    h.beat("main", 2.4)
    h.frame_arrived(2.4)
    assert h.hung_stages(2.5) == ["capture"]
    h.evaluate(2.5)
    assert h.state is State.FAULT and h.fault_bits & FaultBits.WATCHDOG and "capture" in h.reason


def test_link_down_degrades_and_pause_is_reported():
    h = _running()
    h.link_seen(False)
    h.evaluate(0.1)
    assert h.state is State.DEGRADED and h.fault_bits == FaultBits.LINK
    h.link_seen(True)
    h.paused = True
    h.evaluate(0.2)
    assert h.state is State.PAUSED


def test_a_fault_wins_over_pause():
    h = _running()
    h.paused = True
    h.evaluate(5.0)
    assert h.state is State.FAULT

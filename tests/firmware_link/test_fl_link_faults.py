"""Faults every backend must make visible, and hostile frames on the framed link.

A missing or non-tty port is retried for ever, so its state has to be readable
(counters, properties) and logged once per change; a controller that repeats
the same mistake is counted every time and logged at most once per interval;
a command the appliance cannot queue is refused, never confirmed and dropped.
"""

from __future__ import annotations

import logging
import time

import pytest
import serial

from firmware_link.codec import SPEC
from firmware_link.framed_link import FramedLink
from firmware_link.lograte import LOG_INTERVAL_S
from firmware_link.messages import (
    Ack,
    Command,
    CommandCode,
    Hello,
    Nack,
    NackReason,
    Role,
    State,
    Status,
    TargetRecord,
    Targets,
)
from firmware_link.modbus_link import ModbusLink
from firmware_link.null_link import NullLink
from firmware_link.settings import LinkConfig


def _records(caplog, text: str) -> list[logging.LogRecord]:
    return [r for r in caplog.records if text in r.getMessage()]


# -- the port's state ------------------------------------------------------------
def _make(kind: str, config):
    return FramedLink(config) if kind == "framed" else ModbusLink(config)


def _config(kind: str, port: str, framed_config, modbus_config):
    make = framed_config if kind == "framed" else modbus_config
    return make(port, reconnect_backoff_min_s=0.02, reconnect_backoff_max_s=0.05)


@pytest.mark.parametrize("kind", ["framed", "modbus"])
@pytest.mark.parametrize("what", ["missing", "not-a-tty"])
def test_a_port_that_will_not_open_is_counted_exposed_and_logged_once(
        kind: str, what: str, tmp_path, caplog, framed_config, modbus_config, wait_until) -> None:
    port = tmp_path / "tomato-arm"
    if what == "not-a-tty":
        port.write_bytes(b"")  # a plain file where the udev symlink should be
    link = _make(kind, _config(kind, str(port), framed_config, modbus_config))
    with caplog.at_level(logging.INFO, logger="firmware_link"):
        link.start()
        try:
            wait_until(lambda: link.counters().port_open_failures >= 5, what="five retries")
        finally:
            link.close()
    c = link.counters()
    assert not c.port_open and not link.port_is_open
    assert c.last_port_error and c.last_port_error == link.last_port_error
    if what == "missing":
        assert "No such file" in c.last_port_error
    assert len(_records(caplog, "cannot open")) == 1  # once per change, not per retry
    assert _records(caplog, "cannot open")[0].levelno == logging.WARNING


@pytest.mark.parametrize("kind", ["framed", "modbus"])
def test_the_port_state_follows_the_port(kind: str, tmp_path, make_pty_pair, caplog,
                                         framed_config, modbus_config, wait_until) -> None:
    links = (tmp_path / "a", tmp_path / "b")
    link = _make(kind, _config(kind, str(links[0]), framed_config, modbus_config))
    with caplog.at_level(logging.INFO, logger="firmware_link"):
        link.start()
        try:
            wait_until(lambda: link.counters().port_open_failures >= 2, what="retries")
            pair = make_pty_pair(links)
            wait_until(lambda: link.counters().port_open, what="port open")
            assert link.port_is_open
            pair.close()  # unplugged
            wait_until(lambda: not link.counters().port_open, what="port loss seen")
            assert link.last_port_error
            make_pty_pair(links)
            wait_until(lambda: link.port_is_open, what="port reopened")
        finally:
            link.close()
    assert link.counters().reconnects == 1
    assert len(_records(caplog, "opened")) == 2  # one record per change of state


def test_the_null_link_has_no_port() -> None:
    link = NullLink(LinkConfig(protocol="none"))
    link.start()
    link.close()
    c = link.counters()
    assert (c.port_open, c.port_open_failures, c.last_port_error, link.port_is_open) == (
        False, 0, "", False)


# -- the framed link under hostile frames --------------------------------------------
@pytest.fixture
def up_link(pty_pair, make_controller, framed_config, request):
    overrides = getattr(request, "param", {})
    ctrl = make_controller(pty_pair.b)
    link = FramedLink(framed_config(pty_pair.a, link_down_timeout_s=5.0, **overrides))
    link.start()
    try:
        assert link.wait_up(3.0)
        yield link, ctrl
    finally:
        link.close()


@pytest.mark.parametrize("up_link", [{"command_queue_depth": 3}], indirect=True)
def test_commands_the_queue_cannot_take_are_nacked_busy_not_acked(up_link, wait_until) -> None:
    link, ctrl = up_link
    codes = [CommandCode.PAUSE, *[CommandCode.REQUEST_TARGETS] * 4]
    seqs = [ctrl.send(Command(c)) for c in codes]
    ctrl.wait_for(lambda f: isinstance(f.message, Nack) and f.message.nacked_seq == seqs[-1])
    acked = {f.message.acked_seq for f in ctrl.of_type(Ack) if f.message.acked_seq in seqs}
    busy = {f.message.nacked_seq for f in ctrl.of_type(Nack)
            if f.message.nacked_seq in seqs and f.message.reason == NackReason.BUSY}
    assert (acked, busy) == (set(seqs[:3]), set(seqs[3:]))
    delivered = []
    while (event := link.get_command(timeout=0)) is not None:
        delivered.append((event.command, event.seq))
    assert delivered == list(zip(codes[:3], seqs[:3], strict=True))  # what was ACKed, the PAUSE first
    assert (link.counters().commands_received, link.counters().commands_refused) == (3, 2)


_N = 300

# Each row: a valid frame the appliance must not get, its counter, what the log says.
_HOSTILE = [
    # the controller echoes STATUS back: a loopback or a second appliance
    (lambda i: Status(State.RUNNING, 0, 0, 0, i & 0xFFFF), "wrong_direction_frames",
     "which only the appliance sends"),
    # TARGETS from the controller
    (lambda i: Targets(i, 0, (TargetRecord(1, 2, 3, 4, 0),)), "wrong_direction_frames",
     "which only the appliance sends"),
    # our own HELLO coming back (role appliance)
    (lambda i: Hello(SPEC.protocol_version, Role.APPLIANCE, 1, SPEC.schema_hash),
     "loopback_hellos", "looped back"),
    # a controller flapping between two wrong schema hashes
    (lambda i: Hello(SPEC.protocol_version, Role.CONTROLLER, 9, 0x1111 + (i & 1)),
     "hello_mismatches", "no targets will be sent"),
]


@pytest.mark.parametrize(("make", "counter", "text"), _HOSTILE,
                         ids=["status-back", "targets-back", "appliance-hello", "flapping-hash"])
def test_repeated_hostile_frames_are_counted_and_logged_once_per_interval(
        up_link, caplog, make, counter: str, text: str, wait_until) -> None:
    link, ctrl = up_link
    ctrl.heartbeats.clear()
    ctrl.answer_hello = False  # only the hostile frames from now on
    with caplog.at_level(logging.INFO, logger="firmware_link"):
        t0 = time.monotonic()
        for i in range(_N):
            ctrl.send(make(i))
        wait_until(lambda: getattr(link.counters(), counter) == _N, timeout=10.0,
                   what=f"{_N} {counter}")
        elapsed = time.monotonic() - t0
    matching = _records(caplog, text)
    # One record per interval that saw any, the first one at once.
    assert 1 <= len(matching) <= 1 + int(elapsed // LOG_INTERVAL_S)
    lines = sum(r.getMessage().count("\n") + 1 for r in caplog.records)
    assert lines <= 2 * (link.config.ring_size + 2) + 10, f"{lines} log lines for {_N} frames"


def test_muted_events_are_reported_with_their_count_later(up_link, caplog) -> None:
    link, ctrl = up_link
    link._limit._interval_s = 0.2  # noqa: SLF001 - a short interval for the test
    with caplog.at_level(logging.WARNING, logger="firmware_link"):
        for _ in range(5):
            ctrl.send(Status(State.RUNNING, 0, 0, 0, 0))
        time.sleep(0.4)
        ctrl.send(Status(State.RUNNING, 0, 0, 0, 0))
        deadline = time.monotonic() + 3.0
        while len(_records(caplog, "only the appliance sends")) < 2:
            assert time.monotonic() < deadline, caplog.text
            time.sleep(0.01)
    first, second = _records(caplog, "only the appliance sends")[:2]
    assert "[1 of these" in first.getMessage() and "[5 of these" in second.getMessage()


def test_a_serial_error_text_is_kept(tmp_path, framed_config, wait_until) -> None:
    def factory(config):
        raise serial.SerialException(f"could not open port {config.port}: [Errno 13] denied")

    link = FramedLink(framed_config(str(tmp_path / "x")), serial_factory=factory)
    link.start()
    try:
        wait_until(lambda: link.counters().port_open_failures >= 1, what="a failure")
    finally:
        link.close()
    assert "[Errno 13] denied" in link.counters().last_port_error


def test_a_controller_flapping_between_good_and_bad_hellos_is_logged_once(up_link, caplog,
                                                                         wait_until) -> None:
    link, ctrl = up_link
    ctrl.answer_hello = False
    good = Hello(SPEC.protocol_version, Role.CONTROLLER, 9, SPEC.schema_hash)
    bad = Hello(SPEC.protocol_version, Role.CONTROLLER, 9, SPEC.schema_hash ^ 1)
    with caplog.at_level(logging.INFO, logger="firmware_link"):
        t0 = time.monotonic()
        for _ in range(100):
            ctrl.send(bad)
            ctrl.send(good)
        wait_until(lambda: link.counters().hello_mismatches == 100, what="100 mismatches")
        wait_until(lambda: link.is_up, what="up after the last good HELLO")
        elapsed = time.monotonic() - t0
    limit = 1 + int(elapsed // LOG_INTERVAL_S)
    assert 1 <= len(_records(caplog, "no targets will be sent")) <= limit
    assert len(_records(caplog, " up (schema")) <= limit  # 100 ups, not 100 records

"""edge.service.notify against a real AF_UNIX datagram socket, as systemd's manager listens."""

from __future__ import annotations

import logging
import os
import re
import socket
import time
import uuid

import pytest

from edge.service.notify import STATUS_MAX_CHARS, Notifier, one_line


def _receiver(address) -> socket.socket:
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind(address)
    sock.settimeout(2.0)
    return sock


@pytest.fixture
def manager(tmp_path):
    """A datagram socket in tmp_path standing in for systemd's notify socket."""
    path = tmp_path / "notify"
    assert len(str(path)) < 100, "AF_UNIX paths are limited to 108 bytes"
    sock = _receiver(str(path))
    yield str(path), sock
    sock.close()


def _open_fds() -> set[str]:
    return set(os.listdir("/proc/self/fd"))


MESSAGES = [
    # (call, bytes systemd must receive)
    (lambda n: n.ready(), b"READY=1"),
    (lambda n: n.ready("warmed up"), b"READY=1\nSTATUS=warmed up"),
    (lambda n: n.watchdog(), b"WATCHDOG=1"),
    (lambda n: n.stopping(), b"STOPPING=1"),
    (lambda n: n.status("detect stalled 2.4 s"), b"STATUS=detect stalled 2.4 s"),
    # a newline would start a second assignment: STATUS stays one line
    (lambda n: n.status("camera lost\nWATCHDOG=1"), b"STATUS=camera lost WATCHDOG=1"),
]


@pytest.mark.parametrize("call, expected", MESSAGES)
def test_each_message_arrives_as_these_bytes(manager, call, expected):
    path, sock = manager
    with Notifier.from_env({"NOTIFY_SOCKET": path}) as n:
        assert call(n) is True
        assert sock.recv(4096) == expected
        assert n.send_errors == 0


def test_reloading_carries_the_monotonic_clock(manager):
    path, sock = manager
    with Notifier.from_env({"NOTIFY_SOCKET": path}) as n:
        before = time.clock_gettime_ns(time.CLOCK_MONOTONIC) // 1000
        assert n.reloading()
        after = time.clock_gettime_ns(time.CLOCK_MONOTONIC) // 1000
    m = re.fullmatch(rb"RELOADING=1\nMONOTONIC_USEC=(\d+)", sock.recv(4096))
    assert m, "RELOADING=1 must come with MONOTONIC_USEC"
    assert before <= int(m.group(1)) <= after


def test_abstract_socket_named_with_at():
    name = f"tomato-edge-test-{uuid.uuid4().hex}"
    sock = _receiver(b"\0" + name.encode())
    try:
        with Notifier.from_env({"NOTIFY_SOCKET": "@" + name}) as n:
            assert n.enabled
            assert n.ready()
        assert sock.recv(4096) == b"READY=1"
    finally:
        sock.close()


def test_without_notify_socket_nothing_is_sent_and_no_socket_made():
    before = _open_fds()
    n = Notifier.from_env({"WATCHDOG_USEC": "10000000"})
    results = [n.ready(), n.watchdog(), n.status("x"), n.stopping(), n.reloading()]
    assert _open_fds() == before
    assert results == [False] * 5
    assert not n.enabled
    assert n.watchdog_interval_s is None and not n.watchdog_due(1e9)
    assert n.send_errors == 0


def test_an_address_that_is_not_af_unix_disables_it(caplog):
    with caplog.at_level(logging.WARNING):
        n = Notifier.from_env({"NOTIFY_SOCKET": "vsock:2:1234"})
    assert not n.enabled and not n.ready()
    assert "NOTIFY_SOCKET" in caplog.text


@pytest.mark.parametrize("env, interval_s", [
    ({"WATCHDOG_USEC": "10000000"}, 5.0),                        # WatchdogSec=10s -> ping every 5 s
    ({"WATCHDOG_USEC": "3000000", "WATCHDOG_PID": "OWN"}, 1.5),  # the watchdog names this process
    ({}, None),                                                  # no WatchdogSec=
    ({"WATCHDOG_USEC": "0"}, None),                              # zero means off
    ({"WATCHDOG_USEC": "ten"}, None),                            # malformed: ignored, not raised
])
def test_watchdog_interval_is_half_of_watchdog_usec(manager, env, interval_s):
    env = {k: str(os.getpid()) if v == "OWN" else v for k, v in env.items()}
    n = Notifier.from_env({"NOTIFY_SOCKET": manager[0], **env})
    assert n.watchdog_interval_s == interval_s


def test_watchdog_pid_of_another_process_is_not_ours(manager):
    other = os.getppid()
    assert other != os.getpid()
    n = Notifier.from_env({"NOTIFY_SOCKET": manager[0], "WATCHDOG_USEC": "10000000",
                           "WATCHDOG_PID": str(other)})
    assert n.watchdog_interval_s is None
    assert not n.watchdog_due(1e9)
    assert n.enabled, "the other messages still go to the manager"


def test_watchdog_due_every_interval(manager):
    path, sock = manager
    with Notifier.from_env({"NOTIFY_SOCKET": path, "WATCHDOG_USEC": "10000000"}) as n:
        assert n.watchdog_due(100.0), "the first ping is due at once"
        n.watchdog(now_s=100.0)
        assert sock.recv(4096) == b"WATCHDOG=1"
        assert not n.watchdog_due(104.9)
        assert n.watchdog_due(105.0)


def test_a_vanished_socket_is_counted_not_raised(manager, caplog):
    path, sock = manager
    with Notifier.from_env({"NOTIFY_SOCKET": path}) as n:
        assert n.ready()
        sock.close()
        os.unlink(path)
        with caplog.at_level(logging.WARNING, logger="edge.service.notify"):
            assert n.watchdog() is False
            assert n.status("still here") is False
        assert n.send_errors == 2
        assert len([r for r in caplog.records if r.name == "edge.service.notify"]) == 1, "logged once"
        again = _receiver(path)   # the manager re-created its socket
        try:
            assert n.watchdog()
            assert again.recv(4096) == b"WATCHDOG=1"
        finally:
            again.close()


def test_status_is_bounded():
    line = one_line("stage " * 100)
    assert len(line) == STATUS_MAX_CHARS and line.endswith("...")
    assert "\n" not in line


def test_docstring_examples():
    import doctest

    from edge.service import notify
    result = doctest.testmod(notify)
    assert result.attempted > 0 and result.failed == 0

"""Shared fixtures. Every test must leave no threads or child processes behind."""

from __future__ import annotations

import os
import threading

import pytest

# The machines running the suite are small and shared: keep libraries from
# spawning a thread per core in every test process.
os.environ.setdefault("OMP_NUM_THREADS", "1")


@pytest.fixture(autouse=True)
def no_leaked_threads():
    before = {t.ident for t in threading.enumerate()}
    yield
    leaked = [t for t in threading.enumerate()
              if t.ident not in before and t.is_alive() and not t.daemon]
    for t in leaked:
        t.join(timeout=2.0)
    leaked = [t.name for t in leaked if t.is_alive()]
    assert not leaked, f"test left threads running: {leaked}"


@pytest.fixture(autouse=True)
def no_leaked_children():
    yield
    try:
        import psutil
    except ImportError:
        return
    kids = [p for p in psutil.Process().children(recursive=True) if p.is_running()
            and p.status() != psutil.STATUS_ZOMBIE]
    for p in kids:
        try:
            p.wait(timeout=2.0)
        except psutil.TimeoutExpired:
            pass
    alive = [p.pid for p in kids if p.is_running() and p.status() != psutil.STATUS_ZOMBIE]
    assert not alive, f"test left child processes running: {alive}"

"""Shared fixtures. Every test must leave no threads or child processes behind.

The checks are strict: daemon threads count too (the link's I/O threads are
daemons, and a daemon left running by one test runs on into the next), and child
processes are found with psutil, which the ``dev`` extra carries. A thread or a
child that is on its way out gets a short grace period before it counts as leaked.
"""

from __future__ import annotations

import os
import threading
import time

import psutil
import pytest

# The machines running the suite are small and shared: keep libraries from
# spawning a thread per core in every test process.
os.environ.setdefault("OMP_NUM_THREADS", "1")

#: How long a thread or child process started by a test may take to finish after it.
GRACE_S = 2.0


def _no_tqdm_monitor() -> None:
    # tqdm starts one monitor thread per process with its first bar and keeps it for
    # the process's life: by design, not a leak, and it would be charged to whichever
    # test drew the first bar.
    try:
        import tqdm
    except ImportError:
        return
    tqdm.tqdm.monitor_interval = 0


_no_tqdm_monitor()


def leaked_threads(before: set[int], *, grace_s: float = GRACE_S) -> list[str]:
    """Names of the threads, daemons included, that are alive now and not in ``before``.

    Each one is first given up to ``grace_s`` in all to finish.
    """
    new = [t for t in threading.enumerate() if t.ident not in before and t.is_alive()]
    deadline = time.monotonic() + grace_s if new else 0.0
    for t in new:
        t.join(timeout=max(deadline - time.monotonic(), 0.0))
    return [f"{t.name} (daemon)" if t.daemon else t.name for t in new if t.is_alive()]


def _running(p: psutil.Process) -> bool:
    try:
        return p.is_running() and p.status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False


def leaked_children(before: set[int], *, grace_s: float = GRACE_S) -> list[int]:
    """Pids of this process's descendants that are running now and not in ``before``.

    Each one is first given up to ``grace_s`` in all to exit.
    """
    kids = [p for p in psutil.Process().children(recursive=True) if p.pid not in before and _running(p)]
    if kids:
        psutil.wait_procs(kids, timeout=grace_s)
    return [p.pid for p in kids if _running(p)]


@pytest.fixture(autouse=True)
def no_leaked_threads():
    before = {t.ident for t in threading.enumerate()}
    yield
    leaked = leaked_threads(before)
    assert not leaked, f"test left threads running: {leaked}"


@pytest.fixture(autouse=True)
def no_leaked_children():
    before = {p.pid for p in psutil.Process().children(recursive=True)}
    yield
    alive = leaked_children(before)
    assert not alive, f"test left child processes running: {alive}"

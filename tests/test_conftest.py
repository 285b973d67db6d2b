"""The suite's leak checks (tests/conftest.py) catch what they are there to catch."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import threading
from pathlib import Path

# The suite runs in importlib mode, where conftest.py is not importable by name.
_spec = importlib.util.spec_from_file_location("suite_conftest", Path(__file__).with_name("conftest.py"))
_conftest = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_conftest)
leaked_children, leaked_threads = _conftest.leaked_children, _conftest.leaked_threads


def test_a_daemon_thread_left_running_is_a_leak_and_a_finishing_one_is_not():
    before = {t.ident for t in threading.enumerate()}
    stop = threading.Event()
    daemon = threading.Thread(target=stop.wait, name="left-behind", daemon=True)
    daemon.start()
    finishing = threading.Thread(target=stop.wait, args=(0.05,), name="finishing")
    finishing.start()
    try:
        assert leaked_threads(before, grace_s=0.5) == ["left-behind (daemon)"]
    finally:
        stop.set()
        daemon.join()
    assert leaked_threads(before, grace_s=0.5) == []


def test_a_child_process_left_running_is_a_leak_and_an_exiting_one_is_not():
    before = set()
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    quick = subprocess.Popen([sys.executable, "-c", "pass"])
    try:
        assert leaked_children(before, grace_s=3.0) == [child.pid]
    finally:
        child.kill()
        child.wait()
        quick.wait()
    assert leaked_children(before, grace_s=0.5) == []

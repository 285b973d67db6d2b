"""A running ``tomato-edge run`` switched by the store: activate, SIGHUP, rollback, automatic rollback.

One real service process (synthetic camera, ONNX Runtime, no link) runs through
the life of a model on a harvester: a new model activated and loaded on SIGHUP,
a manual rollback, a model that is genuinely too slow for the configured
``service.detect_deadline_s`` and is rolled back by the service itself, and a
model whose files were damaged in the store, whose reload fails. Its stderr (the
log) and stdout (one JSON line per frame) are read as they come.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from edge.cli import main
from edge.deploy.store import ModelStore

from ._fixtures import ORT_FP32, ORT_INT8, slow_onnx, write_config

pytest.importorskip("onnx")   # builds the slow model (train extra)


class Service:
    """``tomato-edge run --config X --frame-lines`` in a subprocess, its output collected by two threads."""

    def __init__(self, config: Path) -> None:
        self.proc = subprocess.Popen([sys.executable, "-m", "edge.cli", "run", "--config", str(config),
                                      "--frame-lines"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        self.log: list[str] = []
        self.frames: list[dict] = []
        self._readers = [threading.Thread(target=self._read, args=(self.proc.stderr, self.log.append)),
                         threading.Thread(target=self._read, args=(self.proc.stdout, self._frame))]
        for t in self._readers:
            t.start()

    @staticmethod
    def _read(stream, sink) -> None:
        for line in stream:
            sink(line.rstrip("\n"))

    def _frame(self, line: str) -> None:
        if line.startswith('{"seq"'):
            self.frames.append(json.loads(line))

    def wait_log(self, text: str, *, after: int = 0, timeout_s: float = 120.0) -> int:
        """Index of the first log line from ``after`` on that holds ``text``."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            for i, line in enumerate(self.log[after:], after):
                if text in line:
                    return i
            assert self.proc.poll() is None, "the service ended:\n" + "\n".join(self.log[-30:])
            time.sleep(0.1)
        raise AssertionError(f"no {text!r} in the log within {timeout_s} s:\n" + "\n".join(self.log[-30:]))

    def wait_frames(self, n: int, timeout_s: float = 120.0) -> None:
        deadline = time.monotonic() + timeout_s
        target = len(self.frames) + n
        while len(self.frames) < target:
            assert time.monotonic() < deadline, f"fewer than {n} frames in {timeout_s} s"
            assert self.proc.poll() is None, "the service ended:\n" + "\n".join(self.log[-30:])
            time.sleep(0.1)

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            rc = self.proc.wait(timeout=60)
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
                self.proc.wait()
            for t in self._readers:
                t.join(timeout=10)
        return rc


def _install(artefact: Path, cfg: Path, *extra: str) -> str:
    assert main(["model", "install", str(artefact), "--config", str(cfg), *extra]) == 0
    from edge.detect.card import load_card

    return load_card(artefact).sha256[:12]


def test_activate_reload_rollback_and_automatic_rollback_of_a_model_too_slow_for_its_deadline(tmp_path):
    state = tmp_path / "state"
    cfg = write_config(tmp_path / "c.yaml", state_dir=state, backend="onnxruntime",
                       detector={"warmup_runs": 1},
                       service={"detect_deadline_s": 3.0, "detect_misses_to_fault": 2},
                       deploy={"check_runs": 3, "latency_budget_ms": 60000, "rollback_window_s": 600,
                               "ran_ok_frames": 2})
    a = _install(ORT_INT8, cfg, "--activate")
    b = _install(ORT_FP32, cfg)
    slow = _install(slow_onnx(ORT_INT8, tmp_path / "in", convs=24, channels=32), cfg)
    broken = _install(slow_onnx(ORT_INT8, tmp_path / "in", "stem_broken", convs=1, channels=4), cfg)
    store = ModelStore(state)
    # The deadline sits between the two models as install's own check timed them on
    # this machine (the geometric mean), so the slow copy misses it whatever the load.
    median_ms = {r.id: r.check["median_ms"] for r in store.records()}
    assert median_ms[slow] > 2 * median_ms[a], f"the slow copy is not slow here: {median_ms}"
    deadline_s = (median_ms[a] * median_ms[slow]) ** 0.5 / 1000
    cfg = write_config(tmp_path / "c.yaml", state_dir=state, backend="onnxruntime",
                       detector={"warmup_runs": 1},
                       service={"detect_deadline_s": round(deadline_s, 3), "detect_misses_to_fault": 2},
                       deploy={"check_runs": 3, "latency_budget_ms": 60000, "rollback_window_s": 600,
                               "ran_ok_frames": 2})

    service = Service(cfg)
    try:
        at = service.wait_log(f"running {a}")
        service.wait_frames(1)

        # activate B, reload: the service switches and later records that B ran
        assert main(["model", "activate", b, "--config", str(cfg)]) == 0
        os.kill(service.proc.pid, signal.SIGHUP)
        at = service.wait_log(f"reload: loading {b}", after=at)
        at = service.wait_log("reload: detector switched", after=at)
        service.wait_log(f"{b} ran", after=at)
        assert store.read_record(b).ran_ok_how.startswith("service ran")

        # rollback, reload: back on A
        assert main(["model", "rollback", "--config", str(cfg)]) == 0
        os.kill(service.proc.pid, signal.SIGHUP)
        at = service.wait_log(f"reload: back to {a}, still loaded", after=at)
        at = service.wait_log("reload: detector switched", after=at)

        # the slow model: it loads, misses its deadlines, faults, and the service goes back by itself
        assert main(["model", "activate", slow, "--config", str(cfg)]) == 0
        os.kill(service.proc.pid, signal.SIGHUP)
        at = service.wait_log("reload: detector switched", after=at)
        at = service.wait_log("detector missed its deadline", after=at)
        at = service.wait_log(f"automatic rollback: {slow} faulted", after=at)
        at = service.wait_log(f"{slow} marked bad", after=at)
        assert (store.active().current, store.active().previous) == (a, slow)
        assert store.read_record(slow).bad and "automatic rollback" in store.read_record(slow).bad_reason
        seen = len(service.frames)
        service.wait_frames(3)
        assert service.frames[-1]["state"] == "running", service.frames[seen:]

        # a model damaged in the store after its install: the reload fails, A stays and stays active
        (store.folder(broken) / "stem_broken.onnx").write_bytes(b"\x08")
        assert main(["model", "activate", broken, "--config", str(cfg)]) == 0
        os.kill(service.proc.pid, signal.SIGHUP)
        at = service.wait_log(f"{broken} marked bad", after=at)
        at = service.wait_log("the old one stays", after=at)
        assert store.active().current == a and store.read_record(broken).bad
        service.wait_frames(1)
    finally:
        rc = service.stop()
    assert rc == 0, "\n".join(service.log[-20:])
    assert not store.read_record(a).bad and not store.read_record(b).bad

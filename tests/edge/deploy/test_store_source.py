"""The store's bookkeeping and the service's DetectorSource, on a real store in tmp_path.

The detectors here are small fakes that only carry a name (the real backends are
exercised by test_install.py and test_service_reload.py); everything else is real:
index files, active.json, the lock.
"""

from __future__ import annotations

import json
import logging

import pytest

from edge.cli import main
from edge.deploy.settings import DeployConfig
from edge.deploy.source import StoreDetectorSource
from edge.deploy.store import ModelRecord, ModelStore, atomic_write_json
from edge.detect.settings import DetectorConfig
from edge.errors import ModelConfigError, ModelError, UsageError
from firmware_link.messages import FaultBits, State


def _add(store: ModelStore, model_id: str, minute: int) -> ModelRecord:
    folder = store.folder(model_id)
    folder.mkdir(parents=True)
    (folder / "m.onnx").write_bytes(b"\x08")
    record = ModelRecord(id=model_id, artefact="m.onnx", sha256=model_id * 2, card={"name": model_id},
                         installed_at=f"2026-01-01T00:{minute:02d}:00Z", installed_by="tester")
    store.write_record(record)
    return record


class Named:
    def __init__(self, path: str | None) -> None:
        self.path = path

    def detect(self, bgr):
        return []


def _build_or_fail(fail: set[str]):
    def build(cfg: DetectorConfig) -> Named:
        if any(f in (cfg.model_path or "") for f in fail):
            raise ModelError(f"cannot load {cfg.model_path}")
        return Named(cfg.model_path)
    return build


@pytest.fixture
def store(tmp_path) -> ModelStore:
    s = ModelStore(tmp_path / "state")
    s.ensure_writable()
    for i, model_id in enumerate(["aaaaaaaaaaaa", "bbbbbbbbbbbb"]):
        _add(s, model_id, i)
    s.set_active("aaaaaaaaaaaa", None, by="tester", reason="activate")
    return s


def _source(store: ModelStore, fail: set[str] = frozenset(), **deploy) -> StoreDetectorSource:
    src = StoreDetectorSource(DetectorConfig(backend="onnxruntime"),
                              DeployConfig(state_dir=str(store.root), **deploy), build=_build_or_fail(set(fail)))
    cfg = src.active_detector_config()
    src.track(Named(cfg.model_path))
    return src


def _switch(store: ModelStore, src: StoreDetectorSource, to: str) -> None:
    store.set_active(to, store.active().current, by="tester", reason="activate")
    src.reload()


def test_atomic_write_replaces_whole_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "active.json"
    atomic_write_json(path, {"current": "a"})
    atomic_write_json(path, {"current": "b"})
    assert json.loads(path.read_text()) == {"current": "b"}
    assert [p.name for p in tmp_path.iterdir()] == ["active.json"]


def test_prune_keeps_the_active_the_previous_and_the_newest(tmp_path):
    store = ModelStore(tmp_path)
    store.ensure_writable()
    ids = [f"{i:012d}" for i in range(6)]
    for i, model_id in enumerate(ids):
        _add(store, model_id, i)
    removed = store.prune(2, {ids[0], ids[1], ids[5]})
    assert removed == ids[2:5]
    assert [r.id for r in store.records()] == [ids[0], ids[1], ids[5]]


def test_find_takes_a_unique_prefix_only(store):
    assert store.find("bbb").id == "bbbbbbbbbbbb"
    _add(store, "bbbbcccccccc", 9)
    with pytest.raises(UsageError, match="ambiguous"):
        store.find("bbb")
    with pytest.raises(UsageError, match="no installed model"):
        store.find("ffff")


def test_a_folder_without_a_readable_index_is_skipped_with_a_warning(store, caplog):
    (store.folder("bbbbbbbbbbbb") / "index.json").write_text("{", encoding="utf-8")
    with caplog.at_level(logging.WARNING):
        assert [r.id for r in store.records()] == ["aaaaaaaaaaaa"]
    assert "skipping" in caplog.text


def test_a_corrupt_active_json_is_a_config_error(store, capsys):
    store.active_path.write_text("not json", encoding="utf-8")
    assert main(["model", "list", "--state-dir", str(store.root)]) == 78
    assert "active model state" in capsys.readouterr().err


def test_a_detector_fault_within_the_window_returns_the_previous_detector(store):
    src = _source(store)
    first = src.running
    _switch(store, src, "bbbbbbbbbbbb")
    assert src.watch(State.RUNNING, 0, 10.0) is None
    back = src.watch(State.FAULT, int(FaultBits.DETECTOR), 11.0)
    assert back is first and src.running_id == "aaaaaaaaaaaa"
    assert (store.active().current, store.active().previous) == ("aaaaaaaaaaaa", "bbbbbbbbbbbb")
    record = store.read_record("bbbbbbbbbbbb")
    assert record.bad and "automatic rollback" in record.bad_reason
    assert src.watch(State.FAULT, int(FaultBits.DETECTOR), 12.0) is None, "one rollback, not a loop"


def test_a_fault_after_the_window_keeps_the_new_model(store):
    src = _source(store, rollback_window_s=5.0)
    _switch(store, src, "bbbbbbbbbbbb")
    assert src.watch(State.RUNNING, 0, 100.0) is None
    assert src.watch(State.RUNNING, 0, 105.5) is None      # the window has passed: previous unloaded
    assert src.watch(State.FAULT, int(FaultBits.DETECTOR), 106.0) is None
    assert store.active().current == "bbbbbbbbbbbb" and not store.read_record("bbbbbbbbbbbb").bad


@pytest.mark.parametrize(("state", "bits"), [
    (State.FAULT, int(FaultBits.CAMERA)),       # the camera went away: not the model's doing
    (State.DEGRADED, int(FaultBits.DETECTOR)),  # slow but not failing: degraded, not a fault
])
def test_no_rollback_for_what_is_not_a_detector_fault(store, state, bits):
    src = _source(store)
    _switch(store, src, "bbbbbbbbbbbb")
    assert src.watch(state, bits, 1.0) is None and src.watch(state, bits, 2.0) is None
    assert store.active().current == "bbbbbbbbbbbb"


def test_rollback_fault_s_waits_for_the_fault_to_last(store):
    src = _source(store, rollback_fault_s=2.0)
    _switch(store, src, "bbbbbbbbbbbb")
    fault = int(FaultBits.DETECTOR)
    assert src.watch(State.FAULT, fault, 1.0) is None
    assert src.watch(State.RUNNING, 0, 2.0) is None          # it cleared: the clock starts again
    assert src.watch(State.FAULT, fault, 3.0) is None
    assert src.watch(State.FAULT, fault, 4.5) is None
    assert src.watch(State.FAULT, fault, 5.0) is not None


def test_a_reload_that_raises_marks_the_model_bad_and_restores_the_active_one(store):
    src = _source(store, fail={"bbbbbbbbbbbb"})
    first = src.running
    store.set_active("bbbbbbbbbbbb", "aaaaaaaaaaaa", by="tester", reason="activate")
    with pytest.raises(ModelError):
        src.reload()
    assert src.running is first and src.running_id == "aaaaaaaaaaaa"
    assert store.active().current == "aaaaaaaaaaaa" and store.read_record("bbbbbbbbbbbb").bad


def test_a_rollback_inside_the_window_reuses_the_loaded_detector(store):
    src = _source(store)
    first = src.running
    _switch(store, src, "bbbbbbbbbbbb")
    src.watch(State.RUNNING, 0, 1.0)
    src.build = _build_or_fail({"aaaaaaaaaaaa"})     # building it again would raise
    store.set_active("aaaaaaaaaaaa", "bbbbbbbbbbbb", by="tester", reason="rollback")
    assert src.reload() is first and src.running_id == "aaaaaaaaaaaa"


def test_a_reload_of_the_running_model_builds_nothing(store):
    src = _source(store, fail={"aaaaaaaaaaaa"})      # building it again would raise
    assert src.reload() is src.running


def test_the_service_records_that_a_model_ran_after_ran_ok_frames(store):
    src = _source(store, ran_ok_frames=3)
    for _ in range(2):
        src.running.detect(None)
    src.watch(State.RUNNING, 0, 1.0)
    assert not store.read_record("aaaaaaaaaaaa").ran_ok
    src.running.detect(None)
    src.watch(State.RUNNING, 0, 2.0)
    record = store.read_record("aaaaaaaaaaaa")
    assert record.ran_ok and record.ran_ok_how == "service ran 3 frames"


def test_an_active_model_missing_from_the_store_is_a_config_error(store, tmp_path):
    store.set_active("cccccccccccc", "aaaaaaaaaaaa", by="tester", reason="activate")
    src = StoreDetectorSource(DetectorConfig(), DeployConfig(state_dir=str(store.root)))
    with pytest.raises(ModelConfigError, match="not in the store"):
        src.active_detector_config()


def test_no_store_means_the_config_model(tmp_path):
    src = StoreDetectorSource(DetectorConfig(model_path="x.onnx"), DeployConfig(state_dir=str(tmp_path / "none")))
    assert src.active_detector_config().model_path == "x.onnx" and src.running_id is None

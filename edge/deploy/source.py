"""The service's side of the store: load the active model on reload, roll a failing one back.

:class:`StoreDetectorSource` is the loop's ``DetectorSource``
(:mod:`edge.service.loop`). On SIGHUP the loop calls :meth:`reload`, which
builds and warms up the model ``active.json`` names; the detector that ran until
then stays loaded for ``deploy.rollback_window_s``. The loop calls :meth:`watch`
after every frame: a detector fault within the window (after
``deploy.rollback_fault_s``) returns the previous detector at once, without a
load, and the store records the new model as bad and the previous one as active
again. A reload that raises is the same verdict, reached before the switch.

Every store write from here is logged and survived: the service must keep running
on a detector even when the state directory cannot be written.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

from edge.deploy.settings import DeployConfig
from edge.deploy.store import ModelStore
from edge.detect.registry import build_detector
from edge.detect.settings import DetectorConfig
from edge.errors import ModelConfigError, TomatoEdgeError
from firmware_link.messages import FaultBits, State

logger = logging.getLogger(__name__)


class CountingDetector:
    """A detector that counts its calls, so the store can record that a model ran."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.frames = 0

    def detect(self, bgr):
        self.frames += 1
        return self.inner.detect(bgr)

    def __getattr__(self, name: str):
        return getattr(self.inner, name)


def _label(model_id: str | None) -> str:
    return model_id or "the config's own model"


class StoreDetectorSource:
    """Serves the loop's reloads from the store at ``deploy.state_dir``.

    Parameters
    ----------
    detector : DetectorConfig
        The configured backend and thresholds; ``model_path`` as configured (used
        when ``active.json`` names no model).
    deploy : DeployConfig
    build : callable
        ``build(DetectorConfig) -> Detector``; :func:`build_detector` by default.
    """

    def __init__(self, detector: DetectorConfig, deploy: DeployConfig, *,
                 build: Callable = build_detector) -> None:
        self.base = detector
        self.deploy = deploy
        self.store = ModelStore(deploy.state_dir)
        self.build = build
        self.running_id: str | None = None
        self.running: CountingDetector | None = None
        self._previous: tuple[str | None, CountingDetector] | None = None
        self._window_from_s: float | None = None
        self._fault_from_s: float | None = None
        self._ran_recorded: set[str | None] = set()

    # -- start-up ------------------------------------------------------------------
    def active_detector_config(self) -> DetectorConfig:
        """The detector settings of the active model: the config's, with its store path.

        Raises
        ------
        ModelConfigError
            ``active.json`` names a model that is not in the store.
        """
        if not self.store.active_path.exists():
            return self.base
        active = self.store.active()
        self.running_id = active.current
        return self._config_of(active.current)

    def _config_of(self, model_id: str | None) -> DetectorConfig:
        if model_id is None:
            return self.base
        if not (self.store.folder(model_id) / "index.json").is_file():
            raise ModelConfigError(f"the active model {model_id} ({self.store.active_path}) is not in the store "
                                   f"{self.store.models_dir}: activate an installed one "
                                   f"(tomato-edge model list / activate)")
        record = self.store.read_record(model_id)
        return self.base.model_copy(update={"model_path": str(self.store.artefact_path(record))})

    def track(self, detector) -> CountingDetector:
        """Wrap the detector the service started with, so its frames are counted."""
        self.running = CountingDetector(detector)
        logger.info("model store %s: running %s", self.store.root, _label(self.running_id))
        return self.running

    # -- the loop's DetectorSource ---------------------------------------------------
    def reload(self) -> CountingDetector:
        """Build and warm up the active model; on failure mark it bad and restore the running one."""
        target = self.store.active().current
        if target == self.running_id and self.running is not None:
            logger.info("reload: %s is already running", _label(target))
            return self.running
        if self._previous is not None and self._previous[0] == target:
            # A rollback inside the window: the previous detector is still loaded and warm.
            logger.info("reload: back to %s, still loaded", _label(target))
            detector = self._previous[1]
        else:
            logger.info("reload: loading %s", _label(target))
            try:
                detector = CountingDetector(self.build(self._config_of(target)))
            except TomatoEdgeError as exc:
                self._reject(target, f"failed to load in the service: {exc}")
                raise
        self._previous = (self.running_id, self.running) if self.running is not None else None
        self.running_id, self.running = target, detector
        self._window_from_s = None          # set by the next watch, on the loop's own clock
        self._fault_from_s = None
        return detector

    def watch(self, state: State, fault_bits: int, now_s: float) -> CountingDetector | None:
        """The previous detector when the new one faults within the window, else None."""
        self._note_ran(fault_bits)
        if self._previous is None:
            return None
        if self._window_from_s is None:
            self._window_from_s = now_s
        if now_s - self._window_from_s > self.deploy.rollback_window_s:
            logger.info("model %s kept: no detector fault in the %g s after the switch; the previous one "
                        "is unloaded", _label(self.running_id), self.deploy.rollback_window_s)
            self._previous = None
            return None
        if not (state is State.FAULT and fault_bits & FaultBits.DETECTOR):
            self._fault_from_s = None
            return None
        if self._fault_from_s is None:
            self._fault_from_s = now_s
        if now_s - self._fault_from_s < self.deploy.rollback_fault_s:
            return None
        return self._roll_back(now_s)

    def _roll_back(self, now_s: float) -> CountingDetector:
        bad_id = self.running_id
        (self.running_id, self.running), self._previous = self._previous, None
        logger.error("automatic rollback: %s faulted (detector) %.1f s after the switch; back to %s",
                     _label(bad_id), now_s - self._window_from_s, _label(self.running_id))
        self._reject(bad_id, f"detector fault within {self.deploy.rollback_window_s:g} s of the switch "
                             f"(automatic rollback)")
        return self.running

    # -- store records ---------------------------------------------------------------
    def _reject(self, bad_id: str | None, reason: str) -> None:
        """Mark ``bad_id`` bad and make the running model the active one again."""
        try:
            with self.store.lock():
                if bad_id is not None:
                    record = self.store.read_record(bad_id).model_copy(update={"bad": True, "bad_reason": reason})
                    self.store.write_record(record)
                self.store.set_active(self.running_id, bad_id, by="service", reason=f"automatic rollback: {reason}")
        except (OSError, TomatoEdgeError) as exc:
            logger.error("model store %s: cannot record that %s is bad (%s)", self.store.root, _label(bad_id), exc)
            return
        logger.error("model store: %s marked bad (%s); %s is active again", _label(bad_id), reason,
                     _label(self.running_id))

    def _note_ran(self, fault_bits: int) -> None:
        model_id, running = self.running_id, self.running
        if (model_id is None or model_id in self._ran_recorded or running is None
                or running.frames < self.deploy.ran_ok_frames or fault_bits & FaultBits.DETECTOR):
            return
        self._ran_recorded.add(model_id)
        how = f"service ran {running.frames} frames"
        try:
            with self.store.lock():
                record = self.store.read_record(model_id)
                earlier = f"; {record.ran_ok_how}" if record.ran_ok_how else ""
                self.store.write_record(record.model_copy(update={"ran_ok": True, "ran_ok_how": how + earlier}))
        except (OSError, TomatoEdgeError) as exc:
            logger.error("model store %s: cannot record that %s ran (%s)", self.store.root, model_id, exc)
            return
        logger.info("model store: %s ran %d frames in the service", model_id, running.frames)

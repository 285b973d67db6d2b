"""The versioned model store under the state directory.

Layout::

    <state_dir>/
      active.json              {"current": ID | null, "previous": ID | null, ...}
      .lock                    flock(2) of every change, so two commands never interleave
      models/<ID>/             ID = the first 12 hex digits of the artefact's sha256
        <artefact> [<.bin>]    copied as installed, never overwritten
        <artefact>.card.json   its card
        index.json             the record: card, sha256, who and when, ran_ok, bad

A model's folder appears whole or not at all: install fills a hidden staging
folder inside ``models/`` and renames it into place. ``active.json`` and each
``index.json`` are replaced atomically (write a temporary file, fsync,
``os.replace``), so the service reading them on reload never sees half a file.
``current: null`` means the config's own ``detector.model_path`` (or the shipped
default): the model the service ran before anything was activated.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import fcntl
import getpass
import json
import logging
import os
import shutil
import tempfile
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from edge.errors import ConfigError, UsageError, validation_summary

logger = logging.getLogger(__name__)

ID_LENGTH = 12
INDEX_NAME = "index.json"
ACTIVE_NAME = "active.json"
STAGING_PREFIX = ".incoming-"


class ModelRecord(BaseModel):
    """What the store knows of one installed model (its ``index.json``)."""

    model_config = ConfigDict(extra="forbid", protected_namespaces=())

    id: str = Field(description="First 12 hex digits of the artefact's sha256; the folder's name.")
    artefact: str = Field(description="File name of the artefact in the model's folder (.onnx or .xml).")
    sha256: str = Field(description="sha256 of the artefact (.xml followed by .bin for IR), as its card says.")
    card: dict = Field(description="The card as installed.")
    source: str = Field("", description="Where the artefact was installed from.")
    installed_at: str = Field(description="UTC time of the install, ISO 8601.")
    installed_by: str = Field(description="The user who ran the install (SUDO_USER when run with sudo).")
    check: dict = Field(default_factory=dict, description="Install's check on this machine: backend, runs, median_ms, detections.")
    ran_ok: bool = Field(False, description="The model ran: install's check passed, or the service ran ran_ok_frames frames on it.")
    ran_ok_how: str = Field("", description="How ran_ok was earned, latest first.")
    bad: bool = Field(False, description="Rolled back or failed to load in the service; activate needs --force.")
    bad_reason: str = Field("", description="Why it was marked bad.")


class ActiveState(BaseModel):
    """The active model (``active.json``): the one the service loads on reload."""

    model_config = ConfigDict(extra="forbid")

    current: str | None = Field(None, description="Active model ID; null: the config's own model.")
    previous: str | None = Field(None, description="The model active before it; rollback returns there.")
    switched_at: str = Field("", description="UTC time of the last switch.")
    switched_by: str = Field("", description="Who switched (a user, or 'service' for an automatic rollback).")
    reason: str = Field("", description="Why (activate, rollback, automatic rollback).")


def utc_now() -> str:
    return dt.datetime.now(dt.timezone.utc).replace(microsecond=0).isoformat().replace("+00:00", "Z")


def invoking_user() -> str:
    """The person behind this command: SUDO_USER under sudo, else the login name."""
    sudo = os.environ.get("SUDO_USER")
    if sudo:
        return sudo
    try:
        return getpass.getuser()
    except (KeyError, OSError):   # no passwd entry (a container's arbitrary uid)
        return f"uid {os.getuid()}"


def atomic_write_json(path: Path, data: dict) -> None:
    """Write ``data`` to ``path`` so a reader sees the old file or the new one, never half."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(data, fh, indent=2, sort_keys=True)
            fh.write("\n")
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    fsync_dir(path.parent)


def fsync_dir(path: Path) -> None:
    """Make a rename in ``path`` durable (a power cut on a harvester is routine)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _read_json(path: Path, model: type[BaseModel], what: str) -> BaseModel:
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise ConfigError(f"cannot read {what} {path}: {e.strerror}") from None
    except ValueError as e:
        raise ConfigError(f"{what} {path} is not JSON ({e}); restore it or remove it") from None
    try:
        return model.model_validate(raw)
    except ValidationError as e:
        raise ConfigError(f"{what} {path} is invalid: {validation_summary(e)}") from None


class ModelStore:
    """The store at ``root`` (the configured ``deploy.state_dir``).

    Parameters
    ----------
    root : path
        The state directory; it need not exist until something is written.
    """

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root).expanduser()
        self.models_dir = self.root / "models"
        self.active_path = self.root / ACTIVE_NAME

    # -- access --------------------------------------------------------------------
    def ensure_writable(self) -> None:
        """Create the store's folders, or refuse with what to do when this user cannot.

        Raises
        ------
        ConfigError
            The state directory (or the first existing folder above it) is not
            writable by this user.
        """
        probe = self.root
        while not probe.exists() and probe.parent != probe:
            probe = probe.parent
        if not os.access(probe, os.W_OK | os.X_OK) or (
                self.models_dir.exists() and not os.access(self.models_dir, os.W_OK | os.X_OK)):
            raise ConfigError(
                f"the model store {self.root} is not writable by user {invoking_user()} "
                f"(uid {os.getuid()}): run the command as the service's user "
                f"(sudo -u tomato-edge tomato-edge model ...), or point deploy.state_dir "
                f"(or --state-dir) at a directory you can write")
        try:
            self.models_dir.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise ConfigError(f"cannot create the model store {self.models_dir}: {e.strerror}") from None

    @contextlib.contextmanager
    def lock(self):
        """Hold the store's lock: one change at a time across processes."""
        self.root.mkdir(parents=True, exist_ok=True)
        with open(self.root / ".lock", "a+") as fh:
            fcntl.flock(fh, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(fh, fcntl.LOCK_UN)

    # -- models --------------------------------------------------------------------
    def folder(self, model_id: str) -> Path:
        return self.models_dir / model_id

    def artefact_path(self, record: ModelRecord) -> Path:
        return self.folder(record.id) / record.artefact

    def records(self) -> list[ModelRecord]:
        """Every installed model, oldest first; a folder without a readable index is skipped."""
        if not self.models_dir.is_dir():
            return []
        out = []
        for folder in sorted(self.models_dir.iterdir()):
            if folder.name.startswith(".") or not folder.is_dir():
                continue
            try:
                out.append(self.read_record(folder.name))
            except ConfigError as e:
                logger.warning("model store: skipping %s: %s", folder, e)
        return sorted(out, key=lambda r: (r.installed_at, r.id))

    def read_record(self, model_id: str) -> ModelRecord:
        return _read_json(self.folder(model_id) / INDEX_NAME, ModelRecord, "model record")

    def find(self, given: str) -> ModelRecord:
        """The installed model ``given`` names: its full ID or an unambiguous prefix.

        Raises
        ------
        UsageError
            No model, or several, match.
        """
        matches = [r for r in self.records() if r.id.startswith(given.lower())] if given else []
        if len(matches) == 1:
            return matches[0]
        if not matches:
            known = ", ".join(r.id for r in self.records()) or "none installed"
            raise UsageError(f"no installed model {given!r} in {self.models_dir} (installed: {known})")
        raise UsageError(f"model ID {given!r} is ambiguous: {', '.join(r.id for r in matches)}")

    def write_record(self, record: ModelRecord) -> None:
        atomic_write_json(self.folder(record.id) / INDEX_NAME, record.model_dump())

    def update_record(self, model_id: str, **changes) -> ModelRecord:
        """Change fields of an installed model's record, under the lock."""
        with self.lock():
            record = self.read_record(model_id).model_copy(update=changes)
            self.write_record(record)
        return record

    def staging(self) -> Path:
        """A fresh hidden folder inside ``models/`` for an install under way."""
        return Path(tempfile.mkdtemp(dir=self.models_dir, prefix=STAGING_PREFIX))

    def commit(self, staging: Path, record: ModelRecord) -> None:
        """Write the record into ``staging`` and rename it into place (caller holds the lock)."""
        atomic_write_json(staging / INDEX_NAME, record.model_dump())
        os.rename(staging, self.folder(record.id))   # never over an existing folder
        fsync_dir(self.models_dir)

    def prune(self, max_models: int, keep: set[str | None]) -> list[str]:
        """Remove the oldest models beyond ``max_models``, never one in ``keep``.

        Returns
        -------
        list of str
            The IDs removed.
        """
        records = self.records()
        removable = [r for r in records if r.id not in keep]
        removed = []
        while len(records) - len(removed) > max_models and removable:
            victim = removable.pop(0)
            shutil.rmtree(self.folder(victim.id))
            removed.append(victim.id)
            logger.info("model store: removed %s (%s), the oldest beyond deploy.max_models=%d",
                        victim.id, victim.artefact, max_models)
        return removed

    # -- the active model ------------------------------------------------------------
    def active(self) -> ActiveState:
        """The active state; no ``active.json`` yet means the config's own model."""
        if not self.active_path.exists():
            return ActiveState()
        return _read_json(self.active_path, ActiveState, "active model state")

    def set_active(self, current: str | None, previous: str | None, *, by: str, reason: str) -> ActiveState:
        """Switch ``active.json`` atomically (caller holds the lock)."""
        state = ActiveState(current=current, previous=previous, switched_at=utc_now(), switched_by=by,
                            reason=reason)
        atomic_write_json(self.active_path, state.model_dump())
        return state

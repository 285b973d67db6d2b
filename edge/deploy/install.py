"""Putting a model into the store, and switching the active one.

Install refuses before it writes whatever it can tell from the files alone (a
missing .bin, a card that is missing, edited or disagrees with the artefact's
sha256, an input size or class list the config does not expect, too little free
space), then copies into a staging folder, checks the copy's hash again, runs the
model on this machine (:func:`edge.deploy.check.check_model`) and only then
renames the folder into place. A refusal at any step leaves the store and the
active model as they were.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

from edge.deploy.check import check_model
from edge.deploy.settings import DeployConfig
from edge.deploy.store import ID_LENGTH, ModelRecord, ModelStore, invoking_user, utc_now
from edge.detect.card import artefact_files, card_path, check_card_against_config, load_card
from edge.detect.settings import DetectorConfig
from edge.errors import ConfigError, ModelConfigError, TomatoEdgeError, UsageError

logger = logging.getLogger(__name__)

_MIB = 1024 * 1024


def source_files(artefact: Path) -> list[Path]:
    """The artefact's files and its card, each of which must be there.

    Raises
    ------
    ModelConfigError
        Not an .onnx or .xml, or a file (an IR's .bin, the card) is missing.
    """
    if artefact.suffix not in (".onnx", ".xml"):
        raise ModelConfigError(f"{artefact} is not a model artefact: give the .onnx file or the OpenVINO "
                               f"IR's .xml (with its .bin and card beside it)")
    files = [*artefact_files(artefact), card_path(artefact)]
    for f in files:
        if not f.is_file():
            what = {".bin": "the IR's weights", ".json": "its card"}.get(f.suffix, "the artefact")
            raise ModelConfigError(f"cannot install {artefact}: {what} {f} is missing (an IR needs its .bin, "
                                   f"every artefact its .card.json)")
    return files


def check_free_space(store: ModelStore, needed_bytes: int, deploy: DeployConfig) -> None:
    """Refuse an install that would leave less than ``deploy.min_free_mb`` on the store's disk."""
    free = shutil.disk_usage(store.models_dir).free
    keep = deploy.min_free_mb * _MIB
    if free - needed_bytes < keep:
        raise ConfigError(f"not enough free space for the model in {store.models_dir}: it needs "
                          f"{needed_bytes / _MIB:.1f} MiB, {free / _MIB:.1f} MiB are free and "
                          f"deploy.min_free_mb={deploy.min_free_mb:g} must stay free; remove old models "
                          f"(lower deploy.max_models) or free the disk")


def install_model(artefact: str | Path, detector: DetectorConfig, deploy: DeployConfig,
                  store: ModelStore, *, activate: bool = False) -> tuple[ModelRecord, bool]:
    """Copy, verify, check and record one artefact; optionally make it active.

    Parameters
    ----------
    artefact : path
        The .onnx, or the IR's .xml; its .bin and card beside it.
    detector : DetectorConfig
        The configured backend, and the input size and classes it expects.
    deploy : DeployConfig
    store : ModelStore
    activate : bool
        Switch ``active.json`` to it once it is recorded.

    Returns
    -------
    (ModelRecord, bool)
        The record, and whether it was new (False: already installed, untouched).

    Raises
    ------
    ConfigError
        The store is not writable or the disk too full (exit 78).
    ModelConfigError
        A file missing, a card or hash that does not match, a card the config
        does not expect, an artefact the backend cannot read (exit 78).
    ModelError
        The model does not run, or runs over the latency budget (exit 65).
    """
    store.ensure_writable()
    src = Path(artefact).expanduser()
    files = source_files(src)
    card = load_card(src)
    check_card_against_config(card, detector, source=src)
    model_id = card.sha256[:ID_LENGTH]
    if store.folder(model_id).exists():
        record = store.read_record(model_id)
        logger.info("model %s is already installed as %s; nothing copied", src.name, model_id)
        new = False
    else:
        check_free_space(store, sum(f.stat().st_size for f in files), deploy)
        record = _copy_check_record(src, files, model_id, detector, deploy, store)
        new = True
    if activate:
        activate_model(store, record.id, force=False, reason="install --activate")
    return record, new


def _copy_check_record(src: Path, files: list[Path], model_id: str, detector: DetectorConfig,
                       deploy: DeployConfig, store: ModelStore) -> ModelRecord:
    staging = store.staging()
    try:
        for f in files:
            shutil.copyfile(f, staging / f.name)
        copied = staging / src.name
        card = load_card(copied)            # the copy, hashed again: a short copy is caught here
        try:
            check = check_model(copied, detector, deploy)
        except TomatoEdgeError as e:     # the same family, said of the file the user gave
            raise type(e)(f"{src} failed install's check on detector.backend {detector.backend!r}, "
                          f"nothing installed: "
                          f"{str(e).replace(str(staging), '<store>')}") from None
        record = ModelRecord(id=model_id, artefact=src.name, sha256=card.sha256, card=card.model_dump(),
                             source=str(src.resolve()), installed_at=utc_now(), installed_by=invoking_user(),
                             check=check, ran_ok=True,
                             ran_ok_how=f"install check on {check['host']} ({check['backend']})")
        with store.lock():
            store.commit(staging, record)
            active = store.active()
            removed = store.prune(deploy.max_models, {active.current, active.previous, model_id})
    except OSError as e:
        raise ConfigError(f"cannot copy {src.name} into the model store {store.models_dir}: {e.strerror} "
                          f"(a full disk? a read-only mount?)") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    if removed:
        logger.info("model store: kept %d models (deploy.max_models); removed %s", deploy.max_models,
                    ", ".join(removed))
    logger.info("installed %s as %s in %s", src.name, model_id, store.folder(model_id))
    return record


def activate_model(store: ModelStore, given: str | None, *, force: bool, reason: str,
                   by: str | None = None):
    """Make ``given`` (an ID, a prefix, or None for the config's own model) the active model.

    Raises
    ------
    UsageError
        No such model, or one marked bad without ``force``.
    """
    with store.lock():
        record = store.find(given) if given is not None else None
        if record is not None and record.bad and not force:
            raise UsageError(f"model {record.id} is marked bad ({record.bad_reason}); activate it with "
                             f"--force if you mean it")
        state = store.active()
        target = record.id if record is not None else None
        if target == state.current:
            logger.info("model %s is already the active one", target or "(the config's own)")
            return state
        return store.set_active(target, state.current, by=by or invoking_user(), reason=reason)


def rollback_model(store: ModelStore, *, force: bool):
    """Make the previous model the active one again (and the current one the previous).

    Raises
    ------
    UsageError
        Nothing was switched yet, or the previous model is marked bad (without ``force``).
    """
    with store.lock():
        state = store.active()
        if not state.switched_at:
            raise UsageError(f"no switch to roll back in {store.active_path}: no model was activated yet")
        if state.previous is not None:
            record = store.read_record(state.previous)
            if record.bad and not force:
                raise UsageError(f"the previous model {record.id} is marked bad ({record.bad_reason}); "
                                 f"roll back to it with --force if you mean it")
        return store.set_active(state.previous, state.current, by=invoking_user(), reason="rollback")

"""``tomato-edge model install / list / activate / rollback`` on real artefacts and a real store.

Every refusal is a row of one table: the command's exit status, the reason in its
message, and a store (the active model included) left byte for byte as it was.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from edge.cli import main
from edge.deploy.store import ModelStore
from edge.detect.card import load_card, write_card

from ._fixtures import ORT_FP32, ORT_INT8, OV_INT8, copy_artefact, snapshot, with_card, write_config


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """A store with the shipped OpenVINO INT8 model installed and active (one real check)."""
    base = tmp_path_factory.mktemp("store")
    state = base / "state"
    cfg = write_config(base / "c.yaml", state_dir=state)
    assert main(["model", "install", str(OV_INT8), "--activate", "--config", str(cfg)]) == 0
    return state


@pytest.fixture
def store_copy(installed, tmp_path) -> Path:
    state = tmp_path / "state"
    shutil.copytree(installed, state)
    return state


def _ids(state: Path) -> list[str]:
    return sorted(p.name for p in (state / "models").iterdir())


def test_install_copies_verifies_checks_and_records_with_provenance(installed, capsys):
    store = ModelStore(installed)
    (record,) = store.records()
    card = load_card(OV_INT8)
    assert record.id == card.sha256[:12] and record.sha256 == card.sha256
    folder = store.folder(record.id)
    assert sorted(p.name for p in folder.iterdir()) == sorted(
        ["index.json", OV_INT8.name, OV_INT8.with_suffix(".bin").name, f"{OV_INT8.stem}.card.json"])
    assert load_card(folder / OV_INT8.name).sha256 == card.sha256   # the copy is whole
    assert record.ran_ok and not record.bad
    assert record.check["backend"] == "openvino" and record.check["runs"] == 2
    assert record.check["median_ms"] > 0
    assert record.installed_by and record.installed_at.endswith("Z")
    assert store.active().current == record.id and store.active().previous is None
    assert main(["model", "list", "--state-dir", str(installed)]) == 0
    out = capsys.readouterr().out
    for shown in (record.id, card.sha256, card.training_data, card.training_command, "int8",
                  f"by {record.installed_by}", "(active)", "install check"):
        assert shown in out, f"model list does not show {shown!r}:\n{out}"


def test_installing_the_same_model_again_overwrites_nothing(store_copy, capsys):
    before = snapshot(store_copy)
    cfg = write_config(store_copy.parent / "c.yaml", state_dir=store_copy)
    assert main(["model", "install", str(OV_INT8), "--config", str(cfg)]) == 0
    assert snapshot(store_copy) == before


def test_activate_and_rollback_switch_active_json_and_swap_back(store_copy, capsys):
    assert main(["model", "install", str(ORT_INT8), "--state-dir", str(store_copy),
                 "--config", str(write_config(store_copy.parent / "c.yaml", state_dir=store_copy,
                                              backend="onnxruntime"))]) == 0
    store = ModelStore(store_copy)
    ov_id, ort_id = load_card(OV_INT8).sha256[:12], load_card(ORT_INT8).sha256[:12]
    assert store.active().current == ov_id, "install without --activate must not switch"
    assert main(["model", "activate", ort_id[:6], "--state-dir", str(store_copy)]) == 0
    assert (store.active().current, store.active().previous) == (ort_id, ov_id)
    assert main(["model", "rollback", "--state-dir", str(store_copy)]) == 0
    assert (store.active().current, store.active().previous) == (ov_id, ort_id)
    capsys.readouterr()
    assert main(["model", "list", "--json", "--state-dir", str(store_copy)]) == 0
    listing = json.loads(capsys.readouterr().out)
    assert listing["active"]["current"] == ov_id and listing["active"]["reason"] == "rollback"
    assert sorted(m["id"] for m in listing["models"]) == sorted([ov_id, ort_id])


def test_a_model_marked_bad_needs_force(store_copy, capsys):
    store = ModelStore(store_copy)
    ov_id = store.active().current
    assert main(["model", "install", str(ORT_INT8), "--activate", "--state-dir", str(store_copy),
                 "--config", str(write_config(store_copy.parent / "c.yaml", state_dir=store_copy,
                                              backend="onnxruntime"))]) == 0
    ort_id = store.active().current
    store.update_record(ov_id, bad=True, bad_reason="detector fault within 300 s of the switch")
    capsys.readouterr()
    assert main(["model", "rollback", "--state-dir", str(store_copy)]) == 64
    assert "marked bad" in capsys.readouterr().err and store.active().current == ort_id
    assert main(["model", "activate", ov_id, "--state-dir", str(store_copy)]) == 64
    assert "--force" in capsys.readouterr().err and store.active().current == ort_id
    assert main(["model", "activate", ov_id, "--force", "--state-dir", str(store_copy)]) == 0
    assert store.active().current == ov_id


def test_activate_refuses_an_unknown_id(store_copy, capsys):
    before = snapshot(store_copy)
    assert main(["model", "activate", "0123456789ab", "--state-dir", str(store_copy)]) == 64
    assert "no installed model" in capsys.readouterr().err
    assert snapshot(store_copy) == before


# -- refusals: (why, make the artefact in tmp, config changes, exit status, the message says) ----------
def _truncated(tmp: Path) -> Path:
    dst = copy_artefact(ORT_INT8, tmp / "in")
    dst.write_bytes(dst.read_bytes()[: dst.stat().st_size // 2])
    return dst


def _truncated_and_resealed(tmp: Path) -> Path:
    dst = _truncated(tmp)
    write_card(dst, load_card(dst, verify_hash=False).model_copy(update={"sha256": _sha(dst)}))
    return dst


def _sha(path: Path) -> str:
    from edge.detect.card import sha256_of

    return sha256_of(path)


def _card_of_another_model(tmp: Path) -> Path:
    dst = copy_artefact(ORT_INT8, tmp / "in")
    shutil.copyfile(ORT_INT8.with_name("stem_fastmlca_n_fp32.card.json"), dst.with_name(f"{dst.stem}.card.json"))
    return dst


def _ir_without_bin(tmp: Path) -> Path:
    dst = copy_artefact(OV_INT8, tmp / "in")
    dst.with_suffix(".bin").unlink()
    return dst


def _no_card(tmp: Path) -> Path:
    dst = copy_artefact(ORT_INT8, tmp / "in")
    dst.with_name(f"{dst.stem}.card.json").unlink()
    return dst


REFUSALS = [
    # half the bytes, the card as shipped: the hash says so before anything loads
    ("truncated", _truncated, {}, {}, 78, "does not match its card"),
    # half the bytes under a card re-sealed over them: it passes its card and fails to load (65)
    ("truncated, card re-sealed", _truncated_and_resealed, {"backend": "onnxruntime"}, {}, 65, "cannot load"),
    # the FP32 card beside the INT8 file
    ("card of another model", _card_of_another_model, {}, {}, 78, "sha256"),
    # an IR's .xml alone
    ("IR without its .bin", _ir_without_bin, {}, {}, 78, ".bin"),
    # an artefact without its card
    ("no card", _no_card, {}, {}, 78, "card.json"),
    # a card for a 320-pixel input under a config that expects 640
    ("other input size", lambda t: with_card(ORT_INT8, t / "in", "s320", imgsz=320, input_hw=None), {"imgsz": 640}, {}, 78,
     "input size 320"),
    # a two-class card under a config that expects the one class stem
    ("other class list", lambda t: with_card(ORT_INT8, t / "in", "two", class_names=["stem", "leaf"]),
     {"class_names": ["stem"]}, {}, 78, "classes"),
    # the disk would keep less than deploy.min_free_mb free (the check before any copy)
    ("full disk", lambda t: copy_artefact(ORT_INT8, t / "in"), {"backend": "onnxruntime"},
     {"min_free_mb": 1_000_000}, 78, "not enough free space"),
    # it runs, but over the latency budget on this machine
    ("over the latency budget", lambda t: copy_artefact(ORT_INT8, t / "in"), {"backend": "onnxruntime"},
     {"latency_budget_ms": 0.01}, 65, "latency_budget_ms"),
]


@pytest.mark.parametrize(("make", "detector", "deploy", "status", "says"),
                         [r[1:] for r in REFUSALS], ids=[r[0] for r in REFUSALS])
def test_bad_input_is_refused_and_the_store_is_untouched(store_copy, tmp_path, capsys, make, detector, deploy,
                                                         status, says):
    artefact = make(tmp_path)
    cfg = write_config(tmp_path / "c.yaml", state_dir=store_copy, detector=detector, deploy=deploy)
    before = snapshot(store_copy)
    rc = main(["model", "install", str(artefact), "--activate", "--config", str(cfg)])
    err = capsys.readouterr().err
    assert rc == status, err
    assert says in err, err
    assert snapshot(store_copy) == before, "a refused install changed the store"
    assert not [p for p in (store_copy / "models").iterdir() if p.name.startswith(".")], "staging left behind"


def test_a_user_who_cannot_write_the_state_dir_is_told_what_to_do(tmp_path):
    state = tmp_path / "state"
    state.mkdir(mode=0o700)
    command = [sys.executable, "-m", "edge.cli", "model", "install", str(ORT_INT8), "--state-dir", str(state)]
    if os.geteuid() == 0:
        # Root writes anywhere through CAP_DAC_OVERRIDE: take it (and DAC_READ_SEARCH) away,
        # and give the directory to another user, as the service user owns /var/lib/tomato-edge.
        if shutil.which("setpriv") is None:
            pytest.skip("running as root without setpriv(1) to drop CAP_DAC_OVERRIDE")
        os.chown(state, 65534, 65534)
        command = ["setpriv", "--bounding-set=-dac_override,-dac_read_search", *command]
    else:
        state.chmod(0o500)
    env = {k: v for k, v in os.environ.items() if k != "SUDO_USER"}
    before = snapshot(state)
    proc = subprocess.run(command, capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 78, proc.stderr
    assert "not writable by user" in proc.stderr and "sudo -u tomato-edge" in proc.stderr, proc.stderr
    assert snapshot(state) == before


def test_a_real_full_disk_is_refused_before_anything_is_copied(tmp_path, capsys):
    """A 1 MiB tmpfs as the state directory: the model does not fit."""
    state = tmp_path / "state"
    state.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(state)],
                                           capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here (the min_free_mb row of the refusal table covers the check)")
    try:
        cfg = write_config(tmp_path / "c.yaml", state_dir=state, backend="onnxruntime", deploy={"min_free_mb": 0})
        assert main(["model", "install", str(ORT_INT8), "--activate", "--config", str(cfg)]) == 78
        assert "not enough free space" in capsys.readouterr().err
        assert [p.name for p in (state / "models").iterdir()] == [] and not (state / "active.json").exists()
    finally:
        subprocess.run(["umount", str(state)], check=True)


def test_a_full_store_keeps_the_active_the_previous_and_the_newest(store_copy, capsys):
    """max_models 1: the active and the newest model stay, the one in between goes."""
    cfg = write_config(store_copy.parent / "c.yaml", state_dir=store_copy, backend="onnxruntime",
                       deploy={"max_models": 1})
    ov_id = ModelStore(store_copy).active().current
    ort_id = _install_id(ORT_INT8, cfg)
    assert _ids(store_copy) == sorted([ov_id, ort_id]), "the active one and the newest are both kept"
    fp32_id = _install_id(ORT_FP32, cfg)
    assert _ids(store_copy) == sorted([ov_id, fp32_id])
    assert main(["model", "activate", fp32_id, "--config", str(cfg)]) == 0
    again = _install_id(with_card(ORT_INT8, store_copy.parent / "in", "again", notes="same bytes"), cfg)
    assert again == ort_id and _ids(store_copy) == sorted([ov_id, fp32_id, ort_id]), (
        "the previous (ov) and the active (fp32) stay beside the newest")


def _install_id(artefact: Path, cfg: Path) -> str:
    assert main(["model", "install", str(artefact), "--config", str(cfg)]) == 0
    return load_card(artefact).sha256[:12]

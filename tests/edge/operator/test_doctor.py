"""doctor: real checks on this machine (no camera), the config's parts, and the exit status."""

from __future__ import annotations

import json
import os
import pty
import shutil
from pathlib import Path

import pytest
import yaml

from edge.cli import main as cli
from edge.errors import EX_CONFIG, EX_IOERR, EX_UNAVAILABLE
from edge.operator import checks, doctor
from edge.operator.checks import FAIL, INFO, PASS, SKIP, WARN

MODELS = Path(__file__).resolve().parents[3] / "models"


def attached_realsense() -> int:
    rs = pytest.importorskip("pyrealsense2")
    return len(list(rs.context().query_devices()))


def run_doctor(capsys, *argv) -> tuple[int, dict]:
    status = cli(["doctor", "--json", *argv])
    out = json.loads(capsys.readouterr().out)
    return status, {c["name"]: c for c in out["checks"]} | {"_": out}


def write_config(tmp_path, **sections) -> Path:
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(sections))
    return path


def test_without_a_camera_doctor_fails_the_camera_with_advice(tmp_path, capsys, monkeypatch):
    if attached_realsense():
        pytest.skip("a RealSense device is attached to this machine")
    monkeypatch.setattr(doctor, "SERVICE_CONFIG", tmp_path / "absent.yaml")
    status, rows = run_doctor(capsys, "--recordings", str(tmp_path), "--min-free-gb", "0")
    assert status == EX_UNAVAILABLE   # the camera error's family, as `run` would exit
    assert rows["camera"]["status"] == FAIL and "no RealSense device" in rows["camera"]["detail"]
    assert "USB 3" in rows["camera"]["advice"] and "99-tomato-edge.rules" in rows["camera"]["advice"]
    assert rows["camera USB"]["status"] == SKIP
    assert rows["config"]["status"] == WARN and rows["_"]["ok"] is False


def test_the_table_names_the_failure_and_its_advice(tmp_path, capsys, monkeypatch):
    if attached_realsense():
        pytest.skip("a RealSense device is attached to this machine")
    monkeypatch.setattr(doctor, "SERVICE_CONFIG", tmp_path / "absent.yaml")
    assert cli(["doctor", "--recordings", str(tmp_path), "--min-free-gb", "0"]) == EX_UNAVAILABLE
    out = capsys.readouterr().out.splitlines()
    camera = next(i for i, line in enumerate(out) if line.startswith("FAIL") and " camera " in line)
    assert "-> plug the D455" in out[camera + 1]
    assert out[-1] == "1 failed: camera"


def test_synthetic_camera_and_link_none_pass(tmp_path, capsys):
    cfg = write_config(tmp_path, camera={"source": "synthetic"}, link={"protocol": "none"})
    status, rows = run_doctor(capsys, "--config", str(cfg), "--recordings", str(tmp_path), "--min-free-gb", "0")
    assert status == 0 and rows["_"]["ok"] is True
    assert rows["camera"]["status"] == PASS and "not used" in rows["camera"]["detail"]
    assert rows["serial port"]["status"] == SKIP
    assert rows["model"]["status"] == PASS and "card" in rows["model"]["detail"]
    assert not [n for n, r in rows.items() if n != "_" and r["status"] == FAIL]


def test_a_missing_serial_port_fails(tmp_path, capsys):
    port = tmp_path / "tomato-arm"
    cfg = write_config(tmp_path, link={"protocol": "framed", "port": str(port)}, picking={"stem_map": None,
                                                                                      "stem_ranker": None})
    status, rows = run_doctor(capsys, "--config", str(cfg), "--recordings", str(tmp_path), "--min-free-gb", "0")
    assert status == EX_IOERR
    assert rows["serial port"]["status"] == FAIL and "does not exist" in rows["serial port"]["detail"]
    assert "udev" in rows["serial port"]["advice"]


def test_serial_port_states(tmp_path):
    """A pty stands in for the adapter: present, its udev-style link gone, no permission."""
    from edge.config import parse_config

    main_fd, sub_fd = pty.openpty()
    try:
        name = os.ttyname(sub_fd)
        link = tmp_path / "tomato-arm"
        link.symlink_to(name)
        cfg = parse_config({"link": {"protocol": "framed", "port": str(link)}})
        ok = checks.serial_check(cfg)
        assert ok.status == PASS and name in ok.detail
        if os.geteuid() != 0:   # root reads any device
            os.chmod(name, 0)
            refused = checks.serial_check(cfg)
            assert refused.status == FAIL and "dialout" in refused.advice
        gone = tmp_path / "gone"
        gone.symlink_to(tmp_path / "ttyUSB9")
        dangling = checks.serial_check(parse_config({"link": {"protocol": "modbus", "port": str(gone)}}))
        assert dangling.status == FAIL and "which is gone" in dangling.detail
        plain = tmp_path / "file"
        plain.write_text("")
        assert "not a character device" in checks.serial_check(
            parse_config({"link": {"protocol": "framed", "port": str(plain)}})).detail
    finally:
        os.close(main_fd)
        os.close(sub_fd)


def test_a_corrupt_model_fails(tmp_path, capsys):
    model = tmp_path / "stem.onnx"
    shutil.copy(MODELS / "stem_fastmlca_n_fp32.onnx", model)
    shutil.copy(MODELS / "stem_fastmlca_n_fp32.card.json", tmp_path / "stem.card.json")
    data = bytearray(model.read_bytes())
    data[len(data) // 2] ^= 0xFF
    model.write_bytes(bytes(data))
    cfg = write_config(tmp_path, detector={"backend": "onnxruntime", "model_path": str(model), "precision": "fp32"})
    status, rows = run_doctor(capsys, "--config", str(cfg), "--recordings", str(tmp_path), "--min-free-gb", "0")
    assert status == EX_CONFIG   # the card no longer matches: a config-side fix
    assert rows["model"]["status"] == FAIL and "does not match its card" in rows["model"]["detail"]
    assert "export it again" in rows["model"]["advice"]


def test_an_invalid_config_fails_and_skips_what_needs_it(tmp_path, capsys):
    cfg = write_config(tmp_path, link={"protocol": "carrier-pigeon"})
    status, rows = run_doctor(capsys, "--config", str(cfg), "--recordings", str(tmp_path))
    assert status == EX_CONFIG
    assert rows["config"]["status"] == FAIL and "link.protocol" in rows["config"]["detail"]
    assert rows["camera"]["status"] == SKIP and rows["model"]["status"] == SKIP


def test_too_little_disk_fails(tmp_path):
    from edge.config import AppConfig

    row = checks.disk_check(AppConfig(), tmp_path / "not" / "yet", min_free_gb=1e9)
    assert row.status == FAIL and "min of recording" in row.detail and row.exit_status == EX_IOERR
    assert checks.disk_check(AppConfig(), tmp_path, min_free_gb=0).status == PASS


@pytest.mark.parametrize("usb, size, fps, status", [
    ("3.2", (1280, 720), 30, PASS),   # the appliance's streams on USB 3
    ("2.1", (1280, 720), 30, FAIL),   # USB 2 cannot carry them
    ("2.1", (640, 480), 15, WARN),    # a small stream works, but is not the appliance's
    (None, (1280, 720), 30, WARN),    # the device does not say
])
def test_usb_speed(usb, size, fps, status):
    assert checks.usb_check(usb, *size, fps).status == status


@pytest.mark.parametrize("env, status", [
    ({}, INFO),                                                           # a shell
    ({"INVOCATION_ID": "x", "NOTIFY_SOCKET": "/run/n", "WATCHDOG_USEC": "10000000"}, PASS),
    ({"INVOCATION_ID": "x"}, FAIL),                                       # unit without Type=notify
    ({"INVOCATION_ID": "x", "NOTIFY_SOCKET": "/run/n"}, WARN),            # no WatchdogSec=
    ({"WATCHDOG_USEC": "ten"}, FAIL),                                     # not a number
])
def test_watchdog_environment(env, status):
    assert checks.watchdog_check(env).status == status


def test_openvino_device_not_present_fails():
    from edge.config import parse_config

    cfg = parse_config({"detector": {"backend": "openvino", "device": "NPU"}})
    row = checks.openvino_devices_check(cfg, ["CPU"])
    assert row.status == FAIL and "CPU" in row.advice
    assert checks.openvino_devices_check(parse_config({"detector": {"device": "AUTO"}}), ["CPU"]).status == PASS

"""End to end on real parts: synthetic camera -> shipped model -> picking path -> a
serial link over a socat pty pair -> a controller at the far end.

* framed: the C reference's example controller, compiled with gcc, prints the
  targets it decodes;
* Modbus RTU: a pymodbus client polls the register map, as a PLC does.

What the controller gets is compared with what the loop published (exactly, to the
wire's 0.1 mm) and with the scenes' ground truth (within 10 mm).
"""

from __future__ import annotations

import os
import select
import shutil
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from firmware_link.messages import CommandCode, State
from firmware_link.modbus_map import COMMAND_ADDRESS, MAP_SIZE, decode_block
from firmware_link.ptypair import PtyPair

from ._harness import FAST_LINK, Running, build, config, wait_until

C_DIR = Path(__file__).resolve().parents[3] / "firmware_link" / "c"
WITHIN_MM = 10.0


@pytest.fixture
def pty_pair():
    if shutil.which("socat") is None:
        pytest.skip("socat is not installed (apt-get install socat)")
    with PtyPair() as pair:
        yield pair


@pytest.fixture(scope="module")
def mcu_exe(tmp_path_factory):
    if shutil.which("gcc") is None:
        pytest.skip("gcc is not installed")
    out = tmp_path_factory.mktemp("mcu") / "tl_example_mcu"
    srcs = [str(C_DIR / s) for s in ("tl_example_main.c", "tl_host_bsp.c", "tl_frame.c")]
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-O1", "-o", str(out), *srcs],
                   check=True, capture_output=True, timeout=120)
    return out


class Published:
    """The loop's published frames: seq -> (targets in mm, the scene's true picking points)."""

    def __init__(self, camera) -> None:
        self.camera = camera
        self.by_seq: dict[int, tuple[list, list]] = {}
        self.lock = threading.Lock()

    def __call__(self, rec) -> None:
        if not rec.published:
            return
        scene = self.camera.scene_of(rec.seq)
        truth = [s.pick_xyz_cam_mm for s in scene.labelled] if scene else []
        with self.lock:
            self.by_seq[rec.seq] = ([t.xyz_base_mm for t in rec.targets], truth)


def _nearest_truth_mm(point, truth) -> float:
    # T_base_cam is the identity in these configs, so the truth in the camera frame is the base frame.
    return min((float(np.linalg.norm(np.subtract(point, t))) for t in truth), default=float("inf"))


def _check_against_published_and_truth(received: dict[int, list], published: Published) -> float:
    """Every received target equals a published one to 0.1 mm; returns the share within 10 mm of truth."""
    near, total = 0, 0
    for seq, points in received.items():
        sent, truth = published.by_seq[seq]
        got, want = np.asarray(sorted(points)), np.asarray(sorted(sent))   # order-free comparison
        assert got.shape == want.shape and np.allclose(got, want, atol=0.051), f"frame {seq}: {points} vs {sent}"
        for p in points:
            total += 1
            near += _nearest_truth_mm(p, truth) <= WITHIN_MM
    assert total > 0, "no target reached the controller"
    return near / total


class McuProcess:
    def __init__(self, exe, uart: str) -> None:
        self.proc = subprocess.Popen([str(exe)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, env={**os.environ, "TL_UART": uart})
        self.lines: list[str] = []
        self._buf = b""

    def pump(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        fd = self.proc.stdout.fileno()
        while (left := end - time.monotonic()) > 0:
            ready, _, _ = select.select([fd], [], [], left)
            if ready:
                chunk = os.read(fd, 65536)
                if not chunk:
                    return
                *done, self._buf = (self._buf + chunk).split(b"\n")
                self.lines += [d.decode() for d in done]

    def targets(self) -> dict[int, list]:
        """frame_seq -> [(x_mm, y_mm, z_mm), ...] from the MCU's ``ARM ... x,y,z,track_id`` lines."""
        out = {}
        for line in self.lines:
            if line.startswith("ARM frame_seq="):
                _arm, head, _count, *pts = line.split()
                seq = int(head.split("=")[1])
                fields = [p.split(",") for p in pts]
                # Every point the loop publishes comes from a track, so each carries its id (>= 1).
                assert all(len(f) == 4 and int(f[3]) >= 1 for f in fields), f"a point without its track id: {line}"
                out[seq] = [tuple(int(v) / 10 for v in f[:3]) for f in fields]
        return {s: p for s, p in out.items() if p}

    def stop(self) -> None:
        try:
            self.proc.stdin.write(b"quit\n")
            self.proc.stdin.flush()
        except BrokenPipeError:
            pass
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        for f in (self.proc.stdin, self.proc.stdout, self.proc.stderr):
            f.close()


def test_shipped_model_to_the_c_controller_over_a_pty(pty_pair, mcu_exe):
    cfg = config(backend="openvino", link={"protocol": "framed", "port": pty_pair.a, **FAST_LINK},
                 service={"detect_deadline_s": 5.0, "frame_age_deadline_s": 5.0})
    holder = []
    app = build(cfg, on_frame=lambda rec: holder[0](rec))
    holder.append(Published(app.camera))
    mcu = McuProcess(mcu_exe, pty_pair.b)
    try:
        with Running(app):
            deadline = time.monotonic() + 120
            while app.totals.frames < 12 and time.monotonic() < deadline:
                mcu.pump(0.1)      # keep the MCU's stdout pipe drained
        mcu.pump(0.5)
    finally:
        mcu.stop()
    assert app.config.detector.backend == "openvino"
    received = mcu.targets()
    share = _check_against_published_and_truth(received, holder[0])
    # The shipped detector's own precision bounds this: `eval end-to-end` measures about
    # 0.6 of its targets on default scenes picking a true stem, and on the 12 frames this
    # loop takes (which vary with the machine's load) 0.33 to 0.37 were seen; the bound
    # catches a link or coordinate fault, which sends none or garbage.
    assert share >= 0.25, f"only {share:.2f} of the shipped model's targets lie within 10 mm of a true stem"
    assert "CLEAR" in mcu.lines[-5:] or any(line.startswith("ARM") and "count=0" in line
                                          for line in mcu.lines[-5:]), "no final clear"


def _plc(port: str):
    from pymodbus.client import ModbusSerialClient

    client = ModbusSerialClient(port, baudrate=19200, parity="N", timeout=1.0, retries=2)
    assert client.connect()
    return client


def _read_block(client, unit: int) -> dict[str, int] | None:
    """One poll of the whole map; None when it got no answer (a PLC polls again)."""
    from pymodbus.exceptions import ModbusIOException

    try:
        rr = client.read_holding_registers(0, count=MAP_SIZE, device_id=unit)
    except ModbusIOException:
        return None
    return None if rr.isError() else decode_block(rr.registers)


def _targets_of(block: dict[str, int]) -> list[tuple[float, float, float]]:
    n = block["target_count"]
    # Every point the loop publishes comes from a track, fused from at least one frame.
    assert all(block[f"target{i}_track_id"] >= 1 and block[f"target{i}_frames_fused"] >= 1 for i in range(n)), block
    return [tuple(block[f"target{i}_{a}"] / 10 for a in "xyz") for i in range(n)]


def test_modbus_plc_polls_measured_targets_and_commands(pty_pair):
    pytest.importorskip("pymodbus")
    unit = 3
    cfg = config(link={"protocol": "modbus", "port": pty_pair.a, "unit_id": unit, "baud": 19200,
                       "parity": "N", **FAST_LINK})
    holder = []
    app = build(cfg, on_frame=lambda rec: holder[0](rec))
    holder.append(Published(app.camera))
    client = _plc(pty_pair.b)
    received: dict[int, list] = {}
    try:
        with Running(app):
            deadline = time.monotonic() + 20
            while len(received) < 5 and time.monotonic() < deadline:
                block = _read_block(client, unit)
                if block and block["target_count"]:
                    received[block["frame_seq"]] = _targets_of(block)
                time.sleep(0.03)
            assert client.write_register(COMMAND_ADDRESS, int(CommandCode.PAUSE), device_id=unit).isError() is False
            wait_until(lambda: app.health.state is State.PAUSED, 2.0, "paused by the PLC")
            time.sleep(0.3)
            block = None
            deadline = time.monotonic() + 5
            while block is None and time.monotonic() < deadline:
                block = _read_block(client, unit)
            assert block is not None, "the PLC got no answer for 5 s"
            assert block["state"] == State.PAUSED and block["target_count"] == 0
            client.write_register(COMMAND_ADDRESS, int(CommandCode.RESUME), device_id=unit)
            wait_until(lambda: app.health.state is State.RUNNING, 2.0, "resumed by the PLC")
    finally:
        client.close()
    share = _check_against_published_and_truth(received, holder[0])
    assert share >= 0.8, f"only {share:.2f} of the targets lie within 10 mm of a true stem"


def test_serial_port_removed_and_recreated_reconnects_and_sends_nothing_stale(tmp_path):
    if shutil.which("socat") is None:
        pytest.skip("socat is not installed (apt-get install socat)")
    from edge.service.sim_controller import SimulatedController

    links = (tmp_path / "arm", tmp_path / "controller")
    got: list[tuple[float, int, float, int]] = []

    def on_targets(seq, t_capture_us, points, t_received_s):
        got.append((t_received_s, seq, t_capture_us / 1e6, len(points)))

    cfg = config(link={"protocol": "framed", "port": str(links[0]), **FAST_LINK})
    app = build(cfg)
    pair = PtyPair(links=links).start()
    ctl = SimulatedController(on_targets, heartbeat_s=0.05, port=str(links[1])).start()
    try:
        with Running(app):
            wait_until(lambda: any(n for *_, n in got), 10, "targets before the loss")
            ctl.close()
            pair.close()                       # the USB adapter is pulled
            t_loss = time.monotonic()
            wait_until(lambda: not app.link.is_up, 3, "the link noticing the loss")
            time.sleep(0.5)
            pair = PtyPair(links=links).start()   # and plugged back in
            ctl = SimulatedController(on_targets, heartbeat_s=0.05, port=str(links[1])).start()
            t_back = wait_until(lambda: app.link.is_up, 10, "the link back up")
            wait_until(lambda: any(n for t, *_, n in got if t > t_back), 10, "targets after the re-plug")
    finally:
        ctl.close()
        pair.close()
    stale = [g for g in got if g[0] > t_loss and g[3] and g[2] < t_loss]
    assert not stale, f"targets captured before the loss were sent after it: {stale}"
    assert app.link.counters().reconnects >= 1


def test_a_recording_played_through_librealsense_reaches_the_c_controller(pty_pair, mcu_exe, tmp_path):
    pytest.importorskip("pyrealsense2")
    import hashlib

    from edge.camera.recorder import SoftwareRecording
    from edge.camera.synthetic import SyntheticCamera

    rec_cfg = config(camera={"synthetic_bank": 4, "seed": 100}).camera
    source = SyntheticCamera(rec_cfg, pace=False)
    truth_by_image: dict[bytes, list] = {}
    path = tmp_path / "field.db3"
    with source, SoftwareRecording(path, source.intrinsics, rec_cfg.fps) as rec:
        for i in range(16):
            f = source.read()
            truth_by_image[hashlib.sha1(f.bgr.tobytes()).digest()] = [
                s.pick_xyz_cam_mm for s in source.scene_of(f.seq).labelled]
            rec.write(i, 1000.0 + i * 1000.0 / rec_cfg.fps, f.bgr, f.depth_mm)

    cfg = config(backend="openvino", camera={"source": "playback", "playback_path": str(path)},
                 link={"protocol": "framed", "port": pty_pair.a, **FAST_LINK},
                 service={"detect_deadline_s": 5.0, "frame_age_deadline_s": 5.0})
    published = Published(camera=None)
    app = build(cfg)

    def on_frame(rec) -> None:            # the truth of a played frame is found by its pixels
        truth = truth_by_image[hashlib.sha1(app.current_frame.bgr.tobytes()).digest()]
        if rec.published:
            with published.lock:
                published.by_seq[rec.seq] = ([t.xyz_base_mm for t in rec.targets], truth)

    app.on_frame = on_frame
    mcu = McuProcess(mcu_exe, pty_pair.b)
    try:
        with Running(app):
            deadline = time.monotonic() + 120
            while not app.capture.ended.is_set() and time.monotonic() < deadline:
                mcu.pump(0.1)
            wait_until(lambda: app._stop.is_set(), 30, "the loop to finish the recording")
            mcu.pump(0.5)
        mcu.pump(0.3)
    finally:
        mcu.stop()
    assert app.stop_reason == "end of recording"
    assert app.totals.frames >= 10 and app.slot.dropped == 0, "a recording played for evaluation drops nothing"
    share = _check_against_published_and_truth(mcu.targets(), published)
    assert share >= 0.4, f"only {share:.2f} of the targets lie within 10 mm of a true stem"

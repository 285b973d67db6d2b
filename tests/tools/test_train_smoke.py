"""One real (tiny) training run through the CLI: offline, resumable, loadable elsewhere.

Sixteen 160x96 images of coloured rectangles; a run of two epochs with rectangular
training batches (so MLCA also meets a map that is not a multiple of 5 cells) is
interrupted after the first, resumed, and its checkpoint loaded in a fresh interpreter.
Polars, which ultralytics would read the run's log with, is kept out of reach: a
training machine needs torch, ultralytics and the project alone.
"""

import json
import os
import socket
import subprocess
import sys
import textwrap

import pytest

# Before ultralytics is first imported, in case this module is collected first.
os.environ.setdefault("YOLO_OFFLINE", "1")

torch = pytest.importorskip("torch")
pytest.importorskip("ultralytics")
cv2 = pytest.importorskip("cv2")

from edge import cli  # noqa: E402

pytestmark = [pytest.mark.train, pytest.mark.slow]

IMGSZ = 160


@pytest.fixture
def no_network(monkeypatch):
    """Record (and refuse) every attempt to resolve a host name or open an IP connection."""
    attempts = []

    def getaddrinfo(host, *args, **kwargs):
        attempts.append(("getaddrinfo", host))
        raise socket.gaierror(socket.EAI_NONAME, "network disabled in this test")

    real_connect = socket.socket.connect

    def connect(self, address):
        if self.family in (socket.AF_INET, socket.AF_INET6):
            attempts.append(("connect", address))
            raise OSError("network disabled in this test")
        return real_connect(self, address)

    monkeypatch.setattr(socket, "getaddrinfo", getaddrinfo)
    monkeypatch.setattr(socket.socket, "connect", connect)
    return attempts


@pytest.fixture
def no_polars(monkeypatch):
    """``import polars`` fails for the test, as on a machine that does not have it."""
    monkeypatch.setitem(sys.modules, "polars", None)


@pytest.fixture
def interrupt_after_first_epoch(monkeypatch):
    """Stop the first run right after it saved epoch 1, as a kill would."""
    from ultralytics.engine import trainer as trainer_mod

    original = trainer_mod.BaseTrainer.save_model
    state = {"fired": False, "rect": set()}

    def save_model(self):
        # Which batches the run used: rectangular for training, square letterbox for val.
        state["rect"].add(("train", self.train_loader.dataset.rect))
        state["rect"].add(("val", self.test_loader.dataset.rect))
        state["train_shapes"] = {tuple(int(v) for v in hw) for hw in self.train_loader.dataset.batch_shapes}
        saved = original(self)
        if not state["fired"] and self.epoch == 0:
            state["fired"] = True
            raise KeyboardInterrupt
        return saved

    monkeypatch.setattr(trainer_mod.BaseTrainer, "save_model", save_model)
    return state


def _last_json(text):
    for line in reversed(text.strip().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    raise AssertionError(f"no JSON summary in output:\n{text[-2000:]}")


def test_train_interrupt_resume_and_load(tmp_path, capsys, no_network, no_polars, interrupt_after_first_epoch,
                                        rectangles_dataset):
    data = rectangles_dataset(tmp_path / "data", n_train=12, n_val=4, width=IMGSZ, height=96)
    project = tmp_path / "runs"
    argv = [
        "model", "train", "--data", str(data), "--arch", "fastmlca-n", "--imgsz", str(IMGSZ),
        "--epochs", "2", "--batch", "4", "--seed", "0", "--project", str(project), "--name", "smoke",
        "--threads", "1", "--device", "cpu", "--rect",
    ]
    run = project / "smoke"
    last = run / "weights" / "last.pt"

    assert cli.main(argv) == 130  # interrupted after epoch 1
    assert interrupt_after_first_epoch["fired"]
    # --rect shapes the training batches only; validation letterboxes as the appliance does
    assert interrupt_after_first_epoch["rect"] == {("train", True), ("val", False)}
    # 96x160 batches: a 3x5 stride-32 map, which MLCA pools adaptively (PyTorch only)
    assert interrupt_after_first_epoch["train_shapes"] == {(96, 160)}
    ckpt = torch.load(last, map_location="cpu", weights_only=False)
    assert ckpt["epoch"] == 0 and ckpt["optimizer"] is not None  # resumable, not stripped
    assert ckpt["train_results"]["epoch"] == [1]  # the run's log, read without polars

    capsys.readouterr()
    assert cli.main([*argv, "--resume"]) == 0
    summary = _last_json(capsys.readouterr().out)
    assert summary["save_dir"] == str(run)  # the same run continued, not smoke2
    assert summary["best"] == str(run / "weights" / "best.pt")
    assert set(summary) >= {"precision", "recall", "mAP50", "mAP50_95"}
    rows = (run / "results.csv").read_text().strip().splitlines()
    assert len(rows) == 1 + 2  # header + one row per epoch, across the interruption
    assert no_network == []  # no font, weights, hub or telemetry fetch was even tried

    # A fresh interpreter that imports only our layers (and torch) can load and run it.
    code = textwrap.dedent(
        f"""
        import sys, torch
        import tomato_edge_models.fastmlca
        ckpt = torch.load({str(run / "weights" / "best.pt")!r}, map_location="cpu", weights_only=False)
        model = ckpt["model"].float().eval()
        with torch.no_grad():
            y = model(torch.zeros(1, 3, {IMGSZ}, {IMGSZ}))
        y = y[0] if isinstance(y, (list, tuple)) else y
        print(type(model.model[10]).__name__, tuple(y.shape), ckpt["train_args"]["imgsz"])
        """
    )
    env = {**os.environ, "YOLO_OFFLINE": "1"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.split()[-5:] == ["MLCA", "(1,", "5,", f"{(IMGSZ // 8) ** 2 + (IMGSZ // 16) ** 2 + (IMGSZ // 32) ** 2})", str(IMGSZ)]

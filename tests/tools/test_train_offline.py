"""The offline switches around an ultralytics run, one by one."""

import os
import socket
from collections import defaultdict

import pytest

os.environ.setdefault("YOLO_OFFLINE", "1")

torch = pytest.importorskip("torch")
pytest.importorskip("ultralytics")

import ultralytics.data.utils as data_utils  # noqa: E402
import ultralytics.engine.trainer as trainer_mod  # noqa: E402
import ultralytics.utils.callbacks as callbacks_pkg  # noqa: E402
import ultralytics.utils.plotting as plotting  # noqa: E402
import ultralytics.utils.torch_utils as torch_utils  # noqa: E402
from ultralytics.utils.events import events  # noqa: E402

from tomato_edge_tools import _ultralytics_offline as offline  # noqa: E402

pytestmark = pytest.mark.train


def test_patches_hold_inside_and_are_undone_after():
    before = (data_utils.check_font, plotting.check_font, trainer_mod.check_amp,
              callbacks_pkg.add_integration_callbacks, events.enabled, torch_utils.NUM_THREADS)
    with offline.offline_ultralytics(threads=3):
        assert data_utils.check_font is offline.local_font
        assert plotting.check_font is offline.local_font
        assert trainer_mod.check_amp is not before[2]
        assert callbacks_pkg.add_integration_callbacks is offline._local_integration_callbacks
        assert events.enabled is False
        assert torch_utils.NUM_THREADS == 3
        assert os.environ["YOLO_OFFLINE"] == "1"
    after = (data_utils.check_font, plotting.check_font, trainer_mod.check_amp,
             callbacks_pkg.add_integration_callbacks, events.enabled, torch_utils.NUM_THREADS)
    assert after == before


def test_patches_are_undone_after_an_error():
    original = data_utils.check_font
    with pytest.raises(RuntimeError, match="boom"), offline.offline_ultralytics():
        raise RuntimeError("boom")
    assert data_utils.check_font is original


def test_local_font_needs_no_network(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("network used")

    monkeypatch.setattr(socket, "getaddrinfo", refuse)
    for name in ("Arial.ttf", "Arial.Unicode.ttf"):
        path = offline.local_font(name)
        assert path.is_file() and path.suffix == ".ttf"


def test_amp_check_downloads_nothing_on_a_gpu(tmp_path, monkeypatch, caplog):
    import ultralytics.utils as uutils

    monkeypatch.setattr(uutils, "WEIGHTS_DIR", tmp_path)  # no yolo26n.pt there

    class OnCuda:  # all the check looks at is where the parameters live
        def parameters(self):
            yield type("P", (), {"device": torch.device("cuda", 0)})()

    def original(model, *a, **k):
        raise AssertionError("the downloading check ran")

    check = offline._offline_check_amp(original)
    with caplog.at_level("WARNING"):
        assert check(OnCuda()) is True
    assert "--no-amp" in caplog.text


def test_amp_check_on_cpu_is_ultralytics_own():
    calls = []
    check = offline._offline_check_amp(lambda model: calls.append(model) or False)
    model = torch.nn.Linear(2, 2)
    assert check(model) is False and calls == [model]


@pytest.mark.parametrize("tensorboard", [False, True])
def test_only_local_integrations(monkeypatch, tensorboard):
    import ultralytics.utils as uutils

    # A stand-in for the settings file, which a real assignment would rewrite.
    monkeypatch.setattr(uutils, "SETTINGS", {"tensorboard": tensorboard, "sync": True, "comet": True})

    class FakeTrainer:
        def __init__(self):
            self.callbacks = defaultdict(list)

    t = FakeTrainer()
    offline._local_integration_callbacks(t)
    added = [fn for fns in t.callbacks.values() for fn in fns]
    if not tensorboard:
        assert added == []
    assert all(fn.__module__ == "ultralytics.utils.callbacks.tensorboard" for fn in added)

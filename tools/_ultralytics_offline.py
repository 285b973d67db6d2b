"""Run ultralytics with nothing leaving the machine.

The appliance's training runs on machines without a network (and must behave the same on
ones with one). Left alone, ultralytics 8.4 reaches out on its own during a training run:

- ``check_det_dataset`` calls ``check_font("Arial.ttf")``, which downloads the font when it
  is not cached, even with ``plots=False``;
- on a GPU, ``check_amp`` downloads ``yolo26n.pt`` to compare AMP and FP32 outputs;
- integration callbacks send usage events (``sync``), stream the run to the Ultralytics
  Platform when an API key is set, and log to Comet, ClearML, MLflow, DVC, W&B when those
  packages are importable;
- ``check_pip_update_available`` asks PyPI for a newer ultralytics.

``YOLO_OFFLINE=1`` (read once, when ``ultralytics.utils`` is first imported) turns off what
is gated on ``ONLINE``: the update check, events, dependency auto-install. The rest is
switched off by :func:`offline_ultralytics` for the duration of a run, without touching
the user's ultralytics settings file. Everything patched is looked up by name at call
time in this ultralytics version (8.4.190, the version ``tomato_edge_models`` pins).
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
from collections.abc import Iterator
from pathlib import Path

logger = logging.getLogger(__name__)

_ONLINE_FLAG_MODULES = ("ultralytics.utils", "ultralytics.utils.checks", "ultralytics.utils.events")


def set_offline_env() -> None:
    """Set ``YOLO_OFFLINE=1``; call before the first ultralytics import.

    If ultralytics is already imported (a test process, a notebook) its ``ONLINE`` flags
    were computed already, so they are cleared in place too.
    """
    os.environ["YOLO_OFFLINE"] = "1"
    for name in _ONLINE_FLAG_MODULES:
        module = sys.modules.get(name)
        if module is not None and getattr(module, "ONLINE", False):
            module.ONLINE = False


def local_font(font: str = "Arial.ttf") -> Path:
    """``check_font`` without the download: a cached or installed font, else matplotlib's own.

    Ultralytics only uses the font to write labels on plots, so DejaVu Sans (shipped inside
    matplotlib) is a fine stand-in for Arial.
    """
    from matplotlib import font_manager
    from ultralytics.utils import USER_CONFIG_DIR

    name = Path(font).name
    cached = USER_CONFIG_DIR / name
    if cached.exists():
        return cached
    for entry in font_manager.fontManager.ttflist:
        if font in entry.fname and os.path.exists(entry.fname):
            return Path(entry.fname)
    return Path(font_manager.findfont("DejaVu Sans"))


def _offline_check_amp(original):
    """Wrap ``check_amp`` so it never downloads its reference model."""

    def check_amp(model, *args, **kwargs) -> bool:
        from ultralytics.utils import WEIGHTS_DIR

        device = next(model.parameters()).device
        if device.type != "cuda" or (WEIGHTS_DIR / "yolo26n.pt").is_file():
            return original(model, *args, **kwargs)  # CPU/MPS: returns False, no download
        logger.warning(
            "AMP check skipped: it needs yolo26n.pt, which an offline run does not download. "
            "Training with AMP; pass --no-amp if the losses turn NaN or mAP stays at 0."
        )
        return True

    return check_amp


def _local_integration_callbacks(instance) -> None:
    """``add_integration_callbacks`` with only the integration that writes local files.

    TensorBoard, when the user enabled it in the ultralytics settings, writes event files
    into the run directory; every other integration talks to a service.
    """
    from ultralytics.utils import SETTINGS

    if "Trainer" in type(instance).__name__ and SETTINGS.get("tensorboard") is True:
        from ultralytics.utils.callbacks.tensorboard import callbacks as tb_callbacks

        for event, fn in tb_callbacks.items():
            if fn not in instance.callbacks[event]:
                instance.callbacks[event].append(fn)


@contextlib.contextmanager
def _swapped(obj, name: str, value) -> Iterator[None]:
    """Set ``obj.name = value`` for the block; the attribute must exist (fail loudly otherwise)."""
    if not hasattr(obj, name):
        raise RuntimeError(f"{getattr(obj, '__name__', obj)!r} has no {name!r}: ultralytics changed")
    old = getattr(obj, name)
    setattr(obj, name, value)
    try:
        yield
    finally:
        setattr(obj, name, old)


@contextlib.contextmanager
def offline_ultralytics(*, threads: int | None = None) -> Iterator[None]:
    """Context for an ultralytics run that downloads and uploads nothing.

    Parameters
    ----------
    threads : int, optional
        Torch intra-op threads for CPU training. Ultralytics resets them to
        ``min(8, cpu_count - 1)`` when it selects the CPU, which is one thread on a
        two-core machine; this value is used instead.
    """
    set_offline_env()
    import ultralytics.data.utils as data_utils
    import ultralytics.engine.trainer as trainer_mod
    import ultralytics.utils.callbacks as callbacks_pkg
    import ultralytics.utils.plotting as plotting
    import ultralytics.utils.torch_utils as torch_utils
    from ultralytics.utils.events import events

    with contextlib.ExitStack() as stack:
        stack.enter_context(_swapped(data_utils, "check_font", local_font))
        stack.enter_context(_swapped(plotting, "check_font", local_font))
        stack.enter_context(_swapped(trainer_mod, "check_amp", _offline_check_amp(trainer_mod.check_amp)))
        stack.enter_context(_swapped(callbacks_pkg, "add_integration_callbacks", _local_integration_callbacks))
        stack.enter_context(_swapped(events, "enabled", False))
        if threads:
            stack.enter_context(_swapped(torch_utils, "NUM_THREADS", int(threads)))
        yield

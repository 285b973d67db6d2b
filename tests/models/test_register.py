"""The parse_model patch: version gate, idempotence, and no change to stock layers."""

import importlib.util
import textwrap
from copy import deepcopy

import pytest

pytest.importorskip("torch")
ultralytics = pytest.importorskip("ultralytics")

from ultralytics.nn import tasks  # noqa: E402

from tomato_edge_models import (  # noqa: E402
    arch_yaml,  # noqa: E402
    fastmlca,
    register,
)

pytestmark = pytest.mark.train


def test_importing_the_layers_registers_them():
    assert register.is_registered()
    assert tasks.C2f_Faster is fastmlca.C2f_Faster
    assert tasks.MLCA is fastmlca.MLCA


@pytest.mark.parametrize("version", ["8.4.189", "8.4.191", "8.5.0", "9.0.0", ""])
def test_unknown_ultralytics_version_is_refused(monkeypatch, version):
    monkeypatch.setattr(ultralytics, "__version__", version)
    with pytest.raises(register.UnsupportedUltralyticsError, match="ultralytics") as e:
        register.register()
    assert repr(version)[1:-1] in str(e.value) and "8.4.190" in str(e.value)


def test_register_is_idempotent():
    before = tasks.parse_model
    register.register()
    register.register()
    assert tasks.parse_model is before


def test_patched_parser_builds_stock_yolov8_unchanged():
    d = tasks.yaml_model_load(arch_yaml("yolov8n"))
    d["channels"] = 3
    patched, _ = tasks.parse_model(deepcopy(d), ch=3, verbose=False)
    original, _ = tasks.parse_model.__wrapped__(deepcopy(d), ch=3, verbose=False)
    assert [type(m) for m in patched] == [type(m) for m in original]
    shapes = lambda net: [tuple(p.shape) for p in net.parameters()]  # noqa: E731
    assert shapes(patched) == shapes(original)


def test_stock_parser_cannot_infer_our_channels():
    # Why the patch exists: unpatched, C2f_Faster gets no channel inference and the build fails.
    d = tasks.yaml_model_load(arch_yaml("fastmlca-n"))
    with pytest.raises(TypeError):  # C2f_Faster(*yaml_args): its first argument is True, not c1
        tasks.parse_model.__wrapped__(deepcopy(d), ch=3, verbose=False)


def _fake_tasks(tmp_path, body):
    path = tmp_path / "fake_tasks.py"
    path.write_text(textwrap.dedent(body))
    spec = importlib.util.spec_from_file_location("fake_tasks", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (  # the sets were renamed or moved
            """
            def parse_model(d, ch, verbose=True):
                modules = frozenset({C2f})
            """,
            "no base_modules",
        ),
        (  # C2f left the sets: treating C2f_Faster like it would be wrong
            """
            def parse_model(d, ch, verbose=True):
                base_modules = frozenset({Conv})
                repeat_modules = frozenset({C3})
            """,
            "no longer holds C2f",
        ),
        (  # built another way
            """
            def parse_model(d, ch, verbose=True):
                base_modules = set(LIST)
                repeat_modules = frozenset({C2f})
            """,
            "no longer a frozenset literal",
        ),
        (  # no parser at all
            """
            def build(d):
                pass
            """,
            "expected one parse_model",
        ),
    ],
)
def test_patch_refuses_a_parser_it_does_not_recognise(tmp_path, body, message):
    fake = _fake_tasks(tmp_path, body)
    with pytest.raises(register.UnsupportedUltralyticsError, match=message):
        register._patched_parse_model(fake, getattr(fake, "parse_model", None))


def test_patch_adds_to_the_sets_only(tmp_path):
    fake = _fake_tasks(
        tmp_path,
        """
        C2f, Conv, C2f_Faster, MLCA = "C2f", "Conv", "C2f_Faster", "MLCA"

        def parse_model(d, ch, verbose=True):
            base_modules = frozenset({C2f, Conv})
            repeat_modules = frozenset({C2f})
            return base_modules, repeat_modules
        """,
    )
    patched = register._patched_parse_model(fake, fake.parse_model)
    base, repeat = patched({}, 3)
    assert base == {"C2f", "Conv", "C2f_Faster", "MLCA"}
    assert repeat == {"C2f", "C2f_Faster"}
    assert patched.__wrapped__ is fake.parse_model
    assert patched.__code__.co_filename == fake.__file__  # tracebacks point at the real source

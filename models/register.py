"""Teach ultralytics' YAML parser the FastMLCA layers.

Why a patch: ``ultralytics.nn.tasks.parse_model`` looks a YAML row's module name up in
the globals of ``ultralytics.nn.tasks``, and it infers a layer's input and output channels
(and inserts the repeat count) only for classes listed in two sets, ``base_modules`` and
``repeat_modules``, that are built *inside* the function. Neither can be extended from
outside. So :func:`register`

1. puts ``C2f_Faster`` and ``MLCA`` into the globals of ``ultralytics.nn.tasks``, and
2. recompiles ``parse_model`` from ultralytics' own source with ``C2f_Faster`` added to
   both sets (it is scaled and repeated exactly like C2f) and ``MLCA`` added to
   ``base_modules`` (its YAML argument is the channel count, scaled like any layer's).

The edit is made on the syntax tree, not on the text, and every assumption it rests on is
checked first: the ultralytics version is one this file was written against, and the two
sets exist and hold C2f. Anything else raises :class:`UnsupportedUltralyticsError`
instead of building a model that silently differs.
"""

from __future__ import annotations
import __future__

import ast
import importlib
import inspect
import logging
import threading

logger = logging.getLogger(__name__)

# ultralytics versions whose parse_model this patch was checked against (pyproject pins one).
SUPPORTED_ULTRALYTICS = frozenset({"8.4.190"})

# set name in parse_model -> our layers added to it
_ADDITIONS = {
    "base_modules": ("C2f_Faster", "MLCA"),
    "repeat_modules": ("C2f_Faster",),
}
_MARK = "_tomato_edge_layers"  # attribute on the patched function
_lock = threading.Lock()


class UnsupportedUltralyticsError(RuntimeError):
    """The installed ultralytics is not one the FastMLCA registration knows how to patch."""


def check_ultralytics_version(version: str | None = None) -> str:
    """Return the installed ultralytics version, or raise if the patch does not know it.

    Parameters
    ----------
    version : str, optional
        Version to check; defaults to ``ultralytics.__version__``.
    """
    if version is None:
        import ultralytics

        version = ultralytics.__version__
    if version not in SUPPORTED_ULTRALYTICS:
        raise UnsupportedUltralyticsError(
            f"FastMLCA layers are registered into ultralytics by patching parse_model, which was "
            f"checked against ultralytics {sorted(SUPPORTED_ULTRALYTICS)}; found {version}. "
            f"Install a supported one (pip install 'ultralytics=={max(SUPPORTED_ULTRALYTICS)}', "
            "as the train extra pins it), or review tomato_edge_models/register.py against the "
            "new parse_model and add the version to SUPPORTED_ULTRALYTICS."
        )
    return version


def _patched_parse_model(tasks, original):
    """Compile a copy of ``original`` (tasks.parse_model) with our layers in its sets."""
    try:
        source = inspect.getsource(tasks)
    except (OSError, TypeError) as e:
        raise UnsupportedUltralyticsError(f"cannot read the source of {tasks.__name__}: {e}") from e
    module = ast.parse(source, filename=tasks.__file__)
    funcs = [n for n in module.body if isinstance(n, ast.FunctionDef) and n.name == "parse_model"]
    if len(funcs) != 1:
        raise UnsupportedUltralyticsError(f"expected one parse_model in {tasks.__file__}, found {len(funcs)}")
    func = funcs[0]

    found: dict[str, ast.Set] = {}
    for node in ast.walk(func):
        if not (isinstance(node, ast.Assign) and len(node.targets) == 1):
            continue
        target = node.targets[0]
        if not (isinstance(target, ast.Name) and target.id in _ADDITIONS):
            continue
        call = node.value
        if not (
            isinstance(call, ast.Call)
            and isinstance(call.func, ast.Name)
            and call.func.id == "frozenset"
            and len(call.args) == 1
            and isinstance(call.args[0], ast.Set)
        ):
            raise UnsupportedUltralyticsError(f"parse_model's {target.id} is no longer a frozenset literal")
        found[target.id] = call.args[0]
    for name, additions in _ADDITIONS.items():
        members = found.get(name)
        if members is None:
            raise UnsupportedUltralyticsError(f"parse_model has no {name} set to register FastMLCA layers in")
        names = {e.id for e in members.elts if isinstance(e, ast.Name)}
        if "C2f" not in names:
            raise UnsupportedUltralyticsError(f"parse_model's {name} no longer holds C2f; the patch would be wrong")
        members.elts.extend(ast.Name(id=a, ctx=ast.Load()) for a in additions if a not in names)
    ast.fix_missing_locations(func)

    # Compiled against the real file name and line numbers, so a traceback through the
    # patched function still points at ultralytics' source.
    code = compile(
        ast.Module(body=[func], type_ignores=[]),
        tasks.__file__,
        "exec",
        flags=__future__.annotations.compiler_flag,
        dont_inherit=True,
    )
    namespace: dict = {}
    exec(code, tasks.__dict__, namespace)  # noqa: S102 - ultralytics' own, checked source
    patched = namespace["parse_model"]
    patched.__wrapped__ = original
    setattr(patched, _MARK, tuple(sorted({a for adds in _ADDITIONS.values() for a in adds})))
    return patched


def is_registered() -> bool:
    """Whether ultralytics' parse_model currently knows the FastMLCA layers."""
    tasks = importlib.import_module("ultralytics.nn.tasks")
    return hasattr(tasks.parse_model, _MARK)


def register() -> None:
    """Make ``C2f_Faster`` and ``MLCA`` usable in ultralytics model YAMLs (idempotent).

    Called when :mod:`tomato_edge_models.fastmlca` is imported; there is no need to call it
    yourself.

    Raises
    ------
    UnsupportedUltralyticsError
        If the installed ultralytics is not a version this patch knows, or its parse_model
        does not look the way the patch expects.
    """
    # Checked on every call, even once patched: a wrong version must never pass quietly.
    version = check_ultralytics_version()
    import torch

    from tomato_edge_models import fastmlca

    tasks = importlib.import_module("ultralytics.nn.tasks")
    with _lock:
        layers = {"C2f_Faster": fastmlca.C2f_Faster, "MLCA": fastmlca.MLCA}
        for name, cls in layers.items():
            current = tasks.__dict__.get(name)
            if current is not None and current is not cls:
                raise UnsupportedUltralyticsError(
                    f"ultralytics.nn.tasks already defines a different {name} ({current!r})"
                )
            setattr(tasks, name, cls)
        if not hasattr(tasks.parse_model, _MARK):
            tasks.parse_model = _patched_parse_model(tasks, tasks.parse_model)
            logger.debug("registered %s with ultralytics %s", sorted(layers), version)
        # Let ultralytics' opt-in restricted loading (ULTRALYTICS_SAFE_LOAD, weights_only)
        # reconstruct our layers as well as its own.
        torch.serialization.add_safe_globals(
            [fastmlca.PConv, fastmlca.FasterBlock, fastmlca.C2f_Faster, fastmlca.MLCA]
        )

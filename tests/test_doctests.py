"""Every docstring example in edge and firmware_link runs and holds.

The modules are found by walking the packages' source for examples, not from a
hand-kept list, so a module that gains an example is tested from then on.
"""

from __future__ import annotations

import doctest
import importlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("edge", "firmware_link")
#: Runtimes that an extra brings; a module that needs one is skipped without it.
OPTIONAL = frozenset({"openvino", "pyrealsense2", "pymodbus", "serial", "torch", "ultralytics"})


def module_name(path: Path) -> str:
    """The dotted name of a source file under ROOT (a package's ``__init__`` is the package)."""
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def modules_with_examples() -> list[str]:
    """Modules of PACKAGES whose source holds an interactive example (``>>>``)."""
    found = []
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            if ">>>" in path.read_text(encoding="utf-8"):
                found.append(module_name(path))
    return found


MODULES = modules_with_examples()


def test_the_walk_finds_the_modules_of_both_packages():
    assert {"edge.picking.stem_map", "edge.picking.morphology", "firmware_link", "firmware_link.ptypair"} \
        <= set(MODULES)
    assert module_name(ROOT / "edge" / "picking" / "__init__.py") == "edge.picking"


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name: str) -> None:
    try:
        module = importlib.import_module(name)
    except ModuleNotFoundError as e:
        if (e.name or "").split(".")[0] in OPTIONAL:
            pytest.skip(f"{name} needs {e.name}, which an extra brings")
        raise
    examples = [ex for t in doctest.DocTestFinder().find(module) for ex in t.examples]
    assert examples, f"{name} has '>>>' in its source but no docstring example"
    if all(ex.options.get(doctest.SKIP) for ex in examples):
        pytest.skip(f"every example of {name} is marked +SKIP (it needs a device or a process)")
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples of {name} failed"

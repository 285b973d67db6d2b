"""The built wheel carries what the appliance needs, and runs from a fresh environment.

The wheel must hold every shipped model artefact with its card, the C reference of
the wire protocol and its message spec (package data that a source checkout has
anyway, so only a built wheel shows a pattern that misses one). The slow test
installs that wheel into a new virtual environment, without downloads, and runs the
demo from it. constraints.txt must pin every dependency pyproject.toml names,
inside its range.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

tomllib = pytest.importorskip("tomllib", reason="Python 3.11 reads pyproject.toml")

ROOT = Path(__file__).resolve().parents[1]


def shipped_files() -> list[str]:
    """Paths inside the wheel that the checkout's models/ and firmware_link/ say must be there."""
    models = ROOT / "models"
    artefacts = sorted(models.glob("*.onnx")) + sorted(models.glob("*.xml"))
    want = []
    for a in artefacts:
        want.append(f"tomato_edge_models/{a.name}")
        want.append(f"tomato_edge_models/{a.stem}.card.json")
        if a.suffix == ".xml":
            want.append(f"tomato_edge_models/{a.stem}.bin")
    c_ref = ROOT / "firmware_link" / "c"
    want += [f"firmware_link/c/{p.name}" for p in sorted(c_ref.iterdir())
             if p.suffix in (".c", ".h") or p.name == "Makefile"]
    want.append("firmware_link/messages.yaml")
    return want


def test_the_list_of_shipped_files_is_not_empty():
    want = shipped_files()
    assert any(w.endswith(".xml") for w in want) and any(w.endswith("stem_map.onnx") for w in want)
    assert any(w.endswith(".c") for w in want) and any(w.endswith(".h") for w in want)
    for w in want:
        if w.startswith("tomato_edge_models/"):
            assert (ROOT / "models" / w.split("/", 1)[1]).is_file(), w
        else:
            assert (ROOT / w).is_file(), w


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                        "--wheel-dir", str(out), str(ROOT)],
                       capture_output=True, text=True, timeout=600, cwd=out)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    (path,) = out.glob("tomato_edge-*.whl")
    return path


def test_the_wheel_holds_every_shipped_artefact_its_card_the_c_reference_and_the_spec(wheel):
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        missing = [w for w in shipped_files() if w not in names]
        assert not missing, f"the wheel lacks {missing}"
        card = json.loads(z.read("tomato_edge_models/stem_map.card.json"))
        assert card["sha256"] and card["features_version"] >= 1
    # The generic top-level names stay under the distribution's own namespace.
    tops = {n.split("/", 1)[0] for n in names}
    assert not tops & {"models", "tools", "tests"}, tops


def _site_packages() -> str:
    return sysconfig.get_paths()["purelib"]


@pytest.mark.slow
def test_the_wheel_installed_in_a_fresh_venv_runs_the_demo_on_openvino(wheel, tmp_path):
    if importlib.util.find_spec("openvino") is None:      # found, not imported: it would report usage
        pytest.skip("the demo's OpenVINO backend needs the appliance extra")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    py = venv / "bin" / "python"
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    # The test environment's packages, as a plain path: its .pth files (the editable
    # install of this checkout among them) are not run, so `edge` can only come from
    # the wheel.
    Path(site, "test_env.pth").write_text(_site_packages() + "\n", encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps",
                        "--no-index", str(wheel)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    where = subprocess.run([str(py), "-c", "import edge, tomato_edge_models; print(edge.__file__); "
                            "print(tomato_edge_models.__file__)"],
                           capture_output=True, text=True, timeout=120, cwd=tmp_path, env=env)
    assert where.returncode == 0, where.stderr[-2000:]
    assert all(line.startswith(site) for line in where.stdout.split()), where.stdout
    run = subprocess.run([str(venv / "bin" / "tomato-edge"), "run", "--demo", "--frames", "2"],
                         capture_output=True, text=True, timeout=600, cwd=tmp_path, env=env)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    summary = json.loads(run.stdout.strip().splitlines()[-1])
    assert summary["backend"] == "openvino", summary
    assert summary["summary"]["frames"] == 2


def _requirements() -> list[Requirement]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    reqs = list(project["dependencies"])
    for extra in project["optional-dependencies"].values():
        reqs += extra
    return [Requirement(r) for r in reqs]


def _constraints() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "constraints.txt").read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, sep, version = line.partition("==")
            assert sep, f"constraints.txt: {line!r} is not an exact pin"
            pins[canonicalize_name(name)] = version.strip()
    return pins


def test_constraints_pin_every_dependency_inside_its_range():
    pins = _constraints()
    for req in _requirements():
        name = canonicalize_name(req.name)
        assert name in pins, f"constraints.txt pins no release of {req.name}"
        assert req.specifier.contains(pins[name], prereleases=True), \
            f"constraints.txt pins {req.name}=={pins[name]}, outside pyproject's {req.specifier}"
    for req in _requirements():
        assert not any(s.operator == "==" for s in req.specifier), f"pyproject pins {req} exactly"

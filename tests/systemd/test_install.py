"""systemd/install.sh, run for real into a temporary --root: twice, then --uninstall and --purge.

The package is installed from a copy of this tree into a fresh venv under the root.
pip runs offline with --no-deps and --no-build-isolation; the dependencies (and
setuptools for the build) come from the test's own environment through PYTHONPATH,
so the test checks the script, not the network.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

from ._helpers import INSTALL, REPO, RULES, UNIT, unit_settings, verify, with_exec_start
from ._udev_syntax import rule_errors

OFFLINE_PIP = ["--pip-arg=--no-deps", "--pip-arg=--no-build-isolation", "--pip-arg=--no-index"]


def _install(root: Path, *args: str, src: Path | None = None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": sysconfig.get_paths()["purelib"]}
    cmd = ["bash", str(INSTALL), "--root", str(root), "--python", sys.executable, *OFFLINE_PIP, *args]
    if src is not None:
        cmd += ["--src", str(src)]
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)


def _tree(root: Path) -> dict[str, str]:
    """Every file and link under root with a hash of its content (or its link target)."""
    out = {}
    for p in sorted(root.rglob("*")):
        rel = str(p.relative_to(root))
        if p.is_symlink():
            out[rel] = "-> " + os.readlink(p)
        elif p.is_file():
            out[rel] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


SKIPPED_IN_COPY = shutil.ignore_patterns(".git", ".venv", "build", "dist", "*.egg-info", "__pycache__",
                                         ".pytest_cache", ".ruff_cache", ".hypothesis", "runs", "data")


def _source_copy(dest: Path) -> Path:
    """The files git tracks or would track: what a checkout on the harvester holds."""
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                            cwd=REPO, capture_output=True)
    if listed.returncode != 0:   # not a git checkout (a source archive): copy the tree
        shutil.copytree(REPO, dest, ignore=SKIPPED_IN_COPY)
        return dest
    for name in filter(None, listed.stdout.split(b"\0")):
        path = REPO / os.fsdecode(name)
        if path.is_file():
            (dest / os.fsdecode(name)).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(path, dest / os.fsdecode(name))
    return dest


def test_dry_run_prints_the_steps_and_writes_nothing(tmp_path):
    root = tmp_path / "root"
    r = subprocess.run(["bash", str(INSTALL), "--dry-run", "--root", str(root)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert list(root.iterdir()) == []
    for step in ("useradd --system", "-m venv", "pip install", "config.yaml",
                 "tomato-edge.service", "99-tomato-edge.rules", "systemctl enable tomato-edge"):
        assert step in r.stdout, f"the dry run does not mention {step!r}"


@pytest.mark.parametrize("args, message", [
    (["--arm-usb", "0403"], "VID:PID"),               # no product id
    (["--arm-usb", "04g3:6001"], "VID:PID"),          # not hex
    (["--arm-usb", '0403:6001:A1"B'], "serial"),     # a quote would end the udev value
    (["--purge"], "--uninstall"),                      # --purge alone
    (["--frobnicate"], "unknown option"),
])
def test_bad_arguments_are_refused(tmp_path, args, message):
    r = subprocess.run(["bash", str(INSTALL), "--dry-run", "--root", str(tmp_path), *args],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 64 and message in r.stderr, r.stderr


@pytest.mark.slow
def test_install_twice_keep_config_then_uninstall_and_purge(tmp_path, systemd_analyze):
    src = _source_copy(tmp_path / "src")
    root = tmp_path / "root"

    first = _install(root, src=src)
    assert first.returncode == 0, first.stdout + first.stderr
    # The command and the config the unit names are where the installer put them.
    command = unit_settings(UNIT.read_text())[("Service", "ExecStart")][0].split()
    venv_bin = root / command[0].lstrip("/")
    config = root / command[command.index("--config") + 1].lstrip("/")
    unit = root / "etc/systemd/system/tomato-edge.service"
    rules = root / "etc/udev/rules.d/99-tomato-edge.rules"
    consent = root / "var/lib/tomato-edge/intel/openvino_telemetry"
    assert os.access(venv_bin, os.X_OK)
    assert unit.read_text() == UNIT.read_text()
    assert rules.read_text() == RULES.read_text()
    assert consent.read_text().strip() == "0"
    assert oct(config.stat().st_mode & 0o777) == "0o640"
    defaults = subprocess.run([str(venv_bin), "config", "--defaults"], capture_output=True, text=True,
                              env={**os.environ, "PYTHONPATH": sysconfig.get_paths()["purelib"]})
    assert config.read_text() == defaults.stdout
    assert "would run: useradd --system" in first.stdout, "--root must not add a user"

    # The installed unit verifies against the command the installer put there.
    runnable = tmp_path / "tomato-edge.service"
    runnable.write_text(with_exec_start(unit.read_text(), venv_bin))
    r = verify(systemd_analyze, runnable)
    assert r.returncode == 0 and r.stderr.strip() == "", r.stderr

    # A second run changes nothing, and says so.
    before = _tree(root)
    second = _install(root, src=src)
    assert second.returncode == 0, second.stdout + second.stderr
    assert _tree(root) == before
    assert "installed:" not in second.stdout and "wrote:" not in second.stdout

    # An edited config survives an upgrade; the adapter's ids reach the rule and are kept.
    config.write_text("# edited on the harvester\n" + config.read_text())
    edited = config.read_text()
    third = _install(root, "--arm-usb", "0403:6001:A10K5Z2X", src=src)
    assert third.returncode == 0, third.stdout + third.stderr
    assert config.read_text() == edited
    arm = [line for line in rules.read_text().splitlines() if "tomato-arm" in line and not line.startswith("#")]
    assert arm == ['SUBSYSTEM=="tty", ATTRS{idVendor}=="0403", ATTRS{idProduct}=="6001", '
                   'ATTRS{serial}=="A10K5Z2X", SYMLINK+="tomato-arm", MODE="0660", GROUP="dialout", '
                   'TAG+="systemd"']
    assert rule_errors(rules.read_text()) == []
    after_arm = _tree(root)
    fourth = _install(root, src=src)
    assert fourth.returncode == 0 and _tree(root) == after_arm, "the adapter's ids are kept on upgrade"

    # --uninstall removes what it installed and keeps config and state.
    gone = _install(root, "--uninstall")
    assert gone.returncode == 0, gone.stdout + gone.stderr
    left = sorted(_tree(root))
    assert left == ["etc/tomato-edge/arm-usb.env", "etc/tomato-edge/config.yaml",
                    "var/lib/tomato-edge/intel/openvino_telemetry"]
    assert config.read_text() == edited

    purged = _install(root, "--uninstall", "--purge")
    assert purged.returncode == 0, purged.stdout + purged.stderr
    assert _tree(root) == {}
    assert "would run: userdel tomato-edge" in purged.stdout



# The script as root on "this" machine, inside a mount namespace whose /etc is a copy
# and whose /opt and /var/lib are empty: useradd, chown and systemctl enable act on the
# copies only. Any failed mount stops it before install.sh runs.
REAL_RUN = """set -euo pipefail
mount --bind "$ETC_COPY" /etc
mount -t tmpfs tmpfs /opt
mount -t tmpfs tmpfs /var/lib
"$@"
echo "== user: $(id tomato-edge)"
echo "== config: $(stat -c '%U:%G %a' /etc/tomato-edge/config.yaml)"
echo "== state: $(stat -c '%U:%G' /var/lib/tomato-edge/intel/openvino_telemetry)"
echo "== enabled: $(readlink /etc/systemd/system/multi-user.target.wants/tomato-edge.service)"
"$@" --uninstall --purge
id tomato-edge >/dev/null 2>&1 && echo "== user left" || echo "== user removed"
ls /etc/systemd/system/multi-user.target.wants/tomato-edge.service /opt/tomato-edge 2>/dev/null || echo "== files removed"
"""


@pytest.mark.slow
def test_as_root_it_adds_the_user_sets_ownership_enables_and_purges(tmp_path):
    if os.geteuid() != 0 or shutil.which("unshare") is None:
        pytest.skip("needs root and unshare to run install.sh against copies of /etc, /opt and /var/lib")
    probe = subprocess.run(["unshare", "--mount", "true"], capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.skip(f"no mount namespaces here: {probe.stderr.strip()}")
    if Path("/run/systemd/system").is_dir():
        pytest.skip("systemd is running here: install.sh would start the service on the host")
    etc = tmp_path / "etc"
    shutil.copytree("/etc", etc, symlinks=True, ignore_dangling_symlinks=True)
    src = _source_copy(tmp_path / "src")
    script = tmp_path / "real.sh"
    script.write_text(REAL_RUN)
    env = {**os.environ, "ETC_COPY": str(etc), "PYTHONPATH": sysconfig.get_paths()["purelib"]}
    cmd = ["unshare", "--mount", "--propagation", "private", "bash", str(script),
           "bash", str(INSTALL), "--python", sys.executable, *OFFLINE_PIP, "--src", str(src)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    out = r.stdout
    assert "groups=" in out and "(dialout)" in out and "(plugdev)" in out
    assert "== config: root:tomato-edge 640" in out
    assert "== state: tomato-edge:tomato-edge" in out
    assert "== enabled: /etc/systemd/system/tomato-edge.service" in out
    assert "== user removed" in out and "== files removed" in out


RELOAD_ONLY = """set -euo pipefail
eval "$(sed -n '/^say()/p; /^show()/p; /^sys()/,/^}/p; /^reload_udev()/,/^}/p' "$1")"
root=; dry_run=0
reload_udev --trigger
"""


def _fake_udevadm(bin_dir: Path, *, running: bool) -> Path:
    """A udevadm that logs its arguments; ``control --ping`` fails unless udev is 'running'."""
    log = bin_dir / "calls"
    bin_dir.mkdir()
    fake = bin_dir / "udevadm"
    fake.write_text(f"""#!/bin/sh
echo "$*" >> {log}
if [ "$1 $2" = "control --ping" ]; then exit {0 if running else 1}; fi
exit 0
""")
    fake.chmod(0o755)
    return log


@pytest.mark.parametrize("running", [False, True])
def test_udev_is_told_to_reload_only_where_its_daemon_runs(tmp_path, running):
    log = _fake_udevadm(tmp_path / "bin", running=running)
    env = {**os.environ, "PATH": f"{tmp_path / 'bin'}:{os.environ['PATH']}"}
    r = subprocess.run(["bash", "-c", RELOAD_ONLY, "reload", str(INSTALL)], capture_output=True, text=True,
                       env=env, timeout=30)
    assert r.returncode == 0, r.stderr
    calls = log.read_text().splitlines()
    if running:
        assert calls[0] == "control --ping" and "control --reload" in calls and any("trigger" in c for c in calls)
    else:
        assert calls == ["control --ping"]
        assert "udev is not running" in r.stdout

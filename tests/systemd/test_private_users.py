"""PrivateUsers=yes keeps SupplementaryGroups= working for the device nodes.

Inside the user namespace systemd makes, groups other than the service's own are
unmapped and show as ``nogroup``; the kernel still checks the real group, so a
member of dialout opens a dialout-owned port. Checked with the same kind of
namespace (``unshare --user``) around a process that holds only that group.
"""

from __future__ import annotations

import grp
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest


def _as_nobody_in_a_user_namespace(path, groups: list[str]) -> subprocess.CompletedProcess:
    group_arg = ["--groups", ",".join(groups)] if groups else ["--clear-groups"]
    cmd = ["setpriv", "--reuid", "65534", "--regid", "65534", *group_arg,
           "unshare", "--user", "cat", str(path)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=30)


@pytest.fixture
def dialout_file():
    if os.geteuid() != 0:
        pytest.skip("needs root to change a file's group and the test process's ids")
    if not (shutil.which("setpriv") and shutil.which("unshare")):
        pytest.skip("needs setpriv and unshare (util-linux)")
    try:
        gid = grp.getgrnam("dialout").gr_gid
    except KeyError:
        pytest.skip("no dialout group on this machine")
    # Not in tmp_path: its parents are root's alone, and nobody must reach the file.
    with tempfile.TemporaryDirectory(dir="/tmp") as d:
        os.chmod(d, 0o755)
        path = Path(d) / "port"
        path.write_text("opened\n")
        os.chown(path, 0, gid)
        path.chmod(0o640)
        yield path


def test_a_supplementary_group_still_opens_its_files_in_a_user_namespace(dialout_file):
    r = _as_nobody_in_a_user_namespace(dialout_file, ["dialout"])
    if r.returncode != 0 and "unshare failed" in r.stderr:
        pytest.skip(f"user namespaces are not available here: {r.stderr.strip()}")
    assert r.returncode == 0 and r.stdout == "opened\n", r.stderr


def test_without_the_group_the_file_stays_closed(dialout_file):
    r = _as_nobody_in_a_user_namespace(dialout_file, [])
    if "unshare failed" in r.stderr:
        pytest.skip(f"user namespaces are not available here: {r.stderr.strip()}")
    assert r.returncode != 0 and "Permission denied" in r.stderr

"""The read-only live view: off by default, GET only, and the page works in a real browser.

The appliance is the one ``tomato-edge run`` builds (:func:`build_appliance`: the
synthetic camera, the true boxes as the detector, the picking path, no link) running
in a thread; the page is loaded in headless Chromium.
"""

from __future__ import annotations

import contextlib
import json
import re
import shutil
import socket
import subprocess
import threading
import time
import urllib.error
import urllib.request

import cv2
import numpy as np
import pytest

from edge.config import parse_config
from edge.errors import ConfigError
from edge.service.live_view import REQUEST_TIMEOUT_S, parse_address
from edge.service.run_cmd import build_appliance
from firmware_link.messages import State

STATES = {s.name.lower() for s in State}


def _config(status_http: str | None):
    return parse_config({
        "camera": {"source": "synthetic", "fps": 15, "synthetic_bank": 3, "seed": 7},
        "detector": {"backend": "oracle"},
        "link": {"protocol": "none"},
        "service": {"status_http": status_http, "frame_age_deadline_s": 2.0},
    })


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def running(status_http: str | None, frames: int = 3):
    """The appliance running in a thread until the block ends, with ``frames`` done first."""
    with contextlib.ExitStack() as stack:
        app = build_appliance(_config(status_http), demo=False, on_frame=None, stack=stack)
        loop = threading.Thread(target=app.run, name="test-loop")
        loop.start()
        try:
            deadline = time.monotonic() + 60
            while app.totals.frames < frames and loop.is_alive() and time.monotonic() < deadline:
                time.sleep(0.05)
            assert app.totals.frames >= frames, "the loop made no frames"
            yield app
        finally:
            app.request_stop("test done")
            loop.join(30)


def _get(url: str, method: str = "GET"):
    req = urllib.request.Request(url, method=method, data=b"{}" if method in ("POST", "PUT", "PATCH") else None)
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, r.headers, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers, e.read()


def _chromium(tmp_path, *args: str) -> subprocess.CompletedProcess:
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        pytest.fail("the browser tests need Chromium: apt-get install -y --no-install-recommends chromium")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={tmp_path / 'chromium-profile'}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)


@pytest.mark.parametrize("text, expected", [
    ("127.0.0.1:8080", ("127.0.0.1", 8080)),    # the documented example
    ("localhost:0", ("localhost", 0)),          # 0: the system picks a free port
    ("0.0.0.0:65535", ("0.0.0.0", 65535)),      # every interface, when configured so
])
def test_address_is_host_and_port(text, expected):
    assert parse_address(text) == expected


@pytest.mark.parametrize("text", [
    "8080",              # no host
    ":8080",             # empty host
    "127.0.0.1:http",    # port not a number
    "127.0.0.1:70000",   # port out of range
])
def test_bad_address_is_a_config_error(text):
    with pytest.raises(ConfigError, match="status_http"):
        parse_address(text)


def test_off_by_default_nothing_is_served_or_hooked():
    assert _config(None).service.status_http is None
    assert parse_config({}).service.status_http is None
    with running(None) as app:
        assert app.on_frame is None, "with no status_http the loop must not call anything per frame"
        assert not [t for t in threading.enumerate() if t.name == "live-view"]


def test_endpoints_serve_the_latest_frame_and_state_and_refuse_all_but_get():
    port = _free_port()
    base = f"http://127.0.0.1:{port}/"
    with running(f"127.0.0.1:{port}") as app:
        published = app.totals.targets_published   # before asking: the loop goes on meanwhile
        status, headers, body = _get(base + "status.json")
        assert status == 200 and headers["Content-Type"] == "application/json"
        s = json.loads(body)
        assert s["state"] in STATES   # running, unless this machine is too loaded for the deadlines
        assert s["seq"] is not None and s["seq"] >= 0
        assert set(s["stage_ms"]) == {"capture", "detect", "pick", "publish"}
        assert s["fps"] is None or s["fps"] >= 0
        sent = s["targets_sent"]
        if published:   # nothing is published in fault, which a loaded machine can reach
            assert sent is not None, "targets were published, and none were reported sent"
            assert sent["seq"] <= s["seq"] and all(len(t["xyz_base_mm"]) == 3 for t in sent["targets"])
        status, headers, body = _get(base + "frame.jpg")
        assert status == 200 and headers["Content-Type"] == "image/jpeg"
        img = cv2.imdecode(np.frombuffer(body, np.uint8), cv2.IMREAD_COLOR)
        assert img is not None and img.shape[:2] == app.current_frame.bgr.shape[:2]
        status, _, page = _get(base)
        assert status == 200 and b'id="frame"' in page
        assert _get(base + "nothing")[0] == 404
        for method in ("POST", "PUT", "DELETE", "PATCH", "HEAD", "OPTIONS"):
            status, headers, _ = _get(base + "status.json", method)
            assert status == 405, method
            assert headers["Allow"] == "GET"


def test_a_silent_client_does_not_hold_the_shutdown():
    port = _free_port()
    with running(f"127.0.0.1:{port}"), socket.create_connection(("127.0.0.1", port)):
        time.sleep(0.2)   # connected and says nothing: its request thread waits on the socket
        t0 = time.monotonic()
    # The leak check then finds no thread of the view left; here: it did not wait long for it.
    assert time.monotonic() - t0 < REQUEST_TIMEOUT_S + 10


def test_page_in_chromium_shows_the_frame_and_the_state(tmp_path):
    port = _free_port()
    url = f"http://127.0.0.1:{port}/"
    with running(f"127.0.0.1:{port}") as app:
        h, w = app.current_frame.bgr.shape[:2]
        published = app.totals.targets_published
        dom = _chromium(tmp_path, "--virtual-time-budget=5000", "--dump-dom", url)
        shot = tmp_path / "live.png"
        _chromium(tmp_path, "--virtual-time-budget=5000", "--run-all-compositor-stages-before-draw",
                  f"--screenshot={shot}", "--window-size=1200,1400", url)
    assert dom.returncode == 0, dom.stderr[-2000:]
    # The size is written by the image's onload from naturalWidth and naturalHeight:
    # the browser fetched and decoded the JPEG.
    assert f'<span id="size">{w} x {h} px</span>' in dom.stdout
    state = re.search(r'<span id="state" class="(\w+)">(\w+)</span>', dom.stdout)
    assert state and state.group(1) == state.group(2) and state.group(1) in STATES, "no state on the page"
    assert "<td>detect</td>" in dom.stdout
    assert ("target(s) of frame" in dom.stdout) if published else ('<p id="sent">' in dom.stdout)
    img = cv2.imread(str(shot), cv2.IMREAD_COLOR)
    assert img is not None, "no screenshot"
    assert float(img.std()) > 10.0, "the screenshot is blank"

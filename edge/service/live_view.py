"""The optional, read-only live view: one page with the latest annotated frame and the state.

Off unless ``service.status_http`` names ``HOST:PORT`` (keep it on 127.0.0.1 unless
the network is trusted). Endpoints, GET only (any other method is answered 405,
and nothing here reaches the link or the arm):

* ``/``: the page; it reloads the picture a few times a second and the state once
  a second;
* ``/frame.jpg``: the latest frame with its results drawn on
  (:func:`edge.operator.annotate.annotate`), or a grey placeholder before the first;
* ``/status.json``: state and reason, fps, latency and per-stage p50/p99, the
  latest frame's stage times, and the targets last sent to the controller.

Why it is shaped so: the loop must not pay for a view nobody watches. Per frame
the hook only keeps a reference to the loop's :class:`FrameRecord` and the frame it
was made from (one tuple); drawing and JPEG encoding happen in the HTTP thread
when a client asks, and the last picture is kept per frame sequence so several
clients share one encoding. The server runs in its own non-daemon thread with
non-daemon request threads (so :meth:`LiveView.stop` can join them all), and the
request sockets time out, so a silent client cannot hold the shutdown.
"""

from __future__ import annotations

import contextlib
import json
import logging
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import cv2
import numpy as np

from edge.errors import ConfigError
from edge.operator.annotate import annotate
from edge.types import Frame

logger = logging.getLogger(__name__)

JPEG_QUALITY = 80
#: Seconds a request socket may sit idle before its thread gives up on it.
REQUEST_TIMEOUT_S = 5.0

_PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>tomato-edge live view</title>
<style>
body{font-family:system-ui,sans-serif;margin:1em;background:#1d1f21;color:#eee}
img{max-width:100%;border:1px solid #555;background:#333}
table{border-collapse:collapse;margin-top:.5em}td,th{padding:2px 10px;text-align:right;border-bottom:1px solid #444}
#state{font-size:1.4em;font-weight:bold}.running{color:#6c6}.degraded{color:#fc3}.fault{color:#f55}
.paused,.starting{color:#9cf}
</style></head><body>
<h1>tomato-edge live view</h1>
<p>State: <span id="state">loading</span> <span id="reason"></span> | <span id="fps">-</span> fps |
latency p50 <span id="latency">-</span> ms | frame <span id="seq">-</span></p>
<img id="frame" src="frame.jpg" alt="latest annotated frame">
<p>Picture: <span id="size">loading</span></p>
<h2>Per-stage latency (ms)</h2>
<table id="stages"><thead><tr><th>stage</th><th>latest</th><th>p50</th><th>p99</th></tr></thead>
<tbody></tbody></table>
<h2>Targets last sent</h2>
<p id="sent">none yet</p>
<table id="targets"><thead><tr><th>x mm</th><th>y mm</th><th>z mm</th><th>score</th></tr></thead>
<tbody></tbody></table>
<script>
"use strict";
const $ = (id) => document.getElementById(id);
function rows(body, data) {
  body.replaceChildren(...data.map((cells) => {
    const tr = document.createElement("tr");
    for (const c of cells) { const td = document.createElement("td"); td.textContent = c; tr.append(td); }
    return tr;
  }));
}
const fmt = (v, n) => (v === null || v === undefined || Number.isNaN(v)) ? "-" : Number(v).toFixed(n);
async function status() {
  try {
    const s = await (await fetch("status.json", {cache: "no-store"})).json();
    $("state").textContent = s.state; $("state").className = s.state;
    $("reason").textContent = s.reason ? "(" + s.reason + ")" : "";
    $("fps").textContent = fmt(s.fps, 1); $("latency").textContent = fmt(s.latency_ms_p50, 1);
    $("seq").textContent = s.seq === null ? "-" : s.seq;
    rows($("stages").tBodies[0], Object.keys(s.stage_ms_p50).map((k) =>
      [k, fmt(s.stage_ms[k], 2), fmt(s.stage_ms_p50[k], 2), fmt(s.stage_ms_p99[k], 2)]));
    const t = s.targets_sent;
    $("sent").textContent = t ? t.targets.length + " target(s) of frame " + t.seq : "none yet";
    rows($("targets").tBodies[0], t ? t.targets.map((x) =>
      [...x.xyz_base_mm.map((c) => fmt(c, 1)), fmt(x.score, 3)]) : []);
  } catch (e) { $("state").textContent = "no answer"; $("state").className = "fault"; }
}
function frame() {
  const next = new Image();
  next.onload = () => {
    $("frame").src = next.src;
    $("size").textContent = next.naturalWidth + " x " + next.naturalHeight + " px";
    setTimeout(frame, 250);
  };
  next.onerror = () => setTimeout(frame, 1000);
  next.src = "frame.jpg?t=" + Date.now();
}
status(); setInterval(status, 1000); frame();
</script></body></html>
"""


def parse_address(text: str) -> tuple[str, int]:
    """``HOST:PORT`` as a (host, port) pair; port 0 asks the system for a free one.

    Raises
    ------
    ConfigError
        No colon, an empty host or a port outside 0..65535.

    Examples
    --------
    >>> parse_address("127.0.0.1:8080")
    ('127.0.0.1', 8080)
    """
    host, sep, port = text.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 <= int(port) <= 65535:
        raise ConfigError(f"service.status_http must be HOST:PORT with a port in 0..65535, got {text!r}")
    return host, int(port)


def _placeholder() -> bytes:
    img = np.full((360, 640, 3), 60, np.uint8)
    cv2.putText(img, "waiting for the first frame", (120, 185), cv2.FONT_HERSHEY_SIMPLEX, 0.8,
                (230, 230, 230), 2, cv2.LINE_AA)
    return cv2.imencode(".jpg", img)[1].tobytes()


class LiveView:
    """Serves the latest frame record of an :class:`~edge.service.loop.Appliance`.

    Parameters
    ----------
    app : Appliance
        Read for its health, rolling statistics and dropped-frame count.
    address : str
        ``HOST:PORT``.

    Notes
    -----
    Hand :meth:`on_frame` to the loop (:func:`attach` chains it before the loop's own
    callback), then :meth:`start`; :meth:`stop` shuts the server and joins every thread.
    """

    def __init__(self, app, address: str) -> None:
        self.app = app
        self.host, self.port = parse_address(address)
        self._latest: tuple | None = None      # (FrameRecord, Frame), swapped whole
        self._sent = None                      # the last FrameRecord whose targets were sent
        self._jpeg: tuple[int, bytes] | None = None
        self._jpeg_lock = threading.Lock()
        self._server: ThreadingHTTPServer | None = None
        self._thread: threading.Thread | None = None

    # -- the loop's side: references only -----------------------------------------
    def on_frame(self, record) -> None:
        """Keep the record and its frame (called by the loop, once per frame)."""
        self._latest = (record, self.app.current_frame)
        if record.published:
            self._sent = record

    # -- server ---------------------------------------------------------------------
    @property
    def url(self) -> str:
        """The page's address (with the bound port when 0 was asked for)."""
        return f"http://{self.host}:{self.port}/"

    def start(self) -> None:
        """Bind and serve in a thread of its own."""
        try:
            server = _Server((self.host, self.port), _Handler)
        except OSError as exc:
            raise ConfigError(f"service.status_http {self.host}:{self.port}: cannot listen ({exc})") from None
        server.view = self
        self._server = server
        self.port = server.server_address[1]
        self._thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.2},
                                        name="live-view")
        self._thread.start()
        logger.info("live view on %s (read-only)", self.url)

    def stop(self) -> None:
        """Stop serving, close the socket and join the server and request threads."""
        if self._server is None:
            return
        self._server.shutdown()
        self._server.server_close()
        self._thread.join()
        self._server = None
        logger.info("live view stopped")

    # -- the HTTP thread's side ----------------------------------------------------------
    def frame_jpeg(self) -> bytes:
        """The latest frame annotated, as JPEG; drawn once per frame sequence."""
        latest = self._latest
        if latest is None or latest[1] is None:
            return _PLACEHOLDER
        record, frame = latest
        with self._jpeg_lock:
            if self._jpeg is not None and self._jpeg[0] == record.seq:
                return self._jpeg[1]
            jpeg = encode_frame(frame, record)
            self._jpeg = (record.seq, jpeg)
            return jpeg

    def status(self) -> dict:
        """What ``/status.json`` answers."""
        latest = self._latest
        record = latest[0] if latest is not None else None
        health = self.app.health
        out = {"state": health.state.name.lower(), "reason": health.reason,
               "seq": None if record is None else record.seq,
               "stage_ms": {} if record is None else {k: round(v, 3) for k, v in record.stage_ms.items()},
               "frame_latency_ms": None if record is None else round(record.latency_ms, 2),
               "detections": None if record is None else record.detections,
               "dropped_frames": self.app.slot.dropped, "targets_sent": _sent_json(self._sent)}
        out.update(_rolling(self.app.stats))
        return out


def encode_frame(frame: Frame, record) -> bytes:
    """``record``'s results drawn on ``frame``, JPEG-encoded."""
    img = annotate(frame, list(record.results), title=f"frame {record.seq} | {record.state}",
                   depth_given=True)
    ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    if not ok:
        raise ValueError(f"JPEG encoding of frame {record.seq} failed")
    return buf.tobytes()


def _sent_json(record) -> dict | None:
    if record is None:
        return None
    return {"seq": record.seq, "t_capture_s": record.t_capture_s,
            "targets": [{"xyz_base_mm": [round(c, 1) for c in t.xyz_base_mm], "score": round(t.score, 3)}
                        for t in record.targets]}


def _rolling(stats) -> dict:
    """The loop's rolling summary, read from another thread: retried if a ring moved under it."""
    for _ in range(5):
        with contextlib.suppress(RuntimeError):   # "deque mutated during iteration"
            return _finite(stats.summary())
    return {"fps": None, "latency_ms_p50": None, "latency_ms_p99": None, "stage_ms_p50": {}, "stage_ms_p99": {}}


def _finite(obj):
    """NaN (no sample yet) as null, which JSON can carry."""
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    return None if isinstance(obj, float) and obj != obj else obj


_PLACEHOLDER = _placeholder()


class _Server(ThreadingHTTPServer):
    # Request threads are joined by server_close(); daemons would outlive a stop.
    daemon_threads = False
    view: LiveView


class _Handler(BaseHTTPRequestHandler):
    server: _Server
    timeout = REQUEST_TIMEOUT_S
    server_version = "tomato-edge-live-view"

    def do_GET(self) -> None:   # noqa: N802 (http.server's name)
        path = self.path.split("?", 1)[0]
        view = self.server.view
        if path in ("/", "/index.html"):
            self._send(HTTPStatus.OK, "text/html; charset=utf-8", _PAGE.encode())
        elif path == "/frame.jpg":
            self._send(HTTPStatus.OK, "image/jpeg", view.frame_jpeg())
        elif path == "/status.json":
            self._send(HTTPStatus.OK, "application/json", json.dumps(view.status()).encode())
        else:
            self._send(HTTPStatus.NOT_FOUND, "text/plain", b"not found\n")

    def __getattr__(self, name: str):
        # http.server looks up do_<METHOD>; every method but GET is refused, HEAD included.
        if name.startswith("do_"):
            return self._refuse
        raise AttributeError(name)

    def _refuse(self) -> None:
        self._send(HTTPStatus.METHOD_NOT_ALLOWED, "text/plain", b"read-only: GET only\n", allow="GET")

    def _send(self, status: HTTPStatus, ctype: str, body: bytes, *, allow: str | None = None) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        if allow:
            self.send_header("Allow", allow)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def log_message(self, format: str, *args) -> None:   # noqa: A002 (http.server's name)
        logger.debug("live view %s: " + format, self.address_string(), *args)


def attach(app, stack: contextlib.ExitStack) -> LiveView | None:
    """Start the live view ``app.config.service.status_http`` names, if any; ``stack`` stops it.

    The view's hook runs before the loop's own ``on_frame`` callback.
    """
    address = app.config.service.status_http
    if address is None:
        return None
    view = LiveView(app, address)
    inner = app.on_frame
    if inner is None:
        app.on_frame = view.on_frame
    else:
        def chained(record) -> None:
            view.on_frame(record)
            inner(record)

        app.on_frame = chained
    view.start()
    stack.callback(view.stop)
    return view

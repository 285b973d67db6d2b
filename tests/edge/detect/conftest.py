"""Fixtures of the detector tests: a tiny exported YOLOv8n, built once per session.

Nothing here may reach the network: ultralytics is put offline before it is
imported, and every test (and the model build) runs with outbound sockets refused,
so a download attempt fails the test instead of passing quietly.
"""

from __future__ import annotations

import contextlib
import ipaddress
import os
import socket
from dataclasses import dataclass
from pathlib import Path

import pytest

from edge.detect.openvino_telemetry import disable_openvino_telemetry

os.environ.setdefault("YOLO_OFFLINE", "1")
# Before anything imports openvino: its import sends a usage event otherwise.
disable_openvino_telemetry()

#: Input size of the tiny model: small enough for a shared 2-core machine.
TINY_IMGSZ = 320


def _is_local(address) -> bool:
    host = address[0] if isinstance(address, tuple) else address
    if isinstance(host, bytes):
        host = host.decode()
    if not isinstance(host, str):
        return True  # AF_UNIX paths and the like
    if host in ("localhost", ""):
        return True
    try:
        return ipaddress.ip_address(host.split("%")[0]).is_loopback
    except ValueError:
        return False


@contextlib.contextmanager
def no_network():
    """Refuse outbound connections and name lookups other than to this machine."""
    real_connect, real_getaddrinfo = socket.socket.connect, socket.getaddrinfo

    def connect(sock, address):
        if sock.family in (socket.AF_INET, socket.AF_INET6) and not _is_local(address):
            raise OSError(f"network access in a detector test: connect to {address!r}")
        return real_connect(sock, address)

    def getaddrinfo(host, *args, **kwargs):
        if host is not None and not _is_local(host):
            raise OSError(f"network access in a detector test: lookup of {host!r}")
        return real_getaddrinfo(host, *args, **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(socket.socket, "connect", connect)
        mp.setattr(socket, "getaddrinfo", getaddrinfo)
        yield


@pytest.fixture(autouse=True)
def _offline_test():
    with no_network():
        yield


@dataclass(frozen=True)
class TinyModel:
    """A random-weight, single-class YOLOv8n exported at TINY_IMGSZ, with cards."""

    yolo: object          # ultralytics.YOLO holding the same weights
    onnx: Path            # FP32 ONNX (opset 17, simplified) + card
    openvino: Path        # FP32 OpenVINO IR .xml (+ .bin) + card
    imgsz: int


@pytest.fixture(scope="session")
def tiny_model(tmp_path_factory) -> TinyModel:
    pytest.importorskip("torch")
    pytest.importorskip("ultralytics")
    pytest.importorskip("onnx")
    pytest.importorskip("openvino")
    from tomato_edge_tools.bench_detector import build_random_yolo, export_fp32, model_yaml

    workdir = tmp_path_factory.mktemp("tiny_yolo")
    with no_network():
        yaml_path, scale = model_yaml("yolov8n")
        yolo = build_random_yolo(yaml_path, workdir, imgsz=TINY_IMGSZ, scale=scale)
        paths = export_fp32(yolo, imgsz=TINY_IMGSZ, formats=("onnx", "openvino"))
    return TinyModel(yolo=yolo, onnx=paths["onnx"], openvino=paths["openvino"], imgsz=TINY_IMGSZ)


@pytest.fixture
def frames():
    """Synthetic frames of several shapes: camera, VGA, odd, portrait."""
    from tomato_edge_tools.bench_detector import synthetic_frame

    return {hw: synthetic_frame(7, hw) for hw in [(720, 1280), (480, 640), (301, 517), (640, 360)]}


def pytest_collection_modifyitems(items):
    # Tests on the tiny model need the train extra (torch, ultralytics) to build it.
    for item in items:
        if "tiny_model" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.train)

"""``tomato-edge bench openvino-async``: one synchronous request against two asynchronous ones.

The appliance's loop runs the detector synchronously and the picking path after it.
Two OpenVINO requests in flight (``AsyncInferQueue``) could overlap inference with
Python work, at the cost of a frame of latency. This measures what the overlap
buys on this machine: frames per second of the shipped IR with one blocking
``infer`` at a time, against two requests kept busy, with the same compile
properties the appliance uses (``edge.detect.openvino_backend.compile_properties``),
alternated over several rounds; one JSON object as the last line.
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import time

import numpy as np

logger = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--frames", type=int, default=40, help="inferences per round and mode")
    p.add_argument("--rounds", type=int, default=5, help="alternating rounds; medians are reported")
    p.add_argument("--threads", type=int, default=2, help="OpenVINO inference threads")
    p.add_argument("--json", action="store_true", help="print only the JSON object")


def _compiled(threads: int):
    # The backend module first: it turns OpenVINO's usage telemetry off before openvino loads.
    from edge.detect.openvino_backend import compile_properties  # noqa: I001

    import openvino as ov

    from edge.artefacts import shipped_artefact
    from edge.detect.settings import DetectorConfig

    core = ov.Core()
    path = shipped_artefact("stem_fastmlca_n_int8_ov.xml", how_to_make="the shipped model")
    props = compile_properties(core, DetectorConfig(backend="openvino", threads=threads))
    return core.compile_model(str(path), "CPU", props)


def _sync_fps(compiled, x: np.ndarray, n: int) -> float:
    request = compiled.create_infer_request()
    t0 = time.perf_counter()
    for _ in range(n):
        request.infer({0: x})
    return n / (time.perf_counter() - t0)


def _async_fps(compiled, x: np.ndarray, n: int, jobs: int = 2) -> float:
    import openvino as ov

    queue = ov.AsyncInferQueue(compiled, jobs)
    t0 = time.perf_counter()
    for _ in range(n):
        queue.start_async({0: x})
    queue.wait_all()
    return n / (time.perf_counter() - t0)


def main(args: argparse.Namespace) -> int:
    compiled = _compiled(args.threads)
    shape = [int(d) for d in compiled.input(0).shape]
    x = np.random.default_rng(0).random(shape, dtype=np.float32)
    _sync_fps(compiled, x, 3)   # warm-up
    sync, two = [], []
    for _ in range(args.rounds):
        sync.append(_sync_fps(compiled, x, args.frames))
        two.append(_async_fps(compiled, x, args.frames))
    out = {"sync_fps_median": round(statistics.median(sync), 2),
           "async2_fps_median": round(statistics.median(two), 2),
           "async2_over_sync": round(statistics.median(two) / statistics.median(sync), 3),
           "threads": args.threads, "frames": args.frames, "rounds": args.rounds}
    print(json.dumps(out))
    return 0

"""Benchmark the link: codec speed, bytes and wire time, Modbus read time over a pty.

Run as ``tomato-edge bench link --json`` or ``python -m firmware_link.bench --json``.
The last line of stdout is one JSON object::

    encode_targets8_us       median us to encode one 8-target TARGETS frame
    check_targets8_us        median us to check and convert 8 targets from mm
    decode_targets8_us       median us to decode it (Decoder.feed, whole frame)
    wire_bytes_targets8      bytes on the wire, both delimiters included
    wire_ms_115200 / _921600 computed wire time, 8N1 (10 bits a byte)
    modbus_read_ms_median    median time for a real pymodbus client to read the
                             whole map (modbus_registers) over a socat pty; null if
                             pymodbus or socat is missing (see modbus_error)
    modbus_wire_ms_115200    computed RTU wire time of that request + reply, 8N1

A pty moves bytes at memory speed whatever the baud rate, so the measured Modbus
time is the software path (client, pty, server); add the computed wire time for
a real line.
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from collections.abc import Callable

from .codec import Decoder, encode
from .modbus_map import MAP_SIZE
from .targets import targets_message

logger = logging.getLogger(__name__)

__all__ = ["add_arguments", "main"]

_BAUDS = (115200, 921600)
_BITS_PER_BYTE_8N1 = 10


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the bench's options to ``parser`` (for ``tomato-edge bench link``)."""
    parser.add_argument("--json", action="store_true", help="print only the JSON line")
    parser.add_argument("--iterations", type=int, default=20000,
                        help="codec calls per measurement (default 20000)")
    parser.add_argument("--modbus-reads", type=int, default=200,
                        help="Modbus reads of the full map (default 200; 0 skips)")


def _sample_targets() -> list[tuple[float, float, float, float, int, int, int]]:
    # Eight tracked points spread over a 1 m work envelope, as the picker would see them.
    return [(-412.3 + 101.7 * i, 250.05 - 33.3 * i, 640.0 + 12.5 * i, 0.5 + 0.06 * i, i & 1,
             1000 + i, 1 + i) for i in range(8)]


def _median_us(fn: Callable[[], object], iterations: int, batches: int = 15) -> float:
    per_batch = max(1, iterations // batches)
    times = []
    for _ in range(batches):
        t0 = time.perf_counter()
        for _ in range(per_batch):
            fn()
        times.append((time.perf_counter() - t0) / per_batch)
    return statistics.median(times) * 1e6


def _codec_figures(iterations: int) -> dict[str, float | int]:
    raw_targets = _sample_targets()
    message = targets_message(123456, 987654321, raw_targets)
    wire = encode(message, 42)
    decoder = Decoder()
    if decoder.feed(wire)[0].message != message:
        raise RuntimeError("bench: decoded frame differs from the encoded one")
    figures: dict[str, float | int] = {
        "encode_targets8_us": round(_median_us(lambda: encode(message, 42), iterations), 2),
        "check_targets8_us": round(
            _median_us(lambda: targets_message(123456, 987654321, raw_targets), iterations), 2),
        "decode_targets8_us": round(_median_us(lambda: decoder.feed(wire), iterations), 2),
        "wire_bytes_targets8": len(wire),
    }
    for baud in _BAUDS:
        figures[f"wire_ms_{baud}"] = round(len(wire) * _BITS_PER_BYTE_8N1 / baud * 1000, 3)
    return figures


def _modbus_figures(reads: int) -> dict[str, float | int | str | None]:
    request_bytes = 8
    reply_bytes = 5 + 2 * MAP_SIZE
    # RTU frames are separated by at least 3.5 character times of silence.
    chars = request_bytes + reply_bytes + 2 * 3.5
    out: dict[str, float | int | str | None] = {
        "modbus_registers": MAP_SIZE,
        "modbus_wire_ms_115200": round(chars * _BITS_PER_BYTE_8N1 / 115200 * 1000, 3),
        "modbus_read_ms_median": None,
        "modbus_read_ms_p95": None,
        "modbus_reads": 0,
    }
    if reads <= 0:
        out["modbus_error"] = "skipped"
        return out
    try:
        from pymodbus.client import ModbusSerialClient

        from .modbus_link import ModbusLink
        from .ptypair import PtyPair
        from .settings import LinkConfig
    except ImportError as exc:
        out["modbus_error"] = f"missing {exc.name}"
        return out
    try:
        pair = PtyPair().start()
    except Exception as exc:  # socat missing or broken: report, do not crash the bench
        out["modbus_error"] = str(exc)
        return out
    link = ModbusLink(LinkConfig(protocol="modbus", port=pair.a, unit_id=1))
    client = ModbusSerialClient(pair.b, baudrate=115200, timeout=1.0, retries=0)
    try:
        link.start()
        if not link.wait_serving(5.0):
            out["modbus_error"] = "server did not open the pty"
            return out
        link.publish(1, 0, _sample_targets())
        client.connect()
        times = []
        for _ in range(reads):
            t0 = time.perf_counter()
            rr = client.read_holding_registers(0, count=MAP_SIZE, device_id=1)
            dt = time.perf_counter() - t0
            if rr.isError() or len(rr.registers) != MAP_SIZE:
                out["modbus_error"] = f"read failed: {rr}"
                return out
            times.append(dt * 1000)
        times.sort()
        out["modbus_read_ms_median"] = round(statistics.median(times), 3)
        out["modbus_read_ms_p95"] = round(times[int(0.95 * (len(times) - 1))], 3)
        out["modbus_reads"] = len(times)
    finally:
        client.close()
        link.close()
        pair.close()
    return out


def main(args: argparse.Namespace) -> int:
    """Run the benchmark; print the figures, the JSON object last. Return 0."""
    figures: dict[str, object] = {"bench": "link", "python": sys.version.split()[0]}
    figures.update(_codec_figures(max(1, args.iterations)))
    figures.update(_modbus_figures(args.modbus_reads))
    if not args.json:
        for key, value in figures.items():
            print(f"{key:>24}: {value}")
    print(json.dumps(figures, sort_keys=False))
    return 0


if __name__ == "__main__":
    _parser = argparse.ArgumentParser(prog="python -m firmware_link.bench",
                                      description=__doc__.splitlines()[0])
    add_arguments(_parser)
    raise SystemExit(main(_parser.parse_args()))

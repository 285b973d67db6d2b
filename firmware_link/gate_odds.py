"""Measure what CRC-16 and the example controller's plausibility gate let through.

``python -m firmware_link.gate_odds --json`` prints two measurements:

* ``wire_*``: the CRC-16 experiment itself. Frames the appliance sends are
  corrupted on the wire by 1 to 8 random bit flips and fed to the decoder;
  a corruption that decodes to a valid frame other than the one sent got
  through. Expect odds near 2^-16, so this needs millions of frames to count
  more than a few.
* ``gate_*``: what happens to the corrupted TARGETS frames that do get
  through. Such a frame is modelled as the sent frame with 1 to 8 random bit
  flips in its header and payload and a CRC that matches; it is decoded, then
  judged by the gate of ``c/tl_example_main.c`` (work envelope, frame_seq and
  capture time moving forward), mirrored here in Python. Its verdicts: caught
  by the decoder (version, type, length or value), not a TARGETS any more,
  taken as a resend (harmless), refused by the gate, or passed with the
  largest coordinate change it makes.

The product of the two is the odds that line noise moves the arm. The appliance
side is a camera at 30 fps publishing one to eight targets in a harvester's
reach; the gate's envelope is the C default (2 m on each axis).
"""

from __future__ import annotations

import argparse
import json
import logging
import random
import sys
from collections import Counter

from .cobs import cobs_encode, crc16_ccitt_false
from .codec import Decoder, Frame, decode_block, encode, encode_raw
from .messages import State, Status, TargetRecord, Targets

logger = logging.getLogger(__name__)

__all__ = ["gate_verdict", "main", "measure_gate", "measure_wire"]

ENVELOPE_TENTH_MM = 20000  # TL_ENV_XY_MAX_TENTH_MM, -TL_ENV_Z_MIN.., TL_ENV_Z_MAX..
_FRAME_US = 33_333


def _targets(rng: random.Random, frame_seq: int) -> Targets:
    records = tuple(
        TargetRecord(rng.randint(-4000, 4000), rng.randint(-4000, 4000), rng.randint(3000, 9000),
                     rng.randint(300, 1000), rng.choice((0, 1, 2)), rng.randint(1, 5000),
                     rng.randint(1, 8))
        for _ in range(rng.randint(1, 8))
    )
    return Targets(frame_seq, 1_000_000 + frame_seq * _FRAME_US, records)


def _in_envelope(t: TargetRecord) -> bool:
    lim = ENVELOPE_TENTH_MM
    return all(-lim <= v <= lim for v in (t.x_tenth_mm, t.y_tenth_mm, t.z_tenth_mm))


def gate_verdict(msg: Targets, last: Targets) -> bool:
    """True if the example controller's gate takes ``msg`` after ``last``."""
    if not all(_in_envelope(t) for t in msg.targets):
        return False
    step = (msg.frame_seq - last.frame_seq) & 0xFFFFFFFF
    return 0 < step < 1 << 31 and msg.t_capture_us > last.t_capture_us


def _largest_change_mm(msg: Targets, sent: Targets) -> float:
    if len(msg.targets) != len(sent.targets):
        return float("inf")  # a target appeared or vanished
    worst = 0.0
    for a, b in zip(msg.targets, sent.targets, strict=True):
        for u, v in ((a.x_tenth_mm, b.x_tenth_mm), (a.y_tenth_mm, b.y_tenth_mm),
                     (a.z_tenth_mm, b.z_tenth_mm)):
            worst = max(worst, abs(u - v) / 10)
    return worst


def _flip(data: bytearray, rng: random.Random, nbits: int, *, lo: int = 0) -> None:
    for pos in rng.sample(range(lo * 8, len(data) * 8), nbits):
        data[pos // 8] ^= 1 << (pos % 8)


def measure_gate(samples: int, seed: int = 1) -> dict[str, object]:
    """Judge ``samples`` corrupted TARGETS frames that passed the CRC."""
    rng = random.Random(seed)
    verdicts: Counter[str] = Counter()
    passed_changes: list[float] = []
    for i in range(samples):
        frame_seq = 1000 + i
        last, sent = _targets(rng, frame_seq - 1), _targets(rng, frame_seq)
        last_wire_seq = i & 0xFFFF
        body = bytearray(encode_raw(sent, (last_wire_seq + 1) & 0xFFFF)[:-2])
        _flip(body, rng, rng.randint(1, 8))
        raw = bytes(body) + crc16_ccitt_false(body).to_bytes(2, "little")
        event = decode_block(cobs_encode(raw))
        if not isinstance(event, Frame):
            verdicts["decoder_refused"] += 1
        elif not isinstance(event.message, Targets):
            verdicts["not_targets"] += 1
        elif event.seq == last_wire_seq:
            verdicts["taken_as_resend"] += 1
        elif event.message.targets and not gate_verdict(event.message, last):
            verdicts["gate_refused"] += 1
        elif event.message == sent and event.seq != (last_wire_seq + 1) & 0xFFFF:
            verdicts["only_wire_seq_changed"] += 1
        else:
            verdicts["gate_passed"] += 1
            passed_changes.append(_largest_change_mm(event.message, sent))
    passed = len(passed_changes)
    return {
        "gate_samples": samples,
        **{f"gate_{k}": verdicts[k] for k in ("decoder_refused", "not_targets",
                                              "taken_as_resend", "gate_refused",
                                              "only_wire_seq_changed", "gate_passed")},
        "gate_passed_fraction": round(passed / samples, 4),
        "gate_passed_moving_over_10mm": sum(1 for c in passed_changes if c > 10),
        "gate_passed_moving_under_1mm": sum(1 for c in passed_changes if c < 1),
    }


def measure_wire(frames: int, seed: int = 2) -> dict[str, object]:
    """Corrupt ``frames`` appliance frames on the wire; count valid other frames."""
    rng = random.Random(seed)
    got_through: Counter[str] = Counter()
    for i in range(frames):
        msg = _targets(rng, i) if i % 2 else Status(State.RUNNING, 0, 2990, 41000, i & 0xFFFF)
        wire = bytearray(encode(msg, i & 0xFFFF))
        _flip(wire, rng, rng.randint(1, 8))
        for event in Decoder().feed(bytes(wire)):
            if isinstance(event, Frame) and event.message != msg:
                got_through[type(event.message).__name__] += 1
    return {"wire_frames": frames, "wire_got_through": sum(got_through.values()),
            "wire_got_through_by_type": dict(got_through)}


def main(argv: list[str] | None = None) -> int:
    """Command line: print the measurements."""
    parser = argparse.ArgumentParser(prog="python -m firmware_link.gate_odds",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--gate-samples", type=int, default=100_000)
    parser.add_argument("--wire-frames", type=int, default=0,
                        help="frames for the wire experiment (0: skip; it needs millions)")
    parser.add_argument("--json", action="store_true", help="print JSON (the default)")
    args = parser.parse_args(argv)
    out = measure_gate(args.gate_samples)
    if args.wire_frames:
        out.update(measure_wire(args.wire_frames))
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

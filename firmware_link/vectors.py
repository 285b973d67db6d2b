"""Shared test vectors: the canonical text form of frames, and vector files.

The C test program (``c/tl_vectors_test.c``) reads a vector file written here,
feeds each stream to the C parser byte by byte and prints what it decoded in the
same canonical form as :func:`canonical`; the Python tests compare the two, and
decode what the C encoder wrote. Firmware developers can write the same file
with ``python -m firmware_link.vectors``.

Vector file format: one stream per line, ``<name> <hex bytes>``; ``#`` starts a
comment line.
"""

from __future__ import annotations

import argparse
import logging
import struct
import sys
from collections.abc import Iterable
from pathlib import Path

from .cobs import cobs_encode, crc16_ccitt_false
from .codec import SPEC, BadFrame, Decoder, Frame, encode
from .messages import (
    Ack,
    Command,
    CommandCode,
    Heartbeat,
    Hello,
    Message,
    Nack,
    NackReason,
    Role,
    State,
    Status,
    TargetRecord,
    Targets,
)

logger = logging.getLogger(__name__)

__all__ = ["SAMPLE_MESSAGES", "canonical", "decode_events", "main", "raw_frame",
           "read_vectors", "sample_rows", "write_vectors"]

_I32_MIN, _I32_MAX = -(1 << 31), (1 << 31) - 1

#: One of every message, with edge values (int32 and u32 extremes, u64 time, count 0 and 8).
SAMPLE_MESSAGES: tuple[tuple[str, int, Message], ...] = (
    ("hello_appliance", 0, Hello(SPEC.protocol_version, Role.APPLIANCE, 1, SPEC.schema_hash)),
    ("hello_controller", 1, Hello(SPEC.protocol_version, Role.CONTROLLER, 0xBEEF,
                                  SPEC.schema_hash)),
    ("targets_one", 2, Targets(17, 1_234_567, (TargetRecord(12345, -6789, 4000, 912, 1, 7, 8),))),
    ("targets_untracked", 4, Targets(19, 5, (TargetRecord(1, 2, 3, 4, 0, 0, 1),))),
    ("targets_none", 3, Targets(18, 0, ())),
    ("targets_eight", 0xFFFF, Targets(
        0xFFFFFFFF, (1 << 64) - 1,
        tuple(TargetRecord(_I32_MIN + i, _I32_MAX - i, i * 1000 - 4000, 125 * i, i,
                           0xFFFFFFFF - i, 255 - i)
              for i in range(8)))),
    ("targets_zeros", 256, Targets(0, 0, (TargetRecord(0, 0, 0, 0, 0, 0, 0),) * 3)),
    ("status_running", 7, Status(State.RUNNING, 0, 2987, 41_250, 65535)),
    ("status_fault", 8, Status(State.FAULT, 0x25, 0, 0xFFFFFFFF, 1)),
    ("heartbeat", 9, Heartbeat(42, 0xDEADBEEF)),
    ("command_pause", 10, Command(CommandCode.PAUSE)),
    ("command_clear_fault", 11, Command(CommandCode.CLEAR_FAULT)),
    ("ack", 12, Ack(2, 4321)),
    ("nack", 13, Nack(5, 77, NackReason.BAD_VALUE)),
)


def raw_frame(type_id: int, seq: int, payload: bytes, *,
              version: int = SPEC.protocol_version, crc: int | None = None) -> bytes:
    """Build a frame by hand (delimiters included), for damaged test vectors.

    The CRC is computed unless ``crc`` is given, so a vector can have a good CRC
    and a wrong type, length or value, or a wrong CRC and nothing else wrong.
    """
    body = struct.pack("<BBH", version, type_id, seq) + payload
    c = crc16_ccitt_false(body) if crc is None else crc
    return b"\x00" + cobs_encode(body + struct.pack("<H", c)) + b"\x00"


def canonical(event: Frame | BadFrame) -> str:
    """Return the one-line text form of a decoded frame (the C side prints the same).

    Examples
    --------
    >>> from firmware_link.codec import Frame
    >>> canonical(Frame(6, 3, Ack(2, 9)))
    'FRAME ack seq=3 acked_type=2 acked_seq=9'
    """
    if isinstance(event, BadFrame):
        return f"BAD {event.reason}"
    msg = event.message
    mspec = SPEC.message(type(msg).NAME)
    parts = [f"FRAME {mspec.name} seq={event.seq}"]
    for f in mspec.fields:
        if mspec.array and f.name == mspec.array.count_field:
            value = len(getattr(msg, mspec.array.name))
        else:
            value = getattr(msg, f.name)
        parts.append(f"{f.name}={int(value)}")
    if mspec.array:
        records = getattr(msg, mspec.array.name)
        parts.append(f"{mspec.array.name}=" + ";".join(",".join(str(int(v)) for v in r)
                                                       for r in records))
    return " ".join(parts)


def decode_events(stream: bytes) -> list[str]:
    """Decode a stream with a fresh Python decoder; return canonical lines + totals."""
    d = Decoder()
    lines = [canonical(e) for e in d.feed(stream)]
    lines.append(f"END frames={d.frames} bad={d.bad_frames}")
    return lines


def write_vectors(path: Path, rows: Iterable[tuple[str, bytes]]) -> None:
    """Write ``(name, stream)`` rows as a vector file."""
    lines = ["# tomato-edge link test vectors: <name> <hex stream>"]
    for name, stream in rows:
        if not name.isidentifier():
            raise ValueError(f"vector name {name!r} must be an identifier")
        lines.append(f"{name} {stream.hex()}")
    Path(path).write_text("\n".join(lines) + "\n", encoding="ascii")


def read_vectors(text: str) -> list[tuple[str, bytes]]:
    """Parse a vector file's text into ``(name, stream)`` rows."""
    rows = []
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, _, hexdata = line.partition(" ")
        rows.append((name, bytes.fromhex(hexdata.strip())))
    return rows


def sample_rows() -> list[tuple[str, bytes]]:
    """The :data:`SAMPLE_MESSAGES`, each encoded as one stream."""
    return [(name, encode(msg, seq)) for name, seq, msg in SAMPLE_MESSAGES]


def main(argv: list[str] | None = None) -> int:
    """Print the sample vectors (``python -m firmware_link.vectors [-o FILE]``)."""
    parser = argparse.ArgumentParser(prog="python -m firmware_link.vectors",
                                     description="Write the link's sample test vectors.")
    parser.add_argument("-o", "--output", type=Path, help="file to write (default stdout)")
    args = parser.parse_args(argv)
    if args.output:
        write_vectors(args.output, sample_rows())
    else:
        for name, stream in sample_rows():
            sys.stdout.write(f"{name} {stream.hex()}\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""The C reference, built with gcc -std=c99 -Wall -Wextra -Werror and sanitizers,
cross-checked against the Python codec both ways."""

from __future__ import annotations

import random

from firmware_link.codec import SPEC, Decoder, Frame, encode
from firmware_link.messages import (
    Ack,
    Command,
    CommandCode,
    FaultBits,
    Heartbeat,
    Hello,
    Nack,
    NackReason,
    Role,
    State,
    Status,
    TargetFlags,
    TargetRecord,
    Targets,
)
from firmware_link.vectors import canonical, decode_events, sample_rows, write_vectors


def _by_name(output: str) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for line in output.splitlines():
        name, _, rest = line.partition(" ")
        out.setdefault(name, []).append(rest)
    return out


def test_c_decodes_python_vectors_and_reencodes_them_byte_for_byte(c_tools, tmp_path) -> None:
    rows = sample_rows()
    path = tmp_path / "vectors.txt"
    write_vectors(path, rows)
    c = _by_name(c_tools.run_vectors("decode", stdin=path.read_text()))
    for name, stream in rows:
        lines = c[name]
        assert [ln for ln in lines if not ln.startswith("REENC")] == decode_events(stream), name
        (reenc,) = [ln.split(" ", 1)[1] for ln in lines if ln.startswith("REENC")]
        assert bytes.fromhex(reenc) == stream, f"{name}: C encoder differs from Python"


EXPECTED_FROM_C = {
    "c_hello": (0, Hello(SPEC.protocol_version, Role.CONTROLLER, 0x0102, SPEC.schema_hash)),
    "c_targets": (1, Targets(0xA5A5A5A5, 0x0123456789ABCDEF, (
        TargetRecord(-1, 2**31 - 1, -(2**31), 1000, 0xFFFF, 2**32 - 1, 255),
        TargetRecord(100, -200, 300, 0, 0, 42, 8),
        TargetRecord(5, 6, 7, 8, TargetFlags.DEPTH_SECONDARY, 0, 0),
    ))),
    "c_targets_empty": (2, Targets(99, 0, ())),
    "c_status": (3, Status(State.PAUSED, FaultBits.CAMERA | FaultBits.WATCHDOG, 1500, 70000, 3)),
    "c_heartbeat": (0xFFFF, Heartbeat(65535, 123456789)),
    "c_command": (5, Command(CommandCode.REQUEST_TARGETS)),
    "c_ack": (6, Ack(2, 1)),
    "c_nack": (7, Nack(0x42, 9, NackReason.UNKNOWN_TYPE)),
}


def test_python_decodes_what_c_encodes(c_tools) -> None:
    out = c_tools.run_vectors("emit").splitlines()
    assert out[-1] == "REFUSALS ok", "the C encoder sent something it should have refused"
    emitted = dict(line.split(" ", 1) for line in out[:-1])
    assert set(emitted) == set(EXPECTED_FROM_C)
    for name, (seq, message) in EXPECTED_FROM_C.items():
        wire = bytes.fromhex(emitted[name])
        (frame,) = Decoder().feed(wire)
        assert isinstance(frame, Frame), name
        assert (frame.seq, frame.message) == (seq, message), name
        assert wire == encode(message, seq), name


def test_c_and_python_parsers_agree_on_random_streams(c_tools, tmp_path) -> None:
    # One subprocess for many streams: random garbage mixed with good frames and
    # their mangled copies, the kind of line a loose connector produces.
    rng = random.Random(20240611)
    good = [stream for _, stream in sample_rows()]
    rows = []
    for i in range(300):
        parts = []
        for _ in range(rng.randint(1, 6)):
            kind = rng.random()
            if kind < 0.3:
                parts.append(rng.choice(good))
            elif kind < 0.6:
                frame = bytearray(rng.choice(good))
                for _ in range(rng.randint(1, 3)):
                    frame[rng.randrange(len(frame))] = rng.randrange(256)
                parts.append(bytes(frame))
            elif kind < 0.8:
                parts.append(rng.choice(good)[: rng.randint(1, 40)])
            else:
                parts.append(bytes(rng.randrange(256) for _ in range(rng.randint(1, 300))))
        rows.append((f"r{i}", b"".join(parts)))
    path = tmp_path / "random.txt"
    write_vectors(path, rows)
    c = _by_name(c_tools.run_vectors("decode", stdin=path.read_text()))
    for name, stream in rows:
        assert [ln for ln in c[name] if not ln.startswith("REENC")] == decode_events(stream), name


def test_canonical_form_names_every_field() -> None:
    text = canonical(Frame(2, 1, Targets(3, 4, (TargetRecord(-5, 6, 7, 8, 9, 10, 11),))))
    assert text == ("FRAME targets seq=1 frame_seq=3 t_capture_us=4 count=1 "
                    "targets=-5,6,7,8,9,10,11")

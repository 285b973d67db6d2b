"""The measurement behind the README's CRC-16 and plausibility-gate figures."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from firmware_link.gate_odds import ENVELOPE_TENTH_MM, gate_verdict, main, measure_gate
from firmware_link.messages import TargetRecord, Targets

C_MAIN = Path(__file__).resolve().parents[2] / "firmware_link" / "c" / "tl_example_main.c"
LAST = Targets(1000, 5_000_000, (TargetRecord(0, 0, 5000, 900, 0),))


def _t(frame_seq: int, t_us: int, x: int = 0, z: int = 5000) -> Targets:
    return Targets(frame_seq, t_us, (TargetRecord(x, 0, z, 900, 0),))


@pytest.mark.parametrize(
    ("msg", "taken"),
    [
        (_t(1001, 5_033_333), True),  # the next frame
        (_t(1001, 5_033_333, x=ENVELOPE_TENTH_MM), True),  # on the envelope's edge
        (_t(1001, 5_033_333, x=ENVELOPE_TENTH_MM + 1), False),  # just past it
        (_t(1001, 5_033_333, z=-ENVELOPE_TENTH_MM - 1), False),  # below it
        (_t(1000, 5_033_333), False),  # frame_seq repeated
        (_t(999, 5_033_333), False),  # frame_seq went back
        (_t(1001, 5_000_000), False),  # capture time did not move
        (_t(1000 + (1 << 31), 5_033_333), False),  # half the u32 away: behind, by serial rules
    ],
)
def test_the_gate_model_decides_as_the_c_gate(msg: Targets, taken: bool) -> None:
    assert gate_verdict(msg, LAST) is taken


def test_the_gate_model_wraps_frame_seq() -> None:
    assert gate_verdict(_t(3, 2), _t(0xFFFFFFFE, 1))


def test_the_model_uses_the_c_envelope() -> None:
    text = C_MAIN.read_text(encoding="utf-8")
    values = {name: int(v) for name, v in re.findall(
        r"#define (TL_ENV_\w+) \(?(-?\d+)\)?", text)}
    assert values == {"TL_ENV_XY_MAX_TENTH_MM": ENVELOPE_TENTH_MM,
                      "TL_ENV_Z_MIN_TENTH_MM": -ENVELOPE_TENTH_MM,
                      "TL_ENV_Z_MAX_TENTH_MM": ENVELOPE_TENTH_MM}


def test_every_sample_gets_one_verdict_and_the_gate_refuses_some(capsys) -> None:
    assert main(["--gate-samples", "400", "--wire-frames", "50"]) == 0
    out = json.loads(capsys.readouterr().out)
    verdicts = ("decoder_refused", "not_targets", "taken_as_resend", "gate_refused",
                "only_wire_seq_changed", "gate_passed")
    assert sum(out[f"gate_{v}"] for v in verdicts) == 400
    assert out["gate_gate_refused"] > 0 and out["gate_decoder_refused"] > 0
    assert out["wire_frames"] == 50
    assert measure_gate(50, seed=3) == measure_gate(50, seed=3)  # reproducible

"""Hypothesis fuzzing of the decoder: it never raises, and it always resynchronises."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from firmware_link.codec import BadFrame, Decoder, Frame, encode
from firmware_link.messages import (
    Command,
    CommandCode,
    State,
    Status,
    TargetRecord,
    Targets,
)

# The machine is shared; a few hundred examples cover the shapes that matter.
FUZZ = settings(max_examples=150, deadline=None,
                suppress_health_check=[HealthCheck.too_slow])

target_records = st.builds(
    TargetRecord,
    st.integers(-(2**31), 2**31 - 1),
    st.integers(-(2**31), 2**31 - 1),
    st.integers(-(2**31), 2**31 - 1),
    st.integers(0, 1000),
    st.integers(0, 0xFFFF),
    st.integers(0, 2**32 - 1),
    st.integers(0, 0xFF),
)
targets_messages = st.builds(
    Targets,
    st.integers(0, 2**32 - 1),
    st.integers(0, 2**64 - 1),
    st.lists(target_records, max_size=8).map(tuple),
)
good_messages = st.one_of(
    targets_messages,
    st.builds(Command, st.sampled_from(list(CommandCode))),
    st.builds(Status, st.sampled_from(list(State)), st.integers(0, 2**32 - 1),
              st.integers(0, 0xFFFF), st.integers(0, 2**32 - 1), st.integers(0, 0xFFFF)),
)
# Garbage biased towards what breaks framing: zeros, code bytes, long runs.
garbage = st.lists(
    st.one_of(st.binary(max_size=40), st.just(b"\x00"), st.just(b"\xff" * 300),
              st.sampled_from([b"\x01", b"\x02\x01", b"\xfe"])),
    max_size=8,
).map(b"".join)


def _chunks(data: bytes, cuts: list[int]) -> list[bytes]:
    points = sorted({c % (len(data) + 1) for c in cuts})
    edges = [0, *points, len(data)]
    return [data[a:b] for a, b in zip(edges, edges[1:], strict=False)]


@FUZZ
@given(data=st.binary(max_size=2000), cuts=st.lists(st.integers(0, 2000), max_size=12))
def test_decoder_never_raises_and_counts_consistently(data: bytes, cuts: list[int]) -> None:
    d = Decoder()
    events = [e for chunk in _chunks(data, cuts) for e in d.feed(chunk)]
    assert all(isinstance(e, (Frame, BadFrame)) for e in events)
    assert d.frames + d.bad_frames == len(events)
    assert d.bad_frames == sum(isinstance(e, BadFrame) for e in events)
    assert d.pending <= d.max_block


@FUZZ
@given(junk=garbage, message=good_messages, seq=st.integers(0, 0xFFFF),
       cuts=st.lists(st.integers(0, 3000), max_size=8))
def test_decoder_resynchronises_to_the_next_good_frame(junk: bytes, message: object, seq: int,
                                                       cuts: list[int]) -> None:
    stream = junk + encode(message, seq)  # type: ignore[arg-type]
    d = Decoder()
    events = [e for chunk in _chunks(stream, cuts) for e in d.feed(chunk)]
    assert events, "the good frame must come out"
    last = events[-1]
    assert isinstance(last, Frame)
    assert (last.seq, last.message) == (seq, message)


@FUZZ
@given(messages=st.lists(st.tuples(good_messages, st.integers(0, 0xFFFF)), min_size=1,
                         max_size=6),
       cuts=st.lists(st.integers(0, 1000), max_size=10))
def test_slicing_never_changes_what_is_decoded(messages: list[tuple[object, int]],
                                              cuts: list[int]) -> None:
    stream = b"".join(encode(m, s) for m, s in messages)  # type: ignore[arg-type]
    whole = Decoder().feed(stream)
    d = Decoder()
    sliced = [e for chunk in _chunks(stream, cuts) for e in d.feed(chunk)]
    assert sliced == whole
    assert [(f.message, f.seq) for f in whole] == messages

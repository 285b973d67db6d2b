"""FramedLink over a real socat pty pair, against a controller written in Python."""

from __future__ import annotations

import logging
import math
import struct
import time

import pytest

from firmware_link.codec import SPEC, encode
from firmware_link.errors import LinkClosedError, TargetValueError
from firmware_link.framed_link import FramedLink
from firmware_link.messages import (
    Ack,
    Command,
    CommandCode,
    Hello,
    Nack,
    NackReason,
    Role,
    State,
    Status,
    TargetRecord,
    Targets,
)
from firmware_link.vectors import raw_frame


def _targets(frame: object) -> Targets:
    return frame.message  # type: ignore[attr-defined,no-any-return]


def is_targets(seq: int | None = None):
    def pred(f) -> bool:
        return isinstance(f.message, Targets) and (seq is None or f.message.frame_seq == seq)
    return pred


@pytest.fixture
def link_and_controller(pty_pair, make_controller, framed_config, request):
    """A started FramedLink on ``a`` and an answering controller on ``b``, link up."""
    overrides = getattr(request, "param", {})
    ctrl_kwargs = overrides.pop("controller", {})
    controller = make_controller(pty_pair.b, **ctrl_kwargs)
    link = FramedLink(framed_config(pty_pair.a, **overrides))
    link.start()
    try:
        yield link, controller
    finally:
        link.close()


def test_handshake_then_targets_arrive_converted_and_acked(link_and_controller, wait_until) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    hello = ctrl.wait_for(lambda f: isinstance(f.message, Hello))
    assert (hello.message.schema_hash, hello.message.device_id) == (SPEC.schema_hash, 1)
    assert link.peer_hello.device_id == 9
    link.publish(41, 1_700_000_123, [(123.45, -67.8, 612.0, 0.93, 1, 12, 4), (0, 0, 0, 0.5)])
    frame = ctrl.wait_for(is_targets(41))
    assert _targets(frame) == Targets(41, 1_700_000_123, (
        TargetRecord(1234, -678, 6120, 930, 1, 12, 4), TargetRecord(0, 0, 0, 500, 0, 0, 1)))
    wait_until(lambda: link.counters().targets_acked == 1, what="ACK counted")
    c = link.counters()
    assert (c.targets_sent, c.targets_retried, c.bad_frames, c.reconnects) == (1, 0, 0, 0)
    assert c.frames_received > 0 and c.heartbeats_sent > 0


def test_status_is_the_heartbeat_and_changes_go_out_at_once(link_and_controller) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    mark = ctrl.mark()
    link.set_status("degraded", 0x4, 14.5, 70.25)
    st = ctrl.wait_for(lambda f: isinstance(f.message, Status)
                       and f.message.state == State.DEGRADED, start=mark, timeout=1.0)
    assert (st.message.fault_bits, st.message.fps_centi, st.message.latency_us) == (4, 1450, 70250)
    beats = [f.message.heartbeat for f in ctrl.of_type(Status)]
    assert beats == sorted(beats) and len(set(beats)) == len(beats)


@pytest.mark.parametrize("link_and_controller",
                         [{"targets_policy": "fire_and_forget", "controller": {"ack_targets": False}}],
                         indirect=True)
def test_fire_and_forget_sends_once(link_and_controller) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    link.publish(1, 10, [(1, 2, 3, 0.5)])
    ctrl.wait_for(is_targets(1))
    time.sleep(0.3)  # six retry timeouts: an acked link would have resent by now
    assert len(ctrl.of_type(Targets)) == 1
    c = link.counters()
    assert (c.targets_sent, c.targets_retried, c.targets_given_up) == (1, 0, 0)


@pytest.mark.parametrize("link_and_controller", [{"controller": {"ack_targets": False}}],
                         indirect=True)
def test_unacked_targets_are_resent_same_bytes_then_given_up(link_and_controller, caplog, wait_until) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    with caplog.at_level(logging.ERROR, logger="firmware_link"):
        link.publish(5, 50, [(1, 2, 3, 0.5)])
        wait_until(lambda: link.counters().targets_given_up == 1, what="give-up")
    copies = ctrl.of_type(Targets)
    assert len(copies) == 3  # first send + retry_count (2) resends
    assert len({f.seq for f in copies}) == 1 and len({f.block for f in copies}) == 1
    assert link.counters().targets_retried == 2
    # The link error carries the frame ring: the TARGETS bytes are in the log.
    assert "not acked after 3 tries" in caplog.text
    assert "TARGETS seq=" in caplog.text and "last " in caplog.text


def test_retry_stops_at_the_late_ack(link_and_controller, wait_until) -> None:
    link, ctrl = link_and_controller
    seen = []

    def ack_second_copy(frame) -> bool:
        seen.append(frame.seq)
        return len(seen) == 2

    ctrl.ack_targets = ack_second_copy
    assert link.wait_up(3.0)
    link.publish(6, 60, [(1, 2, 3, 0.5)])
    wait_until(lambda: link.counters().targets_acked == 1, what="ACK of the resend")
    time.sleep(0.2)
    c = link.counters()
    assert (c.targets_retried, c.targets_given_up) == (1, 0)
    assert len(ctrl.of_type(Targets)) == 2 and len(set(seen)) == 1


def test_nack_is_final_but_busy_is_retried(link_and_controller, wait_until) -> None:
    link, ctrl = link_and_controller
    ctrl.ack_targets = False
    assert link.wait_up(3.0)
    link.publish(7, 70, [(1, 2, 3, 0.5)])
    first = ctrl.wait_for(is_targets(7))
    ctrl.send(Nack(2, first.seq, NackReason.BAD_VALUE))
    wait_until(lambda: link.counters().targets_nacked == 1, what="NACK counted")
    time.sleep(0.2)
    assert len(ctrl.of_type(Targets)) == 1  # refused: not resent

    link.publish(8, 80, [(1, 2, 3, 0.5)])
    busy = ctrl.wait_for(is_targets(8))
    ctrl.send(Nack(2, busy.seq, NackReason.BUSY))
    wait_until(lambda: len([f for f in ctrl.of_type(Targets) if f.message.frame_seq == 8]) >= 2,
               what="resend after BUSY")


def test_newest_wins_when_the_queue_is_full(link_and_controller) -> None:
    link, ctrl = link_and_controller  # queue_depth 2
    ctrl.ack_targets = False
    assert link.wait_up(3.0)
    link.publish(1, 1, [(1, 1, 1, 0.5)])
    first = ctrl.wait_for(is_targets(1))  # in flight, waiting for its ACK
    for seq in (2, 3, 4, 5):
        link.publish(seq, seq, [(seq, seq, seq, 0.5)])
    assert link.counters().targets_dropped_overflow == 2  # 2 and 3 made way for 4 and 5
    ctrl.ack_targets = True
    ctrl.send(Ack(2, first.seq))
    ctrl.wait_for(is_targets(5))
    sent = [f.message.frame_seq for f in ctrl.of_type(Targets)]
    assert sorted(set(sent)) == [1, 4, 5]


def test_clear_and_fault_empty_the_controller(link_and_controller) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    link.publish(11, 1, [(1, 2, 3, 0.5)])
    ctrl.wait_for(is_targets(11))
    link.clear()
    empty = ctrl.wait_for(lambda f: isinstance(f.message, Targets) and not f.message.targets)
    assert empty.message.frame_seq == 11
    mark = ctrl.mark()
    link.set_status(State.FAULT, 0x1, 0.0, 0.0)
    ctrl.wait_for(lambda f: isinstance(f.message, Status) and f.message.state == State.FAULT,
                  start=mark)
    ctrl.wait_for(lambda f: isinstance(f.message, Targets) and not f.message.targets, start=mark)
    link.publish(12, 2, [(1, 2, 3, 0.5)])  # made during the fault: never sent
    time.sleep(0.2)
    assert not [f for f in ctrl.of_type(Targets) if f.message.frame_seq == 12]
    assert link.counters().targets_dropped_fault == 1
    link.set_status(State.RUNNING, 0, 30.0, 40.0)
    link.publish(13, 3, [(1, 2, 3, 0.5)])
    ctrl.wait_for(is_targets(13))
    assert link.counters().clears_sent == 2


def test_commands_are_acked_and_delivered(link_and_controller) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    seq = ctrl.send(Command(CommandCode.PAUSE))
    ack = ctrl.wait_for(lambda f: isinstance(f.message, Ack) and f.message.acked_seq == seq)
    assert ack.message.acked_type == 5
    event = link.get_command(timeout=2.0)
    assert event is not None and (event.command, event.source, event.seq) == (
        CommandCode.PAUSE, "framed", seq)
    assert link.get_command(timeout=0) is None
    assert link.counters().commands_received == 1


def test_command_callback_runs_in_the_link_thread(pty_pair, make_controller, wait_until, framed_config) -> None:
    got = []
    ctrl = make_controller(pty_pair.b)
    link = FramedLink(framed_config(pty_pair.a), on_command=got.append)
    link.start()
    try:
        assert link.wait_up(3.0)
        ctrl.send(Command(CommandCode.CLEAR_FAULT))
        ctrl.send(Command(CommandCode.RESUME))
        wait_until(lambda: len(got) == 2, what="two callbacks")
        assert [e.command for e in got] == [CommandCode.CLEAR_FAULT, CommandCode.RESUME]
        assert link.get_command(timeout=0) is None  # the callback took them
    finally:
        link.close()


def test_bad_frames_are_counted_nacked_and_survived(link_and_controller) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    mark = ctrl.mark()
    ctrl.send_raw(b"\x13\x37\x42\x99")  # garbage: no reply possible
    ctrl.send_raw(raw_frame(0x42, 0x777, b"\x01\x02"))  # CRC good, unknown type
    ctrl.send_raw(raw_frame(5, 0x778, b"\x09"))  # CRC good, unknown command
    seq = ctrl.send(Command(CommandCode.PAUSE))  # and a good one right after
    ctrl.wait_for(lambda f: isinstance(f.message, Ack) and f.message.acked_seq == seq, start=mark)
    nacks = {(f.message.nacked_seq, f.message.reason) for f in ctrl.of_type(Nack)}
    assert nacks >= {(0x777, NackReason.UNKNOWN_TYPE), (0x778, NackReason.BAD_VALUE)}
    c = link.counters()
    assert c.bad_frames == 3 and link.is_up
    assert link.get_command(timeout=1.0).command == CommandCode.PAUSE


def test_schema_mismatch_blocks_targets(pty_pair, make_controller, caplog, framed_config) -> None:
    ctrl = make_controller(pty_pair.b, schema_hash=SPEC.schema_hash ^ 0x1)
    link = FramedLink(framed_config(pty_pair.a))
    with caplog.at_level(logging.ERROR, logger="firmware_link"):
        link.start()
        try:
            ctrl.wait_for(lambda f: isinstance(f.message, Nack)
                          and f.message.reason == NackReason.SCHEMA_MISMATCH)
            link.publish(1, 1, [(1, 2, 3, 0.5)])
            time.sleep(0.2)
            assert not link.is_up and not ctrl.of_type(Targets)
            assert link.counters().hello_mismatches >= 1
            seq = ctrl.send(Command(CommandCode.PAUSE))  # a mismatched peer is not obeyed
            ctrl.wait_for(lambda f: isinstance(f.message, Nack) and f.message.nacked_seq == seq)
            assert link.get_command(timeout=0.1) is None
        finally:
            link.close()
    assert "schema" in caplog.text and f"{SPEC.schema_hash:#010x}" in caplog.text
    assert caplog.text.count("no targets will be sent") == 1  # logged once, not per HELLO


#: What firmware built from protocol 1 carries in its HELLO (test_fl_spec rebuilds it).
V1_SCHEMA_HASH = 0x9FEC3AC4


def test_protocol_1_firmware_is_refused_at_hello(pty_pair, make_controller, caplog,
                                                 framed_config) -> None:
    # Protocol 1 firmware sends its HELLO in a version 1 frame. HELLO keeps its layout
    # in every version, so the appliance reads it, names the old schema and refuses it,
    # rather than dropping it as a bad frame and leaving the operator to guess.
    ctrl = make_controller(pty_pair.b, answer_hello=False)
    ctrl.heartbeats.clear()  # its HEARTBEATs, version 1 too, would be refused as such

    def old_hello(seq: int) -> bytes:
        payload = struct.pack("<BBHI", 1, Role.CONTROLLER, 9, V1_SCHEMA_HASH)
        return raw_frame(SPEC.message("hello").type_id, seq, payload, version=1)

    link = FramedLink(framed_config(pty_pair.a))
    with caplog.at_level(logging.ERROR, logger="firmware_link"):
        link.start()
        try:
            for seq in (40, 41):  # old firmware answers every appliance HELLO
                ctrl.wait_for(lambda f: isinstance(f.message, Hello), start=ctrl.mark())
                mark = ctrl.mark()
                ctrl.send_raw(old_hello(seq))
                nack = ctrl.wait_for(lambda f: isinstance(f.message, Nack), start=mark).message
                assert (nack.nacked_type, nack.nacked_seq, nack.reason) == (
                    SPEC.message("hello").type_id, seq, NackReason.SCHEMA_MISMATCH)
                link.publish(seq, seq, [(1.0, 2.0, 3.0, 0.5, 0, 7, 3)])
            time.sleep(0.2)
            assert not link.is_up and not ctrl.of_type(Targets)
            c = link.counters()
            assert c.hello_mismatches == 2 and c.bad_frames == 0  # read, not refused as noise
        finally:
            link.close()
    assert f"protocol 1 schema {V1_SCHEMA_HASH:#010x}" in caplog.text
    assert f"we speak {SPEC.protocol_version} schema {SPEC.schema_hash:#010x}" in caplog.text


def test_link_down_drops_stale_targets_and_comes_back(link_and_controller, caplog, wait_until) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    ctrl.heartbeats.clear()
    ctrl.answer_hello = False  # the controller hangs
    with caplog.at_level(logging.ERROR, logger="firmware_link"):
        wait_until(lambda: not link.is_up, what="link down")
    assert link.counters().link_downs == 1
    assert "link down" in caplog.text and "HELLO seq=" in caplog.text  # ring dumped
    link.publish(21, 1, [(1, 2, 3, 0.5)])  # published while down: stale by the time it is up
    time.sleep(0.1)
    ctrl.heartbeats.set()
    ctrl.answer_hello = True
    assert link.wait_up(3.0)
    link.publish(22, 2, [(4, 5, 6, 0.5)])
    ctrl.wait_for(is_targets(22))
    assert [f.message.frame_seq for f in ctrl.of_type(Targets)] == [22]
    assert link.counters().targets_dropped_stale >= 1


def test_reconnects_after_the_port_vanishes_and_sends_nothing_stale(make_pty_pair, make_controller,
                                                                   tmp_path, caplog, wait_until, framed_config) -> None:
    links = (tmp_path / "tty-appliance", tmp_path / "tty-controller")
    pair = make_pty_pair(links)
    ctrl = make_controller(pair.b)
    link = FramedLink(framed_config(pair.a))
    link.start()
    try:
        assert link.wait_up(3.0)
        link.publish(31, 1, [(1, 2, 3, 0.5)])
        ctrl.wait_for(is_targets(31))
        with caplog.at_level(logging.ERROR, logger="firmware_link"):
            pair.close()  # the USB adapter is unplugged: both ptys vanish
            wait_until(lambda: not link.is_up, what="port loss noticed")
        assert "failed" in caplog.text
        link.publish(32, 2, [(1, 2, 3, 0.5)])  # made while unplugged
        ctrl.close()
        time.sleep(0.15)  # a few failed reopen attempts, with backoff
        pair2 = make_pty_pair(links)  # plugged back in, same paths
        ctrl2 = make_controller(pair2.b)
        assert link.wait_up(5.0)
        link.publish(33, 3, [(1, 2, 3, 0.5)])
        ctrl2.wait_for(is_targets(33))
        assert [f.message.frame_seq for f in ctrl2.of_type(Targets)] == [33]
        assert link.counters().reconnects == 1
    finally:
        link.close()


def test_port_missing_at_start_is_retried(tmp_path, make_pty_pair, make_controller, framed_config) -> None:
    links = (tmp_path / "a", tmp_path / "b")
    link = FramedLink(framed_config(str(links[0])))
    link.start()
    try:
        time.sleep(0.15)  # the port is not there yet: retried with backoff, no crash
        assert not link.is_up
        pair = make_pty_pair(links)
        make_controller(pair.b)
        assert link.wait_up(5.0)
        assert link.counters().reconnects == 0  # the first open is not a reconnect
    finally:
        link.close()


def test_publish_refuses_bad_values_and_use_after_close(pty_pair, framed_config) -> None:
    link = FramedLink(framed_config(pty_pair.a))
    link.start()
    with pytest.raises(TargetValueError, match="not finite"):
        link.publish(1, 1, [(math.nan, 0, 0, 0.5)])
    with pytest.raises(TargetValueError, match="int32"):
        link.publish(1, 1, [(0, 0, 3e8, 0.5)])
    assert link.counters().targets_published == 0
    link.close()
    link.close()  # idempotent
    with pytest.raises(LinkClosedError):
        link.publish(1, 1, [])


def test_controller_restart_drops_inflight(link_and_controller) -> None:
    link, ctrl = link_and_controller
    ctrl.ack_targets = False
    assert link.wait_up(3.0)
    link.publish(41, 1, [(1, 2, 3, 0.5)])
    ctrl.wait_for(is_targets(41))
    time.sleep(0.4)  # longer than link_down_timeout since our HELLO: a fresh HELLO is a restart
    mark = ctrl.mark()
    ctrl.send(Hello(SPEC.protocol_version, 2, 9, SPEC.schema_hash))
    ctrl.wait_for(lambda f: isinstance(f.message, Hello), start=mark)
    time.sleep(0.2)
    assert not [f for f in ctrl.frames[mark:] if isinstance(f.message, Targets)]
    assert link.is_up


def test_wire_bytes_are_what_the_codec_makes(link_and_controller) -> None:
    link, ctrl = link_and_controller
    assert link.wait_up(3.0)
    link.publish(51, 5, [(1, 2, 3, 0.5)])
    frame = ctrl.wait_for(is_targets(51))
    assert b"\x00" + frame.block + b"\x00" == encode(frame.message, frame.seq)


def test_a_clear_is_acked_and_retried_like_targets(link_and_controller, wait_until) -> None:
    link, ctrl = link_and_controller
    ctrl.ack_targets = False
    assert link.wait_up(3.0)
    link.clear()
    wait_until(lambda: link.counters().targets_given_up == 1, what="clear given up")
    empties = [f for f in ctrl.of_type(Targets) if not f.message.targets]
    assert len(empties) == 3 and len({f.seq for f in empties}) == 1  # sent + 2 resends
    ctrl.ack_targets = True
    link.clear()
    wait_until(lambda: link.counters().targets_acked == 1, what="clear acked")

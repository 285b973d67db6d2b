"""ModbusLink under faults and hostile input, over a real pty pair.

The PLC is either a real pymodbus client or raw bytes written to the line, for
what a client will not send: several frames in one write (as a USB RS-485 adapter
delivers them), out-of-range quantities, function codes outside the map,
malformed lengths.
"""

from __future__ import annotations

import struct
import time

import pytest
import serial
from pymodbus.client import ModbusSerialClient

from firmware_link.messages import CommandCode
from firmware_link.modbus_link import ModbusLink
from firmware_link.modbus_map import COMMAND_ADDRESS, MAP_SIZE, MAP_VERSION, decode_block
from firmware_link.modbus_rtu import rtu_frame

UNIT = 5  # the unit id of the conftest's modbus_config
OURS = rtu_frame(UNIT, b"\x03\x00\x0d\x00\x01")  # read map_version
OUR_REPLY = rtu_frame(UNIT, b"\x03\x02" + struct.pack(">H", MAP_VERSION))



@pytest.fixture
def line(pty_pair):
    with serial.Serial(pty_pair.b, timeout=0.3) as ser:
        yield ser



def _exchange(line: serial.Serial, data: bytes, expect: int) -> bytes:
    """Write ``data`` in one write after a silence; read up to ``expect`` bytes."""
    time.sleep(0.05)  # more than the RTU gap: whatever came before has ended
    line.reset_input_buffer()
    line.write(data)
    return line.read(expect)


def _nothing_more(line: serial.Serial) -> bool:
    """True if no byte follows within 0.1 s (no extra reply, no extra byte)."""
    line.timeout = 0.1
    return line.read(1) == b""


@pytest.mark.parametrize(
    ("before", "after", "replies"),
    [
        # another slave's request, then ours, in one read
        (rtu_frame(UNIT + 1, b"\x03\x00\x00\x00\x02"), b"", 1),
        # another slave's reply (byte-count length), then ours
        (rtu_frame(UNIT + 1, b"\x03\x04\x00\x01\x00\x02"), b"", 1),
        # another slave's exception reply, then ours
        (rtu_frame(UNIT + 1, b"\x83\x02"), b"", 1),
        # another slave's FC16 write (byte count at offset 6), then ours
        (rtu_frame(UNIT + 1, b"\x10\x00\x0b\x00\x01\x02\x00\x01"), b"", 1),
        # a vendor function code the length table does not know, then ours
        (rtu_frame(UNIT + 1, b"\x41\x01\x02\x03"), b"", 1),
        # two of our own requests in one read: two replies
        (OURS, b"", 2),
        # line noise, then ours
        (b"\xff\x13\x37", b"", 1),
        # ours, then another slave's request behind it
        (b"", rtu_frame(UNIT + 1, b"\x03\x00\x00\x00\x02"), 1),
    ],
    ids=["foreign-request", "foreign-reply", "foreign-exception", "foreign-fc16",
         "foreign-vendor-fc", "two-of-ours", "noise-first", "foreign-after"],
)
def test_every_frame_in_one_read_is_handled(server, line, before: bytes, after: bytes,
                                            replies: int) -> None:
    for _ in range(5):
        got = _exchange(line, before + OURS + after, 7 * replies)
        assert got == OUR_REPLY * replies
    assert _nothing_more(line)


def test_a_reply_split_across_reads_is_still_a_frame(server, line) -> None:
    foreign_reply = rtu_frame(UNIT + 1, b"\x03\x04\x00\x01\x00\x02")
    time.sleep(0.05)
    line.write(foreign_reply[:4])
    time.sleep(0.005)  # within the gap: the same frame goes on
    line.write(foreign_reply[4:] + OURS)
    assert line.read(7) == OUR_REPLY and _nothing_more(line)


@pytest.mark.parametrize(
    "request_bytes",
    [
        OURS + b"\x00",  # one stray byte after the CRC, no silence between
        rtu_frame(UNIT, b"\x03\x00\x0d\x00\x01\x00"),  # one data byte too many, CRC good
        rtu_frame(UNIT, b"\x03\x00\x0d\x00"),  # one data byte too few, CRC good
        rtu_frame(UNIT, b"\x06\x00\x0b\x00\x01\x00"),  # FC06 one byte too long
        rtu_frame(UNIT, b"\x10\x00\x0b\x00\x01\x02\x00"),  # FC16 shorter than its byte count
        OURS[:-1] + bytes([OURS[-1] ^ 0x01]),  # a bad CRC
    ],
    ids=["trailing-byte", "long-fc03", "short-fc03", "long-fc06", "short-fc16", "bad-crc"],
)
def test_malformed_requests_get_no_reply_and_do_not_cost_the_next(server, line,
                                                                 request_bytes: bytes) -> None:
    assert _exchange(line, request_bytes, 5) == b""
    assert server.get_command(timeout=0) is None
    assert _exchange(line, OURS, 7) == OUR_REPLY and _nothing_more(line)
    assert server.counters().bad_frames >= 1


@pytest.mark.parametrize(
    ("pdu", "code"),
    [
        (b"\x03\x00\x00\x00\x00", 3),  # FC03, quantity 0
        (b"\x03\x00\x00\x00\x7e", 3),  # FC03, quantity 126
        (b"\x04\x00\x00\xff\xff", 3),  # FC04, quantity 65535
        (b"\x04\x00\x00\x00\x7e", 3),  # FC04, quantity 126
        (b"\x03" + MAP_SIZE.to_bytes(2, "big") + b"\x00\x01", 2),  # FC03, first register past the map
        (b"\x04" + (MAP_SIZE - 1).to_bytes(2, "big") + b"\x00\x02", 2),  # FC04, the last one and one past
        (b"\x10\x00\x0b\x00\x00\x00", 3),  # FC16, quantity 0
        (b"\x10\x00\x0b\x00\x01\x04\x00\x01\x00\x00", 3),  # FC16, byte count 4 for 1 register
        (b"\x06\x00\x0b\x00\x09", 3),  # FC06, an unknown command
        (b"\x06\x00\x01\x00\x01", 2),  # FC06, a read-only register
    ],
)
def test_bad_quantities_get_the_standard_exception(server, line, pdu: bytes, code: int) -> None:
    reply = _exchange(line, rtu_frame(UNIT, pdu), 5)
    assert reply == rtu_frame(UNIT, bytes([pdu[0] | 0x80, code])) and _nothing_more(line)
    assert server.counters().exceptions_sent == 1


def _request_for(fc: int) -> bytes:
    """A well-formed request PDU for function code ``fc``."""
    requests = {
        0x01: b"\x00\x00\x00\x01", 0x02: b"\x00\x00\x00\x01", 0x05: b"\x00\x00\xff\x00",
        0x07: b"", 0x08: b"\x00\x00\x12\x34", 0x0B: b"", 0x0C: b"",
        0x0F: b"\x00\x00\x00\x01\x01\x01", 0x11: b"", 0x14: b"\x07\x06\x00\x01\x00\x00\x00\x01",
        0x15: b"\x09\x06\x00\x01\x00\x00\x00\x01\x00\x00", 0x16: b"\x00\x0b\xff\xff\x00\x00",
        0x17: b"\x00\x00\x00\x01\x00\x0b\x00\x01\x02\x00\x01", 0x18: b"\x00\x00",
        0x2B: b"\x0e\x01\x00",
    }
    return bytes([fc]) + requests.get(fc, b"\x00\x01")


def test_every_function_code_outside_the_map_gets_exception_01(server, line) -> None:
    outside = [fc for fc in range(1, 0x80) if fc not in (3, 4, 6, 16)]
    wrong = {}
    for fc in outside:
        reply = _exchange(line, rtu_frame(UNIT, _request_for(fc)), 5)
        if reply != rtu_frame(UNIT, bytes([fc | 0x80, 1])):
            wrong[f"{fc:#04x}"] = reply.hex()
    assert wrong == {}
    assert _nothing_more(line)
    assert server.counters().exceptions_sent == len(outside)
    assert server.get_command(timeout=0) is None


@pytest.mark.parametrize(
    "call",
    [
        lambda plc: plc.read_coils(0, count=1, device_id=UNIT),
        lambda plc: plc.diag_query_data(b"\x12\x34", device_id=UNIT),  # FC08 echo
        lambda plc: plc.report_device_id(device_id=UNIT),  # FC11: no name given out
        lambda plc: plc.read_fifo_queue(address=0, device_id=UNIT),  # FC18
        lambda plc: plc.read_device_information(device_id=UNIT),  # FC2B
        lambda plc: plc.read_exception_status(device_id=UNIT),  # FC07
    ],
    ids=["fc01", "fc08", "fc11", "fc18", "fc2b", "fc07"],
)
def test_a_real_client_gets_exception_01_outside_the_map(server, plc, call) -> None:
    rr = call(plc)
    assert rr.isError() and rr.exception_code == 1, rr


@pytest.mark.parametrize("server", [{"command_queue_depth": 4}], indirect=True)
def test_commands_the_queue_cannot_take_are_refused_busy(server, plc) -> None:
    codes = [CommandCode.PAUSE, *[CommandCode.REQUEST_TARGETS] * 5]
    results = [plc.write_register(COMMAND_ADDRESS, int(c), device_id=UNIT) for c in codes]
    assert [r.isError() for r in results] == [False] * 4 + [True] * 2
    assert [r.exception_code for r in results[4:]] == [6, 6]  # server device busy
    regs = decode_block(server.registers())
    assert (regs["command_count"], regs["last_command"]) == (4, int(CommandCode.REQUEST_TARGETS))
    delivered = []
    while (event := server.get_command(timeout=0)) is not None:
        delivered.append(event.command)
    assert delivered == codes[:4]  # every confirmed command, the PAUSE first
    assert (server.counters().commands_received, server.counters().commands_refused) == (4, 2)
    assert server.counters().commands_dropped == 2  # the former name reads the same count
    assert not plc.write_register(COMMAND_ADDRESS, 2, device_id=UNIT).isError()  # room again


def _read(plc) -> dict[str, int]:
    rr = plc.read_holding_registers(0, count=MAP_SIZE, device_id=UNIT)
    assert not rr.isError(), rr
    return decode_block(rr.registers)


@pytest.mark.parametrize("server", [{"link_down_timeout_s": 0.3, "targets_max_age_s": 5.0}],
                         indirect=True)
def test_targets_published_before_polling_stopped_are_not_served(server, plc,
                                                                 wait_until) -> None:
    server.publish(111, 1, [(1.0, 2.0, 3.0, 0.5)])
    assert _read(plc)["target_count"] == 1
    wait_until(lambda: not server.is_up, what="link down")
    values = _read(plc)
    assert (values["target_count"], values["target_age_ms"], values["target0_x"]) == (0, 0xFFFF, 0)
    server.publish(112, 1, [(1.0, 2.0, 3.0, 0.5)])  # published after the loss: served
    assert _read(plc)["target_count"] == 1


@pytest.mark.parametrize("server", [{"link_down_timeout_s": 0.3, "targets_max_age_s": 5.0,
                                     "heartbeat_period_s": 0.15}], indirect=True)
def test_a_poll_after_a_long_silence_clears_first(server, plc) -> None:
    # The PLC comes back before any heartbeat noticed the silence.
    server.publish(121, 1, [(1.0, 2.0, 3.0, 0.5)])
    assert _read(plc)["target_count"] == 1
    server._heartbeat = lambda now: None  # noqa: SLF001 - no heartbeat notices it
    time.sleep(0.4)
    assert _read(plc)["target_count"] == 0
    assert server.counters().link_downs == 1


def test_targets_published_before_the_port_was_lost_are_not_served(make_pty_pair, tmp_path,
                                                                   modbus_config,
                                                                   wait_until) -> None:
    links = (tmp_path / "plc-a", tmp_path / "plc-b")
    pair = make_pty_pair(links)
    link = ModbusLink(modbus_config(str(links[0]), targets_max_age_s=5.0,
                                    reconnect_backoff_min_s=0.02, reconnect_backoff_max_s=0.1))
    link.start()
    try:
        assert link.wait_serving(5.0)
        link.publish(222, 1, [(1.0, 2.0, 3.0, 0.5)])
        pair.close()  # unplugged
        wait_until(lambda: not link.wait_serving(0), what="port loss noticed")
        assert not link.counters().port_open
        pair2 = make_pty_pair(links)
        assert link.wait_serving(5.0)
        client = ModbusSerialClient(pair2.b, timeout=0.5, retries=0)
        try:
            assert client.connect()
            values = _read(client)
        finally:
            client.close()
        assert (values["target_count"], values["target_age_ms"]) == (0, 0xFFFF)
        assert link.counters().port_open and link.counters().reconnects == 1
    finally:
        link.close()

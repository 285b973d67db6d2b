"""ModbusLink over a real socat pty pair, with a real pymodbus client as the PLC."""

from __future__ import annotations

import struct
import time

import pytest
import serial
from pymodbus.client import ModbusSerialClient
from pymodbus.exceptions import ModbusIOException
from pymodbus.framer import FramerRTU

from firmware_link.messages import CommandCode, State
from firmware_link.modbus_link import ModbusLink
from firmware_link.modbus_map import (
    COMMAND_ADDRESS,
    MAP_HASH,
    MAP_SIZE,
    MAP_VERSION,
    MAX_READ_REGISTERS,
    READS_FOR_MAP,
    REGISTER_MAP,
    decode_block,
)
from firmware_link.settings import LinkConfig

UNIT = 5


def read_map(plc, fc: int = 3) -> dict[str, int]:
    read = plc.read_holding_registers if fc == 3 else plc.read_input_registers
    rr = read(0, count=MAP_SIZE, device_id=UNIT)
    assert not rr.isError(), rr
    return decode_block(rr.registers)


def test_plc_reads_the_whole_map(server, plc) -> None:
    server.set_status(State.RUNNING, 0x24, 29.87, 41.27)
    server.publish(0x12345678, 99, [(-1.5, 250.0, 612.34, 0.93, 1, 0x00ABCDEF, 6),
                                    (1000.0, -2000.0, 0.0, 0.5)])
    values = read_map(plc)
    assert (values["state"], values["fault_bits"], values["fps_centi"],
            values["latency_tenth_ms"]) == (1, 0x24, 2987, 413)
    assert (values["map_version"], values["map_hash"]) == (MAP_VERSION, MAP_HASH)
    assert (values["frame_seq"], values["target_count"]) == (0x12345678, 2)
    assert (values["target0_x"], values["target0_y"], values["target0_z"]) == (-15, 2500, 6123)
    assert (values["target0_score"], values["target0_flags"]) == (930, 1)
    assert (values["target0_track_id"], values["target0_frames_fused"]) == (0x00ABCDEF, 6)
    assert (values["target1_x"], values["target1_y"]) == (10000, -20000)
    assert (values["target1_track_id"], values["target1_frames_fused"]) == (0, 1)  # the defaults
    assert all(values[f"target{i}_{k}"] == 0 for i in range(2, 8)
               for k in ("x", "y", "z", "score", "flags", "track_id", "frames_fused"))
    assert 0 <= values["target_age_ms"] < 1000
    assert read_map(plc, fc=4)["target0_x"] == -15  # FC04 reads the same map


def test_word_order_is_high_word_first(server, plc) -> None:
    server.publish(0x00010002, 1, [(-0.1, 0, 0, 0.5), (0, 0, 0, 0.5, 0, 0x00030004, 9)])
    regs = plc.read_holding_registers(0, count=MAP_SIZE, device_id=UNIT).registers
    assert regs[4:6] == [0x0001, 0x0002]  # frame_seq
    assert regs[16:18] == [0xFFFF, 0xFFFF]  # target0_x = -1 (0.1 mm), two's complement
    assert regs[24:27] == [0, 0, 1]  # target0: track_id 0 (untracked), frames_fused 1
    assert regs[35:38] == [0x0003, 0x0004, 9]  # target1 (at +11): track_id, frames_fused
    assert regs[14:16] == [MAP_HASH >> 16, MAP_HASH & 0xFFFF]


def test_heartbeat_register_counts_up(server, plc) -> None:
    first = read_map(plc)["heartbeat"]
    time.sleep(0.2)
    second = read_map(plc)["heartbeat"]
    assert (second - first) & 0xFFFF >= 2


def test_plc_writes_commands(server, plc) -> None:
    rr = plc.write_register(COMMAND_ADDRESS, int(CommandCode.PAUSE), device_id=UNIT)
    assert not rr.isError() and rr.registers == [1]  # FC06 echoes what was written
    event = server.get_command(timeout=2.0)
    assert event is not None and (event.command, event.source) == (CommandCode.PAUSE, "modbus")
    values = read_map(plc)
    assert (values["command"], values["command_count"], values["last_command"]) == (0, 1, 1)
    rr = plc.write_registers(COMMAND_ADDRESS, [int(CommandCode.CLEAR_FAULT)], device_id=UNIT)
    assert not rr.isError()
    assert server.get_command(timeout=2.0).command == CommandCode.CLEAR_FAULT  # "acknowledge"
    assert read_map(plc)["command_count"] == 2


@pytest.mark.parametrize(
    ("write", "code"),
    [
        # an unknown command code: illegal data value
        (lambda plc: plc.write_register(COMMAND_ADDRESS, 9, device_id=UNIT), 3),
        # a read-only register: illegal data address
        (lambda plc: plc.write_register(1, 4, device_id=UNIT), 2),
        # a multi-register write that covers the command register and more
        (lambda plc: plc.write_registers(COMMAND_ADDRESS, [1, 1], device_id=UNIT), 2),
        # coils are not part of the map
        (lambda plc: plc.write_coil(0, True, device_id=UNIT), 1),
        # beyond the end of the map
        (lambda plc: plc.read_holding_registers(MAP_SIZE - 1, count=2, device_id=UNIT), 2),
    ],
)
def test_plc_mistakes_get_exceptions_and_change_nothing(server, plc, write, code: int) -> None:
    before = server.registers()
    rr = write(plc)
    assert rr.isError() and rr.exception_code == code
    assert server.get_command(timeout=0.1) is None
    after = server.registers()
    assert after[2:] == before[2:]  # everything but heartbeat/state is as it was


def _raw_request(dev: int, pdu: bytes) -> bytes:
    frame = bytes([dev]) + pdu
    return frame + struct.pack(">H", FramerRTU.compute_CRC(frame))


@pytest.mark.parametrize(
    "request_bytes",
    [
        _raw_request(UNIT + 1, b"\x03\x00\x00\x00\x02"),  # read for the next slave
        _raw_request(247, b"\x03\x00\x00\x00\x02"),  # the highest unit id
        _raw_request(0, b"\x03\x00\x00\x00\x02"),  # a broadcast read (illegal anyway)
        _raw_request(0, b"\x06\x00\x0b\x00\x01"),  # a broadcast write of PAUSE
        _raw_request(UNIT + 1, b"\x06\x00\x0b\x00\x01"),  # another slave's command
        # another slave's vendor function code: found by its CRC, and it must not
        # cost our next request
        _raw_request(UNIT + 1, b"\x41\x00\x00"),
    ],
    ids=["next-slave-read", "unit-247-read", "broadcast-read", "broadcast-write",
         "foreign-command-write", "foreign-vendor-fc"],
)
def test_silent_for_any_other_unit_id(server, pty_pair, request_bytes: bytes) -> None:
    with serial.Serial(pty_pair.b, timeout=0.3) as line:
        line.write(request_bytes)
        assert line.read(64) == b"", "answered a request addressed to someone else"
        # ...and it still answers its own unit at once.
        line.write(_raw_request(UNIT, b"\x03\x00\x0d\x00\x01"))
        reply = line.read(7)
    assert reply[:3] == bytes([UNIT, 3, 2]) and reply[3:5] == struct.pack(">H", MAP_VERSION)
    assert server.get_command(timeout=0.1) is None  # a foreign write changed nothing
    assert server.counters().foreign_requests_ignored == 1


def test_real_client_times_out_on_another_unit(server, plc) -> None:
    try:
        rr = plc.read_holding_registers(0, count=2, device_id=UNIT + 2)
    except ModbusIOException:
        return
    assert rr.isError() and not hasattr(rr, "exception_code"), f"got a reply: {rr}"


@pytest.mark.parametrize("server", [{"targets_max_age_s": 0.2}], indirect=True)
def test_stale_targets_are_cleared(server, plc) -> None:
    server.publish(7, 1, [(1.0, 2.0, 3.0, 0.5)])
    assert read_map(plc)["target_count"] == 1
    time.sleep(0.3)
    values = read_map(plc)
    assert (values["target_count"], values["target0_x"], values["target_age_ms"]) == (0, 0, 0xFFFF)
    assert server.counters().targets_dropped_stale == 1


def test_clear_and_fault_empty_the_block(server, plc) -> None:
    server.publish(8, 1, [(1.0, 2.0, 3.0, 0.5)])
    server.clear()
    assert read_map(plc)["target_count"] == 0
    server.publish(9, 1, [(1.0, 2.0, 3.0, 0.5)])
    server.set_status("fault", 0x1, 0, 0)
    values = read_map(plc)
    assert (values["target_count"], values["state"], values["fault_bits"]) == (0, 3, 1)
    server.publish(10, 1, [(1.0, 2.0, 3.0, 0.5)])  # during the fault: dropped
    assert read_map(plc)["target_count"] == 0
    assert server.counters().targets_dropped_fault == 1


def test_link_up_follows_polling(server, plc, wait_until) -> None:
    assert not server.is_up
    read_map(plc)
    assert server.is_up
    wait_until(lambda: not server.is_up, what="link down after polling stops")
    assert server.counters().link_downs == 1
    read_map(plc)
    assert server.is_up


def test_reopens_after_the_port_vanishes(make_pty_pair, tmp_path, wait_until, modbus_config) -> None:
    links = (tmp_path / "plc-a", tmp_path / "plc-b")
    pair = make_pty_pair(links)
    link = ModbusLink(modbus_config(str(links[0])))
    link.start()
    try:
        assert link.wait_serving(5.0)
        pair.close()  # unplugged
        wait_until(lambda: not link.wait_serving(0), what="port loss noticed")
        time.sleep(0.1)
        pair2 = make_pty_pair(links)
        assert link.wait_serving(5.0)
        client = ModbusSerialClient(pair2.b, timeout=0.5, retries=0)
        try:
            assert client.connect()
            link.publish(3, 1, [(1.0, 2.0, 3.0, 0.5)])
            rr = client.read_holding_registers(0, count=MAP_SIZE, device_id=UNIT)
            assert not rr.isError() and decode_block(rr.registers)["target_count"] == 1
        finally:
            client.close()
        assert link.counters().reconnects == 1
    finally:
        link.close()


def test_register_table_is_consistent() -> None:
    end = 0
    for r in REGISTER_MAP:
        assert r.address >= end, f"{r.name} overlaps"
        end = r.address + r.size
    # 16 status registers, then 8 target blocks of 11 (protocol 2 added track_id, frames_fused)
    assert end == MAP_SIZE == 104 and MAP_SIZE <= MAX_READ_REGISTERS and READS_FOR_MAP == 1
    assert sum(1 for r in REGISTER_MAP if r.access == "RW") == 1


def test_line_settings_come_from_the_config(wait_until, modbus_config) -> None:
    seen: list[LinkConfig] = []

    def factory(config: LinkConfig) -> serial.Serial:
        seen.append(config)
        raise serial.SerialException(f"[Errno 2] could not open port {config.port}")

    link = ModbusLink(modbus_config("/dev/ttyS9", unit_id=42, baud=38400, parity="E",
                                    stopbits=2), serial_factory=factory)
    link.start()
    wait_until(lambda: len(seen) >= 2, what="a retry")
    link.close()
    assert {(c.port, c.baud, c.parity, c.stopbits, c.unit_id) for c in seen} == {
        ("/dev/ttyS9", 38400, "E", 2, 42)}


def test_even_parity_is_served(pty_pair, modbus_config) -> None:
    # pymodbus's server set the line twice and a pty refused the second setting
    # with parity on; the link opens the port once, as configured.
    link = ModbusLink(modbus_config(pty_pair.a, parity="E"))
    link.start()
    try:
        assert link.wait_serving(5.0)
        client = ModbusSerialClient(pty_pair.b, baudrate=19200, timeout=0.3, retries=0)
        try:
            assert client.connect()
            rr = client.read_holding_registers(13, count=1, device_id=UNIT)
        finally:
            client.close()
        assert not rr.isError() and rr.registers == [MAP_VERSION]
    finally:
        link.close()

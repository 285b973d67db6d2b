"""The C example main loop, compiled with sanitizers, as the MCU on the far end of a
FramedLink over a pty: the whole path, Python appliance to C controller."""

from __future__ import annotations

import os
import select
import subprocess
import time

import pytest

from firmware_link.framed_link import FramedLink
from firmware_link.messages import CommandCode, State

SANITIZER_ENV = {"ASAN_OPTIONS": "detect_leaks=0", "UBSAN_OPTIONS": "halt_on_error=1"}


class Mcu:
    """The example MCU process: stdout lines in, operator commands out."""

    def __init__(self, exe, uart: str) -> None:
        self.proc = subprocess.Popen(
            [str(exe)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            env={**os.environ, **SANITIZER_ENV, "TL_UART": uart, "TL_DEVICE_ID": "0x2a"})
        self.lines: list[str] = []
        self._buf = b""

    def expect(self, prefix: str, timeout: float = 3.0) -> str:
        deadline = time.monotonic() + timeout
        while True:
            for i, line in enumerate(self.lines):
                if line.startswith(prefix):
                    del self.lines[: i + 1]
                    return line
            left = deadline - time.monotonic()
            if left <= 0:
                raise AssertionError(f"MCU printed no {prefix!r}; got {self.lines[-10:]}")
            fd = self.proc.stdout.fileno()
            ready, _, _ = select.select([fd], [], [], left)
            if ready:
                chunk = os.read(fd, 4096)
                if not chunk:
                    raise AssertionError(f"MCU exited; stderr: {self.proc.stderr.read()!r}")
                self._buf += chunk
                *done, self._buf = self._buf.split(b"\n")
                self.lines += [d.decode() for d in done]

    def command(self, text: str) -> None:
        self.proc.stdin.write(text.encode() + b"\n")
        self.proc.stdin.flush()

    def stop(self) -> tuple[int, str]:
        if self.proc.poll() is None:
            try:
                self.command("quit")
            except BrokenPipeError:
                pass
        try:
            self.proc.wait(5.0)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        err = self.proc.stderr.read().decode(errors="replace")
        for stream in (self.proc.stdin, self.proc.stdout, self.proc.stderr):
            stream.close()
        return self.proc.returncode, err


@pytest.fixture
def mcu(c_tools, pty_pair):
    m = Mcu(c_tools.example_mcu, pty_pair.b)
    m.expect("READY")
    yield m
    rc, err = m.stop()
    assert rc == 0 and "runtime error" not in err and "Sanitizer" not in err, err


def test_python_appliance_drives_the_c_controller(mcu, pty_pair, framed_config, wait_until) -> None:
    link = FramedLink(framed_config(pty_pair.a, heartbeat_period_s=0.05,
                                    link_down_timeout_s=1.0))
    link.start()
    try:
        assert link.wait_up(3.0), "the C loop did not answer HELLO"
        assert link.peer_hello.device_id == 0x2A
        mcu.expect("FRAME hello")
        link.publish(77, 5_000_000, [(123.4, -56.7, 890.1, 0.9, 1, 2**32 - 1, 5),
                                     (-1.0, 2.0, -3.0, 0.25)])  # untracked: track id 0
        # the C side decodes every field, frames_fused defaulting to 1 for the short tuple
        assert mcu.expect("FRAME targets").endswith(
            " count=2 targets=1234,-567,8901,900,1,4294967295,5;-10,20,-30,250,0,0,1")
        assert mcu.expect("ARM") == "ARM frame_seq=77 count=2 1234,-567,8901,4294967295 -10,20,-30,0"
        wait_until(lambda: link.counters().targets_acked == 1, what="the C ACK")

        mcu.command("pause")  # the operator presses pause on the arm controller
        event = link.get_command(timeout=3.0)
        assert event is not None and event.command == CommandCode.PAUSE

        link.clear()
        mcu.expect("CLEAR")
        link.publish(78, 5_100_000, [(1.0, 2.0, 3.0, 0.5)])
        mcu.expect("ARM frame_seq=78")
        link.set_status(State.FAULT, 0x2, 0.0, 0.0)
        mcu.expect("CLEAR")  # the controller drops targets on a FAULT status
        assert link.counters().bad_frames == 0
    finally:
        link.close()


def test_c_controller_counts_garbage_and_resyncs(mcu, pty_pair, framed_config) -> None:
    link = FramedLink(framed_config(pty_pair.a))
    link.start()
    try:
        assert link.wait_up(3.0)
        # Write line noise straight onto the appliance's end of the pty.
        with open(pty_pair.a, "wb", buffering=0) as raw:
            raw.write(b"\x00\x13\x37\x42\x00" + b"\x55" * 200 + b"\x00")
        mcu.expect("BAD cobs")
        mcu.expect("BAD oversized")
        link.publish(90, 1, [(1.0, 1.0, 1.0, 0.5)])
        mcu.expect("ARM frame_seq=90")
    finally:
        link.close()


def test_the_c_controller_refuses_implausible_targets(mcu, pty_pair, framed_config,
                                                      wait_until) -> None:
    # What a corrupted frame that passed CRC-16 would look like: a point outside
    # the work envelope (2 m by default), or a frame that goes back in time.
    link = FramedLink(framed_config(pty_pair.a, link_down_timeout_s=1.0))
    link.start()
    try:
        assert link.wait_up(3.0)
        link.publish(100, 2_000_000, [(100.0, 200.0, 300.0, 0.9)])
        assert mcu.expect("ARM") == "ARM frame_seq=100 count=1 1000,2000,3000,0"
        steps = [  # (frame_seq, t_capture_us, targets, taken)
            (101, 2_100_000, [(100.0, 2000.1, 300.0, 0.9)], False),  # y past the envelope
            (102, 2_200_000, [(1.0, 2.0, 3.0, 0.5), (0.0, 0.0, -2000.1, 0.5)], False),  # z below
            (99, 2_300_000, [(1.0, 2.0, 3.0, 0.5)], False),  # frame_seq went back
            # the refusal forgot the baseline: no lockout if 100 was the bad one
            (98, 2_350_000, [(1.0, 2.0, 3.0, 0.5)], True),
            (103, 1_900_000, [(1.0, 2.0, 3.0, 0.5)], False),  # capture time went back
            (104, 2_400_000, [(-100.0, 2000.0, -2000.0, 0.5)], True),  # on the edges
            (104, 2_500_000, [(1.0, 2.0, 3.0, 0.5)], False),  # frame_seq repeated
        ]
        for seq, t_us, targets, taken in steps:
            before = link.counters()
            link.publish(seq, t_us, targets)
            if taken:
                assert mcu.expect("ARM").startswith(f"ARM frame_seq={seq} ")
                wait_until(lambda b=before: link.counters().targets_acked == b.targets_acked + 1,
                           what=f"the ACK of {seq}")
            else:
                wait_until(lambda b=before: link.counters().targets_nacked == b.targets_nacked + 1,
                           what=f"the NACK of {seq}")
        link.publish(105, 2_600_000, [(-100.0, 2000.0, -2000.0, 0.5)])
        assert mcu.expect("ARM") == "ARM frame_seq=105 count=1 -1000,20000,-20000,0"  # nothing between
        wait_until(lambda: link.counters().targets_acked == 4, what="the ACK of 105")
        link.clear()
        mcu.expect("CLEAR")  # a clear is taken whatever frame_seq it carries
        wait_until(lambda: link.counters().targets_acked == 5, what="the clear's ACK")
        assert link.counters().targets_nacked == sum(1 for *_, taken in steps if not taken)
    finally:
        link.close()

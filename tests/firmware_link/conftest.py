"""Fixtures for the firmware_link tests: pty pairs, the C build, a fake controller.

Every test here runs under :func:`_no_leaks`, which fails a test that leaves a
thread, a child process, a pty or a pipe behind.
"""

from __future__ import annotations

import os
import select
import shutil
import subprocess
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
import serial

from firmware_link.codec import SPEC, Decoder, Frame, encode
from firmware_link.messages import Ack, Heartbeat, Hello, Message, Role, Targets
from firmware_link.ptypair import PtyPair
from firmware_link.settings import LinkConfig

C_DIR = Path(__file__).resolve().parents[2] / "firmware_link" / "c"
CFLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-fsanitize=address,undefined",
          "-fno-sanitize-recover=all", "-g"]
# No malloc in the C code, so LeakSanitizer has nothing to find; it also refuses
# to run under ptrace in some CI sandboxes.
SANITIZER_ENV = {"ASAN_OPTIONS": "detect_leaks=0:abort_on_error=0",
                 "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1"}
_WATCHED_FD_PREFIXES = ("/dev/pts/", "/dev/ptmx", "pipe:", "socket:", "anon_inode:")


# -- leak check -------------------------------------------------------------------
def _children() -> set[int]:
    me = os.getpid()
    out = set()
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat", encoding="ascii", errors="replace") as fh:
                stat = fh.read()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[-1].split()
        if len(fields) > 1 and int(fields[1]) == me:
            out.add(int(name))
    return out


def _watched_fds() -> set[tuple[int, str]]:
    out = set()
    for name in os.listdir("/proc/self/fd"):
        try:
            target = os.readlink(f"/proc/self/fd/{name}")
        except OSError:
            continue
        if target.startswith(_WATCHED_FD_PREFIXES):
            out.add((int(name), target))
    return out


@pytest.fixture(autouse=True)
def _no_leaks() -> Iterator[None]:
    """Fail the test if it leaves threads, child processes, ptys or pipes behind."""
    threads = set(threading.enumerate())
    children = _children()
    fds = _watched_fds()
    yield
    deadline = time.monotonic() + 3.0
    while True:
        new_threads = [t for t in threading.enumerate() if t not in threads and t.is_alive()]
        new_children = _children() - children
        new_fds = _watched_fds() - fds
        if not (new_threads or new_children or new_fds) or time.monotonic() > deadline:
            break
        time.sleep(0.02)
    problems = []
    if new_threads:
        problems.append(f"threads {[t.name for t in new_threads]}")
    if new_children:
        problems.append(f"child processes {sorted(new_children)}")
    if new_fds:
        problems.append(f"open fds {sorted(new_fds)}")
    if problems:
        pytest.fail("test left behind: " + "; ".join(problems))


# -- pty pairs ----------------------------------------------------------------------
@pytest.fixture
def make_pty_pair() -> Iterator[Callable[..., PtyPair]]:
    """Factory: ``make_pty_pair(links=None)`` starts socat; all are stopped afterwards."""
    if shutil.which("socat") is None:
        pytest.skip("socat is not installed (apt-get install socat)")
    pairs: list[PtyPair] = []

    def make(links: tuple[Path, Path] | None = None) -> PtyPair:
        pair = PtyPair(links=links).start()
        pairs.append(pair)
        return pair

    yield make
    for pair in pairs:
        pair.close()


@pytest.fixture
def pty_pair(make_pty_pair: Callable[..., PtyPair]) -> PtyPair:
    """One socat pty pair: ``.a`` for the appliance, ``.b`` for the other end."""
    return make_pty_pair()


def _framed_config(port: str, **overrides: object) -> LinkConfig:
    """A framed-link config with timings short enough for tests."""
    values: dict[str, object] = dict(
        protocol="framed", port=port, heartbeat_period_s=0.05, link_down_timeout_s=0.3,
        retry_timeout_s=0.05, retry_count=2, reconnect_backoff_min_s=0.02,
        reconnect_backoff_max_s=0.1, targets_max_age_s=1.0, write_timeout_s=0.5,
    )
    values.update(overrides)
    return LinkConfig(**values)  # type: ignore[arg-type]


def _modbus_config(port: str, **overrides: object) -> LinkConfig:
    """A Modbus config with test timings, unit 5 at 19200 8N1."""
    values: dict[str, object] = dict(
        # parity N: the pymodbus client sets the line twice, and a Linux pty
        # refuses the second tcsetattr with parity set.
        protocol="modbus", port=port, unit_id=5, baud=19200, parity="N",
        heartbeat_period_s=0.05, link_down_timeout_s=0.3, targets_max_age_s=1.0,
        reconnect_backoff_min_s=0.05, reconnect_backoff_max_s=0.2)
    values.update(overrides)
    return LinkConfig(**values)  # type: ignore[arg-type]


# -- the C reference ----------------------------------------------------------------
class CTools:
    """Paths of the C programs built for this test session."""

    def __init__(self, vectors_test: Path, example_mcu: Path) -> None:
        self.vectors_test = vectors_test
        self.example_mcu = example_mcu

    def run_vectors(self, *args: str, stdin: str = "") -> str:
        proc = subprocess.run([str(self.vectors_test), *args], input=stdin, text=True,
                              capture_output=True, timeout=60,
                              env={**os.environ, **SANITIZER_ENV})
        if proc.returncode != 0 or "runtime error" in proc.stderr or "Sanitizer" in proc.stderr:
            pytest.fail(f"tl_vectors_test {args} failed ({proc.returncode}):\n{proc.stderr}")
        return proc.stdout


def _gcc(out: Path, sources: list[str]) -> None:
    cmd = ["gcc", *CFLAGS, "-o", str(out), *(str(C_DIR / s) for s in sources)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if proc.returncode != 0:
        pytest.fail(f"C build failed: {' '.join(cmd)}\n{proc.stderr}")


@pytest.fixture(scope="session")
def c_tools(tmp_path_factory: pytest.TempPathFactory) -> CTools:
    """Build the C test programs once, with the CI flags and sanitizers."""
    if shutil.which("gcc") is None:
        pytest.skip("gcc is not installed")
    out = tmp_path_factory.mktemp("c_build")
    _gcc(out / "tl_vectors_test", ["tl_vectors_test.c", "tl_frame.c"])
    _gcc(out / "tl_example_mcu", ["tl_example_main.c", "tl_host_bsp.c", "tl_frame.c"])
    return CTools(out / "tl_vectors_test", out / "tl_example_mcu")


# -- a controller written in Python ---------------------------------------------------
class FakeController:
    """The controller end of a framed link, in Python, on its own thread.

    It answers HELLO, ACKs TARGETS (``ack_targets`` may be a predicate on the
    frame) and sends HEARTBEAT every ``heartbeat_s`` while ``heartbeats`` is set.
    Every frame it receives is kept in :attr:`frames`.
    """

    def __init__(self, port: str, *, answer_hello: bool = True,
                 ack_targets: bool | Callable[[Frame], bool] = True,
                 heartbeat_s: float = 0.05, schema_hash: int = SPEC.schema_hash,
                 device_id: int = 9) -> None:
        self.ser = serial.Serial(port, timeout=0)
        self.decoder = Decoder()
        self.answer_hello = answer_hello
        self.ack_targets = ack_targets
        self.heartbeat_s = heartbeat_s
        self.schema_hash = schema_hash
        self.device_id = device_id
        self.heartbeats = threading.Event()
        self.heartbeats.set()
        self.frames: list[Frame] = []
        self.port_error: BaseException | None = None
        self._seq = 0
        self._cv = threading.Condition()
        self._write_lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="fake-controller", daemon=True)
        self._thread.start()

    def send(self, msg: Message) -> int:
        with self._write_lock:
            seq = self._seq
            self._seq = (seq + 1) & 0xFFFF
            self.ser.write(encode(msg, seq))
        return seq

    def send_raw(self, data: bytes) -> None:
        with self._write_lock:
            self.ser.write(data)

    def wait_for(self, pred: Callable[[Frame], bool], timeout: float = 3.0,
                 start: int = 0) -> Frame:
        """Return the first frame from index ``start`` on that matches ``pred``."""
        deadline = time.monotonic() + timeout
        with self._cv:
            while True:
                for f in self.frames[start:]:
                    if pred(f):
                        return f
                left = deadline - time.monotonic()
                if left <= 0:
                    kinds = [type(f.message).__name__ for f in self.frames[start:]]
                    raise AssertionError(f"no matching frame within {timeout} s; got {kinds}")
                self._cv.wait(left)

    def of_type(self, cls: type) -> list[Frame]:
        with self._cv:
            return [f for f in self.frames if isinstance(f.message, cls)]

    def mark(self) -> int:
        """Index of the next frame, for ``wait_for(start=...)``."""
        with self._cv:
            return len(self.frames)

    def _run(self) -> None:
        next_hb = 0.0
        counter = 0
        try:
            while not self._stop.is_set():
                readable, _, _ = select.select([self.ser.fileno()], [], [], 0.01)
                if readable:
                    for ev in self.decoder.feed(self.ser.read(4096)):
                        if isinstance(ev, Frame):
                            self._on_frame(ev)
                now = time.monotonic()
                if self.heartbeats.is_set() and now >= next_hb:
                    self.send(Heartbeat(counter, int(now * 1000) & 0xFFFFFFFF))
                    counter = (counter + 1) & 0xFFFF
                    next_hb = now + self.heartbeat_s
        except (serial.SerialException, OSError) as exc:
            self.port_error = exc

    def _on_frame(self, frame: Frame) -> None:
        msg = frame.message
        if isinstance(msg, Hello) and msg.role == Role.APPLIANCE and self.answer_hello:
            self.send(Hello(SPEC.protocol_version, Role.CONTROLLER, self.device_id,
                            self.schema_hash))
        if isinstance(msg, Targets):
            ack = self.ack_targets(frame) if callable(self.ack_targets) else self.ack_targets
            if ack:
                self.send(Ack(frame.msg_type, frame.seq))
        with self._cv:
            self.frames.append(frame)
            self._cv.notify_all()

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2.0)
        self.ser.close()


@pytest.fixture
def make_controller() -> Iterator[Callable[..., FakeController]]:
    """Factory for :class:`FakeController`; all are closed afterwards."""
    made: list[FakeController] = []

    def make(port: str, **kwargs: object) -> FakeController:
        c = FakeController(port, **kwargs)  # type: ignore[arg-type]
        made.append(c)
        return c

    yield make
    for c in made:
        c.close()


def _wait_until(pred: Callable[[], bool], timeout: float = 3.0, what: str = "condition") -> None:
    """Poll ``pred`` every 10 ms; fail the test if it is not true within ``timeout``."""
    deadline = time.monotonic() + timeout
    while not pred():
        if time.monotonic() > deadline:
            pytest.fail(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.01)


@pytest.fixture
def framed_config() -> Callable[..., LinkConfig]:
    """``framed_config(port, **overrides)``: a framed config with test timings."""
    return _framed_config


@pytest.fixture
def modbus_config() -> Callable[..., LinkConfig]:
    """``modbus_config(port, **overrides)``: a Modbus config (unit 5) with test timings."""
    return _modbus_config


@pytest.fixture
def server(pty_pair, request):
    """A ModbusLink (unit 5) serving on ``pty_pair.a``; ``request.param`` overrides its config."""
    from firmware_link.modbus_link import ModbusLink

    link = ModbusLink(_modbus_config(pty_pair.a, **getattr(request, "param", {})))
    link.start()
    assert link.wait_serving(5.0), "the server did not open its pty"
    try:
        yield link
    finally:
        link.close()


@pytest.fixture
def plc(pty_pair):
    """A pymodbus client on ``pty_pair.b``, the PLC."""
    from pymodbus.client import ModbusSerialClient

    client = ModbusSerialClient(pty_pair.b, baudrate=19200, parity="N", timeout=0.3, retries=0)
    assert client.connect()
    try:
        yield client
    finally:
        client.close()


@pytest.fixture
def wait_until() -> Callable[..., None]:
    """``wait_until(pred, timeout=3.0, what=...)``: poll, fail the test on timeout."""
    return _wait_until

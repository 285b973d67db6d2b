"""A pair of connected pseudo-terminals made by socat, for tests and benchmarks.

``socat -d -d pty,raw,echo=0 pty,raw,echo=0`` creates two ptys wired to each
other and logs their paths on stderr ("N PTY is /dev/pts/3"). A pty behaves like
a serial port to pyserial except that it ignores baud rate and parity, and
RTS/DTR ioctls fail on it (pyserial tolerates that).
"""

from __future__ import annotations

import logging
import os
import re
import select
import shutil
import subprocess
import time
from pathlib import Path

from .errors import LinkError

logger = logging.getLogger(__name__)

__all__ = ["PtyPair"]

_PTY_RE = re.compile(r"PTY is (\S+)")


class PtyPair:
    """Start socat and expose the two pty paths as ``a`` and ``b``.

    Parameters
    ----------
    links : tuple of two paths, optional
        Stable symlinks socat creates for the two ends (``link=`` option), so
        a test can kill socat and start it again at the same paths, as a USB
        adapter that is unplugged and plugged back in.
    timeout_s : float
        How long to wait for socat to report both ptys.

    Examples
    --------
    >>> with PtyPair() as pair:  # doctest: +SKIP
    ...     print(pair.a, pair.b)
    """

    def __init__(self, links: tuple[str | Path, str | Path] | None = None,
                 timeout_s: float = 5.0) -> None:
        self.links = tuple(str(p) for p in links) if links else None
        self.timeout_s = timeout_s
        self.proc: subprocess.Popen[bytes] | None = None
        self.a = ""
        self.b = ""

    def start(self) -> PtyPair:
        """Start socat and wait for both pty paths; raise LinkError if it fails."""
        exe = shutil.which("socat")
        if exe is None:
            raise LinkError("socat is not installed (apt-get install socat)")
        ends = []
        for i in range(2):
            spec = "pty,raw,echo=0"
            if self.links:
                spec += f",link={self.links[i]}"
            ends.append(spec)
        self.proc = subprocess.Popen([exe, "-d", "-d", *ends], stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        if self.proc.stderr is None:  # cannot happen with stderr=PIPE; keeps types exact
            raise LinkError("socat started without a stderr pipe")
        fd = self.proc.stderr.fileno()
        paths: list[str] = []
        text = b""
        deadline = time.monotonic() + self.timeout_s
        while len(paths) < 2:
            left = deadline - time.monotonic()
            ready, _, _ = select.select([fd], [], [], max(0.0, left))
            chunk = os.read(fd, 4096) if ready else b""
            if not chunk:
                self.close()
                raise LinkError(f"socat did not report two ptys: {text.decode(errors='replace')}")
            text += chunk
            paths = _PTY_RE.findall(text.decode(errors="replace"))
        self.a, self.b = (self.links if self.links else (paths[0], paths[1]))
        if self.links:
            self._wait_links()
        return self

    def _wait_links(self) -> None:
        # socat creates the symlinks just after logging the ptys.
        deadline = time.monotonic() + self.timeout_s
        while not all(os.path.exists(p) for p in (self.a, self.b)):
            if time.monotonic() > deadline:
                raise LinkError(f"socat did not create {self.a} and {self.b}")
            time.sleep(0.005)

    def close(self) -> None:
        """Stop socat (both ptys vanish) and reap it; idempotent."""
        proc, self.proc = self.proc, None
        if proc is None:
            return
        if proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(2.0)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        if proc.stderr is not None:
            proc.stderr.close()

    def __enter__(self) -> PtyPair:
        return self.start()

    def __exit__(self, *exc_info: object) -> None:
        self.close()

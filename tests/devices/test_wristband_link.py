"""The wristband's serial link on its own: a real pty, a handler that records what it is told.

No protocol here (that is test_wristband_protocol_session.py): the handler echoes bytes back or
raises when told to, and the tests check what :class:`SerialLink` does with the port: it
moves bytes both ways from its thread, writes the handler's last bytes on close, reopens a
port that vanished, backs off while the port stays away, and waits longest after a refusal.
Times are only bounded from below (a loaded machine makes every wait longer, never shorter).
"""

from __future__ import annotations

import itertools
import os
import select
import threading
import time
import tty
from collections.abc import Callable
from pathlib import Path

import pytest

from labkit.devices.wristband import WristbandError
from labkit.devices.wristband_link import FIRST_BACKOFF_S, SerialLink

pytestmark = pytest.mark.timeout(60)


class RefusedError(WristbandError):
    """What the recording handler raises to play a far end that refuses."""


class Recorder:
    """A :class:`~labkit.devices.wristband_link.LinkHandler` that echoes ``>``-prefixed lines."""

    def __init__(self) -> None:
        self.calls: list[tuple[float, str, str]] = []
        self.received = b""
        self.connected = False
        self.raise_next: Exception | None = None
        self.last = b""
        self._lock = threading.Lock()

    def _note(self, what: str, detail: str = "") -> None:
        with self._lock:
            self.calls.append((time.monotonic(), what, detail))

    def names(self) -> list[str]:
        with self._lock:
            return [what for _, what, _ in self.calls]

    def wait_s(self) -> float:
        return 0.001

    def opened(self) -> None:
        self._note("opened")
        self.connected = True

    def exchange(self, received: bytes) -> bytes:
        if self.raise_next is not None:
            error, self.raise_next = self.raise_next, None
            raise error
        self.received += received
        return b"".join(
            b"<" + line[1:] + b"\n" for line in received.splitlines() if line.startswith(b">")
        )

    def lost(self, reason: str) -> None:
        self._note("lost", reason)
        self.connected = False

    def retrying(self) -> None:
        self._note("retrying")

    def closing(self) -> bytes:
        self._note("closing")
        return self.last


class Pty:
    """The far end: a pty whose slave is linked at ``link`` (as rfcomm keeps a path)."""

    def __init__(self, link: Path) -> None:
        self.master, slave = os.openpty()
        tty.setraw(slave)
        self._slave = slave
        self.link = link
        link.unlink(missing_ok=True)
        link.symlink_to(os.ttyname(slave))

    def read_until(self, done: Callable[[bytes], bool], timeout_s: float = 10.0) -> bytes:
        data = b""
        deadline = time.monotonic() + timeout_s
        while not done(data):
            left = deadline - time.monotonic()
            assert left > 0, f"timed out; read {data!r}"
            if select.select([self.master], [], [], left)[0]:
                data += os.read(self.master, 4096)
        return data

    def close(self) -> None:
        os.close(self.master)
        os.close(self._slave)
        self.link.unlink(missing_ok=True)


def wait_for(check: Callable[[], bool], timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not check():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.005)


def test_bytes_both_ways_from_the_thread_and_the_last_bytes_on_close(tmp_path: Path):
    far = Pty(tmp_path / "band")
    handler = Recorder()
    link = SerialLink(str(far.link), 115200, handler)
    try:
        link.connect()
        assert link.connected and handler.names() == []  # opening is the caller's to announce
        link.start()
        os.write(far.master, b">one\n>two\nnot echoed\n")
        assert far.read_until(lambda d: d.count(b"\n") == 2) == b"<one\n<two\n"
        wait_for(lambda: handler.received.endswith(b"not echoed\n"))
        handler.last = b"STOP\n"
        link.close()
        assert far.read_until(lambda d: d.endswith(b"STOP\n")) == b"STOP\n"
        assert handler.names() == ["closing"] and not link.connected
        link.close()  # twice is fine
    finally:
        link.close()
        far.close()


def test_cycle_runs_on_the_callers_thread_and_raises_what_the_handler_raises(tmp_path: Path):
    far = Pty(tmp_path / "band")
    handler = Recorder()
    link = SerialLink(str(far.link), 115200, handler)
    try:
        link.connect()
        os.write(far.master, b">hi\n")
        while b"hi" not in handler.received:
            link.cycle()
        assert far.read_until(lambda d: d.endswith(b"\n")) == b"<hi\n"
        handler.raise_next = WristbandError("no HELLO reply")
        with pytest.raises(WristbandError, match="no HELLO reply"):
            link.cycle()
    finally:
        link.close()
        far.close()


def test_absent_port_is_one_clear_error(tmp_path: Path):
    link = SerialLink(str(tmp_path / "absent"), 115200, Recorder())
    with pytest.raises(WristbandError, match=r"cannot open the wristband port .*absent"):
        link.connect()
    link.close()


def test_a_vanished_port_is_reopened_with_backoff_while_it_stays_away(tmp_path: Path):
    path = tmp_path / "band"
    far = Pty(path)
    handler = Recorder()
    handler.connected = True
    link = SerialLink(str(path), 115200, handler, reconnect_max_s=0.4)
    try:
        link.connect()
        link.start()
        far.close()  # the device vanishes, and its path with it
        wait_for(lambda: handler.names().count("retrying") >= 5)
        calls = list(handler.calls)
        assert calls[0][1] == "lost" and calls[0][2]  # why, in words
        attempts = [t for t, what, _ in calls if what == "retrying"]
        # Between attempts, waits of at least 0.1, 0.2, 0.4, 0.4 s (capped at the maximum).
        gaps = [b - a for a, b in itertools.pairwise(attempts)]
        for gap, least in zip(gaps, [FIRST_BACKOFF_S, 0.2, 0.4, 0.4], strict=False):
            assert gap >= least * 0.95, gaps
        far = Pty(path)  # back at the same path
        wait_for(lambda: "opened" in handler.names())
        os.write(far.master, b">again\n")
        assert far.read_until(lambda d: d.endswith(b"\n")) == b"<again\n"
    finally:
        link.close()
        far.close()


def test_a_refusal_waits_the_longest_and_a_lost_handshake_backs_off(tmp_path: Path):
    far = Pty(tmp_path / "band")
    handler = Recorder()
    link = SerialLink(str(far.link), 115200, handler, reconnect_max_s=1.0, refusals=(RefusedError,))
    try:
        link.connect()
        link.start()
        handler.raise_next = RefusedError("speaks protocol version 2")
        wait_for(lambda: "opened" in handler.names())
        (lost, retry, opened) = handler.calls[:3]
        assert (lost[1], lost[2]) == ("lost", "speaks protocol version 2")
        assert retry[0] - lost[0] >= 1.0 * 0.95  # reconnect_max_s before trying again
        assert opened[1] == "opened"
        # Established (the handler says connected), then lost: reopened at once.
        handler.raise_next = OSError("gone")
        wait_for(lambda: handler.names().count("opened") == 2)
        lost, retry = handler.calls[3:5]
        assert lost[2] == "OSError: gone"
        assert retry[0] - lost[0] < 1.0  # no wait at all (a generous bound for a busy machine)
        # Lost before the conversation was established (a failed handshake): a back-off.
        handler.connected = False
        handler.raise_next = WristbandError("no HELLO reply")
        wait_for(lambda: handler.names().count("opened") == 3)
        lost, retry = handler.calls[6:8]
        assert lost[1] == "lost" and retry[0] - lost[0] >= FIRST_BACKOFF_S * 0.95
    finally:
        link.close()
        far.close()

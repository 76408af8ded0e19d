"""The wristband's serial link: a pyserial port, the thread that reads it, and its reconnection.

:class:`SerialLink` moves bytes and nothing else: it knows no frame, no command and no timer
of the protocol (that is :class:`~labkit.devices.wristband_session.WristbandSession`). It opens
the port, and from its own thread waits for bytes (or a wake-up), hands what came to its
:class:`LinkHandler`, and writes what the handler gives back. When the port fails, or the
handler says the conversation cannot go on (it raises), the link closes the port, tells the
handler, and opens it again: at once after a link that had been established, after a
back-off doubling from 0.1 s to ``reconnect_max_s`` while attempts keep failing, and after
``reconnect_max_s`` when the far end answered and refused (one of ``refusals``: retrying soon
would only be refused again).
"""

from __future__ import annotations

import contextlib
import errno
import os
import select
import threading
from typing import Protocol

import serial

from labkit.devices._link import Link
from labkit.devices.wristband import WristbandError

__all__ = ["LinkHandler", "SerialLink", "open_error"]

#: The first wait before opening a failed port again, seconds (it doubles while attempts fail).
FIRST_BACKOFF_S = 0.1

#: Errors of opening a port that mean the device is not there (unplugged, switched off, out of
#: Bluetooth range, its pseudo-terminal closed), as opposed to a port that is busy or forbidden.
_GONE = frozenset(
    {
        errno.ENOENT,
        errno.ENODEV,
        errno.ENXIO,
        errno.EIO,
        errno.EHOSTDOWN,
        errno.EHOSTUNREACH,
        errno.ECONNREFUSED,
        errno.ETIMEDOUT,
    }
)
_BUSY = frozenset({errno.EAGAIN, errno.EWOULDBLOCK, errno.EBUSY})


def open_error(port: str, error: BaseException) -> WristbandError:
    """The one-line error for a port that could not be opened, by what the system said.

    A device that is gone is said to be gone (not "locked"); a port another program holds is
    said to be held; a port this user may not open, to be forbidden.

    >>> import errno, serial
    >>> print(open_error("/dev/rfcomm0", serial.SerialException(errno.ENOENT, "no such file")))
    cannot open the wristband port /dev/rfcomm0: the device is gone ([Errno 2] no such file); ...
    """
    code = getattr(error, "errno", None)
    if code in _GONE:
        return WristbandError(
            f"cannot open the wristband port {port}: the device is gone ({error}); check the "
            "path, switch it on, check its cable or `rfcomm bind`, confirm with `labkit "
            "wristband ping PORT`, then run the same command again (it resumes)"
        )
    if code in _BUSY:
        return WristbandError(
            f"cannot open the wristband port {port}: another program holds it ({error}); close "
            "that program (a serial monitor, another labkit session) and try again"
        )
    if code in (errno.EACCES, errno.EPERM):
        return WristbandError(
            f"cannot open the wristband port {port}: not allowed ({error}); add this user to "
            "the port's group (usually dialout) and log in again"
        )
    return WristbandError(
        f"cannot open the wristband port {port}: {error}; check the path "
        "(labkit wristband ping PORT), the cable or `rfcomm bind`"
    )


class LinkHandler(Protocol):
    """What a :class:`SerialLink` serves: called from the link's thread (or, before
    :meth:`SerialLink.start`, from whoever calls :meth:`SerialLink.cycle`)."""

    @property
    def connected(self) -> bool:
        """Whether the conversation had been established (decides the back-off after a loss)."""
        ...

    def wait_s(self) -> float:
        """How long the link may wait for bytes before calling :meth:`exchange` anyway, s."""
        ...

    def opened(self) -> None:
        """The port is open (again): begin the conversation."""
        ...

    def exchange(self, received: bytes) -> bytes:
        """``received`` (maybe empty) came in; return the bytes to write. Raises when the
        conversation cannot go on; the link then closes the port."""
        ...

    def lost(self, reason: str) -> None:
        """The port was closed because of ``reason``."""
        ...

    def retrying(self) -> None:
        """The link is down and about to try the port again."""
        ...

    def closing(self) -> bytes:
        """The link is closing: the last bytes to write (to leave the device safe)."""
        ...


class SerialLink(Link):
    """A serial port served by a thread, reopened with back-off when it fails.

    Parameters
    ----------
    port : str
        Device path, e.g. ``/dev/rfcomm0`` (a pty works too).
    baud : int
        Baud rate.
    handler : LinkHandler
        What the bytes are for.
    reconnect_max_s : float
        The longest wait between attempts to open the port again, seconds.
    refusals : tuple of exception types
        Errors of the handler after which the port is not tried again before
        ``reconnect_max_s``: the far end answered and refused.
    """

    name = "wristband link"

    def __init__(
        self,
        port: str,
        baud: int,
        handler: LinkHandler,
        *,
        reconnect_max_s: float = 2.0,
        refusals: tuple[type[Exception], ...] = (),
    ) -> None:
        self.port = port
        self.baud = baud
        self._handler = handler
        self._reconnect_max_s = reconnect_max_s
        self._refusals = refusals
        self._serial: serial.Serial | None = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._wake_r = self._wake_w = -1

    @property
    def connected(self) -> bool:
        """The port is open."""
        return self._serial is not None

    def connect(self) -> None:
        """Open the port (no thread yet: :meth:`cycle` runs on the caller's until
        :meth:`start`); :class:`~labkit.devices.wristband.WristbandError` when it cannot."""
        if self._wake_r < 0:
            self._wake_r, self._wake_w = os.pipe()
            os.set_blocking(self._wake_r, False)
            os.set_blocking(self._wake_w, False)
        if self._serial is None:
            self._serial = self._open()

    def start(self) -> None:
        """Serve the port from the link's thread from now on."""
        if self._thread is not None:
            return
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name="wristband-io", daemon=True)
        self._thread.start()

    def close(self) -> None:
        """Stop the thread (which writes the handler's last bytes), close the port."""
        self._stop.set()
        self.wake()
        if self._thread is not None:
            self._thread.join(timeout=5)
        self._thread = None
        self._close_port()
        for fd in (self._wake_r, self._wake_w):
            if fd >= 0:
                os.close(fd)
        self._wake_r = self._wake_w = -1

    def wake(self) -> None:
        """Cut the thread's wait short (from any thread)."""
        # try/except rather than contextlib.suppress: this may run on the control loop.
        try:  # noqa: SIM105
            os.write(self._wake_w, b"!")
        except (BlockingIOError, OSError):
            pass  # already awake (pipe full) or closing

    def cycle(self) -> None:
        """Wait up to the handler's ``wait_s()`` for bytes or a wake-up, hand the handler what
        came, write what it returns. Raises what the port or the handler raise."""
        port = self._serial
        if port is None:
            raise WristbandError(f"the wristband port {self.port} is not open")
        fd = port.fileno()
        ready, _, _ = select.select([fd, self._wake_r], [], [], self._handler.wait_s())
        if self._wake_r in ready:
            with contextlib.suppress(BlockingIOError):
                os.read(self._wake_r, 4096)
        # Ask the port as well as select: a thread that waited long for the CPU after select
        # timed out (a loaded machine, a stopped process) would otherwise hand the handler
        # nothing, at a late time, with the device's frames sitting in the buffer: a silence
        # or an ACK timeout that never was.
        waiting = port.in_waiting
        data = port.read(waiting or 1) if waiting or fd in ready else b""
        out = self._handler.exchange(data)
        if out:
            port.write(out)

    # -- the thread -------------------------------------------------------------------------
    def _run(self) -> None:
        backoff = FIRST_BACKOFF_S
        while not self._stop.is_set():
            if self._serial is None:
                self._handler.retrying()
                try:
                    self._serial = self._open()
                except WristbandError:
                    self._pause(backoff)
                    backoff = min(backoff * 2, self._reconnect_max_s)
                    continue
                self._handler.opened()
                continue
            try:
                self.cycle()
            except self._refusals as error:
                self._drop(str(error))
                backoff = FIRST_BACKOFF_S
                self._pause(self._reconnect_max_s)
            except Exception as error:
                if self._stop.is_set():
                    break
                established = self._handler.connected
                self._drop(f"{type(error).__name__}: {error}")
                if established:
                    backoff = FIRST_BACKOFF_S
                else:  # the handshake after opening failed: wait as for a port that failed
                    self._pause(backoff)
                    backoff = min(backoff * 2, self._reconnect_max_s)
        port = self._serial
        if port is not None:
            # Leave the device safe: its pattern stops and its squeeze is released.
            with contextlib.suppress(Exception):
                out = self._handler.closing()
                if out:
                    port.write(out)

    def _drop(self, reason: str) -> None:
        self._close_port()
        self._handler.lost(reason)

    def _pause(self, seconds: float) -> None:
        if self._wake_r >= 0:
            select.select([self._wake_r], [], [], seconds)
            with contextlib.suppress(BlockingIOError, OSError):
                os.read(self._wake_r, 4096)

    def _open(self) -> serial.Serial:
        try:
            port = serial.Serial(self.port, self.baud, timeout=0, write_timeout=1.0, exclusive=True)
        except (serial.SerialException, OSError, ValueError) as error:
            raise open_error(self.port, error) from None
        port.reset_input_buffer()
        return port

    def _close_port(self) -> None:
        if self._serial is not None:
            with contextlib.suppress(Exception):
                self._serial.close()
        self._serial = None

"""A wristband twin that speaks wire protocol v1 in bytes, and can sit at the far end of a pty.

:class:`WireTwin` is the firmware's behaviour (``firmware/core``) in Python: bytes in, frames
out, ``tick(now_ms)`` to advance its patterns (timelines from the shared pattern table), and the
same fail-safes (host silence, a burst of bad frames, an oversized line). :class:`PtyTwin` serves
it on a pseudo-terminal from a thread, so that :class:`~labkit.devices.wristband_serial.
SerialWristband` talks to it exactly as to the emulated AVR image or to the device.

Examples
--------
>>> from labkit.devices.wristband_wire import decode, encode
>>> twin = WireTwin(now_ms=0)
>>> lines = twin.feed(encode(1, "PLAY", "all_on", 9, 0, 100), now_ms=5) + twin.tick(106)
>>> [decode(x).command for x in lines]
['BOOT', 'ACK', 'DONE']
"""

from __future__ import annotations

import os
import select
import threading
import time
import tty
from pathlib import Path

from labkit.devices.wristband_patterns import PatternTable
from labkit.devices.wristband_wire import HOST_LINE_MAX, FrameError, decode, encode
from labkit.errors import DeviceError

__all__ = ["PtyTwin", "WireTwin"]


class WireTwin:
    """The firmware's protocol engine in Python (no motors: the timelines say what they do).

    Parameters
    ----------
    now_ms : int
        The twin's clock at boot, ms.
    table : PatternTable, optional
        The pattern table (labkit's copy by default).
    protocol : int
        The protocol version to announce (another value lets tests see a refusal).
    firmware : str
        The firmware version to announce.
    hello : dict, optional
        ``HELLO`` reply fields to announce instead of the twin's own (``{"hb": "-5"}``: lets
        tests see a malformed reply refused).
    """

    def __init__(
        self,
        *,
        now_ms: int = 0,
        table: PatternTable | None = None,
        protocol: int = 1,
        firmware: str = "1.0.0-twin",
        hello: dict[str, str] | None = None,
    ) -> None:
        self.table = table if table is not None else PatternTable.load()
        self.protocol = protocol
        self.firmware = firmware
        self._hello_overrides = dict(hello or {})
        self._boot_ms = now_ms
        self._line = bytearray()
        self._discarding = False
        self._out: list[bytes] = []
        self._last_rx_ms = now_ms
        self._host_seen = False
        self._silence_tripped = False
        self._bad_run = 0
        self._playing: int | None = None  # seq
        self._ends_ms = 0
        #: Fail-safe reasons in the order they tripped (for tests).
        self.safe_events: list[str] = []
        #: Every PLAY accepted: (seq, pattern, power, squeeze_ms, pattern_ms, at_ms).
        self.played: list[tuple[int, str, int, int, int, int]] = []
        self._reply(0, "BOOT", f"fw={firmware}", f"proto={protocol}")

    def _reply(self, seq: int, command: str, *args: object) -> None:
        self._out.append(encode(seq, command, *args))

    def _take(self) -> list[bytes]:
        out, self._out = self._out, []
        return out

    def _failsafe(self, reason: str) -> None:
        seq = self._playing if self._playing is not None else 0
        self._playing = None
        self.safe_events.append(reason)
        self._reply(seq, "SAFE", reason)

    def _bad(self, seq: int, code: str) -> None:
        self._reply(seq, "ERR", code)
        self._bad_run += 1
        if self._bad_run == self.table.bad_frame_burst:
            self._failsafe("burst")

    def _preempt_and_ack(self, seq: int) -> None:
        if self._playing is not None:
            self._reply(self._playing, "PRE", seq)
            self._playing = None
        self._reply(seq, "ACK")

    def feed(self, data: bytes, now_ms: int) -> list[bytes]:
        """Receive ``data``; return the frames the twin sends in answer."""
        for byte in data:
            if byte == 0x0A:
                if not self._discarding and self._line:
                    self._handle(bytes(self._line).rstrip(b"\r"), now_ms)
                self._line.clear()
                self._discarding = False
            elif not self._discarding:
                if len(self._line) >= HOST_LINE_MAX:
                    self._discarding = True
                    self._line.clear()
                    self._reply(0, "ERR", "OVERSIZE")
                    self._failsafe("oversize")
                else:
                    self._line.append(byte)
        return self._take()

    def _handle(self, raw: bytes, now_ms: int) -> None:
        try:
            frame = decode(raw)
        except FrameError as error:
            self._bad(0, error.code)
            return
        self._host_seen, self._silence_tripped, self._last_rx_ms = True, False, now_ms
        if frame.version != 1:
            self._bad(frame.seq, "VERSION")
            return
        cmd, args, seq = frame.command, frame.args, frame.seq
        if cmd == "PING" and not args:
            self._reply(seq, "PONG", now_ms - self._boot_ms)
        elif cmd == "HELLO" and not args:
            fields = {
                "fw": self.firmware,
                "proto": str(self.protocol),
                "motors": str(self.table.motors),
                "caps": "pwm,squeeze,stop",
                "hb": str(self.table.heartbeat_timeout_ms),
                "table": self.table.crc_hex,
                "target": "twin",
                **self._hello_overrides,
            }
            self._reply(seq, "HELLO", *(f"{k}={v}" for k, v in fields.items()))
        elif cmd == "PLAY":
            try:
                if len(args) != 4 or not all(a.isdigit() for a in args[1:]):
                    raise ValueError
                power, squeeze_ms, pattern_ms = (int(a) for a in args[1:])
                self.table.check_command(args[0], power, squeeze_ms, pattern_ms)
            except (ValueError, DeviceError):
                self._bad(seq, "ARG")
                return
            self._preempt_and_ack(seq)
            timeline = self.table.timeline(args[0], squeeze_ms=squeeze_ms, pattern_ms=pattern_ms)
            self._playing, self._ends_ms = seq, now_ms + 1 + timeline.end_ms  # starts next tick
            self.played.append((seq, args[0], power, squeeze_ms, pattern_ms, now_ms))
        elif cmd == "STOP" and not args:
            self._preempt_and_ack(seq)
        elif cmd in ("PING", "HELLO", "STOP"):
            self._bad(seq, "ARG")
            return
        else:
            self._bad(seq, "UNKNOWN")
            return
        self._bad_run = 0

    def tick(self, now_ms: int) -> list[bytes]:
        """Advance to ``now_ms``; return the frames sent meanwhile (DONE, SAFE)."""
        if (
            self._host_seen
            and not self._silence_tripped
            and now_ms - self._last_rx_ms > self.table.heartbeat_timeout_ms
        ):
            self._silence_tripped = True
            self._failsafe("silence")
        if self._playing is not None and now_ms >= self._ends_ms:
            self._reply(self._playing, "DONE")
            self._playing = None
        return self._take()


class PtyTwin:
    """A :class:`WireTwin` served on a pseudo-terminal by a thread, ticking every millisecond.

    ``with PtyTwin() as twin: SerialWristband(twin.path, ...)``. ``link`` makes a symlink to the
    pty (so a restarted twin is found at the same path, as ``rfcomm`` keeps ``/dev/rfcomm0``).
    """

    def __init__(self, *, link: str | Path | None = None, **twin_options: object) -> None:
        self._options = twin_options
        self._link = Path(link) if link is not None else None
        self._stop = threading.Event()
        self._reboot = threading.Event()
        self._thread: threading.Thread | None = None
        self._master = self._slave = -1
        self.twin: WireTwin | None = None
        self.path = ""

    def start(self) -> PtyTwin:
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)
        self.path = os.ttyname(self._slave)
        if self._link is not None:
            self._link.unlink(missing_ok=True)
            self._link.symlink_to(self.path)
        self.twin = WireTwin(now_ms=self._now_ms(), **self._options)  # type: ignore[arg-type]
        self._stop.clear()
        self._thread = threading.Thread(target=self._serve, name="wristband-twin", daemon=True)
        self._thread.start()
        return self

    @staticmethod
    def _now_ms() -> int:
        return time.monotonic_ns() // 1_000_000

    def reboot(self) -> None:
        """Restart the twin as a device reset would: state lost, a BOOT frame sent."""
        self._reboot.set()

    def _serve(self) -> None:
        twin = self.twin
        if twin is None:
            raise RuntimeError("PtyTwin._serve runs only after start()")
        out = twin.tick(self._now_ms())
        while not self._stop.is_set():
            if self._reboot.is_set():
                self._reboot.clear()
                twin = self.twin = WireTwin(now_ms=self._now_ms(), **self._options)  # type: ignore[arg-type]
                out += twin.tick(self._now_ms())
            if out:
                os.write(self._master, b"".join(out))
            ready, _, _ = select.select([self._master], [], [], 0.001)
            now = self._now_ms()
            out = twin.feed(os.read(self._master, 4096), now) if ready else []
            out += twin.tick(now)

    def stop(self) -> None:
        """Stop serving and close the pty (the driver sees the device vanish)."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2)
        for fd in (self._master, self._slave):
            if fd >= 0:
                os.close(fd)
        self._master = self._slave = -1
        if self._link is not None:
            self._link.unlink(missing_ok=True)

    def __enter__(self) -> PtyTwin:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

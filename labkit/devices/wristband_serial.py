"""The wristband over a serial port: wire protocol v1 (``firmware/PROTOCOL.md``) on pyserial.

:class:`SerialWristband` talks to anything that speaks the protocol on a serial device:
``/dev/rfcomm0`` (Bluetooth SPP), ``/dev/ttyUSB0``, or a pseudo-terminal with the emulated AVR
image (``firmware/emu``), the native core (``firmware/build/native/wristband_pty``) or labkit's
Python twin (:mod:`labkit.devices.wristband_twin`) at its far end. The driver code is the same
for all of them.

* :meth:`~SerialWristband.connect` opens the port and does ``HELLO``; a device that speaks
  another protocol version, or does not answer, is refused with a one-line error.
* :meth:`~SerialWristband.play` never blocks the control loop: it appends the command to a
  queue (a few µs, no system call; ``labkit bench wristband``), which the I/O thread looks at
  every millisecond. The I/O thread writes the frame, sends a ``PING`` every ``heartbeat_s``
  of link silence (the firmware's fail-safe trips after 1 s without one), reads every reply,
  and reconnects with backoff when the device vanishes or resets.
* What the device says comes back through :meth:`~SerialWristband.poll` as
  :class:`~labkit.devices.wristband.WristbandEvent` values: ``ack`` (with the command → ACK
  latency), ``finished`` (``DONE``), ``preempted`` (``PRE``), ``failed`` (``ERR``, a fail-safe
  that cut the pattern, a reset or a lost link), ``timeout`` (no ``ACK`` in time), ``fault``
  and ``status`` (link events).
* Every frame sent and received is kept for :meth:`~SerialWristband.take_frames`, the payloads
  of ``/wristband/frames``.
"""

from __future__ import annotations

import contextlib
import os
import select
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Any

from labkit.clock import Clock, WallClock
from labkit.devices.views import HapticCue
from labkit.devices.wristband import (
    Wristband,
    WristbandError,
    WristbandEvent,
    WristbandEventKind,
)
from labkit.devices.wristband_patterns import PatternTable
from labkit.devices.wristband_wire import (
    DEVICE_LINE_MAX,
    PROTOCOL_VERSION,
    Frame,
    FrameError,
    LineSplitter,
    decode,
    encode,
)

__all__ = [
    "DeviceInfo",
    "SerialWristband",
    "WristbandVersionError",
    "parse_port_spec",
    "ping_wristband",
]

DEFAULT_BAUD = 115200
# How often the I/O thread looks at the queue of commands play() fills, seconds.
_POLL_S = 0.001


class WristbandVersionError(WristbandError):
    """The device answered HELLO with a protocol version this labkit does not speak."""


def parse_port_spec(spec: str) -> tuple[str, int]:
    """``"PORT[@BAUD]"`` → ``(port, baud)``; 115200 baud when none is given.

    >>> parse_port_spec("/dev/rfcomm0"), parse_port_spec("/dev/ttyUSB0@57600")
    (('/dev/rfcomm0', 115200), ('/dev/ttyUSB0', 57600))
    """
    port, at, baud = spec.rpartition("@")
    if not at:
        return spec, DEFAULT_BAUD
    if not port or not baud.isdigit() or int(baud) <= 0:
        raise WristbandError(f"wristband port {spec!r}: expected PORT or PORT@BAUD "
                             "(e.g. /dev/rfcomm0 or /dev/ttyUSB0@115200)")
    return port, int(baud)


@dataclass(frozen=True, slots=True)
class DeviceInfo:
    """What the device said in HELLO.

    Attributes
    ----------
    firmware : str
        Firmware version (``fw=``).
    protocol : int
        Wire protocol version (``proto=``).
    motors : int
        Vibrotactors.
    capabilities : tuple of str
        ``caps=`` (``pwm``, ``squeeze``, ``stop``).
    heartbeat_timeout_ms : int
        The device's fail-safe timeout for host silence, ms.
    table_crc : str
        CRC-16 of the pattern table the image was built from.
    target : str
        ``avr``, ``esp32``, ``native``, ``twin``.
    table_matches : bool
        Whether ``table_crc`` equals labkit's own copy's.
    """

    firmware: str
    protocol: int
    motors: int
    capabilities: tuple[str, ...]
    heartbeat_timeout_ms: int
    table_crc: str
    target: str
    table_matches: bool

    def as_dict(self) -> dict[str, Any]:
        return {"firmware": self.firmware, "protocol": self.protocol, "motors": self.motors,
                "capabilities": list(self.capabilities),
                "heartbeat_timeout_ms": self.heartbeat_timeout_ms, "table_crc": self.table_crc,
                "target": self.target, "table_matches": self.table_matches}


@dataclass(slots=True)
class _Sent:
    cid: int
    seq: int
    pattern: str
    queued_ns: int
    sent_ns: int
    acked: bool = False


class SerialWristband(Wristband):
    """The wristband on a serial port (any pyserial port, a pty included).

    Parameters
    ----------
    port : str
        Device path, e.g. ``/dev/rfcomm0``.
    clock : Clock, optional
        The session clock (a wall clock; events and frames are stamped with it).
    baud : int
        Baud rate (115200: the firmware's).
    squeeze_s, pattern_s : float
        The protocol's haptic durations, seconds: tightening, and the pattern's length
        (the table's timeline is rescaled to it; 0 = the table's own length).
    power : int
        The protocol's haptic power 0–9 (duty = power / 9).
    connect_timeout_s : float
        How long :meth:`connect` (and each reconnection) waits for HELLO's reply, seconds.
    ack_timeout_s : float
        A command not acknowledged within this time yields a ``timeout`` event, seconds.
    heartbeat_s : float
        A ``PING`` is sent after this much time without any frame sent, seconds (must be well
        under the firmware's 1 s fail-safe timeout).
    silence_s : float
        Nothing received for this long while pinging: the link is treated as lost, seconds.
    reconnect_max_s : float
        The longest wait between reconnection attempts (backoff doubles from 0.1 s), seconds.
    """

    def __init__(
        self,
        port: str,
        *,
        clock: Clock | None = None,
        baud: int = DEFAULT_BAUD,
        squeeze_s: float = 1.0,
        pattern_s: float = 0.0,
        power: int = 9,
        connect_timeout_s: float = 2.0,
        ack_timeout_s: float = 0.5,
        heartbeat_s: float = 0.25,
        silence_s: float = 3.0,
        reconnect_max_s: float = 2.0,
        table: PatternTable | None = None,
    ) -> None:
        self.port = port
        self.baud = baud
        self._clock: Clock = clock if clock is not None else WallClock()
        self.table = table if table is not None else PatternTable.load()
        self.squeeze_ms = round(squeeze_s * 1000)
        self.pattern_ms = round(pattern_s * 1000)
        self.power = power
        # A bad setting is an error now, not a refused frame later.
        self.table.check_command("off", power, self.squeeze_ms, self.pattern_ms)
        if not 0 < heartbeat_s < self.table.heartbeat_timeout_ms / 1000:
            raise WristbandError(
                f"heartbeat_s must be in (0, {self.table.heartbeat_timeout_ms / 1000}) s, the "
                f"firmware's silence timeout; got {heartbeat_s}")
        self._connect_timeout_ns = round(connect_timeout_s * 1e9)
        self._ack_timeout_ns = round(ack_timeout_s * 1e9)
        self._heartbeat_ns = round(heartbeat_s * 1e9)
        self._silence_ns = round(silence_s * 1e9)
        self._reconnect_max_s = reconnect_max_s
        self._serial: Any = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._wake_r = self._wake_w = -1
        self._outbox: deque[tuple[int, str, int, int, int, int]] = deque()
        self._events: deque[WristbandEvent] = deque()
        self._raw: deque[bytes] = deque()
        self._frames: deque[tuple[int, dict[str, Any]]] = deque(maxlen=50_000)
        self._sent: dict[int, _Sent] = {}          # by seq, until DONE / PRE / failure
        self._seq = 0
        self._next_id = 0
        self._link_up = False
        self._opened = False
        self._last_tx_ns = 0
        self._last_rx_ns = 0
        self._splitter = LineSplitter(DEVICE_LINE_MAX)
        self._handshaking = False
        #: What the device said in its latest HELLO (None before :meth:`connect`).
        self.info: DeviceInfo | None = None
        #: Latest PING → PONG round trip, nanoseconds.
        self.latency_ns: int | None = None
        #: Latest delay from play() to the frame's write, nanoseconds.
        self.queue_delay_ns: int | None = None
        #: Link losses and device resets since connect().
        self.reconnects = 0

    # -- life cycle -------------------------------------------------------------------------
    @property
    def connected(self) -> bool:
        return self._opened and self._link_up

    @property
    def pending(self) -> int:
        return len(self._outbox) + sum(1 for s in self._sent.values() if not s.acked)

    def connect(self) -> None:
        if self._opened:
            return
        self._serial = self._open()
        try:
            self._handshake()
        except BaseException:
            self._close_port()
            raise
        self._wake_r, self._wake_w = os.pipe()
        os.set_blocking(self._wake_r, False)
        os.set_blocking(self._wake_w, False)
        self._stop.clear()
        self._opened = True
        self._link_up = True
        self._status("connected", f"{self.port}: {self._describe()}")
        self._thread = threading.Thread(target=self._run, name="wristband-io", daemon=True)
        self._thread.start()

    def close(self) -> None:
        if not self._opened:
            return
        if self._link_up:
            self.stop_all()
        self._stop.set()
        self._wake()
        if self._thread is not None:
            self._thread.join(timeout=5)
        self._thread = None
        self._opened = False
        self._link_up = False
        self._close_port()
        for fd in (self._wake_r, self._wake_w):
            if fd >= 0:
                os.close(fd)
        self._wake_r = self._wake_w = -1

    # -- the loop thread's side: enqueue and poll, never block ------------------------------
    def play(self, cue: HapticCue) -> int:
        """Queue ``cue``'s pattern (a squeeze, then the prompt's pattern); return its id."""
        pattern = cue.prompt_id
        if pattern not in self.table.patterns:
            raise WristbandError(f"the wristband has no pattern {pattern!r}; "
                                 f"it knows {', '.join(self.table.patterns)}")
        return self.play_pattern(pattern)

    def play_pattern(self, pattern: str, *, power: int | None = None,
                     squeeze_ms: int | None = None, pattern_ms: int | None = None) -> int:
        """Queue ``PLAY pattern`` (defaults: the driver's power and durations); return its id."""
        if not self._opened:
            raise WristbandError("wristband is not connected; call connect() before play()")
        cid = self._next_id
        self._next_id += 1
        # No wake-up call here: a write to the wake pipe releases the GIL to the I/O thread and
        # cost the loop thread 12-30 µs a call; the I/O thread looks at the queue every ms.
        self._outbox.append((cid, pattern, self.power if power is None else power,
                             self.squeeze_ms if squeeze_ms is None else squeeze_ms,
                             self.pattern_ms if pattern_ms is None else pattern_ms,
                             self._clock.now_ns()))
        return cid

    def stop_all(self) -> None:
        if not self._opened:
            return
        self._outbox.append((-1, "", 0, 0, 0, self._clock.now_ns()))
        self._wake()

    def poll(self) -> list[WristbandEvent]:
        events = self._events
        if not events:
            return []
        out = []
        while events:
            out.append(events.popleft())
        return out

    def send_raw(self, data: bytes) -> None:
        """Write ``data`` to the device as it is, from the I/O thread (diagnostics and tests:
        a bad checksum, an oversized line). What comes back arrives as usual."""
        if not self._opened:
            raise WristbandError("wristband is not connected; call connect() first")
        self._raw.append(bytes(data))
        self._wake()

    def take_frames(self) -> list[tuple[int, dict[str, Any]]]:
        """``(t_ns, payload)`` of every frame since the last call, oldest first: the messages
        of ``/wristband/frames`` (schema ``labkit.WristbandFrame``), session clock."""
        frames = self._frames
        out = []
        while frames:
            out.append(frames.popleft())
        return out

    # -- internals --------------------------------------------------------------------------
    def _wake(self) -> None:
        # try/except rather than contextlib.suppress: this runs on the loop thread in play().
        try:  # noqa: SIM105
            os.write(self._wake_w, b"!")
        except (BlockingIOError, OSError):
            pass  # already awake (pipe full) or closing

    def _open(self) -> Any:
        import serial

        try:
            port = serial.Serial(self.port, self.baud, timeout=0, write_timeout=1.0,
                                 exclusive=True)
        except (serial.SerialException, OSError, ValueError) as error:
            raise WristbandError(
                f"cannot open the wristband port {self.port}: {error}; check the path "
                "(labkit wristband ping PORT), the cable or `rfcomm bind`, and that no other "
                "program has it open") from None
        port.reset_input_buffer()
        return port

    def _close_port(self) -> None:
        if self._serial is not None:
            with contextlib.suppress(Exception):
                self._serial.close()
        self._serial = None

    def _describe(self) -> str:
        i = self.info
        if i is None:
            return "no HELLO"
        return (f"firmware {i.firmware} ({i.target}), protocol {i.protocol}, {i.motors} motors"
                + ("" if i.table_matches else f", pattern table {i.table_crc} differs from "
                   f"labkit's {self.table.crc_hex}"))

    def _next_seq(self) -> int:
        self._seq = self._seq % 65535 + 1
        return self._seq

    def _record(self, direction: str, line: str, frame: Frame | None,
                error: FrameError | None = None) -> None:
        payload: dict[str, Any] = {"direction": direction, "line": line, "ok": frame is not None}
        if frame is not None:
            payload.update(version=frame.version, seq=frame.seq, command=frame.command,
                           args=list(frame.args))
        if error is not None:
            payload["error"] = error.code
        self._frames.append((self._clock.now_ns(), payload))

    def _write(self, seq: int, command: str, *args: object) -> int:
        data = encode(seq, command, *args)
        self._serial.write(data)
        now = self._clock.now_ns()
        self._last_tx_ns = now
        self._record("tx", data[:-1].decode("ascii"),
                     Frame(PROTOCOL_VERSION, seq, command, tuple(str(a) for a in args),
                           data[:-1].decode("ascii")))
        return now

    def _read_frames(self) -> list[Frame]:
        data = self._serial.read(self._serial.in_waiting or 1)
        frames = []
        for raw in self._splitter.feed(data):
            self._last_rx_ns = self._clock.now_ns()
            try:
                frame = decode(raw)
            except FrameError as error:
                self._record("rx", error.line, None, error)
                if not self._handshaking:  # the tail of an old line when the port opened
                    self._fault("bad_frame", str(error), severity="warning")
                continue
            self._record("rx", frame.line, frame)
            frames.append(frame)
        return frames

    def _handshake(self) -> None:
        self._handshaking = True
        try:
            self._hello()
        finally:
            self._handshaking = False

    def _hello(self) -> None:
        seq = self._next_seq()
        self._write(seq, "HELLO")
        deadline = time.monotonic_ns() + self._connect_timeout_ns
        fd = self._serial.fileno()
        while True:
            left = deadline - time.monotonic_ns()
            if left <= 0:
                raise WristbandError(
                    f"no HELLO reply from {self.port} within {self._connect_timeout_ns / 1e9:g} s "
                    f"at {self.baud} baud; is it a labkit wristband (firmware/), powered, at "
                    "this baud rate?")
            select.select([fd], [], [], left / 1e9)
            for frame in self._read_frames():
                if frame.command == "HELLO" and frame.seq == seq:
                    self._accept_hello(frame)
                    return
                if frame.command == "ERR" and frame.seq == seq and frame.args[:1] == ("VERSION",):
                    raise WristbandVersionError(
                        f"{self.port} refused protocol version {PROTOCOL_VERSION} (ERR VERSION); "
                        "flash it with labkit's firmware/ (make -C firmware avr)")

    def _accept_hello(self, frame: Frame) -> None:
        f = frame.fields()
        try:
            proto = int(f.get("proto", "0"))
        except ValueError:
            proto = 0
        if proto != PROTOCOL_VERSION:
            raise WristbandVersionError(
                f"{self.port} speaks wristband protocol version {f.get('proto', '?')} "
                f"(firmware {f.get('fw', '?')}); labkit needs version {PROTOCOL_VERSION}: "
                "flash it with labkit's firmware/ or use a matching labkit")
        try:
            self.info = DeviceInfo(
                firmware=f.get("fw", "?"), protocol=proto, motors=int(f.get("motors", "0")),
                capabilities=tuple(c for c in f.get("caps", "").split(",") if c),
                heartbeat_timeout_ms=int(f.get("hb", "0")), table_crc=f.get("table", ""),
                target=f.get("target", "?"),
                table_matches=f.get("table", "") == self.table.crc_hex)
        except ValueError:
            raise WristbandError(f"{self.port}: malformed HELLO reply {frame.line!r}") from None
        if not self.info.table_matches:
            self._fault("table_mismatch", self._describe(), severity="warning")

    def _event(self, kind: WristbandEventKind, cid: int, latency_ns: int | None = None,
               detail: str = "") -> None:
        self._events.append(WristbandEvent(kind, cid, self._clock.now_ns(),
                                           latency_ns=latency_ns, detail=detail))

    def _status(self, status: str, detail: str) -> None:
        self._event("status", -1, detail=f"{status}: {detail}")

    def _fault(self, code: str, detail: str, *, severity: str = "error") -> None:
        self._event("fault", -1, detail=f"{code}: {detail}" if detail else code)

    def _fail_all(self, reason: str) -> None:
        for sent in list(self._sent.values()):
            self._event("failed", sent.cid, detail=reason)
        self._sent.clear()
        while self._outbox:
            cid = self._outbox.popleft()[0]
            if cid >= 0:
                self._event("failed", cid, detail=reason)

    # -- the I/O thread ---------------------------------------------------------------------
    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                if self._serial is None:
                    self._reconnect()
                    continue
                self._cycle()
            except WristbandVersionError as error:
                self._fault("version", str(error))
                self._lose_link(str(error))
                self._backoff_wait(self._reconnect_max_s)
            except Exception as error:
                if self._stop.is_set():
                    break
                self._lose_link(f"{type(error).__name__}: {error}")
        # Leave the device safe: its pattern stops and its squeeze is released.
        if self._serial is not None and self._link_up:
            with contextlib.suppress(Exception):
                self._flush_outbox()

    def _cycle(self) -> None:
        now = self._clock.now_ns()
        deadline = self._last_tx_ns + self._heartbeat_ns
        for sent in self._sent.values():
            if not sent.acked:
                deadline = min(deadline, sent.sent_ns + self._ack_timeout_ns)
        timeout = min(_POLL_S, max(0.0, (deadline - now) / 1e9))
        ready, _, _ = select.select([self._serial.fileno(), self._wake_r], [], [], timeout)
        if self._wake_r in ready:
            with contextlib.suppress(BlockingIOError):
                os.read(self._wake_r, 4096)
        if self._serial.fileno() in ready:
            for frame in self._read_frames():
                self._handle(frame)
        self._flush_outbox()
        now = self._clock.now_ns()
        for sent in list(self._sent.values()):
            if not sent.acked and now - sent.sent_ns > self._ack_timeout_ns:
                del self._sent[sent.seq]
                self._event("timeout", sent.cid, detail=f"no ACK for seq {sent.seq}")
        if now - self._last_tx_ns >= self._heartbeat_ns:
            self._ping_ns = self._write(self._next_seq(), "PING")
        if self._last_rx_ns and now - self._last_rx_ns > self._silence_ns:
            raise WristbandError(f"no reply from {self.port} for "
                                 f"{(now - self._last_rx_ns) / 1e9:.1f} s")

    def _flush_outbox(self) -> None:
        while self._raw:
            data = self._raw.popleft()
            self._serial.write(data)
            self._last_tx_ns = self._clock.now_ns()
            for raw in data.rstrip(b"\n").split(b"\n"):
                try:
                    frame = decode(raw)
                except FrameError as error:
                    self._record("tx", error.line, None, error)
                else:
                    self._record("tx", frame.line, frame)
        while self._outbox:
            cid, pattern, power, squeeze_ms, pattern_ms, queued_ns = self._outbox.popleft()
            seq = self._next_seq()
            if cid < 0:
                self._write(seq, "STOP")
                continue
            sent_ns = self._write(seq, "PLAY", pattern, power, squeeze_ms, pattern_ms)
            self._sent[seq] = _Sent(cid, seq, pattern, queued_ns, sent_ns)
            self.queue_delay_ns = sent_ns - queued_ns

    def _handle(self, frame: Frame) -> None:
        cmd, seq = frame.command, frame.seq
        sent = self._sent.get(seq)
        if cmd == "ACK" and sent is not None:
            sent.acked = True
            self._event("ack", sent.cid, latency_ns=self._clock.now_ns() - sent.sent_ns)
        elif cmd == "DONE" and sent is not None:
            del self._sent[seq]
            self._event("finished", sent.cid)
        elif cmd == "PRE" and sent is not None:
            del self._sent[seq]
            self._event("preempted", sent.cid, detail=" ".join(frame.args))
        elif cmd == "ERR":
            code = frame.args[0] if frame.args else "?"
            if sent is not None:
                del self._sent[seq]
                self._event("failed", sent.cid, detail=f"ERR {code}")
            self._fault(f"device_err_{code.lower()}", f"the device refused seq {seq}: {code}",
                        severity="warning")
        elif cmd == "SAFE":
            reason = frame.args[0] if frame.args else "?"
            if sent is not None:
                del self._sent[seq]
                self._event("failed", sent.cid, detail=f"fail-safe: {reason}")
            self._fault(f"failsafe_{reason}", "the device's fail-safe turned every motor off")
        elif cmd == "PONG":
            if getattr(self, "_ping_ns", None) is not None:
                self.latency_ns = self._clock.now_ns() - self._ping_ns
        elif cmd == "BOOT":
            # The device restarted (power, watchdog, reset): what it was playing is gone.
            self.reconnects += 1
            self._fail_all("device reset")
            self._fault("device_reset", f"{self.port} restarted ({' '.join(frame.args)})")
            self._handshake()
            self._status("reconnected", f"{self.port}: {self._describe()}")

    def _lose_link(self, reason: str) -> None:
        was_up = self._link_up
        self._link_up = False
        self._close_port()
        self._fail_all("link lost")
        if was_up:
            self.reconnects += 1
            self._fault("link_lost", f"{self.port}: {reason}")
            self._status("reconnecting", self.port)
        self._backoff = 0.1

    def _backoff_wait(self, seconds: float) -> None:
        if self._wake_r >= 0:
            select.select([self._wake_r], [], [], seconds)
            with contextlib.suppress(BlockingIOError, OSError):
                os.read(self._wake_r, 4096)

    def _reconnect(self) -> None:
        backoff = getattr(self, "_backoff", 0.1)
        # Commands played while the link is down fail at once rather than wait for it.
        self._fail_all("link down")
        try:
            self._serial = self._open()
            self._splitter = LineSplitter(DEVICE_LINE_MAX)
            self._last_rx_ns = 0
            self._handshake()
        except WristbandVersionError:
            self._close_port()
            raise
        except WristbandError:
            self._close_port()
            self._backoff = min(backoff * 2, self._reconnect_max_s)
            self._backoff_wait(backoff)
            return
        self._link_up = True
        self._last_rx_ns = self._clock.now_ns()
        self._status("reconnected", f"{self.port}: {self._describe()}")


def ping_wristband(spec: str, *, pattern: str | None = None, connect_timeout_s: float = 2.0,
                   timeout_s: float = 30.0) -> dict[str, Any]:
    """Connect to ``PORT[@BAUD]``, PING, optionally play ``pattern``; what happened, as a dict.

    Returns
    -------
    dict
        ``port``, ``baud``, ``firmware``, ``protocol``, ``motors``, ``capabilities``,
        ``target``, ``table_crc``, ``table_matches``, ``ping_ms`` (PING → PONG, ms), and with a
        pattern: ``pattern``, ``ack_latency_ms`` (PLAY → ACK, ms, or None), ``done`` (whether
        DONE came) and ``detail`` (why not).
    """
    port, baud = parse_port_spec(spec)
    with SerialWristband(port, baud=baud, connect_timeout_s=connect_timeout_s,
                         squeeze_s=0.2, ack_timeout_s=2.0) as band:
        assert band.info is not None
        report: dict[str, Any] = {"port": port, "baud": baud, **band.info.as_dict()}
        deadline = time.monotonic() + timeout_s
        while band.latency_ns is None and time.monotonic() < deadline:
            time.sleep(0.01)  # the I/O thread pings after heartbeat_s of silence
        report["ping_ms"] = None if band.latency_ns is None else band.latency_ns / 1e6
        if pattern is not None:
            band.table.pattern(pattern)  # an unknown name: one clear error, before sending
            cid = band.play_pattern(pattern)
            report.update(pattern=pattern, ack_latency_ms=None, done=False, detail="")
            ended = False
            while not ended and time.monotonic() < deadline:
                for event in band.poll():
                    if event.command_id != cid:
                        continue
                    if event.kind == "ack" and event.latency_ns is not None:
                        report["ack_latency_ms"] = event.latency_ns / 1e6
                    elif event.kind == "finished":
                        report["done"], ended = True, True
                    elif event.kind in ("failed", "timeout", "preempted"):
                        report["detail"], ended = event.detail or event.kind, True
                time.sleep(0.005)
            if not ended:
                report["detail"] = f"no DONE within {timeout_s:g} s"
    return report

"""The host's side of a conversation with a wristband (wire protocol v1), with no I/O at all.

:class:`WristbandSession` is to :class:`~labkit.devices.wristband_serial.SerialWristband` what
``firmware/core/wb_device.c`` is to the firmware's targets: the whole protocol and nothing that
waits. It keeps the ``HELLO`` handshake, the sequence numbers, which command each ``ACK``,
``DONE``, ``PRE``, ``ERR`` or ``SAFE`` answers, the acknowledgement timeouts, the heartbeat
(a ``PING`` after ``heartbeat_s`` of host silence: the firmware's fail-safe trips after 1 s
without a frame), the device's resets (``BOOT``), the fault log and the record of every frame.

Whoever owns the port drives it: it hands over the bytes read (:meth:`~WristbandSession.
receive`), the commands to send (:meth:`~WristbandSession.play`, :meth:`~WristbandSession.
stop`, :meth:`~WristbandSession.send_raw`) and the passing of time (:meth:`~WristbandSession.
tick`), and takes back the bytes to write (:meth:`~WristbandSession.take_output`), the
:class:`~labkit.devices.wristband.WristbandEvent` values (:meth:`~WristbandSession.
take_events`) and the frames of ``/wristband/frames`` (:meth:`~WristbandSession.take_frames`).
Every time is an explicit ``now_ns`` (session clock, nanoseconds): the session reads no clock,
starts no thread and touches no port, so a test drives it frame by frame at the times it likes.
When the conversation cannot go on (no ``HELLO`` reply, another protocol version, a silent
device), :meth:`~WristbandSession.receive` or :meth:`~WristbandSession.tick` raises, and the
owner drops the link and says so with :meth:`~WristbandSession.link_lost`.

Examples
--------
>>> from labkit.devices.wristband_wire import decode, encode
>>> table = PatternTable.load()
>>> s = WristbandSession(table, port="/dev/rfcomm0")
>>> s.open(now_ns=0)
>>> decode(s.take_output()).command
'HELLO'
>>> s.receive(encode(1, "HELLO", "fw=1.0.0", "proto=1", "motors=6", "caps=pwm,squeeze,stop",
...                  "hb=1000", f"table={table.crc_hex}", "target=twin"), now_ns=4_000_000)
>>> s.up, s.info.target
(True, 'twin')
>>> s.play(0, "test", 9, 200, 0, queued_ns=5_000_000, now_ns=5_000_000)
>>> decode(s.take_output()).line
'1 2 PLAY test 9 200 0*...'
>>> s.receive(encode(2, "ACK"), now_ns=20_000_000)
>>> [(e.kind, e.command_id, e.latency_ns) for e in s.take_events()]
[('status', -1, None), ('ack', 0, 15000000)]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypedDict

from labkit.devices.fault_limiter import FaultLimiter, FaultReport
from labkit.devices.wristband import WristbandError, WristbandEvent, WristbandEventKind
from labkit.devices.wristband_hello import DeviceInfo, HelloError, parse_hello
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
    "FrameRecord",
    "WristbandSession",
    "WristbandVersionError",
]

#: A session that is not open has nothing due before this time (the largest int64).
_NEVER_NS = 2**63 - 1
#: The ``ERR`` codes and ``SAFE`` reasons of protocol v1 (firmware/PROTOCOL.md); any other a
#: device sends is reported as ``other``, so that a device cannot invent fault kinds.
_ERR_CODES = frozenset({"CRC", "SYNTAX", "VERSION", "UNKNOWN", "ARG", "OVERSIZE"})
_SAFE_REASONS = frozenset({"silence", "burst", "oversize"})


class WristbandVersionError(WristbandError):
    """The device answered HELLO with a protocol version this labkit does not speak."""


class FrameRecord(TypedDict, total=False):
    """One message of ``/wristband/frames`` (schema ``labkit.WristbandFrame``): a line as it
    went over the wire and what was parsed from it (``version`` to ``args`` when ``ok``,
    ``error`` when not)."""

    direction: str
    line: str
    ok: bool
    version: int
    seq: int
    command: str
    args: list[str]
    error: str


@dataclass(slots=True)
class _Sent:
    """A PLAY on the wire, until its DONE, PRE or failure."""

    cid: int
    seq: int
    sent_ns: int
    acked: bool = False


@dataclass(frozen=True, slots=True)
class _Command:
    """A command held back while the handshake runs (``cid < 0``: STOP)."""

    cid: int
    pattern: str
    power: int
    squeeze_ms: int
    pattern_ms: int
    queued_ns: int


class WristbandSession:
    """The protocol state of one host ↔ wristband conversation, across the link's reconnections.

    The session is closed until :meth:`open` (the port was opened); it then sends ``HELLO``
    and is *handshaking* until the device's reply, then *ready*. A ``BOOT`` from the device
    (it restarted) fails what it was playing and starts the handshake again; :meth:`link_lost`
    closes the session until the next :meth:`open`. Commands that arrive while handshaking wait
    for the reply; a PLAY while closed fails at once (``failed``, "link down").

    Parameters
    ----------
    table : PatternTable
        The pattern table (its CRC is compared with the device's; its heartbeat timeout bounds
        ``heartbeat_s``).
    port, baud : str, int or None
        Where the device is, for messages only.
    connect_timeout_s : float
        How long the handshake waits for HELLO's reply, seconds.
    ack_timeout_s : float
        A command not acknowledged within this time yields a ``timeout`` event, seconds.
    heartbeat_s : float
        A ``PING`` is sent after this much time without any frame sent, seconds (must be under
        the firmware's silence timeout).
    silence_s : float
        Nothing received for this long while ready: :meth:`tick` raises (the link is lost),
        seconds.
    fault_interval_s : float
        Faults are rate-limited (:class:`~labkit.devices.fault_limiter.FaultLimiter`): the
        first of a kind is reported at once, the next ones of that kind as one ``fault``
        event per this interval with their count, seconds.
    """

    def __init__(
        self,
        table: PatternTable,
        *,
        port: str = "the wristband",
        baud: int | None = None,
        connect_timeout_s: float = 2.0,
        ack_timeout_s: float = 0.5,
        heartbeat_s: float = 0.25,
        silence_s: float = 3.0,
        fault_interval_s: float = 1.0,
    ) -> None:
        if not 0 < heartbeat_s < table.heartbeat_timeout_ms / 1000:
            raise WristbandError(
                f"heartbeat_s must be in (0, {table.heartbeat_timeout_ms / 1000}) s, the "
                f"firmware's silence timeout; got {heartbeat_s}"
            )
        self.table = table
        self.port = port
        self.baud = baud
        self.connect_timeout_ns = round(connect_timeout_s * 1e9)
        self.ack_timeout_ns = round(ack_timeout_s * 1e9)
        self.heartbeat_ns = round(heartbeat_s * 1e9)
        self.silence_ns = round(silence_s * 1e9)
        self._faults = FaultLimiter(max(1, round(fault_interval_s * 1e9)))
        self._open = False
        self._hello_seq: int | None = None  # while handshaking: HELLO's seq
        self._hello_deadline_ns = 0
        self._connected_before = False  # "reconnected" rather than "connected"
        self._splitter = LineSplitter(DEVICE_LINE_MAX)
        self._seq = 0
        self._sent: dict[int, _Sent] = {}  # by seq, until DONE / PRE / failure
        self._unacked = 0  # of _sent: an int, read from other threads
        self._held: list[_Command] = []  # commands waiting for the handshake
        self._held_raw: list[bytes] = []
        self._last_tx_ns = 0
        self._last_rx_ns = 0
        self._ping_ns: int | None = None
        self._output: list[bytes] = []
        self._events: list[WristbandEvent] = []
        self._frames: list[tuple[int, FrameRecord]] = []
        #: Whether a handshake has succeeded since the link last opened (it stays ``True``
        #: while the handshake after a device reset runs).
        self.up = False
        #: What the device said in its latest HELLO (None before the first handshake).
        self.info: DeviceInfo | None = None
        #: Latest PING → PONG round trip, nanoseconds.
        self.latency_ns: int | None = None
        #: Latest delay from queueing a PLAY to its frame, nanoseconds.
        self.queue_delay_ns: int | None = None
        #: Link losses and device resets since the session was made.
        self.reconnects = 0

    # -- state ------------------------------------------------------------------------------
    @property
    def handshaking(self) -> bool:
        """HELLO sent, its reply not yet here."""
        return self._hello_seq is not None

    @property
    def ready(self) -> bool:
        """Open and past the handshake: commands go out as they come."""
        return self._open and self._hello_seq is None

    @property
    def pending(self) -> int:
        """Commands held for the handshake or sent and not yet acknowledged."""
        return len(self._held) + self._unacked

    def describe(self) -> str:
        """The device in a few words (firmware, target, protocol, motors, a table mismatch)."""
        i = self.info
        if i is None:
            return "no HELLO"
        return f"firmware {i.firmware} ({i.target}), protocol {i.protocol}, {i.motors} motors" + (
            ""
            if i.table_matches
            else f", pattern table {i.table_crc} differs from labkit's {self.table.crc_hex}"
        )

    def next_deadline_ns(self) -> int:
        """When :meth:`tick` next has something to do (a HELLO, ACK or heartbeat deadline)."""
        if not self._open:
            return _NEVER_NS
        if self._hello_seq is not None:
            return self._hello_deadline_ns
        deadline = self._last_tx_ns + self.heartbeat_ns
        faults_due = self._faults.next_due_ns()
        if faults_due is not None:
            deadline = min(deadline, faults_due)
        for sent in self._sent.values():
            if not sent.acked:
                deadline = min(deadline, sent.sent_ns + self.ack_timeout_ns)
        return deadline

    # -- what the owner of the port calls ---------------------------------------------------
    def open(self, now_ns: int) -> None:
        """The port is open (first time or again): start the handshake (a HELLO to send)."""
        self._open = True
        self._splitter = LineSplitter(DEVICE_LINE_MAX)
        self._last_rx_ns = 0
        self._start_handshake(now_ns)

    def close(self) -> None:
        """The host ended the conversation: forget what was in flight, report nothing."""
        self._open = self.up = False
        self._hello_seq = None
        self._connected_before = False
        self._sent.clear()
        self._unacked = 0
        self._held.clear()
        self._held_raw.clear()
        self._output.clear()

    def link_lost(self, reason: str, now_ns: int) -> None:
        """The port failed or was dropped: every command in flight fails; faults if it was up."""
        was_up = self.up
        self._open = self.up = False
        self._hello_seq = None
        self._output.clear()  # never written
        self._fail_all("link lost", now_ns)
        self._report_faults(self._faults.due(now_ns, everything=True))
        if was_up:
            self.reconnects += 1
            self._fault("link_lost", f"{self.port}: {reason}", now_ns)
            self._status("reconnecting", self.port, now_ns)

    def receive(self, data: bytes, now_ns: int) -> None:
        """Bytes read from the port: record every line, act on every frame.

        Raises
        ------
        WristbandVersionError
            The device speaks another protocol version (in its HELLO, or ``ERR VERSION``).
        WristbandError
            A malformed HELLO reply.
        """
        if not self._open:
            return
        for raw in self._splitter.feed(data):
            self._last_rx_ns = now_ns
            try:
                frame = decode(raw)
            except FrameError as error:
                self._record(now_ns, "rx", error.line, None, error)
                if self._hello_seq is None:  # handshaking: the tail of an old line, likely
                    self._fault("bad_frame", str(error), now_ns)
                continue
            self._record(now_ns, "rx", frame.line, frame)
            if self._hello_seq is not None:
                self._answer_to_hello(frame, now_ns)
            else:
                self._handle(frame, now_ns)

    def tick(self, now_ns: int) -> None:
        """Time passed: acknowledgement timeouts, the heartbeat PING, the deadlines.

        Raises
        ------
        WristbandError
            No HELLO reply within ``connect_timeout_s``, or nothing received for
            ``silence_s`` while ready.
        """
        if not self._open:
            return
        self._report_faults(self._faults.due(now_ns))
        if self._hello_seq is not None:
            if now_ns >= self._hello_deadline_ns:
                baud = "" if self.baud is None else f" at {self.baud} baud"
                raise WristbandError(
                    f"no HELLO reply from {self.port} within {self.connect_timeout_ns / 1e9:g} "
                    f"s{baud}; is it a labkit wristband (firmware/), powered, at this baud "
                    "rate?"
                )
            return
        for sent in list(self._sent.values()):
            if not sent.acked and now_ns - sent.sent_ns > self.ack_timeout_ns:
                self._forget(sent)
                self._event("timeout", sent.cid, now_ns, detail=f"no ACK for seq {sent.seq}")
        if now_ns - self._last_tx_ns >= self.heartbeat_ns:
            self._send(self._next_seq(), "PING", now_ns=now_ns)
            self._ping_ns = now_ns
        if self._last_rx_ns and now_ns - self._last_rx_ns > self.silence_ns:
            raise WristbandError(
                f"no reply from {self.port} for {(now_ns - self._last_rx_ns) / 1e9:.1f} s"
            )

    def play(
        self,
        cid: int,
        pattern: str,
        power: int,
        squeeze_ms: int,
        pattern_ms: int,
        *,
        queued_ns: int,
        now_ns: int,
    ) -> None:
        """``PLAY`` for command ``cid`` (queued by the caller at ``queued_ns``): sent if ready,
        held while handshaking, failed at once while closed."""
        command = _Command(cid, pattern, power, squeeze_ms, pattern_ms, queued_ns)
        if not self._open:
            self._event("failed", cid, now_ns, detail="link down")
        elif self._hello_seq is not None:
            self._held.append(command)
        else:
            self._send_play(command, now_ns)

    def stop(self, now_ns: int) -> None:
        """``STOP`` (every motor off, the squeeze released); dropped while closed."""
        if not self._open:
            return
        command = _Command(-1, "", 0, 0, 0, now_ns)
        if self._hello_seq is not None:
            self._held.append(command)
        else:
            self._send_play(command, now_ns)

    def send_raw(self, data: bytes, now_ns: int) -> None:
        """``data`` to write as it is (diagnostics: a bad checksum, an oversized line), each
        line recorded as sent; held until the session is ready."""
        if not self.ready:
            self._held_raw.append(bytes(data))
            return
        self._output.append(bytes(data))
        self._last_tx_ns = now_ns
        for raw in data.rstrip(b"\n").split(b"\n"):
            try:
                frame = decode(raw)
            except FrameError as error:
                self._record(now_ns, "tx", error.line, None, error)
            else:
                self._record(now_ns, "tx", frame.line, frame)

    def take_output(self) -> bytes:
        """The bytes to write to the port now (empty when there are none)."""
        if not self._output:
            return b""
        out = b"".join(self._output)
        self._output.clear()
        return out

    def take_events(self) -> list[WristbandEvent]:
        """The events since the last call, oldest first."""
        events, self._events = self._events, []
        return events

    def take_frames(self) -> list[tuple[int, FrameRecord]]:
        """``(t_ns, record)`` of every frame sent or received since the last call."""
        frames, self._frames = self._frames, []
        return frames

    # -- the handshake ----------------------------------------------------------------------
    def _start_handshake(self, now_ns: int) -> None:
        seq = self._next_seq()
        self._send(seq, "HELLO", now_ns=now_ns)
        self._hello_seq = seq
        self._hello_deadline_ns = now_ns + self.connect_timeout_ns

    def _answer_to_hello(self, frame: Frame, now_ns: int) -> None:
        """While handshaking only HELLO's reply (or its refusal) counts; a BOOT the device sent
        before it heard HELLO, or replies to what came before, are recorded and left."""
        if frame.seq != self._hello_seq:
            return
        if frame.command == "HELLO":
            self._accept_hello(frame, now_ns)
        elif frame.command == "ERR" and frame.args[:1] == ("VERSION",):
            self._refuse(
                WristbandVersionError(
                    f"{self.port} refused protocol version {PROTOCOL_VERSION} (ERR VERSION); "
                    "flash it with labkit's firmware/ (make -C firmware avr)"
                ),
                now_ns,
            )

    def _accept_hello(self, frame: Frame, now_ns: int) -> None:
        f = frame.fields()
        try:
            proto = int(f.get("proto", "0"))
        except ValueError:
            proto = 0
        if proto != PROTOCOL_VERSION:
            self._refuse(
                WristbandVersionError(
                    f"{self.port} speaks wristband protocol version {f.get('proto', '?')} "
                    f"(firmware {f.get('fw', '?')}); labkit needs version {PROTOCOL_VERSION}: "
                    "flash it with labkit's firmware/ or use a matching labkit"
                ),
                now_ns,
            )
        try:
            self.info = parse_hello(
                f,
                table_crc=self.table.crc_hex,
                heartbeat_ms=self.heartbeat_ns // 1_000_000,
                port=self.port,
            )
        except HelloError as error:
            if self._connected_before:  # on the I/O thread: the fault is how anyone hears
                self._fault("bad_hello", str(error), now_ns)
            raise
        if not self.info.table_matches:
            self._fault("table_mismatch", self.describe(), now_ns)
        self._hello_seq = None
        self.up = True
        self._last_rx_ns = now_ns
        self._status(
            "reconnected" if self._connected_before else "connected",
            f"{self.port}: {self.describe()}",
            now_ns,
        )
        self._connected_before = True
        held_raw, self._held_raw = self._held_raw, []
        for data in held_raw:
            self.send_raw(data, now_ns)
        held, self._held = self._held, []
        for command in held:
            self._send_play(command, now_ns)

    def _refuse(self, error: WristbandVersionError, now_ns: int) -> None:
        # The first connect raises to its caller; later handshakes run on the I/O thread,
        # where the fault is how anyone hears of it.
        if self._connected_before:
            self._fault("version", str(error), now_ns)
        raise error

    # -- frames in and out ------------------------------------------------------------------
    def _handle(self, frame: Frame, now_ns: int) -> None:
        cmd, seq = frame.command, frame.seq
        sent = self._sent.get(seq)
        if cmd == "ACK" and sent is not None:
            if not sent.acked:
                sent.acked = True
                self._unacked -= 1
            self._event("ack", sent.cid, now_ns, latency_ns=now_ns - sent.sent_ns)
        elif cmd == "DONE" and sent is not None:
            self._forget(sent)
            self._event("finished", sent.cid, now_ns)
        elif cmd == "PRE" and sent is not None:
            self._forget(sent)
            self._event("preempted", sent.cid, now_ns, detail=" ".join(frame.args))
        elif cmd == "ERR":
            code = frame.args[0] if frame.args else "?"
            if sent is not None:
                self._forget(sent)
                self._event("failed", sent.cid, now_ns, detail=f"ERR {code}")
            kind = code.lower() if code in _ERR_CODES else "other"
            self._fault(f"device_err_{kind}", f"the device refused seq {seq}: {code}", now_ns)
        elif cmd == "SAFE":
            reason = frame.args[0] if frame.args else "?"
            if sent is not None:
                self._forget(sent)
                self._event("failed", sent.cid, now_ns, detail=f"fail-safe: {reason}")
            known = reason in _SAFE_REASONS
            self._fault(
                f"failsafe_{reason if known else 'other'}",
                "the device's fail-safe turned every motor off" + ("" if known else f" ({reason})"),
                now_ns,
            )
        elif cmd == "PONG":
            if self._ping_ns is not None:
                self.latency_ns = now_ns - self._ping_ns
        elif cmd == "BOOT":
            # The device restarted (power, watchdog, reset): what it was playing is gone.
            self.reconnects += 1
            self._fail_all("device reset", now_ns)
            self._fault("device_reset", f"{self.port} restarted ({' '.join(frame.args)})", now_ns)
            self._start_handshake(now_ns)

    def _send_play(self, command: _Command, now_ns: int) -> None:
        seq = self._next_seq()
        if command.cid < 0:
            self._send(seq, "STOP", now_ns=now_ns)
            return
        self._send(
            seq,
            "PLAY",
            command.pattern,
            command.power,
            command.squeeze_ms,
            command.pattern_ms,
            now_ns=now_ns,
        )
        self._sent[seq] = _Sent(command.cid, seq, now_ns)
        self._unacked += 1
        self.queue_delay_ns = now_ns - command.queued_ns

    def _send(self, seq: int, command: str, *args: object, now_ns: int) -> None:
        data = encode(seq, command, *args)
        self._output.append(data)
        self._last_tx_ns = now_ns
        line = data[:-1].decode("ascii")
        self._record(
            now_ns,
            "tx",
            line,
            Frame(PROTOCOL_VERSION, seq, command, tuple(str(a) for a in args), line),
        )

    def _next_seq(self) -> int:
        self._seq = self._seq % 65535 + 1
        return self._seq

    def _forget(self, sent: _Sent) -> None:
        del self._sent[sent.seq]
        if not sent.acked:
            self._unacked -= 1

    def _fail_all(self, reason: str, now_ns: int) -> None:
        for sent in list(self._sent.values()):
            self._event("failed", sent.cid, now_ns, detail=reason)
        self._sent.clear()
        self._unacked = 0
        held, self._held = self._held, []
        for command in held:
            if command.cid >= 0:
                self._event("failed", command.cid, now_ns, detail=reason)

    # -- the log ----------------------------------------------------------------------------
    def _record(
        self,
        now_ns: int,
        direction: str,
        line: str,
        frame: Frame | None,
        error: FrameError | None = None,
    ) -> None:
        record: FrameRecord = {"direction": direction, "line": line, "ok": frame is not None}
        if frame is not None:
            record["version"], record["seq"] = frame.version, frame.seq
            record["command"], record["args"] = frame.command, list(frame.args)
        if error is not None:
            record["error"] = error.code
        self._frames.append((now_ns, record))

    def _event(
        self,
        kind: WristbandEventKind,
        cid: int,
        now_ns: int,
        latency_ns: int | None = None,
        detail: str = "",
    ) -> None:
        self._events.append(WristbandEvent(kind, cid, now_ns, latency_ns=latency_ns, detail=detail))

    def _status(self, status: str, detail: str, now_ns: int) -> None:
        self._event("status", -1, now_ns, detail=f"{status}: {detail}")

    def _fault(self, code: str, detail: str, now_ns: int) -> None:
        """A fault: reported now if it is the first of its kind in the interval, else
        counted into the next report of its kind (:class:`FaultLimiter`)."""
        report = self._faults.add(code, detail, now_ns)
        if report is not None:
            self._report_faults([report])

    def _report_faults(self, reports: list[FaultReport]) -> None:
        for r in reports:
            text = r.text()
            self._events.append(
                WristbandEvent(
                    "fault",
                    -1,
                    r.t_ns,
                    detail=f"{r.code}: {text}" if text else r.code,
                    count=r.count,
                )
            )

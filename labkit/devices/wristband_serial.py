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

It is split as the firmware is (``firmware/core`` has no I/O, the targets move the bytes): the
protocol is :class:`~labkit.devices.wristband_session.WristbandSession` (no thread, no port, no
clock: bytes and ``now_ns`` in, bytes, events and frames out), the port and the I/O thread are
:class:`~labkit.devices.wristband_link.SerialLink` (it moves bytes and reconnects), and this
module only joins them and hands commands and events between the control loop's thread and
the I/O thread.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from typing import Any

from labkit.clock import Clock, WallClock
from labkit.devices.views import HapticCue
from labkit.devices.wristband import Wristband, WristbandError, WristbandEvent
from labkit.devices.wristband_link import SerialLink
from labkit.devices.wristband_patterns import PatternTable
from labkit.devices.wristband_session import (
    DeviceInfo,
    FrameRecord,
    WristbandSession,
    WristbandVersionError,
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

#: The most events and frames the I/O thread keeps for the loop thread to take. Faults are
#: rate-limited at the source (one event per kind and second), so events reach this only when
#: nothing polls for a long time; frames (every line, a flooding device's too) are taken on
#: every control tick during a trial, and the oldest are dropped between trials (a trial
#: records only its own).
EVENT_QUEUE_MAX = 4_096
FRAME_QUEUE_MAX = 20_000

#: A command play() or stop_all() queued: (id, pattern, power, squeeze_ms, pattern_ms,
#: queued_ns); id -1 is STOP. A tuple: building it is the cheapest thing the loop thread can do.
_Command = tuple[int, str, int, int, int, int]


def parse_port_spec(spec: str) -> tuple[str, int]:
    """``"PORT[@BAUD]"`` → ``(port, baud)``; 115200 baud when none is given.

    >>> parse_port_spec("/dev/rfcomm0"), parse_port_spec("/dev/ttyUSB0@57600")
    (('/dev/rfcomm0', 115200), ('/dev/ttyUSB0', 57600))
    """
    port, at, baud = spec.rpartition("@")
    if not at:
        return spec, DEFAULT_BAUD
    if not port or not baud.isdigit() or int(baud) <= 0:
        raise WristbandError(
            f"wristband port {spec!r}: expected PORT or PORT@BAUD "
            "(e.g. /dev/rfcomm0 or /dev/ttyUSB0@115200)"
        )
    return port, int(baud)


class _Exchange:
    """The link's side of :class:`SerialWristband` (a
    :class:`~labkit.devices.wristband_link.LinkHandler`): on the I/O thread, it hands the
    session the bytes read and the commands the loop thread queued, with the session clock's
    time, and hands back the bytes to write and the events and frames to poll.

    The deques are the only state both threads touch (``append`` and ``popleft`` are atomic);
    those the device fills are bounded (:data:`EVENT_QUEUE_MAX`, :data:`FRAME_QUEUE_MAX`), and
    the events dropped from a full one are counted (under a lock) for :meth:`take_dropped`.
    """

    def __init__(self, session: WristbandSession, clock: Clock) -> None:
        self.session = session
        self.clock = clock
        self.commands: deque[_Command] = deque()
        self.raw: deque[bytes] = deque()
        self.events: deque[WristbandEvent] = deque(maxlen=EVENT_QUEUE_MAX)
        self.frames: deque[tuple[int, FrameRecord]] = deque(maxlen=FRAME_QUEUE_MAX)
        self._dropped = 0
        self._dropped_lock = threading.Lock()

    def take_dropped(self) -> int:
        """Events dropped from the full queue since the last call (oldest first)."""
        with self._dropped_lock:
            dropped, self._dropped = self._dropped, 0
        return dropped

    @property
    def connected(self) -> bool:
        return self.session.up

    def wait_s(self) -> float:
        left_ns = self.session.next_deadline_ns() - self.clock.now_ns()
        return min(_POLL_S, max(0.0, left_ns / 1e9))

    def opened(self) -> None:
        self.session.open(self.clock.now_ns())
        self._publish()

    def exchange(self, received: bytes) -> bytes:
        now = self.clock.now_ns()
        session = self.session
        try:
            if received:
                session.receive(received, now)
            self._hand_over(now)
            session.tick(now)
            return session.take_output()
        finally:
            self._publish()

    def lost(self, reason: str) -> None:
        self.session.link_lost(reason, self.clock.now_ns())
        self._publish()

    def retrying(self) -> None:
        # Commands played while the link is down fail at once rather than wait for it.
        self._hand_over(self.clock.now_ns())
        self._publish()

    def closing(self) -> bytes:
        self._hand_over(self.clock.now_ns())
        self._publish()
        return self.session.take_output()

    def _hand_over(self, now: int) -> None:
        session, raw, commands = self.session, self.raw, self.commands
        while raw:
            session.send_raw(raw.popleft(), now)
        while commands:
            cid, pattern, power, squeeze_ms, pattern_ms, queued_ns = commands.popleft()
            if cid < 0:
                session.stop(now)
            else:
                session.play(
                    cid, pattern, power, squeeze_ms, pattern_ms, queued_ns=queued_ns, now_ns=now
                )

    def _publish(self) -> None:
        session = self.session
        events = session.take_events()
        if events:
            overflow = len(self.events) + len(events) - EVENT_QUEUE_MAX
            if overflow > 0:
                with self._dropped_lock:
                    self._dropped += overflow
            self.events.extend(events)
        frames = session.take_frames()
        if frames:
            self.frames.extend(frames)


class SerialWristband(Wristband):
    """The wristband on a serial port (any pyserial port, a pty included).

    A :class:`~labkit.devices.wristband_session.WristbandSession` (the protocol, no I/O) over a
    :class:`~labkit.devices.wristband_link.SerialLink` (the port, the I/O thread, the
    reconnection); this class only hands commands from the control loop to the I/O thread and
    events back.

    Parameters
    ----------
    port : str
        Device path, e.g. ``/dev/rfcomm0``.
    clock : Clock, optional
        The session clock (a wall clock; events and frames are stamped with it, and the
        protocol's timers run on it).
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
        if self._clock.virtual:
            raise WristbandError(
                "a serial wristband plays in real time: its heartbeat and "
                "timeouts need a wall clock (or use SimulatedWristband)"
            )
        self.table = table if table is not None else PatternTable.load()
        self.squeeze_ms = round(squeeze_s * 1000)
        self.pattern_ms = round(pattern_s * 1000)
        self.power = power
        # A bad setting is an error now, not a refused frame later.
        self.table.check_command("off", power, self.squeeze_ms, self.pattern_ms)
        self._session = WristbandSession(
            self.table,
            port=port,
            baud=baud,
            connect_timeout_s=connect_timeout_s,
            ack_timeout_s=ack_timeout_s,
            heartbeat_s=heartbeat_s,
            silence_s=silence_s,
        )
        self._exchange = _Exchange(self._session, self._clock)
        self._link = SerialLink(
            port,
            baud,
            self._exchange,
            reconnect_max_s=reconnect_max_s,
            refusals=(WristbandVersionError,),
        )
        self._next_id = 0
        self._opened = False

    # -- what the protocol session knows ----------------------------------------------------
    @property
    def info(self) -> DeviceInfo | None:
        """What the device said in its latest HELLO (None before :meth:`connect`)."""
        return self._session.info

    @property
    def latency_ns(self) -> int | None:
        """Latest PING → PONG round trip, nanoseconds."""
        return self._session.latency_ns

    @property
    def queue_delay_ns(self) -> int | None:
        """Latest delay from play() to the frame's write, nanoseconds."""
        return self._session.queue_delay_ns

    @property
    def reconnects(self) -> int:
        """Link losses and device resets since connect()."""
        return self._session.reconnects

    # -- life cycle -------------------------------------------------------------------------
    @property
    def connected(self) -> bool:
        return self._opened and self._session.up

    @property
    def pending(self) -> int:
        return len(self._exchange.commands) + self._session.pending

    def connect(self) -> None:
        if self._opened:
            return
        try:
            self._link.connect()
            # The handshake runs here, on the caller's thread, so that its failure is the
            # caller's exception; the I/O thread starts once the device has answered.
            self._exchange.opened()
            while not self._session.up:
                self._link.cycle()
        except BaseException:
            self._link.close()
            self._session.close()
            raise
        self._opened = True
        self._link.start()

    def close(self) -> None:
        if not self._opened:
            return
        if self._session.up:
            self.stop_all()
        self._link.close()  # its thread writes the STOP before it ends
        self._opened = False
        self._session.close()

    # -- the loop thread's side: enqueue and poll, never block ------------------------------
    def play(self, cue: HapticCue) -> int:
        """Queue ``cue``'s pattern (a squeeze, then the prompt's pattern); return its id."""
        pattern = cue.prompt_id
        if pattern not in self.table.patterns:
            raise WristbandError(
                f"the wristband has no pattern {pattern!r}; "
                f"it knows {', '.join(self.table.patterns)}"
            )
        return self.play_pattern(pattern)

    def play_pattern(
        self,
        pattern: str,
        *,
        power: int | None = None,
        squeeze_ms: int | None = None,
        pattern_ms: int | None = None,
    ) -> int:
        """Queue ``PLAY pattern`` (defaults: the driver's power and durations); return its id."""
        if not self._opened:
            raise WristbandError("wristband is not connected; call connect() before play()")
        cid = self._next_id
        self._next_id += 1
        # No wake-up call here: a write to the wake pipe releases the GIL to the I/O thread and
        # cost the loop thread 12-30 µs a call; the I/O thread looks at the queue every ms.
        self._exchange.commands.append(
            (
                cid,
                pattern,
                self.power if power is None else power,
                self.squeeze_ms if squeeze_ms is None else squeeze_ms,
                self.pattern_ms if pattern_ms is None else pattern_ms,
                self._clock.now_ns(),
            )
        )
        return cid

    def stop_all(self) -> None:
        if not self._opened:
            return
        self._exchange.commands.append((-1, "", 0, 0, 0, self._clock.now_ns()))
        self._link.wake()

    def poll(self) -> list[WristbandEvent]:
        events = self._exchange.events
        if not events:
            return []
        out = []
        while events:
            out.append(events.popleft())
        dropped = self._exchange.take_dropped()
        if dropped:
            out.insert(
                0,
                WristbandEvent(
                    "fault",
                    -1,
                    out[0].t_ns,
                    detail=f"events_dropped: {dropped} older wristband events were dropped "
                    f"(the driver keeps {EVENT_QUEUE_MAX} until polled)",
                    count=dropped,
                ),
            )
        return out

    def send_raw(self, data: bytes) -> None:
        """Write ``data`` to the device as it is, from the I/O thread (diagnostics and tests:
        a bad checksum, an oversized line). What comes back arrives as usual."""
        if not self._opened:
            raise WristbandError("wristband is not connected; call connect() first")
        self._exchange.raw.append(bytes(data))
        self._link.wake()

    def take_frames(self) -> list[tuple[int, FrameRecord]]:
        """``(t_ns, payload)`` of every frame since the last call, oldest first: the messages
        of ``/wristband/frames`` (schema ``labkit.WristbandFrame``), session clock.

        The frames queued when it is called, at most :data:`FRAME_QUEUE_MAX`: those the reader
        adds meanwhile are left for the next call, so a device flooding faster than the caller
        drains cannot keep one call going (or its list growing) without end."""
        frames = self._exchange.frames
        return [frames.popleft() for _ in range(len(frames))]


def ping_wristband(
    spec: str,
    *,
    pattern: str | None = None,
    connect_timeout_s: float = 2.0,
    timeout_s: float = 30.0,
) -> dict[str, Any]:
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
    with SerialWristband(
        port, baud=baud, connect_timeout_s=connect_timeout_s, squeeze_s=0.2, ack_timeout_s=2.0
    ) as band:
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

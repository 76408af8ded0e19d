"""The haptic wristband: the host-side interface and its simulated twin.

A :class:`Wristband` takes a :class:`~labkit.devices.views.HapticCue` (a squeeze, then the
pattern of one prompt) and returns at once with a command id: patterns never block the control
loop. What the device says back arrives later as :class:`WristbandEvent` values from
:meth:`Wristband.poll`: the acknowledgement of a command (with its round-trip latency), the
end of its pattern, or a fault.

:class:`SimulatedWristband` is the twin used by tests and by ``labkit demo``. It keeps time on
the session clock, so under a virtual clock its acknowledgements arrive at reproducible
session times: the latency of each command is drawn from a seeded generator (a Bluetooth serial
link of the original study's kind: about 15 ms, rarely more than 30 ms). Like the firmware's
non-blocking scheduler, a new command pre-empts the pattern that is playing.

Examples
--------
>>> import numpy as np
>>> from labkit.clock import VirtualClock
>>> from labkit.devices.views import HapticCue
>>> clock = VirtualClock()
>>> with SimulatedWristband(clock, seed=1) as band:
...     cid = band.play(HapticCue("up_down", np.zeros((2, 3)), onset_s=0.0, duration_s=2.0))
...     clock.advance(100_000_000)
...     [(e.kind, e.command_id) for e in band.poll()]
[('ack', 0)]
"""

from __future__ import annotations

import abc
import heapq
from dataclasses import dataclass
from typing import Literal

from labkit.clock import Clock
from labkit.devices._link import Link
from labkit.devices.views import HapticCue
from labkit.errors import DeviceError
from labkit.seeding import component_rng

__all__ = [
    "LINK_DOWN_FAULTS",
    "NEVER_NS",
    "SimulatedWristband",
    "Wristband",
    "WristbandError",
    "WristbandEvent",
    "WristbandEventKind",
]

WristbandEventKind = Literal["ack", "finished", "preempted", "failed", "timeout", "fault", "status"]

#: Fault codes that say the wristband's link was down during a trial (lost, or not up when the
#: trial started): nothing could go over it, so its ``/wristband/frames`` may be empty.
LINK_DOWN_FAULTS = frozenset({"link_lost", "link_down"})

#: :meth:`Wristband.next_event_ns` of a twin with nothing scheduled (the largest int64).
NEVER_NS = 2**63 - 1


class WristbandError(DeviceError):
    """The wristband is not connected, or was asked for something it cannot do."""


@dataclass(frozen=True, slots=True)
class WristbandEvent:
    """Something the wristband reported.

    Attributes
    ----------
    kind : {"ack", "finished", "preempted", "failed", "timeout", "fault", "status"}
        ``ack``: the command arrived and its pattern started; ``finished``: its pattern ended;
        ``preempted``: a newer command replaced it; ``failed``: the device refused it or it
        was cut (a fail-safe, a reset, a lost link; ``detail`` says which); ``timeout``: no
        acknowledgement within the driver's timeout; ``fault``: a device fault (``detail``
        says which); ``status``: a link event such as ``"reconnected: ..."`` (not a fault).
    command_id : int
        The id :meth:`Wristband.play` returned (``-1`` for faults not tied to a command).
    t_ns : int
        When it happened, session clock, nanoseconds.
    latency_ns : int or None
        For ``ack``: from sending the command to its acknowledgement, nanoseconds.
    detail : str
        Free text (the fault's code, for example ``"heartbeat_lost"``).
    count : int
        How many faults a ``fault`` event stands for: more than 1 when the driver counted a
        burst of one kind into one event (its detail then says how many, over how long).
    """

    kind: WristbandEventKind
    command_id: int
    t_ns: int
    latency_ns: int | None = None
    detail: str = ""
    count: int = 1


class Wristband(Link):
    """What the haptic channel needs from a wristband driver, real or simulated
    (``connect``/``close``/``with`` as :class:`~labkit.devices._link.Link`; ``close`` turns every
    motor off)."""

    name = "wristband"

    @abc.abstractmethod
    def play(self, cue: HapticCue) -> int:
        """Send ``cue`` (squeeze, then its pattern) without waiting; return its command id."""

    @abc.abstractmethod
    def poll(self) -> list[WristbandEvent]:
        """Events that have happened since the last poll, oldest first; never blocks."""

    @abc.abstractmethod
    def stop_all(self) -> None:
        """Turn every motor off now (the pattern playing is pre-empted)."""

    @property
    def pending(self) -> int:
        """Commands sent and not yet acknowledged or finished (0 when idle)."""
        return 0

    def next_event_ns(self) -> int | None:
        """Before this session time :meth:`poll` returns nothing, if the driver can tell.

        ``None`` (a real device: events arrive when they arrive) means poll on every tick. A
        twin that knows its schedule says when its next event is due, so the quiet-tick fast
        path of design runs may skip the polls before it.
        """
        return None


class SimulatedWristband(Wristband):
    """A wristband twin on the session clock, with seeded link latency and faults on demand.

    Parameters
    ----------
    clock : Clock
        The session clock (events are stamped and released by it).
    seed : int
        Seed of the latency generator (component ``("wristband", name)``).
    latency_median_s : float
        Median acknowledgement latency, seconds (lognormal).
    latency_spread : float
        Lognormal shape (σ of the log latency).
    ack_timeout_s : float
        A command not acknowledged within this time yields a ``timeout`` event, seconds.
    drop_probability : float
        Probability that a command is lost on the link (never acknowledged).
    """

    def __init__(
        self,
        clock: Clock,
        *,
        seed: int = 0,
        latency_median_s: float = 0.015,
        latency_spread: float = 0.3,
        ack_timeout_s: float = 0.25,
        drop_probability: float = 0.0,
    ) -> None:
        if latency_median_s <= 0 or ack_timeout_s <= 0 or not 0 <= drop_probability <= 1:
            raise WristbandError(
                "SimulatedWristband needs latency_median_s > 0, ack_timeout_s > 0 and "
                f"0 <= drop_probability <= 1; got {latency_median_s}, {ack_timeout_s}, "
                f"{drop_probability}"
            )
        self._clock = clock
        self._seed = seed
        self._latency_median_ns = latency_median_s * 1e9
        self._latency_spread = latency_spread
        self._timeout_ns = round(ack_timeout_s * 1e9)
        self._drop = drop_probability
        self._rng = component_rng(seed, "wristband", self.name)
        self._connected = False
        self._next_id = 0
        # (due time, order, event): a heap so that poll() releases events in time order.
        self._queue: list[tuple[int, int, WristbandEvent]] = []
        self._order = 0
        self._playing: int | None = None
        self._outstanding: set[int] = set()
        self._superseded: set[int] = set()
        #: Every cue played, in order (for tests and the simulated participant).
        self.played: list[HapticCue] = []

    @property
    def connected(self) -> bool:
        return self._connected

    @property
    def pending(self) -> int:
        return len(self._outstanding)

    def connect(self) -> None:
        self._connected = True

    def close(self) -> None:
        if self._connected:
            self.stop_all()
        self._connected = False

    def play(self, cue: HapticCue) -> int:
        if not self._connected:
            raise WristbandError("wristband is not connected; call connect() before play()")
        cid = self._next_id
        self._next_id += 1
        self.played.append(cue)
        now = self._clock.now_ns()
        self._outstanding.add(cid)
        if self._drop and self._rng.random() < self._drop:
            due = now + self._timeout_ns
            self._push(due, WristbandEvent("timeout", cid, due))
            return cid
        latency = round(
            self._latency_median_ns * float(self._rng.lognormal(0.0, self._latency_spread))
        )
        acked = now + latency
        if self._playing is not None:
            self._superseded.add(self._playing)
            self._push(acked, WristbandEvent("preempted", self._playing, acked))
        self._playing = cid
        self._push(acked, WristbandEvent("ack", cid, acked, latency_ns=latency))
        done = acked + round(cue.duration_s * 1e9)
        self._push(done, WristbandEvent("finished", cid, done))
        return cid

    def poll(self) -> list[WristbandEvent]:
        if not self._queue:
            return []
        now = self._clock.now_ns()
        out: list[WristbandEvent] = []
        queue = self._queue
        while queue and queue[0][0] <= now:
            event = heapq.heappop(queue)[2]
            cid = event.command_id
            if event.kind == "finished" and cid in self._superseded:
                continue  # the pattern was pre-empted before it could finish
            if event.kind in ("finished", "preempted", "timeout"):
                self._outstanding.discard(cid)
                if self._playing == cid:
                    self._playing = None
            out.append(event)
        return out

    def next_event_ns(self) -> int | None:
        # Events are released in due order, by poll() on the session clock; none queued:
        # nothing until the next play(), inject_fault() or stop_all().
        return self._queue[0][0] if self._queue else NEVER_NS

    def stop_all(self) -> None:
        now = self._clock.now_ns()
        if self._playing is not None:
            self._superseded.add(self._playing)
            self._push(now, WristbandEvent("preempted", self._playing, now, detail="stop_all"))
            self._playing = None

    def inject_fault(self, code: str = "heartbeat_lost", *, disconnect: bool = True) -> None:
        """Simulate a device fault now (for tests); by default the link also drops."""
        now = self._clock.now_ns()
        self._push(now, WristbandEvent("fault", -1, now, detail=code))
        if disconnect:
            self._connected = False

    def _push(self, due_ns: int, event: WristbandEvent) -> None:
        heapq.heappush(self._queue, (due_ns, self._order, event))
        self._order += 1

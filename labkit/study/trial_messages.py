"""The messages a trial records besides the feedback channels' and the distractor's.

:class:`TrialMessages` builds every payload the trial controller writes: the start (clock
anchor, start event, device states), the six per-tick messages in one queue entry, the events
of a tick (forgetting, a lost or returned joystick, safety events, missed deadlines) and the
end. Payload keys are the JSON Schemas' in ``labkit/protocol/schemas``.

A recorder that keeps none of the per-tick messages (a power analysis's counting null recorder,
:class:`~labkit.design.recorders.CountingRecorder` without a file) is a
:class:`CriticalTickCounter` whose ``tick_messages`` is False: the controller then builds no
per-tick payloads and calls its ``count_critical()`` on each critical tick instead. Every other
message (start, events, feedback, distractor, end) is written as usual.
"""

from __future__ import annotations

import abc
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol, TypedDict

import numpy as np
from numpy.typing import NDArray

from labkit.autonomy import Tick
from labkit.channels import (
    ASSISTANCE,
    BELIEF,
    CLOCK_ANCHOR,
    CONTROL_TICK,
    CRITICALITY,
    DEVICE_STATUS,
    JOYSTICK,
    ROBOT_STATE,
    TRIAL_EVENTS,
)
from labkit.clock import Clock
from labkit.devices.inputs import JoystickReading
from labkit.devices.robot.safety import SafetyEvent
from labkit.study.trial import Recorder

__all__ = [
    "SAFETY_OUTCOME",
    "CountCritical",
    "CriticalTickCounter",
    "RobotAtRest",
    "TickRecord",
    "TrialMessages",
    "TrialMetrics",
    "keeps_tick_messages",
]

#: A trial's quick measures, by name (:attr:`labkit.study.trial.TrialResult.metrics`).
TrialMetrics = Mapping[str, float | int | bool | None]


class RobotAtRest(TypedDict):
    """The robot's stop after the last tick, as the end or abort event reports it: whether it
    says it is at rest (None: unreadable) and when it logged the stop (its own time base, ns;
    None: it logged none)."""

    stopped: bool | None
    stop_time_ns: int | None


#: The ``/robot/state`` safety field after the robot's last safety event of a tick.
SAFETY_OUTCOME = {
    "speed_clip": "speed_limited",
    "workspace_clip": "workspace_limited",
    "watchdog_stop": "watchdog_stop",
    "stop": "stopped",
    "invalid_command": "stopped",
}


class CriticalTickCounter(abc.ABC):
    """A recorder that may stand in for the per-tick messages with a count of critical ticks."""

    @property
    @abc.abstractmethod
    def tick_messages(self) -> bool:
        """Whether it takes the six per-tick messages; False: only :meth:`count_critical`."""

    @abc.abstractmethod
    def count_critical(self, ticks: int = 1) -> None:
        """``ticks`` more critical ticks (called instead of the tick messages)."""


def keeps_tick_messages(recorder: object) -> bool:
    """Whether ``recorder`` takes the per-tick messages (a null recorder of a power analysis,
    a :class:`CriticalTickCounter` without a file, does not: it only counts)."""
    return not isinstance(recorder, CriticalTickCounter) or recorder.tick_messages


@dataclass(slots=True)
class TickRecord:
    """One control tick as its six per-tick messages record it.

    ``index`` is the tick's number in the trial; ``due_ns`` and ``t_ns`` when it was due and
    when it ran (session clock, ns); ``compute_ns`` its compute time on the wall clock (None
    under the virtual clock, so a seeded run stays byte for byte the same); ``reading``,
    ``buttons``, ``a_h`` (state units per second), ``mode`` and ``connected`` the joystick's
    side; ``s`` the task state and ``position`` the end effector's position (m); ``safety``
    the safety stage's outcome (:data:`SAFETY_OUTCOME`); ``tick`` the inference's
    :class:`~labkit.autonomy.Tick`; ``reset`` whether forgetting reset the belief at this tick;
    ``targets`` the moving goals' current targets (None for static goals).
    """

    index: int
    due_ns: int
    t_ns: int
    compute_ns: int | None
    reading: JoystickReading
    buttons: list[int]
    a_h: NDArray[np.float64]
    mode: str
    connected: bool
    s: NDArray[np.float64]
    position: NDArray[np.float64]
    safety: str
    tick: Tick
    reset: bool
    targets: NDArray[np.float64] | None


class CountCritical(Protocol):
    """:meth:`CriticalTickCounter.count_critical`, or nothing for a recorder that keeps ticks."""

    def __call__(self, ticks: int = 1) -> None: ...


def _nothing(ticks: int = 1) -> None:
    """What ``count_critical`` is for a recorder that takes the tick messages instead."""


class TrialMessages:
    """Writes one trial's own messages to its recorder.

    Parameters
    ----------
    recorder : Recorder
        The trial's recorder.
    clock : Clock
        The session clock (the anchor, and whether wall-clock noise may be recorded).
    source : str
        The input source for ``/joystick`` (``simulated``, ``gamepad``, ``keyboard``).
    backend : str
        The robot backend's kind for ``/robot/state``.
    alpha, sigma : float
        The protocol's blending weight and criticality threshold, recorded each tick.
    period_ns : int
        The tick period (a tick whose compute time exceeds it is an ``overrun``).
    """

    __slots__ = (
        "_alpha",
        "_backend",
        "_clock",
        "_period_ns",
        "_sigma",
        "_source",
        "_virtual",
        "count_critical",
        "keeps_ticks",
        "write",
        "write_many",
    )

    def __init__(
        self,
        recorder: Recorder,
        clock: Clock,
        *,
        source: str,
        backend: str,
        alpha: float,
        sigma: float,
        period_ns: int,
    ) -> None:
        self.write = recorder.write
        self.write_many = recorder.write_many
        #: Whether :meth:`tick` is called (see the module docstring); otherwise the
        #: recorder's ``count_critical`` is, on each critical tick.
        counter = recorder if isinstance(recorder, CriticalTickCounter) else None
        self.keeps_ticks = keeps_tick_messages(recorder)
        self.count_critical: CountCritical = _nothing if counter is None else counter.count_critical
        self._clock = clock
        self._virtual = clock.virtual
        self._source = source
        self._backend = backend
        self._alpha = alpha
        self._sigma = sigma
        self._period_ns = period_ns

    def start(self, t_ns: int, data: Mapping[str, object], devices: Mapping[str, object]) -> None:
        """The clock anchor, the start event (``data``) and each given device's state."""
        clock, write = self._clock, self.write
        write(
            CLOCK_ANCHOR,
            t_ns,
            {
                "clock": "virtual" if clock.virtual else "wall",
                "source": "session",
                "anchor_utc_ns": clock.anchor_utc_ns,
                "utc_ns": None if clock.virtual else time.time_ns(),
                "monotonic_ns": None if clock.virtual else time.monotonic_ns(),
            },
        )
        write(
            TRIAL_EVENTS,
            t_ns,
            {
                "event": "start",
                "tick": 0,
                "detail": f"{data['task']} in {data['condition']}",
                "data": data,
            },
        )
        for name, device in devices.items():
            if device is not None:
                write(
                    DEVICE_STATUS,
                    t_ns,
                    {
                        "device": name,
                        "status": "connected"
                        if getattr(device, "connected", True)
                        else "disconnected",
                    },
                )

    def tick(self, record: TickRecord) -> None:
        """The six per-tick messages of ``record``, in one queue entry."""
        i, t_ns, due_ns, tick, a_h = (
            record.index,
            record.t_ns,
            record.due_ns,
            record.tick,
            record.a_h,
        )
        belief_msg: dict[str, object] = {"tick": i, "belief": tick.belief, "updated": tick.updated}
        if record.reset:
            belief_msg["reset"] = True
        if record.targets is not None:
            belief_msg["targets"] = record.targets
        control: dict[str, object] = {
            "tick": i,
            "scheduled_ns": due_ns,
            "actual_ns": t_ns,
            "lateness_ns": t_ns - due_ns,
        }
        if record.compute_ns is not None:
            # Wall-clock noise, so only under the wall clock (a virtual run stays reproducible
            # byte for byte); measured up to the hand-off to the recorder.
            control["compute_ns"] = record.compute_ns
            control["overrun"] = record.compute_ns > self._period_ns
        self.write_many(
            t_ns,
            (
                (CONTROL_TICK, control),
                (
                    JOYSTICK,
                    {
                        "tick": i,
                        "axes": record.reading.axes,
                        "buttons": record.buttons,
                        "a_h": a_h,
                        "mode": record.mode,
                        "source": self._source,
                        "connected": record.connected,
                    },
                ),
                (
                    ROBOT_STATE,
                    {
                        "tick": i,
                        "state": record.s,
                        "position_m": record.position,
                        "safety": record.safety,
                        "backend": self._backend,
                    },
                ),
                (BELIEF, belief_msg),
                (
                    ASSISTANCE,
                    {"tick": i, "a_h": a_h, "a_r": tick.a_r, "a": tick.a, "alpha": self._alpha},
                ),
                (
                    CRITICALITY,
                    {
                        "tick": i,
                        "C": tick.criticality,
                        "sigma": self._sigma,
                        "critical": tick.critical,
                    },
                ),
            ),
        )

    def event(self, t_ns: int, event: str, i: int, detail: str) -> None:
        """A ``/trial/events`` message (``forgetting``, ``pause``, ``resume``...)."""
        self.write(TRIAL_EVENTS, t_ns, {"event": event, "tick": i, "detail": detail})

    def joystick_lost(self, t_ns: int, i: int) -> None:
        """The joystick went away: a fault and the pause."""
        self.write(
            DEVICE_STATUS,
            t_ns,
            {
                "device": "joystick",
                "status": "disconnected",
                "faults": [
                    {
                        "code": "unplugged",
                        "severity": "error",
                        "detail": "joystick lost mid-trial; robot stopped",
                    }
                ],
            },
        )
        self.event(t_ns, "pause", i, "joystick disconnected")

    def joystick_back(self, t_ns: int, i: int) -> None:
        """The joystick came back: connected again, and the resume."""
        self.write(DEVICE_STATUS, t_ns, {"device": "joystick", "status": "connected"})
        self.event(t_ns, "resume", i, "joystick reconnected")

    def safety(self, events: Sequence[SafetyEvent], t_ns: int) -> str:
        """The robot's safety events of a tick as a fault; returns the tick's safety field."""
        faults = [
            {
                "code": e.kind,
                "detail": e.detail,
                "severity": "error" if e.kind == "watchdog_stop" else "warning",
            }
            for e in events
        ]
        fault = any(e.kind == "watchdog_stop" for e in events)
        self.write(
            DEVICE_STATUS,
            t_ns,
            {"device": "robot", "status": "fault" if fault else "degraded", "faults": faults},
        )
        return SAFETY_OUTCOME.get(events[-1].kind, "ok")

    def deadline_missed(self, t_ns: int, reason: str) -> None:
        """The controller missed its deadlines persistently (the robot was stopped)."""
        self.write(
            DEVICE_STATUS,
            t_ns,
            {
                "device": "controller",
                "status": "fault",
                "faults": [{"code": "deadline_missed", "severity": "error", "detail": reason}],
            },
        )

    def end(
        self,
        t_ns: int,
        i: int,
        aborted: bool,
        end_reason: str,
        detail: str,
        ticks: int,
        metrics: TrialMetrics,
        *,
        robot: RobotAtRest | None = None,
    ) -> None:
        """The trial's end (or abort) event with its quick measures and the robot's stop."""
        self.write(
            TRIAL_EVENTS,
            t_ns,
            {
                "event": "abort" if aborted else "end",
                "tick": i,
                "detail": end_reason + (f": {detail}" if detail else ""),
                "data": {
                    "end_reason": end_reason,
                    "ticks": ticks,
                    **metrics,
                    **({} if robot is None else {"robot": robot}),
                },
            },
        )

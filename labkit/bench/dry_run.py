"""A dry run: one trial of the real trial loop on simulated devices, kept in memory.

For calibrating a protocol and testing the participant model without hardware, files or the
session machinery. :func:`dry_run` runs :func:`labkit.study.trial_loop.run_trial` under a
:class:`~labkit.clock.VirtualClock` on the kinematic robot (``make_robot("sim")``), the
simulated wristband and headset, and records into a :class:`MemoryRecorder` instead of an MCAP
file. Everything else — inference, feedback channels, distractor, end conditions — is the
study's own loop.

The participant is either a :class:`~labkit.sim.participant.SimulatedParticipant` (driving the
protocol's joystick mapping, as a person would) or a function ``f(t_s, s, goals) -> a_h`` of
scripted input (for calibration), which :class:`ScriptedHands` turns into joystick readings.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from labkit.channels import BELIEF, CRITICALITY, PROMPT, ROBOT_STATE, TRIAL_EVENTS
from labkit.clock import VirtualClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.errors import SimError
from labkit.sim.participant import SimulatedParticipant
from labkit.sim.scripted import STATE_STICK, ScriptedHands, ScriptedInput
from labkit.study.trial import TrialDevices, TrialResult, TrialSpec
from labkit.study.trial_loop import run_trial

if TYPE_CHECKING:
    from labkit.protocol.model import Condition, Protocol
    from labkit.protocol.tasks import Task

__all__ = ["DryRunResult", "MemoryRecorder", "dry_run"]

# The per-tick topics a MemoryRecorder keeps (decimated) and the event topics (all kept).
_SAMPLED = (BELIEF, CRITICALITY, ROBOT_STATE)
_EVENTS = (PROMPT, TRIAL_EVENTS)


class MemoryRecorder:
    """A trial recorder that keeps in memory what a dry run reads back.

    It has the two methods the trial loop writes with (:class:`~labkit.study.trial.Recorder`).

    Parameters
    ----------
    sample_every : int
        Keep the ``/autonomy/belief``, ``/autonomy/criticality`` and ``/robot/state`` messages
        of one tick in this many (1: every tick).
    activity : callable, optional
        Called at each kept tick; its value (the simulated participant's activity) is kept in
        :attr:`activities`.
    topics : sequence of str
        Further per-tick topics to keep at the kept ticks (e.g. ``/joystick`` and
        ``/autonomy/assistance``, for a profile of the participant's input).

    Attributes
    ----------
    messages : dict of str to list of (int, dict)
        ``(log_time_ns, payload)`` per topic: the kept ticks of the sampled topics, and every
        ``/autonomy/prompt`` and ``/trial/events`` message.
    critical_ticks : int
        Ticks whose state was critical (counted on every tick).
    start_ns : int or None
        Log time of the trial's ``start`` event.

    Examples
    --------
    >>> rec = MemoryRecorder(sample_every=2)
    >>> rec.write(TRIAL_EVENTS, 5, {"event": "start", "tick": 0})
    >>> for i in range(3):
    ...     rec.write_many(5 + i, [(CRITICALITY, {"tick": i, "C": 0.1, "critical": i > 0})])
    >>> rec.start_ns, rec.critical_ticks, [t for t, _ in rec.messages[CRITICALITY]]
    (5, 2, [5, 7])
    """

    def __init__(
        self,
        sample_every: int = 1,
        *,
        activity: Callable[[], str] | None = None,
        topics: Sequence[str] = (),
    ) -> None:
        if sample_every < 1:
            raise SimError(f"sample_every must be a positive tick count; got {sample_every}")
        self.sample_every = sample_every
        self._sampled = (*_SAMPLED, *(t for t in topics if t not in _SAMPLED))
        self.messages: dict[str, list[tuple[int, Any]]] = {t: [] for t in self._sampled + _EVENTS}
        self.activities: list[str] = []
        self.critical_ticks = 0
        self.start_ns: int | None = None
        self._activity = activity

    def write(self, topic: str, log_time_ns: int, payload: Any) -> None:
        """Keep a prompt or trial event (other event topics are dropped)."""
        if topic in _EVENTS:
            self.messages[topic].append((log_time_ns, payload))
            if topic == TRIAL_EVENTS and payload["event"] == "start":
                self.start_ns = log_time_ns

    def write_many(self, log_time_ns: int, messages: Any) -> None:
        """Keep one control tick's belief, criticality and robot state if it is a kept tick."""
        kept = False
        for topic, payload in messages:
            if topic == CRITICALITY and payload["critical"]:
                self.critical_ticks += 1
            if topic in self._sampled and payload["tick"] % self.sample_every == 0:
                self.messages[topic].append((log_time_ns, payload))
                kept = True
        if kept and self._activity is not None:
            self.activities.append(self._activity())


@dataclass
class DryRunResult:
    """What one dry-run trial produced.

    Attributes
    ----------
    duration_s : float
        Trial time from the first to the last tick.
    reached_goal : bool
        Whether it ended at the true goal (not by the time limit).
    interaction_time_s : float
        Time with ‖a_h‖ above the input deadband.
    final_belief : numpy.ndarray
        The belief at the end, (G,).
    prompts : list of (float, str)
        Time and id of each prompt decided.
    critical_fraction : float
        Fraction of ticks that were critical.
    distractor_score : float
        Points the distractor game scored.
    times_s, beliefs, states, criticality : numpy.ndarray
        Samples every ``sample_every`` ticks: (N,), (N, G), (N, D), (N,).
    activities : list of str
        The participant's activity at each sample (empty for scripted input).
    trial : TrialResult or None
        The trial loop's own result (end reason, metrics, ticks).
    messages : dict of str to list of (int, dict)
        What the recorder kept (:attr:`MemoryRecorder.messages`): the sampled topics, the
        ``topics`` asked for, every prompt and trial event.
    """

    duration_s: float
    reached_goal: bool
    interaction_time_s: float
    final_belief: np.ndarray
    prompts: list[tuple[float, str]]
    critical_fraction: float
    distractor_score: float
    times_s: np.ndarray
    beliefs: np.ndarray
    states: np.ndarray
    criticality: np.ndarray
    activities: list[str] = field(default_factory=list)
    trial: TrialResult | None = None
    messages: dict[str, list[tuple[int, Any]]] = field(default_factory=dict)


def dry_run(
    protocol: Protocol,
    task: Task,
    condition: Condition,
    participant: SimulatedParticipant | ScriptedInput,
    *,
    sample_every: int = 100,
    time_limit_s: float | None = None,
    seed: int = 0,
    topics: Sequence[str] = (),
) -> DryRunResult:
    """Run one trial of ``task`` under ``condition`` in the real trial loop, to its end.

    Parameters
    ----------
    protocol : Protocol
    task : Task
        One of ``protocol``'s tasks.
    condition : Condition
        One of ``protocol``'s conditions.
    participant : SimulatedParticipant or callable
        Who steers: a simulated participant, or scripted input ``f(t_s, s, goals) -> a_h``
        (held on :data:`STATE_STICK`).
    sample_every : int
        Keep one sample of belief, state and criticality per this many ticks.
    time_limit_s : float, optional
        Stop earlier than the task's limit.
    seed : int
        The trial's seed (distractor path, wristband latencies).
    topics : sequence of str
        Further per-tick topics to keep, every ``sample_every`` ticks, in the result's
        :attr:`DryRunResult.messages` (:class:`MemoryRecorder`'s ``topics``).

    Returns
    -------
    DryRunResult
    """
    hands: Any
    activity: Callable[[], str] | None
    if isinstance(participant, SimulatedParticipant):
        sim = participant
        hands, activity = sim, lambda: sim.activity  # its activity at each kept sample
    else:
        hands, activity = ScriptedHands(participant, protocol.autonomy.max_speed), None
        protocol = dataclasses.replace(protocol, joystick=STATE_STICK)
    limit_s = min(task.time_limit_s, time_limit_s if time_limit_s is not None else math.inf)
    clock = VirtualClock()
    recorder = MemoryRecorder(sample_every, activity=activity, topics=topics)
    spec = TrialSpec(protocol, task.id, condition.id, seed=seed, time_limit_s=limit_s)
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock, seed=seed) as band,
        SimulatedHeadset() as headset,
    ):
        devices = TrialDevices(robot, participant=hands, wristband=band, ar_sink=headset)
        result = run_trial(spec, devices, recorder, clock)
    return _result(result, recorder)


def _result(trial: TrialResult, recorder: MemoryRecorder) -> DryRunResult:
    messages = recorder.messages
    start_ns = recorder.start_ns if recorder.start_ns is not None else trial.start_ns

    def column(topic: str, key: str) -> np.ndarray:
        return np.array([payload[key] for _, payload in messages[topic]], dtype=float)

    prompts = [
        ((t_ns - start_ns) / 1e9, p["prompt_id"])
        for t_ns, p in messages[PROMPT]
        if p["event"] == "decided"
    ]
    return DryRunResult(
        duration_s=trial.duration_s,
        reached_goal=trial.end_reason == "goal_reached",
        interaction_time_s=float(trial.metrics["interaction_time_s"] or 0.0),
        final_belief=np.array(trial.final_belief),
        prompts=prompts,
        critical_fraction=recorder.critical_ticks / max(trial.ticks, 1),
        distractor_score=float(trial.metrics["distractor_score"] or 0.0),
        times_s=np.array([(t_ns - start_ns) / 1e9 for t_ns, _ in messages[ROBOT_STATE]]),
        beliefs=column(BELIEF, "belief"),
        states=column(ROBOT_STATE, "state"),
        criticality=column(CRITICALITY, "C"),
        activities=recorder.activities,
        trial=trial,
        messages=messages,
    )

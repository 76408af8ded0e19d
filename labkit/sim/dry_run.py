"""A minimal closed loop: one task, a kinematic robot, the inference, and a participant.

For calibrating a protocol and testing the participant model without devices, recording or
the session machinery. The robot is a perfect integrator of the blended command
(``s ← s + a·dt``); the GUI shows the belief and the critical-state alert; the AR overlay shows
the belief; a prompt becomes a :class:`~labkit.feedback.views.HapticCue`; the distractor's
target follows a smooth Lissajous path at about the protocol's target speed. The real trial
loop (``labkit.study``) does the same with real devices, feedback channels and the recorder.

The participant is either a :class:`~labkit.sim.participant.SimulatedParticipant` (driving the
joystick mapping, as a person would) or a function ``f(t_s, s, goals) -> a_h`` of scripted
input (for calibration).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from labkit.autonomy import SharedAutonomy
from labkit.devices.joystick_mapping import JoystickMapping, ModeSwitch
from labkit.feedback.views import GuiView, HapticCue
from labkit.sim.participant import SimulatedParticipant
from labkit.sim.view import ParticipantView

if TYPE_CHECKING:
    from labkit.study.protocol import Condition, Protocol
    from labkit.study.tasks import Task

__all__ = ["DryRunResult", "ScriptedInput", "distractor_target", "run_trial"]

#: ``f(t_s, s, goals) -> a_h``: scripted human input.
ScriptedInput = Callable[[float, np.ndarray, np.ndarray], np.ndarray]


@dataclass
class DryRunResult:
    """What one dry-run trial produced.

    Attributes
    ----------
    duration_s : float
        Trial time until the end condition.
    reached_goal : bool
        Whether it ended at the true goal (not by the time limit).
    interaction_time_s : float
        Time with ‖a_h‖ above the input deadband.
    final_belief : numpy.ndarray
        The belief at the end, (G,).
    prompts : list of (float, str)
        Time and id of each prompt.
    critical_fraction : float
        Fraction of ticks that were critical.
    distractor_score : float
        Points scored (cursor inside the target), at the protocol's points per second.
    times_s, beliefs, states, criticality : numpy.ndarray
        Samples every ``sample_every`` ticks: (N,), (N, G), (N, D), (N,).
    activities : list of str
        The participant's activity at each sample (empty for scripted input).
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


def distractor_target(t_s: float, speed: float) -> tuple[float, float]:
    """The dry run's distractor target at ``t_s``: a Lissajous path of about ``speed``/s."""
    w = max(speed, 1e-9) / 0.3  # amplitude 0.3: angular rate giving roughly this speed
    return (0.5 + 0.3 * math.sin(w * t_s), 0.5 + 0.3 * math.sin(1.37 * w * t_s + 0.9))


def run_trial(protocol: Protocol, task: Task, condition: Condition,
              participant: SimulatedParticipant | ScriptedInput, *,
              sample_every: int = 100, time_limit_s: float | None = None) -> DryRunResult:
    """Run one trial of ``task`` under ``condition`` to its end condition.

    Parameters
    ----------
    protocol : Protocol
    task : Task
    condition : Condition
    participant : SimulatedParticipant or callable
        Who steers: a simulated participant, or scripted input ``f(t_s, s, goals) -> a_h``.
    sample_every : int
        Keep one sample of belief, state and criticality per this many ticks.
    time_limit_s : float, optional
        Stop earlier than the task's limit.

    Returns
    -------
    DryRunResult
    """
    auto = protocol.autonomy
    dt = protocol.dt_s
    s = task.start_state.copy()
    sa = SharedAutonomy(task.goals_at(0.0, s), prompts=task.prompt_array, prior=task.prior,
                        **auto.shared_autonomy_kwargs())
    sim: SimulatedParticipant | None = None
    script: ScriptedInput | None = None
    if isinstance(participant, SimulatedParticipant):
        sim = participant
    else:
        script = participant
    mapping = JoystickMapping.from_protocol(protocol.joystick, task.state, auto.max_speed)
    switch = ModeSwitch(mapping)
    if sim is not None:
        sim.begin_trial(task, condition)
    limit = min(task.time_limit_s, time_limit_s or math.inf)
    has_ar, has_gui, has_haptic = (condition.has(c) for c in ("ar", "gui", "haptic"))
    cue_s = protocol.feedback.haptic_squeeze_s + protocol.feedback.haptic_pattern_s
    radius = protocol.distractor.target_radius
    belief = sa.belief
    critical = False
    cue: HapticCue | None = None
    forgotten = False
    interaction = 0.0
    score_s = 0.0
    n_critical = 0
    prompts: list[tuple[float, str]] = []
    samples: list[tuple[float, np.ndarray, np.ndarray, float]] = []
    activities: list[str] = []
    k = 0
    t = 0.0
    while True:
        t = k * dt
        goals = task.goals_at(t, s)
        if task.moving_goals:
            sa.set_goals(goals)
        if not forgotten and task.forgetting_due(s, t):
            sa.reset()
            forgotten = True
        target = distractor_target(t, protocol.distractor.target_speed)
        if sim is not None:
            if t >= sim.next_decision_s:
                view = ParticipantView(
                    s, goals, ar_belief=belief if has_ar else None,
                    gui=GuiView(task.goal_names, belief, alert=critical) if has_gui else None,
                    haptic=cue, distractor_target=target, distractor_radius=radius)
                sim.act(t, view)
            reading = sim.joystick.read()
            a_h = mapping.map(reading, switch.update(reading))
            px, py = sim.pointer.position()
            if (px - target[0]) ** 2 + (py - target[1]) ** 2 <= radius * radius:
                score_s += dt
        elif script is not None:
            a_h = np.asarray(script(t, s, goals), dtype=float)
        tick = sa.step(t, s, a_h)
        belief, critical = tick.belief, tick.critical
        n_critical += critical
        if tick.updated:
            interaction += dt
        if tick.prompt is not None:
            pid = task.prompt_ids[tick.prompt]
            prompts.append((t, pid))
            if has_haptic:
                cue = HapticCue(pid, task.prompt_array[tick.prompt], t, cue_s)
        if k % sample_every == 0:
            samples.append((t, belief, s.copy(), tick.criticality))
            if sim is not None:
                activities.append(sim.activity)
        s = s + tick.a * dt
        k += 1
        if task.is_done(s, (k) * dt) or k * dt >= limit:
            break
    if sim is not None:
        sim.end_trial(s)
    times, beliefs, states, crit = zip(*samples, strict=True)
    return DryRunResult(
        duration_s=k * dt, reached_goal=task.distance_to_true_goal(s) <= task.tolerance,
        interaction_time_s=interaction, final_belief=np.array(belief), prompts=prompts,
        critical_fraction=n_critical / k,
        distractor_score=score_s * protocol.distractor.points_per_s,
        times_s=np.array(times), beliefs=np.array(beliefs), states=np.array(states),
        criticality=np.array(crit), activities=activities)

"""The simulated participant: a model of a person in the paper's setting.

It is a model of mechanisms, not a script of the study's results. Per trial it knows its true
goal and acts through the same joystick and mouse interfaces a person uses
(:attr:`SimulatedParticipant.joystick`, :attr:`SimulatedParticipant.pointer`).

Timing
    It decides at a human rate: every ``decision_interval_s`` (±30 % jitter) and, after it
    perceives a haptic cue, ``reaction_time_s`` later. Between decisions it holds its axes and
    cursor, so :meth:`SimulatedParticipant.act` called at 1 kHz returns the held action in a
    few hundred nanoseconds (:attr:`SimulatedParticipant.next_decision_s` tells the loop when
    a fresh :class:`ParticipantView` is needed).

Attention and perception
    Its eyes are on the robot (teaching, answering, glancing) or on the distractor screen.
    It sees the AR overlay only while looking at the robot, the GUI (belief bars, alert) only
    while looking at the screen and only ``gui_reading_delay_s`` after a change, and perceives a
    prompt cue (haptic, or a plugin channel's such as an audio cue) wherever it looks.

Activities (a small state machine)
    ``teach``: it looks at the robot and steers toward its true goal with Boltzmann-noisy input:
    among the unit directions of a grid (and the exact one) in the joystick's current mode it
    picks one with probability ∝ exp(rationality · cos(direction, way to the goal)), at
    ``deflection`` of full speed (slowing within 5 cm of the goal). For 6-D tasks it switches
    between translation and rotation mode with the mode button, by which part of the way is
    longer. It stops when it believes the robot has learned: when it sees (AR) a belief in its
    goal ≥ ``confidence_threshold``; without AR after ``teach_guess_s``, then (GUI) it looks
    at the screen to ``check`` the bars and teaches again if they are low. Its effort is
    bounded: once it has taught ``teach_effort_s`` in a trial (on its own initiative; answering
    prompts does not count) it stops and leaves the rest to the robot whatever it sees, and
    from then on it only glances and answers prompts (unbounded when the protocol does not
    give ``teach_effort_s``).
    ``answer``: after a haptic cue and its reaction time it looks at the robot and pushes, for
    ``prompt_answer_s``, the one of the cue's two responses that leads toward its goal
    (Boltzmann choice with the same rationality); then it teaches on if it sees the AR overlay,
    else it trusts the robot and returns to the distractor.
    ``glance``: on the distractor it glances at the robot at random (Poisson rate
    ``glance_rate_hz`` in a condition without alerts, ``glance_rate_with_alerts_hz`` with GUI,
    haptic or another alerting channel's alerts, ``FeedbackChannel.alerts``). A glance lasts
    ``glance_duration_s``; it intervenes (teaches) when it sees a low belief (AR) or, without
    AR, when the robot does not move toward its goal.
    ``distractor``: it tracks the target with the mouse: each decision the cursor moves by
    ``distractor_skill`` of the way to the target plus noise that shrinks with skill; away from
    the screen the cursor stays where it was, so points accrue (practically) only while it
    attends. With the GUI on the screen, an alert or a low bar makes it teach.

Questionnaire
    :meth:`SimulatedParticipant.answer` answers from the :class:`~labkit.sim.answers.Experience`
    of the last condition through the response model of :mod:`labkit.sim.answers`.

Randomness: one generator per participant and purpose from :func:`labkit.seeding.component_rng`
(parameters; each trial; each questionnaire item), so a seed reproduces everything and the
order of calls to :meth:`answer` does not change the answers.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from labkit.autonomy import kernel
from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.errors import LabkitError, SimError
from labkit.feedback.stack import channel_type
from labkit.seeding import component_rng
from labkit.sim.action import SimAction
from labkit.sim.answers import Experience, answer_item, scale_latent
from labkit.sim.params import ParticipantParams

if TYPE_CHECKING:  # sim implements the study's participant contract without importing study
    from labkit.protocol.model import Condition, Protocol
    from labkit.protocol.questionnaire import Item
    from labkit.protocol.tasks import Task
    from labkit.study.participant import ParticipantView

__all__ = ["SimJoystick", "SimPointer", "SimulatedParticipant"]

_SLOW_RADIUS_M = 0.05  # it eases off the stick this close to its goal
_MODE_HYSTERESIS = 1.5  # switch mode only when the other part of the way is this much longer
_MOTION_COS_OK = 0.7  # a glance accepts robot motion this well aligned with the goal
_GLANCE_JUDGE_S = 0.5  # ... judged after watching this long
_MIN_HEADWAY = 0.1  # ... and at least this fraction of max_speed toward it
_MIN_TEACH_S = 1.0  # shortest bout of teaching once it has started
_JITTER = 0.3  # decision interval varies by ±30 %


class SimJoystick:
    """The participant's hand on the joystick: a :class:`~labkit.devices.inputs.JoystickDevice`.

    :meth:`read` returns what the participant's last :meth:`SimulatedParticipant.act` decided.
    """

    def __init__(self, participant: SimulatedParticipant) -> None:
        self._participant = participant
        self._open = False

    def connect(self) -> None:
        """Nothing to open; the participant is already there."""
        self._open = True

    def close(self) -> None:
        """Let go; safe to call twice."""
        self._open = False

    def read(self) -> JoystickReading:
        """The axes and buttons the participant holds (never blocks)."""
        return self._participant.last_action.joystick


class SimPointer:
    """The participant's hand on the mouse: a :class:`~labkit.devices.inputs.PointerDevice`."""

    def __init__(self, participant: SimulatedParticipant) -> None:
        self._participant = participant

    def connect(self) -> None:
        """Nothing to open."""

    def close(self) -> None:
        """Nothing to release."""

    def position(self) -> tuple[float, float]:
        """The cursor, normalised screen coordinates."""
        return self._participant.last_action.pointer


def _grid_directions(k: int) -> np.ndarray:
    """Unit vectors of the 3^k − 1 non-zero points of {−1, 0, 1}^k."""
    points = np.array([p for p in itertools.product((-1.0, 0.0, 1.0), repeat=k) if any(p)])
    return points / np.sqrt(kernel.row_sq_norms(points))[:, np.newaxis]


class SimulatedParticipant:
    """A simulated participant (see the module docstring for the model).

    Parameters
    ----------
    protocol : Protocol
        The study protocol (joystick map, max speed, questionnaire scale points).
    params : ParticipantParams
        This participant's parameters.
    seed : int
        The session's seed.
    participant_index : int
        Which participant (seeds its streams).

    Examples
    --------
    >>> from labkit.protocol.model import bundled_protocol, load_protocol
    >>> from labkit.study.participant import ParticipantView
    >>> protocol = load_protocol(bundled_protocol("demo-quick"))
    >>> sim = SimulatedParticipant.from_protocol(protocol, participant_index=0, seed=1)
    >>> task = protocol.task("sorting")
    >>> sim.begin_trial(task, protocol.condition("ar_haptic"))
    >>> view = ParticipantView(task.start_state, task.goals_at(0.0, task.start_state),
    ...                        ar_belief=task.prior)
    >>> action = sim.act(0.0, view)
    >>> action.activity, action.looking_at_robot, len(action.joystick.axes)
    ('teach', True, 4)
    """

    #: The class :meth:`from_protocol` makes for need-driven parameters
    #: (:class:`labkit.sim.need_driven.NeedDrivenParticipant`, which registers itself here).
    need_driven_model: ClassVar[type[SimulatedParticipant] | None] = None

    def __init__(
        self, protocol: Protocol, params: ParticipantParams, *, seed: int, participant_index: int
    ) -> None:
        self.protocol = protocol
        self.params = params
        self.seed = int(seed)
        self.index = int(participant_index)
        self._points = protocol.questionnaire.points
        self._experience: dict[str, Experience] = {}
        self._condition: Condition | None = None
        self._trial_count = 0
        self._trial_open = False
        self._pointer = (0.5, 0.5)
        self._idle = JoystickReading((0.0,) * 6, ())
        self._action = SimAction(self._idle, self._pointer, False, "distractor")
        self._next_s = math.inf
        self.joystick = SimJoystick(self)
        self.pointer = SimPointer(self)

    @classmethod
    def from_protocol(
        cls, protocol: Protocol, participant_index: int, seed: int
    ) -> SimulatedParticipant:
        """Participant ``participant_index`` of a simulated study under session seed ``seed``.

        Its parameters are drawn from the protocol's ``simulated_participant`` spread; when
        the spread gives the need-driven parameters it is a
        :class:`~labkit.sim.need_driven.NeedDrivenParticipant`.
        """
        rng = component_rng(seed, "sim", participant_index, "params")
        params = ParticipantParams.draw(protocol.simulated_participant, rng)
        if params.need_driven and cls is SimulatedParticipant:
            need_driven = SimulatedParticipant.need_driven_model
            if need_driven is None:  # pragma: no cover - labkit.sim's __init__ registers it
                raise SimError("the need-driven participant model is not loaded (labkit.sim)")
            return need_driven(protocol, params, seed=seed, participant_index=participant_index)
        return cls(protocol, params, seed=seed, participant_index=participant_index)

    # ------------------------------------------------------------------ public state
    @property
    def last_action(self) -> SimAction:
        """What the last :meth:`act` decided (what the devices report)."""
        return self._action

    @property
    def next_decision_s(self) -> float:
        """Trial time of the next decision; before it, :meth:`act` ignores its view."""
        return self._next_s

    @property
    def activity(self) -> str:
        """The current activity (``teach``, ``answer``, ``glance``, ``check``, ``distractor``)."""
        return self._activity

    def experience(self, condition_id: str | None = None) -> Experience:
        """What it experienced in ``condition_id`` (default: the current/last condition)."""
        cid = condition_id or (self._condition.id if self._condition else None)
        if cid is None or cid not in self._experience:
            raise SimError(
                f"the participant has no experience of condition {cid!r} yet; "
                "run a trial with begin_trial() first"
            )
        return self._experience[cid]

    # ------------------------------------------------------------------ memory
    def memory(self) -> dict[str, Any]:
        """What it remembers of the session so far, as JSON-able data.

        A session stores this after every trial, so a session resumed in a new process
        (after a kill) gives it back with :meth:`remember`: the questionnaire then asks about
        what it lived through, and later trials draw the random streams they would have.
        """
        return {
            "trials": self._trial_count,
            "condition": self._condition.id if self._condition else None,
            "experience": {cid: dataclasses.asdict(e) for cid, e in self._experience.items()},
        }

    def remember(self, memory: dict[str, Any]) -> None:
        """Take back what :meth:`memory` returned (before the first trial of a resumed session).

        Raises
        ------
        SimError
            When ``memory`` is not what :meth:`memory` returns.
        """
        try:
            experience = {str(cid): Experience(**e) for cid, e in memory["experience"].items()}
            trials = int(memory["trials"])
            condition = memory["condition"]
            current = None if condition is None else self.protocol.condition(condition)
        except (KeyError, TypeError, AttributeError, ValueError, LabkitError) as error:
            raise SimError(f"cannot restore the simulated participant's memory: {error}") from None
        self._experience, self._trial_count, self._condition = experience, trials, current

    # ------------------------------------------------------------------ per trial
    def begin_trial(self, task: Task, condition: Condition) -> None:
        """Start a trial of ``task`` under ``condition``; the first :meth:`act` is at t = 0."""
        if self._trial_open:
            self.end_trial()
        self._trial_open = True
        self._condition = condition
        self._task = task
        self._exp = self._experience.setdefault(condition.id, Experience())
        self._exp.trials += 1
        self._trial_count += 1
        self._rng = component_rng(self.seed, "sim", self.index, "trial", self._trial_count)
        # The condition's speed bound (a condition may override the protocol's autonomy).
        max_speed = self.protocol.autonomy_for(condition.id).max_speed
        self._mapping = JoystickMapping.from_protocol(self.protocol.joystick, task.state, max_speed)
        self._max_speed = max_speed  # m/s at full deflection
        self._max_speed_mps = self._max_speed  # (for judging the robot's motion)
        self._true = task.true_goal_index
        self._has_ar = condition.has("ar")
        self._has_gui = condition.has("gui")
        # An alerting channel (the GUI's text, a haptic or a plugin's cue) draws more glances.
        self._has_alerts = any(channel_type(c).alerts for c in condition.channels)
        self._glance_rate = (
            self.params.glance_rate_with_alerts_hz
            if self._has_alerts
            else self.params.glance_rate_hz
        )
        self._idle = JoystickReading((0.0,) * self._mapping.n_axes, self._mapping.buttons_for())
        # Candidate directions per mode, embedded in the D-dimensional state.
        self._mode_index = {}
        self._candidates = {}
        for mode, comps in (("translation", ("x", "y", "z")), ("rotation", ("rx", "ry", "rz"))):
            idx = np.array([i for i, c in enumerate(task.state) if c in comps], dtype=np.intp)
            if len(idx) == 0 or mode not in self._mapping.modes:
                continue
            grid = np.zeros((3 ** len(idx) - 1, task.dim))
            grid[:, idx] = _grid_directions(len(idx))
            self._mode_index[mode] = idx
            self._candidates[mode] = grid
        self._mode = "translation"
        self._mode_held = False
        self._last_t = 0.0
        self._last_cue_onset = -math.inf
        self._pending_cue: Any = None
        self._pending_cue_t = math.inf
        self._gui_noticed_t: float | None = None
        self._answer_velocity = np.zeros(task.dim)
        self._answer_end = 0.0
        self._last_s = task.start_state
        self._pointer = (0.5, 0.5)
        self._effort_left_s = self.params.teach_effort_s
        self._start_teach(0.0, intervention=False)
        self._next_s = 0.0
        self._action = SimAction(self._idle, self._pointer, True, "teach")

    def end_trial(self, final_state: np.ndarray | None = None) -> None:
        """Close the trial: the participant sees where the robot ended (default: last seen).

        Called by the loop at a trial's end; :meth:`begin_trial` calls it when the loop did
        not.
        """
        if not self._trial_open:
            return
        self._trial_open = False
        if final_state is not None:
            self._last_s = np.asarray(final_state, dtype=float)
        if self._task.distance_to_true_goal(self._last_s) <= self._task.tolerance:
            self._exp.reached_goal += 1

    # ------------------------------------------------------------------ per tick
    def act(self, t_s: float, view: ParticipantView) -> SimAction:
        """The participant's action at trial time ``t_s`` given what it could see.

        Nearly free between decisions: it returns the held action without looking at
        ``view``.
        """
        if t_s < self._next_s:
            return self._action
        return self._decide(t_s, view)

    def _decide(self, t: float, view: ParticipantView) -> SimAction:
        p = self.params
        self._account(t, view)
        self._last_s = view.s
        cue = view.haptic
        if cue is not None and cue.onset_s > self._last_cue_onset:
            self._last_cue_onset = cue.onset_s
            self._exp.prompts += 1
            self._pending_cue, self._pending_cue_t = cue, t + p.reaction_time_s
        if self._pending_cue is not None and t >= self._pending_cue_t:
            self._start_answer(t, view, self._pending_cue)
            self._pending_cue, self._pending_cue_t = None, math.inf

        getattr(self, f"_on_{self._activity}")(t, view)

        axes, buttons = self._hands(t, view)
        looking = self._activity in ("teach", "answer", "glance")
        if not looking:
            self._track_target(view)
        self._action = SimAction(
            JoystickReading(axes, buttons), self._pointer, looking, self._activity
        )
        interval = p.decision_interval_s * (1.0 + _JITTER * (2.0 * self._rng.random() - 1.0))
        self._next_s = min(t + interval, self._pending_cue_t)
        return self._action

    def _account(self, t: float, view: ParticipantView) -> None:
        """Add the time since the last decision to the experience, by what it was doing."""
        dt = max(0.0, t - self._last_t)
        self._last_t = t
        e, a = self._exp, self._action
        e.time_s += dt
        if a.looking_at_robot:
            e.looking_at_robot_s += dt
            if self._has_ar:
                e.belief_seen_s += dt
        elif self._has_gui:
            e.belief_seen_s += dt
        if any(a.joystick.axes):
            e.teaching_s += dt
        if a.activity == "teach":
            self._effort_left_s -= dt
        if a.activity == "check":
            e.checking_s += dt

    # ------------------------------------------------------------------ activities
    def _believed_learned(self, belief: np.ndarray | None) -> bool:
        return belief is not None and belief[self._true] >= self.params.confidence_threshold

    def _effort_spent(self) -> bool:
        """It has taught ``teach_effort_s`` this trial: it teaches no more on its own."""
        return self._effort_left_s <= 0.0

    def _start_teach(self, t: float, *, intervention: bool) -> None:
        self._activity = "teach"
        self._teach_start = t
        if intervention:
            self._exp.interventions += 1

    def _start_distractor(self, t: float) -> None:
        self._activity = "distractor"
        self._gui_noticed_t = None
        rate = self._glance_rate
        self._next_glance = t + (self._rng.exponential(1.0 / rate) if rate > 0 else math.inf)

    def _start_answer(self, t: float, view: ParticipantView, cue: Any) -> None:
        responses = np.asarray(cue.responses, dtype=float)
        way = view.goals[self._true] - view.s
        self._answer_velocity = responses[self._boltzmann(responses, way)]
        self._activity = "answer"
        self._answer_end = t + self.params.prompt_answer_s

    def _on_teach(self, t: float, view: ParticipantView) -> None:
        if self._effort_spent():
            self._start_distractor(t)
        elif self._has_ar:
            # It gives the robot a push of at least _MIN_TEACH_S before it trusts what it sees.
            if t - self._teach_start >= _MIN_TEACH_S and self._believed_learned(view.ar_belief):
                self._start_distractor(t)
        elif t - self._teach_start >= self.params.teach_guess_s:
            if self._has_gui:
                self._activity = "check"
                self._check_start = t
            else:
                self._start_distractor(t)

    def _on_answer(self, t: float, view: ParticipantView) -> None:
        if t >= self._answer_end:
            if (
                self._has_ar
                and not self._believed_learned(view.ar_belief)
                and not self._effort_spent()
            ):
                self._start_teach(t, intervention=False)
            else:  # it has turned to the robot anyway: watch where it goes now
                self._start_glance(t, view)

    def _on_check(self, t: float, view: ParticipantView) -> None:
        if t - self._check_start < self.params.gui_reading_delay_s:
            return
        gui = view.gui
        if gui is not None and gui.alert:
            self._exp.alerts_read += 1
        if gui is not None and not gui.alert and self._believed_learned(gui.belief):
            self._start_distractor(t)
        else:
            self._start_teach(t, intervention=False)

    def _start_glance(self, t: float, view: ParticipantView) -> None:
        self._activity = "glance"
        self._glance_start = t
        self._glance_s = view.s
        self._glance_end = t + self.params.glance_duration_s

    def _on_glance(self, t: float, view: ParticipantView) -> None:
        if self._effort_spent():  # it only watches now
            if t >= self._glance_end:
                self._start_distractor(t)
            return
        if self._has_ar and not self._believed_learned(view.ar_belief):
            self._start_teach(t, intervention=True)
            return
        if t - self._glance_start >= min(_GLANCE_JUDGE_S, self.params.glance_duration_s):
            # Is the robot making headway toward the goal: aligned, and not merely creeping?
            moved = view.s - self._glance_s
            way = view.goals[self._true] - view.s
            distance = kernel.norm(way)
            travelled = kernel.norm(moved)
            progress = kernel.dot(moved, way) / max(distance, 1e-12)
            headway = (
                travelled > 0
                and progress / travelled >= _MOTION_COS_OK
                and progress >= _MIN_HEADWAY * self._max_speed_mps * (t - self._glance_start)
            )
            if distance > self._task.tolerance and not headway:
                self._start_teach(t, intervention=True)
                return
        if t >= self._glance_end:
            self._start_distractor(t)

    def _on_distractor(self, t: float, view: ParticipantView) -> None:
        gui = view.gui
        if self._effort_spent():  # it has left the rest to the robot: the screen moves it no more
            gui = None
        if gui is not None and (gui.alert or not self._believed_learned(gui.belief)):
            if self._gui_noticed_t is None:
                self._gui_noticed_t = t
            elif t - self._gui_noticed_t >= self.params.gui_reading_delay_s:
                if gui.alert:
                    self._exp.alerts_read += 1
                self._start_teach(t, intervention=True)
                return
        else:
            self._gui_noticed_t = None
        if t >= self._next_glance:
            self._start_glance(t, view)

    # ------------------------------------------------------------------ hands
    def _boltzmann(self, candidates: np.ndarray, way: np.ndarray) -> int:
        """Index of a candidate action, P ∝ exp(rationality · cos(candidate, way))."""
        norms = np.sqrt(kernel.row_sq_norms(candidates)) * max(kernel.norm(way), 1e-12)
        cos = kernel.row_dots(candidates, way) / np.maximum(norms, 1e-12)
        logits = self.params.rationality * (cos - cos.max())
        weights = kernel.exp_of(logits)
        # math.fsum: a correctly rounded total, the same on every CPU (see labkit.autonomy.kernel)
        return int(self._rng.choice(len(candidates), p=weights / math.fsum(weights)))

    def _hands(self, t: float, view: ParticipantView) -> tuple[tuple[float, ...], tuple[bool, ...]]:
        """Axes and buttons for the current activity (mode switches included)."""
        if self._activity == "teach":
            wanted = view.goals[self._true] - view.s
        elif self._activity == "answer":
            wanted = self._answer_velocity
        else:
            return self._idle.axes, self._idle.buttons
        if self._mode_held:  # release the mode button before pressing it again
            self._mode_held = False
        elif self._wanted_mode(wanted) != self._mode:
            self._mode = self._wanted_mode(wanted)
            self._mode_held = True
            return self._idle.axes, self._mapping.buttons_for(mode_pressed=True)
        velocity = self._steer(wanted) if self._activity == "teach" else wanted
        return self._mapping.axes_for(velocity, self._mode), self._idle.buttons

    def _wanted_mode(self, velocity: np.ndarray) -> str:
        """The mode for ``velocity``: the current one unless the other part is much longer."""
        if len(self._candidates) < 2:
            return "translation"
        parts = {
            m: kernel.norm(np.ascontiguousarray(velocity[i])) for m, i in self._mode_index.items()
        }
        other = "rotation" if self._mode == "translation" else "translation"
        return other if parts[other] > _MODE_HYSTERESIS * parts[self._mode] else self._mode

    def _steer(self, way: np.ndarray) -> np.ndarray:
        """A Boltzmann-noisy full-deflection velocity along ``way`` in the current mode."""
        idx = self._mode_index[self._mode]
        part = np.zeros_like(way)
        part[idx] = way[idx]
        distance = kernel.norm(part)
        if distance < 1e-9:
            return part
        candidates = np.vstack([part / distance, self._candidates[self._mode]])
        direction = candidates[self._boltzmann(candidates, part)]
        speed = self.params.deflection * min(1.0, distance / _SLOW_RADIUS_M) * self._max_speed
        return direction * speed

    def _track_target(self, view: ParticipantView) -> None:
        skill = self.params.distractor_skill
        target = np.asarray(view.distractor_target)
        noise = self._rng.normal(0.0, (1.0 - skill) * 2.0 * view.distractor_radius, 2)
        x, y = np.clip(
            np.asarray(self._pointer) + skill * (target - self._pointer) + noise, 0.0, 1.0
        )
        self._pointer = (float(x), float(y))

    # ------------------------------------------------------------------ questionnaire
    def answer(self, item: Item, condition_id: str | None = None) -> int:
        """The answer (1..points, or one of an instrument item's own values) to questionnaire
        ``item`` about ``condition_id``.

        ``condition_id`` defaults to the condition of the last trial.
        """
        cid = condition_id or self._last_condition_id()
        exp = self.experience(cid)
        rng = component_rng(self.seed, "sim", self.index, "answer", cid, item.id)
        latent = scale_latent(item.scale, exp.features())
        # An instrument's item has its own format: answered as a Likert item of as many
        # points as the format offers, then mapped onto its values (a TLX rating 0..100).
        offered = item.response.values if item.response is not None else None
        answer = answer_item(
            latent,
            reverse=item.reverse,
            points=len(offered) if offered is not None else self._points,
            bias=self.params.answer_bias,
            noise=float(rng.normal(0.0, self.params.answer_noise_sd)),
        )
        return offered[answer - 1] if offered is not None else answer

    def comment(self, condition_id: str | None = None) -> str:
        """A free-text comment about the condition, from what it experienced."""
        exp = self.experience(condition_id or self._last_condition_id())
        parts = []
        if exp.prompts:
            parts.append(f"the robot asked me for help {exp.prompts} times")
        if exp.interventions:
            parts.append(f"I stepped in {exp.interventions} times on my own")
        if exp.trials and exp.reached_goal < exp.trials:
            parts.append(
                f"{exp.trials - exp.reached_goal} of {exp.trials} trials did not reach my goal"
            )
        return ("; ".join(parts) + ".").capitalize() if parts else ""

    def _last_condition_id(self) -> str:
        condition = self._condition
        if condition is None:
            raise SimError("the participant has not run any trial yet")
        return condition.id

"""The trial controller: one trial's logic as ``start / step / stop``, in panda-py's manner.

:class:`TrialController` knows the task, the condition, the inference and the devices; the
runner (:class:`~labkit.study.trial_loop.TrialLoop`) owns time: it waits for each tick, calls
:meth:`TrialController.step`, ends the trial on a stop request or missed deadlines, and stops
the robot whatever happens. Each control tick, in this order:

1. **input** — the participant's joystick reading (a device, or the simulated participant, who
   acts on what the condition showed it at its last decision) → :class:`JoystickMapping` → a_h;
2. **robot state** — ``robot.state()`` → the task state s;
3. **goals and forgetting** — moving goals' targets (``task.goals_at``) → ``set_goals``; at the
   protocol's moment the belief is reset to the prior (a ``forgetting`` trial event);
4. **inference** — ``SharedAutonomy.step(t, s, a_h)``;
5. **command** — ``task.command_from_action(a)`` → ``robot.command`` (the backend's safety stage
   and watchdog apply); none while the joystick is away, a still twist during the task's
   start delay (``Task.start_delay``: the robot held for a random time at the start);
6. **feedback** — the prompt decision is recorded in every condition
   (:class:`~labkit.feedback.PromptLog`), then the condition's channels;
7. **recording** — the six per-tick messages in one queue entry
   (:class:`~labkit.study.trial_messages.TrialMessages`; a null recorder that keeps none of
   them is only told whether the tick was critical);
8. the **distractor** (:mod:`labkit.study.distractor_drivers`) with the participant's cursor;
9. the **end condition** — the true goal reached within the tolerance, or the time limit.

A joystick that disconnects stops the robot at once and pauses the trial (every stream is still
recorded); a reconnect resumes it, and one that stays away ``joystick_timeout_s`` ends the trial
as ``joystick_lost``.
"""

from __future__ import annotations

import contextlib
import math
import time
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from labkit.autonomy import SharedAutonomy, kernel
from labkit.channels import PROMPT, TRIAL_EVENTS
from labkit.clock import Clock
from labkit.devices.distractor.game import LOW_FRAME_RATE
from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping, ModeSwitch
from labkit.devices.robot.pose import Pose
from labkit.feedback import FeedbackContext, FeedbackStack, PromptLog
from labkit.record.measures import interaction_time_s, prompts_delivered, teaching_efficiency
from labkit.seeding import component_rng
from labkit.study.distractor_drivers import make_distractor
from labkit.study.fast_path import FastPathFactory
from labkit.study.participant import ParticipantAction
from labkit.study.trial import ABORTS, Recorder, TrialDevices, TrialError, TrialResult, TrialSpec
from labkit.study.trial_messages import (
    RobotAtRest,
    TickRecord,
    TrialMessages,
    keeps_tick_messages,
)
from labkit.study.view_builder import ViewBuilder

__all__ = ["AutonomyFactory", "LiveState", "TrialController"]

#: A log time later than any trial's (ns): "never due".
_NEVER_NS = 2**62


#: Builds a trial's inference: :class:`~labkit.autonomy.SharedAutonomy` itself or an
#: instrumented subclass (the benchmarks' timers, the tests' tracers), called with the
#: constructor's arguments.
AutonomyFactory = type[SharedAutonomy]


class LiveState:
    """What a running trial exposes for display (read from other threads; display only)."""

    __slots__ = ("belief", "distance_m", "prompts", "t_s", "tick")

    def __init__(self) -> None:
        self.tick = 0
        self.t_s = 0.0
        self.belief: tuple[float, ...] = ()
        self.distance_m = math.nan
        self.prompts = 0


@dataclass(frozen=True, slots=True)
class TrialSetting:
    """A started trial's constants: the tick period (ns) and ``dt`` (s), the goal tolerance
    squared (m²), whether reaching the goal ends the trial, the time limit (s)."""

    period_ns: int
    dt_s: float
    tolerance_sq: float
    end_at_goal: bool
    time_limit_s: float


@dataclass(frozen=True, slots=True)
class HeldInput:
    """The human command ``a_h`` the next tick acts on, when the participant next decides
    (trial seconds), whether the joystick is away, whether forgetting was applied and whether
    a scripted certainty is still to come (it counts the effort tick by tick)."""

    a_h: NDArray[np.float64]
    next_decision_s: float
    joystick_lost: bool
    forgotten: bool
    certainty_pending: bool = False


class TrialController:
    """One trial of one task in one condition: :meth:`start`, :meth:`step` per tick, :meth:`stop`.

    Parameters
    ----------
    spec : TrialSpec
        The trial.
    devices : TrialDevices
        Connected devices.
    recorder : Recorder
        The trial's recorder.
    clock : Clock
        The session clock.
    joystick_timeout_s : float
        How long a disconnected joystick may stay away before the trial ends (seconds).
    """

    #: Builds the trial's inference (a benchmark may substitute an instrumented subclass).
    autonomy_factory: AutonomyFactory = SharedAutonomy
    #: Builds the trial's fast path, if any (design runs inject
    #: :class:`labkit.design.quiet_ticks.QuietTicks`; see :mod:`labkit.study.fast_path`).
    fast_path: FastPathFactory | None = None

    def __init__(
        self,
        spec: TrialSpec,
        devices: TrialDevices,
        recorder: Recorder,
        clock: Clock,
        *,
        joystick_timeout_s: float = 10.0,
    ) -> None:
        protocol = spec.protocol
        try:
            self.task = protocol.task(spec.task_id)
            self.condition = protocol.condition(spec.condition_id)
        except (KeyError, LookupError) as error:
            raise TrialError(f"cannot run trial: {error}") from None
        self.spec, self.devices, self.recorder, self.clock = spec, devices, recorder, clock
        self.joystick_timeout_s = joystick_timeout_s
        self.stack = FeedbackStack.from_ids(self.condition.channels)
        if devices.participant is None and devices.joystick is None:
            raise TrialError(
                "a trial needs a participant: pass TrialDevices(participant=...) for a simulated "
                "one or joystick=... (and pointer=...) for a person"
            )
        if self.stack.get("haptic") is not None and devices.wristband is None:
            raise TrialError(
                f"condition {self.condition.id!r} has the haptic channel but no wristband was "
                "given; pass TrialDevices(wristband=SimulatedWristband(clock)) for a dry run"
            )
        #: Live progress, for a display thread.
        self.live = LiveState()
        #: Control ticks run so far.
        self.ticks = 0
        #: Free text about the end (set with the end reason).
        self.detail = ""

    # ------------------------------------------------------------------------------ start
    def start(
        self,
        *,
        period_ns: int,
        realtime: bool = False,
        start_data: Mapping[str, object] | None = None,
    ) -> int:
        """Reset the robot, build the inference, record the start; return the start time (ns).

        ``period_ns`` is the runner's tick period; ``realtime`` whether the trial runs under
        ``SCHED_FIFO`` (recorded in the start event); ``start_data`` more fields for the start
        event (the session's timing check).
        """
        spec, task, devices, clock = self.spec, self.task, self.devices, self.clock
        protocol = spec.protocol
        # the task's own criticality threshold and rationality, where it gives them
        params = protocol.autonomy_for(self.condition.id).for_task(task)
        robot = devices.robot
        start_state = robot.reset(Pose.from_rpy(task.start_position, task.start_rpy))
        self.s = task.state_from_pose(start_state.pose.position, start_state.pose.orientation)
        sa = self.sa = self.autonomy_factory(
            task.goals_at(0.0, self.s),
            prompts=task.prompt_array,
            prior=task.prior,
            prompt_sigma=task.prompt_sigmas(params.sigma),
            rotation=task.rotation_mask,
            **params.shared_autonomy_kwargs(),
        )
        self.mapping = JoystickMapping.from_protocol(
            protocol.joystick, task.state, params.max_speed
        )
        self._modes = ModeSwitch(self.mapping)
        self._single_mode = len(self.mapping.modes) == 1
        self.start_ns = start_ns = clock.now_ns()
        # The robot is held still until this log time (Task.start_delay), drawn per trial.
        delay_ns = self._start_delay_ns()
        self.held_until_ns = start_ns + delay_ns
        self.t_ns = start_ns
        self._period_ns, self._dt_s = period_ns, period_ns / 1e9
        write = self.recorder.write
        ctx = FeedbackContext.for_task(
            task,
            protocol.feedback,
            write=write,
            clock=clock,
            targets=lambda: sa.goals,
            start_ns=start_ns,
            ar_sink=devices.ar_sink,
            wristband=devices.wristband,
            screen=devices.gui_screen,
            keeps_frames=keeps_tick_messages(self.recorder),
            alert_prompt=sa.alert_prompt,
        )
        self.prompt_log = PromptLog(
            task.prompt_ids, ctx.prompt_patterns, delivered=self.stack.delivers_prompts
        )
        # A simulated robot is drawn on the participant's screen: its end effector is the
        # state's x, y, z (metres), read when the screen is polled.
        self.distractor = make_distractor(
            spec, devices, protocol, write, lambda: tuple(float(v) for v in self.s[:3])
        )
        source = (
            "simulated"
            if devices.participant is not None
            else str(getattr(devices.joystick, "source", "gamepad"))
        )
        self.messages = TrialMessages(
            self.recorder,
            clock,
            source=source,
            backend=robot.kind,
            alpha=params.alpha,
            sigma=params.sigma,
            period_ns=period_ns,
        )
        self.messages.start(
            start_ns,
            {
                "task": task.id,
                "condition": self.condition.id,
                "channels": list(self.condition.channels),
                "true_goal": task.true_goal,
                "goal_ids": list(task.goal_ids),
                "practice": spec.practice,
                "control_rate_hz": float(protocol.control_rate_hz),
                "seed": spec.seed,
                "prior": [float(b) for b in sa.belief],
                "robot": robot.kind,
                "input_source": source,
                "realtime": realtime,
                **self._condition_overrides(),
                **({"start_delay_s": delay_ns / 1e9} if task.start_delay is not None else {}),
                **(start_data or {}),
            },
            {"robot": robot, "wristband": devices.wristband, "ar": devices.ar_sink},
        )
        self._bind()
        # A stop logged before this trial belongs to the trial it ended (whose end or abort
        # event reports it); anything else still pending (a watchdog between trials) is a
        # fault of this trial's start.
        earlier = [e for e in robot.pop_events() if e.kind != "stop"]
        if earlier:
            self.messages.safety(earlier, start_ns)
        if devices.participant is not None:
            devices.participant.begin_trial(task, self.condition)
        self.stack.start(ctx)
        self.distractor.start(start_ns)
        #: The fast path, or ``None`` (none injected, or not applicable to this trial).
        self.quiet = self.fast_path(self) if self.fast_path is not None else None
        return start_ns

    def _bind(self) -> None:
        """The per-tick state and the bound methods :meth:`step` calls."""
        task, devices, sa, spec = self.task, self.devices, self.sa, self.spec
        robot = devices.robot
        self.time_limit_s = task.time_limit_s if spec.time_limit_s is None else spec.time_limit_s
        self._end_at_goal, self._tolerance_sq = spec.end_at_goal, task.tolerance**2
        self._final_target = task.final_target()
        self._moving, self._has_forgetting = task.moving_goals, task.forgetting is not None
        self._goals_at, self._step_sa = task.goals_at, sa.step
        self._state_from_pose, self._command_from_action = (
            task.state_from_pose,
            task.command_from_action,
        )
        self._robot_state, self._command, self._pop_events = (
            robot.state,
            robot.command,
            robot.pop_events,
        )
        self._on_ticks = [c.on_tick for c in self.stack]
        self._participant = devices.participant
        self._view_of = (
            ViewBuilder(self.stack, devices, self.distractor)
            if devices.participant is not None
            else None
        )
        self._next_decision_s = -math.inf
        self._action: ParticipantAction  # set at the first tick (the first decision is due)
        self._cursor: tuple[float, float] = (0.5, 0.5)
        self._last_buttons: tuple[bool, ...] | None = None
        self._buttons: list[int] = []
        self._last_axes: tuple[float, ...] | None = None
        self._last_mode = ""
        self._a_h = np.zeros(task.dim)
        self._lost_at_s: float | None = None
        self._forgotten = False
        # A scripted certainty (Task.scripted_certainty) is due once this many ticks have
        # taught the inference; -1 when the task has none or it was applied.
        certain = task.scripted_certainty
        self._certain_after_ticks = (
            -1 if certain is None else max(0, math.ceil(certain.after_effort_s / self._dt_s - 1e-9))
        )
        self._taught_ticks = 0
        # A scripted belief (Task.scripted_belief) is set at the first tick at or after this
        # trial time; inf when the task has none or it was set.
        scripted = task.scripted_belief
        self._scripted_at_s = math.inf if scripted is None else scripted.at_s
        self._hold = np.zeros(6)  # the twist that holds the robot still (the start delay)
        # Each tick's time and whether it taught the inference (‖a_h‖ > deadband): the
        # interaction time is computed from them at the end, by the measures' one definition.
        self._tick_ns: list[int] = []
        self._taught: list[bool] = []
        self._virtual = self.clock.virtual
        self._keeps_ticks, self._count_critical = (
            self.messages.keeps_ticks,
            self.messages.count_critical,
        )

    # ---------------------------------------------------------- what a fast path may use
    def setting(self) -> TrialSetting:
        """The started trial's constants a fast path computes with."""
        return TrialSetting(
            self._period_ns, self._dt_s, self._tolerance_sq, self._end_at_goal, self.time_limit_s
        )

    def held_input(self) -> HeldInput:
        """What the next tick will act on, unless the participant decides anew at it."""
        return HeldInput(
            self._a_h,
            self._next_decision_s,
            self._lost_at_s is not None,
            self._forgotten,
            self._certain_after_ticks >= 0,
        )

    def account_ticks(
        self, first_ns: int, taught: list[bool], s: NDArray[np.float64], critical: int
    ) -> None:
        """Book ``len(taught)`` ticks run elsewhere from ``first_ns`` on, as :meth:`step` does.

        ``taught`` says per tick whether it updated the belief (for the interaction time),
        ``s`` is the last tick's task state and ``critical`` how many were critical (for the
        null recorder's count). The live display updates if a 128-tick boundary was crossed.
        """
        n = len(taught)
        last_ns = first_ns + (n - 1) * self._period_ns
        self._tick_ns.extend(range(first_ns, last_ns + 1, self._period_ns))
        self._taught.extend(taught)
        self._taught_ticks += sum(taught)
        if critical:
            self._count_critical(critical)
        self.s, self.t_ns = s, last_ns
        before, self.ticks = self.ticks, self.ticks + n
        if before >> 7 != self.ticks >> 7:  # the display's every-128-ticks update
            self._show_live((last_ns - self.start_ns) / 1e9)

    # ------------------------------------------------------------------------------- step
    def step(self, due_ns: int, t_ns: int, work_start_ns: int) -> str:
        """Run the control tick due at ``due_ns`` (now ``t_ns``); return an end reason or ``""``.

        ``work_start_ns`` is the tick's ``perf_counter_ns`` start (compute time, wall clock).
        """
        i, sa, messages = self.ticks, self.sa, self.messages
        self.t_ns = t_ns
        t_s = (t_ns - self.start_ns) / 1e9
        reading = self._read_input(t_s, t_ns)  # 1. input
        lost = not reading.connected or self._lost_at_s is not None
        if lost and self._input_lost(reading, t_s, t_ns, i):
            return "joystick_lost"
        if reading.buttons is not self._last_buttons and self._buttons_changed(reading):
            return "stop_button"
        mode = "translation" if self._single_mode else self._modes.update(reading)
        if reading.axes != self._last_axes or mode != self._last_mode:
            # A held stick repeats its reading: map it once (a pure function of axes, mode).
            self._a_h = self.mapping.map(reading, mode)
            self._last_axes, self._last_mode = reading.axes, mode
        a_h = self._a_h
        pose = self._robot_state().pose  # 2. robot state
        s = self.s = self._state_from_pose(pose.position, pose.orientation)
        if self._moving:  # 3. goals and forgetting
            sa.set_goals(self._goals_at(t_s, s))
        reset = self._has_forgetting and not self._forgotten and self._forget(s, t_s, t_ns, i)
        if 0 <= self._certain_after_ticks <= self._taught_ticks:
            reset = self._make_certain() or reset
        if t_s >= self._scripted_at_s:
            reset = self._set_scripted_belief() or reset
        tick = self._step_sa(t_s, s, a_h)  # 4. inference
        self._taught_ticks += tick.updated
        safety = "ok" if self._lost_at_s is None else "stopped"
        if safety == "ok":  # 5. command (none while the joystick is away: the robot stays put)
            held = t_ns < self.held_until_ns  # the task's start delay: the robot stays put
            self._command(self._hold if held else self._command_from_action(tick.a), self._dt_s)
        events = self._pop_events()
        if events:
            safety = messages.safety(events, t_ns)
        if tick.prompt is not None:  # 6. feedback
            messages.write(
                PROMPT, t_ns, self.prompt_log.decision(i, tick.prompt, tick.information_gain)
            )
        for on_tick in self._on_ticks:
            on_tick(i, tick, s, t_ns)
        self._tick_ns.append(t_ns)
        self._taught.append(tick.updated)
        if self._keeps_ticks:  # 7. recording
            messages.tick(
                TickRecord(
                    i,
                    due_ns,
                    t_ns,
                    None if self._virtual else time.perf_counter_ns() - work_start_ns,
                    reading,
                    self._buttons,
                    a_h,
                    mode,
                    self._lost_at_s is None,
                    s,
                    pose.position,
                    safety,
                    tick,
                    reset,
                    sa.goals if self._moving else None,
                )
            )
        elif tick.critical:  # a null recorder: no payloads, only the count it keeps
            self._count_critical()
        self.distractor.on_tick(t_ns, self._cursor)  # 8. distractor
        self.ticks = i + 1
        # 9. end conditions
        if self._end_at_goal and kernel.sq_distance(s, self._final_target) <= self._tolerance_sq:
            return "goal_reached"
        if t_s >= self.time_limit_s:
            return "time_limit"
        if not self.ticks & 127:
            self._show_live(t_s)
        return ""

    # ------------------------------------------------------------ the steps' rarer parts
    def _read_input(self, t_s: float, t_ns: int) -> JoystickReading:
        participant, view_of = self._participant, self._view_of
        if participant is not None and view_of is not None:
            # Between its decisions the participant holds its action: no view needed.
            if t_s >= self._next_decision_s:
                self._action = participant.act(t_s, view_of(self.s, self.sa.goals))
                self._next_decision_s = participant.next_decision_s
            self._cursor = self._action.pointer
            return self._action.joystick
        joystick = self.devices.joystick
        if joystick is None:  # __init__ refuses such devices; a caller may have changed them
            raise TrialError("the trial's devices lost both participant and joystick")
        reading = joystick.read()
        pointer = self.devices.pointer
        if pointer is not None and self.distractor.frame_due(t_ns):
            self._cursor = pointer.position()
        return reading

    def _input_lost(self, reading: JoystickReading, t_s: float, t_ns: int, i: int) -> bool:
        """Pause while the joystick is away, resume when it is back; True: it stayed away."""
        if reading.connected:
            self._lost_at_s = None
            self.messages.joystick_back(t_ns, i)
        elif self._lost_at_s is None:
            # Stop at once; the trial pauses until the joystick comes back.
            self.devices.robot.stop()
            self._lost_at_s = t_s
            self.messages.joystick_lost(t_ns, i)
        elif t_s - self._lost_at_s >= self.joystick_timeout_s:
            self.detail = f"the joystick stayed disconnected for {self.joystick_timeout_s:g} s"
            return True
        return False

    def _buttons_changed(self, reading: JoystickReading) -> bool:
        """Buttons change rarely: convert them, and check the stop button, only then."""
        self._last_buttons = reading.buttons
        self._buttons = [int(b) for b in reading.buttons]
        if self.mapping.stop_pressed(reading):
            self.devices.robot.stop()
            self.detail = "the joystick's stop button was pressed"
            return True
        return False

    def _forget(self, s: NDArray[np.float64], t_s: float, t_ns: int, i: int) -> bool:
        if not self.task.forgetting_due(s, t_s):
            return False
        forgetting = self.task.forgetting
        assert forgetting is not None  # forgetting_due says so
        if forgetting.toward is None:
            self.sa.reset()
            detail = "belief reset to the prior"
        else:
            self.sa.reset(forgetting.reset_belief(self.sa.belief, self.task.prior))
            detail = f"belief confused toward {self.task.goals[forgetting.toward].id}"
        self._forgotten = True
        self.messages.event(t_ns, "forgetting", i, detail)
        return True

    def _make_certain(self) -> bool:
        """The scripted certainty: the belief becomes certain of the true goal, once.

        Recorded as the tick's belief reset (``/autonomy/belief`` ``reset``); the trial-event
        schema has no kind for it yet (adding one changes every recording's schema bytes).
        """
        certain = np.zeros(len(self.task.goals))
        certain[self.task.true_goal_index] = 1.0
        self.sa.reset(certain)
        self._certain_after_ticks = -1
        # A scripted belief still to come is not set over the certainty (the logs: user2's AR
        # sorting_certain, certain at 6.5 s, was never set back to the two back places).
        self._scripted_at_s = math.inf
        return True

    def _set_scripted_belief(self) -> bool:
        """The scripted belief (``Task.scripted_belief``), once; recorded as the tick's belief
        reset, as the scripted certainty is."""
        scripted = self.task.scripted_belief
        assert scripted is not None
        self.sa.reset(np.array(scripted.belief, dtype=np.float64))
        self._scripted_at_s = math.inf
        return True

    def _start_delay_ns(self) -> int:
        """The trial's start delay (ns): :math:`D \\sim U(\\min, \\max)` from the trial's seed
        (its own stream, so nothing else draws differently), 0 when the task has none."""
        delay = self.task.start_delay
        if delay is None:
            return 0
        rng = component_rng(self.spec.seed, "start_delay", *self.spec.names)
        return round(float(rng.uniform(delay.min_s, delay.max_s)) * 1e9)

    def scripted_belief_due_ns(self) -> int:
        """The log time from which the scripted belief is due (a fast path stops before it);
        far in the future when the task has none or it was set."""
        if math.isinf(self._scripted_at_s):
            return _NEVER_NS
        return self.start_ns + math.floor(self._scripted_at_s * 1e9)

    def _show_live(self, t_s: float) -> None:
        live = self.live
        live.tick, live.t_s = self.ticks, t_s
        live.belief, live.prompts = tuple(self.sa.belief.tolist()), self._prompts_delivered()

    # ------------------------------------------------------------------------------- stop
    def deadline_missed(self, reason: str) -> None:
        """The runner's deadline rule tripped: stop the robot and record the fault."""
        self.detail = reason
        self.devices.robot.stop()
        self.messages.deadline_missed(self.t_ns, reason)

    def abort(self, error: BaseException) -> None:
        """Something raised: stop the robot, record the abort, stop feedback and distractor."""
        with contextlib.suppress(Exception):
            self.devices.robot.stop()
        robot: RobotAtRest | None = None
        with contextlib.suppress(Exception):
            robot = self._robot_at_rest(self.clock.now_ns())
        with contextlib.suppress(Exception):
            self.recorder.write(
                TRIAL_EVENTS,
                self.clock.now_ns(),
                {
                    "event": "abort",
                    "tick": self.ticks,
                    "detail": f"{type(error).__name__}: {error}"[:500],
                    **({} if robot is None else {"data": {"robot": robot}}),
                },
            )
        with contextlib.suppress(Exception):
            self.stack.stop()
        with contextlib.suppress(Exception):
            self.distractor.stop(self.clock.now_ns())

    def stop(self, end_reason: str) -> TrialResult:
        """End the trial (the robot is already at rest): feedback, distractor, the end event."""
        t_ns, s, i, task = self.t_ns, self.s, self.ticks, self.task
        self.stack.stop()
        score = self.distractor.stop(t_ns)
        if self._participant is not None:
            self._participant.end_trial(s)
        belief = tuple(float(b) for b in self.sa.belief)
        b_true = belief[task.true_goal_index]
        # Tick times from the first tick, the trial ending at the last one (its end event).
        first_ns = self._tick_ns[0] if self._tick_ns else t_ns
        times_s = (np.array(self._tick_ns, dtype=np.int64) - first_ns) / 1e9
        interaction_s = interaction_time_s(
            times_s, np.array(self._taught, dtype=bool), end_s=(t_ns - first_ns) / 1e9
        )
        efficiency = teaching_efficiency(b_true, interaction_s)
        distance = task.distance_to_true_goal(s)
        metrics: dict[str, float | int | bool | None] = {
            "interaction_time_s": interaction_s,
            "final_belief_true_goal": b_true,
            "teaching_efficiency": None if math.isnan(efficiency) else efficiency,
            "distractor_score": score,
            "distractor_frame_rate_hz": self.distractor.frame_rate_hz,
            "prompt_count": self._prompts_delivered(),
            "forgetting_applied": self._forgotten,
            "distance_to_goal_m": distance,
        }
        aborted = end_reason in ABORTS
        self.messages.end(
            t_ns,
            max(i - 1, 0),
            aborted,
            end_reason,
            self.detail,
            i,
            metrics,
            robot=self._robot_at_rest(t_ns),
        )
        live = self.live
        live.tick, live.t_s = i, (t_ns - self.start_ns) / 1e9
        live.belief, live.distance_m = belief, distance
        live.prompts = self._prompts_delivered()
        return TrialResult(
            end_reason=end_reason,
            aborted=aborted,
            detail=self.detail,
            ticks=i,
            start_ns=self.start_ns,
            end_ns=t_ns,
            duration_s=(t_ns - self.start_ns) / 1e9,
            lateness={},
            metrics=metrics,
            final_belief=belief,
            device_faults=self._device_faults(),
        )

    def _prompts_delivered(self) -> int:
        """The trial's prompts so far as the measures count them: those delivered
        (:func:`labkit.record.measures.prompts_delivered`); the live line and the trial's
        summary say the same number."""
        return prompts_delivered(np.full(self.prompt_log.count, self.prompt_log.delivered))

    def _robot_at_rest(self, t_ns: int) -> RobotAtRest:
        """The runner's stop as the robot reports it, for the end or abort event.

        The runner stops the robot after the last tick, so no tick shows it; this does:
        ``stopped``, whether the robot says it is at rest (None when it could not be read);
        ``stop_time_ns``, when it logged the stop, on its own time base (None: it logged
        none). The state is read first, since reading it may fire the watchdog; any safety
        event other than the stop (that watchdog, say) is recorded as usual.
        """
        robot = self.devices.robot
        try:
            stopped: bool | None = bool(robot.state().stopped)
        except Exception:  # a robot that failed: the event is written all the same
            stopped = None
        events = robot.pop_events()
        stops = [e for e in events if e.kind == "stop"]
        others = [e for e in events if e.kind != "stop"]
        if others:
            self.messages.safety(others, t_ns)
        return {"stopped": stopped, "stop_time_ns": stops[-1].time_ns if stops else None}

    def _condition_overrides(self) -> dict[str, object]:
        """The start event's record of what the condition changes: its levels of a factorial
        design (``levels``), the autonomy parameters it overrides, with their values
        (``autonomy``), and ``distractor: false`` when it runs without the game. Empty for a
        condition that changes nothing but the channels (the start event is then as before)."""
        condition, protocol = self.condition, self.spec.protocol
        out: dict[str, object] = {}
        if condition.level_items:
            out["levels"] = dict(condition.level_items)
        if condition.autonomy_overrides:
            params = protocol.autonomy_for(condition.id)
            out["autonomy"] = {k: getattr(params, k) for k, _ in condition.autonomy_overrides}
        if not protocol.distractor_for(condition.id).enabled:
            out["distractor"] = False
        return out

    def _device_faults(self) -> tuple[tuple[str, str, int, str], ...]:
        """The faults that did not stop the trial (the session records them and marks the
        trial degraded): the wristband's, and a distractor drawn below the protocol's
        ``min_fps``."""
        faults: list[tuple[str, str, int, str]] = []
        haptic = self.stack.get("haptic")
        band = self.devices.wristband
        if haptic is not None and band is not None:
            faults.extend(
                (band.name, code, t_ns, detail)
                for t_ns, code, detail in getattr(haptic, "faults", ())
            )
        fps = self.distractor.frame_rate_hz
        settings = self.spec.protocol.distractor_for(self.condition.id)
        if fps is not None and 0 < fps < settings.min_fps:
            faults.append(
                (
                    "distractor",
                    LOW_FRAME_RATE,
                    self.t_ns,
                    f"the distractor game was drawn at {fps:.1f} frames/s, below the "
                    f"protocol's minimum of {settings.min_fps:g} (nominal "
                    f"{settings.frame_rate_hz:g}); its score is over the right time, but the "
                    "participant saw a jerky target",
                )
            )
        return tuple(faults)

"""The real-time trial loop: one trial of one task in one condition, ticking at the control rate.

Each control tick (1 kHz in the paper's protocol), in this order:

1. **input** — the participant's joystick reading (a device, or the simulated participant, who
   acts on what the condition showed it on the previous tick) → :class:`JoystickMapping` → a_h;
2. **robot state** — ``robot.state()`` → the task state s;
3. **goals and forgetting** — moving goals' targets (``task.goals_at``) → ``set_goals``; at the
   protocol's moment the belief is reset to the prior (a ``forgetting`` trial event);
4. **inference** — ``SharedAutonomy.step(t, s, a_h)``;
5. **command** — ``task.command_from_action(a)`` → ``robot.command`` (the backend's safety stage
   and watchdog apply);
6. **feedback** — the condition's channels (:class:`~labkit.feedback.FeedbackStack`); the prompt
   decision is recorded in every condition (:class:`~labkit.feedback.PromptLog`);
7. **recording** — one queue entry per tick with ``/control/tick``, ``/joystick``,
   ``/robot/state``, ``/autonomy/belief``, ``/autonomy/assistance``, ``/autonomy/criticality``
   (every tick of every stream: no decimation);
8. the **distractor** is stepped (and recorded) at its frame rate with the participant's cursor;
9. the **end condition** — the true goal reached within the tolerance, the time limit, or a stop
   request (:class:`StopRequest`, thread-safe).

Safety. The robot is stopped, and the trial ends, when the loop misses its deadlines
persistently (:class:`~labkit.study.scheduler.DeadlineRule`), when the stop button is pressed,
and when anything raises: ``robot.stop()`` runs in a ``finally`` and the exception reaches the
caller. When the joystick disappears (``connected=False``) the robot is stopped at once, a fault
goes to ``/device/status`` and the trial pauses (no command reaches the robot; every stream is
still recorded); a reconnect resumes it, and a joystick that stays away for
``joystick_timeout_s`` ends the trial as ``joystick_lost``.

Time. Everything is stamped by the one session clock. Under a
:class:`~labkit.clock.VirtualClock` the scheduler advances the clock one period per tick, so a
seeded trial reproduces every payload and log time exactly.

:func:`run_trial` is the library call the session runner uses; :class:`TrialLoop` is the same
with the stop request and the live state exposed.
"""

from __future__ import annotations

import contextlib
import gc
import math
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from labkit.autonomy import SharedAutonomy
from labkit.clock import Clock
from labkit.devices.ar_sink import ARSink
from labkit.devices.distractor import DistractorConfig, DistractorGame
from labkit.devices.inputs import JoystickDevice, JoystickReading, PointerDevice
from labkit.devices.joystick_mapping import JoystickMapping, ModeSwitch
from labkit.devices.robot.pose import Pose
from labkit.devices.views import GuiView
from labkit.devices.wristband import Wristband
from labkit.errors import StudyError
from labkit.feedback import FeedbackContext, FeedbackStack, PromptLog
from labkit.spec.channels import (
    ASSISTANCE,
    BELIEF,
    CLOCK_ANCHOR,
    CONTROL_TICK,
    CRITICALITY,
    DEVICE_STATUS,
    DISTRACTOR_FRAME,
    DISTRACTOR_SCORE,
    JOYSTICK,
    PROMPT,
    ROBOT_STATE,
    TRIAL_EVENTS,
)
from labkit.study.participant import ParticipantView
from labkit.study.realtime import realtime_priority
from labkit.study.scheduler import DeadlineRule, FixedRateScheduler

__all__ = [
    "END_REASONS",
    "Recorder",
    "StopRequest",
    "TrialDevices",
    "TrialError",
    "TrialLoop",
    "TrialResult",
    "TrialSpec",
    "distractor_config",
    "run_trial",
]

#: Why a trial ends (the ledger's ``EndReason`` values the loop itself decides). The first two
#: are the protocol's end conditions; ``experimenter`` is the experimenter's key.
END_REASONS = (
    "goal_reached", "time_limit", "experimenter", "stop_button", "joystick_lost",
    "deadline_missed",
)
# Which end reasons the ledger should mark as an aborted trial: the protocol says the stop
# button aborts the trial (the robot stops; the trial is run again).
_ABORTS = frozenset({"stop_button", "joystick_lost", "deadline_missed"})

# Interpreter-lock switch interval during a wall-clock trial, seconds (see TrialLoop.run).
_SWITCH_INTERVAL_S = 0.00025

_SAFETY_OUTCOME = {
    "speed_clip": "speed_limited", "workspace_clip": "workspace_limited",
    "watchdog_stop": "watchdog_stop", "stop": "stopped", "invalid_command": "stopped",
}


class TrialError(StudyError):
    """A trial that cannot start as asked (missing device, unknown task or condition)."""


class Recorder(Protocol):
    """What the loop needs from :class:`~labkit.record.recorder.TrialRecorder`."""

    def write(self, topic: str, log_time_ns: int, payload: Any) -> None: ...

    def write_many(self, log_time_ns: int, messages: Any) -> None: ...


class SimulatedHands(Protocol):
    """The simulated participant as the loop drives it (``labkit.sim``)."""

    def act(self, t_s: float, view: Any) -> Any:
        """Return a ``SimAction`` (joystick reading, pointer, where it looks) for trial time t."""
        ...


class StopRequest:
    """A thread-safe request to end the trial (the experimenter's key, a signal handler).

    Examples
    --------
    >>> stop = StopRequest()
    >>> stop.requested, stop.set("experimenter pressed s"), stop.requested, stop.reason
    (False, None, True, 'experimenter pressed s')
    """

    def __init__(self) -> None:
        self._event = threading.Event()
        self.reason = ""

    def set(self, reason: str = "experimenter stop") -> None:
        """Ask the loop to end at its next tick (callable from any thread)."""
        self.reason = reason
        self._event.set()

    @property
    def requested(self) -> bool:
        """Whether a stop was asked for."""
        return self._event.is_set()


@dataclass(frozen=True)
class TrialSpec:
    """Which trial to run.

    Attributes
    ----------
    protocol : Protocol
        The loaded protocol (``labkit.spec.protocol.load_protocol``).
    task_id, condition_id : str
        The task and the condition.
    seed : int
        The trial's seed (the distractor's path and simulated devices derive from it).
    practice : bool
        A familiarisation trial (recorded alike, marked in the start event).
    time_limit_s : float or None
        Overrides the task's time limit (familiarisation: the protocol's maximum).
    end_at_goal : bool
        End when the true goal is reached (familiarisation may keep going).
    names : tuple
        Extra component names for the seeds (participant, trial number...), so two trials of
        one session draw different distractor paths.
    """

    protocol: Any
    task_id: str
    condition_id: str
    seed: int = 0
    practice: bool = False
    time_limit_s: float | None = None
    end_at_goal: bool = True
    names: tuple[str | int, ...] = ()


@dataclass
class TrialDevices:
    """The devices of a trial. The caller connects and closes them; the loop only uses them.

    Either ``participant`` (simulated: drives joystick and cursor) or ``joystick`` (a person; and
    ``pointer`` for the in-loop distractor) must be given.

    Attributes
    ----------
    robot : Robot
        A connected robot (``labkit.devices.robot.make_robot``); reset to the task's start pose by
        the loop.
    joystick, pointer : JoystickDevice, PointerDevice, optional
        A person's input devices.
    participant : SimulatedHands, optional
        The simulated participant.
    wristband : Wristband, optional
        Needed by conditions with the haptic channel.
    ar_sink : ARSink, optional
        Receives AR frames (conditions with the AR channel).
    gui_screen : callable, optional
        ``gui_screen(view)`` draws the GUI view on the distractor screen (GUI condition).
    distractor : DistractorGame, optional
        The in-loop distractor model; by default one is made from the protocol and the seed.
    screen : object, optional
        An external distractor screen (``ScreenProcess``): the loop starts its trial's game
        (``start_trial``), records what its ``poll()`` returns instead of stepping a model, and
        stops it at the end. Pass its ``show_gui`` as ``gui_screen``.
    """

    robot: Any
    joystick: JoystickDevice | None = None
    pointer: PointerDevice | None = None
    participant: SimulatedHands | None = None
    wristband: Wristband | None = None
    ar_sink: ARSink | None = None
    gui_screen: Callable[[GuiView], None] | None = None
    distractor: DistractorGame | None = None
    screen: Any = None


@dataclass(frozen=True)
class TrialResult:
    """How a trial went.

    Attributes
    ----------
    end_reason : str
        One of :data:`END_REASONS`.
    aborted : bool
        The trial did not end by its protocol (stop button, lost joystick, missed deadlines); the
        ledger marks it ``aborted`` and the session offers to run it again.
    detail : str
        Free text about the end (the stop request's reason, the deadline rule broken).
    ticks : int
        Control ticks run.
    start_ns, end_ns : int
        Session-clock times of the first and last tick.
    duration_s : float
        Trial time from the first to the last tick, seconds.
    lateness : dict
        Tick lateness statistics (``p50_ns``, ``p99_ns``, ``p999_ns``, ``max_ns``, ``over_5ms``,
        ``skipped``; zeros under the virtual clock).
    metrics : dict
        Quick per-trial measures: ``interaction_time_s``, ``final_belief_true_goal``,
        ``teaching_efficiency``, ``distractor_score``, ``prompts``, ``forgetting_applied``,
        ``distance_to_goal_m``.
    final_belief : tuple of float
        The belief at the end.
    recording : object or None
        The recorder's summary when the loop closed it (``close_recorder=True``).
    """

    end_reason: str
    aborted: bool
    detail: str
    ticks: int
    start_ns: int
    end_ns: int
    duration_s: float
    lateness: dict[str, int]
    metrics: dict[str, float | int | bool | None]
    final_belief: tuple[float, ...]
    recording: Any = None


def distractor_config(settings: Any, size_px: tuple[int, int] = (1280, 720)) -> DistractorConfig:
    """The :class:`DistractorConfig` of a protocol's ``distractor`` section.

    The protocol gives the target's radius and speed in screen heights (normalised units).
    """
    return DistractorConfig(
        size_px=size_px, radius_px=float(settings.target_radius) * size_px[1],
        frame_rate_hz=float(settings.frame_rate_hz), points_per_s=float(settings.points_per_s),
        mean_speed=float(settings.target_speed),
    )


@dataclass
class _Live:
    """What the loop exposes while it runs (read from other threads for display only)."""

    tick: int = 0
    t_s: float = 0.0
    belief: tuple[float, ...] = ()
    distance_m: float = math.nan
    prompts: int = 0


class TrialLoop:
    """One trial. Build it, then :meth:`run` it on the thread that owns the devices.

    Parameters
    ----------
    spec : TrialSpec
        The trial.
    devices : TrialDevices
        Connected devices.
    recorder : Recorder
        The trial's recorder (a fresh ``TrialRecorder``).
    clock : Clock
        The session clock.
    stop : StopRequest, optional
        Set it from any thread to end the trial; one is made when omitted (:attr:`stop`).
    deadline_rule : DeadlineRule, optional
        When late ticks stop the robot (wall clock only).
    close_recorder : bool
        Close the recorder at the end and put its summary in the result.
    joystick_timeout_s : float
        A joystick that disconnects stops the robot and pauses the trial (``pause`` event,
        a fault on ``/device/status``); when it reconnects the trial resumes (``resume``);
        when it stays away this long (seconds) the trial ends as ``joystick_lost`` (aborted).
    realtime : bool
        On a wall clock, run the trial with this process's threads under ``SCHED_FIFO`` where
        permitted (:func:`~labkit.study.realtime.realtime_priority`); the trial's start event
        records whether it was.
    """

    #: Builds the trial's inference (a benchmark may substitute an instrumented subclass).
    autonomy_factory: Callable[..., SharedAutonomy] = SharedAutonomy

    def __init__(
        self,
        spec: TrialSpec,
        devices: TrialDevices,
        recorder: Recorder,
        clock: Clock,
        *,
        stop: StopRequest | None = None,
        deadline_rule: DeadlineRule | None = None,
        close_recorder: bool = False,
        joystick_timeout_s: float = 10.0,
        realtime: bool = False,
    ) -> None:
        protocol = spec.protocol
        try:
            self.task = protocol.task(spec.task_id)
            self.condition = protocol.condition(spec.condition_id)
        except (KeyError, LookupError) as error:
            raise TrialError(f"cannot run trial: {error}") from None
        self.spec = spec
        self.devices = devices
        self.recorder = recorder
        self.clock = clock
        self.stop = stop if stop is not None else StopRequest()
        self.deadline_rule = deadline_rule
        self.close_recorder = close_recorder
        self.realtime = realtime
        #: Whether the trial ran under ``SCHED_FIFO`` (set by :meth:`run`).
        self.realtime_applied = False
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
        self.live = _Live()

    # ------------------------------------------------------------------------------ run
    def run(self) -> TrialResult:
        """Run the trial to its end; see the module docstring. Re-raises any failure."""
        if self.clock.virtual:
            return self._run()
        switch_interval_s = sys.getswitchinterval()
        # The recorder's writer thread shares the interpreter lock; a short switch interval
        # bounds how long it can hold the lock while a tick is due (default 5 ms).
        sys.setswitchinterval(min(switch_interval_s, _SWITCH_INTERVAL_S))
        # A full garbage collection walks every live object (tens of milliseconds with numpy,
        # scipy and pandas loaded): collect now and freeze what exists, so that collections
        # during the trial only walk the trial's own objects.
        gc.collect()
        gc.freeze()
        try:
            with realtime_priority(self.realtime) as applied:
                self.realtime_applied = applied
                return self._run()
        finally:
            gc.unfreeze()
            sys.setswitchinterval(switch_interval_s)

    def _run(self) -> TrialResult:
        spec, task, devices, clock = self.spec, self.task, self.devices, self.clock
        protocol = spec.protocol
        params = protocol.autonomy
        rec = self.recorder
        write, write_many = rec.write, rec.write_many
        robot = devices.robot
        rate = float(protocol.control_rate_hz)
        sched = FixedRateScheduler(clock, rate, rule=self.deadline_rule)
        #: The trial's scheduler (per-tick lateness after the run, under the wall clock).
        self.scheduler = sched
        period_ns = sched.period_ns
        dt_s = period_ns / 1e9
        virtual = sched.virtual

        start_state = robot.reset(Pose.from_rpy(task.start_position, task.start_rpy))
        s0 = task.state_from_pose(start_state.pose.position, start_state.pose.orientation)
        sa = self.autonomy_factory(task.goals_at(0.0, s0), prompts=task.prompt_array,
                                   prior=task.prior, **params.shared_autonomy_kwargs())
        mapping = JoystickMapping.from_protocol(protocol.joystick, task.state, params.max_speed)
        modes = ModeSwitch(mapping)
        single_mode = len(mapping.modes) == 1

        start_ns = clock.now_ns()
        stack = self.stack
        ctx = FeedbackContext.for_task(
            task, protocol.feedback, write=write, clock=clock, targets=lambda: sa.goals,
            start_ns=start_ns, ar_sink=devices.ar_sink, wristband=devices.wristband,
            screen=devices.gui_screen,
        )
        prompt_log = PromptLog(task.prompt_ids, ctx.prompt_patterns,
                               delivered=stack.delivers_prompts)
        distractor = _Distractor.create(spec, devices, protocol, write)

        self._record_start(start_ns, robot, sa)
        time_limit_s = task.time_limit_s if spec.time_limit_s is None else spec.time_limit_s
        stop = self.stop
        live = self.live
        end_reason, detail = "", ""
        i = 0
        t_ns = start_ns
        t_s = 0.0
        s = s0
        interaction_ticks = 0
        forgotten = False
        sigma = params.sigma
        alpha = params.alpha
        moving = task.moving_goals
        has_forgetting = task.forgetting is not None
        tolerance = task.tolerance
        final_target = task.final_target()
        end_at_goal = spec.end_at_goal
        on_ticks = [c.on_tick for c in stack]
        goals_at, step, command = task.goals_at, sa.step, robot.command
        state_from_pose, command_from_action = task.state_from_pose, task.command_from_action
        robot_state, pop_events = robot.state, robot.pop_events
        participant = devices.participant
        view_of = _ViewBuilder(stack, devices, distractor) if participant is not None else None
        next_decision_s = -math.inf
        action: Any = None
        begin = getattr(participant, "begin_trial", None)
        if begin is not None:
            begin(task, self.condition)
        joystick = devices.joystick
        pointer = devices.pointer
        source = self._input_source()
        backend = robot.kind
        cursor: tuple[float, float] = (0.5, 0.5)
        last_buttons: tuple[bool, ...] | None = None
        lost_at_s: float | None = None
        joystick_timeout_s = self.joystick_timeout_s
        buttons: list[int] = []
        monitor = sched.monitor
        last_axes: tuple[float, ...] | None = None
        last_mode = ""
        a_h = np.zeros(task.dim)
        perf = time.perf_counter_ns
        tick = None

        stack.start(ctx)
        distractor.start(start_ns)
        sched.start(start_ns)
        try:
            while True:
                due = sched.wait()
                t_ns = due + sched.last_lateness_ns if not virtual else due
                work_start = perf()
                t_s = (t_ns - start_ns) / 1e9
                # 1. input
                if participant is not None:
                    # Between its decisions the participant holds its action: no view needed.
                    if t_s >= next_decision_s:
                        action = participant.act(t_s, view_of(s, sa.goals))  # type: ignore[misc]
                        next_decision_s = getattr(participant, "next_decision_s", -math.inf)
                    reading: JoystickReading = action.joystick
                    cursor = action.pointer
                else:
                    reading = joystick.read()  # type: ignore[union-attr]
                    if pointer is not None and distractor.frame_due(t_ns):
                        cursor = pointer.position()
                if not reading.connected:
                    if lost_at_s is None:
                        # Stop at once; the trial pauses until the joystick comes back.
                        robot.stop()
                        lost_at_s = t_s
                        write(DEVICE_STATUS, t_ns, {
                            "device": "joystick", "status": "disconnected",
                            "faults": [{"code": "unplugged", "severity": "error",
                                        "detail": "joystick lost mid-trial; robot stopped"}]})
                        write(TRIAL_EVENTS, t_ns, {"event": "pause", "tick": i,
                                                   "detail": "joystick disconnected"})
                    elif t_s - lost_at_s >= joystick_timeout_s:
                        end_reason = "joystick_lost"
                        detail = f"the joystick stayed disconnected for {joystick_timeout_s:g} s"
                        break
                elif lost_at_s is not None:
                    lost_at_s = None
                    write(DEVICE_STATUS, t_ns, {"device": "joystick", "status": "connected"})
                    write(TRIAL_EVENTS, t_ns, {"event": "resume", "tick": i,
                                               "detail": "joystick reconnected"})
                if reading.buttons is not last_buttons:
                    # Buttons change rarely: check the stop button and convert them only then.
                    last_buttons = reading.buttons
                    buttons = [int(b) for b in last_buttons]
                    if mapping.stop_pressed(reading):
                        robot.stop()
                        end_reason, detail = "stop_button", "the joystick's stop button was pressed"
                        break
                mode = "translation" if single_mode else modes.update(reading)
                # A held stick repeats its reading: map it once (a pure function of axes, mode).
                axes = reading.axes
                if axes != last_axes or mode != last_mode:
                    a_h = mapping.map(reading, mode)
                    last_axes, last_mode = axes, mode
                # 2. robot state
                rs = robot_state()
                pose = rs.pose
                s = state_from_pose(pose.position, pose.orientation)
                # 3. goals and forgetting
                if moving:
                    sa.set_goals(goals_at(t_s, s))
                reset = False
                if has_forgetting and not forgotten and task.forgetting_due(s, t_s):
                    sa.reset()
                    forgotten = reset = True
                    write(TRIAL_EVENTS, t_ns, {"event": "forgetting", "tick": i,
                                               "detail": "belief reset to the prior"})
                # 4. inference
                tick = step(t_s, s, a_h)
                # 5. command (the backend's safety stage and watchdog apply); none while the
                # joystick is away: the robot stays stopped.
                safety = "ok"
                if lost_at_s is None:
                    command(command_from_action(tick.a), dt_s)
                else:
                    safety = "stopped"
                events = pop_events()
                if events:
                    safety = self._record_safety(events, t_ns)
                # 6. feedback
                if tick.prompt is not None:
                    write(PROMPT, t_ns, prompt_log.decision(i, tick.prompt,
                                                            tick.information_gain))
                for on_tick in on_ticks:
                    on_tick(i, tick, s, t_ns)
                # 7. recording
                if tick.updated:  # ‖a_h‖ above the input deadband: the participant taught
                    interaction_ticks += 1
                belief_msg: dict[str, Any] = {"tick": i, "belief": tick.belief,
                                              "updated": tick.updated}
                if reset:
                    belief_msg["reset"] = True
                if moving:
                    belief_msg["targets"] = sa.goals
                joystick_msg = {"tick": i, "axes": reading.axes, "buttons": buttons, "a_h": a_h,
                                "mode": mode, "source": source, "connected": lost_at_s is None}
                control: dict[str, Any] = {"tick": i, "scheduled_ns": due, "actual_ns": t_ns,
                                           "lateness_ns": t_ns - due}
                if not virtual:
                    # Wall-clock noise, so only under the wall clock (a virtual run stays
                    # reproducible byte for byte); measured up to the hand-off to the recorder.
                    control["compute_ns"] = compute = perf() - work_start
                    control["overrun"] = compute > period_ns
                write_many(t_ns, (
                    (CONTROL_TICK, control),
                    (JOYSTICK, joystick_msg),
                    (ROBOT_STATE, {"tick": i, "state": s, "position_m": pose.position,
                                   "safety": safety, "backend": backend}),
                    (BELIEF, belief_msg),
                    (ASSISTANCE, {"tick": i, "a_h": a_h, "a_r": tick.a_r, "a": tick.a,
                                  "alpha": alpha}),
                    (CRITICALITY, {"tick": i, "C": tick.criticality, "sigma": sigma,
                                   "critical": tick.critical}),
                ))
                # 8. distractor
                distractor.on_tick(t_ns, cursor)
                i += 1
                # 9. end conditions
                if end_at_goal:
                    d = s - final_target
                    if float(d @ d) <= tolerance * tolerance:
                        end_reason = "goal_reached"
                        break
                if t_s >= time_limit_s:
                    end_reason = "time_limit"
                    break
                if stop.requested:
                    end_reason, detail = "experimenter", stop.reason
                    break
                if monitor.tripped:
                    end_reason, detail = "deadline_missed", monitor.reason
                    robot.stop()
                    write(DEVICE_STATUS, t_ns, {
                        "device": "controller", "status": "fault",
                        "faults": [{"code": "deadline_missed", "severity": "error",
                                    "detail": monitor.reason}]})
                    break
                if not i & 127:
                    live.tick, live.t_s = i, t_s
                    live.belief, live.prompts = tuple(tick.belief.tolist()), prompt_log.count
        except BaseException as error:
            with contextlib.suppress(Exception):
                robot.stop()
            with contextlib.suppress(Exception):
                write(TRIAL_EVENTS, clock.now_ns(), {
                    "event": "abort", "tick": i,
                    "detail": f"{type(error).__name__}: {error}"[:500]})
            with contextlib.suppress(Exception):
                stack.stop()
            with contextlib.suppress(Exception):
                distractor.stop(clock.now_ns())
            raise
        finally:
            # Whatever happened, the robot is left at rest.
            with contextlib.suppress(Exception):
                robot.stop()
        stack.stop()
        score = distractor.stop(t_ns)
        end = getattr(participant, "end_trial", None)
        if end is not None:
            end(s)
        belief = tuple(float(b) for b in sa.belief)
        b_true = belief[task.true_goal_index]
        interaction_s = interaction_ticks * dt_s
        distance = task.distance_to_true_goal(s)
        metrics: dict[str, float | int | bool | None] = {
            "interaction_time_s": interaction_s,
            "final_belief_true_goal": b_true,
            "teaching_efficiency": b_true / interaction_s if interaction_s > 0 else None,
            "distractor_score": score,
            "prompts": prompt_log.count,
            "forgetting_applied": forgotten,
            "distance_to_goal_m": distance,
        }
        aborted = end_reason in _ABORTS
        write(TRIAL_EVENTS, t_ns, {
            "event": "abort" if aborted else "end", "tick": max(i - 1, 0),
            "detail": end_reason + (f": {detail}" if detail else ""),
            "data": {"end_reason": end_reason, "ticks": i, **metrics}})
        live.tick, live.t_s, live.belief, live.distance_m = i, t_s, belief, distance
        live.prompts = prompt_log.count
        summary = None
        if self.close_recorder:
            summary = rec.close()  # type: ignore[attr-defined]
        return TrialResult(
            end_reason=end_reason, aborted=aborted, detail=detail, ticks=i, start_ns=start_ns,
            end_ns=t_ns, duration_s=(t_ns - start_ns) / 1e9, lateness=sched.lateness_stats(),
            metrics=metrics, final_belief=belief, recording=summary,
        )

    # ------------------------------------------------------------------------ helpers
    def _record_start(self, t_ns: int, robot: Any, sa: SharedAutonomy) -> None:
        spec, task, clock, write = self.spec, self.task, self.clock, self.recorder.write
        write(CLOCK_ANCHOR, t_ns, {
            "clock": "virtual" if clock.virtual else "wall", "source": "session",
            "anchor_utc_ns": clock.anchor_utc_ns,
            "utc_ns": None if clock.virtual else time.time_ns(),
            "monotonic_ns": None if clock.virtual else time.monotonic_ns(),
        })
        write(TRIAL_EVENTS, t_ns, {
            "event": "start", "tick": 0, "detail": f"{task.id} in {self.condition.id}",
            "data": {
                "task": task.id, "condition": self.condition.id,
                "channels": list(self.condition.channels), "true_goal": task.true_goal,
                "goal_ids": list(task.goal_ids), "practice": spec.practice,
                "control_rate_hz": float(spec.protocol.control_rate_hz), "seed": spec.seed,
                "prior": [float(b) for b in sa.belief], "robot": robot.kind,
                "input_source": self._input_source(),
                "realtime": self.realtime_applied,
            }})
        for name, device in (("robot", robot), ("wristband", self.devices.wristband),
                             ("ar", self.devices.ar_sink)):
            if device is not None:
                write(DEVICE_STATUS, t_ns, {
                    "device": name,
                    "status": "connected" if getattr(device, "connected", True) else
                    "disconnected"})

    def _input_source(self) -> str:
        if self.devices.participant is not None:
            return "simulated"
        return str(getattr(self.devices.joystick, "source", "gamepad"))

    def _record_safety(self, events: list[Any], t_ns: int) -> str:
        faults = [{"code": e.kind, "detail": e.detail,
                   "severity": "error" if e.kind == "watchdog_stop" else "warning"}
                  for e in events]
        fault = any(e.kind == "watchdog_stop" for e in events)
        self.recorder.write(DEVICE_STATUS, t_ns, {
            "device": "robot", "status": "fault" if fault else "degraded", "faults": faults})
        return _SAFETY_OUTCOME.get(events[-1].kind, "ok")


class _ViewBuilder:
    """Fills the simulated participant's view with what the condition shows (and no more)."""

    def __init__(self, stack: FeedbackStack, devices: TrialDevices, distractor: _Distractor):
        self._make = ParticipantView
        self._ar = stack.get("ar")
        self._gui = stack.get("gui")
        self._haptic = stack.get("haptic")
        self._headset = devices.ar_sink if self._ar is not None else None
        self._distractor = distractor

    def __call__(self, s: np.ndarray, goals: np.ndarray) -> Any:
        ar_belief = None
        if self._ar is not None:
            seen = getattr(self._headset, "seen_belief", None)
            shown = seen() if seen is not None else self._ar.shown_belief  # type: ignore[attr-defined]
            ar_belief = None if shown is None else np.asarray(shown)
        return self._make(
            s, goals, ar_belief,
            self._gui.view if self._gui is not None else None,  # type: ignore[attr-defined]
            self._haptic.last_cue if self._haptic is not None else None,  # type: ignore[attr-defined]
            self._distractor.target_xy, self._distractor.radius,
        )


class _Distractor:
    """The distractor as the loop sees it: a model stepped in the loop, or an external screen."""

    target_xy: tuple[float, float] = (0.5, 0.5)
    radius: float = 0.05

    @staticmethod
    def create(spec: TrialSpec, devices: TrialDevices, protocol: Any,
               write: Callable[[str, int, Any], None]) -> _Distractor:
        if devices.screen is not None:
            return _ScreenDistractor(devices.screen, write, (*spec.names, spec.task_id))
        game = devices.distractor
        if game is None:
            game = DistractorGame.from_seed(spec.seed, *spec.names, spec.task_id,
                                            config=distractor_config(protocol.distractor))
        return _ModelDistractor(game, write)

    def start(self, t_ns: int) -> None: ...

    def frame_due(self, t_ns: int) -> bool:
        return False

    def on_tick(self, t_ns: int, cursor: tuple[float, float]) -> None: ...

    def stop(self, t_ns: int) -> float | None:
        return None


class _ModelDistractor(_Distractor):
    def __init__(self, game: DistractorGame, write: Callable[[str, int, Any], None]) -> None:
        self._game = game
        self._write = write
        config = game.config
        self._frame_ns = 1e9 / config.frame_rate_hz
        self.radius = config.radius_px / config.size_px[1]
        self.target_xy = game.target_xy
        self._start_ns = 0
        self._frames = 0
        self._next_ns = 0

    def start(self, t_ns: int) -> None:
        self._start_ns = self._next_ns = t_ns
        self._frames = 0

    def frame_due(self, t_ns: int) -> bool:
        return t_ns >= self._next_ns

    def on_tick(self, t_ns: int, cursor: tuple[float, float]) -> None:
        if t_ns < self._next_ns:
            return
        game, write = self._game, self._write
        frame = game.step(cursor)
        write(DISTRACTOR_FRAME, t_ns, frame.to_payload())
        score = game.take_score()
        if score is not None:
            write(DISTRACTOR_SCORE, t_ns, score.to_payload())
        self.target_xy = game.target_xy
        self._frames += 1
        # Frames stay on their own grid (60 Hz does not divide 1 kHz); after a stall, no burst.
        self._next_ns = self._start_ns + round(self._frames * self._frame_ns)
        if self._next_ns <= t_ns:
            self._frames = int((t_ns - self._start_ns) // self._frame_ns) + 1
            self._next_ns = self._start_ns + round(self._frames * self._frame_ns)

    def stop(self, t_ns: int) -> float | None:
        score = self._game.stop()
        self._write(DISTRACTOR_SCORE, t_ns, score.to_payload())
        return float(score.score)


class _ScreenDistractor(_Distractor):
    """An external screen (``ScreenProcess``): record what it reports; it paces itself."""

    _POLL_NS = 16_000_000

    def __init__(self, screen: Any, write: Callable[[str, int, Any], None],
                 names: tuple[str | int, ...]) -> None:
        self._screen = screen
        self._write = write
        self._names = names
        self._next_ns = 0
        self._last_ns = 0

    def start(self, t_ns: int) -> None:
        # The trial's game, its path seeded by the same names as the in-loop model's.
        self._screen.start_trial(*self._names)
        self._next_ns = t_ns
        self._last_ns = t_ns

    def on_tick(self, t_ns: int, cursor: tuple[float, float]) -> None:
        if t_ns >= self._next_ns:
            self._next_ns = t_ns + self._POLL_NS
            self._drain()

    def _drain(self) -> None:
        for message in self._screen.poll():
            # Stamped by the screen on the session clock; never before what was written.
            log_ns = max(int(message.log_time_ns), self._last_ns)
            self._last_ns = log_ns
            if message.frame is not None:
                self._write(DISTRACTOR_FRAME, log_ns, message.frame.to_payload())
            if message.score is not None:
                self._write(DISTRACTOR_SCORE, log_ns, message.score.to_payload())

    def stop(self, t_ns: int) -> float | None:
        final = self._screen.stop()
        self._drain()
        return float(final.score)


def run_trial(
    spec: TrialSpec, devices: TrialDevices, recorder: Recorder, clock: Clock, **options: Any
) -> TrialResult:
    """Run one trial and return its :class:`TrialResult`.

    ``options`` are :class:`TrialLoop`'s keywords: ``stop``, ``deadline_rule``,
    ``close_recorder``, ``joystick_timeout_s``.
    """
    return TrialLoop(spec, devices, recorder, clock, **options).run()

"""Quiet ticks: the design runs' fast path through a simulated trial, compiled, tick for tick.

At 1 kHz most control ticks of a simulated trial do the same few things: read the kinematic
robot, update the belief, send the blended command through the safety stage. The participant
decides every ~100 ms, the distractor steps at 60 Hz, the AR and GUI views update at 30 Hz,
the wristband is polled every 100 ms (while a cue plays, at its twin's next event); a prompt,
a clip, forgetting or the trial's end are rare.
A tick at which none of those is due is *quiet*: the feedback channels' and the distractor's
``on_tick`` return at once, the participant holds its action, and the null recorder of a
design run only counts it if it is critical.

:class:`QuietTicks` (a :class:`~labkit.study.fast_path.FastPath`, injected by design runs)
runs such ticks in one compiled call (:func:`labkit.design._quiet_kernel.stretch`), from the
tick after a normal one up to (not including) the next tick at which anything written in
Python is due, and then hands the state back to the objects that own it through their public
methods: the robot's :meth:`~labkit.devices.robot.sim.KinematicRobot.restore_kinematics` and
its safety stage's watchdog, the autonomy's :meth:`~labkit.autonomy.SharedAutonomy.restore`,
the controller's :meth:`~labkit.study.trial_controller.TrialController.account_ticks`, the
virtual clock and the scheduler. The next tick — the one something was due at — is an ordinary
:meth:`~labkit.study.trial_controller.TrialController.step`. There is still one tick: the
stretch calls the very functions the loop's objects call (the kernel of
:mod:`labkit.autonomy.kernel`, :func:`labkit.devices.robot.pose.turned`), so each tick's
numbers are the loop's bit for bit, and ``tests/design/test_quiet_ticks.py`` checks each
tick's state, belief, criticality and prompt, and every recorded message, against the loop.

It applies only where that equality holds by construction: the virtual clock, a null recorder
(``tick_messages`` False), a simulated participant, the ``sim`` robot on its own time base, and
the plain :class:`~labkit.autonomy.SharedAutonomy` (a subclass may do more per tick).
Everything else runs tick by tick.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from labkit.autonomy import SharedAutonomy
from labkit.autonomy.kernel import dot
from labkit.clock import VirtualClock
from labkit.design import _quiet_kernel as kernel
from labkit.devices.robot.sim import KinematicRobot, KinematicState

if TYPE_CHECKING:
    from labkit.study.fast_path import FastPathFactory
    from labkit.study.scheduler import FixedRateScheduler
    from labkit.study.trial_controller import TrialController

__all__ = ["QuietTicks"]

#: The most ticks one compiled call runs (the arrays it writes per tick are this long); the
#: loop then runs one ordinary step and the next stretch (the shipped protocols' 60 Hz
#: distractor ends every stretch after at most 17 ticks anyway).
_MAX_TICKS = 256


class QuietTicks:
    """Runs a trial's quiet ticks in the compiled stretch; see the module docstring.

    Build it with :meth:`for_trial` (``None`` where the fast path does not apply). ``trace``,
    when a list, gets each quiet tick appended as ``(t_s, s, belief, critical)`` (trial seconds,
    as ``SharedAutonomy.step`` is given them); the tests compare these, with the ordinary
    ticks, to a run without the fast path.
    """

    #: Ticks run in the stretch by this process so far (a diagnostic: ``labkit bench design``
    #: prints the share of ticks that ran here).
    ticks_run: ClassVar[int] = 0

    @classmethod
    def for_trial(
        cls,
        controller: TrialController,
        trace: list[tuple[float, np.ndarray, np.ndarray, bool]] | None = None,
    ) -> QuietTicks | None:
        """The fast path of a started trial, or ``None`` where it does not apply."""
        devices = controller.devices
        robot, participant = devices.robot, devices.participant
        if not (
            isinstance(controller.clock, VirtualClock)
            and not controller.messages.keeps_ticks
            and participant is not None
            and type(robot) is KinematicRobot
            and robot.on_own_time_base
            and type(controller.sa) is SharedAutonomy
        ):
            return None
        return cls(controller, robot, trace)

    @classmethod
    def tracing(cls, trace: list[tuple[float, np.ndarray, np.ndarray, bool]]) -> FastPathFactory:
        """A factory like :meth:`for_trial` whose fast paths append their ticks to ``trace``."""
        return lambda controller: cls.for_trial(controller, trace)

    def __init__(
        self,
        controller: TrialController,
        robot: KinematicRobot,
        trace: list[tuple[float, np.ndarray, np.ndarray, bool]] | None = None,
    ) -> None:
        self.controller = c = controller
        self._trace = trace
        task, sa = c.task, c.sa
        self._robot, self._safety, self._sa = robot, robot.safety, sa
        self._idle = [ch.idle_until_ns for ch in c.stack] + [
            c.distractor.idle_until_ns,
            c.scripted_belief_due_ns,  # the scripted belief is set by the controller's tick
        ]
        self._skipped = [ch.idle_ticks_skipped for ch in c.stack]
        setting, params, geometry = c.setting(), sa.parameters, task.geometry()
        self._setting = setting
        g, d = sa.goals.shape
        limits = robot.limits
        fc = self._fc = np.zeros(kernel.N_FLOAT)
        fc[kernel.F_TIME_LIMIT_S] = setting.time_limit_s
        fc[kernel.F_TOLERANCE_SQ] = setting.tolerance_sq
        self._refractory_s = params.refractory_s
        fc[kernel.F_REFRACTORY_S] = params.refractory_s
        fc[kernel.F_SIGMA] = params.sigma
        fc[kernel.F_PROMPT_GATE] = sa.prompt_gate
        fc[kernel.F_BETA], fc[kernel.F_HORIZON] = params.beta, params.horizon
        fc[kernel.F_MAX_SPEED], fc[kernel.F_REACH] = params.max_speed, params.reach
        fc[kernel.F_DEADBAND_SQ] = params.deadband_sq
        fc[kernel.F_ROT_REACH] = params.rot_reach
        fc[kernel.F_HUMAN_WEIGHT], fc[kernel.F_ROBOT_WEIGHT] = 1.0 - params.alpha, params.alpha
        fc[kernel.F_DT] = setting.dt_s
        fc[kernel.F_MAX_LINEAR] = limits.max_linear_speed_mps
        fc[kernel.F_MAX_ANGULAR] = limits.max_angular_speed_radps
        fc[kernel.F_LO : kernel.F_LO + 3] = limits.workspace_min
        fc[kernel.F_HI : kernel.F_HI + 3] = limits.workspace_max
        fc[kernel.F_ORIENTATION_WEIGHT] = geometry.orientation_weight
        fc[kernel.F_START_DISTANCE] = geometry.start_distance
        ic = self._ic = np.zeros(kernel.N_INT, dtype=np.int64)
        ic[kernel.I_PERIOD_NS], ic[kernel.I_START_NS] = setting.period_ns, c.start_ns
        ic[kernel.I_LAYOUT] = {
            "position": kernel.LAYOUT_POSITION,
            "pose": kernel.LAYOUT_POSE,
            "selected": kernel.LAYOUT_SELECTED,
        }[geometry.layout]
        ic[kernel.I_MOVING] = task.moving_goals
        ic[kernel.I_LOOKAHEAD] = geometry.lookahead_steps
        ic[kernel.I_ROBOT_DT_NS] = round(setting.dt_s * 1e9)
        ic[kernel.I_END_AT_GOAL] = setting.end_at_goal
        ic[kernel.I_ASSISTANCE] = params.law
        ic[kernel.I_CRITICALITY] = params.crit_law
        ic[kernel.I_BELIEF_LAW] = params.belief_law
        self._forgetting = kernel.FORGET_NONE
        if geometry.forget_at_s is not None:
            self._forgetting = kernel.FORGET_AT_TIME
            fc[kernel.F_FORGET_AT_S] = geometry.forget_at_s
        elif geometry.forget_covered_m is not None:
            self._forgetting = kernel.FORGET_AT_PROGRESS
            fc[kernel.F_FORGET_COVERED] = geometry.forget_covered_m
        self._select, self._scale = geometry.select, geometry.command_scale
        self._final = geometry.final_target
        if (
            geometry.dense is not None
            and geometry.dense_flat is not None
            and geometry.dense_sq is not None
            and geometry.dense_last is not None
        ):
            self._dense, self._dense_flat = geometry.dense, geometry.dense_flat
            self._dense_sq, self._dense_last = geometry.dense_sq, geometry.dense_last
        else:
            self._dense, self._dense_flat = np.zeros((1, 1, d)), np.zeros((1, d))
            self._dense_sq, self._dense_last = np.zeros(1), np.zeros(1, dtype=np.int64)
        self._p, self._q = np.zeros(3), np.zeros(4)
        self._log_belief, self._belief, self._goals = np.zeros(g), np.zeros(g), np.zeros((g, d))
        self._velocity = np.zeros(6)
        self._out_s, self._out_belief = np.zeros((_MAX_TICKS, d)), np.zeros((_MAX_TICKS, g))
        self._out_taught = np.zeros(_MAX_TICKS, dtype=np.bool_)
        self._out_critical = np.zeros(_MAX_TICKS, dtype=np.bool_)

    def run(self, scheduler: FixedRateScheduler) -> int:
        """Run the quiet ticks that follow the last tick; how many (0: the next one is not)."""
        c, safety, setting = self.controller, self._safety, self._setting
        first_ns = scheduler.next_due_ns
        quiet_until = min(idle() for idle in self._idle)
        if quiet_until <= first_ns + setting.period_ns:
            return 0  # at most one quiet tick: not worth the call
        if first_ns < c.held_until_ns:
            return 0  # the robot is held (the task's start delay): the controller's ticks
        last_command_ns, timeout_ns = safety.last_command_ns, safety.watchdog_timeout_ns
        if not safety.steady or last_command_ns is None or timeout_ns is None:
            return 0  # a clip episode to end, events to hand over, no command yet
        held = c.held_input()
        if held.joystick_lost:  # defensive: a lost joystick disarms the watchdog too
            return 0
        if (first_ns - c.start_ns) / 1e9 >= held.next_decision_s:
            return 0  # the participant decides at the next tick (the stretch would stop there)
        if held.certainty_pending and dot(held.a_h, held.a_h) > self._sa.parameters.deadband_sq:
            return 0  # teaching toward a scripted certainty: the controller counts each tick
        robot, sa, fc, ic = self._robot, self._sa, self._fc, self._ic
        state = robot.kinematic_state()
        fc[kernel.F_NEXT_DECISION_S] = held.next_decision_s
        # Once no prompt can be given again, a critical tick need not leave the stretch.
        fc[kernel.F_REFRACTORY_S] = self._refractory_s if sa.can_prompt else np.inf
        last_prompt = sa.last_prompt_t
        fc[kernel.F_LAST_PROMPT_T] = -np.inf if last_prompt is None else last_prompt
        ic[kernel.I_FIRST_NS], ic[kernel.I_QUIET_UNTIL_NS] = first_ns, quiet_until
        ic[kernel.I_ROBOT_NS] = state.time_ns
        ic[kernel.I_LAST_COMMAND_NS] = last_command_ns
        ic[kernel.I_TIMEOUT_NS] = timeout_ns
        ic[kernel.I_FORGETTING] = kernel.FORGET_NONE if held.forgotten else self._forgetting
        p, q = self._p, self._q
        p[:], q[:] = state.position, state.orientation
        self._log_belief[:], self._belief[:], self._goals[:] = (sa.log_belief, sa.belief, sa.goals)
        n, critical = kernel.stretch(
            fc,
            ic,
            self._select,
            self._scale,
            self._final,
            held.a_h,
            p,
            q,
            self._log_belief,
            self._belief,
            self._goals,
            self._dense,
            self._dense_flat,
            self._dense_sq,
            self._dense_last,
            self._velocity,
            self._out_s,
            self._out_belief,
            self._out_taught,
            self._out_critical,
        )
        if n:
            self._commit(scheduler, state, first_ns, n, critical)
        return n

    def _commit(
        self,
        scheduler: FixedRateScheduler,
        state: KinematicState,
        first_ns: int,
        n: int,
        critical: int,
    ) -> None:
        """Hand ``n`` quiet ticks' state back to the objects that own it."""
        c, ic = self.controller, self._ic
        x, y, z = self._p.tolist()
        qx, qy, qz, qw = self._q.tolist()
        vx, vy, vz, wx, wy, wz = self._velocity.tolist()
        orientation = (qx, qy, qz, qw)
        self._robot.restore_kinematics(
            KinematicState(
                (x, y, z),
                state.orientation if orientation == state.orientation else orientation,
                int(ic[kernel.I_ROBOT_NS]),
                (vx, vy, vz, wx, wy, wz),
            )
        )
        self._safety.note_command(int(ic[kernel.I_LAST_COMMAND_NS]), self._setting.dt_s)
        taught = self._out_taught[:n]
        if taught.any() or c.task.moving_goals:
            self._sa.restore(
                self._log_belief, self._belief, self._goals if c.task.moving_goals else None
            )
        last_ns = scheduler.skip(n)
        for skipped in self._skipped:
            skipped(last_ns)
        c.account_ticks(first_ns, taught.tolist(), self._out_s[n - 1].copy(), critical)
        QuietTicks.ticks_run += n
        trace, period = self._trace, self._setting.period_ns
        if trace is not None:
            for k in range(n):
                trace.append(
                    (
                        (first_ns + k * period - c.start_ns) / 1e9,
                        self._out_s[k].copy(),
                        self._out_belief[k].copy(),
                        bool(self._out_critical[k]),
                    )
                )

"""Quiet ticks: the design runs' fast path through a simulated trial, compiled, tick for tick.

At 1 kHz most control ticks of a simulated trial do the same few things: read the kinematic
robot, update the belief, send the blended command through the safety stage. The participant
decides every ~100 ms, the distractor steps at 60 Hz, the AR and GUI views update at 30 Hz,
the wristband is polled every 100 ms (while a cue plays, at its twin's next event); a prompt,
a clip, forgetting or the trial's end are rare.
A tick at which none of those is due is *quiet*: the feedback channels' and the distractor's
``on_tick`` return at once, the participant holds its action, and the null recorder of a
design run only counts it if it is critical.

:class:`QuietTicks` runs such ticks in one compiled call (:func:`labkit.study._quiet_kernel.
_stretch`), from the tick after a normal one up to (not including) the next tick at which
anything written in Python is due, and then hands the state back to the Python objects as if
they had run those ticks: the robot's pose, time and watchdog, the belief and the moving goals,
the controller's tick times and teaching flags, the critical-tick count, the virtual clock and
the scheduler. The next tick — the one something was due at — is an ordinary
:meth:`~labkit.study.trial_controller.TrialController.step`. There is still one trial loop: the
stretch only runs ticks that the loop would have run with the same result, and
``tests/study/test_quiet_ticks.py`` checks each tick's state, belief, criticality and prompt,
and every recorded message, against the loop without it, bit for bit.

It applies only where that equality holds by construction: the virtual clock, a null recorder
(``tick_messages`` False), a simulated participant, the ``sim`` robot on its own time base, and
the inference of :class:`~labkit.autonomy.SharedAutonomy` itself (whose kernel the stretch
calls). Everything else runs tick by tick as before. Design runs
(``labkit simulate``, ``labkit fit-model``) turn it on; sessions and the demo do not.

It stands in for those objects' own code, so it reads and writes their private state: the
kinematic robot's position, orientation, time and velocity, its safety stage's watchdog, the
inference's belief, goals and last prompt, the controller's tick bookkeeping. Eligibility
checks the robot's and the inference's exact types: a subclass of either runs tick by tick.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from labkit.clock import VirtualClock

if TYPE_CHECKING:
    from labkit.devices.robot.sim import KinematicRobot
    from labkit.study.participant import Participant
    from labkit.study.scheduler import FixedRateScheduler
    from labkit.study.trial_controller import TrialController

__all__ = ["QuietTicks"]

#: The most ticks one compiled call runs (the arrays it writes per tick are this long); the
#: loop then runs one ordinary step and the next stretch (the shipped protocols' 60 Hz
#: distractor ends every stretch after at most 17 ticks anyway).
_MAX_TICKS = 256


class QuietTicks:
    """Runs a trial's quiet ticks in the compiled stretch; see the module docstring.

    Build it with :meth:`for_trial` (``None`` where the fast path does not apply).
    """

    #: Set to a list to have each quiet tick appended as ``(t_s, s, belief, critical)`` (trial
    #: seconds, as ``SharedAutonomy.step`` is given them); the tests compare these, with the
    #: ordinary ticks, to a run without the fast path.
    trace: ClassVar[list[tuple[float, np.ndarray, np.ndarray, bool]] | None] = None
    #: Ticks run in the stretch by this process so far (benchmarks and tests read its change).
    ticks_run: ClassVar[int] = 0

    @classmethod
    def for_trial(cls, controller: TrialController) -> QuietTicks | None:
        """The fast path of a started trial, or ``None`` where it does not apply."""
        from labkit.autonomy import SharedAutonomy
        from labkit.devices.robot.sim import KinematicRobot

        devices = controller.devices
        robot, participant = devices.robot, devices.participant
        if not (isinstance(controller.clock, VirtualClock)
                and not controller.messages.keeps_ticks
                and participant is not None
                and type(robot) is KinematicRobot and robot._clock is None
                and type(controller.sa) is SharedAutonomy):
            return None
        return cls(controller, robot, participant)

    def __init__(self, controller: TrialController, robot: KinematicRobot,
                 participant: Participant) -> None:
        from labkit.study import _quiet_kernel as kernel

        self._kernel = kernel
        self.controller = c = controller
        task, sa = c.task, c.sa
        self._robot, self._safety, self._sa = robot, robot._safety, sa
        self._participant = participant
        self._idle = [ch.idle_until_ns for ch in c.stack] + [c.distractor.idle_until_ns]
        self._skipped = [ch.idle_ticks_skipped for ch in c.stack]
        self._count = c.messages.count_critical
        g, d = sa.goals.shape
        limits = robot.limits
        fc = self._fc = np.zeros(kernel.N_FLOAT)
        fc[kernel.F_TIME_LIMIT_S] = c.time_limit_s
        fc[kernel.F_TOLERANCE_SQ] = c._tolerance_sq
        fc[kernel.F_REFRACTORY_S] = sa._refractory_s
        fc[kernel.F_SIGMA] = sa._sigma
        fc[kernel.F_BETA], fc[kernel.F_HORIZON] = sa._beta, sa._horizon
        fc[kernel.F_MAX_SPEED], fc[kernel.F_REACH] = sa._max_speed, sa._reach
        fc[kernel.F_DEADBAND_SQ] = sa._deadband_sq
        fc[kernel.F_HUMAN_WEIGHT], fc[kernel.F_ROBOT_WEIGHT] = 1.0 - sa._alpha, sa._alpha
        fc[kernel.F_DT] = c._dt_s
        fc[kernel.F_MAX_LINEAR] = limits.max_linear_speed_mps
        fc[kernel.F_MAX_ANGULAR] = limits.max_angular_speed_radps
        fc[kernel.F_LO:kernel.F_LO + 3] = limits.workspace_min
        fc[kernel.F_HI:kernel.F_HI + 3] = limits.workspace_max
        fc[kernel.F_ORIENTATION_WEIGHT] = task.orientation_weight
        fc[kernel.F_START_DISTANCE] = task._start_distance
        ic = self._ic = np.zeros(kernel.N_INT, dtype=np.int64)
        ic[kernel.I_PERIOD_NS], ic[kernel.I_START_NS] = c._period_ns, c.start_ns
        ic[kernel.I_LAYOUT] = {"position": kernel.LAYOUT_POSITION, "pose": kernel.LAYOUT_POSE,
                               "selected": kernel.LAYOUT_SELECTED}[task._layout]
        ic[kernel.I_MOVING] = task.moving_goals
        ic[kernel.I_LOOKAHEAD] = task._lookahead_steps
        ic[kernel.I_ROBOT_DT_NS] = round(c._dt_s * 1e9)
        ic[kernel.I_END_AT_GOAL] = c._end_at_goal
        forgetting = task.forgetting
        self._forgetting = kernel.FORGET_NONE
        if forgetting is not None and forgetting.at_s is not None:
            self._forgetting = kernel.FORGET_AT_TIME
            fc[kernel.F_FORGET_AT_S] = forgetting.at_s
        elif forgetting is not None:
            self._forgetting = kernel.FORGET_AT_PROGRESS
            # Task.forgetting_due's threshold, computed as it computes it.
            fraction = forgetting.progress_fraction or 0.0
            fc[kernel.F_FORGET_COVERED] = fraction * task._start_distance
        self._select = np.asarray(task._select, dtype=np.int64)
        self._scale = np.asarray(task._command_scale, dtype=np.float64)
        self._final = np.asarray(task.final_target(), dtype=np.float64)
        if task.moving_goals:
            dense = task._dense
            self._dense, self._dense_flat = dense, task._dense_flat
            self._dense_sq = task._dense_sq
            self._dense_last = np.asarray(task._dense_last, dtype=np.int64)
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
        c, safety, kernel = self.controller, self._safety, self._kernel
        first_ns = scheduler.next_due_ns
        quiet_until = min(idle() for idle in self._idle)
        if quiet_until <= first_ns + c._period_ns:
            return 0  # at most one quiet tick: not worth the call
        if safety._active or safety.pending or safety._last_command_ns is None:
            return 0  # a clip episode to end, events to hand over, no command yet
        if c._lost_at_s is not None:  # defensive: a lost joystick disarms the watchdog too
            return 0
        next_decision_s = c._next_decision_s  # what step compares the tick's time with
        if (first_ns - c.start_ns) / 1e9 >= next_decision_s:
            return 0  # the participant decides at the next tick (the stretch would stop there)
        robot, sa, fc, ic = self._robot, self._sa, self._fc, self._ic
        fc[kernel.F_NEXT_DECISION_S] = next_decision_s
        fc[kernel.F_LAST_PROMPT_T] = sa._last_prompt_t
        ic[kernel.I_FIRST_NS], ic[kernel.I_QUIET_UNTIL_NS] = first_ns, quiet_until
        ic[kernel.I_ROBOT_NS] = robot._time_ns
        ic[kernel.I_LAST_COMMAND_NS] = safety._last_command_ns
        ic[kernel.I_TIMEOUT_NS] = safety._timeout_ns  # kept by the last command
        ic[kernel.I_FORGETTING] = kernel.FORGET_NONE if c._forgotten else self._forgetting
        p, q = self._p, self._q
        p[:], q[:] = robot._p, robot._q
        self._log_belief[:], self._belief[:], self._goals[:] = (sa._log_belief, sa._belief,
                                                                sa._goals)
        n, critical = kernel._stretch(
            fc, ic, self._select, self._scale, self._final, c._a_h, p, q, self._log_belief,
            self._belief, self._goals, self._dense, self._dense_flat, self._dense_sq,
            self._dense_last, self._velocity, self._out_s, self._out_belief, self._out_taught,
            self._out_critical)
        if n:
            self._commit(scheduler, first_ns, n, critical)
        return n

    def _commit(self, scheduler: FixedRateScheduler, first_ns: int, n: int,
                critical: int) -> None:
        """Hand ``n`` quiet ticks' state back to the Python objects that own it."""
        c, robot, sa, kernel, ic = self.controller, self._robot, self._sa, self._kernel, self._ic
        robot._p = self._p.tolist()
        x, y, z, w = self._q.tolist()
        if (x, y, z, w) != robot._q:  # a new orientation (its rotation vector is recomputed)
            robot._q = (x, y, z, w)
        robot._time_ns = int(ic[kernel.I_ROBOT_NS])
        vx, vy, vz, wx, wy, wz = self._velocity.tolist()
        robot._velocity, robot._stopped = (vx, vy, vz, wx, wy, wz), False
        self._safety._last_command_ns = int(ic[kernel.I_LAST_COMMAND_NS])
        if self._out_taught[:n].any():
            belief = self._belief.copy()
            belief.setflags(write=False)
            sa._log_belief, sa._belief = self._log_belief.copy(), belief
        if c._moving:
            goals = self._goals.copy()
            goals.setflags(write=False)
            sa._goals = goals
        period = c._period_ns
        last_ns = scheduler.skip(n)
        for skipped in self._skipped:
            skipped(last_ns)
        c._tick_ns.extend(range(first_ns, last_ns + 1, period))
        c._taught.extend(self._out_taught[:n].tolist())
        if critical:
            self._count(critical)
        c.s = self._out_s[n - 1].copy()
        c.t_ns = last_ns
        before, c.ticks = c.ticks, c.ticks + n
        QuietTicks.ticks_run += n
        if before >> 7 != c.ticks >> 7:  # the display's every-128-ticks update, at the end
            c._show_live((last_ns - c.start_ns) / 1e9)
        trace = QuietTicks.trace
        if trace is not None:
            for k in range(n):
                trace.append(((first_ns + k * period - c.start_ns) / 1e9, self._out_s[k].copy(),
                              self._out_belief[k].copy(), bool(self._out_critical[k])))

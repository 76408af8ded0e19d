"""The real-time trial loop: runs a :class:`~labkit.study.trial_controller.TrialController` at the
control rate, in the manner of panda-py's controllers.

The runner owns time and safety; the controller owns the trial. Each tick the runner waits for
the scheduler (:class:`~labkit.study.scheduler.FixedRateScheduler`: the virtual clock advances one
period per tick, the wall clock sleeps until it is due), calls the controller's ``step``, and ends
the trial when the step reports an end (goal reached, time limit, stop button, lost joystick),
when a stop request arrives (:class:`~labkit.study.trial.StopRequest`, thread-safe), or when the
loop misses its deadlines persistently (:class:`~labkit.study.scheduler.DeadlineRule`). The
robot is stopped in a ``finally`` whatever happened, and an exception on the loop reaches the
caller after the controller recorded the abort.

Time. Everything is stamped by the one session clock. Under a
:class:`~labkit.clock.VirtualClock` a seeded trial reproduces every payload and log time exactly.

:func:`run_trial` is the library call the session runner uses; :class:`TrialLoop` is the same
with the stop request and the live state exposed. The value types (:class:`TrialSpec`,
:class:`TrialDevices`, :class:`TrialResult`) are in :mod:`labkit.study.trial`.
"""

from __future__ import annotations

import contextlib
import dataclasses
import gc
import sys
import time
from collections.abc import Mapping
from typing import TypedDict, Unpack, cast

from labkit.clock import Clock
from labkit.study.fast_path import FastPathFactory
from labkit.study.realtime import realtime_priority
from labkit.study.scheduler import DeadlineRule, FixedRateScheduler
from labkit.study.trial import (
    ClosingRecorder,
    Recorder,
    StopRequest,
    TrialDevices,
    TrialResult,
    TrialSpec,
)
from labkit.study.trial_controller import AutonomyFactory, TrialController

__all__ = ["TrialLoop", "TrialOptions", "run_trial"]

# Interpreter-lock switch interval during a wall-clock trial, seconds (see TrialLoop.run).
_SWITCH_INTERVAL_S = 0.00025


class TrialOptions(TypedDict, total=False):
    """:class:`TrialLoop`'s keyword arguments, for :func:`run_trial`."""

    stop: StopRequest | None
    deadline_rule: DeadlineRule | None
    close_recorder: bool
    joystick_timeout_s: float
    realtime: bool
    start_data: Mapping[str, object] | None
    fast_path: FastPathFactory | None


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
    start_data : mapping, optional
        More fields for the start event's ``data`` (the session's timing check).
    fast_path : callable, optional
        Builds the trial's fast path (:mod:`labkit.study.fast_path`), which runs ticks in bulk
        where that gives the loop's own results; design runs inject
        :meth:`labkit.design.quiet_ticks.QuietTicks.for_trial`. Where it does not apply (a wall
        clock, a recorder that keeps the tick messages, a person) every tick is a step.
    """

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
        start_data: Mapping[str, object] | None = None,
        fast_path: FastPathFactory | None = None,
    ) -> None:
        self.controller = TrialController(
            spec, devices, recorder, clock, joystick_timeout_s=joystick_timeout_s
        )
        self.controller.fast_path = fast_path
        self.spec, self.devices, self.recorder, self.clock = spec, devices, recorder, clock
        self.stop = stop if stop is not None else StopRequest()
        self.deadline_rule = deadline_rule
        self.close_recorder = close_recorder
        self.realtime = realtime
        self.start_data = dict(start_data or {})
        #: Whether the trial ran under ``SCHED_FIFO`` (set by :meth:`run`).
        self.realtime_applied = False
        #: The trial's scheduler (per-tick lateness after the run, under the wall clock).
        self.scheduler = FixedRateScheduler(
            clock, float(spec.protocol.control_rate_hz), rule=deadline_rule
        )
        #: The condition's feedback channels, and the live progress for a display thread.
        self.stack, self.live = self.controller.stack, self.controller.live

    @property
    def autonomy_factory(self) -> AutonomyFactory:
        """Builds the trial's inference (a benchmark may substitute an instrumented subclass)."""
        return self.controller.autonomy_factory

    @autonomy_factory.setter
    def autonomy_factory(self, factory: AutonomyFactory) -> None:
        self.controller.autonomy_factory = factory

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
        controller, sched, stop = self.controller, self.scheduler, self.stop
        monitor, virtual, perf = sched.monitor, sched.virtual, time.perf_counter_ns
        step = controller.step
        start_ns = controller.start(
            period_ns=sched.period_ns, realtime=self.realtime_applied, start_data=self.start_data
        )
        sched.start(start_ns)
        quiet = controller.quiet
        try:
            while True:
                due = sched.wait()
                end = step(due, due if virtual else due + sched.last_lateness_ns, perf())
                if end:
                    break
                if stop.requested:
                    end, controller.detail = stop.end_reason, stop.reason
                    break
                if monitor.tripped:
                    end = "deadline_missed"
                    controller.deadline_missed(monitor.reason)
                    break
                if quiet is not None:  # the ticks up to the next one anything else is due at
                    quiet.run(sched)
        except BaseException as error:
            controller.abort(error)
            raise
        finally:
            # Whatever happened, the robot is left at rest.
            with contextlib.suppress(Exception):
                self.devices.robot.stop()
        result = controller.stop(end)
        # close_recorder=True is the caller's word that its recorder has a close().
        summary = cast(ClosingRecorder, self.recorder).close() if self.close_recorder else None
        return dataclasses.replace(result, lateness=sched.lateness_stats(), recording=summary)


def run_trial(
    spec: TrialSpec,
    devices: TrialDevices,
    recorder: Recorder,
    clock: Clock,
    **options: Unpack[TrialOptions],
) -> TrialResult:
    """Run one trial and return its :class:`~labkit.study.trial.TrialResult`.

    ``options`` are :class:`TrialLoop`'s keywords: ``stop``, ``deadline_rule``,
    ``close_recorder``, ``joystick_timeout_s``, ``realtime``, ``start_data``, ``fast_path``.
    """
    return TrialLoop(spec, devices, recorder, clock, **options).run()

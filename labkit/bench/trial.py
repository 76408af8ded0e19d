"""Virtual-clock trial throughput: ticks/s and CPU µs per tick by stage (inference, sim, robot...).

Runs the real trial loop (kinematic robot, simulated participant, simulated wristband and
headset, MCAP recording to a temporary folder) under the virtual clock, as ``labkit demo``
does, over every task × condition of the protocol, each trial to its end (``--quick``: the
quick protocol, trials cut at 5 s). Two passes:

1. **plain** — the loop as the demo runs it: ticks per second of wall time and CPU µs per tick
   of the whole process (the loop thread plus the recorder's writer thread);
2. **by stage** — the same trials with timing wrappers around each stage's calls: inference
   (``SharedAutonomy.step``), the simulated participant (``act``), the robot (``state``,
   ``command``, ``pop_events``), the task's geometry (``goals_at`` of moving goals,
   ``forgetting_due``, ``state_from_pose``, ``command_from_action``), the feedback channels
   (``on_tick``), recording on the loop
   thread (queueing) and on the writer thread (encoding, chunking, compression; measured as the
   process's CPU time outside the loop thread). "loop" is the rest: joystick mapping, task
   geometry, payload building, the distractor, the scheduler. Stages are CPU time of the loop
   thread (``thread_time``), so waits for the interpreter lock do not count; the wrappers' own
   cost is calibrated and taken out, and "loop" is the plain pass's loop-thread CPU minus the
   wrapped stages (the passes run the same seeded trials tick for tick).

The demo's budget: ~7 million ticks in ≤ 5 min on 2 cores is ≈ 85 µs of CPU per tick.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

from labkit.autonomy import SharedAutonomy
from labkit.clock import VirtualClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.recorder import TrialRecorder
from labkit.sim.participant import SimulatedParticipant
from labkit.study.trial import TrialDevices, TrialSpec
from labkit.study.trial_loop import TrialLoop

__all__ = ["main", "run_trials"]

_STAGES = (
    "inference",
    "participant",
    "robot",
    "task",
    "feedback",
    "record_queue",
    "record_writer",
    "loop",
)
# The task geometry the loop calls each tick (labkit.protocol.tasks.Task).
_TASK_METHODS = ("goals_at", "forgetting_due", "state_from_pose", "command_from_action")


class _Timer:
    """CPU time of the calling thread per stage (waits for the interpreter lock excluded).

    Each wrapped call costs two ``thread_time_ns`` reads (a system call, ~0.25 µs each); the
    cost is calibrated once and subtracted per call, so the stages add up to the loop's CPU.
    """

    def __init__(self) -> None:
        self.ns = dict.fromkeys(_STAGES, 0)
        self.calls = dict.fromkeys(_STAGES, 0)
        noop = self.wrap("loop", lambda: None)
        n = 20_000
        for _ in range(n):
            noop()
        # What a wrapped call counts of its own cost inside its stage.
        self.inside_ns = self.ns["loop"] / n
        self.ns["loop"] = self.calls["loop"] = 0

    def wrap(self, stage: str, fn: Any) -> Any:
        clock = time.thread_time_ns
        ns, calls = self.ns, self.calls

        def timed(*args: Any, **kwargs: Any) -> Any:
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                ns[stage] += clock() - t0
                calls[stage] += 1

        return timed

    def corrected(self) -> dict[str, float]:
        """Stage times minus the timer's own share counted inside each stage."""
        return {k: max(v - self.calls[k] * self.inside_ns, 0.0) for k, v in self.ns.items()}


class _TimedRobot:
    def __init__(self, robot: Any, timer: _Timer) -> None:
        self._robot = robot
        self.kind = robot.kind
        self.state = timer.wrap("robot", robot.state)
        self.command = timer.wrap("robot", robot.command)
        self.pop_events = timer.wrap("robot", robot.pop_events)
        self.reset = robot.reset
        self.stop = robot.stop

    @property
    def connected(self) -> bool:
        return bool(self._robot.connected)


class _TimedParticipant:
    def __init__(self, participant: Any, timer: _Timer) -> None:
        self._p = participant
        self.act = timer.wrap("participant", participant.act)
        self.begin_trial = participant.begin_trial
        self.end_trial = participant.end_trial

    @property
    def next_decision_s(self) -> float:
        return float(self._p.next_decision_s)


class _TimedRecorder:
    def __init__(self, recorder: Any, timer: _Timer) -> None:
        self._rec = recorder
        self.write = timer.wrap("record_queue", recorder.write)
        self.write_many = timer.wrap("record_queue", recorder.write_many)

    def close(self) -> Any:
        return self._rec.close()


def run_trials(
    protocol_name: str,
    *,
    instrument: bool,
    seed: int = 1,
    max_trial_s: float | None = None,
    keep_in: Path | None = None,
) -> dict[str, Any]:
    """Run every task × condition of a bundled protocol once; return ticks, times and stages.

    The trial files are recorded into a temporary folder, or into ``keep_in`` (kept) when
    given (:mod:`labkit.bench.reader` reads them back).
    """

    protocol = load_protocol(bundled_protocol(protocol_name))
    timer = _Timer()
    ticks = 0
    wall_ns = cpu_ns = loop_cpu_ns = 0
    participant = SimulatedParticipant.from_protocol(protocol, 0, seed=seed)

    class TimedAutonomy(SharedAutonomy):
        step = timer.wrap("inference", SharedAutonomy.step)  # type: ignore[assignment]

    with tempfile.TemporaryDirectory(prefix="labkit-bench-trial-") as scratch:
        folder = str(keep_in) if keep_in is not None else scratch
        n = 0
        for condition in protocol.conditions:
            for task in protocol.tasks:
                n += 1
                clock = VirtualClock()
                meta = dict(
                    study="bench",
                    participant="P00",
                    session=1,
                    condition=condition.id,
                    task=task.id,
                    trial=n,
                    protocol_sha256="0" * 64,
                    seed=seed,
                )
                with (
                    make_robot("sim", clock=clock) as robot,
                    SimulatedWristband(clock, seed=seed) as band,
                    SimulatedHeadset() as headset,
                ):
                    recorder: Any = TrialRecorder(Path(folder) / f"t{n}.mcap", metadata=meta)
                    hands: Any = participant
                    arm: Any = robot
                    if instrument:
                        recorder = _TimedRecorder(recorder, timer)
                        hands = _TimedParticipant(participant, timer)
                        arm = _TimedRobot(robot, timer)
                    spec = TrialSpec(
                        protocol,
                        task.id,
                        condition.id,
                        seed=seed,
                        names=(n,),
                        time_limit_s=max_trial_s,
                    )
                    loop = TrialLoop(
                        spec,
                        TrialDevices(arm, participant=hands, wristband=band, ar_sink=headset),
                        recorder,
                        clock,
                        close_recorder=True,
                    )
                    if instrument:
                        loop.autonomy_factory = TimedAutonomy
                        for method in _TASK_METHODS:  # Task is frozen: set on the instance
                            original = getattr(type(task), method).__get__(task)
                            object.__setattr__(task, method, timer.wrap("task", original))
                        for channel in loop.stack:
                            channel.on_tick = timer.wrap(  # type: ignore[method-assign]
                                "feedback", channel.on_tick
                            )
                    w0, c0, l0 = (
                        time.perf_counter_ns(),
                        time.process_time_ns(),
                        time.thread_time_ns(),
                    )
                    result = loop.run()  # closes the recorder: the writer thread's work is in
                    wall_ns += time.perf_counter_ns() - w0
                    cpu_ns += time.process_time_ns() - c0
                    loop_cpu_ns += time.thread_time_ns() - l0
                    ticks += result.ticks
    stages = timer.corrected()
    return {
        "ticks": ticks,
        "trials": n,
        "wall_ns": wall_ns,
        "cpu_ns": cpu_ns,
        "loop_cpu_ns": loop_cpu_ns,
        "stages": stages,
    }


def main(quick: bool) -> None:
    """Print throughput and the per-stage breakdown."""
    name = "demo-quick" if quick else "mullen2021"
    # Full runs play every trial to its end, so the mix of tasks is the demo's.
    limit = 5.0 if quick else None
    # One pass each: a quick run is a smoke test, a full run long enough to be steady.
    plain = run_trials(name, instrument=False, max_trial_s=limit)
    timed = run_trials(name, instrument=True, max_trial_s=limit)
    t = plain["ticks"]
    length = f"each ≤ {limit:.0f} s of trial time" if limit else "each to its end"
    print(
        f"labkit bench trial — protocol {name}, {plain['trials']} trials ({length}), {t} "
        "ticks, one simulated participant, virtual clock, recording on"
    )
    print(
        f"plain:  {t / (plain['wall_ns'] / 1e9):,.0f} ticks/s wall; "
        f"CPU {plain['cpu_ns'] / t / 1e3:.1f} µs/tick (loop thread "
        f"{plain['loop_cpu_ns'] / t / 1e3:.1f}, writer thread "
        f"{(plain['cpu_ns'] - plain['loop_cpu_ns']) / t / 1e3:.1f})"
    )
    if timed["ticks"] != t:
        raise RuntimeError(f"the two passes ran {t} and {timed['ticks']} ticks; they must match")
    # Both passes run the same seeded trials, tick for tick: the wrapped stages come from the
    # instrumented pass, the rest of the loop thread and the writer thread from the plain one.
    stages = dict(timed["stages"])
    wrapped = sum(v for k, v in stages.items() if k not in ("record_writer", "loop"))
    stages["loop"] = max(plain["loop_cpu_ns"] - wrapped, 0)
    stages["record_writer"] = plain["cpu_ns"] - plain["loop_cpu_ns"]
    total = sum(stages.values())
    print(f"by stage (CPU µs per tick; total {total / t / 1e3:.1f}):")
    print(f"  {'stage':<14}{'µs/tick':>10}{'share':>8}")
    for stage in _STAGES:
        ns = stages[stage]
        print(f"  {stage:<14}{ns / t / 1e3:>10.1f}{ns / total:>8.0%}")
    per_tick_s = plain["cpu_ns"] / t / 1e9
    demo = [7_000_000] if quick else [10 * t, 7_000_000]  # 10 participants like this one
    for ticks in demo:
        print(
            f"estimate for labkit demo at {ticks / 1e6:.1f} M ticks on 2 cores (2 processes): "
            f"{ticks * per_tick_s / 2:.0f} s of CPU per core (budget 300 s)"
        )

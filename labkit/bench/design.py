"""Design runs: CPU per simulated participant (whole session, null recorder) and where it goes.

One task of ``labkit simulate`` — a participant's whole session through the real trial loop on
the virtual clock, recording off — is timed in CPU seconds (``time.process_time``) three ways,
on the same ticks two ways: as design runs do it (the quiet ticks in one compiled stretch,
:mod:`labkit.design.quiet_ticks`), and tick by tick through the loop, as a recorded session
runs. The share of ticks that ran in the stretch is printed.
The tick-by-tick run is then repeated with a timer around each stage's calls, to
split the CPU of an ordinary tick by stage:

* **inference** — ``SharedAutonomy.step`` (belief update, assistance, criticality, prompts);
* **robot twin** — the kinematic robot's ``state``, ``command`` (its safety stage and
  watchdog) and ``pop_events``;
* **task geometry** — ``Task.state_from_pose``, ``command_from_action``, ``goals_at`` (the
  moving goals) and ``forgetting_due``;
* **feedback** — the condition's channels' ``on_tick``; **distractor** — the game's
  ``on_tick``; **participant** — the simulated participant's decisions (``act``);
  **scheduler** — the virtual clock's ``wait``;
* **loop** — the rest: the controller's own step (input, mode, end conditions, the null
  recorder's count) and the runner, i.e. the plain run's CPU minus the timed stages.

Each timed call costs two ``thread_time_ns`` reads; that cost is calibrated and taken out
(:class:`labkit.bench.trial._Timer`), and both runs are the same seeded session tick for tick.
What the calibration misses (the wrapper's own call) stays in the timed stages, so they read a
little high and "loop" a little low; the total is the plain run's CPU.
The session's trials are listed with their ticks, since a trial that runs to its time limit
costs as much as several that end at the goal. ``--quick`` uses demo-quick; the full run is one
participant of mullen2021.
"""

from __future__ import annotations

import contextlib
import dataclasses
import time
from collections.abc import Iterator
from typing import Any

from labkit.autonomy import SharedAutonomy
from labkit.bench.trial import _Timer
from labkit.design.quiet_ticks import QuietTicks
from labkit.design.task import ParticipantTask, run_participant_task
from labkit.devices.robot.base import RobotBase
from labkit.feedback.ar import ARChannel
from labkit.feedback.gui import GuiChannel
from labkit.feedback.haptic import HapticChannel
from labkit.protocol.model import bundled_protocol
from labkit.protocol.tasks import Task
from labkit.sim import SimulatedParticipant
from labkit.study.distractor_drivers import ModelDistractor
from labkit.study.scheduler import FixedRateScheduler

__all__ = ["main"]

#: The stages, in the order printed, with what each times (class, method names).
_STAGES = (
    "inference",
    "robot twin",
    "task geometry",
    "feedback",
    "distractor",
    "participant",
    "scheduler",
    "loop",
)


def _timed_methods() -> list[tuple[str, type, str]]:
    """(stage, class, method) for every call the stage split times."""

    return [
        ("inference", SharedAutonomy, "step"),
        *(("robot twin", RobotBase, m) for m in ("state", "command", "pop_events")),
        *(
            ("task geometry", Task, m)
            for m in ("state_from_pose", "command_from_action", "goals_at", "forgetting_due")
        ),
        *(("feedback", c, "on_tick") for c in (ARChannel, GuiChannel, HapticChannel)),
        ("distractor", ModelDistractor, "on_tick"),
        ("participant", SimulatedParticipant, "act"),
        ("scheduler", FixedRateScheduler, "wait"),
    ]


@contextlib.contextmanager
def _stage_timers(timer: _Timer) -> Iterator[None]:
    """Wrap every timed method (on its class) while the block runs; restore them after."""
    saved = []
    try:
        for stage, cls, name in _timed_methods():
            original = cls.__dict__[name]
            saved.append((cls, name, original))
            setattr(cls, name, timer.wrap(stage, original))
        yield
    finally:
        for cls, name, original in reversed(saved):
            setattr(cls, name, original)


def main(quick: bool) -> None:
    """Print the CPU of one simulated participant and its split by stage."""

    name = "demo-quick" if quick else "mullen2021"
    task = ParticipantTask(
        bundled_protocol(name).read_text(),
        SimulatedParticipant.from_protocol,
        seed=1,
        replicate=0,
        index=0,
    )
    per_tick = dataclasses.replace(task, quiet_ticks=False)
    # Warm the imports and numba's load (or compile) of the kernels, ~1 s that a design run
    # pays once per worker process, not per participant.
    warm = ParticipantTask(
        bundled_protocol("demo-quick").read_text(), task.simulated, seed=1, replicate=0, index=0
    )
    for variant in (warm, dataclasses.replace(warm, quiet_ticks=False)):
        run_participant_task(variant)
    per_tick_cpu, per_tick_record = _cpu(per_tick)

    quiet_before = QuietTicks.ticks_run
    cpu, record = _cpu(task)
    quiet = QuietTicks.ticks_run - quiet_before
    ticks = sum(t["ticks"] for t in record["trials"])
    if per_tick_record["trials"] != record["trials"]:
        raise RuntimeError("quiet ticks changed the session's trials; they must not")
    print(f"{'measure (' + name + ', one participant)':<52}{'value':>12}")
    print(f"{'trials':<52}{len(record['trials']):>12}")
    print(f"{'control ticks':<52}{ticks:>12,}")
    print(f"{'ticks run in the quiet stretch':<52}{quiet / max(ticks, 1):>12.0%}")
    for label, seconds in (("quiet ticks", cpu), ("every tick through the loop", per_tick_cpu)):
        print(f"{'CPU per participant, s (' + label + ')':<52}{seconds:>12.2f}")
        print(f"{'CPU per tick, us (' + label + ')':<52}{1e6 * seconds / max(ticks, 1):>12.1f}")
    _print_trials(record["trials"])
    _print_stages(per_tick, per_tick_cpu, ticks)


def _cpu(task: Any) -> tuple[float, dict[str, Any]]:
    """One task's CPU seconds (this process) and its record."""

    started = time.process_time()
    record = run_participant_task(task)
    return time.process_time() - started, record


def _print_trials(trials: list[dict[str, Any]]) -> None:
    print("trials (condition, task: ticks, how it ended):")
    for t in sorted(trials, key=lambda t: -t["ticks"]):
        print(f"  {t['condition'] + ', ' + t['task']:<34}{t['ticks']:>10,}  {t['end_reason']}")


def _print_stages(task: Any, cpu_s: float, ticks: int) -> None:

    timer = _Timer()
    timer.ns = dict.fromkeys(_STAGES, 0)
    timer.calls = dict.fromkeys(_STAGES, 0)
    with _stage_timers(timer):
        record = run_participant_task(task)
    if sum(t["ticks"] for t in record["trials"]) != ticks:
        raise RuntimeError("the timed run ran other ticks than the plain one; they must match")
    stages = timer.corrected()
    stages["loop"] = max(cpu_s * 1e9 - sum(stages.values()), 0.0)
    total = sum(stages.values()) or 1.0
    print(
        "CPU per tick by stage, kernel on every tick (us; the timed run, calibrated; "
        "loop = the rest):"
    )
    for stage in _STAGES:
        ns = stages[stage]
        print(f"  {stage:<50}{ns / max(ticks, 1) / 1e3:>11.1f}{ns / total:>8.0%}")

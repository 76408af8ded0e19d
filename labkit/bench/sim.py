"""Simulated participant: cost of act() per tick (held vs deciding) and of a dry-run trial."""

from __future__ import annotations

import time

from labkit.bench.dry_run import dry_run
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import SimulatedParticipant
from labkit.study.participant import ParticipantView

__all__ = ["main"]


def main(quick: bool) -> None:
    """Print the per-call cost of ``SimulatedParticipant.act`` and dry-run throughput."""

    protocol = load_protocol(bundled_protocol("mullen2021"))
    task = protocol.task("sorting")
    condition = protocol.condition("ar_haptic")
    sim = SimulatedParticipant.from_protocol(protocol, 0, 1)
    sim.begin_trial(task, condition)
    view = ParticipantView(
        task.start_state, task.goals_at(0.0, task.start_state), ar_belief=task.prior
    )
    sim.act(0.0, view)
    n = 20_000 if quick else 1_000_000
    t_held = sim.next_decision_s * 0.5
    start = time.perf_counter_ns()
    for _ in range(n):
        sim.act(t_held, view)
    held_ns = (time.perf_counter_ns() - start) / n
    decisions = 200 if quick else 5_000
    start = time.perf_counter_ns()
    t = 0.0
    for _ in range(decisions):
        t = sim.next_decision_s
        sim.act(t, view)
    decide_ns = (time.perf_counter_ns() - start) / decisions
    print(f"{'measure':<44}{'value':>12}")
    print(f"{'act() between decisions (held), ns/call':<44}{held_ns:>12.0f}")
    print(f"{'act() at a decision, us/call':<44}{decide_ns / 1000:>12.1f}")
    print(f"{'mean decision interval, ms':<44}{1000 * t / decisions:>12.1f}")
    demo = load_protocol(bundled_protocol("demo-quick" if quick else "mullen2021"))
    for task in demo.tasks[: 1 if quick else len(demo.tasks)]:
        sim = SimulatedParticipant.from_protocol(demo, 0, 1)
        began = time.perf_counter()
        result = dry_run(demo, task, demo.conditions[-1], sim)
        wall = time.perf_counter() - began
        ticks = result.trial.ticks if result.trial is not None else 0
        print(
            f"{'dry run ' + task.id + ' (' + demo.conditions[-1].id + '), us/tick':<44}"
            f"{1e6 * wall / max(ticks, 1):>12.1f}"
        )

"""Wall-clock 1 kHz trial loop with recording on: tick lateness p50/p99/p99.9/max and > 5 ms.

One long trial of the heaviest kind — the Placing task (6-D state, 8 goals, 3 prompts) in the
AR+Haptic condition — runs under the wall clock on the kinematic robot with the simulated
participant, the simulated wristband and headset, and every stream recorded to an MCAP file in
a temporary folder, for 10 minutes (``--quick``: 10 s; the environment variable
``LABKIT_BENCH_LOOP_S`` sets another duration in seconds). The trial does not end at the goal;
the deadline rule is relaxed so that the run measures rather than stops, and the benchmark
reports whether the default rule (:class:`~labkit.study.scheduler.DeadlineRule`) would have
stopped the robot. The loop itself is :func:`labkit.preflight.loop_run.run_loop`, the
measurement behind the timing check a wall-clock session runs first; this module only runs it
for longer and prints the table.

Goal on this shared 2-core machine: p99 ≤ 0.5 ms, p99.9 ≤ 2 ms.
"""

from __future__ import annotations

import os

from labkit.clock import WallClock
from labkit.preflight.loop_run import run_loop
from labkit.study.scheduler import FixedRateScheduler

__all__ = ["baseline", "main"]


def baseline(duration_s: float) -> dict[str, int]:
    """Lateness of an empty 1 kHz sleep-and-spin loop now: how quiet the machine is."""

    sched = FixedRateScheduler(WallClock(), 1000.0)
    sched.start()
    for _ in range(round(duration_s * 1000)):
        sched.wait()
    return sched.lateness_stats()


def _row(name: str, lat: dict[str, int]) -> str:
    return (
        f"{name:<10}{lat['p50_ns'] / 1e6:>10.3f}{lat['p99_ns'] / 1e6:>10.3f}"
        f"{lat['p999_ns'] / 1e6:>10.3f}{lat['max_ns'] / 1e6:>10.3f}{lat['over_5ms']:>8}"
    )


def main(quick: bool, duration_s: float | None = None) -> None:
    """Print the lateness table."""
    if duration_s is None:
        duration_s = 10.0 if quick else float(os.environ.get("LABKIT_BENCH_LOOP_S", "600"))

    empty = baseline(min(10.0, max(1.0, duration_s / 10)))
    out = run_loop(duration_s)
    lat = out.result.lateness
    ticks = lat["ticks"]
    print(
        f"labkit bench loop — wall clock, 1 kHz, {duration_s:.0f} s, Placing in AR+Haptic, "
        f"simulated participant, recording on ({out.file_bytes / 1e6:.0f} MB), "
        f"{'SCHED_FIFO' if out.realtime else 'normal scheduling (SCHED_FIFO not permitted)'}"
    )
    print(
        f"ticks {ticks}  skipped {lat['skipped']}  CPU {out.cpu_s:.1f} s (including the "
        f"scheduler's spin before each deadline)"
    )
    print(f"{'lateness ms':<10}{'p50':>10}{'p99':>10}{'p99.9':>10}{'max':>10}{'> 5 ms':>8}")
    print(_row("trial", lat))
    print(
        _row("empty", empty) + f"   (an empty sleep-and-spin loop just before, "
        f"{empty['ticks'] / 1000:.0f} s: the machine's own noise)"
    )
    goal = lat["p99_ns"] <= 500_000 and lat["p999_ns"] <= 2_000_000
    print(f"goal p99 ≤ 0.5 ms and p99.9 ≤ 2 ms: {'met' if goal else 'NOT met'}")
    tripped = out.rule_tripped_at
    print(
        "default deadline rule (> 10 ticks later than 2 ms within 1 s, or one > 50 ms): "
        + (
            "never tripped"
            if tripped is None
            else f"would have stopped the robot at tick {tripped}: {out.rule_reason}"
        )
    )

"""Wall-clock 1 kHz trial loop with recording on: tick lateness p50/p99/p99.9/max and > 5 ms.

One long trial of the heaviest kind — the Placing task (6-D state, 8 goals, 3 prompts) in the
AR+Haptic condition — runs under the wall clock on the kinematic robot with the simulated
participant, the simulated wristband and headset, and every stream recorded to an MCAP file in
a temporary folder, for 10 minutes (``--quick``: 10 s; the environment variable
``LABKIT_BENCH_LOOP_S`` sets another duration in seconds). The trial does not end at the goal;
the deadline rule is relaxed so that the run measures rather than stops, and the benchmark
reports whether the default rule (:class:`~labkit.study.scheduler.DeadlineRule`) would have
stopped the robot.

Goal on this shared 2-core machine: p99 ≤ 0.5 ms, p99.9 ≤ 2 ms.
"""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["check_timing", "main", "run_loop"]


def run_loop(duration_s: float, *, task_id: str = "placing", condition_id: str = "ar_haptic",
             seed: int = 1, wrap_recorder: Callable[[Any], Any] | None = None,
             protocol: Any = None) -> dict[str, Any]:
    """Run the trial loop for ``duration_s`` of wall time; return lateness and the rule check.

    ``wrap_recorder`` wraps the trial's recorder before the loop gets it (``labkit bench live``
    passes ``LiveServer.tap``, to measure the loop with the live server attached).
    ``protocol``: a loaded protocol (default: the bundled mullen2021), whose deadline rule the
    lateness is replayed through.
    """
    from labkit.clock import WallClock
    from labkit.devices.ar_sink import SimulatedHeadset
    from labkit.devices.robot.factory import make_robot
    from labkit.devices.wristband import SimulatedWristband
    from labkit.record.recorder import TrialRecorder
    from labkit.sim.participant import SimulatedParticipant
    from labkit.spec.protocol import bundled_protocol, load_protocol
    from labkit.study.scheduler import DeadlineRule
    from labkit.study.trial import TrialDevices, TrialSpec
    from labkit.study.trial_loop import TrialLoop

    if protocol is None:
        protocol = load_protocol(bundled_protocol("mullen2021"))
    clock = WallClock()
    participant = SimulatedParticipant.from_protocol(protocol, 0, seed=seed)
    measure_only = DeadlineRule(max_late=10**9, hard_limit_ns=10**12)
    with tempfile.TemporaryDirectory(prefix="labkit-bench-loop-") as folder:
        meta = dict(study="bench", participant="P00", session=1, condition=condition_id,
                    task=task_id, trial=1, protocol_sha256="0" * 64, seed=seed)
        with make_robot("sim", clock=clock) as robot, \
                SimulatedWristband(clock, seed=seed) as band, SimulatedHeadset() as headset:
            recorder: Any = TrialRecorder(Path(folder) / "loop.mcap", metadata=meta)
            if wrap_recorder is not None:
                recorder = wrap_recorder(recorder)
            spec = TrialSpec(protocol, task_id, condition_id, seed=seed, end_at_goal=False,
                             time_limit_s=duration_s)
            loop = TrialLoop(spec, TrialDevices(robot, participant=participant,
                                                wristband=band, ar_sink=headset),
                             recorder, clock, deadline_rule=measure_only, close_recorder=True,
                             realtime=True)
            c0 = time.process_time()
            result = loop.run()
            cpu_s = time.process_time() - c0
        size = result.recording.size_bytes
    # Replay the lateness through the protocol's rule: would it have stopped the robot?
    lateness = loop.scheduler.lateness_ns
    tripped_at, reason = DeadlineRule.from_timing(protocol.timing).first_trip(
        lateness, round(1e9 / protocol.control_rate_hz))
    return {"result": result, "cpu_s": cpu_s, "file_bytes": size, "rule_tripped_at": tripped_at,
            "realtime": loop.realtime_applied,
            "rule_reason": reason, "lateness": lateness}


def check_timing(protocol: Any, duration_s: float | None = None) -> Any:
    """Measure this PC's loop briefly under ``protocol`` and judge it by its deadline rule.

    Runs :func:`run_loop` for ``duration_s`` (default: the protocol's ``timing.check_s``) on
    the protocol's heaviest task and condition (most state dimensions and goals; most
    channels); returns a :class:`labkit.study.timing_check.TimingCheck`.
    """
    from labkit.study.timing_check import judge_timing

    task = max(protocol.tasks, key=lambda t: (t.dim, len(t.goal_ids)))
    condition = max(protocol.conditions, key=lambda c: len(c.channels))
    out = run_loop(protocol.timing.check_s if duration_s is None else duration_s,
                   task_id=task.id, condition_id=condition.id, protocol=protocol)
    return judge_timing(out["lateness"], protocol.control_rate_hz, protocol.timing,
                        realtime=out["realtime"])


def baseline(duration_s: float) -> dict[str, int]:
    """Lateness of an empty 1 kHz sleep-and-spin loop now: how quiet the machine is."""
    from labkit.clock import WallClock
    from labkit.study.scheduler import FixedRateScheduler

    sched = FixedRateScheduler(WallClock(), 1000.0)
    sched.start()
    for _ in range(round(duration_s * 1000)):
        sched.wait()
    return sched.lateness_stats()


def _row(name: str, lat: dict[str, int]) -> str:
    return (f"{name:<10}{lat['p50_ns'] / 1e6:>10.3f}{lat['p99_ns'] / 1e6:>10.3f}"
            f"{lat['p999_ns'] / 1e6:>10.3f}{lat['max_ns'] / 1e6:>10.3f}{lat['over_5ms']:>8}")


def main(quick: bool, duration_s: float | None = None) -> None:
    """Print the lateness table."""
    if duration_s is None:
        duration_s = 10.0 if quick else float(os.environ.get("LABKIT_BENCH_LOOP_S", "600"))
    empty = baseline(min(10.0, max(1.0, duration_s / 10)))
    out = run_loop(duration_s)
    result = out["result"]
    lat = result.lateness  # type: ignore[attr-defined]
    ticks = lat["ticks"]
    print(f"labkit bench loop — wall clock, 1 kHz, {duration_s:.0f} s, Placing in AR+Haptic, "
          f"simulated participant, recording on ({out['file_bytes'] / 1e6:.0f} MB), "
          f"{'SCHED_FIFO' if out['realtime'] else 'normal scheduling (SCHED_FIFO not permitted)'}")
    print(f"ticks {ticks}  skipped {lat['skipped']}  CPU {out['cpu_s']:.1f} s (including the "
          f"scheduler's spin before each deadline)")
    print(f"{'lateness ms':<10}{'p50':>10}{'p99':>10}{'p99.9':>10}{'max':>10}{'> 5 ms':>8}")
    print(_row("trial", lat))
    print(_row("empty", empty) + f"   (an empty sleep-and-spin loop just before, "
          f"{empty['ticks'] / 1000:.0f} s: the machine's own noise)")
    goal = lat["p99_ns"] <= 500_000 and lat["p999_ns"] <= 2_000_000
    print(f"goal p99 ≤ 0.5 ms and p99.9 ≤ 2 ms: {'met' if goal else 'NOT met'}")
    tripped = out["rule_tripped_at"]
    print("default deadline rule (> 10 ticks later than 2 ms within 1 s, or one > 50 ms): "
          + ("never tripped" if tripped is None else
             f"would have stopped the robot at tick {tripped}: {out['rule_reason']}"))

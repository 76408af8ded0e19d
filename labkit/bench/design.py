"""Design runs: CPU per simulated participant (whole session, null recorder) and where it goes.

One task of ``labkit simulate`` — a participant's whole session through the real trial loop on
the virtual clock, recording off — is timed in CPU seconds (``time.process_time``), then run
again under ``cProfile`` to split its time by package. The profiler slows every Python call, so
the split is a guide to where the time goes, not a measurement of each part's cost.
``--quick`` uses demo-quick; the full run is one participant of mullen2021.
"""

from __future__ import annotations

import cProfile
import pstats
import time
from collections import defaultdict

__all__ = ["main"]

_GROUPS = (
    ("labkit/autonomy/", "autonomy (inference, assistance, prompts)"),
    ("labkit/devices/robot/", "robot twin (command, state, safety)"),
    ("labkit/study/trial_loop", "trial loop body"),
    ("labkit/feedback/", "feedback channels"),
    ("labkit/spec/tasks", "task geometry (state from pose, command)"),
    ("labkit/sim/", "simulated participant"),
    ("labkit/devices/", "other devices (distractor, wristband, headset)"),
    ("labkit/design/", "null recorder and task"),
    ("numpy", "numpy internals"),
)


def _group(filename: str) -> str:
    for needle, label in _GROUPS:
        if needle in filename:
            return label
    return "other"


def main(quick: bool) -> None:
    """Print the CPU of one simulated participant and the profile's split by package."""
    from labkit.design.task import ParticipantTask, run_participant_task
    from labkit.sim import SimulatedParticipant
    from labkit.spec.protocol import bundled_protocol

    name = "demo-quick" if quick else "mullen2021"
    task = ParticipantTask(bundled_protocol(name).read_text(),
                           SimulatedParticipant.from_protocol, seed=1, replicate=0, index=0)
    if quick:  # warm the imports, which would dominate so short a run
        run_participant_task(task)
    started = time.process_time()
    record = run_participant_task(task)
    cpu = time.process_time() - started
    ticks = sum(t["ticks"] for t in record["trials"])
    print(f"{'measure (' + name + ', one participant)':<52}{'value':>12}")
    print(f"{'trials':<52}{len(record['trials']):>12}")
    print(f"{'control ticks':<52}{ticks:>12,}")
    print(f"{'CPU per participant, s':<52}{cpu:>12.2f}")
    print(f"{'CPU per tick, us':<52}{1e6 * cpu / max(ticks, 1):>12.1f}")
    profile = cProfile.Profile()
    profile.enable()
    run_participant_task(task)
    profile.disable()
    totals: dict[str, float] = defaultdict(float)
    stats = pstats.Stats(profile)
    for (filename, _, _), (_, _, tottime, _, _) in stats.stats.items():  # type: ignore[attr-defined]
        totals[_group(filename)] += tottime
    whole = sum(totals.values()) or 1.0
    print("share of the profiled time (own time of each package's functions):")
    for label, value in sorted(totals.items(), key=lambda kv: -kv[1]):
        print(f"  {label:<50}{100 * value / whole:>11.1f}%")

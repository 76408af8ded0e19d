"""Trial-file reading: ticks/s and CPU µs per tick of ``read_trial_samples``.

Records one simulated participant's trials (every task × condition of the protocol, each to
its end; ``--quick``: the quick protocol, trials cut at 5 s) with the real trial loop, as
``labkit bench trial`` does, then reads each file back into its tables the way the analysis
and the exports do (:func:`labkit.record.tables.read_trial_samples`), with the robot's state
columns and without them (the metrics' read). Each read is repeated and the quietest pass (least
CPU) is kept, as the machine may be shared.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from labkit.bench.trial import run_trials
from labkit.record.tables import read_trial_samples

__all__ = ["main", "read_pass"]


def read_pass(files: list[Path], *, robot_state: bool) -> tuple[int, int]:
    """Read every file once; return (ticks read, CPU ns of this process)."""
    ticks = 0
    c0 = time.process_time_ns()
    for k, path in enumerate(files, start=1):
        ticks += len(read_trial_samples(path, k, robot_state=robot_state).ticks)
    return ticks, time.process_time_ns() - c0


def main(quick: bool) -> None:
    """Record the trials, read them back, print ticks/s and µs per tick of each read."""
    name = "demo-quick" if quick else "mullen2021"
    limit = 5.0 if quick else None
    repeats = 3
    with tempfile.TemporaryDirectory(prefix="labkit-bench-reader-") as folder:
        recorded = run_trials(name, instrument=False, max_trial_s=limit, keep_in=Path(folder))
        files = sorted(Path(folder).glob("*.mcap"))
        size = sum(f.stat().st_size for f in files)
        read_trial_samples(files[0], 0)  # imports and first-call costs out of the measurement
        length = f"each ≤ {limit:.0f} s of trial time" if limit else "each to its end"
        print(
            f"labkit bench reader — protocol {name}, {len(files)} trial files ({length}), "
            f"{recorded['ticks']} ticks, {size / 1e6:.1f} MB"
        )
        for robot_state in (True, False):
            ticks, cpu_ns = min(
                (read_pass(files, robot_state=robot_state) for _ in range(repeats)),
                key=lambda r: r[1],
            )
            if ticks != recorded["ticks"]:
                raise RuntimeError(f"read {ticks} ticks of the {recorded['ticks']} recorded")
            what = "with robot state" if robot_state else "without robot state (the metrics')"
            print(
                f"read_trial_samples {what}: {ticks / (cpu_ns / 1e9):,.0f} ticks/s of CPU, "
                f"{cpu_ns / ticks / 1e3:.1f} µs/tick, {cpu_ns / 1e9 / len(files):.3f} CPU-s "
                "per trial"
            )

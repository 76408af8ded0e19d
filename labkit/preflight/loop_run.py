"""A short wall-clock run of the real trial loop on this PC: the measurement behind the timing
check (:func:`labkit.preflight.timing.check_timing`) and ``labkit bench loop``.

The loop runs one trial the way a session would — the kinematic robot, the simulated
participant, the simulated wristband and headset, every stream recorded to an MCAP file in a
temporary folder — under a deadline rule relaxed so that it measures rather than stops; the
lateness of each tick is then replayed through the protocol's own rule. It lives here, not with
the benchmarks, because a session refuses to start on its verdict.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from labkit.clock import WallClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import Protocol, bundled_protocol, load_protocol
from labkit.record.recorder import TrialRecorder
from labkit.sim.participant import SimulatedParticipant
from labkit.study.scheduler import DeadlineRule
from labkit.study.trial import Recorder, TrialDevices, TrialResult, TrialSpec
from labkit.study.trial_loop import TrialLoop

__all__ = ["LoopRun", "run_loop"]


@dataclass(frozen=True)
class LoopRun:
    """What one :func:`run_loop` measured.

    Attributes
    ----------
    result : TrialResult
        The trial's result (its ``lateness`` statistics, its recording's summary).
    cpu_s : float
        Process CPU time the run took, seconds (the scheduler's spin before each deadline
        included).
    file_bytes : int
        Size of the trial's recording, bytes.
    lateness_ns : numpy.ndarray
        Each tick's lateness (start time − deadline), nanoseconds.
    realtime : bool
        Whether the loop ran under ``SCHED_FIFO``.
    rule_tripped_at : int or None
        The tick at which the protocol's deadline rule would have stopped the robot (``None``:
        never).
    rule_reason : str
        Why it would have (``""`` when it would not).
    """

    result: TrialResult
    cpu_s: float
    file_bytes: int
    lateness_ns: npt.NDArray[np.int64]
    realtime: bool
    rule_tripped_at: int | None
    rule_reason: str


def run_loop(
    duration_s: float,
    *,
    task_id: str = "placing",
    condition_id: str = "ar_haptic",
    seed: int = 1,
    wrap_recorder: Callable[[Recorder], Recorder] | None = None,
    protocol: Protocol | None = None,
) -> LoopRun:
    """Run the trial loop for ``duration_s`` of wall time; return lateness and the rule check.

    ``wrap_recorder`` wraps the trial's recorder before the loop gets it (``labkit bench live``
    passes ``LiveServer.tap``, to measure the loop with the live server attached).
    ``protocol``: a loaded protocol (default: the bundled mullen2021), whose deadline rule the
    lateness is replayed through.
    """

    if protocol is None:
        protocol = load_protocol(bundled_protocol("mullen2021"))
    clock = WallClock()
    participant = SimulatedParticipant.from_protocol(protocol, 0, seed=seed)
    measure_only = DeadlineRule(max_late=10**9, hard_limit_ns=10**12)
    with tempfile.TemporaryDirectory(prefix="labkit-bench-loop-") as folder:
        meta = dict(
            study="bench",
            participant="P00",
            session=1,
            condition=condition_id,
            task=task_id,
            trial=1,
            protocol_sha256="0" * 64,
            seed=seed,
        )
        with (
            make_robot("sim", clock=clock) as robot,
            SimulatedWristband(clock, seed=seed) as band,
            SimulatedHeadset() as headset,
        ):
            recorder: Recorder = TrialRecorder(Path(folder) / "loop.mcap", metadata=meta)
            if wrap_recorder is not None:
                recorder = wrap_recorder(recorder)
            spec = TrialSpec(
                protocol,
                task_id,
                condition_id,
                seed=seed,
                end_at_goal=False,
                time_limit_s=duration_s,
            )
            loop = TrialLoop(
                spec,
                TrialDevices(robot, participant=participant, wristband=band, ar_sink=headset),
                recorder,
                clock,
                deadline_rule=measure_only,
                close_recorder=True,
                realtime=True,
            )
            c0 = time.process_time()
            result = loop.run()
            cpu_s = time.process_time() - c0
        size = result.recording.size_bytes if result.recording is not None else 0
    # Replay the lateness through the protocol's rule: would it have stopped the robot?
    lateness = loop.scheduler.lateness_ns
    tripped_at, reason = DeadlineRule.from_timing(protocol.timing).first_trip(
        lateness, round(1e9 / protocol.control_rate_hz)
    )
    return LoopRun(
        result=result,
        cpu_s=cpu_s,
        file_bytes=size,
        lateness_ns=lateness,
        realtime=loop.realtime_applied,
        rule_tripped_at=tripped_at,
        rule_reason=reason,
    )

"""The ledger's per-trial measures and the analysis's agree by construction (one definition).

One trial is run by the real trial loop and recorded to MCAP; its :class:`TrialResult` metrics
(what the session writes to the ledger) are compared with :func:`trial_metrics` on the same
file read back (what export and analysis compute). On the wall clock the ticks are not evenly
spaced, so an interaction time of ticks × nominal period would not match.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from labkit.clock import VirtualClock, WallClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.measures import MEASURES, trial_metrics
from labkit.record.recorder import TrialRecorder
from labkit.record.tables import read_trial_samples
from labkit.sim.participant import SimulatedParticipant
from labkit.study.scheduler import DeadlineRule
from labkit.study.trial import TrialDevices, TrialSpec
from labkit.study.trial_loop import run_trial

PROTOCOL = load_protocol(bundled_protocol("demo-quick"))
SHARED = (
    "interaction_time_s",
    "final_belief_true_goal",
    "teaching_efficiency",
    "prompt_count",
)


@pytest.mark.parametrize("clock_kind, limit_s", [("virtual", None), ("wall", 0.6)])
@pytest.mark.slow
def test_the_ledger_and_the_analysis_compute_the_same_measures(
    tmp_path: Path, clock_kind: str, limit_s: float | None
) -> None:
    clock = VirtualClock() if clock_kind == "virtual" else WallClock()
    task, condition = PROTOCOL.task("sorting"), PROTOCOL.condition("ar_haptic")
    sim = SimulatedParticipant.from_protocol(PROTOCOL, 0, seed=4)
    path = tmp_path / "t.mcap"
    meta = dict(
        study="s",
        participant="P01",
        session=1,
        condition=condition.id,
        task=task.id,
        trial=1,
        protocol_sha256=PROTOCOL.sha256,
        seed=4,
    )
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock, seed=4) as band,
        SimulatedHeadset() as headset,
        TrialRecorder(path, metadata=meta) as recorder,
    ):
        result = run_trial(
            TrialSpec(PROTOCOL, task.id, condition.id, seed=4, time_limit_s=limit_s),
            TrialDevices(robot, participant=sim, wristband=band, ar_sink=headset),
            recorder,
            clock,
            # this machine is shared: late ticks must not end the trial early
            deadline_rule=DeadlineRule(max_late=10**9, hard_limit_ns=10**12),
        )
    # On the virtual clock the trial's length is exact; on the wall clock it is 0.6 s, and how
    # many ticks a loaded machine runs in that time varies (34 seen beside two more suites): the
    # comparison needs ticks, not a rate.
    assert result.ticks > (100 if clock_kind == "virtual" else 2)

    samples = read_trial_samples(path, trial=1, robot_state=False)
    trials = pd.DataFrame(
        {
            "trial": [1],
            "participant": ["P01"],
            "condition": [condition.id],
            "task": [task.id],
            "practice": [False],
            "true_goal_index": [task.true_goal_index],
            "end_s": [samples.end_s[1]],
            "distractor_score": [result.metrics["distractor_score"]],
        }
    )
    analysed = trial_metrics(
        trials,
        samples.ticks,
        prompts=samples.prompts,
        input_deadband=PROTOCOL.autonomy.input_deadband,
        nominal_period_s=1 / PROTOCOL.control_rate_hz,
    )
    values = analysed.set_index("measure")["value"]
    assert result.metrics["interaction_time_s"] > 0
    for name in SHARED:
        assert name in MEASURES
        assert values[name] == pytest.approx(result.metrics[name], rel=1e-9, abs=1e-12), name
    # the trial loop stores the game's score under the ledger's key distractor_score
    assert values["distractor_play_fraction"] == result.metrics["distractor_score"]
    if clock_kind == "wall":
        # measured, not nominal: the durations of real ticks vary around the period
        durations = samples.ticks["t_s"].diff().dropna()
        assert durations.std() > 0


def test_every_measure_has_a_unit_a_label_and_a_definition() -> None:
    for name, measure in MEASURES.items():
        assert measure.name == name and measure.unit and measure.label and measure.definition

"""The trial loop with the simulated participant: it sees exactly what its condition shows."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import orjson
import pytest
from mcap.reader import make_reader

from labkit.channels import PROMPT
from labkit.clock import VirtualClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.recorder import TrialRecorder
from labkit.sim.participant import SimulatedParticipant
from labkit.study.trial import TrialDevices, TrialSpec
from labkit.study.trial_loop import run_trial

PROTOCOL = load_protocol(bundled_protocol("mullen2021"))


class Watched:
    """The simulated participant, with every view the loop gave it kept for inspection."""

    def __init__(self, sim: SimulatedParticipant) -> None:
        self.sim = sim
        self.views: list = []
        self.activities: Counter = Counter()

    @property
    def next_decision_s(self) -> float:
        return self.sim.next_decision_s

    def begin_trial(self, task, condition) -> None:
        self.sim.begin_trial(task, condition)

    def end_trial(self, final_state=None) -> None:
        self.sim.end_trial(final_state)

    def act(self, t_s, view):
        self.views.append(view)
        action = self.sim.act(t_s, view)
        self.activities[action.activity] += 1
        return action


def _run(
    tmp_path: Path,
    task_id: str,
    condition_id: str,
    seed: int = 3,
    time_limit_s: float | None = None,
):
    clock = VirtualClock()
    sim = Watched(SimulatedParticipant.from_protocol(PROTOCOL, 0, seed=seed))
    meta = dict(
        study="s",
        participant="P01",
        session=1,
        condition=condition_id,
        task=task_id,
        trial=1,
        protocol_sha256="0" * 64,
        seed=seed,
    )
    path = tmp_path / f"{task_id}-{condition_id}.mcap"
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock, seed=seed) as band,
        SimulatedHeadset() as headset,
        TrialRecorder(path, metadata=meta) as recorder,
    ):
        result = run_trial(
            TrialSpec(PROTOCOL, task_id, condition_id, seed=seed, time_limit_s=time_limit_s),
            TrialDevices(robot, participant=sim, wristband=band, ar_sink=headset),
            recorder,
            clock,
            close_recorder=True,
        )
    return result, sim, path


@pytest.mark.parametrize("condition_id", ["gui", "ar", "haptic", "ar_haptic"])
@pytest.mark.slow
def test_the_participant_perceives_only_its_conditions_channels(tmp_path, condition_id) -> None:
    result, sim, _ = _run(tmp_path, "sorting", condition_id)
    condition = PROTOCOL.condition(condition_id)
    assert result.ticks > 0 and sim.views
    # Decisions happen at a human rate, not every tick.
    assert len(sim.views) < result.ticks / 20
    late = sim.views[len(sim.views) // 2 :]
    assert any(v.ar_belief is not None for v in late) == condition.has("ar")
    assert all(v.ar_belief is None for v in sim.views) != condition.has("ar")
    assert any(v.gui is not None for v in late) == condition.has("gui")
    assert all(v.gui is None for v in sim.views) != condition.has("gui")
    if not condition.has("haptic"):
        assert all(v.haptic is None for v in sim.views)


@pytest.mark.slow
def test_the_participant_feels_and_answers_prompts(tmp_path) -> None:
    result, sim, path = _run(tmp_path, "placing", "haptic", time_limit_s=25)
    with open(path, "rb") as f:
        prompts = [
            orjson.loads(m.data) for _, c, m in make_reader(f).iter_messages() if c.topic == PROMPT
        ]
    acked = [p for p in prompts if p["event"] == "acknowledged"]
    assert acked, "the placing task has critical states near the shelves"
    assert any(v.haptic is not None for v in sim.views)
    assert sim.activities["answer"] > 0
    assert result.metrics["prompt_count"] == sum(
        p["event"] == "decided" and p["delivered"] for p in prompts
    )


@pytest.mark.slow
def test_a_seeded_simulated_trial_reproduces_its_file_exactly(tmp_path) -> None:
    def stream(folder: Path) -> list[tuple[str, int, bytes]]:
        folder.mkdir()
        _, _, path = _run(folder, "avoiding", "ar_haptic", seed=5, time_limit_s=6)
        with open(path, "rb") as f:
            return [
                (c.topic, m.log_time, m.data)
                for _, c, m in make_reader(f).iter_messages(log_time_order=False)
            ]

    first, second = stream(tmp_path / "a"), stream(tmp_path / "b")
    assert len(first) > 6 * 6000
    assert first == second

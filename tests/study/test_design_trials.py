"""A condition's overrides reach its trials: the autonomy it sets, its tasks, its distractor.

Simulated sessions on the virtual clock (the trial loop a study runs), recorded to real MCAP
files that are read back.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import design_protocols as designs
import pytest
from mcap.reader import make_reader

from labkit.channels import ASSISTANCE, DISTRACTOR_FRAME, DISTRACTOR_SCORE, TRIAL_EVENTS
from labkit.design.task import ParticipantTask, run_participant_task
from labkit.feedback.stack import recorded_topics
from labkit.protocol.model import Protocol, load_protocol
from labkit.record.planned_trial import PlannedTrial
from labkit.record.recorder import TrialRecorder
from labkit.sim import SimulatedParticipant
from labkit.study.simulated_session import SimulatedSession, run_simulated_session

FACTORY = SimulatedParticipant.from_protocol


def _session(
    protocol: Protocol, order: list[str], folder: Path
) -> tuple[SimulatedSession, list[Path]]:
    folder.mkdir()
    paths: list[Path] = []

    def recorder_for(position: int, planned: PlannedTrial) -> TrialRecorder:
        path = folder / f"{position:02d}_{planned.condition}_{planned.task}.mcap"
        paths.append(path)
        return TrialRecorder(
            path,
            topics=recorded_topics(protocol.condition(planned.condition).channels),
            metadata={
                "study": "design test",
                "participant": "P01",
                "session": 1,
                "trial": position,
                "condition": planned.condition,
                "task": planned.task,
                "protocol_sha256": protocol.sha256,
                "seed": 7,
            },
        )

    session = run_simulated_session(
        protocol, order, FACTORY, enrolment_index=0, seed=7, code="P01", recorder_for=recorder_for
    )
    return session, paths


def _messages(path: Path, topic: str) -> list[dict[str, Any]]:
    with path.open("rb") as f:
        return [json.loads(m.data) for _, _, m in make_reader(f).iter_messages(topics=[topic])]


def _start(path: Path) -> dict[str, Any]:
    return next(e["data"] for e in _messages(path, TRIAL_EVENTS) if e["event"] == "start")


def test_a_levels_alpha_is_the_trials_alpha_and_changes_what_it_does(tmp_path: Path) -> None:
    # the 2x2 on demo-quick's Sorting task only (each feedback level runs just that task)
    feedback = copy.deepcopy(designs.FEEDBACK)
    for level in feedback["levels"]:
        level["tasks"] = ["sorting"]
    data = designs.designed([feedback, designs.ASSISTANCE])
    protocol = load_protocol(designs.write(data, tmp_path / "p.yaml"))
    session, (low, high) = _session(protocol, ["gui-low", "gui-high"], tmp_path / "rec")
    assert [(t.condition, t.task) for t in session.trials] == [
        ("gui-low", "sorting"),
        ("gui-high", "sorting"),
    ]
    for path, alpha, level in ((low, 0.1, "low"), (high, 0.9, "high")):
        start = _start(path)
        assert start["autonomy"] == {"alpha": alpha}
        assert start["levels"] == {"feedback": "gui", "assistance": level}
        blends = _messages(path, ASSISTANCE)
        assert blends and {b["alpha"] for b in blends} == {alpha}
    # the same participant, seed and task: only alpha differs, and so does the trial
    a, b = (t.result for t in session.trials)
    assert a.metrics["interaction_time_s"] != b.metrics["interaction_time_s"]
    assert a.ticks != b.ticks


def test_a_condition_without_the_game_and_with_one_task(tmp_path: Path) -> None:
    data = designs.demo_quick()
    data["conditions"][1] |= {"tasks": ["sorting"], "distractor": {"enabled": False}}
    protocol = load_protocol(designs.write(data, tmp_path / "p.yaml"))
    session, paths = _session(protocol, ["ar_haptic", "gui"], tmp_path / "rec")
    assert [(t.condition, t.task) for t in session.trials] == [
        ("ar_haptic", "sorting"),
        ("gui", "sorting"),
        ("gui", "placing"),
    ]
    without, with_game = paths[0], paths[1]
    assert _start(without)["distractor"] is False
    assert _messages(without, DISTRACTOR_FRAME) == [] == _messages(without, DISTRACTOR_SCORE)
    assert session.trials[0].result.metrics["distractor_score"] is None
    # the other condition plays the game as before, and its start event says nothing new
    assert _messages(with_game, DISTRACTOR_FRAME)
    assert not {"distractor", "autonomy", "levels"} & set(_start(with_game))


@pytest.mark.slow
def test_labkit_simulate_runs_a_mixed_designs_groups(tmp_path: Path) -> None:
    # labkit simulate's unit of work (with its fast path) allocates and orders as enrolment does
    feedback = copy.deepcopy(designs.FEEDBACK)
    for level in feedback["levels"]:
        level["tasks"] = ["sorting"]
    data = designs.designed([feedback], designs.EXPERIENCE)
    text = designs.write(data, tmp_path / "mixed.yaml").read_text()
    records = [
        run_participant_task(ParticipantTask(text, FACTORY, seed=2, replicate=0, index=i))
        for i in range(2)
    ]
    assert sorted(r["between_level"] for r in records) == ["expert", "novice"]
    # each group's first member takes the square's first row
    assert [r["order"] for r in records] == [["gui", "ar_haptic"], ["gui", "ar_haptic"]]
    assert [[(t["condition"], t["task"]) for t in r["trials"]] for r in records] == [
        [("gui", "sorting"), ("ar_haptic", "sorting")]
    ] * 2

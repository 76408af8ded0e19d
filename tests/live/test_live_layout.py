"""The Foxglove layouts, one per task: only topics and fields that a recorded trial holds, and
the belief plot's series are the task's goals, named, in the order the trial records them."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import orjson
import pytest
from live_support import DEADLINE_S
from mcap.reader import make_reader

from labkit.channels import BELIEF, CHANNELS, TRIAL_EVENTS
from labkit.live.layout import BELIEF_PANEL, SCENE_PANEL, foxglove_layout
from labkit.protocol.model import bundled_protocol, load_protocol

PROTOCOL = load_protocol(bundled_protocol("mullen2021"))


@pytest.fixture(scope="module")
def placing_trial(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """2 s of the mullen2021 Placing task (8 goals) in AR+Haptic, recorded by the real loop on
    the virtual clock with the simulated participant."""
    from labkit.clock import VirtualClock
    from labkit.devices.ar_sink import SimulatedHeadset
    from labkit.devices.robot.factory import make_robot
    from labkit.devices.wristband import SimulatedWristband
    from labkit.protocol.model import bundled_protocol, load_protocol
    from labkit.record.recorder import TrialRecorder
    from labkit.sim.participant import SimulatedParticipant
    from labkit.study.trial_loop import TrialDevices, TrialLoop, TrialSpec

    protocol = load_protocol(bundled_protocol("mullen2021"))
    clock = VirtualClock()
    path = tmp_path_factory.mktemp("layout") / "placing.mcap"
    meta = dict(
        study="layout",
        participant="P01",
        session=1,
        condition="ar_haptic",
        task="placing",
        trial=1,
        protocol_sha256=protocol.sha256,
        seed=2,
    )
    participant = SimulatedParticipant.from_protocol(protocol, 0, seed=2)
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock, seed=2) as band,
        SimulatedHeadset() as headset,
    ):
        spec = TrialSpec(
            protocol, "placing", "ar_haptic", seed=2, end_at_goal=False, time_limit_s=2.0
        )
        TrialLoop(
            spec,
            TrialDevices(robot, participant=participant, wristband=band, ar_sink=headset),
            TrialRecorder(path, metadata=meta),
            clock,
            close_recorder=True,
        ).run()
    return path


def _messages(path: Path) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    with path.open("rb") as handle:
        for _, channel, message in make_reader(handle).iter_messages():
            out.setdefault(channel.topic, []).append(orjson.loads(message.data))
    return out


def _resolve(value: Any, path: str) -> bool:
    """Does ``value`` have the field path ``.a.b[3].c``?"""
    for name, index in re.findall(r"\.([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]", path):
        if name:
            if not isinstance(value, dict) or name not in value:
                return False
            value = value[name]
        else:
            if not isinstance(value, list) or int(index) >= len(value):
                return False
            value = value[int(index)]
    return True


def _named_paths(layout: dict[str, Any]) -> list[str]:
    paths = []
    for panel, config in layout["configById"].items():
        if panel.startswith("Plot!"):
            paths += [p["value"] for p in config["paths"]]
        elif panel.startswith("RawMessages!"):
            paths.append(config["topicPath"])
        elif panel.startswith("3D!"):
            paths += list(config["topics"])
    return paths


def _split(message_path: str) -> tuple[str, str]:
    topic = max(
        (t for t in CHANNELS if message_path == t or message_path.startswith(t + ".")),
        key=len,
        default=None,
    )
    assert topic is not None, f"{message_path}: no recorded topic"
    return topic, message_path[len(topic) :]


def test_every_topic_and_field_of_the_layout_is_in_a_recorded_trial(placing_trial) -> None:
    layout = foxglove_layout(PROTOCOL.task("placing"))
    recorded = _messages(placing_trial)
    paths = _named_paths(layout)
    assert len(paths) >= 14
    for message_path in paths:
        topic, fields = _split(message_path)
        assert recorded.get(topic), f"{topic} has no message in the trial"
        assert any(_resolve(m, fields) for m in recorded[topic]), (
            f"{message_path}: no {topic} message has {fields}"
        )
    # The 3-D panel follows a frame that /tf carries, and the scene is drawn in it.
    frames = {tf["parent_frame_id"] for tf in recorded["/tf"]} | {
        tf["child_frame_id"] for tf in recorded["/tf"]
    }
    config = layout["configById"][SCENE_PANEL]
    assert config["followTf"] in frames
    assert {e["frame_id"] for m in recorded["/ar/scene"] for e in m["entities"]} <= frames


def test_the_belief_series_are_the_trials_goals_by_name_in_its_order(placing_trial) -> None:
    # The trial's start event names the goals in the belief's order (goal_ids); series i of
    # the plot must be goal i.
    task = PROTOCOL.task("placing")
    events = _messages(placing_trial)[TRIAL_EVENTS]
    recorded_ids = next(e["data"]["goal_ids"] for e in events if "goal_ids" in e.get("data", {}))
    assert len(recorded_ids) == 8
    paths = foxglove_layout(task)["configById"][BELIEF_PANEL]["paths"]
    names = {goal.id: goal.name for goal in task.goals}
    assert [p["value"] for p in paths] == [f"{BELIEF}.belief[{i}]" for i in range(8)]
    assert [p["label"].removesuffix(" (true goal)") for p in paths] == [
        names[i] for i in recorded_ids
    ]
    assert [p["label"] for p in paths if p["label"].endswith(" (true goal)")] == [
        names[task.true_goal] + " (true goal)"
    ]


@pytest.mark.parametrize("task_id", PROTOCOL.task_ids)
def test_each_task_gets_one_series_per_goal_and_no_empty_ones(task_id: str) -> None:
    task = PROTOCOL.task(task_id)
    plot = foxglove_layout(task)["configById"][BELIEF_PANEL]
    assert len(plot["paths"]) == len(task.goals)  # Avoiding: 4, not 8 with 4 empty
    assert [p["label"].removesuffix(" (true goal)") for p in plot["paths"]] == [
        g.name for g in task.goals
    ]
    assert len({p["color"] for p in plot["paths"]}) == len(task.goals)
    assert task.name in plot["title"]
    assert not any(re.fullmatch(r"goal \d+", p["label"]) for p in plot["paths"])


def test_live_layout_writes_one_file_per_task(tmp_path: Path) -> None:
    out = tmp_path / "layouts"
    result = subprocess.run(
        [sys.executable, "-m", "labkit", "live", "layout", "demo-quick", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=DEADLINE_S,
    )
    assert result.returncode == 0, result.stderr
    quick = load_protocol(bundled_protocol("demo-quick"))
    expected = [out / f"labkit-{t}.foxglove-layout.json" for t in quick.task_ids]
    assert result.stdout.split() == [str(p) for p in expected]
    for path, task in zip(expected, quick.tasks, strict=True):
        assert json.loads(path.read_text()) == foxglove_layout(task)


def test_live_layout_of_an_unknown_task_is_one_line_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "layouts"
    command = [sys.executable, "-m", "labkit", "live", "layout", "demo-quick", "--out", str(out)]
    result = subprocess.run(
        [*command, "--task", "avoiding"],
        capture_output=True,
        text=True,
        timeout=DEADLINE_S,
    )
    assert result.returncode == 2
    assert "has no task 'avoiding'" in result.stderr and "sorting" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert not out.exists()


@pytest.mark.parametrize("task_id", PROTOCOL.task_ids)
def test_the_layout_is_well_formed(task_id: str) -> None:
    # What the Foxglove app imports: JSON, every panel of the split tree configured.
    layout = json.loads(json.dumps(foxglove_layout(PROTOCOL.task(task_id))))
    assert set(layout) == {"configById", "layout", "globalVariables", "userNodes", "playbackConfig"}

    def leaves(node: Any) -> list[str]:
        if isinstance(node, str):
            return [node]
        assert set(node) == {"first", "second", "direction", "splitPercentage"}
        assert node["direction"] in ("row", "column") and 0 < node["splitPercentage"] < 100
        return leaves(node["first"]) + leaves(node["second"])

    assert sorted(leaves(layout["layout"])) == sorted(layout["configById"])


def test_resolve_finds_only_what_is_there() -> None:
    msg = {"belief": [0.5, 0.5], "a": {"b": 1}}
    assert _resolve(msg, ".belief[1]") and _resolve(msg, ".a.b") and _resolve(msg, "")
    assert not _resolve(msg, ".belief[2]") and not _resolve(msg, ".a.c")

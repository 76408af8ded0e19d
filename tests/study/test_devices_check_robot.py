"""``devices check`` says how far the robot is from the task's start pose (issue 12).

With a non-kinematic backend that runs here, the pybullet Panda (a physics simulator): the
arm is driven away from the start pose with velocity commands and the check must state the
distance it measured (checked against the distance computed here from the arm's own state);
then through the command line, whose freshly connected arm is at the backend's home pose. A
real Franka cannot run on this machine; its adapter's message (the one a person with a real
arm reads: "clear its path first") is exercised against the panda-py twin at the hardware
boundary (:class:`~labkit.devices.robot.franka_twin.PandaPyTwin`).
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from typer.testing import CliRunner

from labkit.cli import app
from labkit.clock import VirtualClock
from labkit.devices.robot import Pose, make_robot
from labkit.devices.robot.franka_twin import PandaPyTwin
from labkit.preflight.devices import check_robot_pose
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.protocol.tasks import rotvec_from_rpy

PROTOCOL = load_protocol(bundled_protocol("mullen2021"))
# A session's first trial is the familiarisation (Sorting), not the first listed task (Placing).
TASK = PROTOCOL.task(PROTOCOL.familiarisation_task or "")
START = Pose(
    np.array(TASK.start_position, dtype=float),
    np.array(rotvec_from_rpy(TASK.start_rpy), dtype=float),
)
WHERE = re.compile(r"end effector (\d+\.\d{3}) m and (\d+)° from the start pose of (.+?);")


def _offset(pose) -> tuple[float, float]:
    """Distance (m) and angle (°) from the start pose, computed here independently."""
    metres = float(np.linalg.norm(np.asarray(pose.position) - TASK.start_position))
    turn = Rotation.from_rotvec(np.array(START.orientation)).inv() * Rotation.from_rotvec(
        np.array(pose.orientation, dtype=float)
    )
    return metres, float(np.degrees(turn.magnitude()))


def _stated(detail: str) -> tuple[float, float, str]:
    found = WHERE.search(detail)
    assert found, detail
    return float(found.group(1)), float(found.group(2)), found.group(3)


def test_pybullet_driven_off_the_start_pose_is_reported_with_its_distance() -> None:
    with make_robot("pybullet", start_pose=START) as arm:
        arm.reset()
        at_start = check_robot_pose(PROTOCOL, arm)
        for _ in range(800):  # 0.8 s at 1 kHz: 8 cm along x, and a small turn about z
            arm.command([0.1, 0.0, 0.0, 0.0, 0.0, 0.2], 0.001)
        arm.stop()
        moved = check_robot_pose(PROTOCOL, arm)
        metres, degrees = _offset(arm.state().pose)
    assert at_start.ready and at_start.backend == "pybullet"
    assert _stated(at_start.detail)[:2] == (0.0, 0.0)
    stated_m, stated_deg, task = _stated(moved.detail)
    print(f"pybullet driven off the start pose: {moved.detail}")
    assert task == f"the first trial ({TASK.name}, the familiarisation)"
    assert TASK.name == "Sorting" != PROTOCOL.tasks[0].name
    assert metres > 0.05
    assert stated_m == pytest.approx(metres, abs=0.0005)
    assert stated_deg == pytest.approx(degrees, abs=0.5)
    assert "resets itself to each trial's start pose" in moved.detail


def test_devices_check_on_the_command_line_states_the_pybullet_arm_offset() -> None:
    with make_robot("pybullet") as arm:  # the arm `devices check` connects: its home pose
        metres, degrees = _offset(arm.state().pose)
    result = CliRunner().invoke(
        app, ["devices", "check", "--robot", "pybullet", "--participant", "sim", "--json"]
    )
    data = json.loads(result.output)
    robot = next(d for d in data["devices"] if d["device"] == "robot")
    assert robot["backend"] == "pybullet" and robot["status"] == "ready"
    stated_m, stated_deg, _ = _stated(robot["detail"])
    print(f"devices check --robot pybullet: {robot['detail']}")
    assert stated_m == pytest.approx(metres, abs=0.0005)
    assert stated_deg == pytest.approx(degrees, abs=0.5)


def test_a_real_robots_check_asks_to_clear_its_path_and_says_how_far() -> None:
    clock = VirtualClock()
    with make_robot("franka", library=PandaPyTwin(clock), clock=clock) as arm:
        # Left by the last session 12 cm lower and 6 cm to the side, as a real arm may be.
        arm.reset(Pose(START.position + np.array([0.0, 0.06, -0.12]), START.orientation))
        away = check_robot_pose(PROTOCOL, arm)
        metres, degrees = _offset(arm.state().pose)
        arm.reset(START)
        there = check_robot_pose(PROTOCOL, arm)
    print(f"franka (panda-py twin): {away.detail}")
    assert not away.simulated and away.backend == "franka"
    stated_m, stated_deg, _ = _stated(away.detail)
    assert stated_m == pytest.approx(metres, abs=0.0005) and metres > 0.1
    assert stated_deg == pytest.approx(degrees, abs=0.5)
    assert "drives itself there when a trial starts, so clear its path first" in away.detail
    assert _stated(there.detail)[0] < 0.002


def test_without_familiarisation_the_first_trial_is_the_first_task() -> None:
    # session run --no-familiarisation starts with the first listed task (Placing): the check
    # it runs before the first trial measures against that pose.
    with make_robot("sim") as arm:
        check = check_robot_pose(PROTOCOL, arm, familiarisation=False)
    _, _, which = _stated(check.detail)
    assert which == f"the first trial ({PROTOCOL.tasks[0].name})"

"""The pybullet Panda: tracking of commanded end-effector velocity, joint state, limits."""

from __future__ import annotations

import sys
from collections.abc import Iterator

import numpy as np
import pytest

from labkit.devices.robot import (
    BackendUnavailableError,
    Pose,
    RobotError,
    SafetyLimits,
    make_robot,
)
from labkit.devices.robot.pybullet_panda import PyBulletPanda

DT = 0.001
START = Pose.from_rpy([0.45, -0.30, 0.40], [1.59, 0.0, 0.04])


@pytest.fixture
def panda() -> Iterator[PyBulletPanda]:
    robot = make_robot("pybullet", start_pose=START)
    assert isinstance(robot, PyBulletPanda)
    with robot:
        robot.reset()
        yield robot


@pytest.mark.parametrize(
    "twist",
    [
        [0.1, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, -0.1, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, -0.08, 0.0, 0.0, 0.0],
        [0.04, 0.04, 0.04, 0.0, 0.0, 0.3],
        [0.0, 0.0, 0.0, 0.4, -0.2, 0.0],
    ],
)
def test_achieved_end_effector_velocity_tracks_the_command(
    panda: PyBulletPanda, twist: list[float]
) -> None:
    """Commanded vs achieved EE velocity, measured over 0.2 s after a 0.1 s settling time."""
    for _ in range(100):
        panda.command(twist, DT)
    before = panda.state()
    for _ in range(200):
        panda.command(twist, DT)
    after = panda.state()
    elapsed = (after.time_ns - before.time_ns) * 1e-9
    linear = (after.pose.position - before.pose.position) / elapsed
    angular = (after.pose._rotation() * before.pose._rotation().inv()).as_rotvec() / elapsed
    # Measured on this model: about 0.2 mm/s linear and 0.3 mrad/s angular.
    assert np.linalg.norm(linear - twist[:3]) < 0.001
    assert np.linalg.norm(angular - twist[3:]) < 0.005
    # The joint state is consistent with the motion: J(q)·q̇ ≈ the commanded twist.
    assert after.joint_positions is not None and after.joint_velocities is not None
    achieved = panda.model.jacobian(after.joint_positions) @ after.joint_velocities
    assert achieved == pytest.approx(twist, abs=0.01)


def test_joint_state_is_reported_within_limits(panda: PyBulletPanda) -> None:
    state = panda.state()
    assert state.joint_positions is not None and state.joint_positions.shape == (7,)
    assert state.joint_velocities is not None and state.joint_velocities.shape == (7,)
    assert np.all(state.joint_positions >= panda.model.lower)
    assert np.all(state.joint_positions <= panda.model.upper)
    assert np.allclose(state.joint_velocities, 0.0)


def test_joint_speed_limits_bound_the_arm() -> None:
    limits = SafetyLimits(max_angular_speed_radps=10.0)
    with make_robot(
        "pybullet", start_pose=START, limits=limits, joint_speed_limits_radps=[0.2] * 7
    ) as robot:
        robot.reset()
        for _ in range(50):
            robot.command([0, 0, 0, 0, 0, 8.0], DT)
        state = robot.state()
    assert state.joint_velocities is not None
    assert np.abs(state.joint_velocities).max() <= 0.2 + 0.01


def test_unreachable_reset_is_a_clear_error() -> None:
    wide = SafetyLimits(workspace_min=(-2, -2, -2), workspace_max=(2, 2, 2))
    with (
        make_robot("pybullet", limits=wide) as robot,
        pytest.raises(RobotError, match="cannot reach"),
    ):
        robot.reset(Pose([1.5, 0.0, 0.4]))


def test_two_arms_in_one_process_are_independent() -> None:
    with (
        make_robot("pybullet", start_pose=START) as a,
        make_robot("pybullet", start_pose=START) as b,
    ):
        a.reset()
        b.reset()
        for _ in range(100):
            a.command([0.1, 0, 0, 0, 0, 0], DT)
        assert a.state().pose.position[0] > b.state().pose.position[0] + 0.005
        assert b.state().pose.distance_to(START)[0] < 1e-3


def test_options_reach_the_backend() -> None:
    robot = make_robot("pybullet", gui=False, damping=0.1, nullspace_gain=0.0)
    assert isinstance(robot, PyBulletPanda)
    assert (robot.gui, robot.damping, robot.nullspace_gain) == (False, 0.1, 0.0)
    assert not robot.connected  # no I/O before connect()


def test_gui_without_a_display_is_refused_not_a_crash(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.setattr(sys, "platform", "linux")
    robot = make_robot("pybullet", gui=True)
    with pytest.raises(BackendUnavailableError, match="needs a display"):
        robot.connect()
    assert not robot.connected

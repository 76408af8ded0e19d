"""One conformance suite for every robot backend (compare gymnasium's env_checker).

Every backend runs under a virtual session clock; each control tick is ``command`` then
``clock.advance(dt)``, as the trial loop does. The ``franka`` backend runs its own adapter code
against the simulated twin of the panda-py session, ``labkit.devices.robot.franka_twin``.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from labkit.clock import VirtualClock
from labkit.devices.robot import (
    CommandError,
    NotConnectedError,
    Pose,
    Robot,
    SafetyLimits,
    UnsafeCommandError,
    make_robot,
)
from labkit.devices.robot.franka_twin import PandaPyTwin
from labkit.errors import DeviceError, SafetyError

BACKENDS = ["sim", "pybullet", "franka"]


def make_backend(kind: str, **options: Any) -> Robot:
    if kind == "franka":  # the adapter's own code, against a twin of panda-py
        options["library"] = PandaPyTwin(options["clock"])
    return make_robot(kind, **options)


DT = 0.001
DT_NS = 1_000_000
START = Pose.from_rpy([0.45, -0.30, 0.40], [1.59, 0.0, 0.04])
LIMITS = SafetyLimits(
    workspace_min=(0.25, -0.70, 0.15),
    workspace_max=(0.70, 0.10, 0.75),
    max_linear_speed_mps=0.2,
    max_angular_speed_radps=0.8,
    watchdog_periods=5,
)


@pytest.fixture(params=BACKENDS)
def rig(request: pytest.FixtureRequest) -> Iterator[tuple[Robot, VirtualClock]]:
    clock = VirtualClock()
    robot = make_backend(request.param, clock=clock, limits=LIMITS, start_pose=START)
    with robot:
        robot.reset(START)
        yield robot, clock


def run(robot: Robot, clock: VirtualClock, velocity: list[float], ticks: int) -> None:
    for _ in range(ticks):
        robot.command(velocity, DT)
        clock.advance(DT_NS)


# Tracking tolerances: the kinematic simulator is exact, the arms track through their joints.
POSITION_TOL_M = 0.01
ANGLE_TOL_RAD = 0.03


def test_is_a_robot(rig: tuple[Robot, VirtualClock]) -> None:
    robot, _ = rig
    assert isinstance(robot, Robot)
    assert robot.limits is LIMITS


@pytest.mark.parametrize("kind", BACKENDS)
def test_connect_and_close_are_idempotent(kind: str) -> None:
    robot = make_backend(kind, clock=VirtualClock(), limits=LIMITS, start_pose=START)
    assert not robot.connected
    with pytest.raises(NotConnectedError, match="connect"):
        robot.state()
    robot.connect()
    robot.connect()
    assert robot.connected
    robot.state()
    robot.close()
    robot.close()
    assert not robot.connected
    with pytest.raises(NotConnectedError):
        robot.command([0, 0, 0, 0, 0, 0], DT)
    with robot:  # a closed robot reconnects
        assert robot.connected
        robot.reset(START)
    assert not robot.connected


@pytest.mark.parametrize("kind", BACKENDS)
def test_context_manager_closes_on_error(kind: str) -> None:
    robot = make_backend(kind, clock=VirtualClock(), limits=LIMITS, start_pose=START)
    with pytest.raises(RuntimeError), robot:
        assert robot.connected
        raise RuntimeError("boom")
    assert not robot.connected


def test_reset_then_state_returns_the_pose(rig: tuple[Robot, VirtualClock]) -> None:
    robot, _ = rig
    target = Pose.from_rpy([0.50, -0.45, 0.35], [1.59, 0.4, 0.0])
    state = robot.reset(target)
    for reported in (state, robot.state()):
        linear, angle = reported.pose.distance_to(target)
        assert linear < POSITION_TOL_M and angle < ANGLE_TOL_RAD
        assert np.allclose(reported.velocity, 0.0)
        assert reported.stopped


def test_reset_outside_the_workspace_is_refused(rig: tuple[Robot, VirtualClock]) -> None:
    robot, _ = rig
    with pytest.raises(SafetyError, match="outside the workspace"):
        robot.reset(Pose([0.45, -0.3, 1.5]))
    with pytest.raises(DeviceError, match="Pose"):
        robot.reset([0.45, -0.3, 0.4])  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "velocity",
    [
        [0.05, 0, 0, 0, 0, 0],
        [0, -0.05, 0, 0, 0, 0],
        [0, 0, 0.05, 0, 0, 0],
        [0.03, 0.03, -0.03, 0, 0, 0],
    ],
)
def test_linear_motion_goes_the_commanded_way(
    rig: tuple[Robot, VirtualClock], velocity: list[float]
) -> None:
    robot, clock = rig
    before = robot.state().pose
    run(robot, clock, velocity, 200)
    after = robot.state()
    moved = after.pose.position - before.position
    expected = np.array(velocity[:3]) * 0.2
    assert np.linalg.norm(moved - expected) < 0.2 * np.linalg.norm(expected)
    assert after.pose.distance_to(before)[1] < ANGLE_TOL_RAD  # orientation held
    assert np.allclose(after.velocity, velocity)


def test_angular_motion_turns_about_the_commanded_axis(
    rig: tuple[Robot, VirtualClock],
) -> None:
    robot, clock = rig
    before = robot.state().pose
    run(robot, clock, [0, 0, 0, 0, 0, 0.3], 300)  # 0.09 rad about base z
    after = robot.state().pose
    relative = after._rotation() * before._rotation().inv()
    rotvec = relative.as_rotvec()
    assert rotvec == pytest.approx([0, 0, 0.09], abs=0.01)
    assert np.linalg.norm(after.position - before.position) < POSITION_TOL_M


def test_state_time_advances_by_dt(rig: tuple[Robot, VirtualClock]) -> None:
    robot, clock = rig
    t0 = robot.state().time_ns
    run(robot, clock, [0.01, 0, 0, 0, 0, 0], 7)
    assert robot.state().time_ns - t0 == 7 * DT_NS


def test_speed_limit_is_enforced(rig: tuple[Robot, VirtualClock]) -> None:
    robot, clock = rig
    before = robot.state().pose
    run(robot, clock, [0, -1.0, 0, 0, 0, 5.0], 100)
    state = robot.state()
    assert np.linalg.norm(state.velocity[:3]) == pytest.approx(LIMITS.max_linear_speed_mps)
    assert np.linalg.norm(state.velocity[3:]) == pytest.approx(LIMITS.max_angular_speed_radps)
    assert state.velocity[1] < 0  # direction kept
    travelled = np.linalg.norm(state.pose.position - before.position)
    assert travelled <= LIMITS.max_linear_speed_mps * 0.1 * 1.1
    events = robot.pop_events()
    assert [e.kind for e in events] == ["speed_clip"]  # one event for the whole episode
    assert "limit 0.2" in events[0].detail
    assert robot.pop_events() == []


def test_workspace_is_enforced(rig: tuple[Robot, VirtualClock]) -> None:
    robot, clock = rig
    top = LIMITS.workspace_max[2]
    robot.reset(Pose.from_rpy([0.45, -0.30, top - 0.01], [1.59, 0.0, 0.04]))
    run(robot, clock, [0, 0, 0.2, 0, 0, 0], 300)  # would rise 0.06 m; 0.01 m is allowed
    state = robot.state()
    assert state.pose.position[2] <= top + 0.003
    assert state.pose.position[2] > top - 0.005
    events = robot.pop_events()
    assert [e.kind for e in events] == ["workspace_clip"]
    assert "along z" in events[0].detail
    # Moving away from the wall is not limited.
    run(robot, clock, [0, 0, -0.05, 0, 0, 0], 100)
    assert robot.state().velocity[2] == pytest.approx(-0.05)
    assert robot.pop_events() == []


def test_watchdog_stops_after_missed_periods(rig: tuple[Robot, VirtualClock]) -> None:
    robot, clock = rig
    run(robot, clock, [0.05, 0, 0, 0, 0, 0], 50)
    assert not robot.state().stopped
    clock.advance(LIMITS.watchdog_periods * DT_NS - DT_NS)  # silent, but within the timeout
    assert not robot.state().stopped
    clock.advance(2 * DT_NS)
    state = robot.state()
    assert state.stopped
    assert np.allclose(state.velocity, 0.0)
    if state.joint_velocities is not None:
        assert np.allclose(state.joint_velocities, 0.0, atol=1e-3)
    events = robot.pop_events()
    assert [e.kind for e in events] == ["watchdog_stop"]
    assert "5 periods of 1.000 ms" in events[0].detail
    # Time passing while stopped does not move the robot.
    held = robot.state().pose
    clock.advance(100 * DT_NS)
    assert robot.state().pose.distance_to(held)[0] < 1e-4
    # The next command moves it again.
    run(robot, clock, [0.05, 0, 0, 0, 0, 0], 5)
    assert not robot.state().stopped


def test_check_watchdog_with_an_explicit_time(rig: tuple[Robot, VirtualClock]) -> None:
    robot, clock = rig
    run(robot, clock, [0.05, 0, 0, 0, 0, 0], 3)
    assert robot.check_watchdog(clock.now_ns()) is False
    assert robot.check_watchdog(clock.now_ns() + 10 * DT_NS) is True
    assert robot.state().stopped
    assert robot.check_watchdog(clock.now_ns() + 20 * DT_NS) is False  # fires once


def test_stop_zeroes_the_velocity(rig: tuple[Robot, VirtualClock]) -> None:
    robot, clock = rig
    run(robot, clock, [0, 0, 0.05, 0, 0, 0.2], 20)
    robot.stop()
    state = robot.state()
    assert state.stopped and np.allclose(state.velocity, 0.0)
    clock.advance(50 * DT_NS)
    assert robot.state().pose.distance_to(state.pose)[0] < 1e-4
    assert [e.kind for e in robot.pop_events()] == ["stop"]


@pytest.mark.parametrize(
    ("velocity", "dt", "error"),
    [
        ([0.1, 0, 0], DT, CommandError),
        ([[0.1, 0, 0, 0, 0, 0]], DT, CommandError),
        ("fast", DT, CommandError),
        ([0.1, 0, 0, 0, 0, 0], 0.0, CommandError),
        ([0.1, 0, 0, 0, 0, 0], -DT, CommandError),
        ([0.1, 0, 0, 0, 0, 0], math.nan, CommandError),
        ([math.nan, 0, 0, 0, 0, 0], DT, UnsafeCommandError),
        ([0, 0, 0, 0, 0, math.inf], DT, UnsafeCommandError),
    ],
)
def test_bad_commands_are_refused_and_stop_the_robot(
    rig: tuple[Robot, VirtualClock], velocity: object, dt: float, error: type[Exception]
) -> None:
    robot, clock = rig
    run(robot, clock, [0.05, 0, 0, 0, 0, 0], 10)
    with pytest.raises(error) as caught:
        robot.command(velocity, dt)
    assert isinstance(caught.value, DeviceError)
    assert "the robot was stopped" in str(caught.value)
    state = robot.state()
    assert state.stopped and np.allclose(state.velocity, 0.0)
    assert [e.kind for e in robot.pop_events()] == ["invalid_command"]

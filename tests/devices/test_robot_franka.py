"""The Franka adapter: what it needs, what it sends, and its watchdog thread.

The adapter's code runs against ``PandaPyTwin``, a twin of panda-py at the hardware boundary.
"""

from __future__ import annotations

import sys
import time

import numpy as np
import pytest

from labkit.clock import VirtualClock, WallClock
from labkit.devices.robot import (
    BackendUnavailableError,
    Pose,
    RobotError,
    SafetyLimits,
    make_robot,
)
from labkit.devices.robot.franka import FrankaRobot, twist_to_joint_velocity
from labkit.devices.robot.franka_twin import PandaPyTwin

START = Pose.from_rpy([0.45, -0.30, 0.40], [1.59, 0.0, 0.04])


def test_without_panda_py_connect_says_how_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "panda_py", None)  # makes `import panda_py` fail
    robot = make_robot("franka")  # constructing needs nothing: no I/O in __init__
    with pytest.raises(BackendUnavailableError, match=r"pip install 'labkit\[franka\]'"):
        robot.connect()
    assert not robot.connected


def test_without_a_robot_connect_says_what_to_check() -> None:
    clock = VirtualClock()
    robot = make_robot(
        "franka", hostname="172.16.0.9", library=PandaPyTwin(clock, reachable=False), clock=clock
    )
    with pytest.raises(BackendUnavailableError, match=r"172\.16\.0\.9.*FCI is activated"):
        robot.connect()
    assert not robot.connected


def test_commands_reach_the_controller_as_converted_joint_velocities() -> None:
    clock = VirtualClock()
    twin = PandaPyTwin(clock)
    with make_robot("franka", library=twin, clock=clock, start_pose=START) as robot:
        robot.reset()
        panda = twin.sessions[-1]
        state = panda.get_state()
        twist = [0.05, -0.02, 0.0, 0.0, 0.0, 0.1]
        robot.command(twist, 0.001)
        sent = panda._controller.get_qd()
        J = panda.get_model().zero_jacobian(twin.libfranka.Frame.kEndEffector, state)
        q_rest = np.asarray(panda.get_state().q)  # the rest posture is the reset posture
        assert sent == pytest.approx(twist_to_joint_velocity(J, twist, state.q, q_rest=q_rest))
        robot.stop()
        assert np.all(panda._controller.get_qd() == 0.0)
    assert panda._controller is None  # close() stopped the controller


def test_reset_moves_with_the_controller_stopped() -> None:
    clock = VirtualClock()
    twin = PandaPyTwin(clock)
    target = Pose.from_rpy([0.50, -0.45, 0.35], [1.59, 0.4, 0.0])
    with make_robot("franka", library=twin, clock=clock) as robot:
        state = robot.reset(target)  # the twin refuses move_to_pose while a controller runs
        assert state.pose.distance_to(target)[0] < 1e-3
        assert twin.sessions[-1]._controller is not None  # restarted for velocity commands


def test_watchdog_thread_stops_a_dead_control_loop() -> None:
    """On a wall clock the adapter's own thread zeroes the velocity when commands stop."""
    clock = WallClock()
    twin = PandaPyTwin(clock)
    limits = SafetyLimits(watchdog_periods=10)
    robot = make_robot("franka", library=twin, clock=clock, limits=limits, start_pose=START)
    assert isinstance(robot, FrankaRobot)
    with robot:
        robot.reset()
        panda = twin.sessions[-1]
        robot.command([0.02, 0, 0, 0, 0, 0], 0.002)  # then the loop "dies": 20 ms timeout
        deadline = time.monotonic() + 60  # generous: a hang fails, a loaded machine does not
        while np.any(panda._controller.get_qd() != 0.0) and time.monotonic() < deadline:
            time.sleep(0.005)
        assert np.all(panda._controller.get_qd() == 0.0)
        events = robot.pop_events()  # recorded by the thread, read by the caller
        assert [e.kind for e in events] == ["watchdog_stop"]
        assert robot.state().stopped
    assert robot._thread is None


def test_an_error_on_the_watchdog_thread_reaches_the_caller() -> None:
    clock = WallClock()
    robot = make_robot("franka", library=PandaPyTwin(clock), clock=clock, start_pose=START)
    assert isinstance(robot, FrankaRobot)

    def broken(now_ns: int | None = None) -> bool:
        raise OSError("lost the robot's network")

    with robot:
        robot.check_watchdog = broken  # type: ignore[method-assign]
        deadline = time.monotonic() + 60
        while robot._thread_error is None and time.monotonic() < deadline:
            time.sleep(0.005)
        with pytest.raises(RobotError, match=r"watchdog thread failed.*lost the robot's network"):
            robot.state()


def test_no_thread_on_a_virtual_clock() -> None:
    clock = VirtualClock()
    with make_robot("franka", library=PandaPyTwin(clock), clock=clock) as robot:
        assert isinstance(robot, FrankaRobot)
        assert robot._thread is None  # the virtual clock only moves when told: checks are inline

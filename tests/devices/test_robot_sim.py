"""The kinematic simulator, poses, the safety stage and the factory."""

from __future__ import annotations

import importlib.util
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from labkit.clock import VirtualClock
from labkit.devices.robot import (
    DEFAULT_START_POSE,
    BackendUnavailableError,
    CommandError,
    KinematicRobot,
    Pose,
    PyBulletPanda,
    RobotError,
    SafetyLimits,
    SafetyStage,
    make_robot,
    robot_class,
    robot_kinds,
)
from labkit.devices.robot.pose import quat_from_rotvec, quat_to_rotvec
from labkit.errors import DeviceError

finite = st.floats(-3.0, 3.0, allow_nan=False)
rotvecs = st.tuples(finite, finite, finite).filter(lambda r: np.linalg.norm(r) < math.pi - 1e-3)


# --- the kinematic simulator ------------------------------------------------------------------


def trajectory(seed: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    with KinematicRobot(clock=VirtualClock()) as robot:
        robot.reset()
        out = []
        for _ in range(500):
            robot.command(rng.normal(0, 0.2, 6), 0.001)
            out.append(robot.state().pose.as_vector())
    return out


def test_sim_is_deterministic() -> None:
    assert np.array_equal(trajectory(4), trajectory(4))
    assert not np.array_equal(trajectory(4), trajectory(5))


def test_sim_composes_rotations_exactly() -> None:
    """A constant base-frame ω for 1 s is the rotation exp(ω)·R0, whatever R0 is."""
    start = Pose.from_rpy([0.45, -0.3, 0.4], [1.59, 0.766, 0.058])
    omega = np.array([0.3, -0.5, 0.4])
    with KinematicRobot() as robot:
        robot.reset(start)
        for _ in range(1000):
            robot.command([0, 0, 0, *omega], 0.001)
        end = robot.state().pose
    expected = Rotation.from_rotvec(omega) * start._rotation()
    assert (end._rotation() * expected.inv()).magnitude() < 1e-9
    assert end.position == pytest.approx(start.position)


def test_sim_state_time_starts_at_the_clock() -> None:
    clock = VirtualClock()
    with KinematicRobot(clock=clock) as robot:
        assert robot.state().time_ns == clock.now_ns()
    with KinematicRobot() as robot:
        assert robot.state().time_ns == 0


# --- poses --------------------------------------------------------------------------------------


@settings(max_examples=200, deadline=None)
@given(rotvecs)
def test_float_quaternion_helpers_agree_with_scipy(rotvec: tuple[float, float, float]) -> None:
    quat = quat_from_rotvec(*rotvec)
    assert np.array(quat) == pytest.approx(Rotation.from_rotvec(rotvec).as_quat(), abs=1e-12)
    assert np.array(quat_to_rotvec(quat)) == pytest.approx(rotvec, abs=1e-9)


@settings(max_examples=100, deadline=None)
@given(st.tuples(finite, finite, finite), rotvecs)
def test_pose_representations_round_trip(
    position: tuple[float, float, float], rotvec: tuple[float, float, float]
) -> None:
    pose = Pose(np.array(position), np.array(rotvec))
    for again in (
        Pose.from_rpy(position, pose.to_rpy()),
        Pose.from_quaternion(position, pose.to_quaternion()),
        Pose.from_matrix(pose.to_matrix()),
        Pose.from_vector(pose.as_vector()),
    ):
        assert again.distance_to(pose) == pytest.approx((0.0, 0.0), abs=1e-7)


def test_default_start_pose_is_its_documented_rpy() -> None:
    documented = Pose.from_rpy([0.45, -0.25, 0.40], [1.59, 0.0, 0.04])
    assert DEFAULT_START_POSE.distance_to(documented) == pytest.approx((0, 0), abs=1e-12)


def test_pose_is_frozen_validated_and_hashable() -> None:
    pose = Pose([0.45, -0.485, 0.65], [0.1, 0.2, 0.3])
    with pytest.raises(AttributeError):
        pose.position = np.zeros(3)  # type: ignore[misc]
    with pytest.raises(ValueError, match="read-only"):
        pose.position[0] = 1.0
    assert pose == Pose([0.45, -0.485, 0.65], [0.1, 0.2, 0.3])
    assert len({pose, Pose([0.45, -0.485, 0.65], [0.1, 0.2, 0.3])}) == 1
    for bad in ([0, 0], [0, 0, math.nan], "abc"):
        with pytest.raises(DeviceError):
            Pose(bad)  # type: ignore[arg-type]
    with pytest.raises(DeviceError, match="quaternion"):
        Pose.from_quaternion([0, 0, 0], [0, 0, 0, 0])


# --- the safety stage ---------------------------------------------------------------------------


def test_limits_validate_and_load_from_a_protocol_mapping() -> None:
    limits = SafetyLimits.from_mapping({"max_linear_speed_mps": 0.1, "watchdog_periods": 3})
    assert (limits.max_linear_speed_mps, limits.watchdog_periods) == (0.1, 3)
    with pytest.raises(CommandError, match=r"unknown safety limit\(s\) \['max_speed'\]"):
        SafetyLimits.from_mapping({"max_speed": 0.1})
    for bad in (
        {"max_linear_speed_mps": 0.0},
        {"max_angular_speed_radps": math.inf},
        {"watchdog_periods": 0},
        {"watchdog_periods": 2.5},
        {"workspace_min": (0, 0), "workspace_max": (1, 1)},
    ):
        with pytest.raises(CommandError):
            SafetyLimits(**bad)  # type: ignore[arg-type]


def test_default_workspace_holds_the_papers_goals() -> None:
    lo, hi = SafetyLimits().workspace_min, SafetyLimits().workspace_max
    for x, y, z in [(0.45, -0.485, 0.65), (0.45, -0.485, 0.222), (0.45, -0.65, 0.62),
                    (0.45, -0.65, 0.19)]:  # fmt: skip
        assert all(lo[i] + 0.05 < c < hi[i] - 0.05 for i, c in enumerate((x, y, z)))


def test_outside_the_box_only_motion_back_in_is_allowed() -> None:
    stage = SafetyStage(SafetyLimits(workspace_min=(0, 0, 0), workspace_max=(1, 1, 1)))
    outside = (1.2, 0.5, 0.5)
    assert stage.filter(outside, (0.1, 0.0, 0.0, 0, 0, 0), 0.001, 0)[0] == 0.0
    assert stage.filter(outside, (-0.1, 0.0, 0.0, 0, 0, 0), 0.001, 0)[0] == -0.1


def test_a_long_clip_is_one_event_and_every_tick_is_counted() -> None:
    stage = SafetyStage(SafetyLimits(max_linear_speed_mps=0.1), max_events=3)
    for t in range(5):
        stage.filter((0.45, -0.3, 0.4), (1.0, 0, 0, 0, 0, 0), 0.001, t)
    assert stage.counts["speed_clip"] == 5
    assert [(e.kind, e.time_ns) for e in stage.pop_events()] == [("speed_clip", 0)]
    for t in range(5, 15):  # t = 5 continues the episode; 7, 9, 11, 13 begin 4 new ones
        speed = 1.0 if t % 2 else 0.01
        stage.filter((0.45, -0.3, 0.4), (speed, 0, 0, 0, 0, 0), 0.001, t)
    assert [e.time_ns for e in stage.pop_events()] == [9, 11, 13]  # the oldest was dropped
    assert stage.counts["dropped_events"] == 1


def test_the_watchdog_timeout_follows_the_commanded_period() -> None:
    # The stage keeps the timeout for the current period; a new dt must move it.
    stage = SafetyStage(SafetyLimits(watchdog_periods=10))
    assert stage.watchdog_timeout_ns is None and not stage.watchdog_expired(10**12)
    stage.note_command(0, 0.001)
    assert stage.watchdog_timeout_ns == 10_000_000
    assert not stage.watchdog_expired(10_000_000) and stage.watchdog_expired(10_000_001)
    stage.note_command(0, 0.004)
    assert stage.watchdog_timeout_ns == 40_000_000
    assert not stage.watchdog_expired(40_000_000) and stage.watchdog_expired(40_000_001)
    stage.limits = SafetyLimits(watchdog_periods=3)  # new limits count from the next command
    stage.note_command(0, 0.004)
    assert stage.watchdog_timeout_ns == 12_000_000
    stage.disarm()
    assert stage.watchdog_timeout_ns is None and not stage.watchdog_expired(10**12)


def test_the_reported_orientation_follows_every_rotation() -> None:
    # The twin converts its orientation only when it changed: a state read between turns
    # must still see each turn, and a state held from before must keep its value.
    clock = VirtualClock()
    with KinematicRobot(clock=clock) as robot:
        robot.reset(Pose([0.45, -0.3, 0.4]))
        before = robot.state()
        robot.command([0, 0, 0, 0, 0, 0.5], 0.1)
        turned = robot.state()
        robot.command([0.01, 0, 0, 0, 0, 0], 0.1)  # moves, does not turn
        moved = robot.state()
    assert before.pose.orientation.tolist() == [0.0, 0.0, 0.0]
    assert turned.pose.orientation.tolist() == pytest.approx([0.0, 0.0, 0.05])
    assert moved.pose.orientation.tolist() == turned.pose.orientation.tolist()
    assert not moved.pose.orientation.flags.writeable


# --- the factory --------------------------------------------------------------------------------


def test_factory_knows_the_kinds_and_rejects_others() -> None:
    # The built-ins are entry points of labkit itself (labkit.robots); the default comes first.
    kinds = robot_kinds()
    assert kinds[0] == "sim" and {"pybullet", "franka"} <= set(kinds)
    assert robot_class("pybullet") is PyBulletPanda
    assert isinstance(make_robot(), KinematicRobot)
    with pytest.raises(RobotError, match="unknown robot kind 'ur5'"):
        make_robot("ur5")
    with pytest.raises(RobotError, match=r"unknown option\(s\) \['speed'\].*accepts"):
        make_robot("sim", speed=1.0)


def test_factory_names_a_missing_package(monkeypatch: pytest.MonkeyPatch) -> None:
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "pybullet" else real(name)
    )
    with pytest.raises(BackendUnavailableError, match="pip install pybullet"):
        make_robot("pybullet")

"""The Task model: poses ↔ state, commands, goals (static and moving), prompts, end, reset."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.protocol.tasks import rotvec_from_rpy

MULLEN = load_protocol(bundled_protocol("mullen2021"))
PLACING = MULLEN.task("placing")
AVOIDING = MULLEN.task("avoiding")
SORTING = MULLEN.task("sorting")
FORGETTING = MULLEN.task("forgetting")


def test_rpy_convention_is_extrinsic_xyz() -> None:
    rpy = np.array([1.59, 0.766, 0.058])
    expected = (
        Rotation.from_rotvec([0, 0, rpy[2]])
        * Rotation.from_rotvec([0, rpy[1], 0])
        * Rotation.from_rotvec([rpy[0], 0, 0])
    )
    np.testing.assert_allclose(
        Rotation.from_rotvec(rotvec_from_rpy(rpy)).as_matrix(), expected.as_matrix(), atol=1e-12
    )


def test_placing_goals_are_the_original_poses_in_state_units() -> None:
    goal = PLACING.goals[PLACING.true_goal_index]
    assert PLACING.true_goal == "back_bottom_upright" and PLACING.true_goal_index == 5
    np.testing.assert_allclose(goal.target[:3], [0.45, -0.65, 0.19])
    np.testing.assert_allclose(goal.target[3:], rotvec_from_rpy(goal.rpy) * 0.1)
    upright, side = PLACING.goals[0].target, PLACING.goals[2].target
    assert 0.15 < np.linalg.norm(upright - side) < 0.2  # 1.73 rad at 0.1 m/rad


@given(st.lists(st.floats(-1, 1, allow_subnormal=False), min_size=6, max_size=6))
def test_state_and_command_round_trip(values: list[float]) -> None:
    position, rotvec = np.array(values[:3]), np.array(values[3:])
    s = PLACING.state_from_pose(position, rotvec)
    np.testing.assert_allclose(s, np.r_[position, rotvec * 0.1])
    twist = PLACING.command_from_action(s)
    np.testing.assert_allclose(twist, np.r_[position, rotvec], atol=1e-15)  # part / weight
    s3 = SORTING.state_from_pose(position, rotvec)
    np.testing.assert_allclose(SORTING.command_from_action(s3), np.r_[position, 0, 0, 0])


def test_every_protocol_acts_in_m_per_s_and_the_original_robot_at_its_logged_speed() -> None:
    # One unit system: actions are m/s (state units/s), so the assistance's offsets (m) and
    # its cap max_speed (m/s) agree. mullen2021-original states the original robot's cap,
    # the code's action_scale of 0.05 m/s (CALIBRATION.md), not the authors' joystick units.
    original = load_protocol(bundled_protocol("mullen2021-original"))
    assert original.autonomy.max_speed == 0.05
    placing = original.task("placing")
    a = np.array([0.05, -0.025, 0.0125, 0.1, 0.0, -0.1])
    twist = placing.command_from_action(a)
    np.testing.assert_array_equal(twist[:3], a[:3])
    np.testing.assert_allclose(twist[3:], a[3:] / placing.orientation_weight, rtol=1e-15)


def test_static_goals_and_prompt_arrays() -> None:
    goals = SORTING.goals_at(3.0, SORTING.start_state)
    assert goals.shape == (4, 3) and not goals.flags.writeable
    assert SORTING.prompt_ids == ("up_down", "left_right")
    assert SORTING.prompt_array.shape == (2, 2, 3)
    assert PLACING.prompt_array.shape == (3, 2, 6) and "circular" in PLACING.prompt_ids
    assert PLACING.prompt("circular").pattern == "sweep_all"
    np.testing.assert_allclose(SORTING.prior, np.full(4, 0.25))


def test_moving_goals_look_ahead_of_the_robot_along_each_path() -> None:
    s0 = AVOIDING.start_state
    targets = AVOIDING.goals_at(0.0, s0)
    assert targets.shape == (4, 3)
    np.testing.assert_allclose(np.linalg.norm(targets - s0, axis=1), 0.1, atol=0.006)
    # Standing still, the targets stand still; time alone does not move them.
    np.testing.assert_array_equal(AVOIDING.goals_at(30.0, s0), targets)
    # Near the end every path's target is its end point (the common end).
    end = AVOIDING.final_target()
    np.testing.assert_allclose(AVOIDING.goals_at(0.0, end), np.tile(end, (4, 1)), atol=1e-9)
    # Ahead of the robot on the "above" path, the "above" target is higher than "through".
    above, through = AVOIDING.goal_ids.index("above"), AVOIDING.goal_ids.index("through")
    mid = AVOIDING.goals[above].path[1]
    t = AVOIDING.goals_at(0.0, mid)
    assert t[above][2] > t[through][2]


def test_is_done_by_tolerance_or_time_limit() -> None:
    goal = SORTING.final_target()
    assert SORTING.is_done(goal + np.array([0.0, 0.0, 0.019]), 1.0)
    assert not SORTING.is_done(goal + np.array([0.0, 0.0, 0.03]), 1.0)
    assert SORTING.is_done(SORTING.start_state, SORTING.time_limit_s)


def test_forgetting_is_due_half_way_to_the_true_goal() -> None:
    start, goal = FORGETTING.start_state, FORGETTING.final_target()
    assert not FORGETTING.forgetting_due(start + 0.45 * (goal - start), 1.0)
    assert FORGETTING.forgetting_due(start + 0.55 * (goal - start), 1.0)
    assert not SORTING.forgetting_due(goal, 1.0)


def test_protocol_lookups_and_autonomy_kwargs() -> None:
    assert MULLEN.task_ids == ("placing", "avoiding", "sorting", "forgetting")
    assert [c.name for c in MULLEN.conditions] == ["GUI", "AR", "Haptic", "AR+Haptic"]
    assert MULLEN.condition("ar_haptic").channels == ("ar", "haptic")
    assert not MULLEN.condition("ar").has("gui")
    kwargs = MULLEN.autonomy.shared_autonomy_kwargs()
    assert kwargs["alpha"] == 0.4 and kwargs["beta"] == 0.1 and kwargs["horizon"] == 1.0
    assert MULLEN.counterbalancing.scheme == "williams"
    assert MULLEN.familiarisation_max_s == 300
    assert MULLEN.analysis.correction == "holm"
    assert 30 <= MULLEN.feedback.ar_frame_rate_hz <= 60 and MULLEN.distractor.frame_rate_hz == 60

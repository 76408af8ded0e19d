"""The Panda model, the resolved-rate conversion and the Franka adapter's pure functions."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pybullet
import pytest

from labkit.clock import VirtualClock
from labkit.devices.robot.franka import (
    jacobian_from_franka,
    pose_from_franka,
    twist_to_joint_velocity,
)
from labkit.devices.robot.franka_twin import PandaPyTwin
from labkit.devices.robot.kinematics import PANDA_READY_Q_RAD, resolved_rate
from labkit.devices.robot.panda_model import PandaModel
from labkit.devices.robot.pose import Pose


@pytest.fixture(scope="module")
def model() -> Iterator[PandaModel]:
    client = pybullet.connect(pybullet.DIRECT)
    yield PandaModel(client)
    pybullet.disconnect(physicsClientId=client)


# panda-python 1.1.1: T = panda_py.fk(q) (libfranka's end-effector frame of the Franka Hand).
PANDA_PY_FK = [
    (
        [0.742, 1.456, 1.636, -2.434, -1.186, 3.328, -2.936],
        [-0.407744, 0.366037, 0.479955],
        [[-0.123965, -0.0542, -0.990805], [0.313258, -0.949583, 0.012752],
         [-0.941543, -0.308796, 0.134693]],
    ),
    (
        [1.906, 1.089, -0.19, -2.19, -1.315, 0.909, -0.326],
        [0.170029, 0.354511, 0.122677],
        [[0.309223, 0.688993, 0.655492], [-0.926079, 0.374892, 0.042819],
         [-0.216237, -0.620278, 0.753988]],
    ),
    (
        [0.027, 0.196, 2.94, -0.651, 0.725, 3.779, -1.689],
        [-0.008604, 0.167736, 1.203265],
        [[-0.406209, 0.906401, 0.115893], [-0.808576, -0.41562, 0.416491],
         [0.425675, 0.075474, 0.901723]],
    ),
]  # fmt: skip


@pytest.mark.parametrize(("q", "position", "rotation"), PANDA_PY_FK)
def test_model_end_effector_is_panda_py_end_effector(
    model: PandaModel, q: list[float], position: list[float], rotation: list[list[float]]
) -> None:
    pose = model.forward(q)
    assert pose.position == pytest.approx(position, abs=1e-5)
    assert pose.to_matrix()[:3, :3] == pytest.approx(np.array(rotation), abs=1e-4)


def configurations(n: int, seed: int = 3) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    lower, upper = -np.ones(7) * 0.6, np.ones(7) * 0.6
    return [PANDA_READY_Q_RAD + rng.uniform(lower, upper) for _ in range(n)]


@pytest.mark.parametrize("q", configurations(3))
def test_jacobian_matches_finite_differences_of_forward_kinematics(
    model: PandaModel, q: np.ndarray
) -> None:
    J = model.jacobian(q)
    eps = 1e-4  # pybullet's link poses are single precision: central differences, not tiny eps
    for i in range(7):
        step = eps * np.eye(7)[i]
        ahead, behind = model.forward(q + step), model.forward(q - step)
        linear = (ahead.position - behind.position) / (2 * eps)
        angular = (ahead._rotation() * behind._rotation().inv()).as_rotvec() / (2 * eps)
        assert J[:3, i] == pytest.approx(linear, abs=2e-3)
        assert J[3:, i] == pytest.approx(angular, abs=5e-3)


def test_nullspace_motion_leaves_the_end_effector_alone(model: PandaModel) -> None:
    q = configurations(1, seed=5)[0]
    J = model.jacobian(q)
    v = np.array([0.05, -0.02, 0.03, 0.0, 0.1, -0.1])
    plain = resolved_rate(J, v, damping=1e-4)
    pulled = resolved_rate(J, v, damping=1e-4, q=q, q_rest=PANDA_READY_Q_RAD, nullspace_gain=2)
    assert not np.allclose(plain, pulled)
    assert J @ pulled == pytest.approx(J @ plain, abs=1e-6)
    assert J @ plain == pytest.approx(v, abs=1e-5)


def franka_layout(J: np.ndarray) -> list[float]:
    """A (6, 7) Jacobian as libfranka's Model.zero_jacobian returns it: column-major (42,)."""
    return J.T.reshape(-1).tolist()


@pytest.mark.parametrize("q", configurations(3, seed=11))
@pytest.mark.parametrize(
    "twist",
    [
        [0.1, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, -0.08, 0.05, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.5],
        [0.03, 0.03, -0.03, 0.2, -0.2, 0.1],
    ],
)
def test_adapter_joint_velocities_realise_the_twist_on_the_panda(
    model: PandaModel, q: np.ndarray, twist: list[float]
) -> None:
    J = model.jacobian(q)
    qd = twist_to_joint_velocity(franka_layout(J), twist, q, damping=0.02)
    # Same conversion as the pybullet backend (one implementation):
    expected = resolved_rate(
        J, twist, damping=0.02, joint_speed_limits=np.ones(7), q=q,
        q_rest=PANDA_READY_Q_RAD, nullspace_gain=1.0,
    )  # fmt: skip
    assert qd == pytest.approx(expected)
    # J·q̇ ≈ twist with the pybullet Jacobian (damping costs < 2% here)...
    achieved = J @ qd
    assert np.linalg.norm(achieved - twist) < 0.02 * np.linalg.norm(twist)
    # ...and moving the joints by q̇·dt moves the end effector by twist·dt (frames, units).
    dt = 0.002
    before, after = model.forward(q), model.forward(q + qd * dt)
    moved = (after.position - before.position) / dt
    turned = (after._rotation() * before._rotation().inv()).as_rotvec() / dt
    assert moved == pytest.approx(twist[:3], abs=0.003)
    assert turned == pytest.approx(twist[3:], abs=0.02)


def test_adapter_caps_joint_speed(model: PandaModel) -> None:
    q = PANDA_READY_Q_RAD
    J = model.jacobian(q)
    fast = [0.0, 0.0, 0.0, 0.0, 0.0, 3.0]  # a wrist spin faster than the cap allows
    qd = twist_to_joint_velocity(franka_layout(J), fast, q, joint_speed_limit_radps=0.5)
    assert np.abs(qd).max() == pytest.approx(0.5)
    slow = twist_to_joint_velocity(franka_layout(J), fast, q, joint_speed_limit_radps=10.0)
    assert qd / np.linalg.norm(qd) == pytest.approx(slow / np.linalg.norm(slow), abs=1e-9)


def test_franka_layouts_round_trip(model: PandaModel) -> None:
    q = configurations(1, seed=2)[0]
    J = model.jacobian(q)
    assert jacobian_from_franka(franka_layout(J)) == pytest.approx(J)
    pose = model.forward(q)
    o_t_ee = pose.to_matrix().T.reshape(-1)  # libfranka's O_T_EE is column-major
    assert pose_from_franka(o_t_ee).distance_to(pose) == pytest.approx((0.0, 0.0), abs=1e-9)
    with pytest.raises(Exception, match="42 entries"):
        jacobian_from_franka([0.0] * 36)
    with pytest.raises(Exception, match="16 entries"):
        pose_from_franka([0.0] * 12)


def test_twin_reports_libfranka_layouts(model: PandaModel) -> None:
    clock = VirtualClock()
    twin = PandaPyTwin(clock)
    panda = twin.Panda("172.16.0.2")
    state = panda.get_state()
    assert len(state.O_T_EE) == 16 and len(state.q) == 7
    pose = pose_from_franka(state.O_T_EE)
    assert pose.distance_to(model.forward(state.q)) == pytest.approx((0.0, 0.0), abs=1e-6)
    reported = jacobian_from_franka(
        panda.get_model().zero_jacobian(twin.libfranka.Frame.kEndEffector, state)
    )
    assert reported == pytest.approx(model.jacobian(state.q))
    # It holds a joint velocity and moves in clock time.
    controller = twin.controllers.IntegratedVelocity()
    panda.start_controller(controller)
    controller.set_control([0.1, 0, 0, 0, 0, 0, 0])
    clock.advance(500_000_000)
    assert panda.get_state().q[0] == pytest.approx(state.q[0] + 0.05)
    with pytest.raises(RuntimeError, match="stop the running controller"):
        panda.move_to_pose(pose.position, pose.to_quaternion())
    panda.close()


def test_reset_pose_round_trips_through_ik(model: PandaModel) -> None:
    goal = Pose.from_rpy([0.45, -0.485, 0.65], [1.59, 0.766, 0.058])  # the paper's front-top
    q = model.solve_ik(goal)
    assert model.forward(q).distance_to(goal)[0] < 1e-3
    assert np.all(q >= model.lower) and np.all(q <= model.upper)

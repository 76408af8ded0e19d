"""The Franka Panda's kinematics from ``pybullet_data/franka_panda/panda.urdf``.

:class:`PandaModel` loads the URDF into a pybullet client and answers the kinematic questions
the backends ask: forward kinematics of the end effector, its geometric Jacobian, inverse
kinematics to a pose. The end effector is the URDF's ``panda_grasptarget`` link, 0.105 m past
the flange along its z axis, moved back by ``EE_OFFSET_M`` (2 mm) so that the model's end
effector is panda-py's (``panda_py.fk``, libfranka's end-effector frame for the Franka Hand):
over random configurations the two agree to 1e-7 m and 1e-4 in the rotation matrix (checked
against panda-python 1.1.1; reference values are in the tests). A pose therefore means the
same on the simulated and the real arm.

pybullet is imported lazily (see :func:`import_pybullet`), so this module imports without it.
"""

from __future__ import annotations

import importlib
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.devices.robot.errors import BackendUnavailableError, RobotError
from labkit.devices.robot.kinematics import PANDA_READY_Q_RAD
from labkit.devices.robot.pose import Pose

__all__ = ["EE_OFFSET_M", "PandaModel", "import_pybullet"]

_URDF = "franka_panda/panda.urdf"
_ARM_JOINTS = tuple(range(7))
_FINGER_JOINTS = (9, 10)
_EE_LINK = 11  # panda_grasptarget; its inertial frame is its link frame
#: The end effector in the ``panda_grasptarget`` frame, metres.
EE_OFFSET_M = (0.0, 0.0, -0.002)
#: Largest IK residual accepted by :meth:`PandaModel.solve_ik`, metres / radians.
IK_POSITION_TOL_M = 1e-3
IK_ANGLE_TOL_RAD = 1e-2


def import_pybullet() -> tuple[Any, Any]:
    """``(pybullet, pybullet_data)``; :class:`BackendUnavailableError` when not installed."""
    try:
        return importlib.import_module("pybullet"), importlib.import_module("pybullet_data")
    except ImportError as error:
        raise BackendUnavailableError(
            f"the Panda model needs pybullet ({error}); install it with `pip install pybullet`"
        ) from None


class PandaModel:
    """The Panda URDF loaded into one pybullet client.

    Parameters
    ----------
    client : int
        A pybullet physics client id (``pybullet.connect(...)``).
    finger_opening_m : float
        Each finger's opening, metres (fingers are not driven).
    """

    def __init__(self, client: int, finger_opening_m: float = 0.02) -> None:
        self.p, data = import_pybullet()
        self.client = client
        self.p.setAdditionalSearchPath(data.getDataPath(), physicsClientId=client)
        self.body = self.p.loadURDF(_URDF, useFixedBase=True, physicsClientId=client)
        info = [self.p.getJointInfo(self.body, j, physicsClientId=client) for j in _ARM_JOINTS]
        self.lower = np.array([i[8] for i in info])
        self.upper = np.array([i[9] for i in info])
        self.max_force = np.array([i[10] for i in info])
        self.max_speed = np.array([i[11] for i in info])
        self.finger_opening_m = finger_opening_m
        self.set_joints(PANDA_READY_Q_RAD)

    # --- joint state --------------------------------------------------------------------------

    def set_joints(self, q: ArrayLike, qd: ArrayLike | None = None) -> None:
        """Place the arm at ``q`` (rad) with joint velocities ``qd`` (rad/s, default 0)."""
        q = np.asarray(q, dtype=np.float64)
        qd = np.zeros(7) if qd is None else np.asarray(qd, dtype=np.float64)
        for j in _ARM_JOINTS:
            self.p.resetJointState(
                self.body, j, float(q[j]), float(qd[j]), physicsClientId=self.client
            )
        for j in _FINGER_JOINTS:
            self.p.resetJointState(
                self.body, j, self.finger_opening_m, 0.0, physicsClientId=self.client
            )

    def joints(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Joint positions (rad) and velocities (rad/s) of the arm, each (7,)."""
        states = self.p.getJointStates(self.body, _ARM_JOINTS, physicsClientId=self.client)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    # --- kinematics at the current joint state ------------------------------------------------

    def ee_position_quat(self) -> tuple[tuple[float, float, float], tuple[float, ...]]:
        """End-effector position (m) and quaternion ``(x, y, z, w)`` in the base frame."""
        link = self.p.getLinkState(
            self.body, _EE_LINK, computeForwardKinematics=1, physicsClientId=self.client
        )
        position, _ = self.p.multiplyTransforms(
            link[4], link[5], EE_OFFSET_M, (0.0, 0.0, 0.0, 1.0), physicsClientId=self.client
        )
        return position, link[5]

    def ee_pose(self) -> Pose:
        """End-effector pose in the base frame."""
        position, quat = self.ee_position_quat()
        return Pose.from_quaternion(position, quat)

    def jacobian(self, q: ArrayLike | None = None) -> NDArray[np.float64]:
        """Geometric Jacobian (6, 7) of the end effector, base frame, at ``q`` (default: now).

        Rows 0–2: linear velocity (m/s) per joint rate; rows 3–5: angular velocity (rad/s).
        """
        q_now = self.joints()[0] if q is None else np.asarray(q, dtype=np.float64)
        # pybullet wants every movable joint, fingers included; it returns 9 columns.
        positions = [*q_now.tolist(), self.finger_opening_m, self.finger_opening_m]
        zeros = [0.0] * len(positions)
        linear, angular = self.p.calculateJacobian(
            self.body,
            _EE_LINK,
            list(EE_OFFSET_M),
            positions,
            zeros,
            zeros,
            physicsClientId=self.client,
        )
        return np.vstack([np.asarray(linear)[:, :7], np.asarray(angular)[:, :7]])

    def forward(self, q: ArrayLike) -> Pose:
        """End-effector pose at joint positions ``q``; leaves the arm there, at rest."""
        self.set_joints(q)
        return self.ee_pose()

    def solve_ik(self, pose: Pose, q_seed: ArrayLike | None = None) -> NDArray[np.float64]:
        """Joint positions (rad) that put the end effector at ``pose``.

        pybullet's damped-least-squares IK, restarted from its own answer until the residual
        is below ``IK_POSITION_TOL_M`` / ``IK_ANGLE_TOL_RAD``, with the ready posture as the
        null-space rest pose. Leaves the arm at the solution. Raises :class:`RobotError` for a
        pose the arm cannot reach.
        """
        seed = PANDA_READY_Q_RAD if q_seed is None else np.asarray(q_seed, dtype=np.float64)
        self.set_joints(seed)
        # pybullet solves for the link's frame; the end effector is EE_OFFSET_M inside it.
        rotation = pose.to_matrix()[:3, :3]
        position = (pose.position - rotation @ np.asarray(EE_OFFSET_M)).tolist()
        quat = pose.to_quaternion().tolist()
        ranges = (self.upper - self.lower).tolist()
        linear = angle = float("inf")
        for _ in range(20):
            solution = self.p.calculateInverseKinematics(
                self.body,
                _EE_LINK,
                position,
                quat,
                lowerLimits=self.lower.tolist(),
                upperLimits=self.upper.tolist(),
                jointRanges=ranges,
                restPoses=PANDA_READY_Q_RAD.tolist(),
                maxNumIterations=200,
                residualThreshold=1e-6,
                physicsClientId=self.client,
            )
            q = np.clip(np.asarray(solution[:7]), self.lower, self.upper)
            self.set_joints(q)
            linear, angle = self.ee_pose().distance_to(pose)
            if linear < IK_POSITION_TOL_M and angle < IK_ANGLE_TOL_RAD:
                return q
        raise RobotError(
            f"the Panda cannot reach {pose!r}: inverse kinematics ended {linear * 1000:.1f} mm "
            f"and {np.degrees(angle):.1f}° away; choose a pose inside its reach (about 0.85 m "
            "from the shoulder) with a feasible orientation"
        )

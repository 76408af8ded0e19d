"""The 7-DoF Franka Panda in pybullet, driven by resolved-rate control (kind ``"pybullet"``).

Each command converts the safe end-effector twist into joint velocities by damped least squares
(:func:`~labkit.devices.robot.kinematics.resolved_rate`, with the Jacobian from
``calculateJacobian`` at the current joints and the joints' speed limits), hands them to the
joint velocity motors, and steps the physics (gravity on) for the command's ``dt``. The motors
track with the URDF's torque limits, so the achieved end-effector velocity differs from the
commanded one by a small tracking error, measured in the tests.

Headless (``DIRECT``) by default; ``gui=True`` opens pybullet's window. Each robot has its own
physics client, so several can run in one process.
"""

from __future__ import annotations

import os
import sys
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from labkit.devices.robot.base import RobotBase
from labkit.devices.robot.errors import BackendUnavailableError, NotConnectedError
from labkit.devices.robot.kinematics import PANDA_READY_Q_RAD, resolved_rate
from labkit.devices.robot.panda_model import PandaModel, import_pybullet
from labkit.devices.robot.pose import Pose, RobotState
from labkit.devices.robot.safety import Twist

__all__ = ["PyBulletPanda"]


class PyBulletPanda(RobotBase):
    """A simulated Panda arm (kind ``"pybullet"``).

    Parameters
    ----------
    gui : bool
        Open pybullet's window instead of running headless.
    damping : float
        λ of the damped least squares (see :func:`resolved_rate`).
    joint_speed_limits_radps : array_like, shape (7,), optional
        Joint speed caps; the URDF's (Franka's datasheet) when omitted.
    nullspace_gain : float
        Pull toward the ready posture in the Jacobian's null space, 1/s.
    **base
        ``limits``, ``start_pose``, ``clock`` as for :class:`RobotBase`.
    """

    kind = "pybullet"
    requires = ("pybullet", "pip install pybullet")

    def __init__(
        self,
        *,
        gui: bool = False,
        damping: float = 0.05,
        joint_speed_limits_radps: ArrayLike | None = None,
        nullspace_gain: float = 1.0,
        **base: Any,
    ) -> None:
        super().__init__(**base)
        self.gui = gui
        self.damping = float(damping)
        self.nullspace_gain = float(nullspace_gain)
        self._joint_speed_limits = (
            None if joint_speed_limits_radps is None else np.asarray(joint_speed_limits_radps)
        )
        self._client: int | None = None
        self._model: PandaModel | None = None
        self._q_rest = PANDA_READY_Q_RAD

    @property
    def model(self) -> PandaModel:
        """The Panda model in this robot's physics client (while connected)."""
        if self._model is None:
            raise NotConnectedError("the pybullet Panda is not connected; call connect() first")
        return self._model

    def _open(self) -> None:
        p, _ = import_pybullet()
        self._p = p
        if self.gui and sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
            # pybullet's GUI aborts the whole process without an X display; refuse first.
            raise BackendUnavailableError(
                "gui=True needs a display, and DISPLAY is not set; run on a desktop session "
                "(or with xvfb-run), or use the headless default gui=False"
            )
        client = p.connect(p.GUI if self.gui else p.DIRECT)
        if client < 0:
            raise BackendUnavailableError(
                "pybullet could not open a "
                + ("GUI window (is a display available?)" if self.gui else "DIRECT client")
            )
        self._client = client
        p.setGravity(0, 0, -9.81, physicsClientId=client)
        self._dt = 0.001
        p.setTimeStep(self._dt, physicsClientId=client)
        self._model = PandaModel(client)
        if self._joint_speed_limits is None:
            self._joint_speed_limits = self._model.max_speed
        self._time_ns = self._clock.now_ns() if self._clock is not None else 0
        self._reset(self.start_pose)

    def _shutdown(self) -> None:
        if self._client is not None:
            self._p.disconnect(physicsClientId=self._client)
        self._client, self._model = None, None

    def _reset(self, pose: Pose) -> None:
        model = self.model
        q = model.solve_ik(pose, PANDA_READY_Q_RAD)
        self._q_rest = q  # hold the start posture in the null space
        model.set_joints(q)
        self._motors(np.zeros(7))

    def _motors(self, qd: np.ndarray) -> None:
        # Velocity control of the arm (zero holds the posture: the joint motors brake),
        # position control of the two fingers at the task's opening.
        p, model = self._p, self.model
        p.setJointMotorControlArray(
            model.body,
            list(range(7)),
            p.VELOCITY_CONTROL,
            targetVelocities=qd.tolist(),
            forces=model.max_force.tolist(),
            physicsClientId=self._client,
        )
        p.setJointMotorControlArray(
            model.body,
            [9, 10],
            p.POSITION_CONTROL,
            targetPositions=[model.finger_opening_m] * 2,
            forces=[20.0, 20.0],
            physicsClientId=self._client,
        )

    def _apply(self, twist: Twist, dt: float) -> None:
        model = self.model
        q, _ = model.joints()
        qd = resolved_rate(
            model.jacobian(q),
            twist,
            damping=self.damping,
            joint_speed_limits=self._joint_speed_limits,
            q=q,
            q_rest=self._q_rest,
            nullspace_gain=self.nullspace_gain,
        )
        self._motors(qd)
        if dt != self._dt:
            self._dt = dt
            self._p.setTimeStep(dt, physicsClientId=self._client)
        self._p.stepSimulation(physicsClientId=self._client)
        self._time_ns += round(dt * 1e9)

    def _halt(self) -> None:
        if self._model is None:
            return
        # The simulators do not model braking: the arm stops at once and holds.
        q, _ = self._model.joints()
        self._model.set_joints(q)
        self._motors(np.zeros(7))

    def _position(self) -> tuple[float, float, float]:
        x, y, z = self.model.ee_position_quat()[0]
        return (x, y, z)

    def _robot_time_ns(self) -> int:
        return self._time_ns

    def _read_state(self) -> RobotState:
        q, qd = self.model.joints()
        return RobotState(
            self.model.ee_pose(), self._time_ns, np.array(self._velocity), q, qd, self._stopped
        )

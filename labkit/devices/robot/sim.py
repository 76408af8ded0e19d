"""The kinematic end-effector simulator: the default robot, deterministic and fast.

The end effector follows the commanded twist exactly: each command integrates the position as
``p ← p + v·dt`` and the orientation as a composition of rotations, ``R ← exp([ω·dt]×)·R``
(the angular velocity is in the base frame, so the increment multiplies from the left). That
is what a real arm's resolved-rate controller does, so all backends agree on what a twist
means. Note that the rotation vector reported in the pose is not integrated componentwise: for
an orientation far from the goal's, ``d(rotvec)/dt`` differs from ω (they agree to first order
near the identity and along a fixed axis).

The hot path uses plain Python floats (see :mod:`~labkit.devices.robot.pose`); measure it with
``labkit bench robot``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from labkit.devices.robot.base import RobotBase
from labkit.devices.robot.pose import (
    Pose,
    Quat,
    RobotState,
    quat_from_rotvec,
    quat_to_rotvec,
    turned,
)
from labkit.devices.robot.safety import Twist

__all__ = ["KinematicRobot", "KinematicState"]


@dataclass(frozen=True, slots=True)
class KinematicState:
    """What the kinematic robot integrates: position (m), orientation (unit quaternion, scalar
    last), its own time (ns) and the last safe twist (m/s, rad/s)."""

    position: tuple[float, float, float]
    orientation: Quat
    time_ns: int
    velocity: tuple[float, float, float, float, float, float]


class KinematicRobot(RobotBase):
    """A massless end effector that moves exactly as commanded (kind ``"sim"``).

    Parameters are those of :class:`~labkit.devices.robot.base.RobotBase`.

    Examples
    --------
    >>> with KinematicRobot() as robot:
    ...     start = robot.reset(Pose([0.45, -0.3, 0.4]))
    ...     for _ in range(1000):
    ...         robot.command([0.1, 0, 0, 0, 0, 0], dt=0.001)
    ...     state = robot.state()
    >>> state.pose.position.round(6).tolist()
    [0.55, -0.3, 0.4]
    >>> state.time_ns - start.time_ns
    1000000000
    """

    kind = "sim"

    def _open(self) -> None:
        self._time_ns = self._clock.now_ns() if self._clock is not None else 0
        self._reset(self.start_pose)

    def _shutdown(self) -> None:
        pass

    def _reset(self, pose: Pose) -> None:
        self._p = [float(c) for c in pose.position]
        rx, ry, rz = (float(c) for c in pose.orientation)
        self._q: Quat = quat_from_rotvec(rx, ry, rz)
        self._rotvec_of: Quat | None = None  # the quaternion self._rotvec was computed from
        self._rotvec = np.zeros(3)

    def _apply(self, twist: Twist, dt: float) -> None:
        vx, vy, vz, wx, wy, wz = twist
        p = self._p
        p[0] += vx * dt
        p[1] += vy * dt
        p[2] += vz * dt
        if wx or wy or wz:
            self._q = turned(self._q, wx * dt, wy * dt, wz * dt)
        self._time_ns += round(dt * 1e9)

    @property
    def on_own_time_base(self) -> bool:
        """Whether the robot keeps its own time (advanced by each command's ``dt``) rather than
        reading the session's clock."""
        return self._clock is None

    def kinematic_state(self) -> KinematicState:
        """The integrated state, for a fast path that runs this robot's ticks itself."""
        p = self._p
        vx, vy, vz, wx, wy, wz = self._velocity
        return KinematicState((p[0], p[1], p[2]), self._q, self._time_ns, (vx, vy, vz, wx, wy, wz))

    def restore_kinematics(self, state: KinematicState) -> None:
        """Take the state that commands run elsewhere left (the robot is moving, not stopped).

        The fast path must have integrated as :meth:`_apply` does (:func:`turned` for the
        orientation) and fed the safety stage's watchdog itself.
        """
        self._p = list(state.position)
        if state.orientation != self._q:  # a new orientation (its rotation vector is recomputed)
            self._q = state.orientation
        self._time_ns = state.time_ns
        self._velocity, self._stopped = state.velocity, False

    def _halt(self) -> None:
        pass  # a massless end effector stops at once

    def _position(self) -> tuple[float, float, float]:
        p = self._p
        return (p[0], p[1], p[2])

    def _robot_time_ns(self) -> int:
        return self._time_ns

    def _read_state(self) -> RobotState:
        position = np.array(self._p)
        if self._rotvec_of is not self._q:
            # Most tasks never turn the gripper: convert the orientation once per change (the
            # array is read-only, so the states can share it).
            self._rotvec = np.array(quat_to_rotvec(self._q))
            self._rotvec_of = self._q
        return RobotState(
            Pose.trusted(position, self._rotvec),
            self._time_ns,
            np.array(self._velocity),
            None,
            None,
            self._stopped,
        )

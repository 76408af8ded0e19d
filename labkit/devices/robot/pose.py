"""End-effector poses and robot states, in the robot's base frame.

A :class:`Pose` is a position in metres and an orientation as a rotation vector in radians
(axis × angle, the angle in [0, π]), both expressed in the robot's base frame. Roll-pitch-yaw
angles follow the ROS convention: extrinsic rotations about the fixed x, y, z axes, in that
order (:func:`labkit.protocol.rotation.rotvec_from_rpy`, which gives scipy's
``Rotation.from_euler("xyz", ...)`` bits without importing scipy). Quaternions are
``(x, y, z, w)``, scalar last, as scipy and pybullet order them.

The private ``_quat_*`` helpers work on plain Python floats: the kinematic simulator calls them
at 1 kHz, where one scipy ``Rotation`` round trip would cost more than the whole tick.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy.kernel import compiled
from labkit.errors import DeviceError
from labkit.protocol.rotation import rotvec_from_rpy

if TYPE_CHECKING:
    from scipy.spatial.transform import Rotation

__all__ = ["Pose", "RobotState", "quat_from_rotvec", "quat_to_rotvec", "turned"]


def _scipy_rotation() -> type[Rotation]:
    # scipy.spatial.transform takes ~0.2 s to import; only the conversions need it.
    from scipy.spatial.transform import Rotation

    return Rotation


Quat = tuple[float, float, float, float]


def _vector3(value: ArrayLike, name: str) -> NDArray[np.float64]:
    try:
        array = np.array(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise DeviceError(f"Pose.{name} must be 3 finite numbers, found {value!r}") from None
    if array.shape != (3,) or not np.all(np.isfinite(array)):
        raise DeviceError(
            f"Pose.{name} must be 3 finite numbers, found {np.asarray(value).tolist()!r}"
        )
    array.flags.writeable = False
    return array


@dataclass(frozen=True, slots=True)
class Pose:
    """An end-effector pose in the robot's base frame.

    Attributes
    ----------
    position : ndarray, shape (3,)
        x, y, z in metres.
    orientation : ndarray, shape (3,)
        Rotation vector (axis × angle) in radians.

    Examples
    --------
    >>> pose = Pose.from_rpy([0.45, -0.485, 0.65], [1.59, 0.766, 0.058])
    >>> pose.to_rpy().round(3).tolist()
    [1.59, 0.766, 0.058]
    >>> q = pose.to_quaternion()
    >>> bool(np.allclose(Pose.from_quaternion(pose.position, q).orientation, pose.orientation))
    True
    >>> Pose([0, 0, 0]).orientation.tolist()
    [0.0, 0.0, 0.0]
    """

    position: NDArray[np.float64]
    orientation: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", _vector3(self.position, "position"))
        object.__setattr__(self, "orientation", _vector3(self.orientation, "orientation"))

    @classmethod
    def trusted(cls, position: NDArray[np.float64], orientation: NDArray[np.float64]) -> Pose:
        """A pose from arrays already known to be finite float (3,): skips validation (hot path)."""
        pose = object.__new__(cls)
        position.setflags(write=False)  # half the cost of `.flags.writeable = False`
        orientation.setflags(write=False)
        object.__setattr__(pose, "position", position)
        object.__setattr__(pose, "orientation", orientation)
        return pose

    @classmethod
    def from_rpy(cls, position: ArrayLike, rpy: ArrayLike) -> Pose:
        """A pose from a position (m) and roll, pitch, yaw (rad; extrinsic x-y-z)."""
        return cls(np.asarray(position, dtype=np.float64), rotvec_from_rpy(_vector3(rpy, "rpy")))

    @classmethod
    def from_quaternion(cls, position: ArrayLike, quaternion: ArrayLike) -> Pose:
        """A pose from a position (m) and a unit quaternion ``(x, y, z, w)``."""
        quat = np.asarray(quaternion, dtype=np.float64).reshape(-1)
        if quat.shape != (4,) or not np.all(np.isfinite(quat)) or np.linalg.norm(quat) < 1e-9:
            raise DeviceError(f"a quaternion must be 4 finite numbers (x, y, z, w), found {quat}")
        return cls(
            np.asarray(position, dtype=np.float64), _scipy_rotation().from_quat(quat).as_rotvec()
        )

    @classmethod
    def from_matrix(cls, transform: ArrayLike) -> Pose:
        """A pose from a 4×4 homogeneous transform (base ← end effector)."""
        matrix = np.asarray(transform, dtype=np.float64)
        if matrix.shape != (4, 4):
            raise DeviceError(f"a transform must be 4×4, found shape {matrix.shape}")
        return cls(matrix[:3, 3], _scipy_rotation().from_matrix(matrix[:3, :3]).as_rotvec())

    @classmethod
    def from_vector(cls, vector: ArrayLike) -> Pose:
        """A pose from 6 numbers: position (m) then rotation vector (rad)."""
        values = np.asarray(vector, dtype=np.float64).reshape(-1)
        if values.shape != (6,):
            raise DeviceError(f"a pose vector must have 6 entries, found {values.shape[0]}")
        return cls(values[:3], values[3:])

    def _rotation(self) -> Rotation:
        # scipy refuses read-only buffers, and the fields are read-only.
        return _scipy_rotation().from_rotvec(np.array(self.orientation))

    def to_rpy(self) -> NDArray[np.float64]:
        """Roll, pitch, yaw in radians (extrinsic x-y-z)."""
        return np.asarray(self._rotation().as_euler("xyz"))

    def to_quaternion(self) -> NDArray[np.float64]:
        """The orientation as a unit quaternion ``(x, y, z, w)``."""
        return np.asarray(self._rotation().as_quat())

    def to_matrix(self) -> NDArray[np.float64]:
        """The 4×4 homogeneous transform base ← end effector."""
        matrix = np.eye(4)
        matrix[:3, :3] = self._rotation().as_matrix()
        matrix[:3, 3] = self.position
        return matrix

    def as_vector(self) -> NDArray[np.float64]:
        """Position (m) then rotation vector (rad), shape (6,)."""
        return np.concatenate([self.position, self.orientation])

    def distance_to(self, other: Pose) -> tuple[float, float]:
        """Position distance (m) and rotation angle between the two orientations (rad)."""
        linear = float(np.linalg.norm(self.position - other.position))
        relative = other._rotation() * self._rotation().inv()
        return linear, float(relative.magnitude())

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Pose):
            return NotImplemented
        return bool(
            np.array_equal(self.position, other.position)
            and np.array_equal(self.orientation, other.orientation)
        )

    def __hash__(self) -> int:
        return hash((tuple(self.position.tolist()), tuple(self.orientation.tolist())))

    def __repr__(self) -> str:
        return (
            f"Pose(position={self.position.round(4).tolist()}, "
            f"orientation={self.orientation.round(4).tolist()})"
        )


@dataclass(frozen=True, slots=True)
class RobotState:
    """What a robot reports: its end-effector pose, the time, and what it is doing.

    Attributes
    ----------
    pose : Pose
        End-effector pose in the base frame.
    time_ns : int
        Time of the state in nanoseconds: the robot's simulated time for the simulators (it
        starts at the session clock's time, or 0 without a clock, and advances by each
        command's ``dt``), the session clock for the real robot.
    velocity : ndarray, shape (6,)
        The end-effector twist being applied after the safety stage: linear m/s, angular rad/s,
        base frame. Zero after :meth:`stop` or a watchdog stop.
    joint_positions, joint_velocities : ndarray, shape (7,), or None
        Joint state (rad, rad/s) where the backend has joints; ``None`` for the kinematic
        simulator.
    stopped : bool
        ``True`` while the robot holds still because of :meth:`stop`, the watchdog or a
        rejected command, until the next valid command.
    """

    pose: Pose
    time_ns: int
    velocity: NDArray[np.float64]
    joint_positions: NDArray[np.float64] | None = None
    joint_velocities: NDArray[np.float64] | None = None
    stopped: bool = False

    @property
    def time_s(self) -> float:
        """:attr:`time_ns` in seconds."""
        return self.time_ns * 1e-9

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict (lists of floats), e.g. for a recorder channel."""
        return {
            "time_ns": self.time_ns,
            "position": self.pose.position.tolist(),
            "orientation": self.pose.orientation.tolist(),
            "velocity": self.velocity.tolist(),
            "joint_positions": (
                None if self.joint_positions is None else self.joint_positions.tolist()
            ),
            "joint_velocities": (
                None if self.joint_velocities is None else self.joint_velocities.tolist()
            ),
            "stopped": self.stopped,
        }


# --- quaternion helpers for 1 kHz loops: float tuples in, float tuples out -------------------
# Compiled (labkit.autonomy.kernel.compiled), so the kinematic robot's Python path and the design
# runs' compiled quiet ticks (labkit.design.quiet_ticks) call the one implementation.


@compiled
def quat_from_rotvec(rx: float, ry: float, rz: float) -> Quat:
    """The unit quaternion ``(x, y, z, w)`` of the rotation vector ``(rx, ry, rz)`` (radians)."""
    angle = math.sqrt(rx * rx + ry * ry + rz * rz)
    # sin(a/2)/a, by its Taylor series for a tiny angle (exact to double precision there).
    scale = 0.5 - angle * angle / 48.0 if angle < 1e-6 else math.sin(0.5 * angle) / angle
    return (rx * scale, ry * scale, rz * scale, math.cos(0.5 * angle))


@compiled
def quat_to_rotvec(q: Quat) -> tuple[float, float, float]:
    """The rotation vector (radians, angle in [0, π]) of the unit quaternion ``q``."""
    x, y, z, w = q
    if w < 0.0:  # the same rotation; keeps the angle in [0, π]
        x, y, z, w = -x, -y, -z, -w
    s = math.sqrt(x * x + y * y + z * z)
    # angle/sin(angle/2), by its Taylor series for a tiny angle.
    scale = 2.0 + s * s / 3.0 if s < 1e-6 else 2.0 * math.atan2(s, w) / s
    return (x * scale, y * scale, z * scale)


@compiled
def turned(q: Quat, rx: float, ry: float, rz: float) -> Quat:
    """``q`` after the rotation vector ``(rx, ry, rz)`` in the base frame, normalised.

    The Hamilton product (scalar last) of the increment's quaternion and ``q``: the increment
    multiplies from the left because the angular velocity is in the base frame.
    """
    ax, ay, az, aw = quat_from_rotvec(rx, ry, rz)
    bx, by, bz, bw = q
    x = aw * bx + ax * bw + ay * bz - az * by
    y = aw * by - ax * bz + ay * bw + az * bx
    z = aw * bz + ax * by - ay * bx + az * bw
    w = aw * bw - ax * bx - ay * by - az * bz
    n = math.sqrt(x * x + y * y + z * z + w * w)
    return (x / n, y / n, z / n, w / n)

"""A simulated twin of the panda-py library, for running the Franka adapter without a robot.

:class:`PandaPyTwin` has the parts of panda-py that
:class:`~labkit.devices.robot.franka.FrankaRobot` uses — ``Panda(hostname)`` with
``get_state``, ``get_model``, ``start_controller``, ``stop_controller``, ``move_to_pose``;
``controllers.IntegratedVelocity`` with ``set_control``; ``libfranka.Frame`` — with the same
conventions (matrices flattened column-major, quaternions ``(x, y, z, w)``, rad and rad/s). Its
arm is the pybullet Panda model (:class:`~labkit.devices.robot.panda_model.PandaModel`, no
physics): like the real controller it holds the last joint velocity and moves in session-clock
time, integrating ``q ← q + q̇·Δt`` (clipped to the joint limits) whenever it is observed. So
the adapter's own code — conversion, frames, watchdog — runs unchanged against it::

    clock = VirtualClock()
    robot = make_robot("franka", library=PandaPyTwin(clock), clock=clock)
"""

from __future__ import annotations

import contextlib
import enum
import threading
from types import SimpleNamespace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from labkit.clock import Clock
from labkit.devices.robot.kinematics import PANDA_READY_Q_RAD
from labkit.devices.robot.panda_model import PandaModel, import_pybullet
from labkit.devices.robot.pose import Pose

__all__ = ["PandaPyTwin"]


class _Frame(enum.Enum):
    """Twin of ``libfranka.Frame`` (the two frames the adapter could ask for)."""

    kFlange = 7  # noqa: N815 - libfranka's names
    kEndEffector = 8  # noqa: N815


class _IntegratedVelocity:
    """Twin of ``panda_py.controllers.IntegratedVelocity``: holds a joint velocity."""

    def __init__(self) -> None:
        self._qd = np.zeros(7)
        self._arm: _TwinPanda | None = None

    def set_control(self, velocity: ArrayLike) -> None:
        qd = np.asarray(velocity, dtype=np.float64).reshape(-1)
        if qd.shape != (7,) or not np.all(np.isfinite(qd)):
            raise ValueError(f"IntegratedVelocity.set_control takes 7 finite numbers, got {qd}")
        if self._arm is not None:
            self._arm.advance()  # the old velocity acted until now
        self._qd = qd

    def get_qd(self) -> np.ndarray:
        return self._qd.copy()

    def bind(self, arm: _TwinPanda | None) -> None:
        """Attach the controller to the arm it drives (``None`` detaches it)."""
        self._arm = arm


class _TwinState:
    """The fields of ``libfranka.RobotState`` the adapter reads."""

    def __init__(self, q: np.ndarray, dq: np.ndarray, o_t_ee: list[float]) -> None:
        self.q, self.dq, self.O_T_EE = q.tolist(), dq.tolist(), o_t_ee


class _TwinModel:
    """Twin of ``libfranka.Model``: the zero Jacobian, column-major (42,)."""

    def __init__(self, arm: _TwinPanda) -> None:
        self._arm = arm

    def zero_jacobian(self, frame: _Frame, robot_state: _TwinState) -> list[float]:
        if frame is not _Frame.kEndEffector:
            raise ValueError(f"the twin models only Frame.kEndEffector, got {frame}")
        jacobian = self._arm.model.jacobian(np.asarray(robot_state.q))
        return jacobian.T.reshape(-1).tolist()


class _TwinPanda:
    """Twin of ``panda_py.Panda``."""

    def __init__(self, twin: PandaPyTwin, hostname: str) -> None:
        if not twin.reachable:
            # What libfranka reports when nothing answers at the address.
            raise RuntimeError(f"libfranka: Connection to FCI failed: {hostname}: timed out")
        self._twin = twin
        self.hostname = hostname
        p, _ = import_pybullet()
        self._p = p
        self._client: int | None = p.connect(p.DIRECT)
        self.model = PandaModel(self._client)
        self.q = PANDA_READY_Q_RAD.copy()
        self._t_ns = twin.clock.now_ns()
        self._controller: _IntegratedVelocity | None = None
        self._lock = threading.Lock()
        twin.sessions.append(self)

    def advance(self) -> None:
        """Integrate the running controller's joint velocity up to the twin clock's now."""
        with self._lock:
            now = self._twin.clock.now_ns()
            dt = (now - self._t_ns) * 1e-9
            self._t_ns = now
            if self._controller is not None and dt > 0:
                self.q = np.clip(
                    self.q + self._controller.get_qd() * dt, self.model.lower, self.model.upper
                )

    def _dq(self) -> np.ndarray:
        return np.zeros(7) if self._controller is None else self._controller.get_qd()

    def get_state(self) -> _TwinState:
        self.advance()
        self.model.set_joints(self.q)
        matrix = self.model.ee_pose().to_matrix()
        return _TwinState(self.q, self._dq(), matrix.T.reshape(-1).tolist())

    def get_model(self) -> _TwinModel:
        return _TwinModel(self)

    def start_controller(self, controller: _IntegratedVelocity) -> None:
        self.advance()
        controller.bind(self)
        self._controller = controller

    def stop_controller(self) -> None:
        self.advance()
        if self._controller is not None:
            self._controller.bind(None)
        self._controller = None

    def move_to_pose(
        self, position: ArrayLike, orientation: ArrayLike, speed_factor: float = 0.2, **_: Any
    ) -> bool:
        """Go to the pose (instantly: the twin does not model the motion's duration)."""
        if self._controller is not None:
            raise RuntimeError("panda-py: stop the running controller before move_to_pose")
        self.q = self.model.solve_ik(Pose.from_quaternion(position, orientation), self.q)
        self._t_ns = self._twin.clock.now_ns()
        return True

    def close(self) -> None:
        """Release the twin's pybullet client (panda-py releases on garbage collection)."""
        if self._client is not None:
            self._p.disconnect(physicsClientId=self._client)
            self._client = None

    def __del__(self) -> None:
        # At interpreter shutdown pybullet may already be gone.
        with contextlib.suppress(Exception):
            self.close()


class PandaPyTwin:
    """A stand-in for the ``panda_py`` module (see the module docstring).

    Parameters
    ----------
    clock : Clock
        The session clock the arm moves in (use the robot's).
    reachable : bool
        ``False`` makes ``Panda(hostname)`` fail as libfranka does when no robot answers.

    Attributes
    ----------
    sessions : list
        Every ``Panda`` opened through this twin, for inspection in tests.
    """

    def __init__(self, clock: Clock, reachable: bool = True) -> None:
        self.clock = clock
        self.reachable = reachable
        self.sessions: list[_TwinPanda] = []
        self.controllers = SimpleNamespace(IntegratedVelocity=_IntegratedVelocity)
        self.libfranka = SimpleNamespace(Frame=_Frame)

    def Panda(self, hostname: str) -> _TwinPanda:  # noqa: N802 - panda-py's name
        return _TwinPanda(self, hostname)

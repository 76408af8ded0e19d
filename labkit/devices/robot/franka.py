"""A real Franka Panda through panda-py (kind ``"franka"``; ``pip install 'labkit[franka]'``).

`panda-py <https://github.com/JeanElsner/panda-py>`_ (PyPI ``panda-python``) wraps libfranka
and runs its controllers on a 1 kHz real-time thread of its own. This adapter starts panda-py's
``IntegratedVelocity`` joint controller and, on every command, converts the safe end-effector
twist into joint velocities with the same damped least squares as the pybullet Panda
(:func:`twist_to_joint_velocity`, a pure function of libfranka's zero Jacobian), then sets
them as the controller's input.

The controller holds its last input, so a Python loop that dies would leave the arm moving.
The adapter therefore runs a watchdog thread (on a wall clock) that zeroes the joint velocity
once no command has arrived for ``limits.watchdog_periods`` periods; an exception on that
thread is re-raised in the caller at its next call. Between a command and the next, the arm
moves in real time with the held velocity, so the workspace clip (computed for ``dt``) can be
overshot by at most ``watchdog_periods · dt · max_linear_speed_mps`` (2.5 mm with the defaults
at 1 kHz) when the caller stalls.

Frames and units: libfranka's base frame ``O`` is the robot's base frame used everywhere in
labkit; ``O_T_EE`` is the end-effector pose (its end-effector frame is set in Desk — for the
Franka Hand 0.1034 m past the flange, as the pybullet model's ``panda_grasptarget``); matrices
arrive flattened column-major; joint velocities are rad/s.
"""

from __future__ import annotations

import importlib
import threading
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.clock import WallClock
from labkit.devices.robot.base import RobotBase
from labkit.devices.robot.errors import BackendUnavailableError, RobotError
from labkit.devices.robot.kinematics import PANDA_READY_Q_RAD, resolved_rate
from labkit.devices.robot.pose import Pose, RobotState
from labkit.devices.robot.safety import ZERO_TWIST, Twist

__all__ = [
    "DEFAULT_JOINT_SPEED_LIMIT_RADPS",
    "FrankaRobot",
    "jacobian_from_franka",
    "pose_from_franka",
    "twist_to_joint_velocity",
]

#: Joint speed cap of the adapter, rad/s per joint: the original study's ‖q̇‖ ≤ 1 rad/s,
#: well under the Panda's 2.175–2.61 rad/s.
DEFAULT_JOINT_SPEED_LIMIT_RADPS = 1.0

_INSTALL_HINT = (
    "install panda-py with `pip install 'labkit[franka]'` (PyPI: panda-python; its 1.1.1 wheels "
    "bundle libfranka 0.9.2 — if your robot's system version needs another libfranka, take the "
    "matching wheel from https://github.com/JeanElsner/panda-py/releases)"
)


def jacobian_from_franka(zero_jacobian: Sequence[float]) -> NDArray[np.float64]:
    """libfranka's zero Jacobian (42 numbers, column-major 6×7) as a (6, 7) array.

    Rows 0–2 are linear (m/s per rad/s), rows 3–5 angular, in the base frame ``O``.

    Examples
    --------
    >>> jacobian_from_franka(range(42))[:, 1].tolist()
    [6.0, 7.0, 8.0, 9.0, 10.0, 11.0]
    """
    values = np.asarray(zero_jacobian, dtype=np.float64)
    if values.shape != (42,):
        raise RobotError(f"libfranka's zero Jacobian has 42 entries, found {values.shape}")
    return values.reshape(7, 6).T


def pose_from_franka(o_t_ee: Sequence[float]) -> Pose:
    """The end-effector pose from libfranka's ``O_T_EE`` (16 numbers, column-major 4×4).

    Examples
    --------
    >>> flat = np.eye(4); flat[:3, 3] = [0.3, 0.0, 0.5]
    >>> pose_from_franka(flat.T.reshape(-1)).position.tolist()
    [0.3, 0.0, 0.5]
    """
    values = np.asarray(o_t_ee, dtype=np.float64)
    if values.shape != (16,):
        raise RobotError(f"libfranka's O_T_EE has 16 entries, found {values.shape}")
    return Pose.from_matrix(values.reshape(4, 4).T)


def twist_to_joint_velocity(
    zero_jacobian: Sequence[float],
    twist: ArrayLike,
    q: ArrayLike,
    *,
    damping: float = 0.05,
    joint_speed_limit_radps: float | ArrayLike = DEFAULT_JOINT_SPEED_LIMIT_RADPS,
    q_rest: ArrayLike | None = None,
    nullspace_gain: float = 1.0,
) -> NDArray[np.float64]:
    """The joint velocities (rad/s, (7,)) the adapter sends for an end-effector twist.

    Parameters
    ----------
    zero_jacobian : sequence of 42 floats
        ``Model.zero_jacobian(Frame.kEndEffector, state)``: column-major, base frame.
    twist : array_like, shape (6,)
        End-effector twist after the safety stage: m/s then rad/s, base frame.
    q : array_like, shape (7,)
        Measured joint positions, rad (``state.q``).
    damping, nullspace_gain, q_rest
        As for :func:`~labkit.devices.robot.kinematics.resolved_rate`; ``q_rest`` defaults to
        the ready posture.
    joint_speed_limit_radps : float or array_like
        Cap per joint, rad/s.

    Returns
    -------
    ndarray, shape (7,)
        The input of panda-py's ``IntegratedVelocity.set_control``.
    """
    limits = np.broadcast_to(np.asarray(joint_speed_limit_radps, dtype=np.float64), (7,))
    return resolved_rate(
        jacobian_from_franka(zero_jacobian),
        twist,
        damping=damping,
        joint_speed_limits=limits,
        q=q,
        q_rest=PANDA_READY_Q_RAD if q_rest is None else q_rest,
        nullspace_gain=nullspace_gain,
    )


class FrankaRobot(RobotBase):
    """A real Panda (kind ``"franka"``). No I/O until :meth:`connect`.

    Parameters
    ----------
    hostname : str
        The robot's (FCI) address.
    library : module-like, optional
        panda-py, or an object with the same ``Panda``, ``controllers.IntegratedVelocity`` and
        ``libfranka.Frame`` (for example
        :class:`~labkit.devices.robot.franka_twin.PandaPyTwin`). Imported at connect when
        omitted.
    damping, nullspace_gain : float
        Of the resolved-rate conversion (:func:`twist_to_joint_velocity`).
    joint_speed_limit_radps : float
        Cap per joint, rad/s.
    watchdog_thread : bool, optional
        Run the watchdog on its own thread. Default: on, unless the clock is virtual (then
        every call checks it, deterministically).
    reset_speed_factor : float
        panda-py's speed factor (0–1) for the motion of :meth:`reset`.
    **base
        ``limits``, ``start_pose``, ``clock`` (a wall clock when omitted).
    """

    kind = "franka"

    def __init__(
        self,
        hostname: str = "172.16.0.2",
        *,
        library: Any = None,
        damping: float = 0.05,
        nullspace_gain: float = 1.0,
        joint_speed_limit_radps: float = DEFAULT_JOINT_SPEED_LIMIT_RADPS,
        watchdog_thread: bool | None = None,
        reset_speed_factor: float = 0.2,
        **base: Any,
    ) -> None:
        super().__init__(**base)
        self.hostname = hostname
        self.damping = float(damping)
        self.nullspace_gain = float(nullspace_gain)
        self.joint_speed_limit_radps = float(joint_speed_limit_radps)
        self.reset_speed_factor = float(reset_speed_factor)
        self._library = library
        self._watchdog_thread_wanted = watchdog_thread
        self._panda: Any = None
        self._controller: Any = None
        self._q_rest = PANDA_READY_Q_RAD
        self._fresh_state: Any = None
        self._thread: threading.Thread | None = None
        self._thread_stop = threading.Event()
        self._thread_error: BaseException | None = None

    # --- connection -----------------------------------------------------------------------

    def _import_library(self) -> Any:
        if self._library is not None:
            return self._library
        try:
            return importlib.import_module("panda_py")
        except ImportError as error:
            raise BackendUnavailableError(
                f"the 'franka' robot needs panda-py, which is not importable ({error}); "
                + _INSTALL_HINT
            ) from None

    def _open(self) -> None:
        lib = self._import_library()
        if self._clock is None:
            self._clock = WallClock()
        try:
            panda = lib.Panda(self.hostname)
        except Exception as error:  # libfranka raises its own types; any failure is "absent"
            raise BackendUnavailableError(
                f"could not connect to the Panda at {self.hostname!r}: {error}. Check that the "
                "robot is powered, its joints are unlocked and FCI is activated in Desk, and "
                "that this PC is on the robot's network (ping it)"
            ) from None
        self._lib, self._panda = lib, panda
        self._model = panda.get_model()
        self._frame = lib.libfranka.Frame.kEndEffector
        self._start_controller()
        self._q_rest = np.asarray(panda.get_state().q, dtype=np.float64)
        use_thread = self._watchdog_thread_wanted
        if use_thread is None:
            use_thread = not self._clock.virtual
        if use_thread:
            self._thread_stop.clear()
            self._thread_error = None
            self._thread = threading.Thread(
                target=self._watch, name=f"franka-watchdog-{self.hostname}", daemon=True
            )
            self._thread.start()

    def close(self) -> None:
        # Stop the watchdog thread before taking the lock it also takes.
        self._thread_stop.set()
        thread = self._thread
        if thread is not None and thread is not threading.current_thread():
            thread.join(timeout=1.0)
        super().close()

    def _start_controller(self) -> None:
        self._controller = self._lib.controllers.IntegratedVelocity()
        self._panda.start_controller(self._controller)

    def _shutdown(self) -> None:
        self._thread_stop.set()
        self._thread = None
        try:
            if self._panda is not None:
                self._panda.stop_controller()
        finally:
            self._panda = self._controller = None

    def _watch(self) -> None:
        """The watchdog thread: checks every millisecond (or every command period)."""
        try:
            while not self._thread_stop.is_set():
                self.check_watchdog()
                period = self._safety.period_s or 0.001
                self._thread_stop.wait(min(max(period, 0.0005), 0.01))
        except BaseException as error:  # re-raised in the caller by _check_health
            self._thread_error = error
            try:
                self._halt()
            finally:
                self._velocity, self._stopped = ZERO_TWIST, True

    def _check_health(self) -> None:
        error = self._thread_error
        if error is not None:
            self._thread_error = None
            raise RobotError(
                f"the Franka watchdog thread failed and stopped the robot: {error!r}"
            ) from error

    # --- hooks ------------------------------------------------------------------------------

    def _reset(self, pose: Pose) -> None:
        self._panda.stop_controller()
        reached = self._panda.move_to_pose(
            pose.position, pose.to_quaternion(), speed_factor=self.reset_speed_factor
        )
        if reached is False:
            raise RobotError(f"the Panda did not reach the reset pose {pose!r}")
        self._q_rest = np.asarray(self._panda.get_state().q, dtype=np.float64)
        self._start_controller()

    def _position(self) -> tuple[float, float, float]:
        state = self._panda.get_state()
        self._fresh_state = state  # reused by _apply within this command
        o = state.O_T_EE
        return (float(o[12]), float(o[13]), float(o[14]))

    def _apply(self, twist: Twist, dt: float) -> None:
        state = self._fresh_state if self._fresh_state is not None else self._panda.get_state()
        self._fresh_state = None
        qd = twist_to_joint_velocity(
            self._model.zero_jacobian(self._frame, state),
            twist,
            state.q,
            damping=self.damping,
            joint_speed_limit_radps=self.joint_speed_limit_radps,
            q_rest=self._q_rest,
            nullspace_gain=self.nullspace_gain,
        )
        self._controller.set_control(qd)

    def _halt(self) -> None:
        if self._controller is not None:
            self._controller.set_control(np.zeros(7))

    def _robot_time_ns(self) -> int:
        if self._clock is None:
            raise RobotError("the Franka adapter has no clock before connect()")
        return self._clock.now_ns()

    def _read_state(self) -> RobotState:
        state = self._panda.get_state()
        return RobotState(
            pose_from_franka(state.O_T_EE),
            self._robot_time_ns(),
            np.array(self._velocity),
            np.asarray(state.q, dtype=np.float64),
            np.asarray(state.dq, dtype=np.float64),
            self._stopped,
        )

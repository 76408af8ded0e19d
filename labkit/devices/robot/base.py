"""The robot interface and the command path every backend shares.

A :class:`Robot` takes an end-effector twist (6,) — linear m/s then angular rad/s, both in the
robot's base frame — to hold for the next ``dt`` seconds, and reports its pose and time.
:class:`RobotBase` implements the interface once: connection bookkeeping, input validation,
the :mod:`~labkit.devices.robot.safety` stage after every command, the watchdog and the event
log. A backend fills in a handful of ``_hooks`` that talk to its simulator or its hardware.

Time. The simulators (``sim``, ``pybullet``) advance only inside :meth:`Robot.command`, by that
command's ``dt``: a stalled caller cannot move them, and the watchdog still zeroes their held
velocity and records the stop, so their logs look like a real robot's. Without a session clock
their time starts at 0; with one (``clock=``) it starts at the clock's time at connect and the
watchdog measures the silence on the clock, so ``clock.advance`` past the timeout followed by
``state()`` (or :meth:`Robot.check_watchdog`) stops them. The real robot moves in real time and
checks its watchdog on a thread.
"""

from __future__ import annotations

import threading
from types import TracebackType
from typing import Any, ClassVar, NoReturn, Protocol, runtime_checkable

import numpy as np

from labkit.clock import Clock
from labkit.devices._link import Link
from labkit.devices.robot.errors import CommandError, NotConnectedError, UnsafeCommandError
from labkit.devices.robot.pose import Pose, RobotState
from labkit.devices.robot.safety import (
    DEFAULT_LIMITS,
    ZERO_TWIST,
    SafetyEvent,
    SafetyLimits,
    SafetyStage,
    Twist,
    as_twist,
)

__all__ = ["DEFAULT_START_POSE", "Robot", "RobotBase"]

#: Between the Mullen et al. (2021) shelves and the robot, the gripper's axis pointing at the
#: shelves (−y), as in the paper's goal orientations (roll ≈ 1.59 rad). Away from a rotation
#: of π, so the reported rotation vector does not flip sign under small motions.
#: Written as a rotation vector so importing this module needs no scipy; it is
#: ``Pose.from_rpy([0.45, -0.25, 0.40], [1.59, 0.0, 0.04])`` (a test checks it).
DEFAULT_START_POSE = Pose(
    np.array([0.45, -0.25, 0.40]),
    np.array([1.5897683701537917, 0.03179960746380725, 0.031194727562859393]),
)


@runtime_checkable
class Robot(Protocol):
    """A robot arm driven by end-effector velocity at the control rate."""

    #: The backend's name, as :func:`~labkit.devices.robot.make_robot` takes it.
    kind: str
    #: The limits the safety stage enforces.
    limits: SafetyLimits

    @property
    def connected(self) -> bool:
        """``True`` between :meth:`connect` and :meth:`close`."""
        ...

    def connect(self) -> None:
        """Open the simulator or the connection; a second call does nothing."""
        ...

    def close(self) -> None:
        """Stop the robot and release it; a second call does nothing."""
        ...

    def __enter__(self) -> Robot: ...

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None: ...

    def reset(self, pose: Pose | None = None) -> RobotState:
        """Put the end effector at ``pose`` (the start pose when ``None``), at rest."""
        ...

    def state(self) -> RobotState:
        """The current state (checks the watchdog first)."""
        ...

    def command(self, velocity: Any, dt: float) -> None:
        """Hold the twist ``velocity`` (6,) for the next ``dt`` seconds, after the safety stage.

        Raises :class:`~labkit.devices.robot.errors.CommandError` for a wrong shape or ``dt``
        and :class:`~labkit.devices.robot.errors.UnsafeCommandError` for non-finite numbers;
        either way the robot is stopped first.
        """
        ...

    def stop(self) -> None:
        """Zero the velocity now; the next command moves the robot again.

        Does nothing on a robot that is not connected (it was halted when it closed).
        """
        ...

    def check_watchdog(self, now_ns: int | None = None) -> bool:
        """Stop the robot if commands stopped arriving; ``True`` when it fired now."""
        ...

    def pop_events(self) -> list[SafetyEvent]:
        """Safety interventions since the last call, oldest first."""
        ...


class RobotBase(Link):
    """Shared implementation of :class:`Robot`; backends override the ``_hooks``.

    Parameters
    ----------
    limits : SafetyLimits, optional
        Workspace, speed limits and watchdog; :data:`~labkit.devices.robot.safety.DEFAULT_LIMITS`
        when omitted.
    start_pose : Pose, optional
        Where :meth:`reset` without a pose puts the end effector.
    clock : Clock, optional
        The session clock; the watchdog measures silence on it.
    """

    kind: ClassVar[str] = "base"
    #: ``(module, how to install it)`` when the backend needs an optional package that
    #: :func:`~labkit.devices.robot.make_robot` checks for before building it; else None.
    requires: ClassVar[tuple[str, str] | None] = None

    def __init__(
        self,
        *,
        limits: SafetyLimits | None = None,
        start_pose: Pose | None = None,
        clock: Clock | None = None,
    ) -> None:
        self.limits = limits if limits is not None else DEFAULT_LIMITS
        self.start_pose = start_pose if start_pose is not None else DEFAULT_START_POSE
        if not isinstance(self.start_pose, Pose):
            raise CommandError(f"start_pose must be a Pose, found {type(self.start_pose)}")
        self._clock = clock
        self._safety = SafetyStage(self.limits)
        self._connected = False
        self._velocity: Twist = ZERO_TWIST
        self._stopped = True
        # The real robot's watchdog thread calls in concurrently; uncontended, this costs
        # about 0.1 µs per call.
        self._lock = threading.RLock()

    # --- hooks a backend implements --------------------------------------------------------

    def _open(self) -> None:
        """Connect, and leave the robot at rest at a known state."""
        raise NotImplementedError

    def _shutdown(self) -> None:
        """Release the simulator or connection (the robot has been halted)."""
        raise NotImplementedError

    def _reset(self, pose: Pose) -> None:
        """Move to ``pose`` and rest there."""
        raise NotImplementedError

    def _apply(self, twist: Twist, dt: float) -> None:
        """Apply a safe twist for ``dt`` seconds."""
        raise NotImplementedError

    def _halt(self) -> None:
        """Zero the velocity on the device."""
        raise NotImplementedError

    def _position(self) -> tuple[float, float, float]:
        """End-effector position now, metres (for the workspace clip)."""
        raise NotImplementedError

    def _read_state(self) -> RobotState:
        """The backend's state; :attr:`_velocity` and :attr:`_stopped` are the base's."""
        raise NotImplementedError

    def _robot_time_ns(self) -> int:
        """The backend's own time, ns."""
        raise NotImplementedError

    def _check_health(self) -> None:
        """Raise a fault a backend's own thread recorded (default: none)."""

    # --- the interface -----------------------------------------------------------------------

    @property
    def connected(self) -> bool:
        return self._connected

    @property
    def safety(self) -> SafetyStage:
        """The safety stage every command passes through (its limits, episodes, watchdog)."""
        return self._safety

    @property
    def safety_counts(self) -> dict[str, int]:
        """Interventions so far by kind (including every tick of a long clip)."""
        return dict(self._safety.counts)

    def connect(self) -> None:
        with self._lock:
            if self._connected:
                return
            self._open()
            self._velocity, self._stopped = ZERO_TWIST, True
            self._connected = True

    def close(self) -> None:
        with self._lock:
            if not self._connected:
                return
            try:
                self._halt()
            finally:
                self._velocity, self._stopped = ZERO_TWIST, True
                self._connected = False
                self._shutdown()

    def _require_connected(self) -> None:
        if not self._connected:
            raise NotConnectedError(
                f"the {self.kind!r} robot is not connected; call connect() or use it in a "
                "`with` block first"
            )

    def _check_in_workspace(self, pose: Pose) -> None:
        lo, hi = self.limits.workspace_min, self.limits.workspace_max
        if not all(lo[i] <= pose.position[i] <= hi[i] for i in range(3)):
            raise UnsafeCommandError(
                f"reset pose position {pose.position.tolist()} m is outside the workspace "
                f"{list(lo)}..{list(hi)} m; choose a start pose inside it or widen the limits"
            )

    def reset(self, pose: Pose | None = None) -> RobotState:
        with self._lock:
            self._require_connected()
            target = self.start_pose if pose is None else pose
            if not isinstance(target, Pose):
                raise CommandError(f"reset() takes a Pose, found {type(target).__name__}")
            self._check_in_workspace(target)
            self._halt()
            self._velocity, self._stopped = ZERO_TWIST, True
            self._reset(target)
            self._safety.disarm()  # at rest: nothing for the watchdog to guard
            return self._read_state()

    def state(self) -> RobotState:
        with self._lock:
            if not self._connected:
                self._require_connected()
            self._check_health()
            if self._safety.watchdog_expired(self._now_ns()):
                self.check_watchdog()
            return self._read_state()

    def _refuse(self, error: Exception) -> NoReturn:
        self._halt()
        self._velocity, self._stopped = ZERO_TWIST, True
        raise error

    def command(self, velocity: Any, dt: float) -> None:
        with self._lock:
            if not self._connected:
                self._require_connected()
            self._check_health()
            now = self._now_ns()
            try:
                twist = as_twist(velocity)
                dt = float(dt)
            except (CommandError, TypeError, ValueError) as error:
                detail = CommandError(f"{error}; the robot was stopped")
                self._safety.record("invalid_command", now, str(error))
                self._refuse(detail)
            if not self._safety.check_finite(twist, now):
                self._refuse(
                    UnsafeCommandError(
                        f"velocity {list(twist)} has non-finite entries; the robot was stopped"
                    )
                )
            if self._safety.watchdog_expired(now):
                self.check_watchdog(now)  # a late command: the stop happened in the silence
            try:
                safe = self._safety.filter(self._position(), twist, dt, now)
            except CommandError as error:
                self._safety.record("invalid_command", now, str(error))
                self._refuse(CommandError(f"{error}; the robot was stopped"))
            self._apply(safe, dt)
            self._velocity, self._stopped = safe, False
            self._safety.note_command(now, dt)

    def stop(self) -> None:
        with self._lock:
            if not self._connected:
                return  # close() already halted it; stop() stays safe in `finally` blocks
            self._halt()
            self._velocity, self._stopped = ZERO_TWIST, True
            self._safety.disarm()
            self._safety.record("stop", self._now_ns(), "stop() called")

    def check_watchdog(self, now_ns: int | None = None) -> bool:
        with self._lock:
            if not self._connected:
                return False
            now = self._now_ns() if now_ns is None else int(now_ns)
            if not self._safety.watchdog_expired(now):
                return False
            self._halt()
            self._velocity, self._stopped = ZERO_TWIST, True
            self._safety.watchdog_fired(now)
            return True

    def pop_events(self) -> list[SafetyEvent]:
        if not self._safety.pending:  # the usual tick: nothing to hand over, no lock needed
            return []
        with self._lock:
            return self._safety.pop_events()

    # --- helpers for backends --------------------------------------------------------------

    def _now_ns(self) -> int:
        return self._clock.now_ns() if self._clock is not None else self._robot_time_ns()

    def __repr__(self) -> str:
        status = "connected" if self._connected else "not connected"
        return f"<{type(self).__name__} kind={self.kind!r} {status}>"

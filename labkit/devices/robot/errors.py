"""Errors of the robot backends (all :class:`~labkit.errors.DeviceError`)."""

from __future__ import annotations

from labkit.errors import DeviceError, SafetyError

__all__ = [
    "BackendUnavailableError",
    "CommandError",
    "NotConnectedError",
    "RobotError",
    "UnsafeCommandError",
]


class RobotError(DeviceError):
    """A robot backend could not do what was asked."""


class NotConnectedError(RobotError):
    """A robot method that needs a connection was called before ``connect()`` or after
    ``close()``."""


class CommandError(RobotError, ValueError):
    """A malformed command: a velocity that is not 6 numbers, or a non-positive ``dt``."""


class UnsafeCommandError(SafetyError, ValueError):
    """A command the safety stage refuses (non-finite numbers); the robot was stopped."""


class BackendUnavailableError(RobotError):
    """The backend's optional package, or the robot itself, is not available here."""

"""The small interfaces through which a participant acts on the study.

A real device (a pygame joystick, the mouse on the distractor screen, the experimenter's
terminal) and the simulated participant stand interchangeably behind these, so the trial loop
never knows which one it is talking to.

Coordinates on the distractor screen are normalised: ``(0, 0)`` is the top-left corner and
``(1, 1)`` the bottom-right, whatever the window's size in pixels.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

__all__ = ["JoystickDevice", "JoystickReading", "PointerDevice"]


@dataclass(frozen=True, slots=True)
class JoystickReading:
    """One poll of a joystick.

    Attributes
    ----------
    axes : tuple of float
        Raw axis positions in [-1, 1], in the device's own axis order (no deadband applied).
    buttons : tuple of bool
        Pressed state of each button, in the device's own order.
    connected : bool
        ``False`` when the device has gone away (unplugged, out of range); the trial loop then
        stops the robot and records a fault.
    """

    axes: tuple[float, ...]
    buttons: tuple[bool, ...] = ()
    connected: bool = True


@runtime_checkable
class JoystickDevice(Protocol):
    """A source of joystick readings: a pygame joystick, the keyboard, or a simulated hand."""

    def connect(self) -> None:
        """Open the device; raises :class:`~labkit.errors.DeviceError` when it is absent."""
        ...

    def close(self) -> None:
        """Release the device; safe to call twice."""
        ...

    def read(self) -> JoystickReading:
        """The latest reading; never blocks."""
        ...


@runtime_checkable
class PointerDevice(Protocol):
    """The cursor on the distractor screen: the mouse, or a simulated hand."""

    def connect(self) -> None:
        """Open the device."""
        ...

    def close(self) -> None:
        """Release the device; safe to call twice."""
        ...

    def position(self) -> tuple[float, float]:
        """Cursor position in normalised screen coordinates (x right, y down, each in [0, 1])."""
        ...

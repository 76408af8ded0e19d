"""What the simulated participant does until its next decision."""

from __future__ import annotations

from dataclasses import dataclass

from labkit.devices.inputs import JoystickReading

__all__ = ["SimAction"]


@dataclass(frozen=True, slots=True)
class SimAction:
    """What the participant does until its next decision.

    Attributes
    ----------
    joystick : JoystickReading
        The raw axes and buttons it holds.
    pointer : tuple of float
        The cursor on the distractor screen (normalised coordinates).
    looking_at_robot : bool
        Where its eyes are: the robot (True) or the distractor screen (False).
    activity : str
        Why: ``teach``, ``answer`` (a prompt), ``glance``, ``check`` (reading the GUI after
        teaching) or ``distractor``.
    """

    joystick: JoystickReading
    pointer: tuple[float, float]
    looking_at_robot: bool
    activity: str

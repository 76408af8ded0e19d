"""The closed sets of values the commands accept, as enums: typer turns an unknown value into
an argument error that lists the choices (``--robot ur5`` → "'ur5' is not one of 'sim',
'pybullet', 'franka'"), and shell completion offers them."""

from __future__ import annotations

import enum

__all__ = ["ClockChoice", "ExportFormat", "JoystickChoice", "ParticipantChoice", "RobotChoice"]


class RobotChoice(enum.StrEnum):
    """``--robot``: the backends of :func:`labkit.devices.robot.make_robot`."""

    SIM = "sim"
    PYBULLET = "pybullet"
    FRANKA = "franka"


class JoystickChoice(enum.StrEnum):
    """``--joystick``: a gamepad through pygame, or the keyboard fallback."""

    PYGAME = "pygame"
    KEYBOARD = "keyboard"


class ParticipantChoice(enum.StrEnum):
    """``--participant``: a person, or the simulated participant."""

    HUMAN = "human"
    SIM = "sim"


class ClockChoice(enum.StrEnum):
    """``--clock``: real time, or as fast as possible (simulated participants only)."""

    WALL = "wall"
    VIRTUAL = "virtual"


class ExportFormat(enum.StrEnum):
    """``export --format``: the tables' file format."""

    CSV = "csv"
    PARQUET = "parquet"

"""The sets of values the commands accept: typer turns an unknown value into an argument error
that lists the choices (``--robot ur5`` → "'ur5' is not one of 'sim', 'franka', 'pybullet'"),
and shell completion offers them.

The closed sets are enums. ``--robot`` is open: its values are the installed robot backends
(the ``labkit.robots`` plugins), looked up only when the option is given, so ``labkit --help``
reads no package metadata.
"""

from __future__ import annotations

import enum

import typer

__all__ = ["ClockChoice", "ExportFormat", "JoystickChoice", "ParticipantChoice", "robot_option"]


def _robot_kinds() -> tuple[str, ...]:
    from labkit.devices.robot.factory import robot_kinds

    return robot_kinds()


def _check_robot(value: str) -> str:
    kinds = _robot_kinds()
    if value not in kinds:
        from labkit.plugins import install_hint

        raise typer.BadParameter(
            f"{value!r} is not one of {', '.join(repr(k) for k in kinds)} "
            f"(the installed robot backends; {install_hint('robots', value)})"
        )
    return value


def _complete_robot(incomplete: str) -> list[str]:
    return [k for k in _robot_kinds() if k.startswith(incomplete)]


def robot_option() -> str:
    """``--robot``: a backend of :func:`labkit.devices.robot.make_robot` (default ``sim``)."""
    value: str = typer.Option(
        "sim",
        "--robot",
        help="Robot backend: sim, pybullet, franka or a plugin's (`labkit plugins list`).",
        callback=_check_robot,
        autocompletion=_complete_robot,
    )
    return value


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

"""``make_robot(kind, **options)``: a robot backend by name."""

from __future__ import annotations

import importlib
import importlib.util
import inspect
from typing import Any

from labkit.devices.robot.base import Robot, RobotBase
from labkit.devices.robot.errors import BackendUnavailableError, RobotError
from labkit.devices.robot.safety import SafetyLimits

__all__ = ["ROBOT_KINDS", "make_robot"]

#: kind -> (module, class, the optional package it needs or None, how to install it)
_BACKENDS: dict[str, tuple[str, str, str | None, str]] = {
    "sim": ("labkit.devices.robot.sim", "KinematicRobot", None, ""),
    "pybullet": (
        "labkit.devices.robot.pybullet_panda",
        "PyBulletPanda",
        "pybullet",
        "pip install pybullet",
    ),
    "franka": ("labkit.devices.robot.franka", "FrankaRobot", None, ""),
}

#: The kinds :func:`make_robot` knows, the default first.
ROBOT_KINDS: tuple[str, ...] = tuple(_BACKENDS)


def make_robot(kind: str = "sim", **options: Any) -> Robot:
    """A robot backend, not yet connected.

    Parameters
    ----------
    kind : str
        ``"sim"`` (kinematic end effector, the default), ``"pybullet"`` (7-DoF Panda in
        pybullet) or ``"franka"`` (a real Panda through panda-py).
    **options
        The backend's keyword arguments. ``limits`` may be a
        :class:`~labkit.devices.robot.safety.SafetyLimits` or a mapping of its fields (as a
        protocol file gives them).

    Raises
    ------
    RobotError
        An unknown kind or option.
    BackendUnavailableError
        The kind's optional package is not installed.

    Examples
    --------
    >>> robot = make_robot("sim", limits={"max_linear_speed_mps": 0.1})
    >>> robot.kind, robot.limits.max_linear_speed_mps, robot.connected
    ('sim', 0.1, False)
    >>> make_robot("ur5")
    Traceback (most recent call last):
    ...
    labkit.devices.robot.errors.RobotError: unknown robot kind 'ur5'; expected one of 'sim', ...
    """
    if kind not in _BACKENDS:
        known = ", ".join(repr(k) for k in _BACKENDS)
        raise RobotError(f"unknown robot kind {kind!r}; expected one of {known}")
    module_name, class_name, needs, install = _BACKENDS[kind]
    if needs is not None and importlib.util.find_spec(needs) is None:
        raise BackendUnavailableError(
            f"the {kind!r} robot needs the package {needs!r}, which is not installed; "
            f"run `{install}`"
        )
    cls: type[RobotBase] = getattr(importlib.import_module(module_name), class_name)
    # A backend passes **base on to RobotBase: accept the named parameters of the chain.
    accepted = [
        name
        for klass in cls.__mro__
        if "__init__" in vars(klass)
        for name, p in inspect.signature(vars(klass)["__init__"]).parameters.items()
        if name != "self"
        and p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    ]
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise RobotError(
            f"unknown option(s) {unknown} for the {kind!r} robot; it accepts {sorted(accepted)}"
        )
    limits = options.get("limits")
    if isinstance(limits, dict):
        options["limits"] = SafetyLimits.from_mapping(limits)
    robot: Robot = cls(**options)  # type: ignore[assignment]  # RobotBase implements Robot
    return robot

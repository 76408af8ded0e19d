"""``make_robot(kind, **options)``: a robot backend by name, from the ``labkit.robots`` plugins.

Every backend, labkit's own (``sim``, ``pybullet``, ``franka``) and a plugin package's alike, is
an entry point of the group ``labkit.robots`` naming a :class:`~labkit.devices.robot.base.RobotBase`
subclass whose ``kind`` is the entry point's name (:mod:`labkit.plugins`; docs/plugins.md).
"""

from __future__ import annotations

import importlib.util
import inspect
from typing import Any

from labkit import plugins
from labkit.devices.robot.base import Robot, RobotBase
from labkit.devices.robot.errors import BackendUnavailableError, RobotError
from labkit.devices.robot.safety import SafetyLimits

__all__ = ["DEFAULT_KIND", "make_robot", "robot_class", "robot_kinds"]

#: The default kind, listed first by :func:`robot_kinds`.
DEFAULT_KIND = "sim"


def robot_kinds() -> tuple[str, ...]:
    """The installed robot backends (entry points ``labkit.robots``), the default first.

    >>> robot_kinds()[0], {"sim", "pybullet", "franka"} <= set(robot_kinds())
    ('sim', True)
    """
    found = plugins.names("robots")
    return tuple(sorted(found, key=lambda k: (k != DEFAULT_KIND, k)))


def robot_class(kind: str) -> type[RobotBase]:
    """The backend class of ``kind`` from the ``labkit.robots`` entry points.

    Raises
    ------
    RobotError
        No installed package provides ``kind``, or its entry point is not a robot class whose
        ``kind`` is the entry point's name.
    BackendUnavailableError
        The backend needs a package that is not installed (its ``requires``).
    """
    try:
        cls = plugins.load("robots", kind)
    except plugins.MissingPluginError:
        known = ", ".join(repr(k) for k in robot_kinds())
        raise RobotError(
            f"unknown robot kind {kind!r}; expected one of {known} "
            f"({plugins.install_hint('robots', kind)})"
        ) from None
    except plugins.PluginLoadError as error:
        raise RobotError(str(error)) from None
    if not (isinstance(cls, type) and issubclass(cls, RobotBase)) or cls.kind != kind:
        raise RobotError(
            f"the labkit.robots entry point {kind!r} names {cls!r}; expected a RobotBase "
            f"subclass with kind = {kind!r}; fix the plugin's entry point"
        )
    return cls


def make_robot(kind: str = "sim", **options: Any) -> Robot:
    """A robot backend, not yet connected.

    Parameters
    ----------
    kind : str
        ``"sim"`` (kinematic end effector, the default), ``"pybullet"`` (7-DoF Panda in
        pybullet), ``"franka"`` (a real Panda through panda-py) or a plugin's kind.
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
    cls = robot_class(kind)
    if cls.requires is not None and importlib.util.find_spec(cls.requires[0]) is None:
        needs, install = cls.requires
        raise BackendUnavailableError(
            f"the {kind!r} robot needs the package {needs!r}, which is not installed; "
            f"run `{install}`"
        )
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

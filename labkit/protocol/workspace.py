"""The robot's workspace: the box every start pose and goal of a protocol must lie in.

A protocol may give ``robot.workspace`` (``min`` and ``max`` corners, metres, in the robot's
base frame); without it, the box is :data:`DEFAULT_WORKSPACE_MIN` .. :data:`DEFAULT_WORKSPACE_MAX`,
which are also the robot backends' default safety limits
(:class:`labkit.devices.robot.safety.SafetyLimits`), so a protocol that validates never asks the
robot for a pose its safety stage would refuse. ``robot.min_goal_separation_m`` (default
:data:`DEFAULT_MIN_GOAL_SEPARATION_M`) is how far apart, in the task's state space (metres, with
orientation scaled by ``orientation_weight``), a task's goals must be from each other and from
its start: goals closer than that cannot be told apart by the inference.

Examples
--------
>>> Workspace().contains((0.45, -0.5, 0.4))
True
>>> Workspace().contains((0.45, -0.5, 1.4))
False
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = [
    "DEFAULT_MIN_GOAL_SEPARATION_M",
    "DEFAULT_WORKSPACE_MAX",
    "DEFAULT_WORKSPACE_MIN",
    "Workspace",
]

#: The default workspace box's corners, metres (the Panda's base frame).
DEFAULT_WORKSPACE_MIN: tuple[float, float, float] = (0.20, -0.80, 0.05)
DEFAULT_WORKSPACE_MAX: tuple[float, float, float] = (0.75, 0.30, 0.85)
#: The default minimum distance between a task's goals, and from its start, state units (m).
DEFAULT_MIN_GOAL_SEPARATION_M = 0.05


@dataclass(frozen=True, slots=True)
class Workspace:
    """An axis-aligned box, metres; ``min_goal_separation_m`` in state units (metres)."""

    min: tuple[float, float, float] = DEFAULT_WORKSPACE_MIN
    max: tuple[float, float, float] = DEFAULT_WORKSPACE_MAX
    min_goal_separation_m: float = DEFAULT_MIN_GOAL_SEPARATION_M

    @classmethod
    def from_section(cls, robot: Mapping[str, Any] | None) -> Workspace:
        """The workspace a protocol's ``robot`` section gives (the defaults where it is silent)."""
        robot = robot or {}
        box = robot.get("workspace", {})
        lo = tuple(float(v) for v in box.get("min", DEFAULT_WORKSPACE_MIN))
        hi = tuple(float(v) for v in box.get("max", DEFAULT_WORKSPACE_MAX))
        separation = robot.get("min_goal_separation_m", DEFAULT_MIN_GOAL_SEPARATION_M)
        return cls(lo, hi, float(separation))  # type: ignore[arg-type]

    def contains(self, position: Sequence[float]) -> bool:
        """Whether ``position`` (x, y, z in metres) lies inside the box (edges included)."""
        return all(
            lo <= float(v) <= hi for lo, v, hi in zip(self.min, position, self.max, strict=True)
        )

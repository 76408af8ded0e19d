"""A task's goal in words, as the experimenter says it to the participant before a trial.

In the paper the experimenter tells the participant which goal to teach; the session's terminal
shows it before every ``start``. A goal's own ``description`` in the protocol is used when it
has one; otherwise the words are built from its name and its geometry, in the robot's base
frame (x away from the robot's base, y to its left, z up; metres):

* a static goal: where it is from the task's start position, per axis
  (``0.14 m forward, 0.65 m right, 0.29 m down from the start``), and, for a task whose state
  includes orientation, the angle between the goal's orientation and the start's,
  :math:`\\theta = \\lVert \\log(R_{start}^{-1} R_{goal}) \\rVert` (``held as at the start`` below
  :data:`SAME_ORIENTATION_DEG`);
* a moving goal (a path past an obstacle): which way it passes the obstacle, from the path's
  point where it crosses the obstacle's centre plane :math:`x = c_x` (above the box, left or
  right of it, or through its opening), then where the path ends.

Examples
--------
>>> from labkit.protocol.model import bundled_protocol, load_protocol
>>> protocol = load_protocol(bundled_protocol("mullen2021"))
>>> print(goal_words(protocol.task("placing")).replace(", ", ",\\n"))
Back bottom (upright): 0.14 m forward,
0.65 m right and 0.29 m down from the start,
held as at the start
>>> print(goal_words(protocol.task("avoiding")).replace(", ", ",\\n"))
Right: passes right of the obstacle,
then ends 0.44 m forward,
0.20 m left and 0.38 m down from the start
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from labkit.protocol.rotation import angle_between
from labkit.protocol.tasks import Goal, Obstacle, Task, rotvec_from_rpy

__all__ = ["SAME_ORIENTATION_DEG", "goal_words"]

#: Below this angle (degrees) a goal's orientation is said to be the start's.
SAME_ORIENTATION_DEG = 10.0
#: An offset along an axis smaller than this (metres) is not mentioned.
_NEGLIGIBLE_M = 0.01
_AXES = (("forward", "back"), ("left", "right"), ("up", "down"))


def goal_words(task: Task, goal_id: str | None = None) -> str:
    """``task``'s goal ``goal_id`` (default: the true goal) as ``name: where it is``.

    The goal's protocol ``description``, when it has one, is the "where"; otherwise it is built
    from the geometry (see the module's docstring).
    """
    wanted = goal_id or task.true_goal
    goal = next(g for g in task.goals if g.id == wanted)
    if goal.description:
        return f"{goal.name}: {goal.description}"
    if goal.path is not None:
        return f"{goal.name}: {_moving(task, goal)}"
    return f"{goal.name}: {_static(task, goal)}"


def _offset(start: np.ndarray, point: np.ndarray) -> str:
    """Where ``point`` (x, y, z, metres) is from ``start``, per axis, in words."""
    parts = [
        f"{abs(d):.2f} m {words[0] if d > 0 else words[1]}"
        for d, words in zip(np.asarray(point[:3]) - start[:3], _AXES, strict=True)
        if abs(d) >= _NEGLIGIBLE_M
    ]
    if not parts:
        return "at the start"
    listed = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]
    return f"{listed} from the start"


def _static(task: Task, goal: Goal) -> str:
    position = goal.position if goal.position is not None else goal.target
    where = _offset(task.start_position, np.asarray(position, dtype=float))
    if not any(c.startswith("r") for c in task.state) or goal.rpy is None:
        return where
    degrees = math.degrees(
        angle_between(rotvec_from_rpy(task.start_rpy), rotvec_from_rpy(goal.rpy))
    )
    if degrees < SAME_ORIENTATION_DEG:
        return f"{where}, held as at the start"
    return f"{where}, turned {degrees:.0f}° from the start's orientation"


def _moving(task: Task, goal: Goal) -> str:
    path = np.asarray(goal.path, dtype=float)
    end = f"ends {_offset(task.start_position, path[-1])}"
    way = _past_obstacle(path, task.obstacle) if task.obstacle is not None else None
    return f"{way}, then {end}" if way else f"a path that {end}"


def _past_obstacle(path: np.ndarray, obstacle: Obstacle) -> str | None:
    """Which way ``path`` (K, 3) passes the obstacle box at its centre plane x = c_x."""
    cx, cy, cz = obstacle.center
    _, hy, hz = obstacle.half_extents
    for a, b in itertools.pairwise(path):
        if (a[0] - cx) * (b[0] - cx) > 0 or a[0] == b[0]:
            continue
        t = (cx - a[0]) / (b[0] - a[0])
        y, z = a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])
        if z > cz + hz:
            return "passes above the obstacle"
        if y > cy + hy:
            return "passes left of the obstacle"
        if y < cy - hy:
            return "passes right of the obstacle"
        return "passes through the obstacle's opening"
    return None

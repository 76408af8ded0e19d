"""The simulated robot as the participant sees it: a top view and a front view of the end
effector, the goals and the workspace, drawn in the participant's window.

With a simulated robot (``sim``, ``pybullet``) there is no arm in the room to look at, and a
person steering it would steer blind; so the participant's window draws it. It is drawn in
pygame, in the window the participant already looks at, rather than in pybullet's own GUI: the
``sim`` robot has no 3-D world at all, pybullet's viewer needs OpenGL and a second window to
arrange on the participant's display, and the two views below are enough to steer by (they are
the projections the joystick's axes move along). Only a simulated robot is drawn: with the
Franka the participant looks at the arm.

Both views are drawn as the participant at the joystick faces the robot's workspace, from
behind its base, so that every key moves the dot the way its arrow points: the robot's right
(−y) is to the right of the screen in both, forward (+x, away from the base) is up the screen in
the top view and up (+z) is up the screen in the view from behind.

Where: inside :data:`~labkit.devices.distractor.layout.GUI_PANEL`, the rectangle the game's
target never enters (in every condition), under the belief bars in the GUI condition and filling
it otherwise; so the game, and the distractor score, are the same with or without it.

* **Top view** (looking down): −y (the robot's right) to the right, x (forward) up the screen.
* **View from behind** (looking along x, from the robot's base): −y to the right, z up; shelves
  at different heights, which the top view stacks, lie apart here.

The workspace box is the frame of each view; the goals are rings with their names' initials
(goals at one place share a ring), each label beside its ring on the side facing the middle of
the view, or above or below it where rings are close; the end effector is a filled dot with a
short trail.

Examples
--------
>>> scene = RobotScene(((0.4, -0.5, 0.6),), ("Top",), (0.2, -0.8, 0.05), (0.75, 0.3, 0.85))
>>> view = RobotViewLayout((0, 0, 400, 200))
>>> view.top_px(scene, (0.2, -0.8, 0.05))   # nearest the base, furthest right: bottom right
(192, 192)
>>> view.behind_px(scene, (0.2, 0.3, 0.85))  # furthest left, highest: top left of its view
(208, 8)
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

__all__ = [
    "RobotScene",
    "RobotViewLayout",
    "draw_robot_view",
    "goal_labels",
    "initials",
    "label_spots",
]

_FRAME = (90, 98, 115)
_BACK = (34, 37, 45)
_GOAL = (230, 200, 90)
_EFFECTOR = (90, 220, 140)
_TRAIL = (60, 130, 95)
_LABEL = (170, 175, 185)
_PAD = 8
_RING = 7  # a goal's ring radius, pixels


@dataclass(frozen=True, slots=True)
class RobotScene:
    """What a trial's robot view shows besides the end effector (metres, the robot's base frame).

    Attributes
    ----------
    goals : tuple of (x, y, z)
        The goals' positions.
    goal_names : tuple of str
    box_min, box_max : (x, y, z)
        The workspace box.
    """

    goals: tuple[tuple[float, float, float], ...]
    goal_names: tuple[str, ...]
    box_min: tuple[float, float, float]
    box_max: tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class RobotViewLayout:
    """The two views side by side in ``rect`` (``(left, top, width, height)``, pixels)."""

    rect: tuple[int, int, int, int]

    def _view(self, index: int) -> tuple[int, int, int, int]:
        left, top, width, height = self.rect
        half = width // 2
        return (left + index * half + _PAD, top + _PAD, half - 2 * _PAD, height - 2 * _PAD)

    def _map(
        self, index: int, u: float, v: float, u_lim: tuple[float, float], v_lim: tuple[float, float]
    ) -> tuple[int, int]:
        left, top, width, height = self._view(index)
        fu = (u - u_lim[0]) / ((u_lim[1] - u_lim[0]) or 1.0)
        fv = (v - v_lim[0]) / ((v_lim[1] - v_lim[0]) or 1.0)
        return (round(left + fu * width), round(top + (1.0 - fv) * height))

    def top_px(self, scene: RobotScene, xyz: tuple[float, float, float]) -> tuple[int, int]:
        """Where ``xyz`` is in the top view (−y right, x up)."""
        lo, hi = scene.box_min, scene.box_max
        return self._map(0, -xyz[1], xyz[0], (-hi[1], -lo[1]), (lo[0], hi[0]))

    def behind_px(self, scene: RobotScene, xyz: tuple[float, float, float]) -> tuple[int, int]:
        """Where ``xyz`` is in the view from behind the base (−y right, z up)."""
        lo, hi = scene.box_min, scene.box_max
        return self._map(1, -xyz[1], xyz[2], (-hi[1], -lo[1]), (lo[2], hi[2]))

    def frames(self) -> tuple[tuple[int, int, int, int], tuple[int, int, int, int]]:
        """The two views' rectangles, pixels."""
        return self._view(0), self._view(1)


def initials(name: str) -> str:
    """A goal's short label: the first letter of each word, punctuation left out.

    >>> initials("Back bottom (upright)")
    'BBU'
    """
    letters = [next((c for c in word if c.isalnum()), "") for word in name.split()]
    return "".join(letters).upper()[:3]


def goal_labels(
    scene: RobotScene, to_px: Callable[[RobotScene, tuple[float, float, float]], tuple[int, int]]
) -> list[tuple[tuple[int, int], str]]:
    """Each ring of a view and its label: goals drawn at the same pixel (the same shelf,
    another orientation) share one ring, their initials joined, instead of overprinting.

    >>> scene = RobotScene(((0.4, -0.5, 0.6), (0.4, -0.5, 0.6), (0.4, 0.1, 0.6)),
    ...                    ("Front (upright)", "Front (side)", "Left"), (0, -1, 0), (1, 1, 1))
    >>> goal_labels(scene, RobotViewLayout((0, 0, 400, 200)).top_px)
    [((146, 118), 'FU FS'), ((91, 118), 'L')]
    """
    rings: dict[tuple[int, int], list[str]] = {}
    for xyz, name in zip(scene.goals, scene.goal_names, strict=True):
        rings.setdefault(to_px(scene, xyz), []).append(initials(name))
    return [(centre, " ".join(labels)) for centre, labels in rings.items()]


def label_spots(
    centres: list[tuple[int, int]], sizes: list[tuple[int, int]], frame: tuple[int, int, int, int]
) -> list[tuple[int, int]]:
    """Where each ring's label goes (its top-left corner, pixels): beside the ring on the side
    facing the middle of the view (so it stays inside the frame), else above it, else below,
    whichever first overlaps neither another ring nor a label already placed.

    >>> label_spots([(100, 50), (130, 50)], [(40, 16), (40, 16)], (0, 0, 200, 100))
    [(80, 26), (110, 58)]
    """
    rings = [(x - _RING, y - _RING, 2 * _RING, 2 * _RING) for x, y in centres]
    placed: list[tuple[int, int, int, int]] = []
    spots = []
    for k, ((x, y), (w, h)) in enumerate(zip(centres, sizes, strict=True)):
        side = x - _RING - 2 - w if x > frame[0] + frame[2] // 2 else x + _RING + 2
        candidates = [
            (side, y - h // 2),
            (x - w // 2, y - _RING - 1 - h),
            (x - w // 2, y + _RING + 1),
        ]
        others = placed + [r for i, r in enumerate(rings) if i != k]
        spot = next(
            (c for c in candidates if not any(_overlap((*c, w, h), r) for r in others)),
            candidates[0],
        )
        placed.append((*spot, w, h))
        spots.append(spot)
    return spots


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def draw_robot_view(
    surface: Any,
    font: Any,
    layout: RobotViewLayout,
    scene: RobotScene,
    effector: tuple[float, float, float] | None,
    trail: deque[tuple[float, float, float]],
) -> None:
    """Draw both views of ``scene`` with the end effector at ``effector`` (metres)."""
    import pygame

    pygame.draw.rect(surface, _BACK, layout.rect, border_radius=6)
    for frame, title in zip(
        layout.frames(), ("Robot from above", "Robot from behind"), strict=True
    ):
        pygame.draw.rect(surface, _FRAME, frame, 1)
        surface.blit(font.render(title, True, _LABEL), (frame[0] + 4, frame[1] + 2))
    for index, to_px in enumerate((layout.top_px, layout.behind_px)):
        frame = layout.frames()[index]
        rings = goal_labels(scene, to_px)
        texts = [font.render(label, True, _GOAL) for _, label in rings]
        sizes = [(text.get_width(), text.get_height()) for text in texts]
        spots = label_spots([centre for centre, _ in rings], sizes, frame)
        for (centre, _), text, spot in zip(rings, texts, spots, strict=True):
            pygame.draw.circle(surface, _GOAL, centre, _RING, 2)
            surface.blit(text, spot)
        points = [to_px(scene, p) for p in trail]
        if len(points) > 1:
            pygame.draw.lines(surface, _TRAIL, False, points, 2)
        if effector is not None:
            pygame.draw.circle(surface, _EFFECTOR, to_px(scene, effector), 6)

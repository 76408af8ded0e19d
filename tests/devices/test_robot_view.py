"""The simulated robot's view on the participant's screen moves the way the keys point.

Walking issue 25 with a person at the keyboard: → ("translation: right") moved the end
effector's dot *down* in "Robot from above" and *left* in "Robot from the front", and ↑
("forward, away from the robot's base") moved it right. Steering by the views, every key went
the wrong way. Here each arrow key of the keyboard fallback goes through the bundled protocol's
own joystick mapping (the velocity the robot would be commanded) and then through the view's
projection: the dot must move the way the key's arrow points.
"""

from __future__ import annotations

import numpy as np
import pytest

from labkit.devices.distractor.robot_view import RobotScene, RobotViewLayout
from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.devices.keyboard import GAMEPAD_AXES
from labkit.protocol.model import bundled_protocol, load_protocol

# The keyboard fallback: → is the left stick's x at +1, ↑ its y at -1 (a gamepad's stick
# pushed away reads negative), Shift + ↑ the right stick's y at -1.
KEYS = {
    "Right": ("left_x", 1.0),
    "Left": ("left_x", -1.0),
    "Up": ("left_y", -1.0),
    "Down": ("left_y", 1.0),
    "Shift+Up": ("right_y", -1.0),
    "Shift+Down": ("right_y", 1.0),
}

# (screen dx sign, screen dy sign) per view, screen y growing downwards; 0: must not move.
EXPECTED = {
    "Right": {"top": (1, 0), "behind": (1, 0)},
    "Left": {"top": (-1, 0), "behind": (-1, 0)},
    "Up": {"top": (0, -1), "behind": (0, 0)},
    "Down": {"top": (0, 1), "behind": (0, 0)},
    "Shift+Up": {"top": (0, 0), "behind": (0, -1)},
    "Shift+Down": {"top": (0, 0), "behind": (0, 1)},
}


@pytest.mark.parametrize("key", sorted(KEYS))
def test_each_arrow_key_moves_the_robots_dot_the_way_it_points(key: str) -> None:
    protocol = load_protocol(bundled_protocol("mullen2021"))
    task = protocol.task("sorting")
    mapping = JoystickMapping.from_protocol(protocol.joystick, task.state, 0.2)
    axis, value = KEYS[key]
    axes = [0.0] * len(GAMEPAD_AXES)
    axes[GAMEPAD_AXES.index(axis)] = value
    velocity = mapping.map(JoystickReading(tuple(axes), (False,) * 8), "translation")[:3]
    assert np.linalg.norm(velocity) > 0, f"{key} commands no motion under mullen2021"

    box = protocol.workspace
    scene = RobotScene((), (), _xyz(np.asarray(box.min)), _xyz(np.asarray(box.max)))
    layout = RobotViewLayout((0, 0, 400, 200))
    start = np.array([float(v) for v in task.start_position[:3]])
    end = start + 1.0 * velocity  # one second of full deflection
    for view, project in (("top", layout.top_px), ("behind", layout.behind_px)):
        x0, y0 = project(scene, _xyz(start))
        x1, y1 = project(scene, _xyz(end))
        moved = (int(np.sign(x1 - x0)), int(np.sign(y1 - y0)))
        assert moved == EXPECTED[key][view], (
            f"{key} moved the dot by {(x1 - x0, y1 - y0)} px in the {view} view"
        )


def _xyz(point: np.ndarray) -> tuple[float, float, float]:
    return (float(point[0]), float(point[1]), float(point[2]))

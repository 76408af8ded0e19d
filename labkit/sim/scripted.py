"""Scripted input as a participant: a function of the robot's state drives the joystick.

For calibrating a protocol (``labkit bench calibration``) and for tests: ``f(t_s, s, goals) ->
a_h`` is held on :data:`STATE_STICK`, an ideal stick whose axes are the state's components.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.errors import SimError
from labkit.protocol.model import AxisMap, JoystickConfig
from labkit.sim.action import SimAction

if TYPE_CHECKING:
    from labkit.protocol.model import Condition
    from labkit.protocol.tasks import Task
    from labkit.study.participant import ParticipantView

__all__ = ["STATE_STICK", "ScriptedHands", "ScriptedInput"]

#: ``f(t_s, s, goals) -> a_h``: scripted human input, state units per second.
ScriptedInput = Callable[[float, np.ndarray, np.ndarray], np.ndarray]

#: An ideal input device for scripted input: axis k drives state component k (x, y, z, rx, ry,
#: rz) with no deadband and no mode switch, so a scripted 6-D a_h reaches the loop unchanged
#: (a person's gamepad switches between translation and rotation).
STATE_STICK = JoystickConfig(
    axis_deadband=0.0,
    translation=tuple(AxisMap(k, c) for k, c in enumerate(("x", "y", "z", "rx", "ry", "rz"))),
    rotation=(),
    mode_button=None,
    stop_button=0,
)


class ScriptedHands:
    """Scripted input as the trial loop's simulated participant.

    The loop calls :meth:`act` on every tick (there is no ``next_decision_s``); the script sees
    the robot's state and the goals' current targets in the view, and its a_h is held on the
    :data:`STATE_STICK` (the loop must run with that joystick configuration, as
    :func:`dry_run` does). The cursor rests at the screen's centre.

    Parameters
    ----------
    script : callable
        ``f(t_s, s, goals) -> a_h``, state units per second (clipped to ``max_speed``).
    max_speed : float
        The protocol's ``autonomy.max_speed``, m/s at full deflection.
    """

    activity = "script"
    #: It decides on every tick.
    next_decision_s = -math.inf

    def __init__(self, script: ScriptedInput, max_speed: float) -> None:
        self._script = script
        self._max_speed = max_speed
        self._mapping: JoystickMapping | None = None
        self._buttons: tuple[bool, ...] = ()

    def begin_trial(self, task: Task, condition: Condition) -> None:
        """Map the task's state components onto the stick's axes."""
        self._mapping = JoystickMapping.from_protocol(STATE_STICK, task.state, self._max_speed)
        self._buttons = self._mapping.buttons_for()

    def end_trial(self, final_state: np.ndarray | None = None) -> None:
        """Nothing to close: a script keeps no state between trials."""

    def act(self, t_s: float, view: ParticipantView) -> SimAction:
        """The stick held at the script's a_h for trial time ``t_s``."""
        if self._mapping is None:
            raise SimError(
                "ScriptedHands.act was called before begin_trial; the trial loop "
                "calls begin_trial first: run it through dry_run or run_trial"
            )
        a_h = np.asarray(self._script(t_s, view.s, view.goals), dtype=float)
        reading = JoystickReading(self._mapping.axes_for(a_h), self._buttons)
        return SimAction(reading, (0.5, 0.5), True, self.activity)

"""What the simulated participant is shown each tick, and what it does in return."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from labkit.devices.inputs import JoystickReading
from labkit.feedback.views import GuiView, HapticCue

__all__ = ["ParticipantView", "SimAction"]


@dataclass(frozen=True, slots=True)
class ParticipantView:
    """Everything the participant *could* perceive at one moment.

    The trial loop fills in what the condition shows; the participant then perceives only the
    part its attention allows (the AR overlay only while looking at the robot, the GUI only while
    looking at the distractor screen, a haptic cue anywhere).

    Attributes
    ----------
    s : numpy.ndarray
        Shape (D,): the robot's state (the participant sees the robot when it looks at it).
    goals : numpy.ndarray
        Shape (G, D): the goals' current targets (the participant knows where its goal is).
    ar_belief : numpy.ndarray or None
        Shape (G,): the AR overlay's per-goal belief (its opacity), or None without an AR
        channel.
    gui : GuiView or None
        The latest GUI content, or None without a GUI channel.
    haptic : HapticCue or None
        The latest haptic cue played (it stays here after it ended), or None.
    distractor_target : tuple of float
        The distractor target's centre, normalised screen coordinates.
    distractor_radius : float
        Its radius, normalised screen units.
    """

    s: np.ndarray
    goals: np.ndarray
    ar_belief: np.ndarray | None = None
    gui: GuiView | None = None
    haptic: HapticCue | None = None
    distractor_target: tuple[float, float] = (0.5, 0.5)
    distractor_radius: float = 0.05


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

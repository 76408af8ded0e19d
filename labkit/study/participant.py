"""The participant contract: what the trial loop shows a participant and what it asks back.

The trial loop drives a simulated participant through these types only; :mod:`labkit.sim`
implements them (structurally: it never imports the study layer), and whoever runs a session
with a simulated participant (the CLI, the demo's caller) hands its factory down, so the study
layer never imports :mod:`labkit.sim` either.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from labkit.devices.views import GuiView, HapticCue
from labkit.json_value import JsonObject

if TYPE_CHECKING:
    from labkit.devices.inputs import JoystickReading
    from labkit.protocol.model import Condition
    from labkit.protocol.model import Protocol as StudyProtocol
    from labkit.protocol.questionnaire import Item
    from labkit.protocol.tasks import Task

__all__ = [
    "Participant",
    "ParticipantAction",
    "ParticipantFactory",
    "ParticipantView",
    "Respondent",
    "SimulatedSubject",
]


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

    s: NDArray[np.float64]
    goals: NDArray[np.float64]
    ar_belief: NDArray[np.float64] | None = None
    gui: GuiView | None = None
    haptic: HapticCue | None = None
    distractor_target: tuple[float, float] = (0.5, 0.5)
    distractor_radius: float = 0.05


class ParticipantAction(Protocol):
    """What a participant does until its next decision (``labkit.sim.SimAction``)."""

    @property
    def joystick(self) -> JoystickReading:
        """The raw axes and buttons it holds."""
        ...

    @property
    def pointer(self) -> tuple[float, float]:
        """The cursor on the distractor screen, normalised coordinates."""
        ...

    @property
    def looking_at_robot(self) -> bool:
        """Whether its eyes are on the robot (else on the distractor screen)."""
        ...


@runtime_checkable
class Participant(Protocol):
    """A simulated participant as the trial loop drives it.

    The loop calls :meth:`begin_trial`, then :meth:`act` whenever the trial time reaches
    :attr:`next_decision_s` (holding the returned action in between), then :meth:`end_trial`.
    """

    @property
    def next_decision_s(self) -> float:
        """Trial time of its next decision, seconds (``-inf``: every tick)."""
        ...

    def begin_trial(self, task: Task, condition: Condition) -> None:
        """Start a trial of ``task`` under ``condition``."""
        ...

    def act(self, t_s: float, view: ParticipantView) -> ParticipantAction:
        """Decide, at trial time ``t_s`` seconds, from what it could perceive (``view``)."""
        ...

    def end_trial(self, final_state: NDArray[np.float64] | None = None) -> None:
        """Close the trial; ``final_state`` is where the robot ended."""
        ...


class Respondent(Protocol):
    """A simulated participant as the session asks it the questionnaire."""

    def answer(self, item: Item, condition_id: str | None = None) -> int:
        """The answer (1..points) to ``item`` about condition ``condition_id``."""
        ...

    def comment(self, condition_id: str | None = None) -> str:
        """A free-text comment about the condition."""
        ...

    def memory(self) -> JsonObject:
        """What it remembers of the session so far (JSON-able), stored after every trial."""
        ...

    def remember(self, memory: JsonObject) -> None:
        """Take back a stored :meth:`memory` when a session resumes in a new process."""
        ...


class SimulatedSubject(Participant, Respondent, Protocol):
    """A simulated participant through a whole session: trials and questionnaires."""


#: ``factory(protocol, enrolment_index, seed)``: the simulated participant of a session
#: (``labkit.sim.SimulatedParticipant.from_protocol``).
ParticipantFactory = Callable[["StudyProtocol", int, int], SimulatedSubject]

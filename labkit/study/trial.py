"""What a trial is: which one to run (:class:`TrialSpec`), on what (:class:`TrialDevices`), and
how it went (:class:`TrialResult`); the end reasons and the stop request.

The value types of :mod:`labkit.study.trial_loop` and :mod:`labkit.study.trial_controller`.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Protocol

from labkit.devices.ar_sink import ARSink
from labkit.devices.distractor import DistractorGame
from labkit.devices.distractor.game import DistractorScore
from labkit.devices.distractor.process import ScreenMessage
from labkit.devices.distractor.robot_view import RobotScene
from labkit.devices.inputs import JoystickDevice, PointerDevice
from labkit.devices.robot.base import Robot
from labkit.devices.views import GuiView
from labkit.devices.wristband import Wristband
from labkit.errors import StudyError
from labkit.protocol.model import Protocol as StudyProtocol
from labkit.record.recorder import Payload, RecordingSummary
from labkit.study.participant import Participant

__all__ = [
    "ABORTS",
    "END_REASONS",
    "ClosingRecorder",
    "ExternalScreen",
    "Recorder",
    "StopRequest",
    "TrialDevices",
    "TrialError",
    "TrialResult",
    "TrialSpec",
]

#: Why a trial ends (the ledger's ``EndReason`` values the loop itself records). The first two
#: are the protocol's end conditions; ``experimenter`` is the experimenter's key; the last
#: three come with a :class:`StopRequest` from another command (a withdrawal, an exclusion,
#: any other request to stop the session).
END_REASONS = (
    "goal_reached",
    "time_limit",
    "experimenter",
    "stop_button",
    "joystick_lost",
    "deadline_missed",
    "withdrawn",
    "excluded",
    "interrupted",
)
#: The end reasons the ledger marks as an aborted trial: the protocol says the stop button
#: aborts the trial (the robot stops; the trial is run again).
ABORTS = frozenset(
    {"stop_button", "joystick_lost", "deadline_missed", "withdrawn", "excluded", "interrupted"}
)


class TrialError(StudyError):
    """A trial that cannot start as asked (missing device, unknown task or condition)."""


class Recorder(Protocol):
    """What the loop needs from :class:`~labkit.record.recorder.TrialRecorder`."""

    def write(self, topic: str, log_time_ns: int, payload: Payload) -> None: ...

    def write_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None: ...


class ClosingRecorder(Recorder, Protocol):
    """A :class:`Recorder` the loop closes at the trial's end (``close_recorder=True``)."""

    def close(self) -> RecordingSummary | None:
        """Finish the recording; its summary (``None``: nothing was written to a file)."""
        ...


class ExternalScreen(Protocol):
    """A distractor screen that runs its own game (``ScreenProcess``), as the loop drives it."""

    def start_trial(self, *names: str | int) -> None:
        """Start the trial's game, its path seeded by ``names``."""
        ...

    def poll(self) -> list[ScreenMessage]:
        """The frames and scores drawn since the last poll."""
        ...

    def stop(self, timeout_s: float = 5.0) -> DistractorScore:
        """End the game; its final score."""
        ...

    def show_gui(self, view: GuiView | None) -> None:
        """Draw the GUI condition's view (``None``: clear it)."""
        ...

    def show_robot_scene(self, scene: RobotScene | None) -> None:
        """Draw a simulated robot's goals and workspace (``None``: no robot view)."""
        ...

    def show_robot(self, xyz: tuple[float, float, float]) -> None:
        """The simulated robot's end effector is at ``xyz`` (metres)."""
        ...


class StopRequest:
    """A thread-safe request to end the trial (the experimenter's key, a signal handler).

    Examples
    --------
    >>> stop = StopRequest()
    >>> stop.requested, stop.set("experimenter pressed s"), stop.requested, stop.reason
    (False, None, True, 'experimenter pressed s')
    >>> stop.end_reason
    'experimenter'
    """

    def __init__(self) -> None:
        self._event = threading.Event()
        self.reason = ""
        self.end_reason = "experimenter"

    def set(self, reason: str = "experimenter stop", end_reason: str = "experimenter") -> None:
        """Ask the loop to end at its next tick (callable from any thread).

        ``end_reason`` (one of :data:`END_REASONS`) is how the trial's end event says it
        ended: ``experimenter`` (a complete trial), or ``withdrawn``, ``excluded`` or
        ``interrupted`` for a session stopped by another command (an aborted trial).
        """
        if end_reason not in END_REASONS:
            raise ValueError(f"end_reason must be one of {END_REASONS}; found {end_reason!r}")
        self.reason, self.end_reason = reason, end_reason
        self._event.set()

    @property
    def requested(self) -> bool:
        """Whether a stop was asked for."""
        return self._event.is_set()


@dataclass(frozen=True)
class TrialSpec:
    """Which trial to run.

    Attributes
    ----------
    protocol : Protocol
        The loaded protocol (``labkit.protocol.model.load_protocol``).
    task_id, condition_id : str
        The task and the condition.
    seed : int
        The trial's seed (the distractor's path and simulated devices derive from it).
    practice : bool
        A familiarisation trial (recorded alike, marked in the start event).
    time_limit_s : float or None
        Overrides the task's time limit (familiarisation: the protocol's maximum).
    end_at_goal : bool
        End when the true goal is reached (familiarisation may keep going).
    names : tuple
        Extra component names for the seeds (participant, trial number...), so two trials of
        one session draw different distractor paths.
    """

    protocol: StudyProtocol
    task_id: str
    condition_id: str
    seed: int = 0
    practice: bool = False
    time_limit_s: float | None = None
    end_at_goal: bool = True
    names: tuple[str | int, ...] = ()


@dataclass
class TrialDevices:
    """The devices of a trial. The caller connects and closes them; the loop only uses them.

    Either ``participant`` (simulated: drives joystick and cursor) or ``joystick`` (a person; and
    ``pointer`` for the in-loop distractor) must be given.

    Attributes
    ----------
    robot : Robot
        A connected robot (``labkit.devices.robot.make_robot``); reset to the task's start pose by
        the loop.
    joystick, pointer : JoystickDevice, PointerDevice, optional
        A person's input devices.
    participant : Participant, optional
        The simulated participant (:class:`~labkit.study.participant.Participant`).
    wristband : Wristband, optional
        Needed by conditions with the haptic channel.
    ar_sink : ARSink, optional
        Receives AR frames (conditions with the AR channel).
    gui_screen : callable, optional
        ``gui_screen(view)`` draws the GUI view on the distractor screen (GUI condition).
    distractor : DistractorGame, optional
        The in-loop distractor model; by default one is made from the protocol and the seed.
    screen : object, optional
        An external distractor screen (``ScreenProcess``): the loop starts its trial's game
        (``start_trial``), records what its ``poll()`` returns instead of stepping a model, and
        stops it at the end. Pass its ``show_gui`` as ``gui_screen``.
    """

    robot: Robot
    joystick: JoystickDevice | None = None
    pointer: PointerDevice | None = None
    participant: Participant | None = None
    wristband: Wristband | None = None
    ar_sink: ARSink | None = None
    gui_screen: Callable[[GuiView], None] | None = None
    distractor: DistractorGame | None = None
    screen: ExternalScreen | None = None


@dataclass(frozen=True)
class TrialResult:
    """How a trial went.

    Attributes
    ----------
    end_reason : str
        One of :data:`END_REASONS`.
    aborted : bool
        The trial did not end by its protocol (stop button, lost joystick, missed deadlines); the
        ledger marks it ``aborted`` and the session offers to run it again.
    detail : str
        Free text about the end (the stop request's reason, the deadline rule broken).
    ticks : int
        Control ticks run.
    start_ns, end_ns : int
        Session-clock times of the first and last tick.
    duration_s : float
        Trial time from the first to the last tick, seconds.
    lateness : dict
        Tick lateness statistics (``p50_ns``, ``p99_ns``, ``p999_ns``, ``max_ns``, ``over_5ms``,
        ``skipped``; zeros under the virtual clock).
    metrics : dict
        Per-trial measures (:data:`labkit.record.measures.MEASURES`): ``interaction_time_s``,
        ``final_belief_true_goal``, ``teaching_efficiency``, ``distractor_score``,
        ``prompt_count``, ``distance_to_goal_m``; and ``forgetting_applied``.
    final_belief : tuple of float
        The belief at the end.
    recording : RecordingSummary or None
        The recorder's summary when the loop closed it (``close_recorder=True``).
    device_faults : tuple of (str, str, int, str)
        Faults of devices that did not stop the trial (``(device, code, log_time_ns,
        detail)``; the wristband's): the session records them and marks the trial degraded.
    """

    end_reason: str
    aborted: bool
    detail: str
    ticks: int
    start_ns: int
    end_ns: int
    duration_s: float
    lateness: dict[str, int]
    metrics: dict[str, float | int | bool | None]
    final_belief: tuple[float, ...]
    recording: RecordingSummary | None = None
    device_faults: tuple[tuple[str, str, int, str], ...] = ()

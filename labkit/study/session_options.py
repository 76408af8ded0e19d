"""How to run a session: :class:`SessionOptions`, and what a session needs of a live server.

The options are plain data, checked once when they are made, so that a script and the CLI get
the same refusals ("a person cannot take part on a virtual clock") before anything is opened.
They live apart from the runner so that the devices (:mod:`labkit.study.session_devices`) and
the checks before a session (:mod:`labkit.preflight`) can take them typed without importing the
interactive runner.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Protocol

from labkit.devices.wristband_serial import parse_port_spec
from labkit.errors import StudyError
from labkit.study.participant import ParticipantFactory
from labkit.study.simulated_devices import PERCEIVED_CHANNELS
from labkit.study.trial import Recorder

__all__ = [
    "CLOCKS",
    "PARTICIPANT_KINDS",
    "HeadsetStatus",
    "LiveLink",
    "SessionOptions",
    "refuse_live_off_the_wall_clock",
]

CLOCKS = ("wall", "virtual")
PARTICIPANT_KINDS = ("human", "sim")


class HeadsetStatus(Protocol):
    """The part of the live server's status the devices check reports (``LiveStatus``)."""

    @property
    def page_url(self) -> str:
        """The headset page's address."""
        ...

    @property
    def headset_connected(self) -> bool:
        """Whether a headset is connected now."""
        ...

    @property
    def calibrated(self) -> bool:
        """Whether the headset's calibration is in use."""
        ...

    @property
    def calibration_rms_m(self) -> float | None:
        """The calibration's RMS residual, metres."""
        ...


class LiveLink(Protocol):
    """What a session needs from the live server (``labkit.live.LiveServer``; the CLI makes it,
    so the study layer does not depend on the live package)."""

    def begin_trial(
        self,
        write: Callable[[str, int, Mapping[str, object] | bytes], None],
        clock_ns: Callable[[], int],
    ) -> None:
        """Record the clients' echoes and calibration with ``write``, stamped on ``clock_ns``."""

    def tap(self, recorder: Recorder) -> Recorder:
        """``recorder`` wrapped so that every message written is also published live."""
        ...

    def end_trial(self) -> None:
        """Stop recording into the trial's file (it is about to close)."""

    def status(self) -> HeadsetStatus:
        """The headset's state for the devices check."""
        ...


def refuse_live_off_the_wall_clock(clock_kind: str) -> None:
    """Raise :class:`StudyError` unless a session on ``clock_kind`` may be served live.

    The one statement of the rule: :class:`SessionOptions` applies it when given a live link,
    and ``session run --live`` before it starts the server.
    """
    if clock_kind != "wall":
        raise StudyError(
            "--live needs a wall-clock session (a virtual clock runs faster "
            "than anyone could watch); add --clock wall or drop --live"
        )


@dataclass(frozen=True)
class SessionOptions:
    """How to run a session.

    Attributes
    ----------
    robot : str
        Robot backend: ``sim`` (kinematic, default), ``pybullet`` or ``franka``.
    participant : str
        ``human`` (joystick, mouse, questionnaire at the terminal) or ``sim`` (the simulated
        participant drives joystick and mouse and answers the questionnaire).
    clock : str or None
        ``virtual`` (as fast as possible; the default with a simulated participant) or ``wall``
        (real time; the default with a person).
    yes : bool
        Skip the experimenter's confirmations (dry runs and tests).
    familiarisation : bool
        Run each condition's familiarisation (a practice trial) before its trials.
    seed : int or None
        The session's seed; by default derived from the study and participant for simulated
        participants (reproducible) and drawn at random for people. Always recorded.
    joystick : str
        ``pygame`` (a gamepad) or ``keyboard`` (the fallback), for a person.
    window : bool
        Open the distractor window for a person (``False``: a model without a screen).
    fullscreen : bool
        Open the distractor window full screen.
    realtime : bool
        Run wall-clock trials under ``SCHED_FIFO`` where the process is permitted
        (:mod:`labkit.study.realtime`); each trial's start event records whether it did.
    wristband : str
        Where the haptic prompts go: ``sim`` (the twin, default) or the serial port of a
        wristband with labkit's firmware, ``PORT[@BAUD]`` (``/dev/rfcomm0``; needs the wall
        clock). Recorded with the session and in every trial file's metadata.
    simulated : ParticipantFactory or None
        With ``participant="sim"``: builds the simulated participant
        (``labkit.sim.SimulatedParticipant.from_protocol``). The caller hands it down, so the
        study layer never imports :mod:`labkit.sim`.
    live : LiveLink or None
        A started live server (``labkit.live.LiveServer``, from ``session run --live``): every
        recorded message is also offered to it, and it records the headset's echoes and
        calibration in the trial's file. Wall-clock sessions only.
    accept_timing : bool
        Run although this PC failed the timing check of :func:`labkit.preflight.run_preflight`
        (recorded in the ledger and each start event).
    sim_params_sha256 : str or None
        The sha256 of the parameters file ``simulated`` draws from (``--sim-params``); it is
        recorded in the session's provenance.
    allow_simulated : frozenset of str
        The perceived channels (``ar``, ``haptic``) whose simulated twin a person's session may
        use (``--allow-simulated ar,haptic``); without it the session is refused
        (:mod:`labkit.study.simulated_devices`). Recorded as a deviation in the ledger.
    """

    robot: str = "sim"
    participant: str = "human"
    clock: str | None = None
    yes: bool = False
    familiarisation: bool = True
    seed: int | None = None
    joystick: str = "pygame"
    window: bool = True
    fullscreen: bool = False
    realtime: bool = True
    simulated: ParticipantFactory | None = None
    live: LiveLink | None = None
    accept_timing: bool = False
    sim_params_sha256: str | None = None
    wristband: str = "sim"
    allow_simulated: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        unknown = sorted(set(self.allow_simulated) - set(PERCEIVED_CHANNELS))
        if unknown:
            raise StudyError(
                f"allow_simulated takes {', '.join(PERCEIVED_CHANNELS)}; got {', '.join(unknown)}"
            )
        if self.allow_simulated and self.participant != "human":
            raise StudyError(
                "--allow-simulated is for a person's session: a simulated participant "
                "perceives through the twins anyway; drop it"
            )
        if self.participant not in PARTICIPANT_KINDS:
            raise StudyError(
                f"--participant must be one of {', '.join(PARTICIPANT_KINDS)}; "
                f"got {self.participant!r}"
            )
        if self.clock is not None and self.clock not in CLOCKS:
            raise StudyError(f"--clock must be one of {', '.join(CLOCKS)}; got {self.clock!r}")
        if self.participant == "sim" and self.simulated is None:
            raise StudyError(
                "a simulated session needs the simulated participant's factory: "
                "SessionOptions(participant='sim', "
                "simulated=labkit.sim.SimulatedParticipant.from_protocol)"
            )
        if self.wristband != "sim":
            parse_port_spec(self.wristband)  # a malformed PORT@BAUD: one clear error now
            if self.clock_kind != "wall":
                raise StudyError(
                    f"a serial wristband ({self.wristband}) plays in real time; "
                    "run the session with --clock wall (or --wristband sim)"
                )
        if self.participant == "human" and self.clock_kind == "virtual":
            raise StudyError(
                "a person cannot take part on a virtual clock; use --clock wall "
                "or --participant sim"
            )
        if self.live is not None:
            refuse_live_off_the_wall_clock(self.clock_kind)

    @property
    def clock_kind(self) -> str:
        """The clock this session runs on."""
        return self.clock or ("virtual" if self.participant == "sim" else "wall")

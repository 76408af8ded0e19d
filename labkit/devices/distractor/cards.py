"""What the participant's screen shows when no game is playing: one card per phase of a session.

The screen is never left on a stale frame (a trial's last frame, a red "please guide it"
banner): every phase of a session has its own card, and the session says which is due.

=================  ==============================================================================
phase              what the participant sees
=================  ==============================================================================
``waiting``        "Please wait": the window is open, the experimenter prepares the session
``get_ready``      the next trial's number, its instruction card (the protocol's
                   ``tasks[].instruction``: text and an optional image) and, before a practice
                   trial, every key binding
``running``        the game (and, in the GUI condition, the belief panel): no card
``stopped``        "The robot has stopped": a trial ended early (the stop button, a lost
                   joystick...); the robot is at rest
``between``        "Trial done": the trial ended, the next one is being prepared
``questionnaire``  the questionnaire, item k of n (:class:`ScreenQuestion`), or a note that it is
                   answered with the experimenter
``break``          "Break": one condition is over, the next starts soon
``done``           "Thank you": the session is complete
=================  ==============================================================================

Cards are plain values that cross to the screen process (they pickle). :func:`key_bindings`
lists the keys (or gamepad controls) of the protocol's joystick section in words.

Examples
--------
>>> card = PhaseCard.of("stopped")
>>> card.title
'The robot has stopped'
>>> PhaseCard.of("dancing")
Traceback (most recent call last):
...
labkit.errors.DeviceError: unknown screen phase 'dancing'; expected one of waiting, get_ready, \
running, stopped, between, questionnaire, break, done
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from labkit.devices.joystick_mapping import JoystickSpec
from labkit.devices.keyboard import NOT_USED
from labkit.devices.keyboard import key_bindings as keyboard_bindings
from labkit.errors import DeviceError

__all__ = ["PHASES", "PhaseCard", "ScreenQuestion", "key_bindings"]

#: The phases of a session, in the order a session meets them.
PHASES = (
    "waiting",
    "get_ready",
    "running",
    "stopped",
    "between",
    "questionnaire",
    "break",
    "done",
)

_DEFAULTS: dict[str, tuple[str, tuple[str, ...]]] = {
    "waiting": ("Please wait", ("The experimenter is preparing the next part.",)),
    "get_ready": ("Get ready", ("The experimenter will start the trial.",)),
    "running": ("", ()),
    "stopped": (
        "The robot has stopped",
        ("The trial ended early and the robot is at rest.", "Please wait for the experimenter."),
    ),
    "between": ("Trial done", ("Please wait: the next trial is being prepared.",)),
    "questionnaire": (
        "Questionnaire",
        ("Please answer the questions with the experimenter.",),
    ),
    "break": ("Break", ("This part is done. The next part starts soon.",)),
    "done": ("Thank you!", ("The session is complete.",)),
}


@dataclass(frozen=True, slots=True)
class PhaseCard:
    """A phase's card: a title, lines of text, an optional image, optional key bindings.

    Attributes
    ----------
    phase : str
        One of :data:`PHASES`.
    title : str
        The big line at the top.
    lines : tuple of str
        Text under the title, one line each.
    image : str, optional
        An image file shown under the text (the instruction card's).
    bindings : tuple of (str, str)
        ``(keys, what they do)`` rows, shown as a table (before the practice trial).
    """

    phase: str
    title: str
    lines: tuple[str, ...] = ()
    image: str | None = None
    bindings: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        if self.phase not in PHASES:
            raise DeviceError(
                f"unknown screen phase {self.phase!r}; expected one of {', '.join(PHASES)}"
            )

    @classmethod
    def of(
        cls,
        phase: str,
        *,
        title: str | None = None,
        lines: Sequence[str] | None = None,
        image: str | None = None,
        bindings: Sequence[tuple[str, str]] = (),
    ) -> PhaseCard:
        """The card of ``phase`` with its default words, any of them replaced."""
        if phase not in _DEFAULTS:
            cls(phase, "")  # raises the error that names the phases
        default_title, default_lines = _DEFAULTS[phase]
        return cls(
            phase,
            default_title if title is None else title,
            tuple(default_lines if lines is None else lines),
            image,
            tuple(bindings),
        )

    def as_record(self) -> dict[str, object]:
        """What was shown, for a trial's start event and the screen's state reports."""
        return {
            "phase": self.phase,
            "title": self.title,
            "lines": list(self.lines),
            "image": self.image,
            "bindings": [list(row) for row in self.bindings],
        }


@dataclass(frozen=True, slots=True)
class ScreenQuestion:
    """One questionnaire item as the participant's screen asks it (item ``k`` of ``n``).

    The answer is a click on one of the ``points`` boxes, whose values are ``low``,
    ``low + step``, … (1..points for a Likert item; 0, 5, …, 100 for a NASA-TLX rating), or a
    number key when every value is a single digit 1-9; ``0`` or the "prefer not to answer" box
    declines (only when ``can_decline``); Backspace or the "previous question" box goes back
    (from the second item on). ``previous`` is the answer given before, as text, when the item
    is asked again to be corrected.
    """

    condition_name: str
    text: str
    position: tuple[int, int]
    points: int
    anchors: tuple[str, str]
    can_decline: bool = False
    previous: str | None = None
    low: int = 1
    step: int = 1

    @property
    def values(self) -> tuple[int, ...]:
        """The answer of each box, left to right.

        >>> ScreenQuestion("GUI", "Effort", (1, 6), 21, ("Very low", "Very high"),
        ...                low=0, step=5).values[-3:]
        (90, 95, 100)
        """
        return tuple(self.low + self.step * i for i in range(self.points))

    @property
    def keyed(self) -> bool:
        """Whether number keys answer it (every value a single digit 1-9)."""
        values = self.values
        return values[0] >= 1 and values[-1] <= 9


def key_bindings(joystick: JoystickSpec, *, keyboard: bool) -> tuple[tuple[str, str], ...]:
    """The controls the protocol's joystick section uses, as ``(keys, action)`` rows to show.

    The rows of :func:`labkit.devices.keyboard.key_bindings` (the one key table, also in
    ``labkit devices check`` and the README), without the controls the protocol leaves
    unused; ``keyboard`` names the keyboard fallback's keys, otherwise the gamepad's controls.
    The arrows and the minus sign are spelt out: the window's font (pygame's default) has no
    glyph for them.

    >>> from labkit.protocol.model import bundled_protocol, load_protocol
    >>> rows = key_bindings(load_protocol(bundled_protocol("mullen2021")).joystick, keyboard=True)
    >>> rows[0]
    ('Left or A', 'translation: left; rotation: pitch +')
    >>> rows[-1]
    ('Esc', 'stop button: stops the robot and ends the trial (aborted)')
    """
    return tuple(
        ((b.key if keyboard else b.name).translate(_GLYPH_WORDS), b.action.translate(_GLYPH_WORDS))
        for b in keyboard_bindings(joystick)
        if b.action != NOT_USED
    )


_GLYPH_WORDS = str.maketrans({"↑": "Up", "↓": "Down", "←": "Left", "→": "Right", "−": "-"})

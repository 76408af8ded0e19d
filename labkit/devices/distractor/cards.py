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
from labkit.devices.keyboard import GAMEPAD_AXES, GAMEPAD_BUTTONS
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

    The answer is a click on one of the ``points`` boxes or a number key; ``0`` or the
    "prefer not to answer" box declines (only when ``can_decline``); Backspace or the
    "previous question" box goes back (from the second item on). ``previous`` is the answer
    given before, as text, when the item is asked again to be corrected.
    """

    condition_name: str
    text: str
    position: tuple[int, int]
    points: int
    anchors: tuple[str, str]
    can_decline: bool = False
    previous: str | None = None


# Keys of the keyboard fallback per raw axis (negative, positive direction) and button.
_AXIS_KEYS = {
    "left_x": ("Left or A", "Right or D"),
    "left_y": ("Up or W", "Down or S"),
    "right_x": ("Shift + Left/A", "Shift + Right/D"),
    "right_y": ("Shift + Up/W", "Shift + Down/S"),
    "left_trigger": ("", "Q"),
    "right_trigger": ("", "E"),
}
_BUTTON_KEYS = {"a": "Space", "b": "Esc", "x": "Tab", "start": "Enter"}
_AXIS_PAD = {
    "left_x": ("left stick left", "left stick right"),
    "left_y": ("left stick up", "left stick down"),
    "right_x": ("right stick left", "right stick right"),
    "right_y": ("right stick up", "right stick down"),
    "left_trigger": ("", "left trigger"),
    "right_trigger": ("", "right trigger"),
}
_COMPONENT_WORDS = {
    "x": "move along x",
    "y": "move along y",
    "z": "move up/down (z)",
    "rx": "turn about x",
    "ry": "turn about y",
    "rz": "turn about z",
}


def key_bindings(joystick: JoystickSpec, *, keyboard: bool) -> tuple[tuple[str, str], ...]:
    """Every binding of the protocol's joystick section, as ``(keys, action)`` rows in words.

    ``keyboard`` names the keys of the keyboard fallback, otherwise the gamepad's controls.
    A stick axis moves its component up (``+``) in one direction and down (``-``) in the
    other, ``sign`` saying which; with a mode button the rotation rows apply in turning mode.

    >>> from types import SimpleNamespace as S
    >>> spec = S(translation=[S(axis=1, component="x", sign=-1, scale=1.0)], rotation=[],
    ...          mode_button=None, stop_button=1, axis_deadband=0.1)
    >>> key_bindings(spec, keyboard=True)
    (('Up or W / Down or S', 'move along x: + / -'), ('Esc', 'stop the robot (ends the trial)'))
    """
    axis_words = _AXIS_KEYS if keyboard else _AXIS_PAD
    rows: list[tuple[str, str]] = []
    modes = (("", joystick.translation), (" (turning mode)", joystick.rotation))
    for suffix, axes in modes:
        if not axes:
            continue
        for axis in axes:
            if not 0 <= axis.axis < len(GAMEPAD_AXES):
                continue
            negative, positive = axis_words[GAMEPAD_AXES[axis.axis]]
            # The key that moves the component up (+) comes first.
            plus, minus = (positive, negative) if axis.sign > 0 else (negative, positive)
            words = _COMPONENT_WORDS.get(axis.component, f"move {axis.component}")
            if plus and minus:
                rows.append((f"{plus} / {minus}", f"{words}: + / -{suffix}"))
            else:  # a trigger: one direction only
                rows.append((plus or minus, f"{words}: {'+' if plus else '-'}{suffix}"))
    if joystick.mode_button is not None:
        rows.append((_button(joystick.mode_button, keyboard), "switch moving / turning"))
    rows.append((_button(joystick.stop_button, keyboard), "stop the robot (ends the trial)"))
    return tuple(rows)


def _button(index: int, keyboard: bool) -> str:
    name = GAMEPAD_BUTTONS[index] if 0 <= index < len(GAMEPAD_BUTTONS) else f"button {index}"
    if keyboard:
        return _BUTTON_KEYS.get(name, f"(no key: gamepad button {name})")
    return f"button {name.upper() if len(name) == 1 else name}"

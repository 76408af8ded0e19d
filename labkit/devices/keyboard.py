"""The keyboard as a joystick, so that a session can run without a gamepad.

:class:`KeyboardJoystick` produces the raw axes and buttons of a common gamepad (SDL's standard
gamepad layout, :data:`GAMEPAD_AXES` and :data:`GAMEPAD_BUTTONS`),
so the protocol's joystick mapping (:mod:`labkit.devices.joystick_mapping`) applies to it
unchanged:

=====================  ==================================================================
keys                   raw reading
=====================  ==================================================================
arrows or WASD         left stick: ← → on ``left_x`` (−1, +1), ↑ ↓ on ``left_y`` (−1, +1)
Shift + arrows/WASD    right stick instead (``right_x``, ``right_y``): the axes a mapping
                       gives to the vertical direction or to rotation
Q / E                  left / right trigger fully pressed (+1; at rest −1, as on a pad)
Space, Esc, Tab, Enter buttons ``a`` (0), ``b`` (1), ``x`` (2), ``start`` (6)
=====================  ==================================================================

Keys are full deflection (the paper's mapping works best at full speed, see the design notes).
Opposite keys held together cancel. A button pressed and released between two reads still reads
as pressed once, so a quick tap of the stop button (Esc) is never lost between frames. Losing
the window's focus releases every key, so a key can never stay stuck down while the
participant is in another window.

Examples
--------
>>> import os   # no display in doctests
>>> _ = os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
>>> _ = os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
>>> import pygame
>>> keyboard = KeyboardJoystick()
>>> keyboard.connect()
>>> _ = pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_UP, mod=0))
>>> keyboard.read().axes[:2]
(0.0, -1.0)
>>> _ = pygame.event.post(pygame.event.Event(pygame.KEYUP, key=pygame.K_UP, mod=0))
>>> keyboard.read().axes[:2]
(0.0, 0.0)
>>> keyboard.close(); pygame.display.quit()
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

from labkit.devices._pygame import EventDevice, ensure_video
from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickSpec

__all__ = [
    "GAMEPAD_AXES",
    "GAMEPAD_BUTTONS",
    "KeyBinding",
    "KeyboardJoystick",
    "key_bindings",
    "markdown_table",
]

#: Axis order of SDL's standard gamepad (``SDL_GameControllerAxis``), as SDL reports the pads it
#: recognises (XInput, its HIDAPI drivers) and its virtual gamepad: triggers rest at -1.
GAMEPAD_AXES = ("left_x", "left_y", "right_x", "right_y", "left_trigger", "right_trigger")
#: Button order of the same layout (``SDL_GameControllerButton``), the first eleven.
GAMEPAD_BUTTONS = (
    "a",
    "b",
    "x",
    "y",
    "back",
    "guide",
    "start",
    "left_stick",
    "right_stick",
    "left_shoulder",
    "right_shoulder",
)

# (key name, stick axis when Shift is up, stick axis when Shift is down, direction)
_STICK_KEYS = (
    ("K_LEFT", "left_x", "right_x", -1.0),
    ("K_a", "left_x", "right_x", -1.0),
    ("K_RIGHT", "left_x", "right_x", 1.0),
    ("K_d", "left_x", "right_x", 1.0),
    ("K_UP", "left_y", "right_y", -1.0),
    ("K_w", "left_y", "right_y", -1.0),
    ("K_DOWN", "left_y", "right_y", 1.0),
    ("K_s", "left_y", "right_y", 1.0),
)
_TRIGGER_KEYS = (("K_q", "left_trigger"), ("K_e", "right_trigger"))
_BUTTON_KEYS = (("K_SPACE", "a"), ("K_ESCAPE", "b"), ("K_TAB", "x"), ("K_RETURN", "start"))


#: How each key is written for a person (the pygame names of the tables above).
_KEY_LABELS = {
    "K_LEFT": "←",
    "K_RIGHT": "→",
    "K_UP": "↑",
    "K_DOWN": "↓",
    "K_a": "A",
    "K_d": "D",
    "K_w": "W",
    "K_s": "S",
    "K_q": "Q",
    "K_e": "E",
    "K_SPACE": "Space",
    "K_ESCAPE": "Esc",
    "K_TAB": "Tab",
    "K_RETURN": "Enter",
}
#: How each state component reads for a person: (the + direction, the − direction), in the
#: robot's base frame (x away from the base, y to its left, z up).
_COMPONENT_WORDS = {
    "x": ("forward, away from the robot's base", "back, toward the robot's base"),
    "y": ("left", "right"),
    "z": ("up", "down"),
    "rx": ("roll +", "roll −"),
    "ry": ("pitch +", "pitch −"),
    "rz": ("yaw +", "yaw −"),
}


@dataclass(frozen=True)
class KeyBinding:
    """One control of the keyboard fallback, and what the protocol's joystick makes of it.

    Attributes
    ----------
    name : str
        The gamepad control the key stands for (``left stick ↑``, ``button b``): the same
        row tells a gamepad's user what that control does.
    key : str
        The key(s) on the keyboard fallback (``↑ or W``, ``Shift + ↑ or W``, ``Esc``).
    action : str
        What it does under the protocol's ``joystick`` section, per mode where the two modes
        differ (``translation: up; rotation: yaw +``), or ``not used by this protocol``.
    """

    name: str
    key: str
    action: str


#: A :class:`KeyBinding`'s action when the protocol's joystick section gives the control none.
NOT_USED = "not used by this protocol"


def _axis_action(joystick: JoystickSpec, axis: int, value: float) -> str:
    """What raw ``value`` on ``axis`` does in each mode: component = sign × value."""
    modes = [("translation", joystick.translation)]
    if joystick.rotation and joystick.mode_button is not None:
        modes.append(("rotation", joystick.rotation))
    said = []
    for mode, maps in modes:
        moves = [
            _COMPONENT_WORDS[m.component][0 if m.sign * value > 0 else 1]
            for m in maps
            if m.axis == axis
        ]
        if moves:
            said.append((mode, " and ".join(moves)))
    if not said:
        return NOT_USED
    if len(said) == 1 and len(modes) == 1:
        return said[0][1]
    return "; ".join(f"{mode}: {words}" for mode, words in said)


def _button_action(joystick: JoystickSpec, button: int) -> str:
    if button == joystick.stop_button:
        return "stop button: stops the robot and ends the trial (aborted)"
    if joystick.mode_button is not None and button == joystick.mode_button:
        return "switches between moving (translation) and turning (rotation)"
    return NOT_USED


def _keys(names: tuple[str, ...]) -> str:
    return " or ".join(_KEY_LABELS[n] for n in names)


def key_bindings(joystick: JoystickSpec) -> tuple[KeyBinding, ...]:
    """Every key of the keyboard fallback with what it does under the protocol's ``joystick``.

    The one source of the key table that ``labkit devices check``, the README and the
    participant's screen show. Built from the keyboard's own key tables and the protocol's
    axis maps, mode button and stop button: an axis reading ``v`` moves component ``c`` of a
    map ``(axis, c, sign)`` in its mode by ``sign × v``.

    Examples
    --------
    >>> from labkit.protocol.model import bundled_protocol, load_protocol
    >>> rows = key_bindings(load_protocol(bundled_protocol("mullen2021")).joystick)
    >>> for row in rows[-4:-2]:
    ...     print(row.key, "-", row.action)
    Space - switches between moving (translation) and turning (rotation)
    Esc - stop button: stops the robot and ends the trial (aborted)
    """
    rows: list[KeyBinding] = []
    # The stick keys, grouped by the reading they give (arrows and WASD are the same control).
    for shifted in (False, True):
        readings: dict[tuple[str, float], list[str]] = {}
        for key, plain, shift_axis, sign in _STICK_KEYS:
            readings.setdefault((shift_axis if shifted else plain, sign), []).append(key)
        for (axis_name, sign), keys in readings.items():
            stick, direction = axis_name.split("_")
            arrow = {("x", -1.0): "←", ("x", 1.0): "→", ("y", -1.0): "↑", ("y", 1.0): "↓"}
            rows.append(
                KeyBinding(
                    f"{stick} stick {arrow[(direction, sign)]}",
                    ("Shift + " if shifted else "") + _keys(tuple(keys)),
                    _axis_action(joystick, GAMEPAD_AXES.index(axis_name), sign),
                )
            )
    for key, axis_name in _TRIGGER_KEYS:
        rows.append(
            KeyBinding(
                axis_name.replace("_", " "),
                _keys((key,)),
                _axis_action(joystick, GAMEPAD_AXES.index(axis_name), 1.0),
            )
        )
    for key, button in _BUTTON_KEYS:
        rows.append(
            KeyBinding(
                f"button {button}",
                _keys((key,)),
                _button_action(joystick, GAMEPAD_BUTTONS.index(button)),
            )
        )
    return tuple(rows)


def markdown_table(bindings: tuple[KeyBinding, ...]) -> str:
    """``bindings`` as a Markdown table (the README's, from ``labkit devices keys --markdown``)."""
    lines = ["| control | key | what it does in this protocol |", "|---|---|---|"]
    lines += [f"| {b.name} | {b.key} | {b.action} |" for b in bindings]
    return "\n".join(lines) + "\n"


class KeyboardJoystick(EventDevice):
    """Keys as a gamepad's raw axes and buttons (a :class:`~labkit.devices.inputs.JoystickDevice`).

    Key events reach only the focused window: in a session that is the distractor screen,
    which feeds this device (``screen.attach(keyboard)``), or, when the screen runs in its own
    process, :class:`~labkit.devices.distractor.ScreenProcess` runs it there and shares its
    readings.

    Parameters
    ----------
    pump_events : bool
        ``True`` to take key events off the queue in :meth:`read`.
    """

    event_types: ClassVar[tuple[str, ...]] = ("KEYDOWN", "KEYUP", "WINDOWFOCUSLOST")
    #: What the trial loop records as the input's ``source``.
    source = "keyboard"

    def __init__(self, *, pump_events: bool = True) -> None:
        super().__init__(pump_events=pump_events)
        self._held: set[int] = set()
        # Keys pressed since the last read (a tap shorter than one read still counts).
        self._tapped: set[int] = set()
        self._shift = False
        self._keys: dict[int, tuple[int, int, float]] = {}
        self._triggers: dict[int, int] = {}
        self._buttons: dict[int, int] = {}
        self._shift_mask = 0

    def connect(self) -> None:
        """Start listening to key events (needs pygame's video system; no joystick involved)."""
        ensure_video()
        import pygame

        self._resolve_event_types()
        axis = GAMEPAD_AXES.index
        self._keys = {
            getattr(pygame, key): (axis(plain), axis(shifted), sign)
            for key, plain, shifted, sign in _STICK_KEYS
        }
        self._triggers = {getattr(pygame, key): axis(name) for key, name in _TRIGGER_KEYS}
        self._buttons = {
            getattr(pygame, key): GAMEPAD_BUTTONS.index(name) for key, name in _BUTTON_KEYS
        }
        self._shift_mask = pygame.KMOD_SHIFT
        self._held.clear()
        self._tapped.clear()
        self._shift = False

    def close(self) -> None:
        self._held.clear()
        self._tapped.clear()

    def read(self) -> JoystickReading:
        """The reading of the keys held now; never blocks, always connected."""
        self.pump()
        axes = [0.0] * len(GAMEPAD_AXES)
        for index in self._triggers.values():
            axes[index] = -1.0
        positive: set[int] = set()
        negative: set[int] = set()
        for key in self._held:
            if key in self._keys:
                plain, shifted, sign = self._keys[key]
                (positive if sign > 0 else negative).add(shifted if self._shift else plain)
            elif key in self._triggers:
                axes[self._triggers[key]] = 1.0
        for index in positive:
            axes[index] += 1.0
        for index in negative:
            axes[index] -= 1.0
        buttons = [False] * len(GAMEPAD_BUTTONS)
        for key, index in self._buttons.items():
            if key in self._held or key in self._tapped:
                buttons[index] = True
        self._tapped.clear()
        return JoystickReading(tuple(axes), tuple(buttons), True)

    def handle_event(self, event: Any) -> None:
        import pygame

        if event.type == pygame.KEYDOWN:
            self._held.add(event.key)
            self._tapped.add(event.key)
            self._shift = bool(getattr(event, "mod", 0) & self._shift_mask)
        elif event.type == pygame.KEYUP:
            self._held.discard(event.key)
            self._shift = bool(getattr(event, "mod", 0) & self._shift_mask)
        elif event.type == pygame.WINDOWFOCUSLOST:
            self._held.clear()
            self._shift = False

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

from typing import Any, ClassVar

from labkit.devices._pygame import EventDevice, ensure_video
from labkit.devices.inputs import JoystickReading

__all__ = ["GAMEPAD_AXES", "GAMEPAD_BUTTONS", "KeyboardJoystick"]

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

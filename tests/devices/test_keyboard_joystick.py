"""The keyboard fallback: key events posted to SDL's queue become a gamepad's raw reading."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from labkit.devices.inputs import JoystickDevice
from labkit.devices.keyboard import GAMEPAD_AXES, GAMEPAD_BUTTONS, KeyboardJoystick

LX, LY, RX, RY, LT, RT = (
    GAMEPAD_AXES.index(name)
    for name in ("left_x", "left_y", "right_x", "right_y", "left_trigger", "right_trigger")
)


@pytest.fixture
def pygame_video(monkeypatch: pytest.MonkeyPatch) -> Iterator[Any]:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    import pygame

    pygame.display.init()
    pygame.event.clear()
    yield pygame
    pygame.display.quit()


@pytest.fixture
def keyboard(pygame_video: Any) -> Iterator[KeyboardJoystick]:
    with KeyboardJoystick() as device:
        yield device


def _key(pygame: Any, down: bool, key: int, mod: int = 0) -> None:
    pygame.event.post(
        pygame.event.Event(pygame.KEYDOWN if down else pygame.KEYUP, key=key, mod=mod)
    )


def test_at_rest_it_reads_like_a_gamepad_at_rest(keyboard: KeyboardJoystick) -> None:
    assert isinstance(keyboard, JoystickDevice)
    reading = keyboard.read()
    # The same length and rest values as SDL's virtual gamepad (tests/devices/
    # test_joystick_device.py): sticks centred, triggers at -1.
    assert reading.axes == (0.0, 0.0, 0.0, 0.0, -1.0, -1.0)
    assert reading.buttons == (False,) * len(GAMEPAD_BUTTONS) and len(reading.buttons) == 11
    assert reading.connected


@pytest.mark.parametrize(
    ("key", "axis", "value"),
    [
        ("K_LEFT", LX, -1.0),
        ("K_a", LX, -1.0),
        ("K_RIGHT", LX, 1.0),
        ("K_d", LX, 1.0),
        ("K_UP", LY, -1.0),
        ("K_w", LY, -1.0),
        ("K_DOWN", LY, 1.0),
        ("K_s", LY, 1.0),
    ],
)
def test_arrows_and_wasd_drive_the_left_stick(
    pygame_video: Any, keyboard: KeyboardJoystick, key: str, axis: int, value: float
) -> None:
    code = getattr(pygame_video, key)
    _key(pygame_video, True, code)
    axes = keyboard.read().axes
    assert axes[axis] == value
    assert [a for i, a in enumerate(axes) if i != axis] == [0.0] * 3 + [-1.0, -1.0]
    _key(pygame_video, False, code)
    assert keyboard.read().axes[axis] == 0.0


def test_shift_moves_the_keys_to_the_right_stick(
    pygame_video: Any, keyboard: KeyboardJoystick
) -> None:
    pg = pygame_video
    _key(pg, True, pg.K_LSHIFT, pg.KMOD_LSHIFT)
    _key(pg, True, pg.K_UP, pg.KMOD_LSHIFT)
    _key(pg, True, pg.K_d, pg.KMOD_LSHIFT)
    axes = keyboard.read().axes
    assert (axes[LX], axes[LY], axes[RX], axes[RY]) == (0.0, 0.0, 1.0, -1.0)
    _key(pg, False, pg.K_LSHIFT, 0)  # shift released, keys still held: back to the left stick
    axes = keyboard.read().axes
    assert (axes[LX], axes[LY], axes[RX], axes[RY]) == (1.0, -1.0, 0.0, 0.0)


def test_opposite_keys_cancel_and_duplicates_do_not_add(
    pygame_video: Any, keyboard: KeyboardJoystick
) -> None:
    pg = pygame_video
    _key(pg, True, pg.K_LEFT)
    _key(pg, True, pg.K_RIGHT)
    _key(pg, True, pg.K_UP)
    _key(pg, True, pg.K_w)
    axes = keyboard.read().axes
    assert (axes[LX], axes[LY]) == (0.0, -1.0)


def test_triggers_and_buttons(pygame_video: Any, keyboard: KeyboardJoystick) -> None:
    pg = pygame_video
    for key in (pg.K_q, pg.K_SPACE, pg.K_ESCAPE, pg.K_TAB, pg.K_RETURN):
        _key(pg, True, key)
    reading = keyboard.read()
    assert (reading.axes[LT], reading.axes[RT]) == (1.0, -1.0)
    pressed = {GAMEPAD_BUTTONS[i] for i, b in enumerate(reading.buttons) if b}
    assert pressed == {"a", "b", "x", "start"}


def test_a_tap_between_two_reads_is_read_once(
    pygame_video: Any, keyboard: KeyboardJoystick
) -> None:
    # The screen reads the keys once a frame: a quick tap of Esc (the stop button) pressed and
    # released within one frame must still reach the trial.
    pg = pygame_video
    _key(pg, True, pg.K_ESCAPE)
    _key(pg, False, pg.K_ESCAPE)
    stop = GAMEPAD_BUTTONS.index("b")
    assert keyboard.read().buttons[stop]
    assert not keyboard.read().buttons[stop]


def test_losing_focus_releases_every_key(pygame_video: Any, keyboard: KeyboardJoystick) -> None:
    pg = pygame_video
    _key(pg, True, pg.K_RIGHT)
    _key(pg, True, pg.K_SPACE)
    assert keyboard.read().axes[LX] == 1.0
    pg.event.post(pg.event.Event(pg.WINDOWFOCUSLOST, window=None))
    reading = keyboard.read()
    assert reading.axes[LX] == 0.0 and not any(reading.buttons)


def test_a_device_fed_by_the_screen_does_not_pump(pygame_video: Any) -> None:
    pg = pygame_video
    keyboard = KeyboardJoystick(pump_events=False)
    keyboard.connect()
    _key(pg, True, pg.K_RIGHT)
    assert keyboard.read().axes[LX] == 0.0  # the event stays on the queue for its owner
    for event in pg.event.get():
        keyboard.handle_event(event)
    assert keyboard.read().axes[LX] == 1.0

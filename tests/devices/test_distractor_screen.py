"""The distractor window (SDL dummy driver): mouse-driven score, GUI only in the GUI condition.

Screenshots of both conditions are saved to the artifacts folder and checked pixel by pixel
from the saved PNG files.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from labkit.devices.distractor import (
    DistractorConfig,
    DistractorGame,
    DistractorScreen,
    GuiChannelOffError,
)
from labkit.devices.distractor.screen import (
    ALERT_COLOUR,
    BACKGROUND_COLOUR,
    BAR_COLOUR,
)
from labkit.devices.keyboard import KeyboardJoystick
from labkit.devices.mouse import PygameMouse
from labkit.devices.views import GuiView
from labkit.errors import DeviceError

GOALS = (
    "front top upright",
    "front top side",
    "back top upright",
    "back top side",
    "front bottom upright",
    "front bottom side",
    "back bottom upright",
    "back bottom side",
)
BELIEF = np.array([0.05, 0.1, 0.4, 0.2, 0.05, 0.1, 0.05, 0.05])
SIZE = (960, 540)


@pytest.fixture
def pygame_video(monkeypatch: pytest.MonkeyPatch) -> Iterator[Any]:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    import pygame

    yield pygame
    pygame.display.quit()


def _screen(gui_channel: bool, seed: int = 1) -> DistractorScreen:
    game = DistractorGame.from_seed(seed, "test", config=DistractorConfig(size_px=SIZE))
    return DistractorScreen(game, gui_channel=gui_channel)


def _move_mouse(pygame: Any, xy: tuple[float, float]) -> None:
    pos = (round(xy[0] * SIZE[0]), round(xy[1] * SIZE[1]))
    pygame.event.post(
        pygame.event.Event(pygame.MOUSEMOTION, pos=pos, rel=(0, 0), buttons=(0, 0, 0))
    )


def _pixels(path: Path) -> np.ndarray:
    import pygame

    return np.transpose(pygame.surfarray.array3d(pygame.image.load(str(path))), (1, 0, 2))


def _has_colour(pixels: np.ndarray, colour: tuple[int, int, int]) -> bool:
    return bool(np.any(np.all(pixels == np.array(colour), axis=-1)))


def test_the_score_follows_the_injected_mouse(pygame_video: Any) -> None:
    screen = _screen(gui_channel=False)
    with screen:
        for k in range(120):  # on the target for 90 frames, then in a far corner for 30
            if k < 90:
                _move_mouse(pygame_video, screen.game.target_xy)
            elif k == 90:
                tx, ty = screen.game.target_xy
                _move_mouse(pygame_video, (0.0 if tx > 0.5 else 1.0, 0.0 if ty > 0.5 else 1.0))
            frame = screen.frame()
            assert frame.on_target == (k < 90)
        score = screen.stop()
    assert (score.frames, score.frames_on_target) == (120, 90)
    assert score.score == pytest.approx(0.75)
    assert score.play_s == pytest.approx(2.0)


def test_paused_frames_are_drawn_but_not_scored(pygame_video: Any) -> None:
    with _screen(gui_channel=False) as screen:
        _move_mouse(pygame_video, screen.game.target_xy)
        screen.frame()
        screen.pause()
        paused = [screen.frame() for _ in range(10)]
        screen.resume()
        _move_mouse(pygame_video, screen.game.target_xy)
        screen.frame()
        score = screen.game.score()
    assert not any(f.running or f.on_target for f in paused)
    assert (score.frames, score.frames_on_target) == (2, 2)


def test_gui_condition_draws_bars_and_alert_and_others_show_nothing(
    pygame_video: Any, artifacts_dir: Path
) -> None:
    view = GuiView(GOALS, BELIEF, alert=True)
    with _screen(gui_channel=True) as gui_screen:
        gui_screen.show_gui(view)
        for _ in range(3):
            _move_mouse(pygame_video, (0.3, 0.6))
            gui_screen.frame()
        bars = [gui_screen.bar_rect(g, len(GOALS)) for g in range(len(GOALS))]
        gui_png = gui_screen.screenshot(artifacts_dir / "distractor_gui.png")
        # Clearing the view clears the panel.
        gui_screen.show_gui(None)
        gui_screen.frame()
        cleared_png = gui_screen.screenshot(artifacts_dir / "distractor_gui_cleared.png")
    with _screen(gui_channel=False) as plain_screen:
        with pytest.raises(GuiChannelOffError, match="no GUI channel"):
            plain_screen.show_gui(view)
        plain_screen.show_gui(None)  # clearing is always allowed
        for _ in range(3):
            _move_mouse(pygame_video, (0.3, 0.6))
            plain_screen.frame()
        plain_png = plain_screen.screenshot(artifacts_dir / "distractor_no_gui.png")

    gui, cleared, plain = _pixels(gui_png), _pixels(cleared_png), _pixels(plain_png)
    assert gui.shape == plain.shape == (SIZE[1], SIZE[0], 3)
    # Each bar is filled in proportion to its belief (from its left end), the rest is track.
    for (left, top, width, height), b in zip(bars, BELIEF, strict=True):
        row = gui[top + height // 2, left : left + width]
        filled = np.all(row == np.array(BAR_COLOUR), axis=-1)
        assert filled.sum() == pytest.approx(b * width, abs=1.5)
        assert filled[: max(1, round(b * width) - 1)].all()
    assert _has_colour(gui, ALERT_COLOUR)
    # Without the GUI channel (or with the view cleared) no bar, no alert: the bar region is
    # background (seed 1's target is at about (0.54, 0.28) in these frames, clear of it).
    for pixels in (plain, cleared):
        assert not _has_colour(pixels, BAR_COLOUR) and not _has_colour(pixels, ALERT_COLOUR)
        for left, top, width, height in bars:
            region = pixels[top : top + height, left : left + width]
            assert np.all(region == np.array(BACKGROUND_COLOUR))


def test_attached_keyboard_gets_the_window_events(pygame_video: Any) -> None:
    keyboard = KeyboardJoystick()
    with _screen(gui_channel=False) as screen:
        keyboard.connect()
        screen.attach(keyboard)
        assert keyboard.pump_events is False
        pygame_video.event.post(
            pygame_video.event.Event(pygame_video.KEYDOWN, key=pygame_video.K_RIGHT, mod=0)
        )
        _move_mouse(pygame_video, (0.25, 0.5))
        frame = screen.frame()  # the screen pumps once and feeds the mouse and the keyboard
    assert keyboard.read().axes[0] == 1.0
    assert frame.cursor_xy == (0.25, 0.5)


def test_the_mouse_is_normalised_and_clipped_to_the_window(pygame_video: Any) -> None:
    pygame_video.display.set_mode((400, 200))
    mouse = PygameMouse()
    with pytest.raises(DeviceError, match="no pygame window"):
        pygame_video.display.quit()
        mouse.connect()
    pygame_video.display.set_mode((400, 200))
    mouse.connect()
    for pos, expected in [
        ((0, 0), (0.0, 0.0)),
        ((400, 200), (1.0, 1.0)),
        ((-5, 250), (0.0, 1.0)),
        ((100, 50), (0.25, 0.25)),
    ]:
        pygame_video.event.post(
            pygame_video.event.Event(
                pygame_video.MOUSEMOTION, pos=pos, rel=(0, 0), buttons=(0, 0, 0)
            )
        )
        assert mouse.position() == expected
    pygame_video.event.post(
        pygame_video.event.Event(pygame_video.WINDOWSIZECHANGED, x=200, y=100, window=None)
    )
    assert mouse.position() == (0.5, 0.5)


def test_drawing_needs_an_open_window(pygame_video: Any) -> None:
    screen = _screen(gui_channel=True)
    with pytest.raises(DeviceError, match="not open"):
        screen.frame()
    screen.close()  # closing an unopened screen is harmless


def test_fullscreen_takes_the_desktop_size_and_records_in_game_pixels(
    pygame_video: Any,
) -> None:
    game = DistractorGame.from_seed(2, config=DistractorConfig(size_px=SIZE))
    with DistractorScreen(game, gui_channel=False, fullscreen=True) as screen:
        desktop = pygame_video.display.get_desktop_sizes()[0]
        assert screen.surface.get_size() == desktop
        pygame_video.event.post(
            pygame_video.event.Event(
                pygame_video.MOUSEMOTION,
                pos=(desktop[0] // 2, desktop[1] // 4),
                rel=(0, 0),
                buttons=(0, 0, 0),
            )
        )
        frame = screen.frame()
    assert frame.cursor_xy == (0.5, 0.25)  # normalised by the window, whatever its size
    assert frame.to_payload()["cursor_px"] == [SIZE[0] / 2, SIZE[1] / 4]


@pytest.mark.parametrize("rows", [2, 8])
def test_the_simulated_robot_is_drawn_where_the_target_never_goes(
    pygame_video: Any, rows: int
) -> None:
    # 8 rows: the GUI condition's placing task; its bars once filled the panel and the views
    # were silently left out, so a person steered blind in that task.
    from labkit.devices.distractor.layout import GUI_PANEL
    from labkit.devices.distractor.robot_view import RobotScene, RobotViewLayout
    from labkit.devices.distractor.screen import PANEL_COLOUR

    scene = RobotScene(
        ((0.45, -0.485, 0.65), (0.45, -0.65, 0.222)),
        ("Front top", "Back bottom"),
        (0.2, -0.8, 0.05),
        (0.75, 0.3, 0.85),
    )
    effector = (0.45, -0.5, 0.436)
    names = tuple(f"Goal {k}" for k in range(rows))
    for gui_channel in (False, True):
        with _screen(gui_channel=gui_channel) as screen:
            if gui_channel:
                screen.show_gui(GuiView(names, np.full(rows, 1.0 / rows)))
            screen.show_robot(scene, effector)
            screen.frame()
            surface = screen.surface
            left, top, width, height = GUI_PANEL.pixels(surface.get_size())
            used = screen.panel_rect(rows)[3] + 8 if gui_channel else 0
            assert height - used >= 60, "no room left for the robot's views"
            layout = RobotViewLayout((left, top + used, width, height - used))
            # The end effector's dot in both views, inside the panel's rectangle.
            for x, y in (layout.top_px(scene, effector), layout.behind_px(scene, effector)):
                assert left <= x < left + width and top + used <= y < top + height
                assert tuple(surface.get_at((x, y)))[:3] == (90, 220, 140)
            if gui_channel:  # the bars' panel is still drawn above it, every row inside it
                assert tuple(surface.get_at((left + 4, top + 4)))[:3] == PANEL_COLOUR
                _, bar_top, _, bar_h = screen.bar_rect(rows - 1, rows)
                assert bar_top + bar_h <= top + used
            screen.show_robot(None)
            screen.frame()
            x, y = layout.top_px(scene, effector)
            assert tuple(surface.get_at((x, y)))[:3] != (90, 220, 140)

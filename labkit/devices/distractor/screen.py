"""The participant's screen: a pygame window that plays the distractor game and, in the GUI
condition only, shows the GUI channel (belief bars and the critical-state alert).

One :meth:`DistractorScreen.frame` call is one frame: take the window's events and hand them
to the attached devices (the mouse, the keyboard fallback), read the cursor, step the
:class:`~labkit.devices.distractor.game.DistractorGame`, draw, flip. The caller paces frames at
the game's frame rate (:class:`~labkit.devices.distractor.process.ScreenProcess` does, in a
process of its own, so that rendering never delays the 1 kHz controller).

The screen is built with ``gui_channel`` on or off. With it off, :meth:`show_gui` refuses any
view (:class:`GuiChannelOffError`), so in the AR, Haptic and AR+Haptic conditions nothing of the
robot's inference can reach the participant's screen, by construction rather than by care.

Layout (fractions of the window): the game fills the window; the score is at the top left;
the belief bars are a panel at the top right, inside
:data:`~labkit.devices.distractor.layout.GUI_PANEL` (:meth:`DistractorScreen.panel_rect`,
:meth:`DistractorScreen.bar_rect`); the alert is a red banner at the top centre. The game never
moves the target into that rectangle, in any condition, so the target is never drawn over the
panel and the game is the same with or without it. Only the cursor can cross the panel.
"""

from __future__ import annotations

import os
from collections import deque
from pathlib import Path
from typing import Any, Protocol

from labkit.devices._pygame import ensure_video
from labkit.devices.distractor.card_view import CardView
from labkit.devices.distractor.game import DistractorFrame, DistractorGame, DistractorScore
from labkit.devices.distractor.layout import BARS_BESIDE_ROBOT, GUI_PANEL, PANEL_HEADER_HEIGHT, Rect
from labkit.devices.distractor.robot_view import RobotScene, RobotViewLayout, draw_robot_view
from labkit.devices.inputs import PointerDevice
from labkit.devices.mouse import PygameMouse
from labkit.devices.views import GuiView
from labkit.errors import DeviceError

__all__ = [
    "ALERT_COLOUR",
    "BACKGROUND_COLOUR",
    "BAR_COLOUR",
    "CURSOR_COLOUR",
    "TARGET_COLOUR",
    "TARGET_ON_COLOUR",
    "DistractorScreen",
    "EventListener",
    "GuiChannelOffError",
]

BACKGROUND_COLOUR = (24, 26, 32)
TARGET_COLOUR = (230, 120, 30)
TARGET_ON_COLOUR = (60, 200, 90)
CURSOR_COLOUR = (245, 245, 245)
TEXT_COLOUR = (220, 220, 220)
PANEL_COLOUR = (44, 48, 58)
BAR_TRACK_COLOUR = (70, 76, 90)
BAR_COLOUR = (70, 150, 240)
ALERT_COLOUR = (200, 40, 40)

_LABEL_WIDTH = 0.42  # fraction of the panel taken by the goal's name


class GuiChannelOffError(DeviceError):
    """A GUI view was sent to a screen whose condition has no GUI channel."""

    def __init__(self) -> None:
        super().__init__(
            "this condition's screen has no GUI channel, so nothing of the robot's inference "
            "may be shown on it; build the screen with gui_channel=True only for the GUI "
            "condition"
        )


class EventListener(Protocol):
    """A device fed by the screen's event queue (see :mod:`labkit.devices._pygame`)."""

    pump_events: bool

    def handle_event(self, event: Any) -> None: ...


class DistractorScreen:
    """The distractor window (one per process: pygame has one display).

    Parameters
    ----------
    game : DistractorGame
        The trial's game; :meth:`new_game` swaps in the next trial's.
    gui_channel : bool
        ``True`` only in the GUI condition: then :meth:`show_gui` draws the belief bars and the
        alert; otherwise it raises :class:`GuiChannelOffError` for any view.
    pointer : PointerDevice, optional
        The cursor; by default the pygame mouse, fed by this window's events.
    window_px : tuple of int, optional
        Window size, pixels; default the game's ``size_px``. Ignored when ``fullscreen``.
    fullscreen : bool
        Open a full-screen window at the desktop's resolution.
    title : str
        The window's title.
    """

    def __init__(
        self,
        game: DistractorGame,
        *,
        gui_channel: bool,
        pointer: PointerDevice | None = None,
        window_px: tuple[int, int] | None = None,
        fullscreen: bool = False,
        title: str = "labkit distractor",
    ) -> None:
        self.game = game
        self.gui_channel = gui_channel
        self.fullscreen = fullscreen
        self.title = title
        self._window_px = window_px or game.config.size_px
        self._pointer: PointerDevice = pointer if pointer is not None else PygameMouse()
        self._listeners: list[EventListener] = []
        if isinstance(self._pointer, PygameMouse):
            self.attach(self._pointer)
        self._view: GuiView | None = None
        self._surface: Any = None
        self._font: Any = None
        self._small_font: Any = None
        self._labels: dict[str, Any] = {}
        self._text_cache: dict[str, Any] = {}
        self._last_frame: DistractorFrame | None = None
        self._cards: CardView | None = None
        self._robot_scene: RobotScene | None = None
        self._robot_xyz: tuple[float, float, float] | None = None
        self._robot_trail: deque[tuple[float, float, float]] = deque(maxlen=90)
        self.quit_requested = False

    # --- lifecycle ----------------------------------------------------------------------
    def connect(self) -> None:
        """Open the window and the pointer."""
        ensure_video()
        import pygame

        pygame.font.init()
        flags = pygame.FULLSCREEN if self.fullscreen else 0
        size = (0, 0) if self.fullscreen else self._window_px
        try:
            self._surface = pygame.display.set_mode(size, flags)
        except pygame.error as error:
            raise DeviceError(f"could not open the distractor window {size}: {error}") from error
        pygame.display.set_caption(self.title)
        pygame.mouse.set_visible(False)  # the game draws its own cursor (and screenshots show it)
        height = self._surface.get_height()
        self._font = pygame.font.Font(None, max(18, height // 22))
        self._small_font = pygame.font.Font(None, max(14, height // 32))
        self._labels.clear()
        self._text_cache.clear()
        self._pointer.connect()

    def close(self) -> None:
        """Close the pointer and the window; safe to call twice."""
        if self._surface is None:
            return
        import pygame

        self._pointer.close()
        self._surface = None
        pygame.display.quit()

    def __enter__(self) -> DistractorScreen:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def attach(self, listener: EventListener) -> None:
        """Feed ``listener`` (a mouse, the keyboard fallback) with this window's events."""
        listener.pump_events = False
        self._listeners.append(listener)

    # --- what the session runner calls ---------------------------------------------------
    def show_gui(self, view: GuiView | None) -> None:
        """Show ``view`` from the next frame on (``None`` clears the GUI panel).

        Raises
        ------
        GuiChannelOffError
            When this screen's condition has no GUI channel and ``view`` is not ``None``.
        """
        if view is not None and not self.gui_channel:
            raise GuiChannelOffError()
        self._view = view

    def show_robot(
        self, scene: RobotScene | None, effector: tuple[float, float, float] | None = None
    ) -> None:
        """Draw the simulated robot (:mod:`~labkit.devices.distractor.robot_view`) in the
        panel's rectangle from the next frame on; ``scene=None`` draws none."""
        if scene is not self._robot_scene:
            self._robot_trail.clear()
        self._robot_scene = scene
        if effector is not None and effector != self._robot_xyz:
            self._robot_trail.append(effector)
        self._robot_xyz = effector

    def pause(self) -> None:
        self.game.pause()

    def resume(self) -> None:
        self.game.resume()

    def stop(self) -> DistractorScore:
        """Stop the game and return its final score; the window stays open for the next trial."""
        return self.game.stop()

    def new_game(self, game: DistractorGame) -> None:
        """Play ``game`` from the next frame on (the next trial)."""
        self.game = game

    # --- one frame -----------------------------------------------------------------------
    def pump(self) -> None:
        """Hand every queued window event to the attached devices."""
        import pygame

        for event in pygame.event.get():
            if event.type == pygame.QUIT:
                # Closing the window is the experimenter's decision, not the participant's.
                self.quit_requested = True
            for listener in self._listeners:
                listener.handle_event(event)

    def frame(self, elapsed_ns: int | None = None) -> DistractorFrame:
        """Play and draw one frame; returns it for recording.

        ``elapsed_ns`` is the time since the previous frame (``None``: one nominal frame), as
        :meth:`DistractorGame.step` takes it.
        """
        self._require_open()
        self.pump()
        frame = self.game.step(self._pointer.position(), elapsed_ns)
        self._last_frame = frame
        self.draw(frame)
        import pygame

        pygame.display.flip()
        return frame

    def draw(self, frame: DistractorFrame) -> None:
        """Draw ``frame``, the score and (GUI condition only) the GUI view, without flipping."""
        import pygame

        surface = self._require_open()
        width, height = surface.get_size()
        surface.fill(BACKGROUND_COLOUR)
        rows = 0
        if self.gui_channel and self._view is not None:
            self._draw_gui(surface, self._view)
            rows = len(self._view.goal_names)
        if self._robot_scene is not None:
            self._draw_robot(surface, rows)
        game_w, game_h = frame.size_px
        scale = min(width / game_w, height / game_h)
        tx, ty = frame.target_xy
        colour = TARGET_ON_COLOUR if frame.on_target else TARGET_COLOUR
        pygame.draw.circle(
            surface,
            colour,
            (round(tx * width), round(ty * height)),
            max(1, round(frame.radius_px * scale)),
        )
        cx, cy = round(frame.cursor_xy[0] * width), round(frame.cursor_xy[1] * height)
        arm = max(6, height // 60)
        pygame.draw.line(surface, CURSOR_COLOUR, (cx - arm, cy), (cx + arm, cy), 2)
        pygame.draw.line(surface, CURSOR_COLOUR, (cx, cy - arm), (cx, cy + arm), 2)
        score = self.game.score()
        text = (
            f"Points {score.points:.0f}    on target {score.on_target_s:.1f} s "
            f"({100 * score.score:.0f}%)"
        )
        if not frame.running:
            text += "   (paused)"
        surface.blit(self._text(text, self._font, TEXT_COLOUR), (width // 60, height // 60))

    def draw_idle(self, text: str = "Please wait") -> None:
        """Show ``text`` on an empty screen and flip (between trials: no game, no GUI)."""
        import pygame

        surface = self._require_open()
        self.pump()
        surface.fill(BACKGROUND_COLOUR)
        label = self._text(text, self._font, TEXT_COLOUR)
        surface.blit(label, label.get_rect(center=surface.get_rect().center))
        pygame.display.flip()

    @property
    def _bars_panel(self) -> Rect:
        """Where the belief bars go: all of the panel, or its top part when the simulated
        robot's views share it (:data:`~labkit.devices.distractor.layout.BARS_BESIDE_ROBOT`)."""
        return GUI_PANEL if self._robot_scene is None else BARS_BESIDE_ROBOT

    def panel_rect(self, rows: int) -> tuple[int, int, int, int]:
        """The panel drawn for ``rows`` goals as ``(left, top, width, height)``, pixels: the top
        of :data:`~labkit.devices.distractor.layout.GUI_PANEL`, as tall as the rows need."""
        size = self._require_open().get_size()
        bars = self._bars_panel
        left, top, width, height = bars.pixels(size)
        return (left, top, width, min(height, round(bars.used_height(rows) * size[1])))

    def bar_rect(self, goal: int, rows: int) -> tuple[int, int, int, int]:
        """The full-length bar of goal ``goal`` (of ``rows``) as ``(left, top, width, height)``,
        pixels."""
        surface = self._require_open()
        width, height = surface.get_size()
        bars = self._bars_panel
        panel_left = bars.left * width
        panel_w = bars.width * width
        row_h = bars.row_height(rows) * height
        top = (bars.top + PANEL_HEADER_HEIGHT) * height + row_h * goal + 0.2 * row_h
        left = panel_left + _LABEL_WIDTH * panel_w
        return (
            round(left),
            round(top),
            round(panel_w * (1 - _LABEL_WIDTH) - 0.04 * panel_w),
            max(1, round(0.6 * row_h)),
        )

    def screenshot(self, path: str | os.PathLike[str]) -> Path:
        """Save what the window shows now as a PNG."""
        import pygame

        out = Path(path)
        pygame.image.save(self._require_open(), str(out))
        return out

    @property
    def cards(self) -> CardView:
        """The window's painter of phase cards and questions (after :meth:`connect`)."""
        surface = self._require_open()
        if self._cards is None or self._cards.surface is not surface:
            self._cards = CardView(surface, self._font, self._small_font)
        return self._cards

    @property
    def surface(self) -> Any:
        """The window's pygame surface (``None`` before :meth:`connect`)."""
        return self._surface

    # --- drawing helpers -----------------------------------------------------------------
    def _draw_gui(self, surface: Any, view: GuiView) -> None:
        import pygame

        width, height = surface.get_size()
        rows = len(view.goal_names)
        panel = pygame.Rect(self.panel_rect(rows))
        pygame.draw.rect(surface, PANEL_COLOUR, panel, border_radius=6)
        surface.blit(
            self._text("Robot's guess", self._small_font, TEXT_COLOUR),
            (panel.left + 8, panel.top + 4),
        )
        for goal, (name, belief) in enumerate(zip(view.goal_names, view.belief, strict=True)):
            left, top, bar_w, bar_h = self.bar_rect(goal, rows)
            label = self._labels.get(name)
            if label is None:
                label = self._small_font.render(name, True, TEXT_COLOUR)
                room = left - panel.left - 14
                if label.get_width() > room:  # a long goal name is squeezed, never cut off
                    label = pygame.transform.smoothscale(
                        label, (room, round(label.get_height() * room / label.get_width()))
                    )
                self._labels[name] = label
            surface.blit(label, (panel.left + 8, top + (bar_h - label.get_height()) // 2))
            pygame.draw.rect(surface, BAR_TRACK_COLOUR, (left, top, bar_w, bar_h))
            filled = round(bar_w * min(max(float(belief), 0.0), 1.0))
            if filled:
                pygame.draw.rect(surface, BAR_COLOUR, (left, top, filled, bar_h))
        if view.alert:
            text = self._text(view.alert_text, self._font, (255, 255, 255))
            # Centred over the game area left of the panel, so it never hides a bar.
            centre_x = max(round(GUI_PANEL.left * width / 2), text.get_width() // 2 + 16)
            banner = text.get_rect(midtop=(centre_x, height // 12)).inflate(24, 12)
            pygame.draw.rect(surface, ALERT_COLOUR, banner, border_radius=6)
            surface.blit(text, text.get_rect(center=banner.center))

    def _draw_robot(self, surface: Any, rows: int) -> None:
        """The robot view in the panel's rectangle, under the belief bars if there are any."""
        assert self._robot_scene is not None
        left, top, width, height = GUI_PANEL.pixels(surface.get_size())
        used = self.panel_rect(rows)[3] + 8 if rows else 0
        rect = (left, top + used, width, height - used)
        if rect[3] < 60:  # cannot happen with BARS_BESIDE_ROBOT's rows; never draw a squashed view
            return
        draw_robot_view(
            surface,
            self._small_font,
            RobotViewLayout(rect),
            self._robot_scene,
            self._robot_xyz,
            self._robot_trail,
        )

    def _text(self, text: str, font: Any, colour: tuple[int, int, int]) -> Any:
        # Rendering text is the slowest part of a frame; the score changes a few times a second.
        key = f"{id(font)}:{colour}:{text}"
        cached = self._text_cache.get(key)
        if cached is None:
            if len(self._text_cache) > 256:
                self._text_cache.clear()
            cached = self._text_cache[key] = font.render(text, True, colour)
        return cached

    def _require_open(self) -> Any:
        if self._surface is None:
            raise DeviceError("the distractor window is not open; call connect() first")
        return self._surface

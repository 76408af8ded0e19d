"""Drawing the participant's cards (:mod:`~labkit.devices.distractor.cards`) in the pygame window,
and reading a questionnaire answer from a click or a key.

:class:`CardView` draws on the window's surface; it holds no game state. A question is laid out
as a row of ``points`` numbered boxes between the scale's two anchors, and, under them, the
"prefer not to answer" and "previous question" boxes when they apply; :meth:`CardView.answer_of`
turns a pygame event into the answer it gives (a number, :data:`DECLINE`, :data:`BACK`) or
``None``. The comment is typed into a text box (:class:`TextEntry`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from labkit.devices.distractor.cards import PhaseCard, ScreenQuestion

__all__ = ["BACK", "DECLINE", "CardView", "TextEntry"]

#: The answer that goes back to correct the previous item.
BACK = "back"
#: The answer "prefer not to answer".
DECLINE = "decline"

_BACKGROUND = (24, 26, 32)
_TEXT = (225, 225, 225)
_DIM = (160, 165, 175)
_BOX = (52, 58, 72)
_BOX_EDGE = (110, 120, 140)
_CHOSEN = (70, 150, 240)
_STOPPED = (200, 60, 50)


@dataclass
class TextEntry:
    """The comment being typed: text so far; Enter submits, Backspace deletes."""

    prompt: str
    text: str = ""
    done: bool = field(default=False)

    def handle(self, event: Any, pygame: Any) -> bool:
        """Take a key or text event; ``True`` once Enter submitted the text."""
        if event.type == pygame.TEXTINPUT:
            self.text = (self.text + event.text)[:500]
        elif event.type == pygame.KEYDOWN and event.key in (pygame.K_RETURN, pygame.K_KP_ENTER):
            self.done = True
        elif event.type == pygame.KEYDOWN and event.key == pygame.K_BACKSPACE:
            self.text = self.text[:-1]
        return self.done


class CardView:
    """Draws cards and questions on ``surface`` with the window's fonts."""

    def __init__(self, surface: Any, font: Any, small_font: Any) -> None:
        import pygame

        self._pygame = pygame
        self.surface = surface
        self.font = font
        self.small = small_font
        height = surface.get_height()
        self.big = pygame.font.Font(None, max(28, height // 12))
        self._images: dict[str, Any] = {}
        self._boxes: list[tuple[Any, int | str]] = []

    # --- phase cards -----------------------------------------------------------------------
    def draw_card(self, card: PhaseCard) -> None:
        """The card's title, lines, image and key bindings, centred; no flip."""
        pygame, surface = self._pygame, self.surface
        width, height = surface.get_size()
        surface.fill(_BACKGROUND)
        colour = _STOPPED if card.phase == "stopped" else _TEXT
        y = height // 8
        y = self._centred(card.title, self.big, colour, y) + height // 30
        for line in card.lines:
            y = self._centred(line, self.font, _TEXT, y) + height // 80
        if card.image:
            image = self._image(card.image)
            if image is not None:
                room_h = max(1, height - y - height // 12)
                scale = min(1.0, (width * 0.6) / image.get_width(), room_h / image.get_height())
                if scale < 1.0:
                    size = (round(image.get_width() * scale), round(image.get_height() * scale))
                    image = pygame.transform.smoothscale(image, size)
                surface.blit(image, image.get_rect(midtop=(width // 2, y + height // 40)))
                y += image.get_height() + height // 20
        if card.bindings:
            y += height // 40
            y = self._centred("Controls", self.font, _DIM, y) + height // 80
            keys_x, action_x = width // 6, width // 2
            for keys, action in card.bindings:
                surface.blit(self._render(keys, self.small, _TEXT), (keys_x, y))
                surface.blit(self._render(action, self.small, _DIM), (action_x, y))
                y += self.small.get_linesize() + 2

    # --- the questionnaire -----------------------------------------------------------------
    def draw_question(self, question: ScreenQuestion) -> None:
        """Item k of n, its text, the scale's boxes and the extra choices; no flip."""
        pygame, surface = self._pygame, self.surface
        width, height = surface.get_size()
        surface.fill(_BACKGROUND)
        k, n = question.position
        y = height // 10
        y = self._centred(f"{question.condition_name}: question {k} of {n}", self.font, _DIM, y)
        y = self._wrapped(question.text, self.big, _TEXT, y + height // 20, width * 0.8)
        if question.previous is not None:
            y = self._centred(
                f"Correcting: your answer was {question.previous}. Choose the new one.",
                self.small,
                _DIM,
                y + height // 40,
            )
        self._boxes = []
        points = question.points
        box = min(width * 0.8 / points, height * 0.12)
        gap = box * 0.15
        row_w = points * box - gap
        left = (width - row_w) / 2
        top = y + height // 12
        for index, value in enumerate(question.values):
            rect = pygame.Rect(
                round(left + index * box), round(top), round(box - gap), round(box - gap)
            )
            self._button(rect, str(value), chosen=question.previous == str(value))
            self._boxes.append((rect, value))
        anchors_y = top + box + height // 80
        low, high = question.anchors
        surface.blit(self._render(low, self.small, _DIM), (round(left), round(anchors_y)))
        label = self._render(high, self.small, _DIM)
        surface.blit(label, label.get_rect(topright=(round(left + row_w), round(anchors_y))))
        extra_y = anchors_y + height // 12
        extras: list[tuple[str, int | str]] = []
        if question.can_decline:
            extras.append(("Prefer not to answer (0)", DECLINE))
        if k > 1:
            extras.append(("Previous question (Backspace)", BACK))
        x = width / 2 - (len(extras) * width * 0.3) / 2
        for text, extra in extras:
            rect = pygame.Rect(round(x), round(extra_y), round(width * 0.28), round(height * 0.08))
            self._button(rect, text, chosen=False)
            self._boxes.append((rect, extra))
            x += width * 0.3
        values = question.values
        hint = (
            f"Click a box or press {values[0]} to {values[-1]}"
            if question.keyed
            else f"Click a box ({values[0]} to {values[-1]})"
        )
        self._centred(hint, self.small, _DIM, height - height // 10)

    @property
    def boxes(self) -> list[tuple[int | str, tuple[int, int, int, int]]]:
        """The answer boxes of the question drawn last: ``(answer, (left, top, w, h))``, px."""
        return [(value, (r.left, r.top, r.width, r.height)) for r, value in self._boxes]

    def answer_of(self, event: Any, question: ScreenQuestion) -> int | str | None:
        """The answer ``event`` gives to ``question`` (a click on a box or a key), or None."""
        pygame = self._pygame
        if event.type == pygame.MOUSEBUTTONDOWN and getattr(event, "button", 1) == 1:
            for rect, value in self._boxes:
                if rect.collidepoint(event.pos):
                    return value
            return None
        if event.type != pygame.KEYDOWN:
            return None
        k = question.position[0]
        if event.key == pygame.K_BACKSPACE and k > 1:
            return BACK
        digit = _digit(event, pygame)
        if digit is None:
            return None
        if digit == 0:
            return DECLINE if question.can_decline else None
        return digit if question.keyed and digit in question.values else None

    def draw_entry(self, entry: TextEntry, condition_name: str) -> None:
        """The comment box: the prompt, what was typed, how to finish; no flip."""
        pygame, surface = self._pygame, self.surface
        width, height = surface.get_size()
        surface.fill(_BACKGROUND)
        y = self._wrapped(entry.prompt, self.font, _TEXT, height // 6, width * 0.8)
        rect = pygame.Rect(round(width * 0.1), y + height // 20, round(width * 0.8), height // 5)
        pygame.draw.rect(surface, _BOX, rect, border_radius=6)
        pygame.draw.rect(surface, _BOX_EDGE, rect, 2, border_radius=6)
        self._wrapped(entry.text + "_", self.small, _TEXT, rect.top + 10, rect.width - 20)
        self._centred(
            f"{condition_name}: type a comment, or press Enter to skip",
            self.small,
            _DIM,
            rect.bottom + height // 30,
        )

    # --- helpers -------------------------------------------------------------------------
    def _button(self, rect: Any, text: str, *, chosen: bool) -> None:
        pygame = self._pygame
        pygame.draw.rect(self.surface, _CHOSEN if chosen else _BOX, rect, border_radius=6)
        pygame.draw.rect(self.surface, _BOX_EDGE, rect, 2, border_radius=6)
        label = self._render(text, self.font if len(text) < 3 else self.small, _TEXT)
        self.surface.blit(label, label.get_rect(center=rect.center))

    def _render(self, text: str, font: Any, colour: tuple[int, int, int]) -> Any:
        return font.render(text, True, colour)

    def _centred(self, text: str, font: Any, colour: tuple[int, int, int], y: int) -> int:
        label = self._render(text, font, colour)
        self.surface.blit(label, label.get_rect(midtop=(self.surface.get_width() // 2, y)))
        return int(y + label.get_height())

    def _wrapped(
        self, text: str, font: Any, colour: tuple[int, int, int], y: int, max_w: float
    ) -> int:
        line = ""
        for word in text.split():
            candidate = f"{line} {word}".strip()
            if line and font.size(candidate)[0] > max_w:
                y = self._centred(line, font, colour, y)
                line = word
            else:
                line = candidate
        if line:
            y = self._centred(line, font, colour, y)
        return int(y)

    def _image(self, path: str) -> Any:
        if path not in self._images:
            try:
                self._images[path] = self._pygame.image.load(str(Path(path))).convert()
            except (self._pygame.error, OSError, FileNotFoundError):
                self._images[path] = None
        return self._images[path]


def _digit(event: Any, pygame: Any) -> int | None:
    """The digit a key event typed (the number row or the keypad), else None."""
    typed = getattr(event, "unicode", "")
    if len(typed) == 1 and typed.isdigit():
        return int(typed)
    if pygame.K_0 <= event.key <= pygame.K_9:
        return int(event.key - pygame.K_0)
    return None

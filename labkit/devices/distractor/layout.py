"""The participant screen's layout, in normalised screen coordinates: where the GUI panel is.

One definition serves two readers. :class:`~labkit.devices.distractor.screen.DistractorScreen`
draws the belief panel inside :data:`GUI_PANEL`, and
:class:`~labkit.devices.distractor.game.DistractorGame` never moves its target into that
rectangle, in every condition, so that the distractor is the same game (and its score the same
measure) whether or not the panel is shown.

Coordinates are fractions of the window, ``(0, 0)`` top-left and ``(1, 1)`` bottom-right, as
everywhere in the distractor.

Examples
--------
>>> round(GUI_PANEL.right, 4), round(GUI_PANEL.bottom, 4)
(0.98, 0.5315)
>>> GUI_PANEL.row_height(4) == PANEL_ROW_HEIGHT
True
>>> GUI_PANEL.row_height(64) < PANEL_ROW_HEIGHT    # many goals: the rows get thinner
True
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "BARS_BESIDE_ROBOT",
    "GUI_PANEL",
    "PANEL_HEADER_HEIGHT",
    "PANEL_ROWS",
    "PANEL_ROW_HEIGHT",
    "Rect",
]

#: Height of the panel's title line ("Robot's guess"), a fraction of the window's height.
PANEL_HEADER_HEIGHT = 0.045
#: Height of one goal's row at most, a fraction of the window's height.
PANEL_ROW_HEIGHT = 0.055
#: Goals whose rows fit at full height (the bundled tasks have at most 8).
PANEL_ROWS = 8
# Space under the last row, in rows.
_PANEL_FOOT_ROWS = 0.3


@dataclass(frozen=True, slots=True)
class Rect:
    """An axis-aligned rectangle, normalised screen coordinates.

    Attributes
    ----------
    left, top, width, height : float
        The rectangle's top-left corner and size, fractions of the window.
    """

    left: float
    top: float
    width: float
    height: float

    @property
    def right(self) -> float:
        return self.left + self.width

    @property
    def bottom(self) -> float:
        return self.top + self.height

    def pixels(self, size_px: tuple[int, int]) -> tuple[int, int, int, int]:
        """``(left, top, width, height)`` in whole pixels of a ``size_px`` window, rounded
        inwards so that the pixel rectangle never leaves this one."""
        width, height = size_px
        left, top = _ceil(self.left * width), _ceil(self.top * height)
        right, bottom = int(self.right * width + 1e-9), int(self.bottom * height + 1e-9)
        return (left, top, right - left, bottom - top)

    def row_height(self, rows: int) -> float:
        """Height of each of ``rows`` goal rows in this panel: :data:`PANEL_ROW_HEIGHT`, or less
        so that the header, the rows and the foot fit inside the panel."""
        room = self.height - PANEL_HEADER_HEIGHT
        return min(PANEL_ROW_HEIGHT, room / (max(rows, 1) + _PANEL_FOOT_ROWS))

    def used_height(self, rows: int) -> float:
        """Height of a panel of ``rows`` goal rows drawn from this one's top (at most its own)."""
        needed = PANEL_HEADER_HEIGHT + self.row_height(rows) * (max(rows, 1) + _PANEL_FOOT_ROWS)
        return min(self.height, needed)


def _ceil(value: float) -> int:
    whole = int(value)
    return whole if value - whole < 1e-9 else whole + 1


#: Where the GUI condition's belief panel may be drawn (top right), and where the distractor
#: target never goes in any condition.
GUI_PANEL = Rect(
    left=0.66,
    top=0.03,
    width=0.32,
    height=PANEL_HEADER_HEIGHT + PANEL_ROW_HEIGHT * (PANEL_ROWS + _PANEL_FOOT_ROWS),
)

#: Where the belief bars go when the simulated robot's views share the panel: its top 60 %, so
#: that eight goals' rows (about 25 px each in an 800 px window) leave the views the rest.
BARS_BESIDE_ROBOT = Rect(
    left=GUI_PANEL.left, top=GUI_PANEL.top, width=GUI_PANEL.width, height=0.6 * GUI_PANEL.height
)

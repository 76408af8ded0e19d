"""The GUI channel (the paper's baseline): belief bars and a critical-state alert on the screen.

At the screen's update rate the channel computes a :class:`~labkit.devices.views.GuiView`
(the belief over each goal, labelled with the goals' display names, and a text alert while the
state is critical), records it on ``/gui/state`` and hands it to the distractor screen. Only the
GUI condition enables this channel, so in every other condition the screen never receives
anything of the robot's inference.

What the alert says is the protocol's ``feedback.gui_alert``: ``critical`` (default), a fixed
text; ``prompt``, as the original study's GUI did (``teleop_task1-3.py``: a Tk label set to
"Critical State Z!" on every loop whose cost was over the task's threshold, cleared below it,
with no trigger flag): the most informative prompt by name
(:meth:`labkit.autonomy.SharedAutonomy.alert_prompt`), renamed at every update for as long as
the state stays critical, whether or not the wristband gave that prompt before. When the best
prompt's own threshold is not passed (the original's rotation text needed C > 0.15) the alert
keeps the prompt it named last in this critical stretch (the label kept its text), or the fixed
text if it named none yet.

Examples
--------
>>> import numpy as np
>>> gui_payload(7, GuiView(("Top", "Bottom"), np.array([0.5, 0.5]), alert=True),
...             ("top", "bottom"))["alert_text"]
'The robot is unsure: please guide it'
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from labkit.channels import GUI_STATE
from labkit.devices.views import GuiView
from labkit.feedback.channel import (
    FeedbackChannel,
    FeedbackContext,
    FeedbackError,
    Pacer,
)

if TYPE_CHECKING:
    from labkit.autonomy import Tick

__all__ = ["GuiChannel", "gui_payload"]


def gui_payload(index: int, view: GuiView, goal_ids: tuple[str, ...]) -> dict[str, Any]:
    """The ``/gui/state`` message of ``view`` shown at control tick ``index``."""
    return {
        "tick": index,
        "shown": True,
        "belief": view.belief,
        "goal_ids": goal_ids,
        "alert": view.alert,
        "alert_text": view.alert_text if view.alert else None,
    }


class GuiChannel(FeedbackChannel):
    """Computes, records and shows the GUI view at the screen's rate."""

    id = "gui"
    alerts = True  # the text alert at critical states

    def __init__(self) -> None:
        self._ctx: FeedbackContext | None = None
        self._pacer = Pacer(1.0, 0)
        self._ids: tuple[str, ...] = ()
        #: The last view handed to the screen, or None.
        self.view: GuiView | None = None
        #: Views shown this trial.
        self.updates = 0
        #: The prompt the alert named last in the current critical stretch (``gui_alert:
        #: prompt``), or None.
        self._named_last: str | None = None

    def start(self, ctx: FeedbackContext) -> None:
        self._ctx = ctx
        self._pacer = Pacer(ctx.gui_update_hz, ctx.start_ns)
        self._ids = tuple(ctx.goal_ids)
        self.view = None
        self.updates = 0
        self._named_last = None

    def idle_until_ns(self) -> int:
        return self._pacer.next_ns  # on_tick draws only when its pacer is due

    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
        if not self._pacer.due(t_ns):
            return
        ctx = self._ctx
        if ctx is None:
            raise FeedbackError("the GUI channel got a tick before start(); start it first")
        view = GuiView(ctx.goal_names, tick.belief, alert=tick.critical)
        if ctx.gui_alert == "prompt" and ctx.alert_prompt is not None:
            view = self._named(view, ctx, tick, state)
        ctx.write(GUI_STATE, t_ns, gui_payload(index, view, self._ids))
        if ctx.screen is not None:
            ctx.screen(view)
        self.view = view
        self.updates += 1

    def _named(self, view: GuiView, ctx: FeedbackContext, tick: Tick, state: np.ndarray) -> GuiView:
        """``view`` with its alert naming the prompt (``gui_alert: prompt``, module docstring)."""
        if not tick.critical:
            self._named_last = None
            return view
        assert ctx.alert_prompt is not None
        u = ctx.alert_prompt(state, tick.criticality)
        prompt = ctx.prompt_ids[u] if u is not None else self._named_last
        self._named_last = prompt
        if prompt is None:
            return view
        return GuiView(
            view.goal_names,
            view.belief,
            alert=True,
            alert_text=f"Critical state: {prompt.replace('_', ' ')}!",
            alert_prompt=prompt,
        )

    def stop(self) -> None:
        self._ctx = None
        self.view = None

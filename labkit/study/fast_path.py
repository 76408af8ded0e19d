"""The contract of a trial's fast path: ticks run elsewhere, handed back as if stepped.

The trial loop asks its controller's fast path, after each ordinary tick, to run the ticks
that follow it for as long as it can show they would do nothing but what it computes; it
returns how many it ran (0: the next tick is an ordinary one). Design runs inject one
(:class:`labkit.design.quiet_ticks.QuietTicks`, compiled); sessions with a person never do.
The study layer defines the contract and never imports an implementation.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from labkit.study.scheduler import FixedRateScheduler
    from labkit.study.trial_controller import TrialController

__all__ = ["FastPath", "FastPathFactory"]


class FastPath(Protocol):
    """Runs a started trial's ticks in bulk where that gives the loop's own results."""

    def run(self, scheduler: FixedRateScheduler) -> int:
        """Run the ticks that follow the last one, up to the next one anything else is due at;
        how many (0 when the next tick must be an ordinary one)."""
        ...


#: Builds the fast path of a started trial, or ``None`` where it does not apply to it.
FastPathFactory = Callable[["TrialController"], "FastPath | None"]

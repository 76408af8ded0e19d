"""One row of a session's plan, as the ledger takes it (:meth:`Ledger.plan_trials`).

A module of its own so that whoever only builds plans (``labkit.study.plan``, the design runs)
does not import the database layer.

Examples
--------
>>> PlannedTrial(0, "gui", "placing")
PlannedTrial(block=0, condition='gui', task='placing', practice=False)
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["PlannedTrial"]


class PlannedTrial(NamedTuple):
    """One trial to plan: its block's position in the order, condition, task, practice flag."""

    block: int
    condition: str
    task: str
    practice: bool = False

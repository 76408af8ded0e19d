"""A session's plan: which trials it runs, in which order (the ledger's planned rows)."""

from __future__ import annotations

from labkit.protocol.model import Protocol
from labkit.record.planned_trial import PlannedTrial

__all__ = ["plan_session"]


def plan_session(
    protocol: Protocol, order: list[str], *, familiarisation: bool
) -> list[PlannedTrial]:
    """The trials of a session: per condition in ``order``, familiarisation then each task."""
    plan = []
    practice_task = protocol.familiarisation_task or protocol.task_ids[0]
    for block, condition in enumerate(order):
        if familiarisation and protocol.familiarisation_max_s > 0:
            plan.append(PlannedTrial(block, condition, practice_task, True))
        plan.extend(PlannedTrial(block, condition, task) for task in protocol.task_ids)
    return plan

"""A session's plan: which trials it runs, in which order (the ledger's planned rows)."""

from __future__ import annotations

from labkit.protocol.model import Protocol
from labkit.record.planned_trial import PlannedTrial

__all__ = ["plan_session"]


def plan_session(
    protocol: Protocol, order: list[str], *, familiarisation: bool
) -> list[PlannedTrial]:
    """The trials of a session: per condition in ``order``, familiarisation then each of the
    condition's tasks (:meth:`~labkit.protocol.model.Protocol.tasks_for`; the practice task is
    the protocol's familiarisation task, else the condition's first)."""
    plan = []
    for block, condition in enumerate(order):
        tasks = protocol.tasks_for(condition)
        if familiarisation and protocol.familiarisation_max_s > 0:
            practice_task = protocol.familiarisation_task or tasks[0]
            plan.append(PlannedTrial(block, condition, practice_task, True))
        plan.extend(PlannedTrial(block, condition, task) for task in tasks)
    return plan

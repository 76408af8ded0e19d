"""A participant's own trial numbers ("trial 3 of 16"), not the study-wide ledger ids.

A participant's planned trials are numbered from 1 in plan order (session, then position),
familiarisations apart: a practice trial has no number. Every attempt at one planned trial
(a rerun after an abort) keeps that trial's number, so "trial 3, attempt 2" is the second try
at the participant's third trial.

Examples
--------
>>> from types import SimpleNamespace as Row
>>> rows = [Row(id=10, session_id=1, position=0, practice=True),
...         Row(id=11, session_id=1, position=1, practice=False),
...         Row(id=12, session_id=1, position=2, practice=False),
...         Row(id=15, session_id=1, position=1, practice=False)]   # a rerun of position 1
>>> numbers = trial_numbers(rows)
>>> [str(numbers[i]) for i in (10, 11, 15, 12)]
['practice', 'trial 1 of 2', 'trial 1 of 2', 'trial 2 of 2']

How far a participant is, in the one phrase the session's banner and ``session status`` share:

>>> done = [Row(id=10, session_id=1, position=0, practice=True, complete=False),
...         Row(id=11, session_id=1, position=1, practice=False, complete=False),
...         Row(id=15, session_id=1, position=1, practice=False, complete=True),
...         Row(id=12, session_id=1, position=2, practice=False, complete=False)]
>>> str(plan_progress(done))
'1 of 2 trials complete (and 0 of 1 practice trials, not counted)'
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol

__all__ = ["PlanProgress", "TrialNumber", "plan_progress", "trial_numbers"]


@dataclass(frozen=True)
class TrialNumber:
    """A trial's place in its participant's plan.

    Attributes
    ----------
    number : int or None
        From 1, in plan order; ``None`` for a familiarisation (practice) trial.
    total : int
        How many numbered (non-practice) trials the participant's plan has.
    """

    number: int | None
    total: int

    @property
    def practice(self) -> bool:
        """Whether this is a familiarisation trial (not counted)."""
        return self.number is None

    def __str__(self) -> str:
        return "practice" if self.number is None else f"trial {self.number} of {self.total}"


class TrialSlot(Protocol):
    """What numbering reads of a trial row (:class:`labkit.record.models.Trial` has it)."""

    @property
    def id(self) -> int: ...

    @property
    def session_id(self) -> int: ...

    @property
    def position(self) -> int: ...

    @property
    def practice(self) -> bool: ...


def trial_numbers(trials: Iterable[TrialSlot]) -> dict[int, TrialNumber]:
    """Number one participant's trial rows (every attempt); keyed by the ledger's trial id.

    ``trials`` are ledger rows (or anything with ``id``, ``session_id``, ``position`` and
    ``practice``) of one participant.
    """
    rows = list(trials)
    slots = sorted({(r.session_id, r.position) for r in rows if not r.practice})
    index = {slot: k for k, slot in enumerate(slots, start=1)}
    total = len(slots)
    return {
        r.id: TrialNumber(None if r.practice else index[(r.session_id, r.position)], total)
        for r in rows
    }


class ProgressSlot(TrialSlot, Protocol):
    """What :func:`plan_progress` reads of a trial row (:class:`labkit.record.models.Trial`)."""

    @property
    def complete(self) -> bool: ...


@dataclass(frozen=True)
class PlanProgress:
    """How many of a participant's planned trials are complete, practice apart.

    A planned trial (one ``(session, position)``) is complete when any attempt at it is; the
    counts are of planned trials, never of attempts, so a rerun does not add one.
    """

    done: int
    total: int
    practice_done: int
    practice_total: int

    def __str__(self) -> str:
        practice = (
            f" (and {self.practice_done} of {self.practice_total} practice trials, not counted)"
            if self.practice_total
            else ""
        )
        return f"{self.done} of {self.total} trials complete{practice}"


def plan_progress(trials: Iterable[ProgressSlot]) -> PlanProgress:
    """The progress of one participant's trial rows (every attempt, as :func:`trial_numbers`)."""
    rows = list(trials)
    slots = {(r.session_id, r.position) for r in rows if not r.practice}
    practice = {(r.session_id, r.position) for r in rows if r.practice}
    done = {(r.session_id, r.position) for r in rows if r.complete}
    return PlanProgress(len(slots & done), len(slots), len(practice & done), len(practice))

"""Allocation to the between-subjects factor, and the counterbalancing row within a group.

A protocol's ``design.between`` factor (``allocation: balanced``) allocates participants to
its k levels by **permuted blocks in enrolment order**: the fresh enrolments (those that take
no withdrawn participant's place) are cut into blocks of k, and block b holds every level once,
in the order of a permutation drawn from the study seed and b (``component_rng(seed,
"allocation", b)``). After every whole block the groups are of equal size, and at any moment
they differ by at most one.

Counterbalancing then runs *within* each group: the participant's row of the scheme (the
Williams square over the crossed conditions) is the number of fresh participants already in
their group, so each group on its own completes whole squares, and is balanced, at a multiple
of the square's rows. A replacement takes over the withdrawn participant's order and level
(:func:`labkit.study.enrolment.enrol`), as it takes their order in a design without groups.

Examples
--------
>>> groups = [between_level(("novice", "expert"), i, seed=3) for i in range(6)]
>>> [sorted(groups[b : b + 2]) for b in (0, 2, 4)]
[['expert', 'novice'], ['expert', 'novice'], ['expert', 'novice']]
>>> slot(("novice", "expert"), 5, seed=3) == (groups[5], groups[:5].count(groups[5]))
True
"""

from __future__ import annotations

from collections.abc import Sequence

from labkit.errors import StudyError
from labkit.protocol.model import Protocol
from labkit.seeding import component_rng

__all__ = ["between_level", "protocol_slot", "slot"]


def between_level(levels: Sequence[str], fresh_index: int, *, seed: int) -> str:
    """The level of the ``fresh_index``-th fresh enrolment (from 0): its place in its permuted
    block of ``len(levels)``."""
    if fresh_index < 0:
        raise StudyError(f"an enrolment index is >= 0; got {fresh_index}")
    if not levels:
        raise StudyError("a between-subjects factor needs levels to allocate to")
    k = len(levels)
    block, place = divmod(fresh_index, k)
    order = component_rng(seed, "allocation", block).permutation(k)
    return levels[int(order[place])]


def slot(levels: Sequence[str], fresh_index: int, *, seed: int) -> tuple[str, int]:
    """``(level, row)`` of the ``fresh_index``-th fresh enrolment: its group, and how many
    fresh enrolments before it are in that group (its counterbalancing row)."""
    level = between_level(levels, fresh_index, seed=seed)
    row = sum(between_level(levels, j, seed=seed) == level for j in range(fresh_index))
    return level, row


def protocol_slot(protocol: Protocol, fresh_index: int) -> tuple[str | None, int]:
    """:func:`slot` under ``protocol`` (seeded by its ``counterbalancing.seed``); without a
    between factor, ``(None, fresh_index)``: one group, the row is the enrolment index."""
    factor = protocol.between_factor
    if factor is None:
        return None, fresh_index
    return slot(factor.level_ids, fresh_index, seed=protocol.counterbalancing.seed or 0)

"""Compact letter display: which conditions differ, in one short label per condition.

Instead of a bracket per significant pair (up to six stacked brackets for four conditions), each
condition gets letters; two conditions that share a letter do not differ significantly, two that
share none do. The figures print the letters over the bars, one line high whatever the number of
pairs.
"""

from __future__ import annotations

import string
from collections.abc import Iterable, Sequence

from labkit.errors import AnalysisInputError

__all__ = ["compact_letters"]


def compact_letters(levels: Sequence[str], different: Iterable[tuple[str, str]]) -> dict[str, str]:
    """Letters per level such that two levels share a letter exactly when they do not differ.

    Parameters
    ----------
    levels : sequence of str
        The conditions, in display order (letters are handed out in this order: the first
        level gets ``a``).
    different : iterable of (str, str)
        The pairs whose post-hoc test is significant (order within a pair does not matter).

    Returns
    -------
    letters : dict of str to str
        One string of letters per level, e.g. ``{"gui": "a", "haptic": "ab", "ar": "b"}``.

    Notes
    -----
    The insert-and-absorb algorithm of Piepho (2004). Start with one letter shared by every
    level. For each significant pair :math:`(i, j)`, every letter held by both is split in two,
    one copy without :math:`i` and one without :math:`j`; then a letter whose levels are a
    subset of another letter's is dropped (absorbed). A split separates only its own pair, and
    absorption removes only letters another one covers, so afterwards two levels share a letter
    if and only if their pair is not significant, with no redundant letter. Letters are then
    named ``a``, ``b``, … in the order of the first level (in ``levels``) that holds them.

    References
    ----------
    .. [1] Piepho, H.-P. (2004). An algorithm for a letter-based representation of
       all-pairwise comparisons. Journal of Computational and Graphical Statistics, 13(2),
       456-466.

    Examples
    --------
    GUI differs from AR+Haptic, nothing else differs:

    >>> compact_letters(["gui", "haptic", "ar", "ar_haptic"], [("gui", "ar_haptic")])
    {'gui': 'a', 'haptic': 'ab', 'ar': 'ab', 'ar_haptic': 'b'}
    >>> compact_letters(["a", "b", "c"], [])
    {'a': 'a', 'b': 'a', 'c': 'a'}
    """
    order = list(levels)
    if len(set(order)) != len(order):
        raise AnalysisInputError(f"compact letters need distinct levels; found {order}")
    rank = {level: i for i, level in enumerate(order)}
    pairs = []
    for a, b in different:
        if a not in rank or b not in rank or a == b:
            raise AnalysisInputError(
                f"a significant pair must name two of the levels {order}; found ({a!r}, {b!r})"
            )
        pairs.append((a, b))
    columns: list[frozenset[str]] = [frozenset(order)] if order else []
    for a, b in pairs:
        split: list[frozenset[str]] = []
        for column in columns:
            if a in column and b in column:
                split += [column - {a}, column - {b}]
            else:
                split.append(column)
        # absorb: drop a column covered by another (and duplicates, keeping the first)
        columns = [
            column
            for i, column in enumerate(split)
            if not any(
                column < other or (column == other and j < i) for j, other in enumerate(split)
            )
        ]
    columns.sort(key=lambda column: sorted(rank[level] for level in column))
    if len(columns) > len(string.ascii_letters):
        raise AnalysisInputError(f"more letters needed ({len(columns)}) than the alphabet has")
    names = dict(zip(columns, string.ascii_letters, strict=False))
    return {
        level: "".join(names[column] for column in columns if level in column) for level in order
    }

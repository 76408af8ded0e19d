"""Counterbalancing: the order in which a participant meets the study's conditions.

Three schemes, named as a protocol names them:

* ``"williams"`` (the default): a balanced Latin square (Williams design). Over each cycle of
  rows, every condition takes every position equally often *and* immediately follows every
  other condition equally often, which balances first-order carry-over effects. With an even
  number of conditions n one n×n square suffices; with an odd n the square and its mirror image
  (2n rows) are needed.
* ``"all_permutations"``: every one of the n! orders once per cycle, in lexicographic order.
* ``"random"``: an order drawn from the session seed and the enrolment index (reproducible).

Rows are assigned by enrolment index: participant ``i`` (from 0) gets row ``i mod rows``. A study
is balanced when its number of participants is a multiple of the scheme's cycle length
(:func:`is_balanced`), which ``session status`` reports.

A factorial design is counterbalanced over its *crossed* conditions, as one list: a 2×2's four
conditions (``gui_haptic-low``, ``gui_haptic-high``, ``ar_haptic-low``, ``ar_haptic-high``) get
the 4-row Williams square, so every crossed condition takes every position once and follows
every other once per four participants, which balances each factor's levels and their
interaction for position and first-order carry-over alike. With a between-subjects factor the
row is the participant's index *within its group* (:mod:`labkit.study.allocation`), so each
group completes whole squares on its own.

Examples
--------
>>> williams_square(4)
[[0, 1, 3, 2], [1, 2, 0, 3], [2, 3, 1, 0], [3, 0, 2, 1]]
>>> condition_order(["gui", "ar", "haptic", "ar_haptic"], 1)
['ar', 'haptic', 'gui', 'ar_haptic']
>>> is_balanced(10, 4), is_balanced(8, 4), cycle_length(3)
(False, True, 6)
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Literal, TypeVar

from labkit.errors import StudyError
from labkit.seeding import component_rng

__all__ = [
    "SCHEMES",
    "CounterbalanceError",
    "Scheme",
    "all_permutations",
    "condition_order",
    "cycle_length",
    "is_balanced",
    "order_rows",
    "random_order",
    "williams_square",
]

Scheme = Literal["williams", "all_permutations", "random"]
#: The scheme names a protocol may give.
SCHEMES: tuple[str, ...] = ("williams", "all_permutations", "random")

T = TypeVar("T")


class CounterbalanceError(StudyError, ValueError):
    """An unknown scheme, or a number of conditions or an index out of range."""


def _check_n(n: int) -> None:
    if n < 1:
        raise CounterbalanceError(f"need at least one condition to order; got n={n}")


def williams_square(n: int) -> list[list[int]]:
    """Rows of the balanced Latin square (Williams design) over conditions ``0 … n-1``.

    Parameters
    ----------
    n : int
        Number of conditions (≥ 1).

    Returns
    -------
    list of list of int
        ``n`` rows when ``n`` is even, ``2n`` when it is odd; each row is an order of the
        conditions.

    Notes
    -----
    The first row is :math:`0, 1, n-1, 2, n-2, \\dots` (alternately up from the start and down
    from the end); row :math:`i` adds :math:`i` to every entry modulo :math:`n`. Successive
    differences of the first row run through every non-zero residue once, which makes every
    ordered pair adjacent exactly once over the ``n`` rows when ``n`` is even. For odd ``n``
    each pair is adjacent in one direction only, so the mirror images of the rows are appended.

    References
    ----------
    Williams, E. J. (1949). Experimental designs balanced for the estimation of residual
    effects of treatments. *Australian Journal of Scientific Research A*, 2(2), 149–168.

    Examples
    --------
    >>> williams_square(3)
    [[0, 1, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0], [0, 2, 1], [1, 0, 2]]
    """
    _check_n(n)
    first = _williams_first_row(n)
    rows = [[(c + i) % n for c in first] for i in range(n)]
    if n % 2 == 1:
        rows += [row[::-1] for row in rows]
    return rows


def _williams_first_row(n: int) -> list[int]:
    """``0, 1, n-1, 2, n-2, …``: the first row of the Williams square."""
    row = [0]
    up, down = 1, n - 1
    for k in range(1, n):
        if k % 2 == 1:
            row.append(up)
            up += 1
        else:
            row.append(down)
            down -= 1
    return row


def all_permutations(n: int) -> list[list[int]]:
    """Every order of conditions ``0 … n-1``, lexicographically (``n!`` rows).

    Examples
    --------
    >>> all_permutations(3)[:3]
    [[0, 1, 2], [0, 2, 1], [1, 0, 2]]
    """
    _check_n(n)
    return [list(p) for p in itertools.permutations(range(n))]


def random_order(n: int, index: int, *, seed: int) -> list[int]:
    """A seeded random order of ``0 … n-1`` for enrolment index ``index``.

    The same ``seed`` and ``index`` always give the same order; the draw comes from the
    component generator ``("counterbalance", index)`` of the study seed.

    Examples
    --------
    >>> random_order(4, 2, seed=7) == random_order(4, 2, seed=7)
    True
    >>> sorted(random_order(4, 2, seed=7))
    [0, 1, 2, 3]
    """
    _check_n(n)
    if index < 0:
        raise CounterbalanceError(f"enrolment index must be >= 0; got {index}")
    rng = component_rng(seed, "counterbalance", index)
    return [int(c) for c in rng.permutation(n)]


def order_rows(n: int, scheme: str = "williams") -> list[list[int]]:
    """The rows of a deterministic scheme (``williams`` or ``all_permutations``)."""
    if scheme == "williams":
        return williams_square(n)
    if scheme == "all_permutations":
        return all_permutations(n)
    raise CounterbalanceError(
        f"scheme {scheme!r} has no fixed rows; expected 'williams' or 'all_permutations'"
    )


def cycle_length(n: int, scheme: str = "williams") -> int:
    """Participants per complete cycle of the scheme (1 for ``random``, which never balances).

    Examples
    --------
    >>> cycle_length(4), cycle_length(4, "all_permutations"), cycle_length(4, "random")
    (4, 24, 1)
    """
    _check_scheme(scheme)
    _check_n(n)
    if scheme == "random":
        return 1
    if scheme == "all_permutations":
        return _factorial(n)
    return n if n % 2 == 0 else 2 * n


def _factorial(n: int) -> int:
    out = 1
    for k in range(2, n + 1):
        out *= k
    return out


def is_balanced(n_participants: int, n_conditions: int, scheme: str = "williams") -> bool:
    """Whether ``n_participants`` complete whole cycles of the scheme.

    A ``random`` order is never balanced by construction, so it reports ``False`` (unless there
    is a single condition, or no participants yet).

    Examples
    --------
    >>> is_balanced(12, 4), is_balanced(6, 3), is_balanced(3, 3), is_balanced(10, 4, "random")
    (True, True, False, False)
    """
    _check_scheme(scheme)
    if n_participants < 0:
        raise CounterbalanceError(f"number of participants must be >= 0; got {n_participants}")
    if n_conditions == 1 or n_participants == 0:
        return True
    if scheme == "random":
        return False
    return n_participants % cycle_length(n_conditions, scheme) == 0


def _check_scheme(scheme: str) -> None:
    if scheme not in SCHEMES:
        raise CounterbalanceError(
            f"unknown counterbalancing scheme {scheme!r}; expected one of {', '.join(SCHEMES)}"
        )


def condition_order(
    conditions: Sequence[T], index: int, scheme: str = "williams", *, seed: int = 0
) -> list[T]:
    """The order of ``conditions`` for the participant enrolled ``index``-th (from 0).

    Parameters
    ----------
    conditions : sequence
        The protocol's conditions (ids or objects), in protocol order.
    index : int
        Enrolment index, from 0; deterministic schemes use row ``index mod cycle``.
    scheme : {"williams", "all_permutations", "random"}
        The protocol's counterbalancing scheme.
    seed : int
        The study seed (only ``random`` uses it).

    Returns
    -------
    list
        ``conditions`` reordered.

    Examples
    --------
    >>> condition_order("ABCD", 0), condition_order("ABCD", 4)
    (['A', 'B', 'D', 'C'], ['A', 'B', 'D', 'C'])
    """
    _check_scheme(scheme)
    if index < 0:
        raise CounterbalanceError(f"enrolment index must be >= 0; got {index}")
    n = len(conditions)
    _check_n(n)
    if scheme == "random":
        row = random_order(n, index, seed=seed)
    elif scheme == "all_permutations":
        row = _nth_permutation(n, index % cycle_length(n, scheme))
    else:
        rows = williams_square(n)
        row = rows[index % len(rows)]
    return [conditions[c] for c in row]


def _nth_permutation(n: int, k: int) -> list[int]:
    """The ``k``-th permutation of ``0 … n-1`` in lexicographic order, without listing them."""
    pool = list(range(n))
    out = []
    for size in range(n, 0, -1):
        block = _factorial(size - 1)
        out.append(pool.pop(k // block))
        k %= block
    return out

"""Balance properties of the counterbalancing schemes (positions and first-order carry-over)."""

from __future__ import annotations

import itertools
from collections import Counter

import pytest
from hypothesis import given
from hypothesis import strategies as st

from labkit.study.counterbalance import (
    CounterbalanceError,
    all_permutations,
    condition_order,
    cycle_length,
    is_balanced,
    random_order,
    williams_square,
)

CONDITIONS = ["gui", "ar", "haptic", "ar_haptic"]


def _position_counts(orders: list[list[str]]) -> Counter:
    return Counter((c, pos) for order in orders for pos, c in enumerate(order))


def _adjacent_counts(orders: list[list[str]]) -> Counter:
    return Counter((a, b) for order in orders for a, b in itertools.pairwise(order))


@pytest.mark.parametrize("start", [0, 4, 8, 13])
def test_four_conditions_balanced_over_every_four_participants(start: int) -> None:
    # Any block of 4 consecutive enrolments aligned on the cycle is one full square.
    block = start - start % 4
    orders = [condition_order(CONDITIONS, i) for i in range(block, block + 4)]
    positions = _position_counts(orders)
    assert set(positions.values()) == {1}
    assert len(positions) == 16  # every condition in every position, once each
    adjacent = _adjacent_counts(orders)
    assert len(adjacent) == 12  # every ordered pair of distinct conditions...
    assert set(adjacent.values()) == {1}  # ...immediately follows exactly once


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 7, 8, 9])
def test_williams_square_is_balanced_for_even_and_odd_n(n: int) -> None:
    rows = williams_square(n)
    assert len(rows) == cycle_length(n) == (n if n % 2 == 0 else 2 * n)
    for row in rows:
        assert sorted(row) == list(range(n))
    names = [[str(c) for c in row] for row in rows]
    positions = _position_counts(names)
    assert len(positions) == n * n
    assert len(set(positions.values())) == 1
    if n > 1:
        adjacent = _adjacent_counts(names)
        assert len(adjacent) == n * (n - 1)
        assert len(set(adjacent.values())) == 1  # 1 for even n, 2 for odd n


def test_odd_n_needs_both_squares() -> None:
    # The first 3 rows alone do not balance carry-over for n = 3: some pair never occurs.
    names = [[str(c) for c in row] for row in williams_square(3)[:3]]
    assert len(_adjacent_counts(names)) < 6
    assert not is_balanced(3, 3)
    assert is_balanced(6, 3)


def test_all_permutations_and_its_cycle() -> None:
    perms = all_permutations(4)
    assert len(perms) == 24 == cycle_length(4, "all_permutations")
    assert len({tuple(p) for p in perms}) == 24
    orders = [condition_order(CONDITIONS, i, "all_permutations") for i in range(24)]
    assert orders == [[CONDITIONS[c] for c in p] for p in perms]
    assert condition_order(CONDITIONS, 24, "all_permutations") == orders[0]
    assert is_balanced(48, 4, "all_permutations")
    assert not is_balanced(12, 4, "all_permutations")


@given(st.integers(1, 6), st.integers(0, 500), st.integers(0, 2**31))
def test_random_order_is_a_reproducible_permutation(n: int, index: int, seed: int) -> None:
    a = random_order(n, index, seed=seed)
    assert sorted(a) == list(range(n))
    assert a == random_order(n, index, seed=seed)


def test_random_orders_differ_across_participants_and_seeds() -> None:
    orders = {tuple(condition_order(CONDITIONS, i, "random", seed=3)) for i in range(20)}
    assert len(orders) > 5
    other = [condition_order(CONDITIONS, i, "random", seed=4) for i in range(20)]
    assert other != [condition_order(CONDITIONS, i, "random", seed=3) for i in range(20)]
    assert not is_balanced(24, 4, "random")


def test_balance_report_for_session_status() -> None:
    assert is_balanced(0, 4)
    assert not is_balanced(10, 4)  # the paper's 10 participants: 2 rows are over-represented
    assert is_balanced(8, 4)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: condition_order(CONDITIONS, 0, "latin"), "unknown counterbalancing scheme"),
        (lambda: condition_order(CONDITIONS, -1), "enrolment index"),
        (lambda: condition_order([], 0), "at least one condition"),
        (lambda: is_balanced(-1, 4), "participants"),
    ],
)
def test_bad_input_raises_clear_errors(call, match: str) -> None:
    with pytest.raises(CounterbalanceError, match=match):
        call()

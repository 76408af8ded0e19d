"""The importer's bound on a pickle's content (labkit.record.importers.mullen2021): values counted
as if every shared list were copied, each distinct list measured once."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.errors import RecordError
from labkit.record.importers import load_pickle
from labkit.record.importers.mullen2021 import MAX_PICKLE_DEPTH, MAX_PICKLE_ITEMS, pickle_extent

HERE = Path("x.pkl")


def copied_extent(value: object, depth: int = 0) -> tuple[int, int]:
    """The definition walked naively, every use of a shared value walked again."""
    if isinstance(value, np.ndarray):
        return int(value.size), 0
    if isinstance(value, list | tuple | dict):
        children = list(value.values()) if isinstance(value, dict) else list(value)
        parts = [copied_extent(c, depth + 1) for c in children]
        return len(children) + sum(n for n, _ in parts), max((h + 1 for _, h in parts), default=0)
    return 1, 0


def _shared(draw_values: list[object], picks: list[tuple[str, list[int]]]) -> object:
    """Containers built from earlier ones by index, so later ones share earlier ones."""
    made: list[object] = list(draw_values)
    for kind, indices in picks:
        children = [made[i % len(made)] for i in indices]
        made.append(
            {str(k): c for k, c in enumerate(children)}
            if kind == "dict"
            else tuple(children)
            if kind == "tuple"
            else children
        )
    return made[-1]


LEAVES = st.lists(
    st.none()
    | st.floats(allow_nan=False)
    | st.integers()
    | st.text(max_size=2)
    | st.integers(0, 5).map(np.zeros),
    min_size=1,
    max_size=4,
)
PICKS = st.lists(
    st.tuples(st.sampled_from(["list", "tuple", "dict"]), st.lists(st.integers(0, 50), max_size=5)),
    min_size=1,
    max_size=7,
)


@settings(max_examples=200, derandomize=True, database=None)
@given(LEAVES, PICKS)
def test_the_extent_is_the_copied_values_count_and_height(leaves, picks) -> None:
    value = _shared(leaves, picks)
    expected = copied_extent(value)
    if expected[1] > MAX_PICKLE_DEPTH:
        with pytest.raises(RecordError, match="nested deeper than"):
            pickle_extent(value, HERE)
    else:
        assert pickle_extent(value, HERE) == expected


def test_a_shared_lists_bomb_is_refused_by_its_count(tmp_path: Path) -> None:
    # 60 references to one list, each holding 60 references to the next: 60^6 values.
    leaf: list = [0.0] * 60
    for _ in range(5):
        leaf = [leaf] * 60
    assert pickle_extent(leaf, HERE)[0] > 60**6 > MAX_PICKLE_ITEMS
    path = tmp_path / "bomb.pkl"
    path.write_bytes(pickle.dumps(leaf))
    with pytest.raises(RecordError, match=rf"holds more than {MAX_PICKLE_ITEMS} values"):
        load_pickle(path)


def test_deep_nesting_a_cycle_and_object_arrays_are_refused(tmp_path: Path) -> None:
    deep: list = [1.0]  # its float at depth 1
    for _ in range(MAX_PICKLE_DEPTH - 1):
        deep = [deep]
    assert (
        pickle_extent(deep, HERE) == copied_extent(deep) == (MAX_PICKLE_DEPTH + 1, MAX_PICKLE_DEPTH)
    )
    with pytest.raises(RecordError, match="nested deeper than"):
        pickle_extent([deep], HERE)  # a value at depth 9
    cycle: list = [1.0]
    cycle.append(cycle)
    with pytest.raises(RecordError, match="nested deeper than"):
        pickle_extent(cycle, HERE)
    with pytest.raises(RecordError, match="an array of Python objects"):
        pickle_extent([[np.array([None, 1], dtype=object)]], HERE)
    path = tmp_path / "rows.pkl"
    rows = [[0.1, np.zeros(3), np.full(8, 0.125)] for _ in range(5)]
    path.write_bytes(pickle.dumps(rows))
    assert len(load_pickle(path)) == 5
    assert pickle_extent(rows, HERE) == copied_extent(rows) == (5 + 5 * (3 + 1 + 3 + 8), 2)

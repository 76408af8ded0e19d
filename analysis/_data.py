"""Checks and reshaping shared by the statistics modules (private).

Every public statistics function takes a tidy long DataFrame; these helpers validate its columns,
average duplicate rows (and say so), and pivot to the subject × level matrix the tests need.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import pandas as pd

from labkit.errors import AnalysisInputError
from labkit.record.tables import check_columns

__all__ = [
    "DuplicatesAveragedWarning",
    "level_order",
    "subject_matrix",
]


class DuplicatesAveragedWarning(UserWarning):
    """Several rows shared one subject and level; their mean was used."""


def level_order(data: pd.DataFrame, within: str, order: Sequence[str] | None) -> list:
    """The levels of ``within``: ``order`` if given, else categorical order, else first seen."""
    present = list(pd.unique(data[within].dropna()))
    if order is not None:
        unknown = [level for level in present if level not in order]
        if unknown:
            raise AnalysisInputError(
                f"levels {unknown} of {within!r} are not in the given order {list(order)}"
            )
        return [level for level in order if level in present]
    if isinstance(data[within].dtype, pd.CategoricalDtype):
        return [level for level in data[within].cat.categories if level in present]
    return present


def subject_matrix(
    data: pd.DataFrame,
    *,
    dv: str,
    within: str,
    subject: str,
    order: Sequence[str] | None = None,
) -> tuple[pd.DataFrame, int, int]:
    """Pivot to one row per complete subject, one column per level (in order).

    Returns ``(wide, n_dropped, n_averaged)``: subjects missing any level are dropped listwise
    (``n_dropped`` of them); ``n_averaged`` counts the cells that averaged several rows, each of
    which also raises a :class:`DuplicatesAveragedWarning`.
    """
    check_columns(data, [dv, within, subject])
    values = pd.to_numeric(data[dv], errors="coerce")
    if values.notna().sum() == 0:
        raise AnalysisInputError(f"column {dv!r} has no numeric values")
    frame = pd.DataFrame(
        {"s": data[subject].to_numpy(), "w": data[within].astype(object).to_numpy(), "y": values}
    ).dropna(subset=["y"])
    levels = level_order(data, within, order)
    counts = frame.groupby(["s", "w"]).size()
    n_averaged = int((counts > 1).sum())
    if n_averaged:
        warnings.warn(
            f"{n_averaged} subject × {within} cells of {dv!r} had several rows; averaged them "
            f"(aggregate before testing to silence this)",
            DuplicatesAveragedWarning,
            stacklevel=3,
        )
    wide = frame.pivot_table(index="s", columns="w", values="y", aggfunc="mean")
    wide = wide.reindex(columns=levels)
    complete = wide.dropna()
    return complete, int(len(wide) - len(complete)), n_averaged

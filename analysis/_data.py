"""Checks and reshaping shared by the statistics modules (private).

Every public statistics function takes a tidy long DataFrame; these helpers validate its columns,
average duplicate rows (and say so), and pivot to the subject × level matrix the tests need.
:func:`with_factors` gives a frame of a factorial or mixed design its factor columns (one per
factor, named by its id, holding the level id) from its ``condition`` and ``participant``, as
:func:`labkit.record.tables.read_study` gives the trials and answers, so a table aggregated
per participant × condition carries them too.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import pandas as pd

from labkit.errors import AnalysisInputError
from labkit.record.tables import StudyData, add_factor_columns, check_columns

__all__ = [
    "DuplicatesAveragedWarning",
    "factor_columns",
    "level_order",
    "subject_matrix",
    "with_factors",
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


def factor_columns(study: StudyData) -> tuple[str, ...]:
    """The factor columns of the study's design (within factors, then the between factor);
    none for a flat protocol, whose one factor is ``condition`` itself."""
    return study.protocol.factor_columns


def with_factors(frame: pd.DataFrame, study: StudyData) -> pd.DataFrame:
    """``frame`` (with ``participant`` and ``condition``) with the study's factor columns
    after ``condition``: a within factor's level from the crossed condition id, the between
    factor's from the participant's allocated level (the ledger's)."""
    check_columns(frame, ["participant", "condition"])
    people = study.participants
    between = study.protocol.between_factor
    groups = (
        dict(zip(people["participant"], people[between.id], strict=True))
        if between is not None and between.id in people
        else {}
    )
    return add_factor_columns(frame, study.protocol, groups)

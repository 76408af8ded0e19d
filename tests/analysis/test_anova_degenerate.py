"""rm_anova on data without error variance: a defined row, never a crash (power analyses and
small pilot studies meet it: a questionnaire scale everyone answered with 7)."""

from __future__ import annotations

import math

import pandas as pd

from analysis.anova import rm_anova


def _long(values: list[list[float]]) -> pd.DataFrame:
    return pd.DataFrame(
        [
            {"s": i, "c": c, "v": v}
            for i, row in enumerate(values)
            for c, v in zip("abc", row, strict=True)
        ]
    )


def test_constant_data_has_no_test() -> None:
    row = rm_anova(_long([[7, 7, 7], [7, 7, 7]]), dv="v", within="c", subject="s").iloc[0]
    assert math.isnan(row["F"]) and math.isnan(row["p_gg"]) and row["n"] == 2


def test_an_effect_without_error_is_infinite() -> None:
    # Every subject shows the same steps between levels: SS_error = 0, SS_effect > 0.
    row = rm_anova(_long([[1, 2, 3], [4, 5, 6]]), dv="v", within="c", subject="s").iloc[0]
    assert row["F"] == math.inf and row["p_unc"] == 0.0 and row["p_gg"] == 0.0
    assert (row["ddof1"], row["ddof2"]) == (2, 2)


def test_pairs_without_any_spread_are_defined_and_warn_of_nothing() -> None:
    # Seen in `labkit analyze` of one person's session: the trial-level sensitivity check pairs
    # tasks, and a measure that was 0 in every trial (no distractor play) gave 0 × inf and a
    # division by a zero variance, two RuntimeWarnings above the table.
    import warnings

    from analysis.anova import posthoc

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        same = posthoc(_long([[0, 0, 0], [0, 0, 0]]), dv="v", within="c", subject="s")
        shifted = posthoc(_long([[1, 2, 3], [4, 5, 6]]), dv="v", within="c", subject="s")
    assert (same["T"] == 0.0).all() and (same["p_unc"] == 1.0).all()
    assert (same["hedges"] == 0.0).all()
    # Every subject one step lower in a than in b: a sure difference.
    first = shifted.iloc[0]
    assert (first["A"], first["B"], first["T"], first["p_unc"]) == ("a", "b", -math.inf, 0.0)
    assert first["hedges"] < 0

"""Reverse-coding and Cronbach's alpha against published SPSS output."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pingouin as pg
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis.reliability import alpha_if_deleted, cronbach_alpha, score_items
from labkit.errors import AnalysisInputError

# Denis, D. J. (2021). Applied Univariate, Bivariate, and Multivariate Statistics (2nd ed.),
# Wiley, section "Cronbach's alpha": five items, ten people, SPSS RELIABILITY /MODEL=ALPHA.
DENIS = pd.DataFrame(
    {
        "Item_1": [10, 12, 8, 6, 4, 6, 3, 7, 8, 9],
        "Item_2": [12, 18, 16, 8, 7, 6, 4, 3, 9, 5],
        "Item_3": [15, 12, 14, 16, 8, 3, 6, 7, 4, 6],
        "Item_4": [11, 12, 14, 8, 7, 7, 5, 9, 10, 11],
        "Item_5": [12, 1, 4, 6, 5, 3, 8, 9, 10, 12],
    }
)


def test_alpha_matches_spss_reliability_output() -> None:
    # SPSS (Denis 2021): Cronbach's Alpha 0.633, Based on Standardized Items 0.691, N of Items 5
    result = cronbach_alpha(DENIS)
    assert result["alpha"] == pytest.approx(0.633, abs=5e-4)
    assert result["alpha_standardized"] == pytest.approx(0.691, abs=5e-4)
    assert result["n"] == 10 and result["k"] == 5


def test_alpha_if_deleted_matches_spss_item_total_table() -> None:
    # SPSS (Denis 2021), Item-Total Statistics: Item_5 is the one item whose deletion raises
    # alpha (it correlates negatively with items 2-4); Item_1's "alpha if deleted" is 0.4..
    deleted = alpha_if_deleted(DENIS)
    assert list(deleted.index) == list(DENIS.columns)
    assert deleted.idxmax() == "Item_5" and deleted["Item_5"] > 0.633
    assert 0.4 <= deleted["Item_1"] < 0.5
    # and each value is the alpha of the remaining four items
    for item in DENIS.columns:
        assert deleted[item] == pytest.approx(cronbach_alpha(DENIS.drop(columns=item))["alpha"])


def test_feldt_interval_equals_icc3k_interval() -> None:
    # alpha equals the consistency ICC(C,k) = ICC(3,k), whose F-based interval (Shrout &
    # Fleiss 1979; R psych::ICC, which pingouin.intraclass_corr reproduces, rounded to 2
    # decimals) is Feldt's.
    long = DENIS.rename_axis("person").reset_index().melt(id_vars="person", var_name="item")
    icc = pg.intraclass_corr(long, targets="person", raters="item", ratings="value")
    icc3k = icc.set_index("Type").loc["ICC(C,k)"]
    result = cronbach_alpha(DENIS)
    assert result["alpha"] == pytest.approx(icc3k["ICC"])
    low, high = icc3k["CI95"]
    assert result["ci_low"] == pytest.approx(low, abs=0.006)
    assert result["ci_high"] == pytest.approx(high, abs=0.006)
    assert result["ci_low"] < result["alpha"] < result["ci_high"]


def test_listwise_deletion_and_wider_interval_at_lower_confidence_is_narrower() -> None:
    with_gap = DENIS.astype(float).copy()
    with_gap.loc[3, "Item_2"] = np.nan
    assert cronbach_alpha(with_gap)["n"] == 9
    assert cronbach_alpha(with_gap)["alpha"] == pytest.approx(
        cronbach_alpha(DENIS.drop(index=3))["alpha"]
    )
    wide, narrow = cronbach_alpha(DENIS, ci=0.99), cronbach_alpha(DENIS, ci=0.8)
    assert wide["ci_low"] < narrow["ci_low"] and wide["ci_high"] > narrow["ci_high"]


def test_score_items_reverses_only_flagged_items() -> None:
    raw = pd.DataFrame({"a": [1, 4, 7], "b": [1, 4, 7]})
    scored = score_items(raw, reverse={"b": True})
    assert scored["a"].tolist() == [1, 4, 7]
    assert scored["b"].tolist() == [7, 4, 1]
    five = score_items(pd.Series([1, 2, 5]), reverse=True, scale_max=5)
    assert five.tolist() == [5, 4, 1]


@pytest.mark.parametrize(
    ("answers", "reverse"),
    [
        (pd.Series([0, 3]), False),
        (pd.Series([8, 3]), [True, False]),
        (pd.DataFrame({"a": [1, 2]}), {"nope": True}),
        (pd.DataFrame({"a": [1, 2]}), [True]),
    ],
)
def test_score_items_rejects_bad_input(answers, reverse) -> None:
    with pytest.raises(AnalysisInputError):
        score_items(answers, reverse=reverse)


def test_alpha_rejects_too_few_items_or_rows() -> None:
    with pytest.raises(AnalysisInputError, match="at least 2 items"):
        cronbach_alpha(DENIS[["Item_1"]])
    with pytest.raises(AnalysisInputError, match="at least 3 items"):
        alpha_if_deleted(DENIS[["Item_1", "Item_2"]])


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.lists(st.integers(1, 7), min_size=4, max_size=4), min_size=5, max_size=20),
    st.permutations(range(4)),
)
def test_alpha_ignores_item_order_and_is_at_most_one(rows, permutation) -> None:
    items = pd.DataFrame(rows, columns=list("abcd"))
    first = cronbach_alpha(items)["alpha"]
    second = cronbach_alpha(items.iloc[:, list(permutation)])["alpha"]
    if np.isnan(first):
        assert np.isnan(second)
    else:
        assert first == pytest.approx(second)
        assert first <= 1 + 1e-12

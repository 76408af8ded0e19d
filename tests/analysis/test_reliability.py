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


def _condition_driven_answers(seed: int = 0) -> pd.DataFrame:
    """Ten people, four conditions, four 7-point items: every condition shifts all four items
    alike (by -2 to +2 points), people differ a little (SD 0.4) and each answer has its own
    noise (SD 0.9).

    Within a condition the items share only the small person effect, so each condition's
    alpha is low; over all 40 questionnaires the shared condition shifts make them covary."""
    rng = np.random.default_rng(seed)
    shifts = {"gui": -2.0, "haptic": -0.7, "ar": 0.7, "ar_haptic": 2.0}
    rows = []
    for p in range(1, 11):
        person = rng.normal(0, 0.4)
        for condition, shift in shifts.items():
            for i in range(1, 5):
                answer = np.clip(np.rint(4 + person + shift + rng.normal(0, 0.9)), 1, 7)
                rows.append(
                    {
                        "participant": f"P{p:02d}",
                        "condition": condition,
                        "scale": "intent",
                        "item": f"q{i}",
                        "reverse": False,
                        "raw": int(answer),
                    }
                )
    return pd.DataFrame(rows)


def test_reliability_leads_with_conditions_and_never_pools_repeated_responses() -> None:
    from analysis.pipeline import PERSON_MEANS, reliability_table

    answers = _condition_driven_answers()
    order = ["gui", "haptic", "ar", "ar_haptic"]
    # the trap: the 40 questionnaires of 10 people pooled as if independent look reliable
    pooled = answers.pivot_table(
        index=["participant", "condition"], columns="item", values="raw"
    ).astype(float)
    assert cronbach_alpha(pooled)["alpha"] > 0.9
    table = reliability_table(answers, order=order)
    assert table["condition"].tolist() == [*order, PERSON_MEANS]  # conditions first
    per_condition = table[table["condition"].isin(order)]
    assert (per_condition["alpha"] < 0.6).all() and (per_condition["n"] == 10).all()
    # one independent row per person: n is the number of people, not of questionnaires
    summary = table.set_index("condition").loc[PERSON_MEANS]
    assert summary["n"] == 10 and summary["alpha"] < 0.6
    assert summary["ci_high"] - summary["ci_low"] > 0.5  # Feldt's interval with 9 df, wide
    assert not table["reliable"].any()


def test_person_means_keep_a_missed_condition_out_of_the_mean() -> None:
    from analysis.reliability import person_means

    # condition b raises both items by 2; P3 answered only in a
    index = pd.MultiIndex.from_tuples(
        [("P1", "a"), ("P1", "b"), ("P2", "a"), ("P2", "b"), ("P3", "a")],
        names=["participant", "condition"],
    )
    items = pd.DataFrame({"q1": [2, 4, 4, 6, 3], "q2": [3, 5, 5, 7, 3]}, index=index)
    means = person_means(items)
    assert list(means.index) == ["P1", "P2", "P3"]
    # P1 and P2 keep their order and spacing; P3 sits between them on q1, as in condition a,
    # not 1 point low because it lacks the +2 of condition b
    assert means.loc["P2", "q1"] - means.loc["P1", "q1"] == pytest.approx(2.0)
    a_means = items.xs("a", level="condition").mean()
    b_means = items.drop(index=("P3", "a")).xs("b", level="condition").mean()
    grand = items.mean()
    assert means.loc["P3", "q1"] == pytest.approx(3 - a_means["q1"] + grand["q1"])
    assert means.loc["P1", "q1"] == pytest.approx(
        (2 - a_means["q1"] + 4 - b_means["q1"]) / 2 + grand["q1"]
    )
    assert means.loc["P3", "q1"] > means.loc["P1", "q1"]
    with pytest.raises(AnalysisInputError, match="indexed by"):
        person_means(items.reset_index(drop=True))


def test_undefined_alpha_names_the_reason() -> None:
    from analysis.reliability import undefined_alpha

    assert undefined_alpha(DENIS) == ""
    assert "a scale of 1 item" in undefined_alpha(DENIS[["Item_1"]])
    assert "1 complete response" in undefined_alpha(DENIS.iloc[:1])
    # q1 rises as q2 falls: the total never varies, alpha is 0/0
    assert "same total score" in undefined_alpha(pd.DataFrame({"q1": [1, 2, 3], "q2": [3, 2, 1]}))
    both = pd.DataFrame({"q1": [7, 7, 7], "q2": [4, 4, 4], "q3": [1, 2, 3]})
    assert "q1, q2 have the same answer" in undefined_alpha(both)
    assert np.isnan(cronbach_alpha(both)["alpha_standardized"])

"""Two-way repeated-measures and mixed ANOVA: against pingouin called directly and against hand
computations (a 2×2 interaction is the paired t-test of the difference of differences)."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pingouin as pg
import pytest
from scipy import stats

from analysis.factorial import (
    SPHERICITY_NA,
    SPHERICITY_TESTED,
    SPHERICITY_TRIVIAL,
    factorial_anova,
    factorial_posthoc,
)
from labkit.errors import AnalysisInputError

FEEDBACK = ["gui_haptic", "ar_haptic"]
ASSISTANCE = ["low", "high"]
ORDERS = {"feedback": FEEDBACK, "assistance": ASSISTANCE}


def two_by_two(n: int = 8, interaction: float = 3.0, seed: int = 1) -> pd.DataFrame:
    """A 2×2 within design: AR+Haptic with high assistance is ``interaction`` slower than
    the other three cells (the only effect built in)."""
    rng = np.random.default_rng(seed)
    rows = []
    for p in range(n):
        person = rng.normal(0, 1)
        for f, a in itertools.product(FEEDBACK, ASSISTANCE):
            bump = interaction if (f, a) == ("ar_haptic", "high") else 0.0
            value = 10 + person + rng.normal(0, 1) + bump
            rows.append({"participant": f"P{p:02d}", "feedback": f, "assistance": a, "y": value})
    return pd.DataFrame(rows)


def cell(data: pd.DataFrame, f: str, a: str) -> np.ndarray:
    rows = data[(data["feedback"] == f) & (data["assistance"] == a)].sort_values("participant")
    return rows["y"].to_numpy()


def test_two_by_two_interaction_is_the_squared_t_of_the_difference_of_differences() -> None:
    data = two_by_two()
    table = factorial_anova(
        data, dv="y", within=["feedback", "assistance"], subject="participant", orders=ORDERS
    ).set_index("Source")
    assert list(table.index) == ["feedback", "assistance", "feedback * assistance"]
    # by hand: each participant's difference of differences, and its one-sample t
    dd = (cell(data, "gui_haptic", "low") - cell(data, "gui_haptic", "high")) - (
        cell(data, "ar_haptic", "low") - cell(data, "ar_haptic", "high")
    )
    n = len(dd)
    t = dd.mean() / (dd.std(ddof=1) / np.sqrt(n))
    row = table.loc["feedback * assistance"]
    assert row["F"] == pytest.approx(t**2, rel=1e-9)
    assert (row["ddof1"], row["ddof2"]) == (1, n - 1)
    assert row["p_unc"] == pytest.approx(2 * stats.t.sf(abs(t), n - 1), rel=1e-9)
    assert row["np2"] == pytest.approx(t**2 / (t**2 + n - 1), rel=1e-9)
    # a main effect is the t-test of the participants' marginal differences
    marginal = (cell(data, "gui_haptic", "low") + cell(data, "gui_haptic", "high")) / 2 - (
        cell(data, "ar_haptic", "low") + cell(data, "ar_haptic", "high")
    ) / 2
    t_f = stats.ttest_1samp(marginal, 0).statistic
    assert table.loc["feedback", "F"] == pytest.approx(t_f**2, rel=1e-9)
    # one df everywhere: sphericity holds trivially, the GG p is the plain p
    assert (table["sphericity"] == SPHERICITY_TRIVIAL).all()
    assert (table["p_gg"] == table["p_unc"]).all()
    assert (table[["W_mauchly", "p_mauchly", "eps_gg"]] == 1.0).all().all()
    assert row["p_unc"] < 0.05 and (table["n"] == n).all()


def test_two_way_with_three_levels_matches_pingouin_and_corrects_the_df() -> None:
    rng = np.random.default_rng(7)
    rows = []
    for p in range(10):
        person = rng.normal()
        spread = rng.normal(0, 2)  # unequal variances over A's levels: sphericity fails
        for a, level in enumerate(["a1", "a2", "a3"]):
            for b in ["b1", "b2"]:
                value = person + a * spread + rng.normal() + 1.5 * (level == "a2") * (b == "b2")
                rows.append({"s": p, "A": level, "B": b, "y": value})
    data = pd.DataFrame(rows)
    ours = factorial_anova(data, dv="y", within=["A", "B"], subject="s").set_index("Source")
    theirs = pg.rm_anova(
        data, dv="y", within=["A", "B"], subject="s", detailed=True, correction=True
    ).set_index("Source")
    for source in ("A", "B", "A * B"):
        assert ours.loc[source, "F"] == pytest.approx(theirs.loc[source, "F"], rel=1e-12)
        assert ours.loc[source, "p_unc"] == pytest.approx(theirs.loc[source, "p_unc"], rel=1e-12)
        assert ours.loc[source, "ng2"] == pytest.approx(theirs.loc[source, "ng2"], rel=1e-12)
    for source in ("A", "A * B"):  # two df: Mauchly and Greenhouse–Geisser
        row = ours.loc[source]
        eps = theirs.loc[source, "eps"]
        assert row["sphericity"] == SPHERICITY_TESTED
        assert row["eps_gg"] == pytest.approx(eps) and 0.5 <= eps < 1
        assert row["W_mauchly"] == pytest.approx(theirs.loc[source, "W_spher"])
        assert (row["ddof1_gg"], row["ddof2_gg"]) == pytest.approx((2 * eps, 18 * eps))
        # the corrected p from F with both df times epsilon, independently of pingouin
        assert row["p_gg"] == pytest.approx(stats.f.sf(row["F"], 2 * eps, 18 * eps), rel=1e-9)
        assert row["p_gg"] != pytest.approx(row["p_unc"])
    assert ours.loc["B", "sphericity"] == SPHERICITY_TRIVIAL


def mixed(n_per_group: int = 6, seed: int = 3) -> pd.DataFrame:
    """One within factor (two conditions) × experience (between): novices gain from AR."""
    rng = np.random.default_rng(seed)
    rows = []
    for g, group in enumerate(["novice", "experienced"]):
        for p in range(n_per_group):
            person = rng.normal()
            for condition in ("gui", "ar"):
                gain = 2.5 if (group, condition) == ("novice", "ar") else 0.0
                rows.append(
                    {
                        "participant": f"{group}{p}",
                        "experience": group,
                        "condition": condition,
                        "y": 5 + person + rng.normal() - gain + 0.3 * g,
                    }
                )
    return pd.DataFrame(rows)


def test_mixed_anova_matches_pingouin_and_the_hand_computation() -> None:
    data = mixed()
    ours = factorial_anova(
        data, dv="y", within=["condition"], between="experience", subject="participant"
    ).set_index("Source")
    assert list(ours.index) == ["experience", "condition", "condition * experience"]
    assert list(ours["kind"]) == ["between", "within", "interaction"]
    theirs = pg.mixed_anova(
        data, dv="y", within="condition", between="experience", subject="participant"
    )
    for ours_row, their_row in zip(ours.to_dict("records"), theirs.to_dict("records"), strict=True):
        assert ours_row["F"] == pytest.approx(their_row["F"], rel=1e-12)
        assert ours_row["p_unc"] == pytest.approx(their_row["p_unc"], rel=1e-12)
        assert ours_row["np2"] == pytest.approx(their_row["np2"], rel=1e-9)
    wide = data.pivot_table(index=["participant", "experience"], columns="condition", values="y")
    wide = wide.reset_index()
    groups = [wide[wide["experience"] == g] for g in ("novice", "experienced")]
    # between: one-way ANOVA of the participants' means
    between = stats.f_oneway(*[(g["gui"] + g["ar"]) / 2 for g in groups])
    assert ours.loc["experience", "F"] == pytest.approx(between.statistic, rel=1e-9)
    assert ours.loc["experience", ["ddof1", "ddof2"]].tolist() == [1, 10]
    # interaction (two conditions): the pooled two-sample t of the differences, squared
    t = stats.ttest_ind(*[g["gui"] - g["ar"] for g in groups]).statistic
    assert ours.loc["condition * experience", "F"] == pytest.approx(t**2, rel=1e-9)
    assert ours.loc["condition * experience", "p_unc"] < 0.05
    assert ours.loc["experience", "sphericity"] == SPHERICITY_NA
    assert np.isnan(ours.loc["experience", "eps_gg"])
    assert ours.loc["experience", "p_gg"] == ours.loc["experience", "p_unc"]


def test_simple_effects_follow_a_significant_interaction_only() -> None:
    within = ["feedback", "assistance"]
    data = two_by_two(interaction=3.0)
    anova = factorial_anova(data, dv="y", within=within, subject="participant", orders=ORDERS)
    pairs = factorial_posthoc(
        data, dv="y", within=within, subject="participant", anova=anova, orders=ORDERS
    )
    main = pairs[pairs["family"] == "main"].set_index("effect")
    # a two-level main effect's pair is the ANOVA's own test: T² = F, same p
    for factor in within:
        f = anova.set_index("Source").loc[factor]
        assert main.loc[factor, "T"] ** 2 == pytest.approx(f["F"], rel=1e-9)
        assert main.loc[factor, "p_corr"] == pytest.approx(f["p_unc"], rel=1e-9)
    assert (main.loc["feedback", "A"], main.loc["feedback", "B"]) == ("gui_haptic", "ar_haptic")
    simple = pairs[pairs["family"] == "simple"]
    assert simple[["effect", "at"]].values.tolist() == [
        ["feedback", "low"],
        ["feedback", "high"],
        ["assistance", "gui_haptic"],
        ["assistance", "ar_haptic"],
    ]
    # feedback at high assistance is the built-in difference, by hand
    at_high = simple[(simple["effect"] == "feedback") & (simple["at"] == "high")].iloc[0]
    diff = cell(data, "gui_haptic", "high") - cell(data, "ar_haptic", "high")
    assert at_high["mean_diff"] == pytest.approx(diff.mean())
    assert at_high["T"] == pytest.approx(stats.ttest_1samp(diff, 0).statistic)
    # Holm over one direction's pairs (one family)
    family = simple[simple["effect"] == "feedback"]
    holm = pg.multicomp(family["p_unc"].to_numpy(), method="holm")[1]
    assert family["p_corr"].to_numpy() == pytest.approx(holm)
    # no interaction built in: main effects only
    flat = two_by_two(interaction=0.0, seed=11)
    flat_anova = factorial_anova(flat, dv="y", within=within, subject="participant")
    assert flat_anova.set_index("Source").loc["feedback * assistance", "p_gg"] >= 0.05
    flat_pairs = factorial_posthoc(flat, dv="y", within=within, subject="participant")
    assert set(flat_pairs["family"]) == {"main"} and len(flat_pairs) == 2


def test_mixed_posthoc_pairs_within_levels_paired_and_groups_independent() -> None:
    data = mixed()
    pairs = factorial_posthoc(
        data,
        dv="y",
        within=["condition"],
        between="experience",
        subject="participant",
        orders={"condition": ["gui", "ar"], "experience": ["novice", "experienced"]},
    )
    rows = pairs.set_index(["family", "effect", "at"])
    between = rows.loc[("main", "experience", "")]
    assert not between["paired"] and between["dof"] == 10 and between["n"] == 12
    at_ar = rows.loc[("simple", "experience", "ar")]
    groups = data[data["condition"] == "ar"].groupby("experience")["y"]
    t = stats.ttest_ind(groups.get_group("novice"), groups.get_group("experienced"))
    assert at_ar["T"] == pytest.approx(t.statistic) and at_ar["p_unc"] == pytest.approx(t.pvalue)
    novices = rows.loc[("simple", "condition", "novice")]
    assert novices["paired"] and novices["n"] == 6 and novices["mean_diff"] > 0
    ranks = factorial_posthoc(
        data,
        dv="y",
        within=["condition"],
        between="experience",
        subject="participant",
        parametric=False,
    )
    assert ranks.loc[ranks["paired"], "W"].notna().all()
    assert ranks.loc[~ranks["paired"], "U"].notna().all()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d[d["experience"] == "novice"], "each factor needs 2\\+ levels"),
        (
            lambda d: d[d["participant"].isin(["novice0", "experienced0"])],
            "more subjects than groups",
        ),
        (
            lambda d: d.assign(experience=np.where(d.index == 0, "experienced", d["experience"])),
            "more than one level of the between factor",
        ),
        (lambda d: d[d["condition"] != "ar"], "each factor needs 2\\+ levels"),
    ],
)
def test_bad_mixed_input_is_a_one_line_error(change, message: str) -> None:
    data = change(mixed())
    with pytest.raises(AnalysisInputError, match=message) as caught:
        factorial_anova(
            data, dv="y", within=["condition"], between="experience", subject="participant"
        )
    assert "\n" not in str(caught.value)


def test_designs_beyond_pingouins_limits_are_refused() -> None:
    data = two_by_two().assign(extra="x", group="g")
    with pytest.raises(AnalysisInputError, match="pingouin's limits"):
        factorial_anova(
            data, dv="y", within=["feedback", "assistance", "extra"], subject="participant"
        )
    with pytest.raises(AnalysisInputError, match="pingouin's limits"):
        factorial_anova(
            data, dv="y", within=["feedback", "assistance"], between="group", subject="participant"
        )
    with pytest.raises(AnalysisInputError, match="one-way design"):
        factorial_anova(data, dv="y", within=["feedback"], subject="participant")


def test_incomplete_participants_are_dropped_listwise_and_counted() -> None:
    data = two_by_two()
    data = data.drop(index=data.index[(data["participant"] == "P03")][:1])
    table = factorial_anova(data, dv="y", within=["feedback", "assistance"], subject="participant")
    assert (table["n"] == 7).all() and (table["n_dropped"] == 1).all()


def test_data_without_error_variance_give_an_infinite_f_not_a_traceback() -> None:
    data = two_by_two().assign(y=lambda d: (d["feedback"] == "ar_haptic") * 1.0)
    table = factorial_anova(
        data, dv="y", within=["feedback", "assistance"], subject="participant"
    ).set_index("Source")
    assert np.isinf(table.loc["feedback", "F"]) and table.loc["feedback", "np2"] == 1.0
    assert np.isnan(table.loc["assistance", "F"]) and np.isnan(table.loc["assistance", "np2"])

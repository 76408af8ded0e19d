"""Repeated-measures ANOVA, post-hoc tests and Friedman against published R/SPSS output."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest

from analysis._data import DuplicatesAveragedWarning
from analysis.anova import friedman, posthoc, rm_anova
from labkit.errors import AnalysisInputError

# Field, A. (2013). Discovering Statistics Using IBM SPSS Statistics (4th ed.), ch. 14,
# "Bushtucker" data: seconds to retch for 8 celebrities eating 4 animals.
BUSHTUCKER = pd.DataFrame(
    {
        "stick_insect": [8, 9, 6, 5, 8, 7, 10, 12],
        "kangaroo_testicle": [7, 5, 2, 3, 4, 5, 2, 6],
        "fish_eye": [1, 2, 3, 1, 5, 6, 7, 8],
        "witchetty_grub": [6, 5, 8, 9, 8, 7, 2, 1],
    }
)

# R: datasets::sleep (Student 1908), extra hours of sleep of 10 patients under 2 drugs.
SLEEP = pd.DataFrame(
    {
        "ID": [str(i) for i in range(1, 11)] * 2,
        "group": ["1"] * 10 + ["2"] * 10,
        "extra": [
            0.7,
            -1.6,
            -0.2,
            -1.2,
            -0.1,
            3.4,
            3.7,
            0.8,
            0.0,
            2.0,
            1.9,
            0.8,
            1.1,
            0.1,
            -0.1,
            4.4,
            5.5,
            1.6,
            4.6,
            3.4,
        ],
    }
)

# R: example(friedman.test), RoundingTimes (Hollander & Wolfe 1973, p. 140): 22 players,
# three methods of rounding first base.
ROUNDING = np.array(
    [
        [5.40, 5.50, 5.55],
        [5.85, 5.70, 5.75],
        [5.20, 5.60, 5.50],
        [5.55, 5.50, 5.40],
        [5.90, 5.85, 5.70],
        [5.45, 5.55, 5.60],
        [5.40, 5.40, 5.35],
        [5.45, 5.50, 5.35],
        [5.25, 5.15, 5.00],
        [5.85, 5.80, 5.70],
        [5.25, 5.20, 5.10],
        [5.65, 5.55, 5.45],
        [5.60, 5.35, 5.45],
        [5.05, 5.00, 4.95],
        [5.50, 5.50, 5.40],
        [5.45, 5.55, 5.50],
        [5.55, 5.55, 5.35],
        [5.45, 5.50, 5.55],
        [5.50, 5.45, 5.25],
        [5.65, 5.60, 5.40],
        [5.70, 5.65, 5.55],
        [6.30, 6.30, 6.25],
    ]
)


def _long(wide: pd.DataFrame, within: str = "level", dv: str = "y") -> pd.DataFrame:
    return (
        wide.rename_axis("subject")
        .reset_index()
        .melt(id_vars="subject", var_name=within, value_name=dv)
    )


def test_rm_anova_matches_spss_with_both_corrections() -> None:
    # SPSS (Field 2013, Output 14.x): Mauchly's W = .136, chi2(5) = 11.41, p = .047;
    # GG epsilon = .533, HF epsilon = .666; F(3, 21) = 3.79, p = .026; GG p = .063, HF p = .048
    table = rm_anova(_long(BUSHTUCKER), dv="y", within="level", subject="subject")
    row = table.iloc[0]
    assert list(table.columns) == [
        "Source",
        "F",
        "ddof1",
        "ddof2",
        "p_unc",
        "np2",
        "ng2",
        "W_mauchly",
        "p_mauchly",
        "eps_gg",
        "p_gg",
        "eps_hf",
        "p_hf",
        "n",
        "n_dropped",
    ]
    assert (row.ddof1, row.ddof2, row.n, row.n_dropped) == (3, 21, 8, 0)
    assert row["F"] == pytest.approx(3.79, abs=0.005)
    assert row.p_unc == pytest.approx(0.026, abs=0.0005)
    assert row["W_mauchly"] == pytest.approx(0.136, abs=0.0005)
    assert row.p_mauchly == pytest.approx(0.047, abs=0.0005)
    assert row.eps_gg == pytest.approx(0.533, abs=0.0005)
    assert row.p_gg == pytest.approx(0.063, abs=0.0005)
    assert row.eps_hf == pytest.approx(0.666, abs=0.0005)
    assert row.p_hf == pytest.approx(0.048, abs=0.0005)
    # partial eta squared from the SPSS sums of squares: 83.125 / (83.125 + 153.375)
    assert row.np2 == pytest.approx(83.125 / (83.125 + 153.375))


def test_two_level_anova_is_the_squared_paired_t() -> None:
    # R: t.test(extra ~ group, data = sleep, paired = TRUE): t = -4.0621, df = 9, p = 0.002833
    row = rm_anova(SLEEP, dv="extra", within="group", subject="ID").iloc[0]
    assert row["F"] == pytest.approx(4.0621**2, rel=1e-4)
    assert row.p_unc == pytest.approx(0.002833, abs=5e-7)
    assert (row.eps_gg, row.eps_hf, row["W_mauchly"], row.p_mauchly) == (1, 1, 1, 1)


def test_incomplete_subjects_are_dropped_and_counted() -> None:
    data = _long(BUSHTUCKER)
    data = data[~((data.subject == 7) & (data.level == "fish_eye"))]
    row = rm_anova(data, dv="y", within="level", subject="subject").iloc[0]
    assert (row.n, row.n_dropped) == (7, 1)
    assert row.ddof2 == 18


def test_posthoc_paired_t_matches_r() -> None:
    # R: t.test(extra ~ group, data = sleep, paired = TRUE)
    #    t = -4.0621, df = 9, p-value = 0.002833
    #    95 percent CI: -2.4598858 -0.7001142; mean difference -1.58
    table = posthoc(SLEEP, dv="extra", within="group", subject="ID", padjust="none")
    row = table.iloc[0]
    assert (row.A, row.B, row.dof) == ("1", "2", 9)
    assert row["T"] == pytest.approx(-4.0621, abs=5e-5)
    assert row.p_unc == pytest.approx(0.002833, abs=5e-7)
    assert row.mean_diff == pytest.approx(-1.58)
    assert row.ci_low == pytest.approx(-2.4598858, abs=1e-7)
    assert row.ci_high == pytest.approx(-0.7001142, abs=1e-7)
    # Hedges' g: d_av (Lakens 2013, eq. 10) times Hedges' (1981) J = 1 - 3 / (4 (2n - 2) - 1)
    a, b = SLEEP.extra[:10].to_numpy(), SLEEP.extra[10:].to_numpy()
    d_av = (a.mean() - b.mean()) / np.sqrt((a.var(ddof=1) + b.var(ddof=1)) / 2)
    assert row.hedges == pytest.approx(d_av * (1 - 3 / (4 * 18 - 1)))


def test_posthoc_wilcoxon_matches_r() -> None:
    # R: wilcox.test(extra ~ group, data = sleep, paired = TRUE)
    #    V = 0, p-value = 0.009091 (normal approximation with continuity correction: ties and
    #    one zero difference, which is dropped)
    row = posthoc(SLEEP, dv="extra", within="group", subject="ID", parametric=False).iloc[0]
    assert "T" not in row.index
    assert row["W"] == 0
    assert row.p_unc == pytest.approx(0.009091, abs=5e-7)


def test_posthoc_wilcoxon_exact_without_ties() -> None:
    # R: wilcox.test(c(1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30),
    #                c(0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29), paired = TRUE)
    #    V = 40, p-value = 0.03906   (Hollander & Wolfe depression data, ?wilcox.test)
    x = [1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30]
    y = [0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29]
    data = pd.DataFrame({"s": list(range(9)) * 2, "t": ["x"] * 9 + ["y"] * 9, "v": x + y})
    row = posthoc(data, dv="v", within="t", subject="s", parametric=False).iloc[0]
    assert row["W"] == 5  # the smaller rank sum; R's V = 45 - 5 = 40
    assert row.p_unc == pytest.approx(0.03906, abs=5e-6)


def test_posthoc_order_and_holm_bonferroni() -> None:
    data = _long(BUSHTUCKER)
    order = ["witchetty_grub", "fish_eye", "kangaroo_testicle", "stick_insect"]
    holm = posthoc(data, dv="y", within="level", subject="subject", order=order)
    assert list(zip(holm.A, holm.B, strict=True))[:3] == [
        ("witchetty_grub", "fish_eye"),
        ("witchetty_grub", "kangaroo_testicle"),
        ("witchetty_grub", "stick_insect"),
    ]
    p = holm.p_unc.to_numpy()
    # R: p.adjust(p, "bonferroni") = pmin(1, 6 p); p.adjust(p, "holm") = step-down of the same
    bonf = posthoc(data, dv="y", within="level", subject="subject", order=order, padjust="bonf")
    assert bonf.p_corr.to_numpy() == pytest.approx(np.minimum(1, 6 * p))
    ranks = np.argsort(p)
    expected = np.maximum.accumulate(np.minimum(1, (6 - np.arange(6)) * p[ranks]))
    assert holm.p_corr.to_numpy()[ranks] == pytest.approx(expected)
    reverse = posthoc(data, dv="y", within="level", subject="subject", order=order[::-1])
    assert reverse.iloc[-1].A == "fish_eye" and reverse.iloc[-1].B == "witchetty_grub"
    flipped = reverse.set_index(["A", "B"]).loc[("fish_eye", "witchetty_grub")]
    straight = holm.set_index(["A", "B"]).loc[("witchetty_grub", "fish_eye")]
    assert flipped["T"] == pytest.approx(-straight["T"])
    assert flipped["mean_diff"] == pytest.approx(-straight["mean_diff"])


def test_duplicates_are_averaged_with_a_warning() -> None:
    doubled = pd.concat([SLEEP, SLEEP.assign(extra=SLEEP.extra + 1)])
    with pytest.warns(DuplicatesAveragedWarning, match="20 subject"):
        table = rm_anova(doubled, dv="extra", within="group", subject="ID")
    assert table.attrs["n_averaged"] == 20
    row = table.iloc[0]
    assert row["F"] == pytest.approx(4.0621**2, rel=1e-4)  # +0.5 in every cell changes nothing
    with warnings.catch_warnings():
        warnings.simplefilter("error", DuplicatesAveragedWarning)
        rm_anova(SLEEP, dv="extra", within="group", subject="ID")


def test_friedman_matches_r() -> None:
    # R: friedman.test(RoundingTimes): Friedman chi-squared = 11.143, df = 2, p = 0.003805
    wide = pd.DataFrame(ROUNDING, columns=["round_out", "narrow_angle", "wide_angle"])
    row = friedman(_long(wide), dv="y", within="level", subject="subject").iloc[0]
    assert row["Q"] == pytest.approx(11.143, abs=5e-4)
    assert row.dof == 2
    assert row.p == pytest.approx(0.003805, abs=5e-7)
    assert row["W"] == pytest.approx(row["Q"] / (22 * 2))


def test_bad_input_is_refused_with_a_clear_message() -> None:
    with pytest.raises(AnalysisInputError, match="missing"):
        rm_anova(SLEEP, dv="nope", within="group", subject="ID")
    with pytest.raises(AnalysisInputError, match="padjust"):
        posthoc(SLEEP, dv="extra", within="group", subject="ID", padjust="tukey")
    with pytest.raises(AnalysisInputError, match="2\\+ levels"):
        rm_anova(SLEEP[SLEEP.group == "1"], dv="extra", within="group", subject="ID")

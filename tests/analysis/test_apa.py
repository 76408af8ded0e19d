"""Written results: APA formatting, and the interval of partial eta squared checked two ways."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import optimize, stats

from analysis.anova import posthoc, rm_anova
from analysis.apa import format_p, partial_eta_squared_ci, results_text


def test_p_values_in_apa_form() -> None:
    assert [format_p(p) for p in (0.0326, 0.0004, 0.001, 0.9999, float("nan"))] == [
        "p = .033",
        "p < .001",
        "p = .001",
        "p = 1.000",
        "p = n/a",
    ]


@pytest.mark.parametrize("f, df2", [(6.3654, 9), (14.9991, 9), (0.8, 20), (45.0, 39)])
def test_eta_squared_interval_with_one_df_matches_the_noncentral_t(f: float, df2: int) -> None:
    # With df1 = 1, F = t^2: the interval from the noncentral t (a different distribution and
    # root-finding path) must give the same bounds for eta^2 = delta^2 / (delta^2 + df2 + 2).
    t = np.sqrt(f)

    def delta_at(target: float) -> float:
        # P(-t <= T <= t; delta) = target, T noncentral t with df2 degrees of freedom
        def mass(delta: float) -> float:
            # the lower tail underflows to NaN far from 0: it is 0 there
            lower = float(np.nan_to_num(stats.nct.cdf(-t, df2, delta)))
            return float(stats.nct.cdf(t, df2, delta)) - lower - target

        if mass(0.0) < 0:
            return 0.0
        return optimize.brentq(mass, 0.0, 25.0)

    expected = [(d**2) / (d**2 + 1 + df2 + 1) for d in (delta_at(0.95), delta_at(0.05))]
    assert partial_eta_squared_ci(f, 1, df2) == pytest.approx(expected, abs=1e-6)
    low, high = partial_eta_squared_ci(f, 1, df2)
    assert low <= f / (f + df2) <= high


def test_results_paragraph_is_built_from_the_same_tables() -> None:
    # Field (2013) Bushtucker data: 8 people, 4 animals (SPSS: F(3, 21) = 3.79, p = .026,
    # Greenhouse-Geisser epsilon = .533, corrected p = .063)
    wide = pd.DataFrame(
        {
            "stick": [8, 9, 6, 5, 8, 7, 10, 12],
            "kangaroo": [7, 5, 2, 3, 4, 5, 2, 6],
            "fish": [1, 2, 3, 1, 5, 6, 7, 8],
            "grub": [6, 5, 8, 9, 8, 7, 2, 1],
        }
    )
    long = (
        wide.rename_axis("s").reset_index().melt(id_vars="s", var_name="condition", value_name="y")
    )
    order = list(wide.columns)
    anova = rm_anova(long, dv="y", within="condition", subject="s", order=order).iloc[0]
    pairs = posthoc(long, dv="y", within="condition", subject="s", order=order, padjust="holm")
    descriptives = (
        long.groupby("condition")["y"].agg(mean="mean", sd="std", n="count").reset_index()
    )
    text = results_text(
        "Time to retch (s)",
        descriptives,
        anova.to_dict(),
        pairs,
        order=order,
        names={"stick": "Stick insect"},
        posthoc_test="paired_t",
        correction="holm",
    )
    assert text.startswith(
        "**Time to retch (s).** Stick insect: M = 8.12, SD = 2.23; kangaroo: M = 4.25, SD = 1.83;"
    )
    assert "F(1.60, 11.19) = 3.79, p = .063 (Greenhouse–Geisser ε = .53)" in text
    assert "not significant at α = .05" in text
    assert "Post-hoc paired t-tests (Holm-corrected p): Stick insect vs kangaroo: t(7) = " in text
    assert text.count(" vs ") == 6 and text.count("Hedges' g = ") == 6

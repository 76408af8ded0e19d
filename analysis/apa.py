"""Written results in APA style, generated from the tables of an analysis.

:func:`results_text` turns one measure's (or scale's) descriptives, RM-ANOVA row and post-hoc
table into the paragraph a reader expects: the test, its statistic with degrees of freedom,
p (sphericity-corrected for more than two conditions; the plan's correction for the
post-hoc pairs) and an effect size with its interval. :func:`partial_eta_squared_ci` gives the
interval of partial eta squared from F by inverting the noncentral F distribution.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import optimize, stats

__all__ = [
    "anova_sentence",
    "format_p",
    "partial_eta_squared_ci",
    "posthoc_sentences",
    "results_text",
]

#: How the report names each post-hoc test and correction.
TEST_NAMES = {"paired_t": "paired t-tests", "wilcoxon": "Wilcoxon signed-rank tests"}
CORRECTION_NAMES = {
    "holm": "Holm",
    "bonferroni": "Bonferroni",
    "bonf": "Bonferroni",
    "fdr_bh": "Benjamini–Hochberg",
    "sidak": "Šidák",
    "none": "uncorrected",
}


def _num(value: float, decimals: int = 2) -> str:
    """A number with a true minus sign (U+2212), as typeset results use."""
    text = f"{value:.{decimals}f}"
    return text.replace("-", "\u2212") if text.startswith("-") else text


def _bounded(value: float, decimals: int = 2) -> str:
    """A quantity that cannot exceed 1 in absolute value, without the leading zero (APA)."""
    text = _num(value, decimals)
    return text.replace("0.", ".", 1) if abs(value) < 1 else text


def format_p(p: float) -> str:
    """``p = .033`` or ``p < .001`` (APA: three decimals, no leading zero).

    >>> format_p(0.0326), format_p(0.0004), format_p(0.5)
    ('p = .033', 'p < .001', 'p = .500')
    """
    if not np.isfinite(p):
        return "p = n/a"
    if p < 0.001:
        return "p < .001"
    return f"p = {p:.3f}".replace("0.", ".", 1)


def partial_eta_squared_ci(
    f: float, df1: float, df2: float, *, level: float = 0.90
) -> tuple[float, float]:
    """Confidence interval of partial eta squared from an F statistic.

    Parameters
    ----------
    f : float
        The observed F.
    df1, df2 : float
        Its degrees of freedom (effect, error).
    level : float
        Confidence level; 0.90 is conventional for eta squared, whose one-sided 95% bound it
        matches (Steiger, 2004).

    Returns
    -------
    (low, high) : tuple of float

    Notes
    -----
    The noncentrality :math:`\\lambda` of the F distribution is found at which the observed F
    is the upper and lower :math:`(1-\\text{level})/2` quantile, and each bound is converted as

    .. math:: \\eta_p^2 = \\frac{\\lambda}{\\lambda + df_1 + df_2 + 1}

    (the conversion of R's ``effectsize::F_to_eta2``). A bound is 0 when even
    :math:`\\lambda = 0` leaves the observed F below the quantile.

    References
    ----------
    .. [1] Steiger, J. H. (2004). Beyond the F test: Effect size confidence intervals and tests
       of close fit in the analysis of variance and contrast analysis. Psychological Methods,
       9(2), 164-182.

    Examples
    --------
    >>> low, high = partial_eta_squared_ci(6.3654, 1, 9)
    >>> 0 < low < 6.3654 / (6.3654 + 9) < high < 1
    True
    """
    alpha = (1 - level) / 2

    def bound(target: float) -> float:
        # cdf(f; lambda) falls as lambda grows: find where it equals the target
        if stats.ncf.cdf(f, df1, df2, 0.0) < target:
            return 0.0
        upper = max(10.0, 10 * f * df1)
        while stats.ncf.cdf(f, df1, df2, upper) > target:
            upper *= 4
        lam = optimize.brentq(lambda nc: stats.ncf.cdf(f, df1, df2, nc) - target, 0.0, upper)
        return lam / (lam + df1 + df2 + 1)

    if not (np.isfinite(f) and f >= 0):
        return (math.nan, math.nan)
    return (bound(1 - alpha), bound(alpha))


def anova_sentence(row: Mapping[str, float], *, significance: float = 0.05) -> str:
    """The omnibus test in APA style, from a row of :func:`analysis.anova.rm_anova`.

    With two conditions sphericity holds trivially and the plain F is reported; with more, the
    Greenhouse–Geisser corrected degrees of freedom and p (epsilon stated).

    >>> print(anova_sentence({"F": 6.3654, "ddof1": 1, "ddof2": 9, "p_unc": 0.0326,
    ...                       "p_gg": 0.0326, "eps_gg": 1.0, "np2": 0.414}))
    ... # doctest: +NORMALIZE_WHITESPACE
    One-way repeated-measures ANOVA: F(1, 9) = 6.37, p = .033, ηp² = .41,
    90% CI [.02, .63], significant at α = .05.
    """
    f, df1, df2 = float(row["F"]), float(row["ddof1"]), float(row["ddof2"])
    low, high = partial_eta_squared_ci(f, df1, df2)
    eps = float(row.get("eps_gg", 1.0))
    if df1 > 1 and np.isfinite(eps) and eps < 1:
        p = float(row["p_gg"])
        dfs = f"{df1 * eps:.2f}, {df2 * eps:.2f}"
        note = f" (Greenhouse–Geisser ε = {_bounded(eps)})"
    else:
        p, dfs, note = float(row["p_unc"]), f"{df1:g}, {df2:g}", ""
    verdict = "significant" if p < significance else "not significant"
    return (
        f"One-way repeated-measures ANOVA: F({dfs}) = {_num(f)}, {format_p(p)}{note}, "
        f"ηp² = {_bounded(float(row['np2']))}, 90% CI [{_bounded(low)}, {_bounded(high)}], "
        f"{verdict} at α = {str(significance).lstrip('0')}."
    )


def posthoc_sentences(
    pairs: pd.DataFrame, *, names: Mapping[str, str], decimals: int = 2
) -> list[str]:
    """One clause per pair: statistic with df, corrected p, mean difference with its 95% CI,
    Hedges' g."""
    clauses = []
    for pair in pairs.to_dict("records"):
        if "T" in pair:
            statistic = f"t({float(pair['dof']):g}) = {_num(float(pair['T']))}"
        else:
            statistic = f"W = {_num(float(pair['W']), 1)}"
        clauses.append(
            f"{names.get(pair['A'], pair['A'])} vs {names.get(pair['B'], pair['B'])}: "
            f"{statistic}, {format_p(float(pair['p_corr']))}, M<sub>diff</sub> = "
            f"{_num(float(pair['mean_diff']), decimals)}, 95% CI "
            f"[{_num(float(pair['ci_low']), decimals)}, {_num(float(pair['ci_high']), decimals)}]"
            f", Hedges' g = {_num(float(pair['hedges']))}"
        )
    return clauses


def _decimals(values: Sequence[float]) -> int:
    """Enough decimals for the typical size of ``values`` (two for 1-100, three below 1)."""
    finite = [abs(v) for v in values if np.isfinite(v) and v != 0]
    typical = float(np.median(finite)) if finite else 1.0
    return 2 if typical >= 1 else 3 if typical >= 0.01 else 4


def results_text(
    label: str,
    descriptives: pd.DataFrame,
    anova: Mapping[str, float] | None,
    pairs: pd.DataFrame | None,
    *,
    order: Sequence[str],
    names: Mapping[str, str],
    posthoc_test: str,
    correction: str,
    significance: float = 0.05,
) -> str:
    """A measure's written result: descriptives, the omnibus test and the post-hoc pairs.

    Parameters
    ----------
    label : str
        The measure's name with its unit, e.g. ``"Interaction time (s)"``.
    descriptives : DataFrame
        ``condition, mean, sd, n`` of this measure (one value per participant).
    anova : mapping or None
        Its row of the RM-ANOVA table (None: not tested).
    pairs : DataFrame or None
        Its post-hoc table.
    order, names :
        Condition order and display names.
    posthoc_test, correction : str
        The plan's post-hoc test and correction (named in the text).
    significance : float

    Returns
    -------
    str
        One Markdown paragraph (bold label; ``<sub>`` for subscripts).
    """
    rows = descriptives.set_index(descriptives["condition"].astype(str))
    decimals = _decimals(rows["mean"].tolist())
    parts = [
        f"{names.get(c, c)}: M = {_num(float(rows.loc[c, 'mean']), decimals)}, "
        f"SD = {_num(float(rows.loc[c, 'sd']), decimals)}"
        for c in order
        if c in rows.index
    ]
    n = int(rows["n"].max()) if len(rows) else 0
    text = f"**{label}.** " + "; ".join(parts) + f" (n = {n} participants)."
    if anova is None:
        return text + " Not tested (too few participants or conditions)."
    text += " " + anova_sentence(anova, significance=significance)
    if pairs is not None and len(pairs):
        test = TEST_NAMES.get(posthoc_test, posthoc_test)
        how = CORRECTION_NAMES.get(correction, correction)
        adjusted = "uncorrected p" if correction == "none" else f"{how}-corrected p"
        text += (
            f" Post-hoc {test} ({adjusted}): "
            + "; ".join(posthoc_sentences(pairs, names=names, decimals=decimals))
            + "."
        )
    return text

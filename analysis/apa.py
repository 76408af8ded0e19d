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
from typing import Any

import numpy as np
import pandas as pd
from scipy import optimize, stats

__all__ = [
    "anova_sentence",
    "effect_sentence",
    "factorial_posthoc_sentences",
    "factorial_results_text",
    "format_p",
    "in_sentence",
    "partial_eta_squared_ci",
    "posthoc_sentences",
    "results_text",
]

#: How the report names each post-hoc test and correction.
TEST_NAMES = {"paired_t": "paired t-tests", "wilcoxon": "Wilcoxon signed-rank tests"}
#: ... and in a mixed design, whose between-subjects pairs are independent.
MIXED_TEST_NAMES = {
    "paired_t": "t-tests (paired within participants, independent between groups)",
    "wilcoxon": "Wilcoxon signed-rank (within participants) and Mann–Whitney U (between "
    "groups) tests",
}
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
    statistics, p = _f_test(row)
    verdict = "significant" if p < significance else "not significant"
    return (
        f"One-way repeated-measures ANOVA: {statistics}, "
        f"{verdict} at α = {str(significance).lstrip('0')}."
    )


def _f_test(row: Mapping[str, float]) -> tuple[str, float]:
    """``F(df1, df2) = …, p = … [(Greenhouse–Geisser ε = …)], ηp² = …, 90% CI […]`` of an
    ANOVA row, and the p it reports: Greenhouse–Geisser's (both df times ε) when the effect
    has more than one df and ε < 1, else the uncorrected p (sphericity holds trivially, or a
    between-subjects effect, where it does not apply)."""
    f, df1, df2 = float(row["F"]), float(row["ddof1"]), float(row["ddof2"])
    low, high = partial_eta_squared_ci(f, df1, df2)
    eps = float(row.get("eps_gg", 1.0))
    if df1 > 1 and np.isfinite(eps) and eps < 1:
        p = float(row["p_gg"])
        dfs = f"{df1 * eps:.2f}, {df2 * eps:.2f}"
        note = f" (Greenhouse–Geisser ε = {_bounded(eps)})"
    else:
        p, dfs, note = float(row["p_unc"]), f"{df1:g}, {df2:g}", ""
    return (
        f"F({dfs}) = {_num(f)}, {format_p(p)}{note}, ηp² = {_bounded(float(row['np2']))}, "
        f"90% CI [{_bounded(low)}, {_bounded(high)}]"
    ), p


def in_sentence(label: str) -> str:
    """A measure's or factor's label inside a sentence: its unit dropped, its first letter
    lower-case unless it starts an acronym.

    >>> in_sentence("Interaction time (s)"), in_sentence("NASA-TLX"), in_sentence("Feedback")
    ('interaction time', 'NASA-TLX', 'feedback')
    """
    text = label.strip()
    if text.endswith(")") and " (" in text:
        text = text[: text.rindex(" (")]
    if len(text) > 1 and text[1].isupper():
        return text
    return text[:1].lower() + text[1:]


def effect_sentence(
    row: Mapping[str, object],
    *,
    measure: str,
    factor_names: Mapping[str, str] | None = None,
    significance: float = 0.05,
) -> str:
    """One effect of a two-way or mixed ANOVA in APA style, from a row of
    :func:`analysis.factorial.factorial_anova`.

    ``measure`` is the measure's label (its unit is dropped); ``factor_names`` the factors'
    display names by id. The p is the Greenhouse–Geisser corrected one where sphericity
    applies (an effect with more than one df), with the corrected df and ε.

    >>> row = {"Source": "feedback * assistance", "kind": "interaction", "F": 9.1,
    ...        "ddof1": 1, "ddof2": 7, "p_unc": 0.0194, "p_gg": 0.0194, "eps_gg": 1.0,
    ...        "np2": 0.5652}
    >>> print(effect_sentence(row, measure="Interaction time (s)",
    ...                       factor_names={"feedback": "Feedback", "assistance": "Assistance"}))
    ... # doctest: +NORMALIZE_WHITESPACE
    The interaction of feedback and assistance on interaction time was significant,
    F(1, 7) = 9.10, p = .019, ηp² = .57, 90% CI [.07, .74].
    """
    names = dict(factor_names or {})
    factors = [in_sentence(names.get(f, f)) for f in str(row["Source"]).split(" * ")]
    statistics, p = _f_test(row)  # type: ignore[arg-type]
    what = (
        f"The interaction of {' and '.join(factors)}"
        if row.get("kind") == "interaction" or len(factors) > 1
        else f"The main effect of {factors[0]}"
    )
    verdict = "significant" if p < significance else "not significant"
    return f"{what} on {in_sentence(measure)} was {verdict}, {statistics}."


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
    text, decimals = _descriptives_text(label, descriptives, order=order, names=names)
    if anova is None:
        return text + " Not tested (too few participants or conditions)."
    text += " " + anova_sentence(anova, significance=significance)
    if pairs is not None and len(pairs):
        text += (
            f" Post-hoc {_posthoc_how(posthoc_test, correction)}: "
            + "; ".join(posthoc_sentences(pairs, names=names, decimals=decimals))
            + "."
        )
    return text


def _descriptives_text(
    label: str,
    descriptives: pd.DataFrame,
    *,
    order: Sequence[str],
    names: Mapping[str, str],
    group: str | None = None,
    groups: Sequence[str] = (),
    group_names: Mapping[str, str] | None = None,
) -> tuple[str, int]:
    """``**label.** A: M = …, SD = …; … (n = … participants).`` and the decimals used.

    With ``group`` (a mixed design's between factor, a column of ``descriptives``) each
    condition is given per group, in ``groups`` order, and n counts every group's people.
    """
    if group is None:
        rows = descriptives.set_index(descriptives["condition"].astype(str))
        cells = [(c, names.get(c, c)) for c in order if c in rows.index]
        n = int(rows["n"].max()) if len(rows) else 0
    else:
        keys = descriptives["condition"].astype(str) + "\x1f" + descriptives[group].astype(str)
        rows = descriptives.set_index(keys)
        cells = [
            (f"{c}\x1f{g}", f"{names.get(c, c)}, {(group_names or {}).get(g, g)}")
            for c in order
            for g in groups
            if f"{c}\x1f{g}" in rows.index
        ]
        per_group = descriptives.groupby(descriptives[group].astype(str))["n"].max()
        n = int(per_group.sum()) if len(per_group) else 0
    decimals = _decimals(rows["mean"].tolist())
    parts = [
        f"{shown}: M = {_num(float(rows.loc[key, 'mean']), decimals)}, "
        f"SD = {_num(float(rows.loc[key, 'sd']), decimals)}"
        for key, shown in cells
    ]
    return f"**{label}.** " + "; ".join(parts) + f" (n = {n} participants).", decimals


def _posthoc_how(posthoc_test: str, correction: str) -> str:
    """``paired t-tests (Holm-corrected p)``: the plan's test and correction in words."""
    test = TEST_NAMES.get(posthoc_test, posthoc_test)
    how = CORRECTION_NAMES.get(correction, correction)
    adjusted = "uncorrected p" if correction == "none" else f"{how}-corrected p"
    return f"{test} ({adjusted})"


def _df(value: float) -> str:
    """Degrees of freedom: an integer as such, a Welch df with two decimals."""
    return f"{value:g}" if float(value).is_integer() else f"{value:.2f}"


def factorial_posthoc_sentences(
    pairs: pd.DataFrame,
    *,
    factor_names: Mapping[str, str],
    level_names: Mapping[str, Mapping[str, str]],
    decimals: int = 2,
) -> list[str]:
    """One clause per pair of :func:`analysis.factorial.factorial_posthoc`: which factor's
    levels (at which level of the other), the statistic with df, corrected p, the mean
    difference and Hedges' g.

    >>> import pandas as pd
    >>> pairs = pd.DataFrame([{"family": "simple", "effect": "feedback", "by": "assistance",
    ...     "at": "high", "A": "gui", "B": "ar", "paired": True, "T": 3.2, "dof": 7.0,
    ...     "p_corr": 0.03, "mean_diff": 1.5, "hedges": 0.9}])
    >>> print(*factorial_posthoc_sentences(pairs, factor_names={"assistance": "Assistance"},
    ...     level_names={"assistance": {"high": "High α"}, "feedback": {"gui": "GUI"}}))
    ... # doctest: +NORMALIZE_WHITESPACE
    feedback at assistance = High α, GUI vs ar: t(7) = 3.20, p = .030,
    M<sub>diff</sub> = 1.50, Hedges' g = 0.90
    """
    clauses = []
    for pair in pairs.to_dict("records"):
        effect = str(pair["effect"])
        levels = level_names.get(effect, {})
        where = in_sentence(factor_names.get(effect, effect))
        if pair.get("by"):
            by = str(pair["by"])
            at = level_names.get(by, {}).get(str(pair["at"]), str(pair["at"]))
            where += f" at {in_sentence(factor_names.get(by, by))} = {at}"
        statistic = _pair_statistic(pair)
        clauses.append(
            f"{where}, {levels.get(pair['A'], pair['A'])} vs {levels.get(pair['B'], pair['B'])}"
            f": {statistic}, {format_p(float(pair['p_corr']))}, M<sub>diff</sub> = "
            f"{_num(float(pair['mean_diff']), decimals)}, Hedges' g = {_num(float(pair['hedges']))}"
        )
    return clauses


def _pair_statistic(pair: Mapping[str, Any]) -> str:
    """A post-hoc pair's statistic as APA writes it: t(df), W (Wilcoxon) or U (Mann–Whitney),
    whichever the test gave; "undefined" when it is not finite (no variance: e.g. every
    participant's difference the same).

    >>> _pair_statistic({"T": float("nan"), "dof": 3.0})
    't(3) undefined (no variance)'
    >>> _pair_statistic({"U": 4.0})
    'U = 4.0'
    >>> _pair_statistic({"T": float("nan"), "dof": 3.0, "U": 4.0})  # a frame of both tests
    'U = 4.0'
    """

    def head(key: str) -> str:
        return f"t({_df(float(pair['dof']))})" if key == "T" else key

    present = [k for k in ("T", "W", "U") if pair.get(k) is not None]
    for key in present:  # a frame of several tests has NaN in the others' columns
        value = float(pair[key])
        if np.isfinite(value):
            return f"{head(key)} = {_num(value, 2 if key == 'T' else 1)}"
    if present:
        return f"{head(present[0])} undefined (no variance)"
    return "no test statistic"


def factorial_results_text(
    label: str,
    descriptives: pd.DataFrame,
    effects: pd.DataFrame | None,
    pairs: pd.DataFrame | None,
    *,
    order: Sequence[str],
    names: Mapping[str, str],
    factor_names: Mapping[str, str],
    level_names: Mapping[str, Mapping[str, str]],
    test: str,
    posthoc_test: str,
    correction: str,
    significance: float = 0.05,
    between: str | None = None,
    groups: Sequence[str] = (),
) -> str:
    """A measure's written result in a two-way or mixed design: the cell descriptives, an
    APA sentence per effect (:func:`effect_sentence`) and the planned post-hoc pairs.

    ``effects`` are the measure's rows of :func:`analysis.factorial.factorial_anova` (None:
    not tested); ``test`` names the ANOVA (e.g. "Two-way repeated-measures ANOVA
    (feedback × assistance)"). A mixed design's ``between`` factor (a column of
    ``descriptives``) splits each condition's descriptives by group, in ``groups`` order.
    """
    text, decimals = _descriptives_text(
        label,
        descriptives,
        order=order,
        names=names,
        group=between if between is not None and between in descriptives else None,
        groups=groups,
        group_names=level_names.get(between, {}) if between else None,
    )
    if effects is None or not len(effects):
        return text + " Not tested (too few participants or conditions)."
    text += f" {test}: " + " ".join(
        effect_sentence(row, measure=label, factor_names=factor_names, significance=significance)
        for row in effects.to_dict("records")
    )
    if pairs is not None and len(pairs):
        simple = bool((pairs["family"] == "simple").any())
        rule = (
            "main effects and, as the interaction is significant, simple effects"
            if simple
            else "main effects (no simple effects: the interaction is not significant)"
        )
        how = _posthoc_how(posthoc_test, correction)
        if not pairs["paired"].astype(bool).all():  # a mixed design's between pairs
            how = how.replace(
                TEST_NAMES.get(posthoc_test, posthoc_test), MIXED_TEST_NAMES[posthoc_test]
            )
        text += (
            f" Post-hoc {how}, {rule}: "
            + "; ".join(
                factorial_posthoc_sentences(
                    pairs, factor_names=factor_names, level_names=level_names, decimals=decimals
                )
            )
            + "."
        )
    return text

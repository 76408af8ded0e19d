"""One-way repeated-measures ANOVA, its post-hoc tests, and the Friedman test."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd
import pingouin as pg
from scipy import stats

from analysis._data import subject_matrix
from labkit.errors import AnalysisInputError

__all__ = ["friedman", "posthoc", "rm_anova"]

#: Multiple-comparison corrections :func:`posthoc` accepts (pingouin's names).
PADJUST_METHODS = ("none", "bonf", "holm", "fdr_bh", "sidak")


def _long(wide: pd.DataFrame, dv: str, within: str, subject: str) -> pd.DataFrame:
    frame = wide.rename_axis(index=subject, columns=within).stack().rename(dv).reset_index()
    frame[within] = pd.Categorical(frame[within], categories=list(wide.columns))
    return frame


def rm_anova(
    data: pd.DataFrame,
    *,
    dv: str,
    within: str,
    subject: str,
    order: Sequence[str] | None = None,
) -> pd.DataFrame:
    """One-way repeated-measures ANOVA with both sphericity corrections.

    Parameters
    ----------
    data : :py:class:`pandas.DataFrame`
        Long format: one row per subject × level of ``within``. Several rows for one cell are
        averaged, with a :class:`~analysis._data.DuplicatesAveragedWarning` (aggregate
        yourself, e.g. over the trials of a condition, to choose the aggregation explicitly).
    dv : str
        Column of the dependent variable.
    within : str
        Column of the within-subject factor (here: the condition).
    subject : str
        Column of the subject identifier.
    order : sequence of str, optional
        Level order (the protocol's condition order); only used for reporting.

    Returns
    -------
    table : :py:class:`pandas.DataFrame`
        One row per effect:

        * ``'Source'``: name of the within factor
        * ``'F'``, ``'ddof1'``, ``'ddof2'``: F statistic and its degrees of freedom
        * ``'p_unc'``: uncorrected p-value
        * ``'np2'``: partial eta squared; ``'ng2'``: generalized eta squared
        * ``'W_mauchly'``, ``'p_mauchly'``: Mauchly's test of sphericity (1 and 1 when there
          are only two levels, where sphericity holds trivially)
        * ``'eps_gg'``, ``'p_gg'``: Greenhouse-Geisser epsilon and corrected p-value
        * ``'eps_hf'``, ``'p_hf'``: Huynh-Feldt epsilon (capped at 1) and corrected p-value
        * ``'n'``: subjects analysed; ``'n_dropped'``: subjects dropped for a missing level

        ``table.attrs["n_averaged"]`` counts the subject × level cells that averaged several
        rows (each averaging also raises a
        :class:`~analysis._data.DuplicatesAveragedWarning`).

    Notes
    -----
    With :math:`n` subjects and :math:`k` levels, total sum of squares splits into the
    factor, subjects and error terms:

    .. math::
        F = \\frac{SS_{A}/(k-1)}{SS_{error}/((k-1)(n-1))}, \\quad
        \\eta_p^2 = \\frac{SS_A}{SS_A + SS_{error}}, \\quad
        \\eta_G^2 = \\frac{SS_A}{SS_A + SS_{subjects} + SS_{error}}

    The corrected p-values multiply both degrees of freedom by :math:`\\varepsilon`. The
    Huynh-Feldt epsilon is the original (1976) formula, as SPSS reports it:

    .. math:: \\tilde\\varepsilon = \\frac{n(k-1)\\hat\\varepsilon - 2}
        {(k-1)\\left[n - 1 - (k-1)\\hat\\varepsilon\\right]}

    Subjects missing any level are dropped listwise (``n_dropped``). Pingouin computes F, the
    effect sizes, Mauchly's test and both epsilons.

    References
    ----------
    .. [1] Greenhouse, S. W., & Geisser, S. (1959). On methods in the analysis of profile
       data. Psychometrika, 24(2), 95-112.
    .. [2] Huynh, H., & Feldt, L. S. (1976). Estimation of the Box correction for degrees of
       freedom from sample data in randomized block and split-plot designs. Journal of
       Educational Statistics, 1(1), 69-82.
    .. [3] Bakeman, R. (2005). Recommended effect size statistics for repeated measures
       designs. Behavior Research Methods, 37(3), 379-384.

    Examples
    --------
    Field's (2013) "Bushtucker" data: time to retch for 8 people eating 4 animals.

    >>> import pandas as pd
    >>> from analysis.anova import rm_anova
    >>> wide = pd.DataFrame({"stick": [8, 9, 6, 5, 8, 7, 10, 12],
    ...                      "kangaroo": [7, 5, 2, 3, 4, 5, 2, 6],
    ...                      "fish": [1, 2, 3, 1, 5, 6, 7, 8],
    ...                      "grub": [6, 5, 8, 9, 8, 7, 2, 1]})
    >>> long = wide.rename_axis("person").reset_index().melt(
    ...     id_vars="person", var_name="animal", value_name="retch")
    >>> table = rm_anova(long, dv="retch", within="animal", subject="person")
    >>> table[["F", "ddof1", "ddof2", "p_unc", "eps_gg", "p_gg", "eps_hf", "p_hf"]].round(3)
           F  ddof1  ddof2  p_unc  eps_gg   p_gg  eps_hf   p_hf
    0  3.794      3     21  0.026   0.533  0.063   0.666  0.048
    """
    wide, n_dropped, n_averaged = subject_matrix(
        data, dv=dv, within=within, subject=subject, order=order
    )
    n, k = wide.shape
    if k < 2 or n < 2:
        raise AnalysisInputError(
            f"a repeated-measures ANOVA needs 2+ levels and 2+ complete subjects; found {k} "
            f"levels and {n} complete subjects (dropped {n_dropped} incomplete)"
        )
    values = wide.to_numpy(dtype=float)
    residual = values - values.mean(axis=1, keepdims=True) - values.mean(axis=0) + values.mean()
    if not np.any(np.abs(residual) > 1e-12 * max(1.0, float(np.abs(values).max()))):
        # No error variance (e.g. every answer the same): F is undefined or infinite, and
        # pingouin's sphericity test divides by zero. Report what is defined.
        return _degenerate_anova(values, within, n, k, n_dropped, n_averaged)
    long = _long(wide, dv, within, subject)
    detailed = pg.rm_anova(long, dv=dv, within=within, subject=subject, detailed=True)
    ss_effect, ss_error = float(detailed.loc[0, "SS"]), float(detailed.loc[1, "SS"])
    ddof1, ddof2 = k - 1, (k - 1) * (n - 1)
    F = float(detailed.loc[0, "F"])
    if k > 2:
        spher = pg.sphericity(long, dv=dv, within=within, subject=subject)
        w_mauchly, p_mauchly = float(spher.W), float(spher.pval)
    else:
        w_mauchly, p_mauchly = 1.0, 1.0
    eps_gg = float(pg.epsilon(long, dv=dv, within=within, subject=subject, correction="gg"))
    eps_hf = float(pg.epsilon(long, dv=dv, within=within, subject=subject, correction="hf"))
    row = {
        "Source": within,
        "F": F,
        "ddof1": ddof1,
        "ddof2": ddof2,
        "p_unc": float(stats.f.sf(F, ddof1, ddof2)),
        "np2": ss_effect / (ss_effect + ss_error),
        "ng2": float(detailed.loc[0, "ng2"]),
        "W_mauchly": w_mauchly,
        "p_mauchly": p_mauchly,
        "eps_gg": eps_gg,
        "p_gg": float(stats.f.sf(F, ddof1 * eps_gg, ddof2 * eps_gg)),
        "eps_hf": eps_hf,
        "p_hf": float(stats.f.sf(F, ddof1 * eps_hf, ddof2 * eps_hf)),
        "n": n,
        "n_dropped": n_dropped,
    }
    table = pd.DataFrame([row])
    table.attrs["n_averaged"] = n_averaged
    return table


def _degenerate_anova(
    values: np.ndarray, within: str, n: int, k: int, n_dropped: int, n_averaged: int
) -> pd.DataFrame:
    """The ANOVA row of data without error variance: F = inf (p = 0) if the levels differ."""
    effect = float(n * ((values.mean(axis=0) - values.mean()) ** 2).sum())
    F, p = (math.inf, 0.0) if effect > 0 else (math.nan, math.nan)
    nan = math.nan
    table = pd.DataFrame(
        [
            {
                "Source": within,
                "F": F,
                "ddof1": k - 1,
                "ddof2": (k - 1) * (n - 1),
                "p_unc": p,
                "np2": 1.0 if effect > 0 else nan,
                "ng2": nan,
                "W_mauchly": nan,
                "p_mauchly": nan,
                "eps_gg": nan,
                "p_gg": p,
                "eps_hf": nan,
                "p_hf": p,
                "n": n,
                "n_dropped": n_dropped,
            }
        ]
    )
    table.attrs["n_averaged"] = n_averaged
    return table


def _hedges_g(x: np.ndarray, y: np.ndarray) -> float:
    """Hedges' g of ``x`` against ``y`` (pingouin's, paired); with no variance in either
    (every subject the same in both, as in a study of one or two) it is 0 for equal means and
    ±inf otherwise, without dividing by zero."""
    if x.var(ddof=1) + y.var(ddof=1) == 0.0:
        gap = float(x.mean() - y.mean())
        return 0.0 if gap == 0.0 else math.copysign(math.inf, gap)
    return float(pg.compute_effsize(x, y, paired=True, eftype="hedges"))


def posthoc(
    data: pd.DataFrame,
    *,
    dv: str,
    within: str,
    subject: str,
    padjust: str = "holm",
    parametric: bool = True,
    order: Sequence[str] | None = None,
) -> pd.DataFrame:
    """Pairwise post-hoc tests between the levels of a within-subject factor.

    Parameters
    ----------
    data, dv, within, subject :
        As in :func:`rm_anova` (duplicates averaged with a warning, incomplete subjects
        dropped listwise so that every pair uses the same subjects as the ANOVA).
    padjust : str
        Correction for multiple comparisons over all pairs: ``'none'``, ``'bonf'``,
        ``'holm'`` (default), ``'fdr_bh'`` or ``'sidak'``.
    parametric : bool
        ``True``: paired t-tests. ``False``: Wilcoxon signed-rank tests (zero differences
        dropped, normal approximation with continuity correction when there are ties or
        zeros, exact otherwise — as R's ``wilcox.test(paired=TRUE)``).
    order : sequence of str, optional
        Level order; each pair is (A, B) with A before B in it (default: the categorical order
        of ``within``, else the order of first appearance). Pass the protocol's condition
        order.

    Returns
    -------
    table : :py:class:`pandas.DataFrame`
        One row per pair:

        * ``'A'``, ``'B'``: the two levels
        * ``'T'``, ``'dof'``: paired t statistic and its degrees of freedom (parametric), or
          ``'W'``: the signed-rank statistic (the smaller rank sum, as scipy reports it; R's V
          is the rank sum of positive differences)
        * ``'p_unc'``, ``'p_corr'``: uncorrected and corrected p-values; ``'padjust'``
        * ``'mean_diff'``: mean of A − B over subjects; ``'ci_low'``, ``'ci_high'``: its 95%
          t-interval
        * ``'hedges'``: Hedges' g of A vs B
        * ``'n'``: subjects

    Notes
    -----
    For differences :math:`d_i = A_i - B_i` of :math:`n` subjects,

    .. math:: T = \\frac{\\bar d}{s_d/\\sqrt{n}}, \\quad
        \\bar d \\pm t_{0.975, n-1}\\,\\frac{s_d}{\\sqrt{n}}

    Hedges' g is pingouin's paired effect size: Cohen's d with the average of the two
    variances, :math:`d = (\\bar A - \\bar B)/\\sqrt{(s_A^2+s_B^2)/2}`, times the small-sample
    correction :math:`1 - 3/(4(2n-2)-1)`.

    References
    ----------
    .. [1] Holm, S. (1979). A simple sequentially rejective multiple test procedure.
       Scandinavian Journal of Statistics, 6(2), 65-70.
    .. [2] Hedges, L. V. (1981). Distribution theory for Glass's estimator of effect size and
       related estimators. Journal of Educational Statistics, 6(2), 107-128.

    Examples
    --------
    R's ``sleep`` data: extra sleep of 10 patients under two drugs.

    >>> import pandas as pd
    >>> from analysis.anova import posthoc
    >>> sleep = pd.DataFrame({
    ...     "ID": list(range(10)) * 2, "group": ["1"] * 10 + ["2"] * 10,
    ...     "extra": [0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0,
    ...               1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4]})
    >>> table = posthoc(sleep, dv="extra", within="group", subject="ID")
    >>> table[["A", "B", "T", "dof", "p_unc", "mean_diff", "ci_low", "ci_high"]].round(4)
       A  B       T  dof   p_unc  mean_diff  ci_low  ci_high
    0  1  2 -4.0621    9  0.0028      -1.58  -2.4599  -0.7001
    """
    if padjust not in PADJUST_METHODS:
        raise AnalysisInputError(f"padjust must be one of {PADJUST_METHODS}; found {padjust!r}")
    wide, _, _ = subject_matrix(data, dv=dv, within=within, subject=subject, order=order)
    n = len(wide)
    if wide.shape[1] < 2 or n < 2:
        raise AnalysisInputError(
            f"post-hoc tests need 2+ levels and 2+ complete subjects; found {wide.shape[1]} "
            f"levels and {n} subjects"
        )
    rows = []
    for a, b in itertools.combinations(wide.columns, 2):
        x, y = wide[a].to_numpy(), wide[b].to_numpy()
        diff = x - y
        mean_diff = float(diff.mean())
        se = float(diff.std(ddof=1) / np.sqrt(n))
        half = float(stats.t.ppf(0.975, n - 1) * se)
        row: dict[str, object] = {"A": a, "B": b}
        if parametric:
            if se > 0:
                t = mean_diff / se
            else:  # every difference the same: none at all (t = 0, p = 1), or a sure one
                t = 0.0 if mean_diff == 0.0 else math.copysign(math.inf, mean_diff)
            row.update(T=float(t), dof=n - 1, p_unc=float(2 * stats.t.sf(abs(t), n - 1)))
        else:
            nonzero = diff[diff != 0]
            if nonzero.size == 0:
                row.update(W=0.0, p_unc=1.0)
            else:
                has_ties = np.unique(np.abs(nonzero)).size < nonzero.size
                method = "approx" if has_ties or nonzero.size < diff.size else "exact"
                res = stats.wilcoxon(nonzero, correction=True, method=method)
                row.update(W=float(res.statistic), p_unc=float(res.pvalue))
        row.update(
            mean_diff=mean_diff,
            ci_low=mean_diff - half,
            ci_high=mean_diff + half,
            hedges=_hedges_g(x, y),
            n=n,
        )
        rows.append(row)
    table = pd.DataFrame(rows)
    if padjust == "none":
        table["p_corr"] = table["p_unc"]
    else:
        table["p_corr"] = pg.multicomp(table["p_unc"].to_numpy(), method=padjust)[1]
    table["padjust"] = padjust
    stat_cols = ["T", "dof"] if parametric else ["W"]
    columns = [
        "A",
        "B",
        *stat_cols,
        "p_unc",
        "p_corr",
        "padjust",
        "mean_diff",
        "ci_low",
        "ci_high",
        "hedges",
        "n",
    ]
    return table[columns]


def friedman(
    data: pd.DataFrame,
    *,
    dv: str,
    within: str,
    subject: str,
) -> pd.DataFrame:
    """Friedman's rank test of a within-subject factor, with Kendall's W.

    Parameters
    ----------
    data, dv, within, subject :
        As in :func:`rm_anova`.

    Returns
    -------
    table : :py:class:`pandas.DataFrame`
        One row: ``'Source'``, ``'Q'`` (Friedman's chi-squared, corrected for ties), ``'dof'``
        (k − 1), ``'p'`` (chi-squared approximation), ``'W'`` (Kendall's coefficient of
        concordance, :math:`Q / (n(k-1))`), ``'n'``.

    Notes
    -----
    With ranks :math:`r_{ij}` within each subject and rank sums :math:`R_j`,

    .. math:: Q = \\frac{12}{nk(k+1)}\\sum_j R_j^2 - 3n(k+1)

    divided by the tie correction :math:`1 - \\sum (t^3 - t)/(n(k^3-k))`, as R's
    ``friedman.test`` does (pingouin computes it).

    References
    ----------
    .. [1] Friedman, M. (1937). The use of ranks to avoid the assumption of normality
       implicit in the analysis of variance. JASA, 32(200), 675-701.

    Examples
    --------
    >>> import pandas as pd
    >>> from analysis.anova import friedman
    >>> wide = pd.DataFrame({"a": [1, 2, 3, 4], "b": [2, 3, 4, 5], "c": [3, 4, 5, 7]})
    >>> long = wide.rename_axis("s").reset_index().melt(id_vars="s", var_name="w")
    >>> friedman(long, dv="value", within="w", subject="s").round(4)
      Source    Q  dof       p    W  n
    0      w  8.0    2  0.0183  1.0  4
    """
    wide, _, _ = subject_matrix(data, dv=dv, within=within, subject=subject)
    n, k = wide.shape
    if k < 2 or n < 2:
        raise AnalysisInputError(
            f"the Friedman test needs 2+ levels and 2+ complete subjects; found {k} and {n}"
        )
    long = _long(wide, dv, within, subject)
    result = pg.friedman(long, dv=dv, within=within, subject=subject, method="chisq")
    q = float(result["Q"].iloc[0])
    return pd.DataFrame(
        [
            {
                "Source": within,
                "Q": q,
                "dof": k - 1,
                "p": float(stats.chi2.sf(q, k - 1)),
                "W": q / (n * (k - 1)),
                "n": n,
            }
        ]
    )

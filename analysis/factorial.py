"""Two-way repeated-measures and mixed ANOVA, with their planned post-hoc tests.

:func:`factorial_anova` tests a design of two crossed within-subjects factors (pingouin's
``rm_anova``) or of one within and one between-subjects factor (``mixed_anova``): one row per
effect, both main effects and their interaction, with Mauchly's test, the Greenhouse–Geisser
correction and partial eta squared. :func:`factorial_posthoc` runs the planned pairwise tests
(``pairwise_tests``): each factor's levels, and the simple effects when the interaction is
significant. Both take one long DataFrame: a row per subject × cell with a column per factor.
The one-factor design keeps its own functions (:mod:`analysis.anova`).
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
import pingouin as pg

from analysis._data import level_order, subject_matrix
from labkit.errors import AnalysisInputError
from labkit.record.tables import check_columns

__all__ = ["effect_name", "factorial_anova", "factorial_cells", "factorial_posthoc"]

#: The separator of the factor levels inside a cell key (never in a level id).
_SEP = "\x1f"

#: How the ``sphericity`` column says what was done about sphericity for an effect.
SPHERICITY_TESTED = "Mauchly tested; GG-corrected p"
SPHERICITY_TRIVIAL = "holds trivially (1 df)"
SPHERICITY_NA = "not applicable (between-subjects)"


def effect_name(factors: Sequence[str]) -> str:
    """The ``Source`` of an effect: a factor id, or the factor ids joined by ``' * '``."""
    return " * ".join(factors)


def _check_design(within: Sequence[str], between: str | None) -> None:
    if len(within) not in (1, 2) or (between is not None and len(within) != 1):
        raise AnalysisInputError(
            f"a factorial ANOVA needs two within factors, or one within and one between "
            f"factor; found within {list(within)} and between {between!r} (pingouin's limits)"
        )
    if between is None and len(within) != 2:
        raise AnalysisInputError(
            f"one within factor ({within[0]!r}) and no between factor is the one-way design; "
            f"use analysis.anova.rm_anova"
        )


def factorial_cells(
    data: pd.DataFrame,
    *,
    dv: str,
    within: Sequence[str],
    subject: str,
    between: str | None = None,
    orders: Mapping[str, Sequence[str]] | None = None,
) -> tuple[pd.DataFrame, int, int]:
    """One row per complete subject × within cell: ``subject, *within, [between], dv``.

    Several rows of one cell are averaged (with a
    :class:`~analysis._data.DuplicatesAveragedWarning`, as :func:`analysis.anova.rm_anova`);
    subjects missing any cell are dropped listwise. Factor columns become categoricals in
    ``orders`` (else first-seen order). Returns ``(cells, n_dropped, n_averaged)``.
    """
    factors = [*within, *([between] if between else [])]
    check_columns(data, [dv, subject, *factors])
    orders = dict(orders or {})
    levels = {f: level_order(data, f, orders.get(f)) for f in factors}
    single = {f: list(map(str, v)) for f, v in levels.items() if len(v) < 2}
    if single:
        raise AnalysisInputError(
            f"each factor needs 2+ levels with data of {dv!r}; found "
            + ", ".join(f"{f!r}: {v}" for f, v in single.items())
        )
    for factor in within:
        bad = [lv for lv in levels[factor] if _SEP in str(lv)]
        if bad:
            raise AnalysisInputError(f"levels {bad} of {factor!r} contain a control character")
    if between is not None:
        per_subject = data.groupby(subject, observed=True)[between].nunique()
        mixed = sorted(map(str, per_subject[per_subject > 1].index))
        if mixed:
            raise AnalysisInputError(
                f"subjects {mixed} have more than one level of the between factor "
                f"{between!r}; each participant belongs to one group"
            )
    keyed = data.assign(
        _cell=data[list(within)].astype(str).agg(_SEP.join, axis=1),
    )
    cell_order = [
        _SEP.join(map(str, combo)) for combo in itertools.product(*(levels[f] for f in within))
    ]
    wide, n_dropped, n_averaged = subject_matrix(
        keyed, dv=dv, within="_cell", subject=subject, order=cell_order
    )
    present = [c for c in cell_order if c in wide.columns]
    if len(present) != len(cell_order):
        missing = [c.replace(_SEP, ", ") for c in cell_order if c not in wide.columns]
        raise AnalysisInputError(
            f"cells {missing} of {' × '.join(within)} have no values of {dv!r}; every "
            f"combination of levels needs data"
        )
    long = wide.rename_axis(index=subject, columns="_cell").stack().rename(dv).reset_index()
    split = long["_cell"].str.split(_SEP, expand=True)
    for i, factor in enumerate(within):
        long[factor] = pd.Categorical(split[i], categories=[str(v) for v in levels[factor]])
    if between is not None:
        groups = data.drop_duplicates(subject).set_index(subject)[between]
        long[between] = pd.Categorical(
            long[subject].map(groups).astype(str), categories=[str(v) for v in levels[between]]
        )
    columns = [subject, *within, *([between] if between else []), dv]
    return long[columns], n_dropped, n_averaged


def factorial_anova(
    data: pd.DataFrame,
    *,
    dv: str,
    within: Sequence[str],
    subject: str,
    between: str | None = None,
    orders: Mapping[str, Sequence[str]] | None = None,
) -> pd.DataFrame:
    """Two-way repeated-measures ANOVA (two ``within`` factors) or mixed ANOVA (one
    ``within`` and a ``between`` factor), one row per effect.

    Parameters
    ----------
    data : DataFrame
        Long: one row per subject × cell of the within factors, a column per factor (the
        level) and ``dv``. Duplicates are averaged with a warning; subjects missing a cell
        are dropped listwise.
    dv, subject : str
        Columns of the dependent variable and of the subject.
    within : sequence of str
        One or two within-subjects factor columns.
    between : str, optional
        The between-subjects factor column (then exactly one within factor).
    orders : mapping, optional
        Level order per factor (the protocol's).

    Returns
    -------
    DataFrame
        Rows in pingouin's order: the two-way design's first factor, second factor,
        interaction; the mixed design's between factor, within factor, interaction.

        * ``'Source'``: the factor id, or ``'f1 * f2'`` for the interaction; ``'kind'``:
          ``within``, ``between`` or ``interaction``
        * ``'F'``, ``'ddof1'``, ``'ddof2'``: F and its uncorrected degrees of freedom
        * ``'p_unc'``: uncorrected p
        * ``'eps_gg'``: Greenhouse–Geisser epsilon; ``'ddof1_gg'``, ``'ddof2_gg'``: both df
          times it; ``'p_gg'``: the corrected p, the p to report
        * ``'W_mauchly'``, ``'p_mauchly'``: Mauchly's test of the effect's sphericity
        * ``'sphericity'``: what was done (see Notes)
        * ``'np2'``: partial eta squared; ``'ng2'``: generalized eta squared (pingouin's,
          two-way design only; NaN for the mixed design, where pingouin does not give it)
        * ``'n'``: subjects analysed; ``'n_dropped'``: subjects dropped for a missing cell

    Notes
    -----
    Each effect has its own error term (effect × subjects within the design's groups), so
    partial eta squared follows from F alone:

    .. math:: \\eta_p^2 = \\frac{SS_{effect}}{SS_{effect} + SS_{error}}
        = \\frac{F\\,df_1}{F\\,df_1 + df_2}

    Sphericity concerns an effect with more than one degree of freedom (a within factor
    with three or more levels, or an interaction involving one): Mauchly's W is reported and
    the p to report is Greenhouse–Geisser's, both df multiplied by
    :math:`\\hat\\varepsilon`. An effect with one df (a two-level factor, or the interaction
    of two two-level factors) has a single difference score, whose covariance matrix is
    spherical by definition: W = 1, p = 1, ε = 1 and ``p_gg`` = ``p_unc`` (as SPSS
    prints). The between factor has no sphericity assumption: W and ε are NaN and ``p_gg``
    = ``p_unc``. Data without error variance give F = inf (p = 0) where the effect varies
    and NaN where it does not.

    References
    ----------
    .. [1] Greenhouse, S. W., & Geisser, S. (1959). On methods in the analysis of profile
       data. Psychometrika, 24(2), 95-112.
    .. [2] Olejnik, S., & Algina, J. (2003). Generalized eta and omega squared statistics.
       Psychological Methods, 8(4), 434-447.
    """
    _check_design(within, between)
    cells, n_dropped, _ = factorial_cells(
        data, dv=dv, within=within, subject=subject, between=between, orders=orders
    )
    n = int(cells[subject].nunique())
    if between is not None:
        groups = cells.drop_duplicates(subject)[between].value_counts()
        if (groups < 1).any() or len(groups) < 2 or n - len(groups) < 1:
            raise AnalysisInputError(
                f"a mixed ANOVA needs 2+ groups of {between!r} with subjects and more subjects "
                f"than groups; found {dict(groups)} (dropped {n_dropped} incomplete)"
            )
    elif n < 2:
        raise AnalysisInputError(
            f"a repeated-measures ANOVA needs 2+ complete subjects; found {n} "
            f"(dropped {n_dropped} incomplete)"
        )
    with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        # pingouin's own use of deprecated pandas API is not the user's concern
        warnings.filterwarnings("ignore", category=FutureWarning, module=r"pingouin\.")
        warnings.filterwarnings("ignore", category=DeprecationWarning, module=r"pingouin\.")
        if between is None:
            table = pg.rm_anova(
                cells,
                dv=dv,
                within=list(within),
                subject=subject,
                detailed=True,
                correction=True,
            )
        else:
            table = pg.mixed_anova(
                cells,
                dv=dv,
                within=within[0],
                between=between,
                subject=subject,
                correction=True,
            )
    table = table.rename(columns={"DF1": "ddof1", "DF2": "ddof2"})
    rows = []
    for record in table.to_dict("records"):
        source = str(record["Source"])
        if source == "Interaction":
            source = effect_name([within[0], str(between)])
        kind = "interaction" if " * " in source else "between" if source == between else "within"
        df1, df2 = float(record["ddof1"]), float(record["ddof2"])
        F = float(record["F"])
        if kind == "between":
            eps, w, p_w, spher = math.nan, math.nan, math.nan, SPHERICITY_NA
        elif df1 <= 1:
            eps, w, p_w, spher = 1.0, 1.0, 1.0, SPHERICITY_TRIVIAL
        else:
            eps = float(record["eps"])
            w, p_w = float(record["W_spher"]), float(record["p_spher"])
            spher = SPHERICITY_TESTED
        p_unc = float(record["p_unc"])
        p_gg = p_unc if not np.isfinite(eps) or eps >= 1 else float(record["p_GG_corr"])
        scale = eps if np.isfinite(eps) else 1.0
        rows.append(
            {
                "Source": source,
                "kind": kind,
                "F": F,
                "ddof1": df1,
                "ddof2": df2,
                "p_unc": p_unc,
                "eps_gg": eps,
                "ddof1_gg": df1 * scale,
                "ddof2_gg": df2 * scale,
                "p_gg": p_gg,
                "W_mauchly": w,
                "p_mauchly": p_w,
                "sphericity": spher,
                "np2": _partial_eta_squared(F, df1, df2),
                "ng2": float(record["ng2"]) if "ng2" in record else math.nan,
                "n": n,
                "n_dropped": n_dropped,
            }
        )
    return pd.DataFrame(rows)


def _partial_eta_squared(F: float, df1: float, df2: float) -> float:
    """:math:`F df_1 / (F df_1 + df_2)`; 1 when F is infinite, NaN when F is undefined."""
    if math.isnan(F):
        return math.nan
    if math.isinf(F):
        return 1.0
    return F * df1 / (F * df1 + df2)


def factorial_posthoc(
    data: pd.DataFrame,
    *,
    dv: str,
    within: Sequence[str],
    subject: str,
    between: str | None = None,
    anova: pd.DataFrame | None = None,
    padjust: str = "holm",
    parametric: bool = True,
    significance: float = 0.05,
    orders: Mapping[str, Sequence[str]] | None = None,
) -> pd.DataFrame:
    """The planned pairwise tests of a two-way or mixed design.

    The rule:

    1. **Main effects, always**: for each factor, every pair of its levels on the subjects'
       marginal means (averaged over the other factor's levels), the plan's correction over
       that factor's pairs.
    2. **Simple effects, when the interaction is significant**: when the interaction's
       reported p (``p_gg`` of ``anova``, Greenhouse–Geisser corrected where sphericity
       applies) is below ``significance``, every pair of one factor's levels at each level of
       the other, in both directions (factor 1 at each level of factor 2 and factor 2 at each
       level of factor 1); the correction is applied over each direction's pairs together
       (one family per direction). Without ``anova`` the interaction is tested here first.

    Pairs of within levels are paired tests (t or Wilcoxon signed-rank); pairs of between
    levels are independent (Student's t with equal groups, else Welch's — pingouin's
    default —, or Mann–Whitney U). A family of one pair is not
    corrected (``p_corr`` = ``p_unc``). Each test uses only the data at its level (the
    simple effects are not pooled over the design's error term).

    Returns
    -------
    DataFrame
        One row per pair: ``family`` (``main`` or ``simple``), ``effect`` (the factor whose
        levels are compared), ``by`` and ``at`` (for a simple effect: the other factor and
        its level, else empty), ``A``, ``B``, ``paired``, the statistic (``T`` and ``dof``;
        or ``W`` for a paired and ``U`` for an independent rank test), ``p_unc``,
        ``p_corr``, ``padjust``, ``mean_diff`` (mean of A − mean of B over the subjects),
        ``hedges`` (Hedges' g) and ``n`` (subjects in the pair).
    """
    _check_design(within, between)
    cells, _, _ = factorial_cells(
        data, dv=dv, within=within, subject=subject, between=between, orders=orders
    )
    if anova is None:
        anova = factorial_anova(
            cells, dv=dv, within=within, subject=subject, between=between, orders=orders
        )
    interaction = anova[anova["kind"] == "interaction"]
    significant = bool(len(interaction)) and float(interaction["p_gg"].iloc[0]) < significance
    factors = [*within, *([between] if between else [])]
    rows: list[dict[str, object]] = []
    for factor in factors:
        rows += _pairs(cells, dv, subject, between, factor, None, padjust, parametric)
    if significant:
        first, second = factors
        rows += _pairs(cells, dv, subject, between, first, second, padjust, parametric)
        rows += _pairs(cells, dv, subject, between, second, first, padjust, parametric)
    columns = [
        "family",
        "effect",
        "by",
        "at",
        "A",
        "B",
        "paired",
        *(["T", "dof"] if parametric else ["W", "U"]),
        "p_unc",
        "p_corr",
        "padjust",
        "mean_diff",
        "hedges",
        "n",
    ]
    table = pd.DataFrame(rows)
    for column in columns:
        if column not in table:
            table[column] = math.nan
    return table[columns]


def _pairs(
    cells: pd.DataFrame,
    dv: str,
    subject: str,
    between: str | None,
    effect: str,
    by: str | None,
    padjust: str,
    parametric: bool,
) -> list[dict[str, object]]:
    """The pairs of ``effect``'s levels (at each level of ``by``), one family, via pingouin."""
    groups = [None] if by is None else list(cells[by].cat.categories)
    found = []
    for at in groups:
        part = cells if at is None else cells[cells[by] == at]
        # marginal means: one value per subject and level of ``effect``
        means = part.groupby([subject, effect], observed=True)[dv].mean().reset_index()
        found.append((at, means))
    rows: list[dict[str, object]] = []
    for at, means in found:
        paired = effect != between
        kwargs: dict[str, object] = (
            {"within": effect, "subject": subject} if paired else {"between": effect}
        )
        with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
            warnings.simplefilter("ignore", RuntimeWarning)
            tests = pg.pairwise_tests(
                means,
                dv=dv,
                parametric=parametric,
                padjust="none",
                effsize="hedges",
                **kwargs,  # type: ignore[arg-type]
            )
        levels = [str(v) for v in cells[effect].cat.categories]
        for test in tests.to_dict("records"):
            a, b = str(test["A"]), str(test["B"])
            # each pair as (earlier level, later level) of the protocol's order
            sign = 1.0
            if levels.index(a) > levels.index(b):
                a, b, sign = b, a, -1.0
            x = means.loc[means[effect].astype(str) == a, dv]
            y = means.loc[means[effect].astype(str) == b, dv]
            row: dict[str, object] = {
                "family": "main" if by is None else "simple",
                "effect": effect,
                "by": by or "",
                "at": "" if at is None else str(at),
                "A": a,
                "B": b,
                "paired": paired,
                "p_unc": float(test["p_unc"]),
                "mean_diff": float(x.mean() - y.mean()),
                "hedges": sign * float(test["hedges"]),
                "n": int(means[subject].nunique()),
            }
            if parametric:
                row.update(T=sign * float(test["T"]), dof=float(test["dof"]))
            elif paired:  # the smaller signed-rank sum: the same either way round
                row.update(W=float(test["W_val"]))
            else:  # U of A: n_A n_B − U of B
                u = float(test["U_val"])
                row.update(U=u if sign > 0 else len(x) * len(y) - u)
            rows.append(row)
    p = np.array([float(r["p_unc"]) for r in rows])  # type: ignore[arg-type]
    if len(rows) > 1 and padjust != "none":
        finite = np.isfinite(p)
        corrected = p.copy()
        corrected[finite] = pg.multicomp(p[finite], method=padjust)[1]
    else:
        corrected = p
    for row, pc in zip(rows, corrected, strict=True):
        row["p_corr"], row["padjust"] = float(pc), padjust
    return rows

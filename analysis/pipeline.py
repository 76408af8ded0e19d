"""Run a protocol's analysis plan on tidy tables: aggregate, test, post-hoc, reliability.

:func:`analyze` is pure (DataFrames in, :class:`AnalysisResult` out); :func:`analyze_study`
reads a study folder with :mod:`labkit.record.tables` and runs the study's own plan on it.
:func:`sensitivity` re-runs the post-hoc tests under other reasonable choices (aggregation
level, correction, the nominal vs measured interaction time) to show which conclusions depend
on them.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from analysis._data import DuplicatesAveragedWarning
from analysis.anova import friedman, posthoc, rm_anova
from analysis.factorial import factorial_anova, factorial_posthoc
from analysis.factors import (
    CONDITION,
    add_within_columns,
    design_factors,
    factor_levels,
    is_one_factor,
)
from analysis.hypotheses import HYPOTHESIS_COLUMNS, hypothesis_table
from analysis.reliability import (
    PERSON_MEANS,
    alpha_table,
    score_items,
)
from labkit.errors import AnalysisInputError
from labkit.record.tables import check_columns

__all__ = [
    "PADJUST",
    "PERSON_MEANS",
    "AnalysisResult",
    "aggregate",
    "analyze",
    "analyze_study",
    "demographics_summary",
    "describe",
    "published_reference",
    "reliability_table",
    "scale_scores",
    "sensitivity",
    "unreliable_scales",
]

#: Which trials every plan uses (:meth:`labkit.record.tables.StudyData.trial_selection`).
TRIALS_USED = (
    "complete trials, not practice, the last attempt at each planned trial, of active participants"
)

#: The protocol's correction names → pingouin's.
PADJUST = {
    "holm": "holm",
    "bonferroni": "bonf",
    "bonf": "bonf",
    "fdr_bh": "fdr_bh",
    "none": "none",
    "sidak": "sidak",
}


@dataclass
class AnalysisResult:
    """Everything a report shows; every table a DataFrame.

    Attributes
    ----------
    order : list of str
        Condition order.
    measures : list of str
        The plan's measures.
    trial_measures : DataFrame
        Long per-trial table (``participant, condition, task, trial, measure, value``).
    aggregated : DataFrame
        ``participant, condition, measure, value``: one value per participant × condition.
    descriptives : DataFrame
        ``measure, condition, mean, sd, se, n`` of the aggregated values (a mixed design's
        also per level of its between factor, in a column named by it).
    anova : DataFrame
        One row per measure: ``measure`` + the columns of :func:`analysis.anova.rm_anova`;
        for a two-way or mixed design one row per measure × effect: ``measure`` + the
        columns of :func:`analysis.factorial.factorial_anova`.
    posthoc : dict of str to DataFrame
        Per measure, the :func:`analysis.anova.posthoc` table (a two-way or mixed design:
        the :func:`analysis.factorial.factorial_posthoc` table).
    friedman : DataFrame
        One row per measure (``measure`` + :func:`analysis.anova.friedman` columns).
    scale_scores : DataFrame
        ``participant, condition, scale, score`` (empty without answers); a two-way or
        mixed design's also have a column per factor.
    reliability : DataFrame
        ``scale, condition, alpha, ci_low, ci_high, alpha_standardized, n, k, reliable,
        note``: per condition, then on person means (:func:`reliability_table`).
    scale_anova, scale_posthoc :
        As ``anova`` / ``posthoc`` for the scale scores.
    plan : dict
        The plan as run (measures, aggregation, test, post-hoc, correction, significance).
    messages : list of str
        Warnings raised while analysing (e.g. duplicates averaged), for the report.
    """

    order: list[str]
    measures: list[str]
    trial_measures: pd.DataFrame
    aggregated: pd.DataFrame
    descriptives: pd.DataFrame
    anova: pd.DataFrame
    posthoc: dict[str, pd.DataFrame]
    friedman: pd.DataFrame
    scale_scores: pd.DataFrame
    reliability: pd.DataFrame
    scale_anova: pd.DataFrame
    scale_posthoc: dict[str, pd.DataFrame]
    plan: dict[str, Any]
    messages: list[str] = field(default_factory=list)
    context: dict[str, Any] = field(default_factory=dict)
    #: The design's within factor ids (``["condition"]``: the one-factor design) ...
    within: list[str] = field(default_factory=lambda: [CONDITION])
    #: ... and its between factor id (None: none).
    between: str | None = None
    #: The level order of each factor of a two-way or mixed design (empty otherwise).
    factor_orders: dict[str, list[str]] = field(default_factory=dict)

    @property
    def factorial(self) -> bool:
        """Whether the design has two within factors or a between factor."""
        return not is_one_factor(self.within, self.between)

    #: Scales not analysed for failing the plan's reliability check: scale → its α
    #: (:func:`unreliable_scales`).
    dropped_scales: dict[str, float] = field(default_factory=dict)
    #: The plan's directional hypotheses tested (:func:`analysis.hypotheses.hypothesis_table`;
    #: no rows when the plan states none).
    hypotheses: pd.DataFrame = field(
        default_factory=lambda: pd.DataFrame(columns=HYPOTHESIS_COLUMNS)
    )


def aggregate(
    trial_measures: pd.DataFrame, *, statistic: str = "mean", factors: Sequence[str] = ()
) -> pd.DataFrame:
    """One value per participant × condition × measure: the ``statistic`` over its trials.

    NaN trial values (e.g. teaching efficiency of a trial without interaction) are left out of
    the participant's statistic. ``factors`` are columns kept beside ``condition`` (a
    factorial design's factor columns: constant within a participant × condition).

    >>> import pandas as pd
    >>> t = pd.DataFrame({"participant": ["a"] * 3, "condition": ["gui"] * 3,
    ...                   "task": ["x", "y", "z"], "trial": [1, 2, 3],
    ...                   "measure": "m", "value": [1.0, 2.0, float("nan")]})
    >>> aggregate(t)
      participant condition measure  value
    0           a       gui       m    1.5
    """
    check_columns(trial_measures, ["participant", "condition", "measure", "value"])
    if statistic not in ("mean", "median"):
        raise AnalysisInputError(
            f"aggregation statistic must be mean or median; found {statistic!r}"
        )
    extra = [f for f in factors if f not in ("participant", "condition", "measure")]
    check_columns(trial_measures, extra)
    keys = ["participant", "condition", *extra, "measure"]
    grouped = trial_measures.groupby(keys, observed=True)
    return grouped["value"].agg(statistic).reset_index()


def describe(
    aggregated: pd.DataFrame,
    *,
    order: Sequence[str],
    by: str = "measure",
    value: str = "value",
    group: str | None = None,
) -> pd.DataFrame:
    """Mean, SD, SE and n per ``by`` × condition (conditions in ``order``), and per level of
    the between factor ``group`` as well when given (a mixed design's cells)."""
    keys = [by, "condition", *([group] if group else [])]
    grouped = aggregated.groupby(keys, observed=True)[value]
    table = grouped.agg(mean="mean", sd="std", se="sem", n="count").reset_index()
    table["condition"] = pd.Categorical(table["condition"], categories=list(order))
    return table.sort_values(keys).reset_index(drop=True)


def scale_scores(questionnaire: pd.DataFrame) -> pd.DataFrame:
    """Each participant's score per scale and condition: the mean of the scale's scored items.

    ``questionnaire`` is the long table of :func:`labkit.record.tables.read_study`
    (``participant, condition, scale, item, reverse, raw``); items are scored here with
    :func:`analysis.reliability.score_items` from ``raw`` and ``reverse``. A response with a
    missing item ("prefer not to answer", NaN) has no score on that scale (NaN): the scale's
    tests use its complete cases only, never a mean of the items that happen to be there.
    """
    check_columns(questionnaire, ["participant", "condition", "scale", "item", "reverse", "raw"])
    frame = questionnaire.copy()
    frame["scored"] = score_items(frame["raw"], reverse=frame["reverse"].to_numpy(dtype=bool))
    grouped = frame.groupby(["participant", "condition", "scale"], observed=True)["scored"]
    return grouped.agg(lambda s: s.mean(skipna=False)).rename("score").reset_index()


def reliability_table(
    questionnaire: pd.DataFrame, *, order: Sequence[str], minimum: float = 0.7
) -> pd.DataFrame:
    """Cronbach's alpha per scale: first per condition, then on each participant's means.

    Parameters
    ----------
    questionnaire : DataFrame
        Long answers (``participant, condition, scale, item, reverse, raw``), scored here with
        :func:`analysis.reliability.score_items`.
    order : sequence of str
        The protocol's condition order (the rows follow it).
    minimum : float
        Alpha at which a scale counts as reliable (the plan's ``reliability.min``).

    Returns
    -------
    DataFrame
        ``scale, condition, alpha, ci_low, ci_high, alpha_standardized, n, k, reliable,
        note``: per scale one row per condition (``n`` participants, one response each), then
        one row whose ``condition`` is :data:`PERSON_MEANS` (``n`` participants, each the mean of
        their condition-centred responses, :func:`analysis.reliability.person_means`). A scale
        with a single item has no alpha (NaN, ``k = 1``); ``note`` says why an alpha or
        standardized alpha is undefined (:func:`analysis.reliability.undefined_alpha`), else
        is empty.

    Notes
    -----
    In a within-subjects study each participant answers the questionnaire once per condition.
    Each condition's responses are independent (one per person), so the per-condition alphas
    lead. Pooling the responses of every condition into one alpha (10 people × 4 conditions
    as 40 respondents) is deliberately not reported: the 40 rows are not independent, so the
    items' covariance also holds the condition effects (a condition that raises every item
    raises their covariance) and each person's repeated answers, and Feldt's interval counts
    39 degrees of freedom where there are 9. Such a pooled alpha can exceed .9 while every
    condition's is below .5 (``tests/analysis/test_reliability.py`` builds such data).

    The summary over conditions is instead the between-person alpha: alpha of one row per
    participant, the mean of their responses with each condition's mean removed, which keeps
    the observations independent and leaves the condition effects out; it is the
    reliability of a participant's average score as a between-person measure (the between
    level of Geldhof et al., 2014, estimated from person means). Their multilevel omega
    (between and within) needs a two-level factor model, which a study of 10-30 people
    cannot fit stably, so it is not offered.

    References
    ----------
    .. [1] Geldhof, G. J., Preacher, K. J., & Zyphur, M. J. (2014). Reliability estimation in
       a multilevel confirmatory factor analysis framework. Psychological Methods, 19(1),
       72-91.
    """
    check_columns(questionnaire, ["participant", "condition", "scale", "item", "reverse", "raw"])
    frame = questionnaire.copy()
    frame["scored"] = score_items(frame["raw"], reverse=frame["reverse"].to_numpy(dtype=bool))
    return alpha_table(frame, key="scale", order=order, minimum=minimum)


def unreliable_scales(reliability: pd.DataFrame, minimum: float) -> dict[str, float]:
    """The scales the plan does not analyse: between-person α below ``minimum``; scale → α.

    The between-person α (the :data:`PERSON_MEANS` row of :func:`reliability_table`) is the
    reliability of the score the tests compare. A scale whose α is undefined (one item, no
    variance, too few participants) is not judged, and stays analysed.
    """
    if reliability.empty:
        return {}
    rows = reliability[reliability["condition"] == PERSON_MEANS]
    return {
        str(r.scale): float(r.alpha)
        for r in rows.itertuples(index=False)
        if np.isfinite(r.alpha) and r.alpha < minimum
    }


def _tests(
    data: pd.DataFrame,
    *,
    key: str,
    value: str,
    order: Sequence[str],
    padjust: str,
    parametric: bool,
    messages: list[str],
    design: _Design | None = None,
) -> tuple[pd.DataFrame, dict, pd.DataFrame]:
    """Per ``key`` (measure or scale): the omnibus test, its post-hoc pairs and Friedman's
    test over the conditions. ``design``: the two-way or mixed ANOVA and its planned pairs
    instead of the one-way ANOVA and all pairs of conditions."""
    anova_rows, fried_rows, pairs = [], [], {}
    for name, rows in data.groupby(key, sort=False):
        rows = rows.dropna(subset=[value])
        if rows["participant"].nunique() < 2 or rows["condition"].nunique() < 2:
            messages.append(f"{name}: too few participants or conditions to test; skipped")
            continue
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", DuplicatesAveragedWarning)
            if design is None:
                table = rm_anova(
                    rows, dv=value, within="condition", subject="participant", order=order
                )
                pairs[name] = posthoc(
                    rows,
                    dv=value,
                    within="condition",
                    subject="participant",
                    padjust=padjust,
                    parametric=parametric,
                    order=order,
                )
            else:
                try:
                    table, pairs[name] = design.tests(
                        rows, value=value, padjust=padjust, parametric=parametric
                    )
                except AnalysisInputError as error:
                    messages.append(f"{name}: {error}; skipped")
                    continue
            fr = friedman(rows, dv=value, within="condition", subject="participant")
        messages.extend(
            f"{name}: {w.message}"
            for w in caught
            if issubclass(w.category, DuplicatesAveragedWarning)
        )
        anova_rows.append(table.assign(**{key: name}))
        fried_rows.append(fr.assign(**{key: name}))
    anova = pd.concat(anova_rows, ignore_index=True) if anova_rows else pd.DataFrame()
    fried = pd.concat(fried_rows, ignore_index=True) if fried_rows else pd.DataFrame()
    for frame in (anova, fried):
        if not frame.empty:
            frame.insert(0, key, frame.pop(key))
    return anova, pairs, fried


@dataclass(frozen=True)
class _Design:
    """A two-way or mixed design: its factors, their level orders and the plan's alpha."""

    within: tuple[str, ...]
    between: str | None
    orders: Mapping[str, Sequence[str]]
    significance: float

    @property
    def columns(self) -> list[str]:
        return [*self.within, *([self.between] if self.between else [])]

    def tests(
        self, rows: pd.DataFrame, *, value: str, padjust: str, parametric: bool
    ) -> tuple[pd.DataFrame, pd.DataFrame]:
        """The ANOVA table of ``rows`` and its planned pairs."""
        common: dict[str, Any] = {
            "dv": value,
            "within": self.within,
            "subject": "participant",
            "between": self.between,
            "orders": self.orders,
        }
        table = factorial_anova(rows, **common)
        pairs = factorial_posthoc(
            rows,
            **common,
            anova=table,
            padjust=padjust,
            parametric=parametric,
            significance=self.significance,
        )
        return table, pairs

    def describe_test(self) -> str:
        """The plan's ``test``, in words."""
        spher = (
            "Mauchly's test and Greenhouse–Geisser corrected p for effects with more than "
            "one df; partial eta squared"
        )
        if self.between is None:
            return f"two-way repeated-measures ANOVA ({' × '.join(self.within)}; {spher})"
        return f"mixed ANOVA (within: {self.within[0]}; between: {self.between}; {spher})"


def _with_factors(frame: pd.DataFrame, source: pd.DataFrame, design: _Design) -> pd.DataFrame:
    """``frame`` with the design's factor columns, taken from ``source`` by condition (within)
    and by participant (between)."""
    within = [f for f in design.within if f != CONDITION and f not in frame]
    out = frame
    if within:
        levels = source[[CONDITION, *within]].drop_duplicates(CONDITION)
        out = out.merge(levels, on=CONDITION, how="left")
    if design.between is not None and design.between not in out:
        groups = source[["participant", design.between]].drop_duplicates("participant")
        out = out.merge(groups, on="participant", how="left")
    return out


def _factor_orders(
    data: pd.DataFrame,
    order: Sequence[str],
    factors: Sequence[str],
    given: Mapping[str, Sequence[str]] | None,
) -> dict[str, list[str]]:
    """Each factor's level order: ``given`` (the protocol's), else the order in which the
    levels first appear in the conditions of ``order``."""
    rank = {c: i for i, c in enumerate(order)}
    ranked = data.sort_values(
        CONDITION, key=lambda c: c.map(lambda v: rank.get(v, len(rank))), kind="stable"
    )
    orders = {f: [str(v) for v in pd.unique(ranked[f].dropna())] for f in factors}
    orders |= {CONDITION: list(order)}
    orders |= {f: list(levels) for f, levels in (given or {}).items()}
    return orders


def analyze(
    trial_measures: pd.DataFrame,
    *,
    order: Sequence[str],
    measures: Sequence[str],
    statistic: str = "mean",
    posthoc_test: str = "paired_t",
    correction: str = "holm",
    significance: float = 0.05,
    questionnaire: pd.DataFrame | None = None,
    reliability_min: float = 0.7,
    within: Sequence[str] = (CONDITION,),
    between: str | None = None,
    factor_orders: Mapping[str, Sequence[str]] | None = None,
) -> AnalysisResult:
    """Run an analysis plan: aggregate the trials, then test every measure over conditions.

    A one-factor design (``within = ("condition",)``, no ``between``) runs the one-way
    repeated-measures ANOVA and every pair of conditions. Two within factors run the two-way
    repeated-measures ANOVA, one within and a between factor the mixed ANOVA
    (:func:`analysis.factorial.factorial_anova`), with the planned pairs of
    :func:`analysis.factorial.factorial_posthoc`; ``trial_measures`` then carries one column
    per factor (the level id) and the questionnaire's scores get theirs from it.

    Parameters
    ----------
    trial_measures : DataFrame
        The long per-trial table of :func:`labkit.record.measures.trial_metrics`.
    order : sequence of str
        The protocol's condition order (post-hoc pairs and figures follow it).
    measures : sequence of str
        The plan's measures.
    statistic : {"mean", "median"}
        Aggregation over each participant's trials of a condition (the plan's
        ``aggregation.statistic``).
    posthoc_test : {"paired_t", "wilcoxon"}
    correction : {"holm", "bonferroni", "fdr_bh", "none"}
    significance : float
    questionnaire : DataFrame, optional
        Long answers (``participant, condition, scale, item, reverse, raw``).
    reliability_min : float
        Alpha at which a scale counts as reliable (the plan's ``reliability.min``).
    within : sequence of str
        The within factor ids (see :func:`analysis.factors.design_factors`).
    between : str, optional
        The between factor id.
    factor_orders : mapping, optional
        Level order per factor (the protocol's; default: first seen).

    Returns
    -------
    AnalysisResult
    """
    if posthoc_test not in ("paired_t", "wilcoxon"):
        raise AnalysisInputError(
            f"post-hoc test must be paired_t or wilcoxon; found {posthoc_test!r}"
        )
    if correction not in PADJUST:
        raise AnalysisInputError(
            f"correction must be one of {sorted(PADJUST)}; found {correction!r}"
        )
    missing = sorted(set(measures) - set(trial_measures["measure"]))
    if missing:
        raise AnalysisInputError(
            f"the plan's measures {missing} are not in the data (have "
            f"{sorted(set(trial_measures['measure']))})"
        )
    messages: list[str] = []
    design = None
    factor_columns: list[str] = []
    if not is_one_factor(tuple(within), between):
        factor_columns = [c for c in (*within, between) if c and c != CONDITION]
        check_columns(trial_measures, factor_columns)
        design = _Design(
            tuple(within),
            between,
            _factor_orders(trial_measures, order, factor_columns, factor_orders),
            significance,
        )
    chosen = trial_measures[trial_measures["measure"].isin(measures)]
    aggregated = aggregate(chosen, statistic=statistic, factors=factor_columns)
    aggregated["measure"] = pd.Categorical(aggregated["measure"], categories=list(measures))
    aggregated = aggregated.sort_values("measure").reset_index(drop=True)
    padjust, parametric = PADJUST[correction], posthoc_test == "paired_t"
    anova, pairs, fried = _tests(
        aggregated,
        key="measure",
        value="value",
        order=order,
        padjust=padjust,
        parametric=parametric,
        messages=messages,
        design=design,
    )
    empty_scores = pd.DataFrame(columns=["participant", "condition", "scale", "score"])
    scores, reliability = empty_scores, pd.DataFrame()
    dropped: dict[str, float] = {}
    scale_anova = pd.DataFrame()
    scale_pairs: dict[str, pd.DataFrame] = {}
    if questionnaire is not None and len(questionnaire):
        scores = scale_scores(questionnaire)
        reliability = reliability_table(questionnaire, order=order, minimum=reliability_min)
        if design is not None:
            scores = _with_factors(scores, aggregated, design)
        dropped = unreliable_scales(reliability, reliability_min)
        messages.extend(
            f"scale {name} not analysed: its between-person α = {alpha:.2f} is below the "
            f"plan's reliability minimum {reliability_min}"
            for name, alpha in dropped.items()
        )
        scale_anova, scale_pairs, _ = _tests(
            scores[~scores["scale"].isin(list(dropped))],
            key="scale",
            value="score",
            order=order,
            padjust=padjust,
            parametric=parametric,
            messages=messages,
            design=design,
        )
    plan = {
        "measures": list(measures),
        "aggregation": f"{statistic} over each participant's trials of a condition",
        "test": "one-way repeated-measures ANOVA (GG and HF corrections reported)",
        "posthoc": posthoc_test,
        "correction": correction,
        "significance": significance,
        "reliability_min": reliability_min,
    }
    if design is not None:
        plan["test"] = design.describe_test()
        plan["design"] = f"within: {', '.join(design.within)}; between: {design.between or 'none'}"
        plan["posthoc_rule"] = (
            "each factor's pairs of levels (marginal means), corrected per factor; when the "
            "interaction is significant, also each factor at each level of the other, "
            "corrected per direction"
        )
    return AnalysisResult(
        order=list(order),
        measures=list(measures),
        trial_measures=trial_measures,
        aggregated=aggregated,
        descriptives=describe(aggregated, order=order, group=between),
        anova=anova,
        posthoc=pairs,
        friedman=fried,
        scale_scores=scores,
        reliability=reliability,
        scale_anova=scale_anova,
        scale_posthoc=scale_pairs,
        plan=plan,
        messages=messages,
        within=list(within),
        between=between,
        factor_orders={f: list(v) for f, v in design.orders.items()} if design else {},
        dropped_scales=dropped,
    )


#: The columns of :func:`sensitivity`'s table (also when no level had subjects enough to test).
SENSITIVITY_COLUMNS = [
    "measure",
    "aggregation",
    "correction",
    "A",
    "B",
    "mean_diff",
    "T",
    "dof",
    "p",
]


def sensitivity(
    trial_measures: pd.DataFrame,
    *,
    order: Sequence[str],
    measures: Sequence[str],
    corrections: Sequence[str] = ("none", "holm", "bonferroni"),
) -> pd.DataFrame:
    """Post-hoc p-values of every pair under other aggregation levels and corrections.

    Aggregation levels: ``participant_mean`` (each participant's mean over a condition's
    trials: n = participants), ``participant_median``, and ``trial`` (trials paired by
    participant × task: n = participants × tasks, which treats trials of one person as
    independent and so overstates the evidence).

    Returns
    -------
    DataFrame
        ``measure, aggregation, correction, A, B, mean_diff, T, dof, p`` (p corrected over the
        pairs of one measure). A level with fewer than two complete subjects (a study of one
        participant) has no rows.
    """
    check_columns(trial_measures, ["participant", "condition", "task", "measure", "value"])
    rows = []
    for measure in measures:
        data = trial_measures[trial_measures["measure"] == measure].dropna(subset=["value"])
        if data.empty:
            continue
        levels = {
            "participant_mean": aggregate(data, statistic="mean"),
            "participant_median": aggregate(data, statistic="median"),
            "trial": data.assign(
                participant=data["participant"].astype(str) + "/" + data["task"].astype(str)
            ),
        }
        for level, table in levels.items():
            for correction in corrections:
                try:
                    pairs = posthoc(
                        table,
                        dv="value",
                        within="condition",
                        subject="participant",
                        padjust=PADJUST[correction],
                        order=order,
                    )
                except AnalysisInputError:  # too few complete subjects at this level
                    break
                for pair in pairs.itertuples(index=False):
                    rows.append(
                        {
                            "measure": measure,
                            "aggregation": level,
                            "correction": correction,
                            "A": pair.A,
                            "B": pair.B,
                            "mean_diff": pair.mean_diff,
                            "T": pair.T,
                            "dof": pair.dof,
                            "p": pair.p_corr,
                        }
                    )
    return pd.DataFrame(rows, columns=SENSITIVITY_COLUMNS)


def demographics_summary(demographics: pd.DataFrame, *, min_cell: int = 5) -> pd.DataFrame:
    """Aggregate demographics that identify no one: no free text, no cell below ``min_cell``.

    Numeric fields give mean ± SD and range when at least ``min_cell`` participants answered.
    Other fields are counted by value; a value given by fewer than ``min_cell`` participants
    is never printed: such values are merged into one "other values" cell, which itself is
    shown as "< min_cell" when it is that small. So a free-text answer appears only when at
    least ``min_cell`` people gave exactly it.

    Parameters
    ----------
    demographics : DataFrame
        One row per participant (``participant`` plus one column per field).
    min_cell : int
        The smallest count shown (5 by default, a common disclosure-control threshold).

    Returns
    -------
    DataFrame
        ``field, summary, n``.

    Examples
    --------
    >>> import pandas as pd
    >>> d = pd.DataFrame({"participant": list("abcdefg"), "age": [20, 21, 22, 23, 24, 25, 26],
    ...                   "gender": ["f"] * 5 + ["m", "x"]})
    >>> demographics_summary(d, min_cell=5)[["field", "summary"]].values.tolist()
    [['age', '23.0 ± 2.2 (mean ± SD), range 20–26'], ['gender', 'f: 5, other values: < 5']]
    """
    if min_cell < 1:
        raise AnalysisInputError(f"the minimum cell size must be at least 1; found {min_cell}")
    small = f"< {min_cell}"
    rows = []
    for column in demographics.columns:
        if column == "participant":
            continue
        values = demographics[column].dropna()
        values = values[values.astype(str).str.strip() != ""]
        n = len(values)
        numeric = pd.to_numeric(values, errors="coerce")
        if n and numeric.notna().all():
            summary = (
                f"{numeric.mean():.1f} ± {numeric.std(ddof=1):.1f} (mean ± SD), range "
                f"{numeric.min():g}–{numeric.max():g}"
                if n >= min_cell
                else f"not shown: fewer than {min_cell} answers"
            )
        else:
            counts = values.astype(str).str.strip().str.lower().value_counts()
            shown = [f"{value}: {count}" for value, count in counts.items() if count >= min_cell]
            rest = int(counts[counts < min_cell].sum())
            if rest:
                shown.append(f"other values: {rest if rest >= min_cell else small}")
            summary = ", ".join(shown) if shown else "none"
        rows.append({"field": column, "summary": summary, "n": n if n >= min_cell else small})
    return pd.DataFrame(rows, columns=["field", "summary", "n"])


def analyze_study(
    folder: str | os.PathLike[str],
    *,
    measures: Sequence[str] | None = None,
    reference: pd.DataFrame | None = None,
    min_cell: int = 5,
    include_notes: bool = False,
    pseudonyms: Mapping[str, str] | None = None,
    on_progress: Callable[[int, int], None] | None = None,
) -> AnalysisResult:
    """Read a study folder and run its protocol's analysis plan.

    ``on_progress(done, total)`` counts the trials read and then the statistics as one more
    step (``total`` = trials + 1), for a long command's progress.

    The plan uses the trials :meth:`labkit.record.tables.StudyData.trial_selection` selects
    (complete, not practice, the last attempt, of active participants); the context counts
    the others by reason. The per-trial measures are recomputed from the MCAP samples
    (:func:`labkit.record.measures.trial_metrics`, nominal period = 1 / the protocol's control
    rate); a recorded ``distractor_score`` metric stands in for trials without distractor
    frames. :attr:`AnalysisResult.context` carries what the report needs besides the tables:
    study name, protocol id and sha256, whether the data are simulated, excluded
    participants, the trial selection, notes (shown only with ``include_notes``), the
    demographics summary (aggregate, no cell below ``min_cell``; see
    :func:`demographics_summary`), provenance and ``reference`` (published values to show
    beside Fig. 5, or ``None``). With ``pseudonyms`` (code → pseudonym for every participant,
    :func:`labkit.record.pseudonyms.study_pseudonyms`: those of the anonymised export) no
    participant code appears anywhere in the result, the notes' text included.
    """
    from analysis.instruments import as_measures, instrument_reliability, score_units
    from labkit.record.measures import MEASURES, plugin_measures, trial_metrics
    from labkit.record.tables import read_samples, read_study

    study = read_study(folder)
    if pseudonyms is not None:
        study = study.with_pseudonyms(pseudonyms)
    protocol = study.protocol
    selection = study.trial_selection()
    trials = study.analysed_trials()
    if trials.empty:
        raise AnalysisInputError(f"{folder}: no complete trials of active participants to analyze")
    steps = len(trials) + 1

    def trials_read(done: int, _total: int) -> None:
        if on_progress is not None:
            on_progress(done, steps)

    samples = read_samples(study, trials, robot_state=False, on_progress=trials_read)
    trials = trials.assign(end_s=trials["trial"].map(samples.end_s))
    per_trial = trial_metrics(
        trials,
        samples.ticks,
        input_deadband=protocol.autonomy.input_deadband,
        prompts=samples.prompts,
        nominal_period_s=1.0 / protocol.control_rate_hz,
        distractor_measure=protocol.analysis.distractor_measure,
        extra=plugin_measures(protocol.analysis.measures),
    )
    plan = protocol.analysis
    labels = dict(plan.measure_labels)
    # the standard instruments' scores (questionnaire.instruments): measures of the plan too,
    # one value per participant x condition, analysed (and given the factors) as the rest
    instruments = protocol.questionnaire.instruments
    scores = study.analysed_instrument_scores()
    score_names = [s.name for inst in instruments for s in inst.scores]
    score_names = [n for n in score_names if n in set(scores.get("score", ()))]
    score_rows = as_measures(scores) if score_names else None
    within, between = design_factors(protocol)
    factors = factor_levels(protocol)
    if not is_one_factor(within, between):
        if between is not None and between not in per_trial and between not in trials:
            raise AnalysisInputError(
                f"{folder}: the analysed trials have no column {between!r} (the "
                f"participants' between-factor level); record the study with a labkit "
                f"whose ledger keeps it"
            )
        # each participant's between-factor level, from whichever frame carries it
        source = per_trial if between in per_trial else trials
        groups = (
            source[["participant", between]].drop_duplicates("participant") if between else None
        )

        def with_design(frame: pd.DataFrame) -> pd.DataFrame:
            frame = add_within_columns(frame, protocol)
            if groups is not None and between not in frame:
                frame = frame.merge(groups, on="participant", how="left")
            return frame

        per_trial = with_design(per_trial)
        score_rows = with_design(score_rows) if score_rows is not None else None
    if score_rows is not None:
        per_trial = pd.concat([per_trial, score_rows], ignore_index=True)
    # the answers of the participants the plan keeps (never an excluded one's)
    questionnaire = study.analysed_questionnaire()
    if reference is None and plan.published_likert:
        # the protocol's published questionnaire summary, shown beside Fig. 5 (labelled so)
        reference = published_reference(plan.published_likert)
    trial_measures = list(measures or plan.measures)
    result = analyze(
        per_trial,
        order=list(protocol.condition_ids),
        measures=[*trial_measures, *score_names],
        statistic=plan.aggregate_statistic,
        posthoc_test=plan.posthoc_test,
        correction=plan.correction,
        significance=plan.significance,
        questionnaire=questionnaire if len(questionnaire) else None,
        reliability_min=plan.reliability_min,
        within=within,
        between=between,
        factor_orders={f.id: f.levels for f in factors.values()},
    )
    result.plan["aggregation"] = (
        f"{plan.aggregate_statistic} over {plan.aggregate_over} "
        f"(each participant's trials of a condition)"
    )
    result.plan["trials"] = TRIALS_USED
    if plan.hypotheses and not result.factorial:
        result.hypotheses = hypothesis_table(result, plan)
        result.plan["hypotheses"] = [h.text + f" ({h.measure})" for h in plan.hypotheses]
        result.plan["hypotheses_correction"] = plan.family_correction
    left_out = selection[selection["left_out"] != ""]
    counts = (
        left_out.groupby("left_out")
        .size()
        .rename("trials")
        .reset_index()
        .rename(columns={"left_out": "reason"})
        .sort_values("trials", ascending=False)
        .reset_index(drop=True)
    )
    demographics = study.demographics
    if len(demographics):
        demographics = demographics[demographics["participant"].isin(trials["participant"])]
    result.context = {
        "study": study.name,
        "folder": str(folder),
        "simulated": study.simulated,
        "statistic": plan.aggregate_statistic,
        "protocol_id": protocol.id,
        "protocol_name": protocol.name,
        "protocol_sha256": study.protocol_sha256,
        "condition_names": {c.id: c.name for c in protocol.conditions},
        "factors": factors,
        "scales": [s.id for s in protocol.questionnaire.scales],
        "scale_max": protocol.questionnaire.points,
        "participants": sorted(trials["participant"].unique().tolist()),
        "tasks": list(protocol.task_ids),
        "excluded": study.excluded(),
        "notes": study.notes,
        "include_notes": include_notes,
        "demographics": demographics_summary(demographics, min_cell=min_cell),
        "min_cell": min_cell,
        "provenance": study.provenance,
        "trials_analysed": len(trials),
        "practice_trials": int((selection["left_out"] == "practice").sum()),
        "degraded_analysed": int(trials["degraded"].fillna(False).astype(bool).sum())
        if "degraded" in trials
        else 0,
        "degraded_rule": plan.degraded_trials,
        "trial_selection": counts,
        "reference": reference,
        "measure_labels": {
            # a plugin measure's and an instrument score's own axis label, unless the plan's
            **{m.name: m.label for m in plugin_measures(trial_measures)},
            **{s.name: s.label for inst in instruments for s in inst.scores},
            **labels,
        },
        "units": {
            **{m: MEASURES[m].unit if m in MEASURES else "" for m in result.measures},
            **{m.name: m.unit for m in plugin_measures(trial_measures)},
            **{m: u for m, u in score_units(instruments).items() if m in score_names},
        },
        "sensitivity": sensitivity(
            per_trial, order=list(protocol.condition_ids), measures=trial_measures
        ),
        "instrument_reliability": instrument_reliability(
            study.instrument_answers[
                study.instrument_answers["participant"].isin(trials["participant"])
            ],
            instruments,
            order=list(protocol.condition_ids),
            minimum=plan.reliability_min,
        )
        if instruments
        else None,
        "instruments": [{"id": i.id, "name": i.name, "citation": i.citation} for i in instruments],
    }
    if on_progress is not None:
        on_progress(steps, steps)
    return result


def published_reference(rows: Mapping[str, Mapping[str, tuple[float, float]]]) -> pd.DataFrame:
    """``{scale: {condition: (mean, sd)}}`` → the ``reference`` table of the subjective figure."""
    return pd.DataFrame(
        [
            {"scale": s, "condition": c, "mean": m, "sd": sd}
            for s, per in rows.items()
            for c, (m, sd) in per.items()
        ]
    )

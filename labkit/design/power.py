"""Power of a protocol's planned contrasts: each simulated study through the analysis plan.

A replicate's first ``n`` participants (enrolment indices ``0 … n−1``, so their orders are the
first ``n`` rows of the protocol's counterbalancing, exactly as in a study of ``n``) are
analysed by the protocol's own plan, :func:`analysis.pipeline.analyze`: aggregation over each
participant's trials of a condition, the one-way repeated-measures ANOVA, the post-hoc tests
with the plan's correction, and the questionnaire's scale scores through the same tests.

A *contrast* is the omnibus test (``omnibus``) or one post-hoc pair of a measure (a plan
measure, or a questionnaire scale as ``scale:<id>``). A pair is named ``X-Y`` with ``X`` the
later condition in protocol order (``ar_haptic-gui``); its effect is X − Y. Significance:

* ``omnibus`` — the Greenhouse-Geisser corrected p of the ANOVA (the plan's sphericity
  correction; 1 when there are two conditions) below the plan's α; its effect size is the
  partial η²;
* a pair — its p after the plan's correction over the measure's pairs (Holm in mullen2021)
  below α; its effect size is Hedges' g of X vs Y.

Power at ``n`` is the fraction :math:`\\hat p = k/R` of the ``R`` replicates with a significant
contrast, with the Wilson score interval (:func:`wilson_interval`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from labkit.protocol.model import Protocol
from labkit.record.measures import DISTRACTOR_MEASURES, RECORDED_DISTRACTOR_SCORE

__all__ = ["analyze_replicate", "power_table", "study_tables", "wilson_interval"]

#: Columns of ``power.csv``.
POWER_COLUMNS = ["contrast", "measure", "n", "power", "power_lo", "power_hi"]


def wilson_interval(
    successes: int, trials: int, *, z: float = 1.959963984540054
) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (95 % by default).

    Parameters
    ----------
    successes, trials : int
        ``k`` significant replicates of ``R``.
    z : float
        The normal quantile (1.96 for 95 %).

    Returns
    -------
    (float, float)
        Lower and upper bound, in [0, 1].

    Notes
    -----
    With :math:`\\hat p = k/R`,

    .. math::
        \\frac{\\hat p + \\frac{z^2}{2R} \\pm z\\sqrt{\\frac{\\hat p(1-\\hat p)}{R}
        + \\frac{z^2}{4R^2}}}{1 + \\frac{z^2}{R}}

    It stays inside [0, 1] and keeps its coverage near 0 and 1, where the Wald interval
    collapses to a point.

    References
    ----------
    .. [1] Wilson, E. B. (1927). Probable inference, the law of succession, and statistical
       inference. JASA, 22(158), 209-212.

    Examples
    --------
    R: ``binom::binom.wilson(8, 10)`` gives 0.4901625, 0.9433178.

    >>> [round(x, 7) for x in wilson_interval(8, 10)]
    [0.4901625, 0.9433178]
    >>> wilson_interval(0, 20)[0], wilson_interval(20, 20)[1]
    (0.0, 1.0)
    """
    if trials <= 0:
        return math.nan, math.nan
    p = successes / trials
    z2 = z * z
    centre = p + z2 / (2 * trials)
    half = z * math.sqrt(p * (1 - p) / trials + z2 / (4 * trials * trials))
    denominator = 1 + z2 / trials
    # At k = 0 and k = R the bound is exactly 0 or 1 (rounding would leave it a hair inside).
    lo = 0.0 if successes == 0 else max(0.0, (centre - half) / denominator)
    hi = 1.0 if successes == trials else min(1.0, (centre + half) / denominator)
    return lo, hi


def study_tables(
    records: Sequence[Mapping[str, Any]], protocol: Protocol, measures: Sequence[str]
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The long tables :func:`analysis.pipeline.analyze` takes, from participant records.

    Returns
    -------
    (DataFrame, DataFrame)
        ``participant, condition, task, trial, measure, value`` (non-practice trials) and
        ``participant, condition, scale, item, reverse, raw`` (the answers).
    """
    items = {i.id: i for i in protocol.questionnaire.items}
    trial_rows, answer_rows = [], []
    for record in records:
        code = record["code"]
        for trial in record["trials"]:
            if trial["practice"]:
                continue
            for measure in measures:
                # the trial loop's records keep the game's score under its recorded name
                recorded = RECORDED_DISTRACTOR_SCORE if measure in DISTRACTOR_MEASURES else measure
                value = trial.get(recorded)
                trial_rows.append(
                    (
                        code,
                        trial["condition"],
                        trial["task"],
                        trial["position"],
                        measure,
                        math.nan if value is None else float(value),
                    )
                )
        for condition, answers in record["answers"].items():
            for item_id, raw in answers.items():
                item = items[item_id]
                answer_rows.append((code, condition, item.scale, item_id, item.reverse, raw))
    trials = pd.DataFrame(
        trial_rows, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )
    answers = pd.DataFrame(
        answer_rows, columns=["participant", "condition", "scale", "item", "reverse", "raw"]
    )
    return trials, answers


def _pair_rows(measure: str, table: pd.DataFrame | None, alpha: float) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    if table is None:
        return rows
    for pair in table.itertuples(index=False):
        # A precedes B in protocol order; the contrast names the later condition first.
        rows.append(
            {
                "measure": measure,
                "contrast": f"{pair.B}-{pair.A}",
                "p": float(pair.p_corr),
                "effect": -float(pair.hedges),
                "significant": bool(pair.p_corr < alpha),
            }
        )
    return rows


def analyze_replicate(
    records: Sequence[Mapping[str, Any]], protocol: Protocol, n: int
) -> list[dict[str, Any]]:
    """Every planned contrast of the study made of the first ``n`` participants of a replicate.

    Returns
    -------
    list of dict
        ``measure, contrast, p, effect, significant`` per contrast (see the module docstring).
    """
    from analysis.pipeline import analyze

    plan = protocol.analysis
    chosen = sorted((r for r in records if r["index"] < n), key=lambda r: r["index"])
    trials, answers = study_tables(chosen, protocol, plan.measures)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pingouin's and numpy's notes on degenerate cells
        result = analyze(
            trials,
            order=list(protocol.condition_ids),
            measures=list(plan.measures),
            statistic=plan.aggregate_statistic,
            posthoc_test=plan.posthoc_test,
            correction=plan.correction,
            significance=plan.significance,
            questionnaire=answers if len(answers) else None,
            reliability_min=plan.reliability_min,
        )
    alpha = plan.significance
    rows: list[dict[str, Any]] = []
    for anova, pairs, prefix in (
        (result.anova, result.posthoc, ""),
        (result.scale_anova, result.scale_posthoc, "scale:"),
    ):
        key = "measure" if prefix == "" else "scale"
        tested = set()
        for row in anova.to_dict("records") if len(anova) else []:
            name = f"{prefix}{row[key]}"
            tested.add(row[key])
            p = float(row["p_gg"]) if np.isfinite(row["p_gg"]) else math.nan
            rows.append(
                {
                    "measure": name,
                    "contrast": "omnibus",
                    "p": p,
                    "effect": float(row["np2"]),
                    "significant": bool(p < alpha),
                }
            )
        for name, table in pairs.items():
            rows.extend(_pair_rows(f"{prefix}{name}", table, alpha))
    return rows


def power_table(analyses: Iterable[Mapping[str, Any]]) -> pd.DataFrame:
    """``power.csv``: per contrast, measure and ``n``, the power and its Wilson interval.

    ``analyses`` are records ``{"replicate", "n", "contrasts": [...]}`` (one per replicate
    and ``n``, each with :func:`analyze_replicate`'s rows). A contrast that could not be
    tested in a replicate (too few participants) counts as not significant there.
    """
    rows = []
    for analysis_ in analyses:
        for c in analysis_["contrasts"]:
            rows.append(
                (
                    c["contrast"],
                    c["measure"],
                    int(analysis_["n"]),
                    int(analysis_["replicate"]),
                    bool(c["significant"]),
                )
            )
    frame = pd.DataFrame(rows, columns=["contrast", "measure", "n", "replicate", "significant"])
    if frame.empty:
        return pd.DataFrame(columns=POWER_COLUMNS)
    replicates = frame.groupby("n")["replicate"].nunique()
    out = []
    for (contrast, measure, n), group in frame.groupby(["contrast", "measure", "n"], sort=False):
        total = int(replicates[n])
        k = int(group["significant"].sum())
        lo, hi = wilson_interval(k, total)
        out.append(
            {
                "contrast": contrast,
                "measure": measure,
                "n": n,
                "power": k / total,
                "power_lo": lo,
                "power_hi": hi,
            }
        )
    table = pd.DataFrame(out, columns=POWER_COLUMNS)
    order = {c: i for i, c in enumerate(dict.fromkeys(table["measure"]))}
    table["_m"] = table["measure"].map(order)
    table["_c"] = table["contrast"].ne("omnibus")
    table = table.sort_values(["_m", "_c", "contrast", "n"], kind="stable")
    return table.drop(columns=["_m", "_c"]).reset_index(drop=True)

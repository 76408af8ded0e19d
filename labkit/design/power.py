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
contrast, with the Wilson score interval (:func:`wilson_interval`). For the omnibus and the pairs
that counts a significant result in either direction (``kind`` ``two-sided``).

A *hypothesis* of the plan (``analysis.hypotheses``: ``ar_haptic < gui`` on a measure) is a
contrast of its own (``kind`` ``hypothesis``, named by its text), counted only in its direction
(:func:`hypothesis_rows`). With :math:`d_i = x_{i,B} - x_{i,A}` the per-participant difference of
the condition means for ``A < B`` (positive when the hypothesis holds), its effect is the
within-subject standardised mean difference that drives a paired test's power,

.. math:: d_z = \\bar d / s_d,

its p the plan's paired test (two-sided), corrected over the plan's whole family of hypotheses
(``family_correction``); it is *supported* when that p is below α with :math:`\\bar d > 0` (and,
with ``gate_by_omnibus``, the measure's omnibus p below α too), and *significant the wrong way*
when p is below α with :math:`\\bar d < 0`. Its power is the rate of support, beside the
wrong-sign rate (``wrong_sign``). Two-sided p below α with the right sign is a one-sided test at
α/2: the directional power reported is conservative by that much.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from labkit.protocol.model import AnalysisPlan, Protocol
from labkit.record.measures import DISTRACTOR_MEASURES, RECORDED_DISTRACTOR_SCORE

if TYPE_CHECKING:
    from analysis.pipeline import AnalysisResult

__all__ = [
    "analyze_replicate",
    "analyze_study",
    "dropped_scales_table",
    "hypothesis_rows",
    "power_table",
    "study_tables",
    "wilson_interval",
]

#: Columns of ``power.csv``.
POWER_COLUMNS = ["kind", "contrast", "measure", "n", "power", "power_lo", "power_hi", "wrong_sign"]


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
                "kind": "two-sided",
                "measure": measure,
                "contrast": f"{pair.B}-{pair.A}",
                "p": float(pair.p_corr),
                "effect": -float(pair.hedges),
                "significant": bool(pair.p_corr < alpha),
            }
        )
    return rows


def hypothesis_rows(
    result: AnalysisResult, plan: AnalysisPlan, omnibus_p: Mapping[str, float]
) -> list[dict[str, Any]]:
    """Each hypothesis of ``plan`` tested in one analysed study (see the module docstring).

    Returns
    -------
    list of dict
        ``kind`` ("hypothesis"), ``measure``, ``contrast`` (the hypothesis's text), ``p``
        (corrected over the family), ``effect`` (:math:`d_z`), ``significant`` (supported:
        p < α in the stated direction, gated by the omnibus when the plan says so) and
        ``wrong_sign`` (p < α the other way).
    """
    from analysis.hypotheses import hypothesis_table

    table = hypothesis_table(result, plan, omnibus_p)
    return [
        {
            "kind": "hypothesis",
            "measure": row.measure,
            "contrast": row.hypothesis,
            "p": 1.0 if row.verdict == "not testable" else float(row.p),
            "effect": float(row.d_z),
            "significant": row.verdict == "supported",
            "wrong_sign": row.verdict == "against",
        }
        for row in table.itertuples(index=False)
    ]


def analyze_replicate(
    records: Sequence[Mapping[str, Any]], protocol: Protocol, n: int
) -> list[dict[str, Any]]:
    """Every planned contrast of the study made of the first ``n`` participants of a replicate.

    Returns
    -------
    list of dict
        ``kind, measure, contrast, p, effect, significant`` per contrast, the plan's
        hypotheses first, with ``wrong_sign`` too (see the module docstring).
    """
    return analyze_study(records, protocol, n)[0]


def analyze_study(
    records: Sequence[Mapping[str, Any]], protocol: Protocol, n: int
) -> tuple[list[dict[str, Any]], dict[str, float]]:
    """:func:`analyze_replicate`'s contrasts, and the scales the plan did not analyse.

    A questionnaire scale whose between-person α is below the plan's ``reliability_min`` is
    not analysed (:func:`analysis.pipeline.unreliable_scales`): it has no contrasts here, and
    the second item maps it to its α, for the report to say so.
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
    omnibus_p: dict[str, float] = {}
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
            omnibus_p[name] = p
            rows.append(
                {
                    "kind": "two-sided",
                    "measure": name,
                    "contrast": "omnibus",
                    "p": p,
                    "effect": float(row["np2"]),
                    "significant": bool(p < alpha),
                }
            )
        for name, table in pairs.items():
            rows.extend(_pair_rows(f"{prefix}{name}", table, alpha))
    return hypothesis_rows(result, plan, omnibus_p) + rows, dict(result.dropped_scales)


def dropped_scales_table(analyses: Iterable[Mapping[str, Any]]) -> pd.DataFrame:
    """Per scale and ``n``: the share of replicates in which it was not analysed, and its α.

    Columns ``scale, n, dropped, replicates, mean_alpha`` (the mean between-person α of the
    replicates that dropped it); empty when no replicate dropped a scale.
    """
    columns = ["scale", "n", "dropped", "replicates", "mean_alpha"]
    listed = list(analyses)
    per_n: dict[int, int] = {}
    for a in listed:
        per_n[int(a["n"])] = per_n.get(int(a["n"]), 0) + 1
    rows = [
        (scale, int(a["n"]), float(alpha))
        for a in listed
        for scale, alpha in (a.get("dropped_scales") or {}).items()
    ]
    if not rows:
        return pd.DataFrame(columns=columns)
    frame = pd.DataFrame(rows, columns=["scale", "n", "alpha"])
    out = frame.groupby(["scale", "n"], sort=True).agg(
        count=("alpha", "size"), mean_alpha=("alpha", "mean")
    )
    out = out.reset_index()
    out["replicates"] = out["n"].map(per_n)
    out["dropped"] = out["count"] / out["replicates"]
    return out[columns]


def power_table(analyses: Iterable[Mapping[str, Any]]) -> pd.DataFrame:
    """``power.csv``: per contrast, measure and ``n``, the power and its Wilson interval.

    ``analyses`` are records ``{"replicate", "n", "contrasts": [...]}`` (one per replicate
    and ``n``, each with :func:`analyze_replicate`'s rows). A contrast that could not be
    tested in a replicate (too few participants) counts as not significant there. A
    hypothesis's ``wrong_sign`` is the fraction of replicates significant against its
    direction (empty for two-sided contrasts, whose power already counts either sign). The
    hypotheses come first, then each measure's omnibus and pairs.
    """
    rows = []
    for analysis_ in analyses:
        for c in analysis_["contrasts"]:
            kind = c.get("kind", "two-sided")  # analyses.jsonl of an older run has none
            rows.append(
                (
                    kind,
                    c["contrast"],
                    c["measure"],
                    int(analysis_["n"]),
                    int(analysis_["replicate"]),
                    bool(c["significant"]),
                    bool(c.get("wrong_sign", False)),
                )
            )
    frame = pd.DataFrame(
        rows,
        columns=["kind", "contrast", "measure", "n", "replicate", "significant", "wrong_sign"],
    )
    if frame.empty:
        return pd.DataFrame(columns=POWER_COLUMNS)
    replicates = frame.groupby("n")["replicate"].nunique()
    out = []
    groups = frame.groupby(["kind", "contrast", "measure", "n"], sort=False)
    for (kind, contrast, measure, n), group in groups:
        total = int(replicates[n])
        k = int(group["significant"].sum())
        lo, hi = wilson_interval(k, total)
        wrong = int(group["wrong_sign"].sum()) / total if kind == "hypothesis" else math.nan
        out.append(
            {
                "kind": kind,
                "contrast": contrast,
                "measure": measure,
                "n": n,
                "power": k / total,
                "power_lo": lo,
                "power_hi": hi,
                "wrong_sign": wrong,
            }
        )
    table = pd.DataFrame(out, columns=POWER_COLUMNS)
    order = {c: i for i, c in enumerate(dict.fromkeys(table["measure"]))}
    table["_h"] = table["kind"].ne("hypothesis")
    table["_m"] = table["measure"].map(order)
    table["_c"] = table["contrast"].ne("omnibus")
    table = table.sort_values(["_h", "_m", "_c", "contrast", "n"], kind="stable")
    return table.drop(columns=["_h", "_m", "_c"]).reset_index(drop=True)

"""The analysis plan's directional hypotheses, tested in one analysed study.

A hypothesis ``A < B`` on a measure (a protocol's ``analysis.hypotheses``, e.g.
``ar_haptic < gui`` on interaction time) predicts the measure is lower in condition A than in
B. With :math:`d_i = x_{i,B} - x_{i,A}` the difference of participant *i*'s condition means
(positive when the hypothesis holds for *i*), its effect is the within-subject standardised
mean difference that drives a paired test's power,

.. math:: d_z = \\bar d / s_d ,

and its p is the plan's paired test (``posthoc_test``: the one-sample t test of the
:math:`d_i`, or Wilcoxon's signed-rank test; two-sided), corrected over the plan's whole family
of hypotheses (``family_correction``: Holm, Bonferroni or none). The verdict:

* ``supported`` — corrected p below α with :math:`\\bar d > 0` (and, with ``gate_by_omnibus``,
  the measure's omnibus p below α too);
* ``against`` — corrected p below α with :math:`\\bar d < 0`: significant the wrong way;
* ``direction only`` / ``opposite, n.s.`` — not significant, with the stated sign or the other;
* ``not testable`` — fewer than two participants with both conditions, or no variation.

Two-sided p below α with the right sign is a one-sided test at α/2, so "supported" is
conservative by that much. :mod:`labkit.design.power` counts the same verdicts over simulated
studies (power = the rate of ``supported``, beside the rate of ``against``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

if TYPE_CHECKING:
    from analysis.pipeline import AnalysisResult

__all__ = [
    "HYPOTHESIS_COLUMNS",
    "family_adjusted",
    "hypotheses_summary",
    "hypothesis_table",
    "omnibus_p",
    "paired_p",
    "paired_values",
]

#: Columns of :func:`hypothesis_table`.
HYPOTHESIS_COLUMNS = [
    "measure",
    "hypothesis",
    "n",
    "mean_lower",
    "mean_higher",
    "mean_difference",
    "d_z",
    "p",
    "verdict",
]


def paired_values(result: AnalysisResult, measure: str) -> pd.DataFrame:
    """Participant × condition values of a plan measure or a ``scale:<id>`` score."""
    if measure.startswith("scale:"):
        scores = result.scale_scores
        if scores.empty:
            return pd.DataFrame()
        part = scores[scores["scale"] == measure.removeprefix("scale:")]
        return part.pivot_table(index="participant", columns="condition", values="score")
    agg = result.aggregated
    part = agg[agg["measure"].astype(str) == measure]
    return part.pivot_table(index="participant", columns="condition", values="value")


def paired_p(differences: np.ndarray, test: str) -> float:
    """The two-sided p of the plan's paired test on ``differences`` (NaN when untestable)."""
    from scipy import stats

    if len(differences) < 2 or not np.any(differences):
        return math.nan
    if test == "wilcoxon":
        return float(stats.wilcoxon(differences).pvalue)
    if np.ptp(differences) == 0:  # every participant moved by the same non-zero amount
        return 0.0
    return float(stats.ttest_1samp(differences, 0.0).pvalue)


def family_adjusted(p_values: Sequence[float], method: str) -> list[float]:
    """``p_values`` corrected as one family: Holm's step-down, Bonferroni, or none.

    An untestable hypothesis (NaN) counts in the family's size as p = 1. Holm, with the m
    p values sorted :math:`p_{(1)} \\le … \\le p_{(m)}`:
    :math:`\\tilde p_{(i)} = \\max_{j \\le i} \\min(1, (m - j + 1)\\, p_{(j)})`.

    >>> family_adjusted([0.01, 0.04, 0.03], "holm")
    [0.03, 0.06, 0.06]
    """
    ps = [1.0 if not np.isfinite(p) else float(p) for p in p_values]
    m = len(ps)
    if method == "none" or m == 0:
        return ps
    if method == "bonferroni":
        return [min(1.0, p * m) for p in ps]
    adjusted = [0.0] * m
    running = 0.0
    for rank, i in enumerate(sorted(range(m), key=lambda k: ps[k])):
        running = max(running, min(1.0, (m - rank) * ps[i]))
        adjusted[i] = running
    return [round(p, 15) for p in adjusted]


def omnibus_p(result: AnalysisResult) -> dict[str, float]:
    """Each measure's (and ``scale:<id>``'s) omnibus p: the ANOVA's Greenhouse–Geisser
    corrected p (NaN where it could not be computed)."""
    out: dict[str, float] = {}
    for anova, key, prefix in (
        (result.anova, "measure", ""),
        (result.scale_anova, "scale", "scale:"),
    ):
        for row in anova.to_dict("records") if len(anova) else []:
            p = row["p_gg"]
            out[f"{prefix}{row[key]}"] = float(p) if np.isfinite(p) else math.nan
    return out


def _verdict(p: float, mean: float, gate: bool, alpha: float) -> str:
    if not np.isfinite(mean) or not np.isfinite(p):
        return "not testable"
    if p < alpha and mean > 0 and gate:
        return "supported"
    if p < alpha and mean < 0:
        return "against"
    return "direction only" if mean > 0 else "opposite, n.s."


def hypothesis_table(
    result: AnalysisResult, plan: Any, omnibus: Mapping[str, float] | None = None
) -> pd.DataFrame:
    """Each of ``plan.hypotheses`` tested in ``result`` (see the module docstring).

    Parameters
    ----------
    result : AnalysisResult
        One analysed study.
    plan : labkit.protocol.model.AnalysisPlan
        Its ``hypotheses`` (``measure, lower, higher, text``), ``posthoc_test``,
        ``family_correction``, ``significance`` and ``gate_by_omnibus``.
    omnibus : mapping, optional
        Measure → omnibus p, for the gate (default: :func:`omnibus_p` of ``result``).

    Returns
    -------
    DataFrame
        :data:`HYPOTHESIS_COLUMNS`, one row per hypothesis in the plan's order: ``n``
        participants with both conditions, the two condition means, :math:`\\bar d`,
        :math:`d_z`, the family-corrected ``p`` and the ``verdict``.
    """
    if omnibus is None:
        omnibus = omnibus_p(result)
    tested: list[tuple[Any, float, list[float]]] = []  # hypothesis, raw p, row values
    for h in plan.hypotheses:
        values = paired_values(result, h.measure)
        d = np.zeros(0)
        low = high = math.nan
        if h.lower in values and h.higher in values:
            pairs = values[[h.lower, h.higher]].dropna()
            d = (pairs[h.higher] - pairs[h.lower]).to_numpy(dtype=float)
            if len(pairs):
                low, high = float(pairs[h.lower].mean()), float(pairs[h.higher].mean())
        mean = float(d.mean()) if len(d) else math.nan
        sd = float(d.std(ddof=1)) if len(d) > 1 else math.nan
        d_z = mean / sd if sd > 0 else math.nan
        tested.append((h, paired_p(d, plan.posthoc_test), [len(d), low, high, mean, d_z]))
    adjusted = family_adjusted([p for _, p, _ in tested], plan.family_correction)
    alpha = plan.significance
    rows = []
    for (h, raw, (n, low, high, mean, d_z)), p in zip(tested, adjusted, strict=True):
        gate = omnibus.get(h.measure, math.nan) < alpha if plan.gate_by_omnibus else True
        p_shown = p if np.isfinite(raw) else math.nan
        rows.append(
            [
                h.measure,
                h.text,
                n,
                low,
                high,
                mean,
                d_z,
                p_shown,
                _verdict(p_shown, mean, gate, alpha),
            ]
        )
    return pd.DataFrame(rows, columns=HYPOTHESIS_COLUMNS)


def hypotheses_summary(table: pd.DataFrame) -> str | None:
    """One sentence on :func:`hypothesis_table`'s verdicts (None for a plan with none).

    >>> t = pd.DataFrame({"verdict": ["supported", "direction only", "against"]})
    >>> hypotheses_summary(t)
    "The plan's 3 hypotheses: 1 supported, 2 in the stated direction, 1 significant the other way."
    """
    if not len(table):
        return None
    verdicts = table["verdict"]
    direction = int(verdicts.isin(["supported", "direction only"]).sum())
    noun = "hypothesis" if len(table) == 1 else "hypotheses"
    text = (
        f"The plan's {len(table)} {noun}: {int((verdicts == 'supported').sum())} supported, "
        f"{direction} in the stated direction, "
        f"{int((verdicts == 'against').sum())} significant the other way"
    )
    untestable = int((verdicts == "not testable").sum())
    if not untestable:
        return text + "."
    return text + (
        f", {untestable} not testable (a test needs 2 or more participants with both "
        "conditions, whose differences are not all zero)."
    )

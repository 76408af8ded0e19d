"""Check a paper's quoted post-hoc results against a re-analysis of its raw data.

A :class:`Claim` is one sentence of a results section: "A had lower interaction time than B
(p < .01)" or "no difference between A and B (p = .55)". :func:`check_claims` recomputes each
claim's pairwise test under every analysis choice of :func:`analysis.pipeline.sensitivity`
(aggregation level × correction) and says, for each, whether the claim holds.
:data:`MULLEN2021_CLAIMS` are the objective-measure claims of Mullen et al. (RA-L 2021, §V).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import pandas as pd

from analysis.pipeline import sensitivity
from labkit.errors import AnalysisInputError

__all__ = [
    "INTERACTION_TIME_DEFINITIONS",
    "MULLEN2021_CLAIMS",
    "Claim",
    "check_claims",
    "directional_claims_holding",
    "mullen2021_claims",
]


@dataclass(frozen=True)
class Claim:
    """One quoted pairwise result.

    Attributes
    ----------
    measure : str
        Measure of the long per-trial table.
    a, b : str
        The two conditions.
    relation : {"lower", "higher", "no_difference"}
        What the paper says about A relative to B.
    p : float
        The quoted p-value: an upper bound for "lower"/"higher" (``p < p``), the exact quoted
        value for "no_difference" (``p = p``).
    text : str
        The paper's words.
    """

    measure: str
    a: str
    b: str
    relation: str
    p: float
    text: str = ""


def _mullen(measure: str, a: str, b: str, relation: str, p: float, text: str) -> Claim:
    return Claim(measure, a, b, relation, p, text)


#: The two definitions of interaction time (and so of teaching efficiency, which divides by
#: it) that the claims can be checked with: name → (interaction time, teaching efficiency).
INTERACTION_TIME_DEFINITIONS: dict[str, tuple[str, str]] = {
    "authors' (0.1 s per sample)": ("interaction_time_nominal_s", "teaching_efficiency_nominal"),
    "labkit's (measured sample durations)": ("interaction_time_s", "teaching_efficiency"),
}
#: The original study's distractor score (points/s), the claims' third measure.
_DS = "distractor_points_per_s"


def mullen2021_claims(definition: str = "authors' (0.1 s per sample)") -> tuple[Claim, ...]:
    """The objective claims of Mullen et al. 2021 (§V "Results -- Objective" and Fig. 4's
    caption), with interaction time and teaching efficiency by ``definition``, a key of
    :data:`INTERACTION_TIME_DEFINITIONS`.

    Examples
    --------
    >>> claims = mullen2021_claims("labkit's (measured sample durations)")
    >>> len(claims), sorted({c.measure for c in claims})
    (13, ['distractor_points_per_s', 'interaction_time_s', 'teaching_efficiency'])
    """
    if definition not in INTERACTION_TIME_DEFINITIONS:
        raise AnalysisInputError(
            f"no definition of interaction time {definition!r}; "
            f"expected one of {list(INTERACTION_TIME_DEFINITIONS)}"
        )
    it, te = INTERACTION_TIME_DEFINITIONS[definition]
    return (
        _mullen(it, "ar", "gui", "no_difference", 0.55, "no difference AR vs GUI (p=.55)"),
        _mullen(it, "ar", "haptic", "no_difference", 0.93, "no difference AR vs Haptic (p=.93)"),
        _mullen(
            _DS,
            "ar_haptic",
            "haptic",
            "no_difference",
            0.65,
            "no difference in distractor score AR+Haptic vs Haptic (p=0.65)",
        ),
        *(
            _mullen(
                it,
                "ar_haptic",
                other,
                "lower",
                0.01,
                f"AR+Haptic lower interaction time than {other} (p<.01)",
            )
            for other in ("gui", "haptic", "ar")
        ),
        *(
            _mullen(
                te,
                "ar_haptic",
                other,
                "higher",
                0.01,
                f"AR+Haptic higher teaching efficiency than {other} (p<.01)",
            )
            for other in ("gui", "haptic", "ar")
        ),
        *(
            _mullen(_DS, a, b, "higher", 0.01, f"{a} higher distractor score than {b} (p<.01)")
            for a in ("haptic", "ar_haptic")
            for b in ("gui", "ar")
        ),
    )


#: The claims with the authors' definition of interaction time (0.1 s per sample).
MULLEN2021_CLAIMS: tuple[Claim, ...] = mullen2021_claims()


def check_claims(
    trial_measures: pd.DataFrame,
    claims: Sequence[Claim],
    *,
    order: Sequence[str],
    corrections: Sequence[str] = ("none", "holm", "bonferroni"),
) -> pd.DataFrame:
    """Recompute every claim under each aggregation level and correction.

    Returns
    -------
    DataFrame
        One row per claim × aggregation × correction: ``claim, measure, A, B, relation,
        quoted_p, aggregation, correction, mean_diff`` (A − B, in the measure's unit),
        ``direction_ok`` (the sign the claim states; always true for "no_difference"),
        ``p`` (paired t-test, corrected over the pairs of the measure) and ``holds``:
        for "lower"/"higher", the direction is right and ``p < quoted_p``; for
        "no_difference", ``p >= 0.05``.
    """
    measures = sorted({c.measure for c in claims})
    missing = sorted(set(measures) - set(trial_measures["measure"]))
    if missing:
        raise AnalysisInputError(f"claims need measures {missing}, absent from the data")
    table = sensitivity(trial_measures, order=order, measures=measures, corrections=corrections)
    rows = []
    for claim in claims:
        for test in table[(table.measure == claim.measure)].itertuples(index=False):
            if {test.A, test.B} != {claim.a, claim.b}:
                continue
            same_order = claim.a == test.A
            diff = test.mean_diff if same_order else -test.mean_diff
            direction = {"lower": diff < 0, "higher": diff > 0}.get(claim.relation, True)
            if claim.relation == "no_difference":
                holds = bool(test.p >= 0.05)
            else:
                holds = bool(direction and test.p < claim.p)
            rows.append(
                {
                    "claim": claim.text,
                    "measure": claim.measure,
                    "A": claim.a,
                    "B": claim.b,
                    "relation": claim.relation,
                    "quoted_p": claim.p,
                    "aggregation": test.aggregation,
                    "correction": test.correction,
                    "mean_diff": diff,
                    "direction_ok": bool(direction),
                    "p": test.p,
                    "holds": holds,
                }
            )
    return pd.DataFrame(rows)


def directional_claims_holding(
    trial_measures: pd.DataFrame,
    *,
    order: Sequence[str],
    corrections: Sequence[str] = ("none", "holm", "bonferroni"),
) -> pd.DataFrame:
    """How many of Mullen et al.'s 10 directional claims (p < .01 in the stated direction)
    hold under each analysis choice, by each definition of interaction time: one table, the
    definition named.

    Returns
    -------
    DataFrame
        One row per aggregation × correction (``aggregation``, ``correction``), one column per
        key of :data:`INTERACTION_TIME_DEFINITIONS`: the directional claims holding, of 10.
    """
    counts = []
    for definition in INTERACTION_TIME_DEFINITIONS:
        checks = check_claims(
            trial_measures, mullen2021_claims(definition), order=order, corrections=corrections
        )
        directional = checks[checks["relation"] != "no_difference"]
        counts.append(
            directional.groupby(["aggregation", "correction"], sort=False)["holds"]
            .sum()
            .astype(int)
            .rename(definition)
        )
    return pd.concat(counts, axis=1).reset_index()

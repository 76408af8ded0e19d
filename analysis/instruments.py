"""Standard instruments' scores in the analysis: extra measures, and their reliability.

A study whose protocol names instruments (``questionnaire.instruments``: NASA-TLX, SUS,
Godspeed or a plugin's) has one score per participant × condition for each of the
instruments' scores (:attr:`labkit.record.tables.StudyData.instrument_scores`). They are
analysed through the plan's measure path: :func:`as_measures` gives them the long shape of the
per-trial measures (one "trial" per participant × condition, so the participant's statistic
over its trials is the score itself), so each gets the descriptives, the repeated-measures
ANOVA and the post-hoc tests of a trial measure.

:func:`instrument_reliability` is Cronbach's α per condition and of the person means
(:func:`analysis.reliability.alpha_table`) of every score whose instrument reports it (SUS's
ten items, each Godspeed scale's items), computed on the published item scores. A score
without α (a single-item NASA-TLX subscale, the raw TLX: a composite of six distinct
dimensions) gets one row saying why, never a number.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from analysis.reliability import ALPHA_COLUMNS, alpha_table
from labkit.protocol.instrument import Instrument
from labkit.record.tables import check_columns

__all__ = ["as_measures", "instrument_reliability", "score_units"]


def as_measures(scores: pd.DataFrame) -> pd.DataFrame:
    """Instrument scores as rows of the per-trial measure table
    (``participant, condition, task, trial, measure, value``; ``task`` is the instrument and
    ``trial`` is empty: a score is per condition, not per trial).

    >>> scores = pd.DataFrame({"participant": ["P01"], "condition": ["gui"],
    ...     "instrument": ["sus"], "score": ["sus"], "value": [85.0], "unit": ["points"]})
    >>> as_measures(scores)[["participant", "measure", "value"]]
      participant measure  value
    0         P01     sus   85.0
    """
    check_columns(scores, ["participant", "condition", "instrument", "score", "value"])
    return pd.DataFrame(
        {
            "participant": scores["participant"],
            "condition": scores["condition"],
            "task": scores["instrument"],
            "trial": np.nan,
            "measure": scores["score"],
            "value": scores["value"].astype(float),
        }
    ).reset_index(drop=True)


def score_units(instruments: Sequence[Instrument]) -> dict[str, str]:
    """Each instrument score's unit, by score name."""
    return {score.name: score.unit for inst in instruments for score in inst.scores}


def instrument_reliability(
    answers: pd.DataFrame,
    instruments: Sequence[Instrument],
    *,
    order: Sequence[str],
    minimum: float = 0.7,
) -> pd.DataFrame:
    """Cronbach's α of each instrument score that reports one (see the module docstring).

    Parameters
    ----------
    answers : DataFrame
        :attr:`~labkit.record.tables.StudyData.instrument_answers` (``participant, condition,
        instrument, item, scored``).
    instruments : sequence of Instrument
        The protocol's instruments.
    order : sequence of str
        The condition order.
    minimum : float
        The plan's ``reliability.min``.

    Returns
    -------
    DataFrame
        ``instrument, score, condition, alpha, ci_low, ci_high, alpha_standardized, n, k,
        reliable, note``: per score with α, a row per condition and one of the person means;
        per score without, one row (``condition`` empty, ``alpha`` NaN) whose ``note`` says
        why.
    """
    check_columns(answers, ["participant", "condition", "instrument", "item", "scored"])
    frames = []
    for instrument in instruments:
        for score in instrument.scores:
            if not score.alpha:
                frames.append(
                    pd.DataFrame(
                        [
                            {
                                "score": score.name,
                                "condition": "",
                                "alpha": np.nan,
                                "k": float(len(score.items)),
                                "note": f"not reported: {score.note}",
                            }
                        ]
                    ).assign(instrument=instrument.id)
                )
                continue
            items = answers[
                (answers["instrument"] == instrument.id) & answers["item"].isin(score.items)
            ]
            if items.empty:
                continue
            table = alpha_table(
                items.assign(score=score.name), key="score", order=order, minimum=minimum
            )
            frames.append(table.assign(instrument=instrument.id))
    columns = ["instrument", "score", *ALPHA_COLUMNS]
    if not frames:
        return pd.DataFrame(columns=columns)
    return pd.concat(frames, ignore_index=True).reindex(columns=columns)

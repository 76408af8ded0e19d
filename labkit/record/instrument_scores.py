"""A study's standard-instrument answers and scores, per participant × condition.

The session stores an instrument's raw answers in the ledger with the protocol's own, one
response per condition (:mod:`labkit.study.questionnaire_phase`). Reading the study
(:func:`labkit.record.tables.read_study`), each response's instrument items are split off the
Likert answers into :data:`ANSWER_COLUMNS` rows (raw, and scored item by item as published:
:meth:`~labkit.protocol.instrument.Instrument.item_score`), and every instrument answered in
full is scored (:meth:`~labkit.protocol.instrument.Instrument.score`) into :data:`SCORE_COLUMNS`
rows: one per participant, condition and score (``sus``; ``nasa_tlx`` and its six subscales;
the five Godspeed scales), with the score's unit.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from labkit.protocol.instrument import Instrument, instrument_items
from labkit.protocol.questionnaire import Item, Questionnaire

__all__ = ["ANSWER_COLUMNS", "SCORE_COLUMNS", "InstrumentItems", "split_response"]

#: Columns of :attr:`labkit.record.tables.StudyData.instrument_answers`.
ANSWER_COLUMNS = ("participant", "condition", "instrument", "scale", "item", "raw", "scored")
#: Columns of :attr:`labkit.record.tables.StudyData.instrument_scores`.
SCORE_COLUMNS = ("participant", "condition", "instrument", "score", "value", "unit")

Row = dict[str, object]


class InstrumentItems:
    """The protocol's instruments by item id, loaded once for a whole study."""

    def __init__(self, questionnaire: Questionnaire) -> None:
        self.instruments: tuple[Instrument, ...] = (
            questionnaire.instruments if questionnaire.instrument_ids else ()
        )
        self.items: dict[str, tuple[Instrument, Item]] = {
            item.id: (instrument, item)
            for instrument in self.instruments
            for item in instrument_items(instrument)
        }

    def __contains__(self, item_id: object) -> bool:
        return item_id in self.items


def split_response(
    lookup: InstrumentItems,
    participant: str,
    condition: str | None,
    answers: Mapping[str, int | None],
) -> tuple[list[Row], list[Row]]:
    """One stored response's instrument answers and scores (:data:`ANSWER_COLUMNS`,
    :data:`SCORE_COLUMNS` rows); its other items are left to the caller.

    An instrument with an unanswered item gets its answer rows (NaN where missing) and no
    score: its published scoring needs every item.
    """
    answer_rows: list[Row] = []
    score_rows: list[Row] = []
    for instrument in lookup.instruments:
        own = {i.id: answers.get(i.id) for i in instrument_items(instrument)}
        if all(value is None for value in own.values()):
            continue  # not asked in this response
        for item_id, raw in own.items():
            _, item = lookup.items[item_id]
            answer_rows.append(
                {
                    "participant": participant,
                    "condition": condition,
                    "instrument": instrument.id,
                    "scale": item.scale,
                    "item": item_id,
                    "raw": np.nan if raw is None else raw,
                    "scored": np.nan if raw is None else instrument.item_score(item_id, raw),
                }
            )
        complete = {k: v for k, v in own.items() if v is not None}
        if len(complete) < len(own):
            continue
        units = {score.name: score.unit for score in instrument.scores}
        for name, value in instrument.score(complete).items():
            score_rows.append(
                {
                    "participant": participant,
                    "condition": condition,
                    "instrument": instrument.id,
                    "score": name,
                    "value": value,
                    "unit": units.get(name, ""),
                }
            )
    return answer_rows, score_rows

"""The raw NASA Task Load Index (Hart & Staveland 1988; raw TLX: Hart 2006).

Six subscales, each one rating on 0 to 100 in 21 steps of 5: mental, physical and temporal
demand, performance, effort and frustration. Every subscale is anchored "Very low" → "Very
high" except performance, anchored "Perfect" → "Failure" (good → poor), so that on every
subscale a higher rating is a higher workload. The raw TLX (RTLX) leaves out the original's
pairwise weighting:

.. math:: \\mathrm{RTLX} = \\frac{1}{6} \\sum_{s=1}^{6} r_s, \\qquad 0..100.

Each subscale is a single item, so Cronbach's α does not apply to it; nor is it reported for
the raw TLX, a composite of six distinct workload dimensions rather than six items of one.

Examples
--------
>>> ratings = dict(zip(SUBSCALES, [70, 20, 55, 30, 65, 40]))
>>> scores = NASA_TLX.score({f"nasa_tlx_{s}": r for s, r in ratings.items()})
>>> round(scores["nasa_tlx"], 3), scores["nasa_tlx_performance"]
(46.667, 30.0)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from labkit.protocol.instrument import Score, check_answers
from labkit.protocol.questionnaire import Item, ResponseFormat, Scale

__all__ = ["NASA_TLX", "SUBSCALES", "NasaTLX"]

CITATION = (
    "Hart, S. G., & Staveland, L. E. (1988). Development of NASA-TLX (Task Load Index): "
    "Results of empirical and theoretical research. Advances in Psychology, 52, 139-183; "
    "Hart, S. G. (2006). NASA-Task Load Index (NASA-TLX); 20 years later. Proc. HFES Annual "
    "Meeting, 50(9), 904-908."
)

#: Subscale id → (name, question, anchors).
_SUBSCALES: dict[str, tuple[str, str, tuple[str, str]]] = {
    "mental": ("Mental demand", "How mentally demanding was the task?", ("Very low", "Very high")),
    "physical": (
        "Physical demand",
        "How physically demanding was the task?",
        ("Very low", "Very high"),
    ),
    "temporal": (
        "Temporal demand",
        "How hurried or rushed was the pace of the task?",
        ("Very low", "Very high"),
    ),
    "performance": (
        "Performance",
        "How successful were you in accomplishing what you were asked to do?",
        ("Perfect", "Failure"),
    ),
    "effort": (
        "Effort",
        "How hard did you have to work to accomplish your level of performance?",
        ("Very low", "Very high"),
    ),
    "frustration": (
        "Frustration",
        "How insecure, discouraged, irritated, stressed, and annoyed were you?",
        ("Very low", "Very high"),
    ),
}
#: The subscale ids, in the published order.
SUBSCALES = tuple(_SUBSCALES)
_SINGLE = "a single-item subscale (alpha needs two items or more)"


@dataclass(frozen=True, slots=True)
class NasaTLX:
    """Raw NASA-TLX as an :class:`~labkit.protocol.instrument.Instrument`."""

    id: str = "nasa_tlx"
    name: str = "NASA Task Load Index (raw TLX)"
    citation: str = CITATION

    @property
    def scales(self) -> tuple[Scale, ...]:
        """One single-item scale per subscale; a high rating is unfavourable (``reverse``)."""
        return tuple(
            Scale(
                f"nasa_tlx_{sid}",
                name,
                (
                    Item(
                        f"nasa_tlx_{sid}",
                        f"nasa_tlx_{sid}",
                        f"{name}: {question}",
                        reverse=True,
                        response=ResponseFormat(0, 100, 5, anchors),
                    ),
                ),
            )
            for sid, (name, question, anchors) in _SUBSCALES.items()
        )

    @property
    def scores(self) -> tuple[Score, ...]:
        """The raw TLX, then each subscale's rating (all 0–100)."""
        items = tuple(f"nasa_tlx_{s}" for s in SUBSCALES)
        composite = Score(
            "nasa_tlx",
            "Raw NASA-TLX (0-100)",
            "points (0-100)",
            0.0,
            100.0,
            items,
            False,
            "the mean of six single-item subscales, each a distinct workload dimension, not "
            "six items of one construct",
        )
        return (
            composite,
            *(
                Score(
                    f"nasa_tlx_{sid}",
                    f"NASA-TLX {name.lower()} (0-100)",
                    "points (0-100)",
                    0.0,
                    100.0,
                    (f"nasa_tlx_{sid}",),
                    False,
                    _SINGLE,
                    decimals=0,
                )
                for sid, (name, _, _) in _SUBSCALES.items()
            ),
        )

    def item_score(self, item_id: str, answer: int) -> float:
        """A subscale's score is its rating."""
        return float(answer)

    def score(self, answers: Mapping[str, int]) -> dict[str, float]:
        """The raw TLX (the mean of the six ratings) and each rating."""
        check_answers(self, answers)
        ratings = {f"nasa_tlx_{s}": float(answers[f"nasa_tlx_{s}"]) for s in SUBSCALES}
        return {"nasa_tlx": sum(ratings.values()) / len(ratings), **ratings}


#: The instrument the entry point ``labkit.instruments: nasa_tlx`` names.
NASA_TLX = NasaTLX()

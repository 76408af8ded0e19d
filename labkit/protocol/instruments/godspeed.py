"""The Godspeed questionnaire (Bartneck, Kulić, Croft & Zoghbi 2009): five scales.

Every item is a 5-point semantic differential (1 = the left adjective, 5 = the right one);
a scale's score is the mean of its items, 1..5:

.. math:: G_s = \\frac{1}{|s|} \\sum_{i \\in s} x_i .

Cronbach's α is reported per scale. The items are scored as published, without reversal
(some authors reverse "quiescent – surprised" of perceived safety; the raw answers are
kept, so an analyst who does can).

Examples
--------
>>> answers = {item.id: 4 for scale in GODSPEED.scales for item in scale.items}
>>> answers["godspeed_likeability_1"] = 2
>>> GODSPEED.score(answers)["godspeed_likeability"]
3.6
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from labkit.protocol.instrument import Score, check_answers
from labkit.protocol.questionnaire import Item, ResponseFormat, Scale

__all__ = ["GODSPEED", "Godspeed"]

CITATION = (
    "Bartneck, C., Kulić, D., Croft, E., & Zoghbi, S. (2009). Measurement instruments for the "
    "anthropomorphism, animacy, likeability, perceived intelligence, and perceived safety of "
    "robots. International Journal of Social Robotics, 1(1), 71-81."
)

#: Scale id → (name, instruction, the adjective pairs).
_SCALES: dict[str, tuple[str, str, tuple[tuple[str, str], ...]]] = {
    "anthropomorphism": (
        "Anthropomorphism",
        "Please rate your impression of the robot",
        (
            ("Fake", "Natural"),
            ("Machinelike", "Humanlike"),
            ("Unconscious", "Conscious"),
            ("Artificial", "Lifelike"),
            ("Moving rigidly", "Moving elegantly"),
        ),
    ),
    "animacy": (
        "Animacy",
        "Please rate your impression of the robot",
        (
            ("Dead", "Alive"),
            ("Stagnant", "Lively"),
            ("Mechanical", "Organic"),
            ("Artificial", "Lifelike"),
            ("Inert", "Interactive"),
            ("Apathetic", "Responsive"),
        ),
    ),
    "likeability": (
        "Likeability",
        "Please rate your impression of the robot",
        (
            ("Dislike", "Like"),
            ("Unfriendly", "Friendly"),
            ("Unkind", "Kind"),
            ("Unpleasant", "Pleasant"),
            ("Awful", "Nice"),
        ),
    ),
    "perceived_intelligence": (
        "Perceived intelligence",
        "Please rate your impression of the robot",
        (
            ("Incompetent", "Competent"),
            ("Ignorant", "Knowledgeable"),
            ("Irresponsible", "Responsible"),
            ("Unintelligent", "Intelligent"),
            ("Foolish", "Sensible"),
        ),
    ),
    "perceived_safety": (
        "Perceived safety",
        "Please rate your emotional state",
        (("Anxious", "Relaxed"), ("Agitated", "Calm"), ("Quiescent", "Surprised")),
    ),
}


@dataclass(frozen=True, slots=True)
class Godspeed:
    """The Godspeed questionnaire as an :class:`~labkit.protocol.instrument.Instrument`."""

    id: str = "godspeed"
    name: str = "Godspeed questionnaire"
    citation: str = CITATION

    @property
    def scales(self) -> tuple[Scale, ...]:
        """The five scales; item ``godspeed_<scale>_<k>`` is the k-th adjective pair."""
        return tuple(
            Scale(
                f"godspeed_{sid}",
                name,
                tuple(
                    Item(
                        f"godspeed_{sid}_{k}",
                        f"godspeed_{sid}",
                        f"{instruction}: {low} - {high}",
                        response=ResponseFormat(1, 5, 1, (low, high)),
                    )
                    for k, (low, high) in enumerate(pairs, 1)
                ),
            )
            for sid, (name, instruction, pairs) in _SCALES.items()
        )

    @property
    def scores(self) -> tuple[Score, ...]:
        """Each scale's mean, 1–5."""
        return tuple(
            Score(
                scale.id,
                f"Godspeed {scale.name.lower()} (1-5)",
                "mean rating (1-5)",
                1.0,
                5.0,
                tuple(item.id for item in scale.items),
                True,
            )
            for scale in self.scales
        )

    def item_score(self, item_id: str, answer: int) -> float:
        """An item's score is its rating."""
        return float(answer)

    def score(self, answers: Mapping[str, int]) -> dict[str, float]:
        """The mean rating of each scale (every item must be answered)."""
        check_answers(self, answers)
        return {
            scale.id: sum(float(answers[i.id]) for i in scale.items) / len(scale.items)
            for scale in self.scales
        }


#: The instrument the entry point ``labkit.instruments: godspeed`` names.
GODSPEED = Godspeed()

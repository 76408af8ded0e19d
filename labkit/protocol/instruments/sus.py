"""The System Usability Scale (Brooke 1996): ten items, one 0–100 score.

Each item is answered on 1 (Strongly disagree) to 5 (Strongly agree). The odd items are
positively worded, the even ones negatively; an item's contribution is

.. math:: c_i = x_i - 1 \\;(i \\text{ odd}), \\qquad c_i = 5 - x_i \\;(i \\text{ even}),

each 0..4, and the score is :math:`\\mathrm{SUS} = 2.5 \\sum_{i=1}^{10} c_i`, 0..100.
Cronbach's α is computed on the contributions (the scale is one construct).

Examples
--------
>>> SUS.score({f"sus_{i}": x for i, x in enumerate([4, 2, 5, 1, 4, 2, 5, 1, 4, 2], 1)})
{'sus': 85.0}
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from labkit.protocol.instrument import Score, check_answers
from labkit.protocol.questionnaire import Item, ResponseFormat, Scale

__all__ = ["SUS", "SystemUsabilityScale"]

CITATION = (
    "Brooke, J. (1996). SUS: A 'quick and dirty' usability scale. In P. W. Jordan et al. "
    "(Eds.), Usability Evaluation in Industry (pp. 189-194). Taylor & Francis."
)

_STATEMENTS = (
    "I think that I would like to use this system frequently.",
    "I found the system unnecessarily complex.",
    "I thought the system was easy to use.",
    "I think that I would need the support of a technical person to be able to use this system.",
    "I found the various functions in this system were well integrated.",
    "I thought there was too much inconsistency in this system.",
    "I would imagine that most people would learn to use this system very quickly.",
    "I found the system very cumbersome to use.",
    "I felt very confident using the system.",
    "I needed to learn a lot of things before I could get going with this system.",
)
_FORMAT = ResponseFormat(1, 5, 1, ("Strongly disagree", "Strongly agree"))


@dataclass(frozen=True, slots=True)
class SystemUsabilityScale:
    """SUS as an :class:`~labkit.protocol.instrument.Instrument` (see the module docstring)."""

    id: str = "sus"
    name: str = "System Usability Scale (SUS)"
    citation: str = CITATION

    @property
    def scales(self) -> tuple[Scale, ...]:
        """One scale of ten items; the even (negatively worded) ones are ``reverse``."""
        items = tuple(
            Item(f"sus_{i}", "sus", text, reverse=i % 2 == 0, response=_FORMAT)
            for i, text in enumerate(_STATEMENTS, 1)
        )
        return (Scale("sus", "System Usability Scale", items),)

    @property
    def scores(self) -> tuple[Score, ...]:
        """The SUS score, 0–100."""
        items = tuple(f"sus_{i}" for i in range(1, 11))
        return (Score("sus", "SUS score (0-100)", "points (0-100)", 0.0, 100.0, items, True),)

    def item_score(self, item_id: str, answer: int) -> float:
        """The item's contribution :math:`c_i` (0..4).

        >>> SUS.item_score("sus_1", 5), SUS.item_score("sus_2", 5)
        (4.0, 0.0)
        """
        index = int(item_id.removeprefix("sus_"))
        return float(answer - 1 if index % 2 else 5 - answer)

    def score(self, answers: Mapping[str, int]) -> dict[str, float]:
        """:math:`2.5 \\sum_i c_i` over the ten items (every item must be answered)."""
        check_answers(self, answers)
        return {
            "sus": 2.5 * sum(self.item_score(f"sus_{i}", answers[f"sus_{i}"]) for i in range(1, 11))
        }


#: The instrument the entry point ``labkit.instruments: sus`` names.
SUS = SystemUsabilityScale()

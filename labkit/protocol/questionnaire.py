"""The post-condition questionnaire: Likert items grouped into scales, some reverse-coded.

The protocol lists the scales (the paper's five: intent, prompt, teaching, reveal, prefer) and
their items. An answer is an integer on the ``1..points`` scale as the participant gave it; the
*score* of a reverse-coded item is ``points + 1 − answer``, so that for every item a high score
means a favourable view of the condition. A scale's score is the mean of its items' scores
(justified when Cronbach's α of the scale exceeds the analysis plan's minimum).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from labkit.errors import StudyError

__all__ = ["Item", "Questionnaire", "Scale"]


@dataclass(frozen=True, slots=True)
class Item:
    """One questionnaire item.

    Attributes
    ----------
    id : str
        Unique over the questionnaire, e.g. ``intent_2``.
    scale : str
        The id of its scale.
    text : str
        The statement the participant rates.
    reverse : bool
        ``True`` when agreeing is unfavourable, so the score is the reversed answer.
    can_decline : bool
        The protocol offers "prefer not to answer" for it (stored as missing, ``None``).
    """

    id: str
    scale: str
    text: str
    reverse: bool = False
    can_decline: bool = False


@dataclass(frozen=True, slots=True)
class Scale:
    """A group of items that measure one construct."""

    id: str
    name: str
    items: tuple[Item, ...]
    description: str = ""


@dataclass(frozen=True, slots=True)
class Questionnaire:
    """The questionnaire of a protocol.

    Attributes
    ----------
    points : int
        Answers are integers ``1..points`` (7 in the paper).
    anchors : tuple of str
        Labels of 1 and of ``points``.
    scales : tuple of Scale
    comment_prompt : str or None
        The optional free-text question (None: no comment asked).
    where : str
        Where a person answers (``questionnaire.where``): ``participant_screen`` (their own
        window, mouse and keys; the default) or ``terminal`` (the experimenter's). A simulated
        participant answers in the session, wherever this says.

    Examples
    --------
    >>> q = Questionnaire(7, ("Strongly disagree", "Strongly agree"), (
    ...     Scale("ease", "Ease", (Item("ease_1", "ease", "It was easy."),
    ...                            Item("ease_2", "ease", "It was hard.", reverse=True))),))
    >>> q.score("ease_2", 6)
    2
    >>> q.scale_scores({"ease_1": 6, "ease_2": 2})
    {'ease': 6.0}
    """

    points: int
    anchors: tuple[str, str]
    scales: tuple[Scale, ...]
    comment_prompt: str | None = None
    where: str = "participant_screen"

    @property
    def items(self) -> tuple[Item, ...]:
        """Every item, scale by scale, in the protocol's order."""
        return tuple(item for scale in self.scales for item in scale.items)

    def item(self, item_id: str) -> Item:
        """The item with id ``item_id``."""
        for item in self.items:
            if item.id == item_id:
                return item
        raise StudyError(f"the questionnaire has no item {item_id!r}")

    def check_answer(self, item_id: str, answer: int | None) -> int | None:
        """Return ``answer`` when it is an integer in ``1..points`` (or ``None``, "prefer not
        to answer", where the item allows it); else raise StudyError."""
        item = self.item(item_id)
        if answer is None and item.can_decline:
            return None
        if (
            isinstance(answer, bool)
            or not isinstance(answer, int)
            or not (1 <= answer <= self.points)
        ):
            raise StudyError(
                f"answer to {item_id!r} must be an integer from 1 to {self.points}; got {answer!r}"
            )
        return answer

    def score(self, item_id: str, answer: int | None) -> int | None:
        """The item's score: the answer, reversed (``points + 1 − answer``) for reverse items;
        ``None`` for "prefer not to answer"."""
        checked = self.check_answer(item_id, answer)
        if checked is None:
            return None
        return self.points + 1 - checked if self.item(item_id).reverse else checked

    @property
    def may_decline(self) -> frozenset[str]:
        """Ids of the items that offer "prefer not to answer"."""
        return frozenset(i.id for i in self.items if i.can_decline)

    def scale_scores(self, answers: Mapping[str, int | None]) -> dict[str, float]:
        """Mean item score per scale over the answered items (scales with none are left out;
        a scale with a declined item has no score: complete cases only)."""
        out: dict[str, float] = {}
        for scale in self.scales:
            scores = [self.score(i.id, answers[i.id]) for i in scale.items if i.id in answers]
            if scores and all(s is not None for s in scores):
                out[scale.id] = sum(s for s in scores if s is not None) / len(scores)
        return out

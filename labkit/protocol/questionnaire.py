"""The post-condition questionnaire: Likert items grouped into scales, some reverse-coded.

The protocol lists the scales (the paper's five: intent, prompt, teaching, reveal, prefer) and
their items. An answer is an integer on the ``1..points`` scale as the participant gave it; the
*score* of a reverse-coded item is ``points + 1 − answer``, so that for every item a high score
means a favourable view of the condition. A scale's score is the mean of its items' scores
(justified when Cronbach's α of the scale exceeds the analysis plan's minimum).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from labkit.errors import StudyError
from labkit.protocol.instrument import Instrument, instrument_items, load_instrument

__all__ = ["Item", "Questionnaire", "ResponseFormat", "Scale"]


@dataclass(frozen=True, slots=True)
class ResponseFormat:
    """How one item is answered: an integer from ``low`` to ``high`` in steps of ``step``.

    The answers offered are :math:`low, low + step, …, high`; ``anchors`` label the two ends
    (a Likert item's "Strongly disagree"/"Strongly agree", a semantic differential's two
    adjectives, a NASA-TLX subscale's "Very low"/"Very high").

    Examples
    --------
    >>> tlx = ResponseFormat(0, 100, 5, ("Very low", "Very high"))
    >>> len(tlx.values), tlx.values[:3], tlx.accepts(35), tlx.accepts(33)
    (21, (0, 5, 10), True, False)
    >>> tlx.describe()
    '0 (Very low) to 100 (Very high) in steps of 5'
    """

    low: int
    high: int
    step: int = 1
    anchors: tuple[str, str] = ("", "")

    def __post_init__(self) -> None:
        if self.step < 1 or self.high <= self.low or (self.high - self.low) % self.step:
            raise StudyError(
                f"a response format needs low < high, a step >= 1 and (high - low) a multiple "
                f"of the step; got {self.low}..{self.high} in steps of {self.step}"
            )

    @property
    def values(self) -> tuple[int, ...]:
        """Every answer offered, lowest first."""
        return tuple(range(self.low, self.high + 1, self.step))

    def accepts(self, value: object) -> bool:
        """Whether ``value`` is one of :attr:`values` (an ``int``, never a ``bool``)."""
        return (
            isinstance(value, int)
            and not isinstance(value, bool)
            and self.low <= value <= self.high
            and (value - self.low) % self.step == 0
        )

    def describe(self, between: str = " to ") -> str:
        """The format in words, for an error message (or, ``between=" … "``, a prompt)."""
        low, high = self.anchors
        ends = (
            (f"{self.low} ({low})" if low else str(self.low)),
            (f"{self.high} ({high})" if high else str(self.high)),
        )
        steps = f" in steps of {self.step}" if self.step != 1 else ""
        return f"{ends[0]}{between}{ends[1]}{steps}"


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
    response : ResponseFormat or None
        Its own response format (an instrument's item: a NASA-TLX subscale's 0–100, a
        Godspeed pair's 1–5); ``None``: the questionnaire's Likert scale, ``1..points``.
    """

    id: str
    scale: str
    text: str
    reverse: bool = False
    can_decline: bool = False
    response: ResponseFormat | None = None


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
    instrument_ids : tuple of str
        The standard instruments asked after the scales (``questionnaire.instruments``), by
        name; :attr:`instruments` loads them.
    plugin_packages : Mapping of str to str
        The package that provides a plugin instrument, for the message when it is missing.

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
    instrument_ids: tuple[str, ...] = ()
    plugin_packages: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))

    @property
    def instruments(self) -> tuple[Instrument, ...]:
        """The instruments, loaded (the entry points are cached: loaded once per process).

        Raises
        ------
        labkit.plugins.PluginError
            One is not installed (the message says what to install) or does not load.
        """
        return tuple(
            load_instrument(name, self.plugin_packages.get(name)) for name in self.instrument_ids
        )

    @property
    def items(self) -> tuple[Item, ...]:
        """Every item, scale by scale, in the protocol's order."""
        return tuple(item for scale in self.scales for item in scale.items)

    @property
    def likert(self) -> ResponseFormat:
        """The response format of the protocol's own items: ``1..points`` with its anchors."""
        return ResponseFormat(1, self.points, 1, self.anchors)

    def format_of(self, item: Item) -> ResponseFormat:
        """How ``item`` is answered: its own format (an instrument's), else :attr:`likert`."""
        return item.response if item.response is not None else self.likert

    def asked_items(self) -> tuple[Item, ...]:
        """Every item a participant answers after a condition, in order: the protocol's own
        scales, then each instrument's items (which loads the instruments)."""
        own = self.items
        return own + tuple(i for inst in self.instruments for i in instrument_items(inst))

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

"""Standard questionnaire instruments: the typed interface a ``labkit.instruments`` plugin meets.

An *instrument* is a published questionnaire with its own items, response formats and scoring
(NASA-TLX, SUS, Godspeed; :mod:`labkit.protocol.instruments`). A protocol names instruments
(``questionnaire: {instruments: [nasa_tlx, sus]}``) beside its own Likert scales; after each
condition the participant answers the protocol's scales first, then each instrument's items
in the instrument's order, each item on its own response format
(:class:`~labkit.protocol.questionnaire.ResponseFormat`).

What an instrument is given, and what it gives back:

* it is **presented** through :attr:`Instrument.scales`: its items (text, response format,
  whether a high answer is unfavourable, ``reverse``, which the simulated participant reads)
  grouped into the instrument's scales;
* the session stores each item's **raw answer** (an integer of its response format) in the
  ledger, with the protocol's own answers, in one response per condition;
* it is **scored** by :meth:`Instrument.score`, from the raw answers of one participant about
  one condition, to the values of :attr:`Instrument.scores` (each :class:`Score` with its
  name, unit, range, precision, and whether Cronbach's α applies to it), and item by item by
  :meth:`Instrument.item_score` (the published item scoring: what α is computed on).

A plugin's instrument is an object with these attributes, named by an entry point of the
group ``labkit.instruments`` whose name is its :attr:`~Instrument.id`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, runtime_checkable

from labkit import plugins
from labkit.errors import StudyError

if TYPE_CHECKING:  # the questionnaire loads instruments: this module must not import it
    from labkit.protocol.questionnaire import Item, Scale

__all__ = ["Instrument", "Score", "check_answers", "instrument_items", "load_instrument"]


@dataclass(frozen=True, slots=True)
class Score:
    """One score an instrument computes per participant and condition.

    Attributes
    ----------
    name : str
        Its name in the exports and the analysis (``sus``, ``nasa_tlx``,
        ``godspeed_likeability``): unique over labkit's measures and the protocol's scales.
    label : str
        An axis label, with the unit.
    unit : str
    low, high : float
        Its range.
    items : tuple of str
        The ids of the items it is computed from.
    alpha : bool
        Whether Cronbach's α of :attr:`items` is reported for it (a multi-item scale of one
        construct); ``False`` for a single item or a composite of distinct constructs.
    note : str
        Why α is not reported, when :attr:`alpha` is ``False``.
    decimals : int
        The decimals the exports write.
    """

    name: str
    label: str
    unit: str
    low: float
    high: float
    items: tuple[str, ...]
    alpha: bool
    note: str = ""
    decimals: int = 3


@runtime_checkable
class Instrument(Protocol):
    """A questionnaire instrument (see the module docstring).

    Attributes
    ----------
    id : str
        The name a protocol uses (the entry point's name).
    name : str
        Its published name, for the participant's screen and the report.
    citation : str
        The publication whose items and scoring it implements.
    scales : tuple of Scale
        Its items, grouped; every item has its own ``response`` format.
    scores : tuple of Score
        What :meth:`score` returns, in order.
    """

    @property
    def id(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def citation(self) -> str: ...
    @property
    def scales(self) -> tuple[Scale, ...]: ...
    @property
    def scores(self) -> tuple[Score, ...]: ...

    def item_score(self, item_id: str, answer: int) -> float:
        """One item's published score of the raw ``answer`` (what α is computed on)."""
        ...

    def score(self, answers: Mapping[str, int]) -> dict[str, float]:
        """Every :attr:`scores` value from one complete set of raw answers."""
        ...


def instrument_items(instrument: Instrument) -> tuple[Item, ...]:
    """Every item of ``instrument``, scale by scale."""
    return tuple(item for scale in instrument.scales for item in scale.items)


def check_answers(instrument: Instrument, answers: Mapping[str, int]) -> None:
    """Raise StudyError unless ``answers`` holds one valid answer to every item.

    >>> from labkit.protocol.instruments.sus import SUS
    >>> check_answers(SUS, {"sus_1": 3})
    Traceback (most recent call last):
    ...
    labkit.errors.StudyError: the sus answers lack items sus_2, sus_3, ...
    """
    items = instrument_items(instrument)
    missing = [i.id for i in items if i.id not in answers]
    if missing:
        shown = ", ".join(missing[:2]) + (", ..." if len(missing) > 2 else "")
        raise StudyError(f"the {instrument.id} answers lack items {shown}")
    for item in items:
        value = answers[item.id]
        if item.response is None or not item.response.accepts(value):
            expected = item.response.describe() if item.response else "a response format"
            raise StudyError(
                f"answer to {item.id!r} ({instrument.id}) must be {expected}; got {value!r}"
            )


def load_instrument(name: str, package: str | None = None) -> Instrument:
    """The installed instrument ``name`` (a ``labkit.instruments`` entry point), checked.

    Raises
    ------
    labkit.plugins.MissingPluginError
        No installed package provides it; the message says what to install (``package``
        when given).
    labkit.plugins.PluginLoadError
        It does not import, or is not an :class:`Instrument` whose ``id`` is ``name`` with
        items that each have a response format.

    >>> load_instrument("sus").name
    'System Usability Scale (SUS)'
    """
    loaded = plugins.load("instruments", name, package)
    problem = ""
    if not isinstance(loaded, Instrument):
        problem = "is not an Instrument (id, name, citation, scales, scores, item_score, score)"
    elif loaded.id != name:
        problem = f"has id {loaded.id!r}, not its entry point's name"
    elif any(item.response is None for item in instrument_items(loaded)):
        problem = "has an item without a response format"
    if problem:
        info = plugins.describe("instruments", name)
        raise plugins.PluginLoadError(
            f"the labkit.instruments plugin {name!r} ({info.package} {info.version}, "
            f"{info.target}) {problem}; fix that package"
        )
    assert isinstance(loaded, Instrument)
    return loaded

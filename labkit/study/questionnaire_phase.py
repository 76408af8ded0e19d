"""The questionnaire after each condition: a person's answers item by item, or a simulated
participant's.

A person is asked item k of n and may go back to correct the previous answer (:data:`BACK`);
nothing is stored until the whole block is answered, so an interruption asks it again. Every
answer is validated against the protocol's scale (1..points, or declined where allowed) and
stored raw with the optional comment. The protocol's own Likert items come first, then each
standard instrument's (``questionnaire.instruments``), each item on its own response format
(a NASA-TLX subscale 0 to 100 in steps of 5, a Godspeed pair 1 to 5); all of them are stored
together, as one response, so a condition's questionnaire is stored whole or not at all.
Where a person answers is the protocol's
``questionnaire.where``: on their own screen (:class:`~labkit.study.participant_screen.ScreenAsker`,
the experimenter's terminal echoing each answer) or at the terminal; both are asked the same way.
"""

from __future__ import annotations

from typing import Protocol as Interface

from labkit.errors import StudyError
from labkit.protocol.model import Protocol
from labkit.protocol.questionnaire import Item, Questionnaire
from labkit.record.models import Block
from labkit.study.participant import Respondent
from labkit.study.participant_screen import ParticipantScreen
from labkit.study.session_context import SessionContext
from labkit.study.session_ui import BACK

__all__ = ["Asker", "answer_ranges", "ask_person", "run_questionnaire", "simulated_answers"]


class Asker(Interface):
    """Who asks a person: the experimenter's terminal (a ``SessionUI``) or their screen."""

    def ask_answer(
        self,
        item: Item,
        points: int,
        condition_name: str,
        *,
        position: tuple[int, int],
        can_decline: bool = False,
        previous: str | None = None,
    ) -> int | str | None: ...

    def ask_comment(self, condition_name: str) -> str | None: ...


_QUESTIONNAIRE = "post_condition"


def simulated_answers(
    protocol: Protocol, respondent: Respondent, condition: str
) -> dict[str, int | None]:
    """A simulated participant's questionnaire about ``condition``, every answer validated."""
    questionnaire = protocol.questionnaire
    answers = {
        item.id: questionnaire.check_answer(item.id, respondent.answer(item, condition))
        for item in questionnaire.items
    }
    for item in questionnaire.asked_items()[len(questionnaire.items) :]:
        answers[item.id] = _checked(questionnaire, item, respondent.answer(item, condition))
    return answers


def _checked(questionnaire: Questionnaire, item: Item, answer: int | None) -> int | None:
    """``answer`` when its item's format accepts it (instrument items: no declining)."""
    if item.response is None:
        return questionnaire.check_answer(item.id, answer)
    if not item.response.accepts(answer):
        raise StudyError(
            f"answer to {item.id!r} must be {item.response.describe()}; got {answer!r}"
        )
    return answer


def answer_ranges(questionnaire: Questionnaire) -> dict[str, tuple[int, int]]:
    """The ``(low, high)`` of every instrument item, for the ledger's check of the answers."""
    return {
        item.id: (item.response.low, item.response.high)
        for item in questionnaire.asked_items()
        if item.response is not None
    }


def ask_person(protocol: Protocol, ui: Asker, condition_name: str) -> dict[str, int | None]:
    """A person's answers, item k of n; BACK asks the previous item again (nothing is
    stored until the whole block is answered)."""
    questionnaire = protocol.questionnaire
    items = questionnaire.asked_items()
    answers: dict[str, int | None] = {}
    k = 0
    while k < len(items):
        item = items[k]
        previous = None
        if item.id in answers:  # asked again after BACK: show what it was
            given = answers[item.id]
            previous = "prefer not to answer" if given is None else str(given)
        value = ui.ask_answer(
            item,
            questionnaire.points,
            condition_name,
            position=(k + 1, len(items)),
            can_decline=item.can_decline,
            previous=previous,
        )
        if value == BACK:
            k = max(k - 1, 0)
            continue
        answers[item.id] = _checked(questionnaire, item, value if isinstance(value, int) else None)
        k += 1
    return answers


def run_questionnaire(
    ctx: SessionContext,
    session_id: int,
    block: Block,
    simulated: Respondent | None,
    screen: ParticipantScreen | None = None,
) -> None:
    """Ask ``block``'s questionnaire (of ``simulated``, or of the person: on ``screen`` when the
    protocol says so) and store it."""
    protocol = ctx.protocol
    questionnaire = protocol.questionnaire
    condition = protocol.condition(block.condition)
    answers: dict[str, int | None]
    if simulated is not None:
        answers = dict(simulated_answers(protocol, simulated, block.condition))
        comment = simulated.comment(block.condition) or None
    else:
        asker: Asker = (screen.asker(ctx.ui) if screen is not None else None) or ctx.ui
        answers = ask_person(protocol, asker, condition.name)
        comment = asker.ask_comment(condition.name)
    ctx.ledger.add_answers(
        session_id,
        _QUESTIONNAIRE,
        answers,
        block_position=block.position,
        comment=comment,
        scale_max=questionnaire.points,
        may_decline=questionnaire.may_decline,
        ranges=answer_ranges(questionnaire),
    )

"""The questionnaire after each condition: a person's answers item by item, or a simulated
participant's.

A person is asked item k of n and may go back to correct the previous answer (:data:`BACK`);
nothing is stored until the whole block is answered, so an interruption asks it again. Every
answer is validated against the protocol's scale (1..points, or declined where allowed) and
stored raw with the optional comment. Where a person answers is the protocol's
``questionnaire.where``: on their own screen (:class:`~labkit.study.participant_screen.ScreenAsker`,
the experimenter's terminal echoing each answer) or at the terminal; both are asked the same way.
"""

from __future__ import annotations

from typing import Protocol as Interface

from labkit.protocol.model import Protocol
from labkit.protocol.questionnaire import Item
from labkit.record.models import Block
from labkit.study.participant import Respondent
from labkit.study.participant_screen import ParticipantScreen
from labkit.study.session_context import SessionContext
from labkit.study.session_ui import BACK

__all__ = ["Asker", "ask_person", "run_questionnaire", "simulated_answers"]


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
    return {
        item.id: questionnaire.check_answer(item.id, respondent.answer(item, condition))
        for item in questionnaire.items
    }


def ask_person(protocol: Protocol, ui: Asker, condition_name: str) -> dict[str, int | None]:
    """A person's answers, item k of n; BACK asks the previous item again (nothing is
    stored until the whole block is answered)."""
    questionnaire = protocol.questionnaire
    items = questionnaire.items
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
        answers[item.id] = questionnaire.check_answer(
            item.id, value if isinstance(value, int) else None
        )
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
    )

"""What a session shows on the participant's screen at each phase, and asks there.

The session runner says where it is; this module picks the card
(:mod:`labkit.devices.distractor.cards`) and sends it to the person's window, so the screen is
never left on a stale frame:

* before each trial, **get ready**: the trial's number, the task's instruction card when the
  protocol gives one (``tasks[].instruction``: text, and an image relative to the study folder)
  and, before a practice trial, every key binding of the protocol's joystick section; what was
  shown is returned for the trial's start event (``screen``);
* after a trial, **stopped** ("the robot has stopped") when it aborted, else **between**;
* the **questionnaire** on the participant's screen (:class:`ScreenAsker`) when the protocol's
  ``questionnaire.where`` is ``participant_screen`` (the default), the experimenter's terminal
  showing each answer as it is given; with ``terminal``, a card that says so;
* a **break** between conditions, **done** at the end.

A simulated participant, or a person's session without a window (``--no-window``), has no
screen: every call does nothing.
"""

from __future__ import annotations

import contextlib
import hashlib
from pathlib import Path

from labkit.clock import Clock
from labkit.devices.distractor.card_view import BACK as SCREEN_BACK
from labkit.devices.distractor.cards import PhaseCard, ScreenQuestion, key_bindings
from labkit.devices.distractor.process import ScreenProcess, ScreenProcessError
from labkit.protocol.model import Protocol
from labkit.protocol.questionnaire import Item
from labkit.record.numbering import TrialNumber
from labkit.study.session_context import SessionContext
from labkit.study.session_devices import SessionDevices
from labkit.study.session_ui import BACK, SessionUI

__all__ = ["ParticipantScreen", "ScreenAsker"]


class ParticipantScreen:
    """The session's cards on a person's window (``screen``), or nothing (``None``).

    Parameters
    ----------
    screen : ScreenProcess or None
        The open window (``None``: a simulated participant or no window).
    protocol : Protocol
    folder : Path
        The study folder (an instruction image's relative path is relative to it).
    keyboard : bool
        The participant steers with the keyboard fallback (else a gamepad): the bindings name
        keys, else the gamepad's controls.
    """

    def __init__(
        self, screen: ScreenProcess | None, protocol: Protocol, folder: Path, *, keyboard: bool
    ) -> None:
        self.screen = screen
        self.protocol = protocol
        self.folder = folder
        self.keyboard = keyboard

    @classmethod
    def for_session(
        cls, ctx: SessionContext, devices: SessionDevices, clock: Clock, condition: str
    ) -> ParticipantScreen:
        """The session's person window for ``condition`` (opened now if need be), or none."""
        return cls(
            devices.participant_screen(clock, condition),
            ctx.protocol,
            ctx.ledger.folder,
            keyboard=ctx.options.joystick == "keyboard",
        )

    def show(self, card: PhaseCard) -> dict[str, object] | None:
        """Show ``card``; what was shown (``None`` without a screen)."""
        if self.screen is None:
            return None
        self.screen.show_card(card)
        return card.as_record()

    def get_ready(self, task_id: str, number: TrialNumber) -> dict[str, object] | None:
        """The card before a trial (see the module docstring); what was shown, for the trial's
        start event, with the image's sha256 when there is one."""
        if self.screen is None:
            return None
        task = self.protocol.task(task_id)
        title = "Practice" if number.practice else f"Trial {number.number} of {number.total}"
        lines: list[str] = []
        image: str | None = None
        if task.instruction is not None:
            lines.append(task.instruction.text)
            if task.instruction.image:
                path = Path(task.instruction.image)
                image = str(path if path.is_absolute() else self.folder / path)
        lines.append("The experimenter will start the trial.")
        bindings = (
            key_bindings(self.protocol.joystick, keyboard=self.keyboard) if number.practice else ()
        )
        card = PhaseCard.of("get_ready", title=title, lines=lines, image=image, bindings=bindings)
        shown = self.show(card) or {}
        if image is not None:
            try:
                shown["image_sha256"] = hashlib.sha256(Path(image).read_bytes()).hexdigest()
            except OSError as error:
                shown["image_error"] = f"{type(error).__name__}: {error}"
        return shown

    def after_trial(self, aborted: bool) -> None:
        """ "The robot has stopped" after an abort, else "trial done"."""
        self.show(PhaseCard.of("stopped" if aborted else "between"))

    def stopped_card(self) -> None:
        """ "The robot has stopped" as the session ends inside a trial (a withdrawal, Ctrl-C),
        if the window still answers: the card is drawn once before the window closes."""
        with contextlib.suppress(ScreenProcessError):
            self.show(PhaseCard.of("stopped"))

    def asker(self, ui: SessionUI) -> ScreenAsker | None:
        """Who asks a person the questionnaire on their screen (``None``: the terminal asks,
        and the screen says so)."""
        if self.screen is None:
            return None
        if self.protocol.questionnaire.where != "participant_screen":
            self.show(PhaseCard.of("questionnaire"))
            return None
        return ScreenAsker(self.screen, self.protocol, ui)


class ScreenAsker:
    """The questionnaire on the participant's screen, answer by answer echoed to the
    experimenter's terminal (:meth:`SessionUI.questionnaire_progress`).

    It has :meth:`ask_answer` and :meth:`ask_comment` as :class:`SessionUI` has them, so the
    questionnaire phase asks it exactly as it asks the terminal (item k of n, correction,
    "prefer not to answer").
    """

    def __init__(self, screen: ScreenProcess, protocol: Protocol, ui: SessionUI) -> None:
        self.screen = screen
        self.protocol = protocol
        self.ui = ui

    def ask_answer(
        self,
        item: Item,
        points: int,
        condition_name: str,
        *,
        position: tuple[int, int],
        can_decline: bool = False,
        previous: str | None = None,
    ) -> int | str | None:
        """One answer from the participant's screen (see :meth:`SessionUI.ask_answer`)."""
        response = self.protocol.questionnaire.format_of(item)
        question = ScreenQuestion(
            condition_name,
            item.text,
            position,
            len(response.values),
            response.anchors,
            can_decline,
            previous,
            low=response.low,
            step=response.step,
        )
        if position[0] == 1 and previous is None:
            # Else the experimenter's terminal sits silent until the first answer.
            self.ui.questionnaire_progress(
                condition_name,
                position,
                "shown; the participant answers there, and each answer appears here",
            )
        value = self.screen.ask(question)
        answer: int | str | None = BACK if value == SCREEN_BACK else value
        if answer == BACK:
            said = "went back to correct the previous answer"
        elif answer is None:
            said = "prefer not to answer"
        else:
            said = f"answered {answer}"
        self.ui.questionnaire_progress(condition_name, position, said)
        return answer

    def ask_comment(self, condition_name: str) -> str | None:
        """The participant's comment, typed on their screen (``None``: skipped)."""
        prompt = self.protocol.questionnaire.comment_prompt or f"Any comment on {condition_name}?"
        text = self.screen.ask_comment(prompt, condition_name)
        self.ui.questionnaire_progress(
            condition_name, None, "left a comment" if text else "left no comment"
        )
        return text

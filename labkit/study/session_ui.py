"""The experimenter's side of a session: :class:`SessionUI`, and :class:`QuietUI`, which asks
nobody.

The session's logic calls these at each step (a trial announced, confirmed, watched, finished;
what to do after an abort; each questionnaire answer). The CLI implements them on a rich
console (``labkit.cli._session_ui.ConsoleUI``), the demo's workers with :class:`QuietUI`.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from typing import Protocol

from labkit.errors import StudyError
from labkit.protocol.questionnaire import Item
from labkit.record.models import Trial
from labkit.record.numbering import TrialNumber
from labkit.study.session_outcome import SessionOutcome
from labkit.study.trial import TrialResult
from labkit.study.trial_loop import TrialLoop

__all__ = ["BACK", "AbortChoice", "QuietUI", "SessionUI"]

#: What :meth:`SessionUI.ask_answer` returns to go back and correct the previous answer.
BACK = "back"


@dataclass(frozen=True)
class AbortChoice:
    """What the experimenter chose after an aborted trial.

    Attributes
    ----------
    action : str
        ``retry`` (run it again now), ``skip`` (go on without it; ``reason`` is required and
        recorded as a protocol deviation) or ``end`` (end the session here; the same command
        resumes it, at this trial).
    reason : str
        Why the trial is skipped.
    """

    action: str
    reason: str = ""

    def __post_init__(self) -> None:
        if self.action not in ("retry", "skip", "end"):
            raise StudyError(
                f"after an abort the choice is retry, skip or end; got {self.action!r}"
            )
        if self.action == "skip" and not self.reason.strip():
            raise StudyError("skipping a trial needs a reason (it is recorded as a deviation)")


class SessionUI(Protocol):
    """The experimenter's side of a session."""

    def session_started(
        self, code: str, order: list[str], resumed: bool, trials: list[Trial]
    ) -> None:
        """Show the participant, their condition order and the plan."""
        ...

    def trial_recovered(self, trial: Trial, detail: str) -> None:
        """An interrupted trial was marked aborted and its file recovered."""
        ...

    def block_started(self, position: int, condition: str, name: str) -> None:
        """A new condition starts."""
        ...

    def announce_trial(
        self, trial: Trial, number: TrialNumber, robot_note: str, *, goal: str
    ) -> None:
        """Say which trial is next (the participant's own number), how the robot resets, and
        the goal the participant is to teach, in words (``goal``: name and where it is)."""
        ...

    def confirm_trial(self, trial: Trial, *, practice: bool) -> bool:
        """Ask to start the trial; ``False`` skips it (allowed for familiarisation only)."""
        ...

    def after_abort(self, trial: Trial, number: TrialNumber) -> AbortChoice:
        """The trial aborted (``trial.end_reason``): retry it, skip it with a reason, or end."""
        ...

    def watch_trial(
        self, trial: Trial, loop: TrialLoop
    ) -> contextlib.AbstractContextManager[object]:
        """Show progress while ``loop`` runs, and let the experimenter end it (``loop.stop``)."""
        ...

    def trial_finished(self, trial: Trial, result: TrialResult) -> None:
        """Show how the trial ended."""
        ...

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
        """One questionnaire answer (item ``k`` of ``n`` = ``position``): an integer in
        1..``points``, ``None`` for "prefer not to answer" (only when ``can_decline``), or
        :data:`BACK` to correct the previous item's answer first. ``previous`` is the answer
        given before, as text, when the item is asked again to be corrected."""
        ...

    def ask_comment(self, condition_name: str) -> str | None:
        """The participant's optional free-text comment."""
        ...

    def questionnaire_progress(
        self, condition_name: str, position: tuple[int, int] | None, said: str
    ) -> None:
        """The participant answered on their own screen: item ``position`` (``None``: the
        comment) and what they did, for the experimenter to follow."""
        ...

    def session_finished(self, outcome: SessionOutcome) -> None:
        """The session is complete."""
        ...


class QuietUI:
    """A :class:`SessionUI` that confirms everything and shows nothing (the demo's workers)."""

    def session_started(
        self, code: str, order: list[str], resumed: bool, trials: list[Trial]
    ) -> None:
        """Nothing to show."""

    def trial_recovered(self, trial: Trial, detail: str) -> None:
        """Nothing to show."""

    def block_started(self, position: int, condition: str, name: str) -> None:
        """Nothing to show."""

    def announce_trial(
        self, trial: Trial, number: TrialNumber, robot_note: str, *, goal: str
    ) -> None:
        """Nothing to show."""

    def confirm_trial(self, trial: Trial, *, practice: bool) -> bool:
        """Always start."""
        return True

    def after_abort(self, trial: Trial, number: TrialNumber) -> AbortChoice:
        """Always run it again (a dry run's reruns)."""
        return AbortChoice("retry")

    def watch_trial(
        self, trial: Trial, loop: TrialLoop
    ) -> contextlib.AbstractContextManager[object]:
        """No display."""
        return contextlib.nullcontext()

    def trial_finished(self, trial: Trial, result: TrialResult) -> None:
        """Nothing to show."""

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
        """A quiet UI has nobody to ask."""
        raise StudyError("QuietUI cannot ask a person; run with --participant sim")

    def ask_comment(self, condition_name: str) -> str | None:
        """No comment."""
        return None

    def questionnaire_progress(
        self, condition_name: str, position: tuple[int, int] | None, said: str
    ) -> None:
        """Nothing to show."""

    def session_finished(self, outcome: SessionOutcome) -> None:
        """Nothing to show."""

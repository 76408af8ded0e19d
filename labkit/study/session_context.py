"""What every part of a running session reads: :class:`SessionContext`.

The session's jobs — opening or resuming its row and plan (:mod:`~labkit.study.resume`),
running each trial's attempts (:mod:`~labkit.study.attempts`,
:mod:`~labkit.study.trial_attempt`), the questionnaire (:mod:`~labkit.study.questionnaire_phase`)
— share one ledger, one participant, one protocol and one UI. They get them here, read once
when the session starts, instead of from one another.
"""

from __future__ import annotations

from dataclasses import dataclass

from labkit.protocol.model import Protocol
from labkit.record.ledger import Ledger
from labkit.record.models import Participant, Trial
from labkit.record.numbering import TrialNumber, trial_numbers
from labkit.study.enrolment import study_protocol
from labkit.study.session_options import SessionOptions
from labkit.study.session_ui import SessionUI

__all__ = ["SessionContext"]


@dataclass(frozen=True)
class SessionContext:
    """A session's ledger, participant, protocol, options and experimenter's side.

    Attributes
    ----------
    ledger : Ledger
        The study's ledger (open for the whole session).
    code : str
        The participant's pseudonymous id.
    options : SessionOptions
    ui : SessionUI
    protocol : Protocol
        The study's protocol, as the ledger holds it.
    study_name : str
    participant : Participant
        The participant's ledger row (condition order, enrolment index).
    """

    ledger: Ledger
    code: str
    options: SessionOptions
    ui: SessionUI
    protocol: Protocol
    study_name: str
    participant: Participant

    @classmethod
    def open(
        cls, ledger: Ledger, code: str, options: SessionOptions, ui: SessionUI
    ) -> SessionContext:
        """Read the protocol, the study's name and the participant's row from ``ledger``."""
        return cls(
            ledger,
            code,
            options,
            ui,
            study_protocol(ledger),
            ledger.study().name,
            ledger.participant(code),
        )

    def number(self, trial: Trial) -> TrialNumber:
        """``trial``'s place in the participant's plan (``trial 3 of 16``)."""
        return trial_numbers(self.ledger.trials(self.code))[trial.id]

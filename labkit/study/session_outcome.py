"""What one call of :func:`~labkit.study.session.run_session` did: :class:`SessionOutcome`.

The session's parts add to it as they go (a trial run, a file recovered, a questionnaire
answered), and the experimenter's side is shown it at the end.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["SessionOutcome"]


@dataclass
class SessionOutcome:
    """What one call of :func:`run_session` did."""

    participant: str
    session_id: int
    resumed: bool
    trials_run: int = 0
    trials_aborted: int = 0
    recovered: list[str] = field(default_factory=list)
    questionnaires: int = 0
    finished: bool = False
    #: Trials skipped by the experimenter after an abort (``"trial 3 of 16: reason"``).
    skipped: list[str] = field(default_factory=list)
    #: Set when the experimenter ended the session before its end (it resumes later).
    ended_early: bool = False

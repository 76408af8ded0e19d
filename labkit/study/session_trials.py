"""From a session's planned trial to what runs and where it is kept.

Shared by the interactive session (:mod:`labkit.study.session`) and the in-memory simulated one
(:mod:`labkit.study.simulated_session`, the design runs' path), so that with the same seed both
run the very same trials: :func:`session_trial_spec` is a planned trial's
:class:`~labkit.study.trial.TrialSpec`; :func:`recording_path` names its file in the study
folder; :func:`memory_path` is where a simulated participant's memory after it is kept.
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

from labkit.protocol.model import Protocol as StudyProtocol
from labkit.record.models import Trial
from labkit.record.numbering import TrialNumber
from labkit.record.paths import inside
from labkit.study.trial import TrialSpec

__all__ = ["PlannedTrialLike", "memory_path", "recording_path", "session_trial_spec"]


class PlannedTrialLike(Protocol):
    """A trial of a session's plan: a ledger row or a ``PlannedTrial`` of the plan itself."""

    @property
    def task(self) -> str: ...

    @property
    def condition(self) -> str: ...

    @property
    def practice(self) -> bool: ...


def session_trial_spec(
    protocol: StudyProtocol, trial: PlannedTrialLike, *, seed: int, names: tuple[str | int, ...]
) -> TrialSpec:
    """The :class:`TrialSpec` of a planned session trial (``task``, ``condition``, ``practice``).

    A familiarisation runs for the protocol's maximum and does not end at the goal; ``names``
    (participant, position, attempt) seed the trial's own streams.
    """
    return TrialSpec(
        protocol=protocol,
        task_id=trial.task,
        condition_id=trial.condition,
        seed=seed,
        practice=trial.practice,
        time_limit_s=protocol.familiarisation_max_s if trial.practice else None,
        end_at_goal=not trial.practice,
        names=names,
    )


def recording_path(folder: Path, code: str, trial: Trial, number: TrialNumber) -> Path:
    """Where attempt ``trial`` of participant ``code`` is recorded in the study at ``folder``.

    The name carries the participant's own trial number (``number``, as every screen says
    "trial 3 of 16"), not the study-wide ledger id: ``P01_s1_p04_gui_placing_trial03_a2.mcap``
    is the second attempt at P01's third trial; a familiarisation is ``..._practice_a1.mcap``.
    Files of the older naming (``..._t8_a3.mcap``, the ledger id) stay readable: every reader
    finds a trial's file through the ledger's ``mcap_path``, never by its name.
    """
    kind = "practice" if number.practice else f"{trial.task}_trial{number.number:02d}"
    # Every part is validated (the participant id at enrolment and by the session lock,
    # the condition and task ids by the protocol's schema); inside() checks the result.
    # (session, position, attempt) is unique per participant, so the name is too.
    name = (
        f"{code}_s{trial.session_id}_p{trial.position:02d}_{trial.condition}_"
        f"{kind}_a{trial.attempt}.mcap"
    )
    return inside(folder, "recordings", name)


def memory_path(recording: Path) -> Path:
    """Where a simulated participant's memory after a trial is kept (beside its file)."""
    return recording.with_name(recording.stem + ".participant.json")

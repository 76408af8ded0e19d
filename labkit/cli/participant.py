"""``labkit participant add|withdraw|exclude`` and ``labkit note``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from labkit.cli._common import console, handle_errors
from labkit.protocol.demographics import DEFAULT_DEMOGRAPHICS

__all__ = ["register"]

_DIR = typer.Argument(..., help="The study folder (made by `labkit study init`).")
_ID = typer.Argument(..., help="The participant's pseudonymous id, e.g. P07 (never a name).")


def _demographic(name: str, text: str) -> Any:
    """The option of a demographic question with choices, showing the default protocol's.

    The protocol checks the answer (:class:`~labkit.protocol.demographics.DemographicField`),
    so a protocol with choices of its own is not refused here; the help lists the default
    protocol's choices in the metavar and the text.
    """
    choices = DEFAULT_DEMOGRAPHICS[name].choices
    return typer.Option(
        None,
        f"--{name.replace('_', '-')}",
        metavar="[" + "|".join(choices) + "]",
        help=f"{text} One of {', '.join(choices)} (unless the protocol lists its own).",
    )


def register(app: typer.Typer) -> None:
    participant = typer.Typer(
        help="Enrol participants and mark withdrawals and exclusions.", no_args_is_help=True
    )
    app.add_typer(participant, name="participant")

    @participant.command("add")
    @handle_errors
    def add(
        study: Path = _DIR,
        participant_id: str = _ID,
        age: int | None = typer.Option(None, "--age", min=0, max=130, help="Age in years."),
        gender: str | None = typer.Option(None, "--gender", help="Gender, as self-described."),
        handedness: str | None = _demographic("handedness", "Handedness."),
        robot_experience: str | None = _demographic(
            "robot_experience", "Previous experience with robot arms."
        ),
        ar_experience: str | None = _demographic(
            "ar_experience", "Previous experience with augmented reality."
        ),
        consent: bool = typer.Option(
            False, "--consent", help="Informed consent was given (asked for when absent)."
        ),
    ) -> None:
        """Enrol a participant; their condition order is assigned from the counterbalancing."""
        from labkit.cli._common import err_console
        from labkit.record.study_folder import open_study
        from labkit.study.enrolment import enrol, name_warning

        if not consent:
            consent = typer.confirm(
                f"Has {participant_id} given informed consent to take part?", default=False
            )
        demographics = {
            "age": age,
            "gender": gender,
            "handedness": handedness,
            "robot_experience": robot_experience,
            "ar_experience": ar_experience,
        }
        with open_study(study) as ledger:
            row = enrol(ledger, participant_id, consent=consent, demographics=demographics)
        replacing = ""
        if row.replaces_id is not None:
            with open_study(study) as ledger:
                gone = next(p for p in ledger.participants() if p.id == row.replaces_id)
            replacing = f", replacing {gone.status.value} {gone.code}"
        console.print(
            f"Enrolled [bold]{row.code}[/] (enrolment #{row.enrolment_index + 1}"
            f"{replacing}); condition order: {' → '.join(row.condition_order)}"
            + (f"; group: {row.between_level}" if row.between_level is not None else "")
        )
        warning = name_warning(row.code)
        if warning is not None:
            err_console.print(f"warning: {warning}", markup=False, highlight=False, soft_wrap=True)

    def _mark(status: str, study: Path, participant_id: str, reason: str) -> None:
        from labkit.record.erasure import erase_participant
        from labkit.record.session_lock import request_stop

        why = f"participant {status}: {reason}"
        # A running session is stopped first, before this command loads the ledger (its
        # imports alone take seconds on a loaded PC, which a participant who asked to stop
        # must not wait for): the stop file and a wake-up signal reach it within a tick.
        early = None
        if _storable(reason) and reason.strip():
            early = request_stop(study, participant_id, why, end_reason=status)

        from labkit.record.study_folder import open_study
        from labkit.study.enrolment import set_status, withdrawal_policy

        with open_study(study) as ledger:
            set_status(ledger, participant_id, status, reason)
            folder = ledger.folder
            policy = withdrawal_policy(ledger, status)
        # Again after the status is committed (see labkit.record.session_lock): a session that
        # started in between either saw the new status and refused to run, or is stopped now.
        stop = request_stop(folder, participant_id, why, wait_s=5, end_reason=status)
        holder = stop.holder or (early.holder if early is not None else None)
        kept = {
            "exclude": "their data is kept, and analysis leaves them out and says so.",
            "keep": "their data is kept, and analysis uses what they recorded "
            "(the protocol's enrolment.on_withdrawal: keep).",
            "erase": "their data is erased (the protocol's enrolment.on_withdrawal: erase).",
        }[policy]
        console.print(f"{participant_id} marked {status}; {kept}", markup=False)
        if holder is not None:
            console.print(
                f"Their running session ({holder}) "
                + (
                    "was stopped: its trial is aborted and nothing more was recorded."
                    if stop.stopped
                    else "was asked to stop but has not ended yet."
                )
            )
        if policy != "erase":
            return
        if stop.holder is not None and not stop.stopped:
            console.print(
                "Nothing is erased while their session runs: once it has ended, run this "
                "command again to erase their data.",
                markup=False,
            )
            return
        with open_study(folder) as ledger:
            erased = erase_participant(ledger, participant_id)
        console.print(
            f"Erased {participant_id}'s {erased.recordings} recording(s), {erased.answers} "
            "questionnaire answer(s), demographics and per-trial measures; the ledger keeps "
            "a tombstone (who, when) and what ran.",
            markup=False,
        )

    @participant.command("withdraw")
    @handle_errors
    def withdraw(
        study: Path = _DIR,
        participant_id: str = _ID,
        reason: str = typer.Option(..., "--reason", help="Why the participant withdrew."),
    ) -> None:
        """Mark a participant withdrawn and stop their running session, if any.

        A session of this participant that is running stops its trial at once (the trial is
        aborted) and records nothing more; what their data becomes is the protocol's
        enrolment.on_withdrawal: kept and marked (exclude, the default), analysed (keep) or
        erased, leaving a tombstone (erase).
        """
        _mark("withdrawn", study, participant_id, reason)

    @participant.command("exclude")
    @handle_errors
    def exclude(
        study: Path = _DIR,
        participant_id: str = _ID,
        reason: str = typer.Option(..., "--reason", help="Why the participant is excluded."),
    ) -> None:
        """Exclude a participant from analysis and stop their running session, if any.

        Their data is kept and marked excluded; a running session of theirs stops its trial
        at once and records nothing more.
        """
        _mark("excluded", study, participant_id, reason)

    @app.command("note")
    @handle_errors
    def note(
        study: Path = _DIR,
        participant_id: str = _ID,
        text: str = typer.Argument(..., help="The note's text."),
        deviation: bool = typer.Option(
            False, "--deviation", help="Record it as a deviation from the protocol."
        ),
    ) -> None:
        """Add an experimenter note (or a protocol deviation) to a participant's session."""
        from labkit.record.study_folder import open_study
        from labkit.study.enrolment import add_note

        with open_study(study) as ledger:
            row = add_note(ledger, participant_id, text, deviation=deviation)
        console.print(f"Noted (#{row.id}).")


def _storable(text: str) -> bool:
    """Whether ``text`` is UTF-8 text the ledger can store (else its own clear error comes
    first, and no session is stopped by a command that then fails)."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True

"""The ledger: every change labkit makes to a study's database, each one transaction.

:class:`Ledger` is the only way labkit writes the database. Every method that changes state is
one transaction, committed before it returns, so a crash never loses a change that was
reported as made. A trial is ``running`` (with its file's path) before its first message is
recorded, and gets its file's sha256 and counts when it completes. Nothing is overwritten:
an aborted trial stays, and its rerun is a new row with ``attempt + 1``.

A ledger is got from the study folder (:func:`labkit.record.study_folder.create_study` or
:func:`~labkit.record.study_folder.open_study`); the tables are :mod:`labkit.record.models`.

Examples
--------
>>> import tempfile, pathlib
>>> from labkit.record.study_folder import create_study
>>> from labkit.protocol.model import bundled_protocol
>>> folder = pathlib.Path(tempfile.mkdtemp()) / "study"
>>> ledger = create_study(folder, bundled_protocol("demo-quick"))
>>> p = ledger.add_participant("P01", consent=True, condition_order=["gui", "ar"])
>>> s = ledger.start_session("P01", seed=7, clock_kind="virtual", robot_backend="kinematic")
>>> trials = ledger.plan_trials(s.id, [PlannedTrial(0, "gui", "placing"),
...                                    PlannedTrial(1, "ar", "placing")])
>>> t = ledger.next_unfinished_trial("P01")
>>> (t.condition, t.state.value)
('gui', 'planned')
>>> ledger.trial_running(t.id, folder / "recordings" / "t1.mcap").state.value
'running'
>>> ledger.trial_aborted(t.id, "robot fault", end_reason="error").attempt
2
>>> ledger.close()
"""

from __future__ import annotations

import os
import platform
import sys
import time
import typing
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TypeVar

from sqlalchemy import Engine, func, select, update
from sqlalchemy.exc import IntegrityError, OperationalError
from sqlalchemy.orm import Session as OrmSession
from sqlalchemy.orm import sessionmaker

import labkit
from labkit.errors import RecordError, StudyError, TrialStateError
from labkit.json_value import JsonValue
from labkit.protocol.participant_id import SAFE_ID, check_participant_id
from labkit.record.disk import disk_full_error, is_disk_full
from labkit.record.models import (
    Answer,
    Block,
    Demographics,
    DeviceFault,
    EndReason,
    Erasure,
    Note,
    Participant,
    ParticipantStatus,
    Protocol,
    Provenance,
    QuestionnaireResponse,
    Session,
    Study,
    Trial,
    TrialMetric,
    TrialState,
)
from labkit.record.planned_trial import PlannedTrial
from labkit.record.provenance import git_commit, package_versions, plugin_versions

__all__ = ["NOTE_KINDS", "Ledger", "LedgerError", "PlannedTrial", "RecordedFile"]

T = TypeVar("T")
#: A note's kinds: the experimenter's note, a deviation from the protocol, what a screen showed.
NOTE_KINDS = ("note", "deviation", "shown")


class LedgerError(RecordError):
    """The study database refused a change (a duplicate id, a missing row)."""


class RecordedFile(typing.Protocol):  # typing's: the name Protocol is the protocol table's
    """What the ledger keeps of a trial's file (hash, counts, time span), from whichever made it:
    closing the recorder (:class:`~labkit.record.recorder.RecordingSummary`) or recovering a
    killed trial's file (:class:`~labkit.record.recover.RecoveryReport`)."""

    @property
    def sha256(self) -> str: ...
    @property
    def message_counts(self) -> Mapping[str, int]: ...
    @property
    def first_log_time_ns(self) -> int | None: ...
    @property
    def last_log_time_ns(self) -> int | None: ...


def _now_ns() -> int:
    return time.time_ns()


class Ledger:
    """The study's database: what ran, in what order, with what result.

    Get one from :func:`~labkit.record.study_folder.create_study` or
    :func:`~labkit.record.study_folder.open_study`. Returned rows are detached
    snapshots (plain attribute access; re-read to see later changes). Participants are named by
    their pseudonymous ``code``; sessions and trials by their integer ``id``.
    """

    def __init__(self, engine: Engine, *, folder: Path, study_id: int) -> None:
        self.engine = engine
        self.folder = folder
        self.study_id = study_id
        #: Whether :func:`~labkit.record.study_folder.create_study` (``exist_ok=True``) found
        #: the study already made.
        self.existed = False
        self._sessions = sessionmaker(engine, expire_on_commit=False)

    def close(self) -> None:
        """Release the database connections."""
        self.engine.dispose()

    def __enter__(self) -> Ledger:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextmanager
    def _transaction(self) -> Iterator[OrmSession]:
        try:
            with self._sessions.begin() as db:
                yield db
        except IntegrityError as error:
            raise LedgerError(f"the study database refused the change: {error.orig}") from error
        except OperationalError as error:
            if is_disk_full(error):
                raise disk_full_error(self.folder, "writing the study database") from error
            raise LedgerError(
                f"the study database could not be read or written: {error.orig}"
            ) from error

    @staticmethod
    def _get(db: OrmSession, model: type[T], ident: int, kind: str) -> T:
        row = db.get(model, ident)
        if row is None:
            raise LedgerError(f"no {kind} with id {ident} in the study database")
        return row

    def _participant(self, db: OrmSession, code: str) -> Participant:
        row = db.scalar(
            select(Participant).where(
                Participant.study_id == self.study_id, Participant.code == code
            )
        )
        if row is None:
            raise StudyError(
                f"no participant {code!r} in this study; add them first (`labkit participant add`)"
            )
        return row

    # -- study and protocol ----------------------------------------------------------------

    def study(self) -> Study:
        """The study row."""
        with self._transaction() as db:
            return self._get(db, Study, self.study_id, "study")

    def protocol(self) -> Protocol:
        """The study's protocol row (text and sha256)."""
        with self._transaction() as db:
            study = self._get(db, Study, self.study_id, "study")
            return self._get(db, Protocol, study.protocol_id, "protocol")

    # -- participants ----------------------------------------------------------------------

    @contextmanager
    def _study_write_lock(self) -> Iterator[OrmSession]:
        """A transaction that holds the study's write lock from its first statement.

        Its first statement writes the study row (a no-op update), which SQLite serialises
        with every other writer of the file (the ``busy_timeout`` waits for it) and PostgreSQL
        with every other writer of that row; the reads after it therefore see every change
        committed before, and nothing can be committed between them and this transaction's
        own writes. For read-decide-write changes such as an enrolment.
        """
        with self._transaction() as db:
            db.execute(
                update(Study)
                .where(Study.id == self.study_id)
                .values(name=Study.name)
                .execution_options(synchronize_session=False)
            )
            yield db

    def add_participant(
        self,
        code: str,
        *,
        consent: bool,
        condition_order: Sequence[str],
        demographics: Mapping[str, JsonValue] | None = None,
        enrolment_index: int | None = None,
        replaces_id: int | None = None,
        between_level: str | None = None,
    ) -> Participant:
        """Enrol a participant (pseudonymous ``code``) with their condition order.

        ``enrolment_index`` defaults to the next free index (0 for the first participant); it
        is what counterbalancing uses to pick the participant's order. ``between_level`` is
        their level of the protocol's between-subjects factor, if it has one.
        """
        return self.enrol_participant(
            code,
            consent=consent,
            assign=lambda _people: (condition_order, replaces_id, between_level),
            demographics=demographics,
            enrolment_index=enrolment_index,
        )

    def enrol_participant(
        self,
        code: str,
        *,
        consent: bool,
        assign: Callable[[Sequence[Participant]], tuple[Sequence[str], int | None, str | None]],
        demographics: Mapping[str, JsonValue] | None = None,
        enrolment_index: int | None = None,
    ) -> Participant:
        """Enrol ``code`` with the condition order ``assign`` picks from those enrolled before.

        ``assign(participants)`` gets every participant already enrolled (in enrolment order)
        and returns ``(condition_order, replaces_id, between_level)``. The read, ``assign`` and
        the insert are one transaction under the study's write lock, so two enrolments at once
        (two processes) are serialised: the second sees the first's row, takes the next index and
        the next counterbalanced order, and an id that differs from the other's only in case
        is refused as such.
        """
        # The file-name safety rule (the protocol's own pattern is checked by enrolment).
        check_participant_id(code, SAFE_ID.pattern)
        with self._study_write_lock() as db:
            people = list(
                db.scalars(
                    select(Participant)
                    .where(Participant.study_id == self.study_id)
                    .order_by(Participant.enrolment_index)
                )
            )
            # Unique ignoring case: P01 and p01 would be one person in two rows. The rule
            # makes codes ASCII, so lower() is the case-folding.
            existing = next((p for p in people if p.code.lower() == code.lower()), None)
            if existing is not None:
                same = "" if existing.code == code else f" as {existing.code!r} (ids ignore case)"
                raise StudyError(
                    f"participant {code!r} is already enrolled{same}; pick another code"
                )
            if enrolment_index is None:
                enrolment_index = max((p.enrolment_index for p in people), default=-1) + 1
            condition_order, replaces_id, between_level = assign(people)
            now = _now_ns()
            row = Participant(
                study_id=self.study_id,
                code=code,
                enrolment_index=enrolment_index,
                status=ParticipantStatus.ACTIVE,
                consent=bool(consent),
                consent_utc_ns=now if consent else None,
                condition_order=list(condition_order),
                created_utc_ns=now,
                replaces_id=replaces_id,
                between_level=between_level,
            )
            db.add(row)
            db.flush()
            if demographics is not None:
                for key, value in demographics.items():
                    if isinstance(value, str):
                        _check_text(value, f"the demographic {key!r}")
                db.add(Demographics(participant_id=row.id, data=dict(demographics)))
            return row

    def participant(self, code: str) -> Participant:
        """The participant row of ``code``."""
        with self._transaction() as db:
            return self._participant(db, code)

    def participants(self) -> list[Participant]:
        """Every participant, in enrolment order."""
        with self._transaction() as db:
            return list(
                db.scalars(
                    select(Participant)
                    .where(Participant.study_id == self.study_id)
                    .order_by(Participant.enrolment_index)
                )
            )

    def demographics(self, code: str) -> dict[str, JsonValue] | None:
        """The participant's demographics, or ``None`` when none were given."""
        with self._transaction() as db:
            row = db.get(Demographics, self._participant(db, code).id)
            return None if row is None else dict(row.data)

    def set_participant_status(
        self, code: str, status: ParticipantStatus | str, reason: str | None = None
    ) -> Participant:
        """Mark a participant active, withdrawn or excluded; withdrawn/excluded need a reason."""
        status = ParticipantStatus(status)
        if status is not ParticipantStatus.ACTIVE and not reason:
            raise StudyError(f"marking a participant {status.value} needs a reason")
        if reason is not None:
            _check_text(reason, "the reason")
        with self._transaction() as db:
            row = self._participant(db, code)
            row.status, row.status_reason = status, reason
            return row

    def erase_participant(self, code: str) -> tuple[Erasure, list[str]]:
        """Delete a withdrawn participant's answers, comments, demographics and per-trial
        measures, and leave their tombstone (one transaction).

        Returns the tombstone and the recordings (paths relative to the study folder) the
        caller must delete after this commit (:func:`labkit.record.erasure.erase_participant`
        does both): if that is cut short, erasing again deletes what is left, and the audit
        reports any file still there. Erasing twice keeps the first tombstone.

        Raises
        ------
        StudyError
            When the participant is not withdrawn.
        """
        with self._transaction() as db:
            person = self._participant(db, code)
            if person.status is not ParticipantStatus.WITHDRAWN:
                raise StudyError(
                    f"only a withdrawn participant's data is erased; {code} is "
                    f"{person.status.value} (`labkit participant withdraw` first)"
                )
            sessions = select(Session.id).where(Session.participant_id == person.id)
            trials = list(db.scalars(select(Trial).where(Trial.session_id.in_(sessions))))
            responses = select(QuestionnaireResponse.id).where(
                QuestionnaireResponse.session_id.in_(sessions)
            )
            answers = list(db.scalars(select(Answer).where(Answer.response_id.in_(responses))))
            for row in answers:
                db.delete(row)
            for response in db.scalars(
                select(QuestionnaireResponse).where(QuestionnaireResponse.id.in_(responses))
            ):
                db.delete(response)
            for metric in db.scalars(
                select(TrialMetric).where(TrialMetric.trial_id.in_([t.id for t in trials]))
            ):
                db.delete(metric)
            demographics = db.get(Demographics, person.id)
            if demographics is not None:
                db.delete(demographics)
            files = [t.mcap_path for t in trials if t.mcap_path]
            tombstone = db.scalar(select(Erasure).where(Erasure.participant_id == person.id))
            if tombstone is None:
                tombstone = Erasure(
                    participant_id=person.id,
                    erased_utc_ns=_now_ns(),
                    recordings=len(files),
                    answers=len(answers),
                )
                db.add(tombstone)
                db.flush()
            return tombstone, files

    def erasures(self) -> dict[str, Erasure]:
        """The tombstones of erased participants, by participant code."""
        with self._transaction() as db:
            return {
                code: row
                for row, code in db.execute(
                    select(Erasure, Participant.code)
                    .join(Participant, Participant.id == Erasure.participant_id)
                    .where(Participant.study_id == self.study_id)
                    .order_by(Erasure.id)
                )
            }

    def runnable_participant(self, code: str) -> Participant:
        """The participant ``code``, if they may take part now (active and consenting).

        Raises
        ------
        StudyError
            When they are withdrawn or excluded, or have no recorded consent.
        """
        with self._transaction() as db:
            return _require_runnable(self._participant(db, code))

    # -- sessions and the plan -------------------------------------------------------------

    def start_session(
        self,
        code: str,
        *,
        seed: int,
        clock_kind: str,
        robot_backend: str,
        clock_anchor_utc_ns: int | None = None,
        participant_kind: str = "human",
        wristband: str = "sim",
    ) -> Session:
        """Open a session for an active, consenting participant.

        ``participant_kind`` is ``human`` or ``sim`` (a simulated participant), so that every
        report and export of the data can say which it is. ``wristband`` is where its haptic
        prompts go: ``sim`` or a serial ``PORT[@BAUD]``.
        """
        if participant_kind not in ("human", "sim"):
            raise LedgerError(f"participant_kind must be human or sim; got {participant_kind!r}")
        with self._transaction() as db:
            participant = _require_runnable(self._participant(db, code))
            row = Session(
                participant_id=participant.id,
                seed=seed,
                clock_kind=clock_kind,
                robot_backend=robot_backend,
                clock_anchor_utc_ns=clock_anchor_utc_ns,
                participant_kind=participant_kind,
                wristband=wristband,
                started_utc_ns=_now_ns(),
            )
            db.add(row)
            db.flush()
            return row

    def end_session(self, session_id: int) -> Session:
        """Stamp the session's end."""
        with self._transaction() as db:
            row = self._get(db, Session, session_id, "session")
            row.ended_utc_ns = _now_ns()
            return row

    def sessions(self, code: str) -> list[Session]:
        """The participant's sessions, oldest first."""
        with self._transaction() as db:
            participant = self._participant(db, code)
            return list(
                db.scalars(
                    select(Session)
                    .where(Session.participant_id == participant.id)
                    .order_by(Session.id)
                )
            )

    def plan_trials(self, session_id: int, plan: Iterable[PlannedTrial | tuple]) -> list[Trial]:
        """Add the session's blocks and planned trials, in order (positions continue)."""
        items = [PlannedTrial(*p) for p in plan]
        with self._transaction() as db:
            self._get(db, Session, session_id, "session")
            blocks = {
                b.position: b
                for b in db.scalars(select(Block).where(Block.session_id == session_id))
            }
            highest = db.scalar(
                select(func.max(Trial.position)).where(Trial.session_id == session_id)
            )
            position = 0 if highest is None else highest + 1
            rows = []
            now = _now_ns()
            for item in items:
                block = blocks.get(item.block)
                if block is None:
                    block = blocks[item.block] = Block(
                        session_id=session_id, position=item.block, condition=item.condition
                    )
                    db.add(block)
                    db.flush()
                elif block.condition != item.condition:
                    raise StudyError(
                        f"block {item.block} is condition {block.condition!r}; "
                        f"a trial of {item.condition!r} cannot join it"
                    )
                row = Trial(
                    session_id=session_id,
                    block_id=block.id,
                    position=position,
                    attempt=1,
                    condition=item.condition,
                    task=item.task,
                    practice=item.practice,
                    state=TrialState.PLANNED,
                    planned_utc_ns=now,
                )
                db.add(row)
                rows.append(row)
                position += 1
            db.flush()
            return rows

    def blocks(self, session_id: int) -> list[Block]:
        """The session's blocks in order (position -> condition)."""
        with self._transaction() as db:
            return list(
                db.scalars(
                    select(Block).where(Block.session_id == session_id).order_by(Block.position)
                )
            )

    def trials(self, code: str | None = None, *, session_id: int | None = None) -> list[Trial]:
        """Trials (every attempt), by session then position then attempt."""
        with self._transaction() as db:
            query = (
                select(Trial)
                .join(Session, Trial.session_id == Session.id)
                .join(Participant, Session.participant_id == Participant.id)
                .where(Participant.study_id == self.study_id)
            )
            if code is not None:
                query = query.where(Participant.code == code)
            if session_id is not None:
                query = query.where(Trial.session_id == session_id)
            return list(db.scalars(query.order_by(Trial.session_id, Trial.position, Trial.attempt)))

    def trial(self, trial_id: int) -> Trial:
        """One trial row."""
        with self._transaction() as db:
            return self._get(db, Trial, trial_id, "trial")

    def next_unfinished_trial(self, code: str) -> Trial | None:
        """The participant's first trial, in plan order, that is planned or still running.

        A ``running`` trial here was interrupted (the process ended during it): abort it with
        :meth:`trial_aborted` (which plans its rerun) and ask again. ``None`` when every
        planned trial is complete.
        """
        with self._transaction() as db:
            participant = self._participant(db, code)
            return db.scalar(
                select(Trial)
                .join(Session, Trial.session_id == Session.id)
                .where(
                    Session.participant_id == participant.id,
                    Trial.state.in_([TrialState.PLANNED, TrialState.RUNNING]),
                )
                .order_by(Trial.session_id, Trial.position, Trial.attempt)
                .limit(1)
            )

    # -- trial transitions -----------------------------------------------------------------

    def _transition(
        self, db: OrmSession, trial_id: int, allowed: tuple[TrialState, ...], to: TrialState
    ) -> Trial:
        row = self._get(db, Trial, trial_id, "trial")
        if row.state not in allowed:
            raise TrialStateError(
                f"trial {trial_id} is {row.state.value}; it can become {to.value} only from "
                f"{' or '.join(s.value for s in allowed)}"
            )
        row.state = to
        return row

    def _relative(self, path: str | os.PathLike[str]) -> str:
        path = Path(path)
        try:
            return path.resolve().relative_to(self.folder.resolve()).as_posix()
        except ValueError:
            return str(path)

    def trial_running(
        self,
        trial_id: int,
        mcap_path: str | os.PathLike[str],
        *,
        nominal_rate_hz: float | None = None,
    ) -> Trial:
        """Mark a planned trial running with its file; commit before its first message."""
        with self._transaction() as db:
            row = self._transition(db, trial_id, (TrialState.PLANNED,), TrialState.RUNNING)
            row.started_utc_ns = _now_ns()
            row.mcap_path = self._relative(mcap_path)
            row.nominal_rate_hz = nominal_rate_hz
            return row

    def trial_complete(
        self,
        trial_id: int,
        summary: RecordedFile,
        metrics: Mapping[str, float | None] | None = None,
        *,
        end_reason: EndReason | str,
    ) -> Trial:
        """Mark a running trial complete with its file's summary, its metrics and how it ended.

        ``summary`` is the :class:`~labkit.record.recorder.RecordingSummary` that closing
        the recorder returned; ``end_reason`` one of the :class:`EndReason` values that
        complete a trial (``goal_reached``, ``time_limit``, ``experimenter``, ``imported``).
        """
        reason = _end_reason(end_reason)
        if reason.aborts:
            raise StudyError(
                f"a trial that ended by {reason.value!r} is aborted, not complete; "
                f"record it with trial_aborted()"
            )
        if summary is None or not getattr(summary, "sha256", None):
            raise StudyError(
                f"completing trial {trial_id} needs its file's summary (what "
                f"TrialRecorder.close() returned); got {summary!r}"
            )
        with self._transaction() as db:
            row = self._transition(db, trial_id, (TrialState.RUNNING,), TrialState.COMPLETE)
            row.end_reason = reason.value
            self._store_summary(row, summary)
            row.ended_utc_ns = _now_ns()
            for measure, value in (metrics or {}).items():
                db.add(
                    TrialMetric(
                        trial_id=row.id,
                        measure=measure,
                        value=None if value is None else float(value),
                    )
                )
            return row

    def mark_degraded(self, trial_id: int) -> Trial:
        """Mark a trial degraded: a device fault (recorded with :meth:`add_fault`) happened
        during it without stopping it. Never cleared; the exports carry it."""
        with self._transaction() as db:
            row = db.get(Trial, trial_id)
            if row is None:
                raise StudyError(f"no trial {trial_id} in this study")
            row.degraded = True
            return row

    @staticmethod
    def _store_summary(row: Trial, summary: RecordedFile) -> None:
        row.sha256 = summary.sha256
        row.message_counts = dict(summary.message_counts)
        row.first_log_time_ns = summary.first_log_time_ns
        row.last_log_time_ns = summary.last_log_time_ns

    def trial_aborted(
        self,
        trial_id: int,
        reason: str,
        *,
        end_reason: EndReason | str,
        summary: RecordedFile | None = None,
        retry: bool = True,
        file_written: bool = True,
    ) -> Trial | None:
        """Mark a planned or running trial aborted; plan its rerun (returned) unless ``retry``
        is false.

        ``reason`` is the text shown to people; ``end_reason`` the :class:`EndReason` that
        aborts (``stop_button``, ``crash``, ``skipped``, ...). ``summary``: what its file holds,
        when it was closed (or recovered). ``file_written=False``: the process ended before
        the trial's file began (none exists), so the trial keeps no file path.
        """
        if not reason:
            raise StudyError("an aborted trial needs a reason")
        end = _end_reason(end_reason)
        if not end.aborts:
            raise StudyError(
                f"a trial that ended by {end.value!r} is complete, not aborted; "
                f"record it with trial_complete()"
            )
        with self._transaction() as db:
            row = self._transition(
                db, trial_id, (TrialState.PLANNED, TrialState.RUNNING), TrialState.ABORTED
            )
            row.abort_reason = reason
            row.end_reason = end.value
            row.ended_utc_ns = _now_ns()
            if not file_written:
                row.mcap_path = None
            if summary is not None:
                self._store_summary(row, summary)
            if not retry:
                return None
            rerun = Trial(
                session_id=row.session_id,
                block_id=row.block_id,
                position=row.position,
                attempt=row.attempt + 1,
                retry_of_id=row.id,
                condition=row.condition,
                task=row.task,
                practice=row.practice,
                state=TrialState.PLANNED,
                planned_utc_ns=_now_ns(),
            )
            db.add(rerun)
            db.flush()
            return rerun

    def set_metrics(self, trial_id: int, metrics: Mapping[str, float | None]) -> None:
        """Add metrics to a trial (a measure already stored is an error: never overwritten)."""
        with self._transaction() as db:
            self._get(db, Trial, trial_id, "trial")
            for measure, value in metrics.items():
                db.add(
                    TrialMetric(
                        trial_id=trial_id,
                        measure=measure,
                        value=None if value is None else float(value),
                    )
                )

    def metrics(self, trial_id: int) -> dict[str, float | None]:
        """The trial's metrics."""
        with self._transaction() as db:
            return {
                m.measure: m.value
                for m in db.scalars(select(TrialMetric).where(TrialMetric.trial_id == trial_id))
            }

    # -- questionnaires, notes, faults, provenance ----------------------------------------

    def add_answers(
        self,
        session_id: int,
        questionnaire: str,
        answers: Mapping[str, int | None],
        *,
        block_position: int | None = None,
        comment: str | None = None,
        scale_max: int = 7,
        may_decline: frozenset[str] = frozenset(),
        ranges: Mapping[str, tuple[int, int]] | None = None,
    ) -> QuestionnaireResponse:
        """Store a questionnaire's answers item by item (raw integers 1..``scale_max``).

        ``None`` ("prefer not to answer") is stored as missing, for the items in
        ``may_decline`` only (the protocol's ``prefer_not_to_answer`` items). ``ranges`` gives
        the items answered on another range (an instrument's: a NASA-TLX rating 0-100) their
        own ``(low, high)``.
        """
        for item, value in answers.items():
            if value is None and item in may_decline:
                continue
            low, high = (ranges or {}).get(item, (1, scale_max))
            if isinstance(value, bool) or not isinstance(value, int) or not (low <= value <= high):
                raise StudyError(
                    f"answer to {item!r} must be an integer {low}-{high}; got {value!r}"
                )
        with self._transaction() as db:
            self._get(db, Session, session_id, "session")
            block_id = None
            if block_position is not None:
                block = db.scalar(
                    select(Block).where(
                        Block.session_id == session_id, Block.position == block_position
                    )
                )
                if block is None:
                    raise StudyError(f"session {session_id} has no block {block_position}")
                block_id = block.id
            response = QuestionnaireResponse(
                session_id=session_id,
                block_id=block_id,
                questionnaire=questionnaire,
                comment=comment or None,
                submitted_utc_ns=_now_ns(),
            )
            db.add(response)
            db.flush()
            for item, value in answers.items():
                db.add(Answer(response_id=response.id, item=item, value=value))
            return response

    def answers(self, session_id: int) -> list[tuple[QuestionnaireResponse, dict[str, int | None]]]:
        """The session's questionnaire responses with their answers, in submission order."""
        with self._transaction() as db:
            responses = list(
                db.scalars(
                    select(QuestionnaireResponse)
                    .where(QuestionnaireResponse.session_id == session_id)
                    .order_by(QuestionnaireResponse.id)
                )
            )
            return [
                (
                    r,
                    {
                        a.item: a.value
                        for a in db.scalars(
                            select(Answer).where(Answer.response_id == r.id).order_by(Answer.id)
                        )
                    },
                )
                for r in responses
            ]

    def add_note(
        self,
        text: str,
        *,
        kind: str = "note",
        session_id: int | None = None,
        trial_id: int | None = None,
    ) -> Note:
        """An experimenter's note, or (``kind="deviation"``) a deviation from the protocol, or
        (``kind="shown"``) what a screen showed the experimenter or the participant (the goal
        named before a trial)."""
        if kind not in NOTE_KINDS:
            raise StudyError(f"a note's kind is one of {', '.join(NOTE_KINDS)}; got {kind!r}")
        _check_text(text, "the note")
        with self._transaction() as db:
            row = Note(
                study_id=self.study_id,
                session_id=session_id,
                trial_id=trial_id,
                kind=kind,
                text=text,
                created_utc_ns=_now_ns(),
            )
            db.add(row)
            db.flush()
            return row

    def notes(self) -> list[Note]:
        """Every note and deviation, oldest first."""
        with self._transaction() as db:
            return list(
                db.scalars(select(Note).where(Note.study_id == self.study_id).order_by(Note.id))
            )

    def add_fault(
        self,
        device: str,
        code: str,
        *,
        detail: str | None = None,
        severity: str = "error",
        session_id: int | None = None,
        trial_id: int | None = None,
        log_time_ns: int | None = None,
    ) -> DeviceFault:
        """A device fault (``severity``: info, warning or error)."""
        if severity not in ("info", "warning", "error"):
            raise StudyError(f"severity is info, warning or error; got {severity!r}")
        with self._transaction() as db:
            row = DeviceFault(
                session_id=session_id,
                trial_id=trial_id,
                device=device,
                code=code,
                severity=severity,
                detail=detail,
                log_time_ns=log_time_ns,
                created_utc_ns=_now_ns(),
            )
            db.add(row)
            db.flush()
            return row

    def faults(self, session_id: int | None = None) -> list[DeviceFault]:
        """Device faults (of one session, or all), oldest first."""
        with self._transaction() as db:
            query = select(DeviceFault)
            if session_id is not None:
                query = query.where(DeviceFault.session_id == session_id)
            return list(db.scalars(query.order_by(DeviceFault.id)))

    def record_provenance(
        self,
        *,
        session_id: int | None = None,
        seeds: Mapping[str, int] | None = None,
        sim_params_sha256: str | None = None,
    ) -> Provenance:
        """Store what is producing the data: labkit version, git commit, packages, the installed
        plugins (:mod:`labkit.record.provenance`), seeds.

        ``sim_params_sha256`` is the hash of the simulated participant's parameters file
        (``--sim-params``), when a session's simulated participant drew from one.
        """
        with self._transaction() as db:
            row = Provenance(
                study_id=self.study_id,
                session_id=session_id,
                labkit_version=labkit.__version__,
                git_commit=git_commit(),
                python_version=sys.version.split()[0],
                platform=platform.platform(),
                packages={**package_versions(), **plugin_versions()},
                seeds=dict(seeds or {}),
                created_utc_ns=_now_ns(),
                sim_params_sha256=sim_params_sha256,
            )
            db.add(row)
            db.flush()
            return row

    def provenance(self) -> list[Provenance]:
        """Every provenance record, oldest first."""
        with self._transaction() as db:
            return list(
                db.scalars(
                    select(Provenance)
                    .where(Provenance.study_id == self.study_id)
                    .order_by(Provenance.id)
                )
            )


def _end_reason(value: EndReason | str) -> EndReason:
    try:
        return EndReason(value)
    except ValueError:
        raise StudyError(
            f"end_reason must be one of {', '.join(e.value for e in EndReason)}; got {value!r}"
        ) from None


def _check_text(text: str, what: str) -> str:
    """``text``, when it can be stored (UTF-8); a clear error for undecodable input bytes.

    Text from the command line that was not valid UTF-8 arrives with each bad byte as a lone
    surrogate (Python's ``surrogateescape``), which no database can store.
    """
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as error:
        bad = text[error.start]
        byte = (
            f"byte 0x{ord(bad) - 0xDC00:02x}"
            if 0xDC80 <= ord(bad) <= 0xDCFF
            else f"U+{ord(bad):04X}"
        )
        raise StudyError(
            f"{what} is not valid UTF-8 text ({byte} at character "
            f"{error.start + 1}); check the terminal's encoding (locale) and type "
            f"it again"
        ) from None
    return text


def _require_runnable(participant: Participant) -> Participant:
    code = participant.code
    if participant.status is not ParticipantStatus.ACTIVE:
        raise StudyError(
            f"participant {code!r} is {participant.status.value} "
            f"({participant.status_reason}); no session runs"
        )
    if not participant.consent:
        raise StudyError(
            f"participant {code!r} has not consented; record consent before starting a session"
        )
    return participant

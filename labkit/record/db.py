"""The study folder and its database: the ledger of everything a study ran.

A study is one folder::

    study.json      which database holds the ledger (default: study.db beside it)
    study.db        SQLite in WAL mode (or any SQLAlchemy URL given at creation)
    recordings/     one MCAP file per trial
    exports/        tidy tables written by the analysis
    reports/        reports written by the analysis
    locks/          one session lock per participant (made by the first session;
                    labkit.record.session_lock)

:class:`Ledger` is the only way labkit writes the database. Every method that changes state is
one transaction, committed before it returns, so a crash never loses a change that was
reported as made. A trial is ``running`` (with its file's path) before its first message is
recorded, and gets its file's sha256 and counts when it completes. Nothing is overwritten:
an aborted trial stays, and its rerun is a new row with ``attempt + 1``.

SQLite is opened with ``journal_mode=WAL`` and ``synchronous=NORMAL`` by default (a committed
transaction survives a process crash; a power cut may lose the last ones); ``FULL`` also
survives a power cut, at a cost measured by ``labkit bench recorder``.

Examples
--------
>>> import tempfile, pathlib
>>> from labkit.spec.protocol import bundled_protocol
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

import contextlib
import hashlib
import importlib.metadata
import json
import os
import platform
import subprocess
import sys
import time
from collections.abc import Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any, NamedTuple, TypeVar

from sqlalchemy import Engine, create_engine, event, func, select
from sqlalchemy.exc import IntegrityError, SQLAlchemyError
from sqlalchemy.orm import Session as OrmSession
from sqlalchemy.orm import sessionmaker

import labkit
from labkit.errors import RecordError, StudyError, TrialStateError
from labkit.record.models import (
    Answer,
    Block,
    Demographics,
    DeviceFault,
    EndReason,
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
from labkit.spec.participant_id import SAFE_ID, check_participant_id

__all__ = [
    "DB_FILE",
    "FOLDERS",
    "STUDY_FILE",
    "Ledger",
    "LedgerError",
    "PlannedTrial",
    "create_study",
    "file_sha256",
    "make_engine",
    "open_study",
    "upgrade",
]

STUDY_FILE = "study.json"
DB_FILE = "study.db"
#: The study folder's sub-folders.
FOLDERS = ("recordings", "exports", "reports")
_SYNCHRONOUS = ("OFF", "NORMAL", "FULL", "EXTRA")
_PACKAGES = ("numpy", "pandas", "scipy", "pingouin", "mcap", "zstandard", "lz4", "orjson",
             "sqlalchemy", "alembic", "jsonschema", "pyyaml", "pybullet", "pygame")

T = TypeVar("T")


class LedgerError(RecordError):
    """The study database refused a change (a duplicate id, a missing row)."""


class PlannedTrial(NamedTuple):
    """One trial to plan: its block's position in the order, condition, task, practice flag."""

    block: int
    condition: str
    task: str
    practice: bool = False


def _now_ns() -> int:
    return time.time_ns()


def make_engine(url: str, *, synchronous: str = "NORMAL") -> Engine:
    """A SQLAlchemy engine for ``url``; SQLite gets WAL, foreign keys and ``synchronous``."""
    synchronous = synchronous.upper()
    if synchronous not in _SYNCHRONOUS:
        raise RecordError(f"synchronous must be one of {_SYNCHRONOUS}; got {synchronous!r}")
    try:
        engine = create_engine(url)
    except (SQLAlchemyError, ImportError) as error:
        raise RecordError(f"cannot open database {url!r}: {error}") from error
    if engine.dialect.name == "sqlite":

        @event.listens_for(engine, "connect")
        def _pragmas(dbapi_connection: Any, _record: Any) -> None:
            cursor = dbapi_connection.cursor()
            cursor.execute("PRAGMA journal_mode=WAL")
            cursor.execute(f"PRAGMA synchronous={synchronous}")
            cursor.execute("PRAGMA foreign_keys=ON")
            cursor.execute("PRAGMA busy_timeout=10000")
            cursor.close()

    return engine


def upgrade(engine: Engine, revision: str = "head") -> None:
    """Run the Alembic migrations on ``engine`` up to ``revision`` (default: the latest)."""
    from alembic import command
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", str(Path(__file__).parent / "migrations"))
    try:
        with engine.begin() as connection:
            config.attributes["connection"] = connection
            command.upgrade(config, revision)
    except SQLAlchemyError as error:
        raise RecordError(f"cannot migrate the study database at {engine.url!r}: "
                          f"{error.__class__.__name__}: {getattr(error, 'orig', error)}") from error


def _protocol_text_and_hash(protocol_path: Path) -> tuple[str, str, str]:
    """(text, sha256 of the file's bytes, name), validated by the protocol loader."""
    from labkit.spec.protocol import load_protocol

    protocol = load_protocol(protocol_path)
    return protocol.text, protocol.sha256, protocol.id


def create_study(
    folder: str | os.PathLike[str],
    protocol_path: str | os.PathLike[str],
    *,
    db_url: str | None = None,
    name: str | None = None,
    synchronous: str = "NORMAL",
) -> Ledger:
    """Create a study folder: its layout, the database schema (by migration), the protocol.

    Parameters
    ----------
    folder : path-like
        A new or empty folder.
    protocol_path : path-like
        The protocol YAML; its exact text and sha256 are stored.
    db_url : str, optional
        SQLAlchemy URL of the database; default SQLite ``study.db`` in the folder.
    name : str, optional
        The study's name; default the folder's name.
    """
    folder = Path(folder)
    if folder.exists() and any(folder.iterdir()):
        raise StudyError(f"{folder} is not empty; a study is created in a new or empty folder")
    text, sha256, protocol_name = _protocol_text_and_hash(Path(protocol_path))
    existed = folder.exists()
    folder.mkdir(parents=True, exist_ok=True)
    try:
        return _lay_out(folder, text, sha256, protocol_name, db_url, name, synchronous)
    except BaseException:
        _undo_layout(folder, existed)  # the folder was empty: leave it as it was
        raise


def _lay_out(folder: Path, text: str, sha256: str, protocol_name: str, db_url: str | None,
             name: str | None, synchronous: str) -> Ledger:
    for sub in FOLDERS:
        (folder / sub).mkdir()
    url = db_url or f"sqlite:///{(folder / DB_FILE).resolve()}"
    engine = make_engine(url, synchronous=synchronous)
    upgrade(engine)
    study_name = name or folder.resolve().name
    factory = sessionmaker(engine, expire_on_commit=False)
    try:
        with factory.begin() as db:
            protocol = db.scalar(select(Protocol).where(Protocol.sha256 == sha256))
            if protocol is None:
                protocol = Protocol(sha256=sha256, name=protocol_name, content=text,
                                    created_utc_ns=_now_ns())
                db.add(protocol)
                db.flush()
            study = Study(name=study_name, protocol_id=protocol.id, created_utc_ns=_now_ns(),
                          labkit_version=labkit.__version__)
            db.add(study)
            db.flush()
            study_id = study.id
    except IntegrityError as error:
        engine.dispose()
        raise LedgerError(f"the database already holds a study named {study_name!r}; pass "
                          f"another name") from error
    settings = {"format": 1, "study": study_name, "study_id": study_id, "db_url": db_url}
    (folder / STUDY_FILE).write_text(json.dumps(settings, indent=2) + "\n")
    return Ledger(engine, folder=folder, study_id=study_id)


def _undo_layout(folder: Path, existed: bool) -> None:
    for sub in FOLDERS:
        with contextlib.suppress(OSError):
            (folder / sub).rmdir()
    for name in (STUDY_FILE, DB_FILE, f"{DB_FILE}-wal", f"{DB_FILE}-shm"):
        with contextlib.suppress(OSError):
            (folder / name).unlink()
    if not existed:
        with contextlib.suppress(OSError):
            folder.rmdir()


def open_study(folder: str | os.PathLike[str], *, synchronous: str = "NORMAL") -> Ledger:
    """Open the ledger of an existing study folder (upgrading its schema if labkit is newer)."""
    folder = Path(folder)
    settings_path = folder / STUDY_FILE
    if not settings_path.is_file():
        raise StudyError(f"{folder} is not a study folder (no {STUDY_FILE}); create one with "
                         f"`labkit study init {folder} --protocol FILE`")
    settings = json.loads(settings_path.read_text())
    url = settings.get("db_url") or f"sqlite:///{(folder / DB_FILE).resolve()}"
    engine = make_engine(url, synchronous=synchronous)
    upgrade(engine)
    return Ledger(engine, folder=folder, study_id=int(settings["study_id"]))


class Ledger:
    """The study's database: what ran, in what order, with what result.

    Get one from :func:`create_study` or :func:`open_study`. Returned rows are detached
    snapshots (plain attribute access; re-read to see later changes). Participants are named by
    their pseudonymous ``code``; sessions and trials by their integer ``id``.
    """

    def __init__(self, engine: Engine, *, folder: Path, study_id: int) -> None:
        self.engine = engine
        self.folder = folder
        self.study_id = study_id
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

    @staticmethod
    def _get(db: OrmSession, model: type[T], ident: int, kind: str) -> T:
        row = db.get(model, ident)
        if row is None:
            raise LedgerError(f"no {kind} with id {ident} in the study database")
        return row

    def _participant(self, db: OrmSession, code: str) -> Participant:
        row = db.scalar(select(Participant).where(Participant.study_id == self.study_id,
                                                  Participant.code == code))
        if row is None:
            raise StudyError(f"no participant {code!r} in this study; add them first "
                             f"(`labkit participant add`)")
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

    def add_participant(
        self,
        code: str,
        *,
        consent: bool,
        condition_order: Sequence[str],
        demographics: Mapping[str, Any] | None = None,
        enrolment_index: int | None = None,
    ) -> Participant:
        """Enrol a participant (pseudonymous ``code``) with their condition order.

        ``enrolment_index`` defaults to the next free index (0 for the first participant); it
        is what counterbalancing uses to pick the participant's order.
        """
        # The file-name safety rule (the protocol's own pattern is checked by enrolment).
        check_participant_id(code, SAFE_ID.pattern)
        with self._transaction() as db:
            # Unique ignoring case: P01 and p01 would be one person in two rows. The rule
            # makes codes ASCII, so lower() is the case-folding.
            existing = db.scalar(select(Participant).where(
                Participant.study_id == self.study_id,
                func.lower(Participant.code) == code.lower()))
            if existing is not None:
                same = "" if existing.code == code else f" as {existing.code!r} (ids ignore case)"
                raise StudyError(f"participant {code!r} is already enrolled{same}; pick another "
                                 f"code")
            if enrolment_index is None:
                highest = db.scalar(select(func.max(Participant.enrolment_index)).where(
                    Participant.study_id == self.study_id))
                enrolment_index = 0 if highest is None else highest + 1
            now = _now_ns()
            row = Participant(
                study_id=self.study_id, code=code, enrolment_index=enrolment_index,
                status=ParticipantStatus.ACTIVE, consent=bool(consent),
                consent_utc_ns=now if consent else None, condition_order=list(condition_order),
                created_utc_ns=now,
            )
            db.add(row)
            db.flush()
            if demographics is not None:
                db.add(Demographics(participant_id=row.id, data=dict(demographics)))
            return row

    def participant(self, code: str) -> Participant:
        """The participant row of ``code``."""
        with self._transaction() as db:
            return self._participant(db, code)

    def participants(self) -> list[Participant]:
        """Every participant, in enrolment order."""
        with self._transaction() as db:
            return list(db.scalars(select(Participant).where(
                Participant.study_id == self.study_id).order_by(Participant.enrolment_index)))

    def demographics(self, code: str) -> dict[str, Any] | None:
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
        with self._transaction() as db:
            row = self._participant(db, code)
            row.status, row.status_reason = status, reason
            return row

    def runnable_participant(self, code: str) -> Participant:
        """The participant ``code``, if they may take part now (active and consenting).

        Raises
        ------
        StudyError
            When they are withdrawn or excluded, or have no recorded consent.
        """
        with self._transaction() as db:
            return _require_runnable(self._participant(db, code))

    def set_consent(self, code: str, consent: bool) -> Participant:
        """Record (or revoke) a participant's consent."""
        with self._transaction() as db:
            row = self._participant(db, code)
            row.consent, row.consent_utc_ns = consent, _now_ns() if consent else None
            return row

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
            row = Session(participant_id=participant.id, seed=seed, clock_kind=clock_kind,
                          robot_backend=robot_backend, clock_anchor_utc_ns=clock_anchor_utc_ns,
                          participant_kind=participant_kind, wristband=wristband,
                          started_utc_ns=_now_ns())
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
            return list(db.scalars(select(Session).where(
                Session.participant_id == participant.id).order_by(Session.id)))

    def plan_trials(self, session_id: int, plan: Iterable[PlannedTrial | tuple]) -> list[Trial]:
        """Add the session's blocks and planned trials, in order (positions continue)."""
        items = [PlannedTrial(*p) for p in plan]
        with self._transaction() as db:
            self._get(db, Session, session_id, "session")
            blocks = {b.position: b for b in db.scalars(
                select(Block).where(Block.session_id == session_id))}
            highest = db.scalar(select(func.max(Trial.position)).where(
                Trial.session_id == session_id))
            position = 0 if highest is None else highest + 1
            rows = []
            now = _now_ns()
            for item in items:
                block = blocks.get(item.block)
                if block is None:
                    block = blocks[item.block] = Block(session_id=session_id,
                                                       position=item.block,
                                                       condition=item.condition)
                    db.add(block)
                    db.flush()
                elif block.condition != item.condition:
                    raise StudyError(f"block {item.block} is condition {block.condition!r}; "
                                     f"a trial of {item.condition!r} cannot join it")
                row = Trial(session_id=session_id, block_id=block.id, position=position,
                            attempt=1, condition=item.condition, task=item.task,
                            practice=item.practice, state=TrialState.PLANNED,
                            planned_utc_ns=now)
                db.add(row)
                rows.append(row)
                position += 1
            db.flush()
            return rows

    def blocks(self, session_id: int) -> list[Block]:
        """The session's blocks in order (position -> condition)."""
        with self._transaction() as db:
            return list(db.scalars(select(Block).where(Block.session_id == session_id)
                                   .order_by(Block.position)))

    def trials(self, code: str | None = None, *, session_id: int | None = None) -> list[Trial]:
        """Trials (every attempt), by session then position then attempt."""
        with self._transaction() as db:
            query = select(Trial).join(Session, Trial.session_id == Session.id).join(
                Participant, Session.participant_id == Participant.id).where(
                Participant.study_id == self.study_id)
            if code is not None:
                query = query.where(Participant.code == code)
            if session_id is not None:
                query = query.where(Trial.session_id == session_id)
            return list(db.scalars(query.order_by(Trial.session_id, Trial.position,
                                                  Trial.attempt)))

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
                select(Trial).join(Session, Trial.session_id == Session.id)
                .where(Session.participant_id == participant.id,
                       Trial.state.in_([TrialState.PLANNED, TrialState.RUNNING]))
                .order_by(Trial.session_id, Trial.position, Trial.attempt).limit(1)
            )

    # -- trial transitions -----------------------------------------------------------------

    def _transition(self, db: OrmSession, trial_id: int, allowed: tuple[TrialState, ...],
                    to: TrialState) -> Trial:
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
        self, trial_id: int, mcap_path: str | os.PathLike[str], *,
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
        self, trial_id: int, summary: Any, metrics: Mapping[str, float | None] | None = None,
        *, end_reason: EndReason | str,
    ) -> Trial:
        """Mark a running trial complete with its file's summary, its metrics and how it ended.

        ``summary`` is the :class:`~labkit.record.recorder.RecordingSummary` that closing
        the recorder returned; ``end_reason`` one of the :class:`EndReason` values that
        complete a trial (``goal_reached``, ``time_limit``, ``experimenter``, ``imported``).
        """
        reason = _end_reason(end_reason)
        if reason.aborts:
            raise StudyError(f"a trial that ended by {reason.value!r} is aborted, not complete; "
                             f"record it with trial_aborted()")
        if summary is None or not getattr(summary, "sha256", None):
            raise StudyError(f"completing trial {trial_id} needs its file's summary (what "
                             f"TrialRecorder.close() returned); got {summary!r}")
        with self._transaction() as db:
            row = self._transition(db, trial_id, (TrialState.RUNNING,), TrialState.COMPLETE)
            row.end_reason = reason.value
            self._store_summary(row, summary)
            row.ended_utc_ns = _now_ns()
            for measure, value in (metrics or {}).items():
                db.add(TrialMetric(trial_id=row.id, measure=measure,
                                   value=None if value is None else float(value)))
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
    def _store_summary(row: Trial, summary: Any) -> None:
        row.sha256 = summary.sha256
        row.message_counts = dict(summary.message_counts)
        row.first_log_time_ns = summary.first_log_time_ns
        row.last_log_time_ns = summary.last_log_time_ns

    def trial_aborted(
        self, trial_id: int, reason: str, *, end_reason: EndReason | str, summary: Any = None,
        retry: bool = True,
    ) -> Trial | None:
        """Mark a planned or running trial aborted; plan its rerun (returned) unless ``retry``
        is false.

        ``reason`` is the text shown to people; ``end_reason`` the :class:`EndReason` that
        aborts (``stop_button``, ``crash``, ``skipped``, ...). ``summary``: what its file holds,
        when it was closed (or recovered).
        """
        if not reason:
            raise StudyError("an aborted trial needs a reason")
        end = _end_reason(end_reason)
        if not end.aborts:
            raise StudyError(f"a trial that ended by {end.value!r} is complete, not aborted; "
                             f"record it with trial_complete()")
        with self._transaction() as db:
            row = self._transition(db, trial_id, (TrialState.PLANNED, TrialState.RUNNING),
                                   TrialState.ABORTED)
            row.abort_reason = reason
            row.end_reason = end.value
            row.ended_utc_ns = _now_ns()
            if summary is not None:
                self._store_summary(row, summary)
            if not retry:
                return None
            rerun = Trial(session_id=row.session_id, block_id=row.block_id,
                          position=row.position, attempt=row.attempt + 1, retry_of_id=row.id,
                          condition=row.condition, task=row.task, practice=row.practice,
                          state=TrialState.PLANNED, planned_utc_ns=_now_ns())
            db.add(rerun)
            db.flush()
            return rerun

    def set_metrics(self, trial_id: int, metrics: Mapping[str, float | None]) -> None:
        """Add metrics to a trial (a measure already stored is an error: never overwritten)."""
        with self._transaction() as db:
            self._get(db, Trial, trial_id, "trial")
            for measure, value in metrics.items():
                db.add(TrialMetric(trial_id=trial_id, measure=measure,
                                   value=None if value is None else float(value)))

    def metrics(self, trial_id: int) -> dict[str, float | None]:
        """The trial's metrics."""
        with self._transaction() as db:
            return {m.measure: m.value for m in db.scalars(
                select(TrialMetric).where(TrialMetric.trial_id == trial_id))}

    # -- questionnaires, notes, faults, provenance ----------------------------------------

    def add_answers(
        self,
        session_id: int,
        questionnaire: str,
        answers: Mapping[str, int],
        *,
        block_position: int | None = None,
        comment: str | None = None,
        scale_max: int = 7,
    ) -> QuestionnaireResponse:
        """Store a questionnaire's answers item by item (raw integers 1..``scale_max``)."""
        for item, value in answers.items():
            if isinstance(value, bool) or not isinstance(value, int) or not (
                    1 <= value <= scale_max):
                raise StudyError(f"answer to {item!r} must be an integer 1-{scale_max}; "
                                 f"got {value!r}")
        with self._transaction() as db:
            self._get(db, Session, session_id, "session")
            block_id = None
            if block_position is not None:
                block = db.scalar(select(Block).where(Block.session_id == session_id,
                                                      Block.position == block_position))
                if block is None:
                    raise StudyError(f"session {session_id} has no block {block_position}")
                block_id = block.id
            response = QuestionnaireResponse(
                session_id=session_id, block_id=block_id, questionnaire=questionnaire,
                comment=comment or None, submitted_utc_ns=_now_ns())
            db.add(response)
            db.flush()
            for item, value in answers.items():
                db.add(Answer(response_id=response.id, item=item, value=value))
            return response

    def answers(self, session_id: int) -> list[tuple[QuestionnaireResponse, dict[str, int]]]:
        """The session's questionnaire responses with their answers, in submission order."""
        with self._transaction() as db:
            responses = list(db.scalars(select(QuestionnaireResponse).where(
                QuestionnaireResponse.session_id == session_id)
                .order_by(QuestionnaireResponse.id)))
            return [(r, {a.item: a.value for a in db.scalars(
                select(Answer).where(Answer.response_id == r.id).order_by(Answer.id))})
                for r in responses]

    def add_note(
        self, text: str, *, kind: str = "note", session_id: int | None = None,
        trial_id: int | None = None,
    ) -> Note:
        """An experimenter's note, or (``kind="deviation"``) a deviation from the protocol."""
        if kind not in ("note", "deviation"):
            raise StudyError(f"a note's kind is 'note' or 'deviation'; got {kind!r}")
        with self._transaction() as db:
            row = Note(study_id=self.study_id, session_id=session_id, trial_id=trial_id,
                       kind=kind, text=text, created_utc_ns=_now_ns())
            db.add(row)
            db.flush()
            return row

    def notes(self) -> list[Note]:
        """Every note and deviation, oldest first."""
        with self._transaction() as db:
            return list(db.scalars(select(Note).where(Note.study_id == self.study_id)
                                   .order_by(Note.id)))

    def add_fault(
        self, device: str, code: str, *, detail: str | None = None, severity: str = "error",
        session_id: int | None = None, trial_id: int | None = None,
        log_time_ns: int | None = None,
    ) -> DeviceFault:
        """A device fault (``severity``: info, warning or error)."""
        if severity not in ("info", "warning", "error"):
            raise StudyError(f"severity is info, warning or error; got {severity!r}")
        with self._transaction() as db:
            row = DeviceFault(session_id=session_id, trial_id=trial_id, device=device, code=code,
                              severity=severity, detail=detail, log_time_ns=log_time_ns,
                              created_utc_ns=_now_ns())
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
        self, *, session_id: int | None = None, seeds: Mapping[str, int] | None = None
    ) -> Provenance:
        """Store what is producing the data: labkit version, git commit, packages, seeds."""
        with self._transaction() as db:
            row = Provenance(
                study_id=self.study_id, session_id=session_id,
                labkit_version=labkit.__version__, git_commit=_git_commit(),
                python_version=sys.version.split()[0], platform=platform.platform(),
                packages=_package_versions(), seeds=dict(seeds or {}),
                created_utc_ns=_now_ns(),
            )
            db.add(row)
            db.flush()
            return row

    def provenance(self) -> list[Provenance]:
        """Every provenance record, oldest first."""
        with self._transaction() as db:
            return list(db.scalars(select(Provenance).where(
                Provenance.study_id == self.study_id).order_by(Provenance.id)))


def _end_reason(value: EndReason | str) -> EndReason:
    try:
        return EndReason(value)
    except ValueError:
        raise StudyError(f"end_reason must be one of {', '.join(e.value for e in EndReason)}; "
                         f"got {value!r}") from None


def _require_runnable(participant: Participant) -> Participant:
    code = participant.code
    if participant.status is not ParticipantStatus.ACTIVE:
        raise StudyError(f"participant {code!r} is {participant.status.value} "
                         f"({participant.status_reason}); no session runs")
    if not participant.consent:
        raise StudyError(f"participant {code!r} has not consented; record consent "
                         f"before starting a session")
    return participant


def _git_commit() -> str | None:
    """The commit of the labkit source tree, when it is a git checkout; else ``None``."""
    source = Path(labkit.__file__).resolve().parents[1]
    try:
        result = subprocess.run(["git", "-C", str(source), "rev-parse", "HEAD"],
                                capture_output=True, text=True, timeout=5, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    commit = result.stdout.strip()
    return commit if result.returncode == 0 and len(commit) == 40 else None


def _package_versions() -> dict[str, str]:
    versions = {}
    for name in _PACKAGES:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            continue
    return versions


def file_sha256(path: str | os.PathLike[str]) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()

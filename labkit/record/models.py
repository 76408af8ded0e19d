"""The study database's tables (SQLAlchemy 2 ORM): the ledger of everything a study ran.

The schema is created and upgraded only by the Alembic migrations in
``labkit/record/migrations/`` (a test checks they match these models). Times of ledger events
(``*_utc_ns``) are wall-clock UTC nanoseconds since the Unix epoch; log times of recorded
messages (``*_log_time_ns``) are on the session clock. Nothing is deleted or overwritten: a
trial rerun after an abort is a new row with ``attempt + 1``.

Tables
------
``study``            one row per study folder; its current protocol.
``protocol``         protocol text and sha256 (a study may amend its protocol: one row each).
``participant``      pseudonymous code, status (active / withdrawn / excluded + reason),
                     consent, enrolment index, condition order.
``demographics``     kept apart from the participant row (one row per participant).
``session``          seed, clock kind, robot backend, wristband (``sim`` or its port), start / end.
``block``            the counterbalanced order: position -> condition, per session.
``trial``            planned -> running -> complete | aborted (+ reason); how it ended
                     (``end_reason``, one of :class:`EndReason`); practice; attempt; MCAP path,
                     sha256, per-channel counts, first / last log time, nominal rate;
                     ``degraded`` (a device fault that did not stop it).
``trial_metric``     (trial, measure) -> value.
``questionnaire_response`` / ``answer``  a questionnaire after a block, item by item (raw 1-7),
                     and its free-text comment.
``note``             experimenter notes and protocol deviations.
``device_fault``     faults reported by devices.
``provenance``       labkit version, git commit, package versions, seeds, per session.
``erasure``          the tombstone of a participant whose data was erased at withdrawal (the
                     protocol's ``enrolment.on_withdrawal: erase``): who, when, what went.
                     The one deliberate deletion: their recordings, answers, demographics and
                     per-trial measures are gone, the ledger's rows of what ran stay.
"""

from __future__ import annotations

import enum

from sqlalchemy import (
    JSON,
    BigInteger,
    Boolean,
    Enum,
    Float,
    ForeignKey,
    Integer,
    String,
    Text,
    UniqueConstraint,
    false,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column

from labkit.json_value import JsonValue

__all__ = [
    "Answer",
    "Base",
    "Block",
    "Demographics",
    "DeviceFault",
    "EndReason",
    "Erasure",
    "Note",
    "Participant",
    "ParticipantStatus",
    "Protocol",
    "Provenance",
    "QuestionnaireResponse",
    "Session",
    "Study",
    "Trial",
    "TrialMetric",
    "TrialState",
]


class Base(DeclarativeBase):
    """Declarative base of the study database."""


class ParticipantStatus(enum.StrEnum):
    """Whether a participant's data is in the study."""

    ACTIVE = "active"
    WITHDRAWN = "withdrawn"
    EXCLUDED = "excluded"


class TrialState(enum.StrEnum):
    """A trial's life: planned -> running -> complete | aborted."""

    PLANNED = "planned"
    RUNNING = "running"
    COMPLETE = "complete"
    ABORTED = "aborted"


class EndReason(enum.StrEnum):
    """How a trial ended: the ledger's ``trial.end_reason`` and the exports' column.

    The first two are the protocol's own ends; ``experimenter`` is the experimenter ending a
    trial at the terminal (a complete trial, e.g. a familiarisation the participant is done
    with). Every other reason marks the trial ``aborted``.
    """

    GOAL_REACHED = "goal_reached"  #: the true goal within the task's tolerance
    TIME_LIMIT = "time_limit"  #: the task's (or familiarisation's) time limit
    EXPERIMENTER = "experimenter"  #: ended by the experimenter's key
    STOP_BUTTON = "stop_button"  #: the participant's stop button (Esc on the keyboard)
    DEADLINE_MISSED = "deadline_missed"  #: the control loop broke the protocol's deadline rule
    JOYSTICK_LOST = "joystick_lost"  #: the joystick stayed disconnected too long
    CRASH = "crash"  #: the process ended during the trial (found at resume)
    INTERRUPTED = "interrupted"  #: Ctrl-C or SIGTERM during the trial
    ERROR = "error"  #: an exception in the loop or a device
    SKIPPED = "skipped"  #: not run: the experimenter skipped it, with a reason
    WITHDRAWN = "withdrawn"  #: the participant withdrew while it ran
    EXCLUDED = "excluded"  #: the participant was excluded while it ran
    IMPORTED = "imported"  #: imported from a study that did not record its end

    @property
    def aborts(self) -> bool:
        """Whether a trial that ended this way is ``aborted`` (not a protocol end)."""
        return self not in _COMPLETE_ENDS


_COMPLETE_ENDS = frozenset(
    {EndReason.GOAL_REACHED, EndReason.TIME_LIMIT, EndReason.EXPERIMENTER, EndReason.IMPORTED}
)


def _enum(cls: type[enum.Enum], name: str) -> Enum:
    # Stored as the values (lower-case strings), with a CHECK constraint on every backend.
    return Enum(
        cls,
        name=name,
        values_callable=lambda e: [m.value for m in e],
        native_enum=False,
        create_constraint=True,
        validate_strings=True,
        length=16,
    )


class Protocol(Base):
    """A protocol's exact text and its SHA-256 (hex of the UTF-8 bytes)."""

    __tablename__ = "protocol"
    id: Mapped[int] = mapped_column(primary_key=True)
    sha256: Mapped[str] = mapped_column(String(64), unique=True)
    name: Mapped[str] = mapped_column(String(200))
    content: Mapped[str] = mapped_column(Text)
    created_utc_ns: Mapped[int] = mapped_column(BigInteger)


class Study(Base):
    """One study (one study folder)."""

    __tablename__ = "study"
    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    protocol_id: Mapped[int] = mapped_column(ForeignKey("protocol.id"))
    created_utc_ns: Mapped[int] = mapped_column(BigInteger)
    labkit_version: Mapped[str] = mapped_column(String(50))


class Participant(Base):
    """A participant, by pseudonymous code only (no names anywhere in the database)."""

    __tablename__ = "participant"
    __table_args__ = (
        UniqueConstraint("study_id", "code"),
        UniqueConstraint("study_id", "enrolment_index"),
    )
    id: Mapped[int] = mapped_column(primary_key=True)
    study_id: Mapped[int] = mapped_column(ForeignKey("study.id"))
    code: Mapped[str] = mapped_column(String(64))
    enrolment_index: Mapped[int] = mapped_column(Integer)
    status: Mapped[ParticipantStatus] = mapped_column(
        _enum(ParticipantStatus, "participant_status"), default=ParticipantStatus.ACTIVE
    )
    status_reason: Mapped[str | None] = mapped_column(Text)
    consent: Mapped[bool] = mapped_column(Boolean)
    consent_utc_ns: Mapped[int | None] = mapped_column(BigInteger)
    #: Conditions in the order this participant runs them (the counterbalancing's row).
    condition_order: Mapped[list[str]] = mapped_column(JSON)
    #: The ``participant.id`` of the withdrawn or excluded participant whose condition order
    #: this one took over (a plain column: see the migration that added it).
    replaces_id: Mapped[int | None] = mapped_column(Integer)
    #: The participant's level of the protocol's between-subjects factor (``None``: the
    #: protocol has none); allocated at enrolment, as the condition order is.
    between_level: Mapped[str | None] = mapped_column(String(64))
    created_utc_ns: Mapped[int] = mapped_column(BigInteger)


class Demographics(Base):
    """A participant's demographics, apart from the participant row."""

    __tablename__ = "demographics"
    participant_id: Mapped[int] = mapped_column(ForeignKey("participant.id"), primary_key=True)
    #: Answers as given (e.g. ``{"age_years": 27, "gender": "f", "handedness": "right"}``).
    data: Mapped[dict[str, JsonValue]] = mapped_column(JSON)


class Session(Base):
    """One sitting of a participant."""

    __tablename__ = "session"
    id: Mapped[int] = mapped_column(primary_key=True)
    participant_id: Mapped[int] = mapped_column(ForeignKey("participant.id"))
    seed: Mapped[int] = mapped_column(BigInteger)
    #: ``wall`` or ``virtual`` (see :mod:`labkit.clock`).
    clock_kind: Mapped[str] = mapped_column(String(16))
    robot_backend: Mapped[str] = mapped_column(String(64))
    #: ``human`` or ``sim`` (a simulated participant); None in sessions recorded before it was.
    participant_kind: Mapped[str | None] = mapped_column(String(16))
    #: Where the haptic prompts went: ``sim`` (the twin) or the serial port (``PORT@BAUD``).
    wristband: Mapped[str] = mapped_column(String(200), default="sim", server_default="sim")
    #: The session clock's UTC anchor, nanoseconds.
    clock_anchor_utc_ns: Mapped[int | None] = mapped_column(BigInteger)
    started_utc_ns: Mapped[int] = mapped_column(BigInteger)
    ended_utc_ns: Mapped[int | None] = mapped_column(BigInteger)


class Block(Base):
    """One condition's block in a session; ``position`` is its place in the order, from 0."""

    __tablename__ = "block"
    __table_args__ = (UniqueConstraint("session_id", "position"),)
    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[int] = mapped_column(ForeignKey("session.id"))
    position: Mapped[int] = mapped_column(Integer)
    condition: Mapped[str] = mapped_column(String(64))


class Trial(Base):
    """One attempt at one planned trial.

    ``position`` orders the session's trials (from 0); a rerun after an abort keeps the position
    and gets ``attempt + 1`` and ``retry_of_id`` pointing at the aborted row.
    """

    __tablename__ = "trial"
    __table_args__ = (UniqueConstraint("session_id", "position", "attempt"),)
    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[int] = mapped_column(ForeignKey("session.id"))
    block_id: Mapped[int] = mapped_column(ForeignKey("block.id"))
    position: Mapped[int] = mapped_column(Integer)
    attempt: Mapped[int] = mapped_column(Integer, default=1)
    retry_of_id: Mapped[int | None] = mapped_column(ForeignKey("trial.id"))
    condition: Mapped[str] = mapped_column(String(64))
    task: Mapped[str] = mapped_column(String(64))
    practice: Mapped[bool] = mapped_column(Boolean, default=False)
    state: Mapped[TrialState] = mapped_column(
        _enum(TrialState, "trial_state"), default=TrialState.PLANNED
    )
    abort_reason: Mapped[str | None] = mapped_column(Text)
    #: How the trial ended (an :class:`EndReason` value); ``None`` while planned or running.
    #: Checked by the ledger, stored as text so that a new reason needs no migration.
    end_reason: Mapped[str | None] = mapped_column(String(32))
    #: A device fault that did not stop the trial happened during it (a wristband fault: a
    #: refused or lost prompt, a fail-safe, a reset, a lost link); the faults are in
    #: ``device_fault``.
    degraded: Mapped[bool] = mapped_column(Boolean, default=False, server_default=false())
    planned_utc_ns: Mapped[int] = mapped_column(BigInteger)
    started_utc_ns: Mapped[int | None] = mapped_column(BigInteger)
    ended_utc_ns: Mapped[int | None] = mapped_column(BigInteger)
    #: The MCAP file, relative to the study folder.
    mcap_path: Mapped[str | None] = mapped_column(String(500))
    sha256: Mapped[str | None] = mapped_column(String(64))
    #: Messages per topic in the file (``{"/robot/state": 12000, ...}``).
    message_counts: Mapped[dict[str, int] | None] = mapped_column(JSON)
    first_log_time_ns: Mapped[int | None] = mapped_column(BigInteger)
    last_log_time_ns: Mapped[int | None] = mapped_column(BigInteger)
    #: Nominal control rate of the trial, hertz (the audit's gap check uses it).
    nominal_rate_hz: Mapped[float | None] = mapped_column(Float)

    @property
    def complete(self) -> bool:
        """Whether this attempt completed (``state`` is ``complete``)."""
        return self.state is TrialState.COMPLETE


class TrialMetric(Base):
    """One per-trial measure (``interaction_time_s``, ``distractor_score``, ...)."""

    __tablename__ = "trial_metric"
    __table_args__ = (UniqueConstraint("trial_id", "measure"),)
    id: Mapped[int] = mapped_column(primary_key=True)
    trial_id: Mapped[int] = mapped_column(ForeignKey("trial.id"))
    measure: Mapped[str] = mapped_column(String(100))
    value: Mapped[float | None] = mapped_column(Float)


class QuestionnaireResponse(Base):
    """A questionnaire filled in after a block; its items are :class:`Answer` rows."""

    __tablename__ = "questionnaire_response"
    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[int] = mapped_column(ForeignKey("session.id"))
    block_id: Mapped[int | None] = mapped_column(ForeignKey("block.id"))
    questionnaire: Mapped[str] = mapped_column(String(100))
    comment: Mapped[str | None] = mapped_column(Text)
    submitted_utc_ns: Mapped[int] = mapped_column(BigInteger)


class Answer(Base):
    """One questionnaire item's raw answer (1-7 on the paper's Likert scale); ``None`` when the
    participant preferred not to answer (only where the protocol offers it)."""

    __tablename__ = "answer"
    __table_args__ = (UniqueConstraint("response_id", "item"),)
    id: Mapped[int] = mapped_column(primary_key=True)
    response_id: Mapped[int] = mapped_column(ForeignKey("questionnaire_response.id"))
    item: Mapped[str] = mapped_column(String(100))
    value: Mapped[int | None] = mapped_column(Integer)


class Note(Base):
    """An experimenter's note or a protocol deviation (``kind``)."""

    __tablename__ = "note"
    id: Mapped[int] = mapped_column(primary_key=True)
    study_id: Mapped[int] = mapped_column(ForeignKey("study.id"))
    session_id: Mapped[int | None] = mapped_column(ForeignKey("session.id"))
    trial_id: Mapped[int | None] = mapped_column(ForeignKey("trial.id"))
    kind: Mapped[str] = mapped_column(String(16))  # "note", "deviation" or "shown"
    text: Mapped[str] = mapped_column(Text)
    created_utc_ns: Mapped[int] = mapped_column(BigInteger)


class DeviceFault(Base):
    """A fault a device reported (also on the trial file's ``/device/status``)."""

    __tablename__ = "device_fault"
    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[int | None] = mapped_column(ForeignKey("session.id"))
    trial_id: Mapped[int | None] = mapped_column(ForeignKey("trial.id"))
    device: Mapped[str] = mapped_column(String(64))
    code: Mapped[str] = mapped_column(String(64))
    severity: Mapped[str] = mapped_column(String(16))
    detail: Mapped[str | None] = mapped_column(Text)
    #: When it happened on the session clock, nanoseconds (None when not on a trial).
    log_time_ns: Mapped[int | None] = mapped_column(BigInteger)
    created_utc_ns: Mapped[int] = mapped_column(BigInteger)


class Provenance(Base):
    """What produced the data: code version, packages, seeds."""

    __tablename__ = "provenance"
    id: Mapped[int] = mapped_column(primary_key=True)
    study_id: Mapped[int] = mapped_column(ForeignKey("study.id"))
    session_id: Mapped[int | None] = mapped_column(ForeignKey("session.id"))
    labkit_version: Mapped[str] = mapped_column(String(50))
    git_commit: Mapped[str | None] = mapped_column(String(64))
    python_version: Mapped[str] = mapped_column(String(100))
    platform: Mapped[str] = mapped_column(String(200))
    #: Installed versions of the packages labkit depends on, and the installed plugins
    #: (``"labkit.channels:audio": "labkit-plugin-audio 0.1.0"``; labkit.record.provenance).
    packages: Mapped[dict[str, str]] = mapped_column(JSON)
    #: Seeds in use (``{"session": 7, ...}``).
    seeds: Mapped[dict[str, int]] = mapped_column(JSON)
    created_utc_ns: Mapped[int] = mapped_column(BigInteger)
    #: sha256 of the simulated participant's parameters file (``--sim-params``), if one was
    #: used (migration 0006).
    sim_params_sha256: Mapped[str | None] = mapped_column(String(64), nullable=True)


class Erasure(Base):
    """A tombstone: participant ``participant_id``'s data was erased at ``erased_utc_ns``.

    Their recordings (MCAP files and what lies beside them), questionnaire answers and
    comments, demographics and per-trial measures are deleted; the participant row, the
    sessions, blocks and trials (what ran, with the files' hashes) and the notes stay, so the
    counterbalancing and the audit still account for them (migration 0008).
    """

    __tablename__ = "erasure"
    id: Mapped[int] = mapped_column(primary_key=True)
    participant_id: Mapped[int] = mapped_column(ForeignKey("participant.id"), unique=True)
    erased_utc_ns: Mapped[int] = mapped_column(BigInteger)
    #: Trial recordings deleted (MCAP files; a recovered copy or a memory file beside one is
    #: deleted with it and not counted).
    recordings: Mapped[int] = mapped_column(Integer)
    #: Questionnaire answers deleted (items, not questionnaires).
    answers: Mapped[int] = mapped_column(Integer)

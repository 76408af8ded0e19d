"""The session ledger as the experimenter reads it: who ran what, in which order, how far.

:func:`study_status` is what ``labkit session status --json`` prints; the CLI draws the same
data as rich tables.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import TypedDict

from labkit.record.ledger import Ledger
from labkit.record.models import Note, Participant, ParticipantStatus, Trial
from labkit.record.numbering import plan_progress, trial_numbers
from labkit.study.counterbalance import cycle_length, order_rows
from labkit.study.enrolment import study_protocol

__all__ = [
    "ConditionRow",
    "ParticipantRow",
    "ProgressRow",
    "StudyStatus",
    "TrialRow",
    "study_status",
]


class TrialRow(TypedDict):
    """One trial of a participant in :func:`study_status`."""

    trial: int
    number: int | None
    condition: str
    task: str
    practice: bool
    attempt: int
    state: str
    end_reason: str | None
    abort_reason: str | None
    duration_s: float | None


class ProgressRow(TypedDict):
    """How far a participant is (:class:`labkit.record.numbering.PlanProgress`'s fields)."""

    done: int
    total: int
    practice_done: int
    practice_total: int


class ConditionRow(TypedDict):
    """One condition of a participant's order in :func:`study_status`."""

    condition: str
    trials_done: int
    trials_total: int
    questionnaire_answered: bool
    answers: int


class ParticipantRow(TypedDict):
    """One participant in :func:`study_status`."""

    id: str
    status: str
    status_reason: str | None
    consent: bool
    order: list[str]
    group: str | None
    replaces: str | None
    counted: bool
    progress: ProgressRow
    conditions: list[ConditionRow]
    notes: int
    deviations: int
    trials: list[TrialRow]


class StudyStatus(TypedDict):
    """What :func:`study_status` returns (``labkit session status --json``)."""

    balanced: bool
    balance_note: str
    participants: list[ParticipantRow]


def _duration_s(trial: Trial) -> float | None:
    """Recorded span of the trial's file (log times), else its wall-clock span, in seconds."""
    if trial.first_log_time_ns is not None and trial.last_log_time_ns is not None:
        return (trial.last_log_time_ns - trial.first_log_time_ns) / 1e9
    if trial.started_utc_ns is not None and trial.ended_utc_ns is not None:
        return (trial.ended_utc_ns - trial.started_utc_ns) / 1e9
    return None


def _conditions(
    ledger: Ledger, participant: Participant, trials: list[Trial]
) -> list[ConditionRow]:
    """Per condition of the participant's order: its trials complete and its questionnaire.

    A condition's questionnaire counts as answered once a response for one of its blocks is
    stored (a half-answered one is never stored); ``answers`` counts the answers given in it,
    "prefer not to answer" included.
    """
    answered: dict[int, int] = {}
    blocks: dict[int, str] = {}
    for session in ledger.sessions(participant.code):
        blocks.update({b.id: b.condition for b in ledger.blocks(session.id)})
        for response, answers in ledger.answers(session.id):
            if response.block_id is not None:
                answered[response.block_id] = answered.get(response.block_id, 0) + len(answers)
    rows: list[ConditionRow] = []
    for condition in participant.condition_order:
        own = [t for t in trials if t.condition == condition]
        progress = plan_progress(own)
        given = [n for block, n in answered.items() if blocks.get(block) == condition]
        rows.append(
            {
                "condition": condition,
                "trials_done": progress.done,
                "trials_total": progress.total,
                "questionnaire_answered": bool(given),
                "answers": sum(given),
            }
        )
    return rows


def _own_notes(notes: Sequence[Note], participant: Participant, sessions: set[int]) -> list[Note]:
    """The notes and deviations about a participant: attached to one of their sessions, or
    written as ``[code] ...`` (as ``labkit note`` and the session's prompt write them)."""
    tag = f"[{participant.code}]"
    return [n for n in notes if n.session_id in sessions or n.text.startswith(tag)]


def _whole_cycles(counted: Sequence[Participant], conditions: list[str], scheme: str) -> bool:
    """Whether the counted participants' orders are whole cycles: each row equally often."""
    if not counted or len(conditions) == 1:
        return True
    if scheme == "random":
        return False
    rows = [tuple(conditions[i] for i in row) for row in order_rows(len(conditions), scheme)]
    if len(counted) % len(rows):
        return False
    per_row = len(counted) // len(rows)
    seen = Counter(tuple(p.condition_order) for p in counted)
    return all(seen[row] == per_row for row in rows)


def study_status(ledger: Ledger, code: str | None = None) -> StudyStatus:
    """The ledger of the study (or of one participant) as plain JSON-ready values.

    Returns
    -------
    dict
        ``{"balanced": bool, "balance_note": str, "participants": [{"id", "status",
        "status_reason", "consent", "order", "replaces", "counted", "progress": {"done",
        "total", "practice_done", "practice_total"}, "conditions": [{"condition",
        "trials_done", "trials_total", "questionnaire_answered", "answers"}], "notes",
        "deviations", "trials": [{"trial", "number", "condition", "task", "practice",
        "attempt", "state", "end_reason", "abort_reason", "duration_s"}]}]}``.
        ``progress`` counts planned trials (not attempts), practice apart, as the session's
        banner does; ``conditions`` follows the participant's order, saying of each whether
        its questionnaire was answered; ``notes`` and ``deviations`` count the experimenter's
        notes and the recorded deviations about the participant.
        ``trial`` is the ledger's trial id; ``number`` the participant's own trial number
        (1 to n in plan order, as the session's screen says "trial 3 of 16"; every attempt
        keeps it), ``None`` for a practice trial.
        ``balanced`` says whether the participants who count (active: not withdrawn or
        excluded) complete whole cycles of the counterbalancing scheme, each order equally
        often; ``balance_note`` says why not. ``replaces``: whose order a participant took
        over. ``group`` is the participant's level of the between-subjects factor (``None``
        without one); with one, ``balanced`` needs every group to complete whole cycles on its
        own, the groups of equal size.
    """
    protocol = study_protocol(ledger)
    if code is not None:
        ledger.participant(code)  # "no participant ..." rather than an empty table
    participants = ledger.participants()
    conditions = list(protocol.counterbalancing.conditions or protocol.condition_ids)
    scheme = protocol.counterbalancing.scheme
    # Only those who count: withdrawn and excluded participants' orders are open for others.
    counted = [p for p in participants if p.status is ParticipantStatus.ACTIVE]
    left = len(participants) - len(counted)
    apart = f" ({left} withdrawn or excluded not counted)" if left else ""
    between = protocol.between_factor
    if between is not None:
        groups = {
            level: [p for p in counted if p.between_level == level] for level in between.level_ids
        }
        sizes = ", ".join(f"{len(g)} {level}" for level, g in groups.items())
        balanced = len({len(g) for g in groups.values()}) == 1 and all(
            _whole_cycles(g, conditions, scheme) for g in groups.values()
        )
        apart += f"; {between.id}: {sizes}"
    else:
        balanced = _whole_cycles(counted, conditions, scheme)
    if balanced:
        note = f"{len(counted)} participants complete whole cycles of the {scheme} design{apart}"
    elif between is not None and scheme != "random":
        cycle = cycle_length(len(conditions), scheme)
        note = (
            f"{len(counted)} counted participant(s) are not whole cycles of the {scheme} "
            f"design's {cycle} orders in every group of equal size{apart}: enrol until each "
            f"group has a multiple of {cycle}"
        )
    elif scheme == "random":
        note = "random orders are not balanced by construction"
    else:
        cycle = cycle_length(len(conditions), scheme)
        missing = cycle - len(counted) % cycle if len(counted) % cycle else 0
        more = (
            f"enrol {missing} more for a balanced study"
            if missing
            else "their orders are not whole cycles (refill the withdrawn orders)"
        )
        note = (
            f"{len(counted)} counted participant(s){apart} do not complete whole cycles of "
            f"the {scheme} design's {cycle} orders: {more}"
        )
    codes = {p.id: p.code for p in participants}
    notes = ledger.notes()
    rows: list[ParticipantRow] = []
    for participant in participants:
        if code is not None and participant.code != code:
            continue
        rows_of = ledger.trials(participant.code)
        numbers = trial_numbers(rows_of)
        trials: list[TrialRow] = [
            {
                "trial": t.id,
                "number": numbers[t.id].number,
                "condition": t.condition,
                "task": t.task,
                "practice": bool(t.practice),
                "attempt": t.attempt,
                "state": t.state.value,
                "end_reason": t.end_reason,
                "abort_reason": t.abort_reason,
                "duration_s": _duration_s(t),
            }
            for t in rows_of
        ]
        progress = plan_progress(rows_of)
        sessions = {session.id for session in ledger.sessions(participant.code)}
        own_notes = _own_notes(notes, participant, sessions)
        rows.append(
            {
                "id": participant.code,
                "status": participant.status.value,
                "status_reason": participant.status_reason,
                "consent": bool(participant.consent),
                "order": list(participant.condition_order),
                "group": participant.between_level,
                "replaces": codes.get(participant.replaces_id) if participant.replaces_id else None,
                "counted": participant.status is ParticipantStatus.ACTIVE,
                "progress": {
                    "done": progress.done,
                    "total": progress.total,
                    "practice_done": progress.practice_done,
                    "practice_total": progress.practice_total,
                },
                "conditions": _conditions(ledger, participant, rows_of),
                "notes": sum(n.kind == "note" for n in own_notes),
                "deviations": sum(n.kind == "deviation" for n in own_notes),
                "trials": trials,
            }
        )
    return {"balanced": balanced, "balance_note": note, "participants": rows}

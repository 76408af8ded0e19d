"""Enrolment: a participant joins the study with a counterbalanced condition order.

The order is fixed at enrolment, from the protocol's counterbalancing scheme and the
participant's enrolment index (0 for the first), and stored in the ledger, so every later
session of that participant runs the same order and ``session status`` can check the balance.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from labkit.errors import StudyError
from labkit.record.db import Ledger
from labkit.record.models import Note, Participant, ParticipantStatus, TrialState
from labkit.spec.participant_id import check_participant_id
from labkit.spec.protocol import Protocol, parse_protocol
from labkit.study.counterbalance import condition_order

__all__ = ["DEMOGRAPHIC_FIELDS", "add_note", "enrol", "set_status", "study_protocol"]

#: Demographic fields the CLI asks for; kept in their own table, apart from the data.
DEMOGRAPHIC_FIELDS = ("age", "gender", "handedness", "robot_experience", "ar_experience")


def study_protocol(ledger: Ledger) -> Protocol:
    """The study's protocol, parsed from the exact text stored in its ledger."""
    row = ledger.protocol()
    return parse_protocol(row.content, f"{ledger.folder}/<protocol {row.sha256[:12]}>")


def enrol(
    ledger: Ledger,
    code: str,
    *,
    consent: bool,
    demographics: Mapping[str, Any] | None = None,
    protocol: Protocol | None = None,
) -> Participant:
    """Enrol participant ``code`` with the next counterbalanced condition order.

    Parameters
    ----------
    ledger : Ledger
        The study's ledger.
    code : str
        Pseudonymous participant id (for example ``P07``); never a name. It must match the
        protocol's ``enrolment.id_pattern`` and be new to the study ignoring case.
    consent : bool
        Whether informed consent was given. Without it nobody is enrolled
        (:class:`~labkit.errors.StudyError`): no session may run without informed consent.
    demographics : mapping, optional
        Kept in the ledger's separate demographics table; empty values are dropped.
    protocol : Protocol, optional
        The study's protocol, when the caller has parsed it already.

    Returns
    -------
    Participant
        The new row, with ``enrolment_index`` and ``condition_order``.
    """
    if not consent:
        raise StudyError(f"{code} was not enrolled: no session may run without informed "
                         f"consent (enrol again with --consent once given)")
    protocol = protocol or study_protocol(ledger)
    check_participant_id(code, protocol.enrolment.id_pattern)
    index = max((p.enrolment_index for p in ledger.participants()), default=-1) + 1
    scheme = protocol.counterbalancing
    conditions = scheme.conditions or protocol.condition_ids
    order = condition_order(list(conditions), index, scheme.scheme, seed=scheme.seed or 0)
    kept = {k: v for k, v in (demographics or {}).items() if v not in (None, "")}
    return ledger.add_participant(code, consent=consent, condition_order=order,
                                  demographics=kept or None, enrolment_index=index)


def set_status(ledger: Ledger, code: str, status: str, reason: str) -> Participant:
    """Mark a participant ``withdrawn`` or ``excluded``; their data is kept and marked.

    The change is also recorded as a deviation from the protocol (a ``deviation`` note on the
    participant's latest session), as a report of the study must show it.
    """
    if status not in (ParticipantStatus.WITHDRAWN.value, ParticipantStatus.EXCLUDED.value):
        raise StudyError(f"status must be 'withdrawn' or 'excluded'; got {status!r}")
    if not reason or not reason.strip():
        raise StudyError(f"marking {code!r} {status} needs a reason (--reason '...')")
    row = ledger.set_participant_status(code, status, reason)
    add_note(ledger, code, f"participant {code} {status}: {reason}", deviation=True,
             prefix=False)
    return row


def add_note(ledger: Ledger, code: str, text: str, *, deviation: bool = False,
             prefix: bool = True) -> Note:
    """An experimenter's note (or a deviation) about participant ``code``.

    It attaches to the participant's latest session and, while one of their trials is
    running, to that trial; ``prefix`` starts the text with ``[code]``.
    """
    ledger.participant(code)  # a clear error for an unknown id
    sessions = ledger.sessions(code)
    running = [t for t in ledger.trials(code) if t.state is TrialState.RUNNING]
    return ledger.add_note(f"[{code}] {text}" if prefix else text,
                           kind="deviation" if deviation else "note",
                           session_id=sessions[-1].id if sessions else None,
                           trial_id=running[-1].id if running else None)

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
from labkit.record.models import Participant, ParticipantStatus
from labkit.spec.participant_id import check_participant_id
from labkit.spec.protocol import Protocol, parse_protocol
from labkit.study.counterbalance import condition_order

__all__ = ["DEMOGRAPHIC_FIELDS", "enrol", "set_status", "study_protocol"]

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
        Whether informed consent was given; no session runs without it.
    demographics : mapping, optional
        Kept in the ledger's separate demographics table; empty values are dropped.
    protocol : Protocol, optional
        The study's protocol, when the caller has parsed it already.

    Returns
    -------
    Participant
        The new row, with ``enrolment_index`` and ``condition_order``.
    """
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
    """Mark a participant ``withdrawn`` or ``excluded``; their data is kept and marked."""
    if status not in (ParticipantStatus.WITHDRAWN.value, ParticipantStatus.EXCLUDED.value):
        raise StudyError(f"status must be 'withdrawn' or 'excluded'; got {status!r}")
    if not reason or not reason.strip():
        raise StudyError(f"marking {code!r} {status} needs a reason (--reason '...')")
    return ledger.set_participant_status(code, status, reason)

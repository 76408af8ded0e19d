"""Enrolment: a participant joins the study with a counterbalanced condition order.

The order is fixed at enrolment, from the protocol's counterbalancing scheme and the
participant's enrolment index (0 for the first), and stored in the ledger, so every later
session of that participant runs the same order and ``session status`` can check the balance.

With the protocol's ``enrolment.replace_withdrawn`` (default true) the next enrolment after a
withdrawal or exclusion takes over that participant's order (the earliest one not yet taken
over), and the ledger records whom it replaces (``participant.replaces_id``), so the design
stays complete among the participants who count; the replacement also takes over their
level of the between-subjects factor. A fresh enrolment of a protocol with a between factor
is allocated a level by permuted blocks, and its counterbalancing row is counted within that
level's group (:mod:`labkit.study.allocation`). Demographics are checked against the
protocol's ``enrolment.demographics`` choices.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from labkit.errors import ProtocolError, StudyError
from labkit.protocol.model import Protocol, parse_protocol
from labkit.protocol.participant_id import (
    ParticipantIdError,
    check_participant_id,
    name_likeness,
)
from labkit.record.ledger import Ledger
from labkit.record.models import Note, Participant, ParticipantStatus, TrialState
from labkit.study.allocation import protocol_slot
from labkit.study.counterbalance import condition_order

__all__ = [
    "DEMOGRAPHIC_FIELDS",
    "add_note",
    "check_demographics",
    "enrol",
    "name_warning",
    "open_order",
    "set_status",
    "study_protocol",
    "withdrawal_policy",
]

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
    demographics: Mapping[str, object] | None = None,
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
        The new row, with ``enrolment_index``, ``condition_order`` and ``between_level``.
    """
    if not consent:
        raise StudyError(
            f"{code} was not enrolled: no session may run without informed "
            f"consent (enrol again with --consent once given)"
        )
    protocol = protocol or study_protocol(ledger)
    check_participant_id(code, protocol.enrolment.id_pattern)
    looks = name_likeness(code)
    if looks is not None and protocol.enrolment.name_like_ids == "refuse":
        raise ParticipantIdError(
            code,
            protocol.enrolment.id_pattern,
            f"{looks}, and the protocol's enrolment.name_like_ids is refuse",
        )
    kept = check_demographics(protocol, demographics)

    def assign(people: Sequence[Participant]) -> tuple[list[str], int | None, str | None]:
        """The order and between-subjects level of the next participant, given everyone
        enrolled before (read under the study's write lock, so two enrolments at once never
        take the same order)."""
        replaced = open_order(people) if protocol.enrolment.replace_withdrawn else None
        if replaced is not None:
            return list(replaced.condition_order), replaced.id, replaced.between_level
        scheme = protocol.counterbalancing
        conditions = scheme.conditions or protocol.condition_ids
        # Rows and levels go to fresh orders only: a replacement reuses both and takes none.
        fresh = [p for p in people if p.replaces_id is None]
        group, _ = protocol_slot(protocol, len(fresh))
        # The row counts within the participant's group (everyone, without a between factor).
        row = sum(1 for p in fresh if p.between_level == group)
        order = condition_order(list(conditions), row, scheme.scheme, seed=scheme.seed or 0)
        return order, None, group

    return ledger.enrol_participant(code, consent=consent, assign=assign, demographics=kept or None)


def name_warning(code: str) -> str | None:
    """The warning ``participant add`` prints for an id that looks like a person's name
    (enrolled, since the protocol's ``enrolment.name_like_ids`` is ``warn``), or ``None``."""
    looks = name_likeness(code)
    if looks is None:
        return None
    return (
        f"participant id {code!r} looks like a person's name ({looks}); ids are pseudonymous "
        f"codes such as P07. It is enrolled; `labkit participant withdraw` it and enrol a code "
        f"if it is a name (a protocol with enrolment.name_like_ids: refuse refuses such ids)"
    )


def open_order(people: Sequence[Participant]) -> Participant | None:
    """The earliest withdrawn or excluded participant whose order nobody has taken over yet."""
    taken = {p.replaces_id for p in people if p.replaces_id is not None}
    gone = [p for p in people if p.status is not ParticipantStatus.ACTIVE and p.id not in taken]
    return min(gone, key=lambda p: p.enrolment_index) if gone else None


def check_demographics(
    protocol: Protocol, demographics: Mapping[str, object] | None
) -> dict[str, str | int]:
    """The given demographics checked against the protocol's ``enrolment.demographics``;
    empty values are dropped."""
    fields = protocol.enrolment.demographics
    out: dict[str, str | int] = {}
    for name, value in (demographics or {}).items():
        if value in (None, ""):
            continue
        if name not in fields:
            raise StudyError(
                f"the protocol asks no demographic {name!r}; it asks {', '.join(fields)}"
            )
        try:
            out[name] = fields[name].check(name, value)
        except ProtocolError as error:
            raise StudyError(str(error)) from None
    return out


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
    add_note(ledger, code, f"participant {code} {status}: {reason}", deviation=True, prefix=False)
    return row


def withdrawal_policy(ledger: Ledger, status: str) -> str:
    """What marking a participant ``status`` means for their data: ``exclude`` (kept, left
    out of the analysis), ``keep`` (kept and analysed) or ``erase`` — the protocol's
    ``enrolment.on_withdrawal`` for a withdrawal; an exclusion always excludes."""
    if status != ParticipantStatus.WITHDRAWN.value:
        return "exclude"
    return study_protocol(ledger).enrolment.on_withdrawal


def add_note(
    ledger: Ledger, code: str, text: str, *, deviation: bool = False, prefix: bool = True
) -> Note:
    """An experimenter's note (or a deviation) about participant ``code``.

    It attaches to the participant's latest session and, while one of their trials is
    running, to that trial; ``prefix`` starts the text with ``[code]``.
    """
    ledger.participant(code)  # a clear error for an unknown id
    sessions = ledger.sessions(code)
    running = [t for t in ledger.trials(code) if t.state is TrialState.RUNNING]
    return ledger.add_note(
        f"[{code}] {text}" if prefix else text,
        kind="deviation" if deviation else "note",
        session_id=sessions[-1].id if sessions else None,
        trial_id=running[-1].id if running else None,
    )

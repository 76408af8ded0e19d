"""The session ledger as the experimenter reads it: who ran what, in which order, how far.

:func:`study_status` is what ``labkit session status --json`` prints; the CLI draws the same
data as rich tables.
"""

from __future__ import annotations

from typing import Any

from labkit.record.db import Ledger
from labkit.study.counterbalance import cycle_length, is_balanced
from labkit.study.enrolment import study_protocol

__all__ = ["study_status"]


def _duration_s(trial: Any) -> float | None:
    """Recorded span of the trial's file (log times), else its wall-clock span, in seconds."""
    if trial.first_log_time_ns is not None and trial.last_log_time_ns is not None:
        return (trial.last_log_time_ns - trial.first_log_time_ns) / 1e9
    if trial.started_utc_ns is not None and trial.ended_utc_ns is not None:
        return (trial.ended_utc_ns - trial.started_utc_ns) / 1e9
    return None


def study_status(ledger: Ledger, code: str | None = None) -> dict[str, Any]:
    """The ledger of the study (or of one participant) as plain JSON-ready values.

    Returns
    -------
    dict
        ``{"balanced": bool, "balance_note": str, "participants": [{"id", "status",
        "status_reason", "consent", "order", "trials": [{"trial", "condition", "task",
        "practice", "attempt", "state", "end_reason", "abort_reason", "duration_s"}]}]}``.
        ``balanced`` says whether the enrolled participants complete whole cycles of the
        counterbalancing scheme; ``balance_note`` says why not.
    """
    protocol = study_protocol(ledger)
    if code is not None:
        ledger.participant(code)  # "no participant ..." rather than an empty table
    participants = ledger.participants()
    n_conditions = len(protocol.counterbalancing.conditions or protocol.condition_ids)
    scheme = protocol.counterbalancing.scheme
    balanced = is_balanced(len(participants), n_conditions, scheme)
    if balanced:
        note = f"{len(participants)} participants complete whole cycles of the {scheme} design"
    elif scheme == "random":
        note = "random orders are not balanced by construction"
    else:
        cycle = cycle_length(n_conditions, scheme)
        missing = cycle - len(participants) % cycle
        note = (f"{len(participants)} participant(s) is not a multiple of the {scheme} design's "
                f"{cycle} orders: enrol {missing} more for a balanced study")
    rows = []
    for participant in participants:
        if code is not None and participant.code != code:
            continue
        trials = [
            {
                "trial": t.id,
                "condition": t.condition,
                "task": t.task,
                "practice": bool(t.practice),
                "attempt": t.attempt,
                "state": t.state.value,
                "end_reason": t.end_reason,
                "abort_reason": t.abort_reason,
                "duration_s": _duration_s(t),
            }
            for t in ledger.trials(participant.code)
        ]
        rows.append({
            "id": participant.code,
            "status": participant.status.value,
            "status_reason": participant.status_reason,
            "consent": bool(participant.consent),
            "order": list(participant.condition_order),
            "trials": trials,
        })
    return {"balanced": balanced, "balance_note": note, "participants": rows}

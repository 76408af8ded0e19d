"""Everything that reads or writes study data: MCAP, the study database, recovery, audit.

* :mod:`labkit.record.recorder` — :class:`TrialRecorder`, one MCAP file per trial, written on a
  background thread (:mod:`labkit.record.mcap_writer` is the file format underneath).
* :mod:`labkit.record.db` / :mod:`labkit.record.models` — the study folder and its ledger
  (:class:`Ledger`), SQLAlchemy models and Alembic migrations.
* :mod:`labkit.record.recover` — ``recover()`` rebuilds a damaged MCAP file (``labkit
  recover``);
  :mod:`labkit.record.mcap_scan` reads what is intact.
* :mod:`labkit.record.audit` — check a study's files against its ledger (``labkit audit``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from labkit._lazy import lazy_exports

if TYPE_CHECKING:
    from labkit.record.audit import PROBLEM_CODES, AuditReport, audit_study
    from labkit.record.db import Ledger, PlannedTrial, create_study, open_study
    from labkit.record.models import EndReason, ParticipantStatus, TrialState
    from labkit.record.recorder import RecordingSummary, TrialRecorder
    from labkit.record.recover import RecoveryReport

# Loaded on first use, so importing one submodule (say, the recorder in a device's tests) does
# not pull in SQLAlchemy and the audit.
_SOURCES = {name: f"labkit.record.{module}" for name, module in {
    "PROBLEM_CODES": "audit", "AuditReport": "audit", "audit_study": "audit",
    "Ledger": "db", "PlannedTrial": "db", "create_study": "db", "open_study": "db",
    "EndReason": "models", "ParticipantStatus": "models", "TrialState": "models",
    "RecordingSummary": "recorder", "TrialRecorder": "recorder",
    "RecoveryReport": "recover",
}.items()}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = [
    "PROBLEM_CODES",
    "AuditReport",
    "EndReason",
    "Ledger",
    "ParticipantStatus",
    "PlannedTrial",
    "RecordingSummary",
    "RecoveryReport",
    "TrialRecorder",
    "TrialState",
    "audit_study",
    "create_study",
    "open_study",
]

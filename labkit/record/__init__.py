"""Everything that reads or writes study data: MCAP, the study database, recovery, audit.

* :mod:`labkit.record.recorder` — :class:`TrialRecorder`, one MCAP file per trial, written on a
  background thread (:mod:`labkit.record.mcap_writer` is the file format underneath).
* :mod:`labkit.record.study_folder` — the study folder's layout and settings
  (``create_study()``, ``open_study()``); :mod:`labkit.record.ledger` — :class:`Ledger`, every
  change to the study database; :mod:`labkit.record.models` its SQLAlchemy tables,
  :mod:`labkit.record.database` the engine and the Alembic migrations,
  :mod:`labkit.record.provenance` what produced the data (git commit, package versions).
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
    from labkit.record.ledger import Ledger
    from labkit.record.models import EndReason, ParticipantStatus, TrialState
    from labkit.record.planned_trial import PlannedTrial
    from labkit.record.recorder import RecordingSummary, TrialRecorder
    from labkit.record.recover import RecoveryReport
    from labkit.record.study_folder import create_study, open_study

# Loaded on first use, so importing one submodule (say, the recorder in a device's tests) does
# not pull in SQLAlchemy and the audit.
_SOURCES = {
    name: f"labkit.record.{module}"
    for name, module in {
        "PROBLEM_CODES": "audit",
        "AuditReport": "audit",
        "audit_study": "audit",
        "Ledger": "ledger",
        "PlannedTrial": "planned_trial",
        "create_study": "study_folder",
        "open_study": "study_folder",
        "EndReason": "models",
        "ParticipantStatus": "models",
        "TrialState": "models",
        "RecordingSummary": "recorder",
        "TrialRecorder": "recorder",
        "RecoveryReport": "recover",
    }.items()
}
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

"""Counterbalancing, the session ledger's runner and the real-time trial loop.

* :mod:`~labkit.study.counterbalance` — Williams squares and the other order schemes.
* :mod:`~labkit.study.scheduler` — the fixed-rate tick scheduler and the deadline rule.
* :mod:`~labkit.study.trial_loop` — one trial, ticking at the control rate.
* :mod:`~labkit.study.session` — a participant's counterbalanced, resumable session;
  :mod:`~labkit.study.enrolment`, :mod:`~labkit.study.status`,
  :mod:`~labkit.study.session_devices` around it; :mod:`~labkit.study.demo` the simulated study.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {name: f"labkit.study.{module}" for name, module in {
    "condition_order": "counterbalance", "williams_square": "counterbalance",
    "is_balanced": "counterbalance",
    "DeadlineRule": "scheduler", "FixedRateScheduler": "scheduler",
    "TrialDevices": "trial_loop", "TrialLoop": "trial_loop", "TrialResult": "trial_loop",
    "TrialSpec": "trial_loop", "run_trial": "trial_loop",
    "SessionOptions": "session", "run_session": "session",
    "enrol": "enrolment", "study_status": "status", "check_devices": "session_devices",
    "run_demo": "demo",
}.items()}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = sorted(_SOURCES)

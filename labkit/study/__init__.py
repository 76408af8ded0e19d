"""Counterbalancing, the session ledger's runner and the real-time trial loop.

* :mod:`~labkit.study.counterbalance` — Williams squares and the other order schemes.
* :mod:`~labkit.study.scheduler` — the fixed-rate tick scheduler and the deadline rule.
* :mod:`~labkit.study.trial_loop` — one trial, ticking at the control rate: the runner of a
  :mod:`~labkit.study.trial_controller` (``start / step / stop``); the value types in
  :mod:`~labkit.study.trial`, the messages in :mod:`~labkit.study.trial_messages`, the
  distractor's drivers in :mod:`~labkit.study.distractor_drivers`, the simulated participant's
  view in :mod:`~labkit.study.view_builder` and its contract in :mod:`~labkit.study.participant`.
* :mod:`~labkit.study.session` — a participant's counterbalanced, resumable session, in steps:
  :mod:`~labkit.study.session_options`, :mod:`~labkit.study.resume`,
  :mod:`~labkit.study.attempts` and :mod:`~labkit.study.trial_attempt`,
  :mod:`~labkit.study.questionnaire_phase`, :mod:`~labkit.study.stop_requests`,
  :mod:`~labkit.study.clearance` (what it needs of :mod:`labkit.preflight`);
  :mod:`~labkit.study.enrolment`, :mod:`~labkit.study.status`,
  :mod:`~labkit.study.session_devices` around it; :mod:`~labkit.study.demo` the simulated study;
  :mod:`~labkit.study.simulated_session` a simulated session in memory (the design runs').
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {
    name: f"labkit.study.{module}"
    for name, module in {
        "condition_order": "counterbalance",
        "williams_square": "counterbalance",
        "is_balanced": "counterbalance",
        "DeadlineRule": "scheduler",
        "FixedRateScheduler": "scheduler",
        "TrialDevices": "trial",
        "TrialResult": "trial",
        "TrialSpec": "trial",
        "StopRequest": "trial",
        "TrialController": "trial_controller",
        "TrialLoop": "trial_loop",
        "run_trial": "trial_loop",
        "Participant": "participant",
        "ParticipantView": "participant",
        "SessionOptions": "session_options",
        "run_session": "session",
        "enrol": "enrolment",
        "study_status": "status",
        "run_demo": "demo",
    }.items()
}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = sorted(_SOURCES)

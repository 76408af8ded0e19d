"""Designing a study before anyone is booked: simulated studies and their power.

* :mod:`~labkit.design.task` — one simulated participant's whole session, seeded from
  (design seed, replicate, participant): the unit of work;
* :mod:`~labkit.design.executor` — where tasks run (this process, a local pool, Dask);
* :mod:`~labkit.design.results` — the run's folder: manifest and streamed records;
* :mod:`~labkit.design.power` — each simulated study through the protocol's analysis plan;
  power with Wilson intervals;
* :mod:`~labkit.design.simulate` — ``labkit simulate`` end to end;
  :mod:`~labkit.design.report` its figures and HTML report;
* :mod:`~labkit.design.fit` — ``labkit fit-model``: the participant model's parameters by the
  simulated method of moments; :mod:`~labkit.design.fit_report` its report.

This layer sits above :mod:`labkit.study` (it runs sessions) and uses :mod:`analysis` (the
plan's tests); only ``bench`` and ``cli`` are above it.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {
    name: f"labkit.design.{module}"
    for name, module in {
        "ParticipantTask": "task",
        "run_participant_task": "task",
        "task_seed": "task",
        "open_executor": "executor",
        "run_tasks": "executor",
        "SerialExecutor": "executor",
        "analyze_replicate": "power",
        "power_table": "power",
        "wilson_interval": "power",
        "SimulationResult": "simulate",
        "simulate": "simulate",
        "FitResult": "fit",
        "fit_model": "fit",
        "write_fit_report": "fit_report",
    }.items()
}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = sorted(_SOURCES)

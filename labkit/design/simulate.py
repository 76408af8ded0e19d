"""``labkit simulate``: the power of a protocol's planned contrasts, by simulating whole studies.

A design run simulates ``replicates`` studies of each size ``n`` in ``participants``, every
study from fresh participants of its own: participant ``i`` of replicate ``r``'s study of
``n`` is seeded from (seed, r, n, i) (:func:`labkit.design.task.task_seed`), so the studies
of different ``n`` are independent, as studies of different sizes would be, and each ``n``'s
power is estimated without the others' participants. The cost is the sum of the sizes per
replicate (8, 12, 16, 24, 32: 92 participants, against 32 when the smaller studies were the
first ``n`` of the largest), and the progress counts all of them. Each participant is one task
(:mod:`labkit.design.task`), run through an executor (:mod:`labkit.design.executor`) and
streamed to ``participants.jsonl`` as it finishes. When every participant of a replicate's
study of ``n`` is in, it is analysed with the plan (:mod:`labkit.design.power`) and streamed
to ``analyses.jsonl``. At the end: ``power.csv``, ``effects.csv``, ``dry_run.csv`` (trial
durations, prompts, critical-state frequency per task and condition) and the report
(:mod:`labkit.design.report`), whose first line is the simulated model's validation
(:mod:`labkit.design.validation`).

The folder's ``design.json`` holds the arguments; the same command again resumes where it
stopped, other arguments are refused (:func:`labkit.design.results.check_manifest`).
"""

from __future__ import annotations

import hashlib
import time
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pandas as pd

import labkit
from labkit.design.executor import open_executor, run_tasks
from labkit.design.power import analyze_study, dropped_scales_table, power_table
from labkit.design.report import write_report
from labkit.design.results import JsonLines, check_manifest, require_folder
from labkit.design.task import ParticipantTask, run_participant_task
from labkit.design.validation import Validation, headline
from labkit.errors import SimError
from labkit.numeric_environment import numeric_environment
from labkit.protocol.model import Protocol, parse_protocol
from labkit.seeding import component_rng
from labkit.source_fingerprint import source_sha256
from labkit.study.counterbalance import cycle_length
from labkit.study.participant import ParticipantFactory

__all__ = [
    "SimulationResult",
    "default_out",
    "design_tasks",
    "dry_run_table",
    "effects_table",
    "simulate",
]


@dataclass
class SimulationResult:
    """What :func:`simulate` made.

    Attributes
    ----------
    folder : Path
    power : DataFrame
        ``power.csv``'s table.
    dry_run : DataFrame
        Per task and condition: trials, mean/SD/max duration, prompts per trial, fraction of
        critical ticks.
    tasks_run, tasks_resumed : int
        Participants simulated in this call, and found already done on disk.
    wall_s : float
        This call's wall time, seconds.
    cpu_s_per_participant : float
        Mean CPU seconds per simulated participant (over all records).
    """

    folder: Path
    power: pd.DataFrame
    dry_run: pd.DataFrame
    tasks_run: int
    tasks_resumed: int
    wall_s: float
    cpu_s_per_participant: float
    report: Path | None = None


def default_out(protocol_id: str, now: datetime | None = None) -> Path:
    """``<protocol>-power-YYYYmmdd-HHMMSS`` in the working directory."""
    stamp = (now or datetime.now(UTC)).strftime("%Y%m%d-%H%M%S")
    return Path(f"{protocol_id}-power-{stamp}")


def _participant_counts(participants: Sequence[int], protocol: Protocol) -> list[int]:
    counts = sorted(set(int(n) for n in participants))
    if not counts or counts[0] < 2:
        raise SimError(
            f"--participants needs counts of at least 2 (a repeated-measures "
            f"ANOVA needs 2 participants); got {list(participants)}"
        )
    return counts


def _recorded_keys(
    seed: int, replicates: int, counts: Sequence[int], k: int
) -> set[tuple[int, int, int]]:
    """The ``k`` participants ``(replicate, N, index)`` kept as MCAP files, drawn from the seed."""
    if k <= 0:
        return set()
    keys = [(r, n, i) for r in range(replicates) for n in counts for i in range(n)]
    chosen = component_rng(seed, "design", "record").choice(
        len(keys), min(k, len(keys)), replace=False
    )
    return {keys[int(j)] for j in chosen}


def design_tasks(
    text: str,
    simulated: ParticipantFactory,
    seed: int,
    replicates: int,
    counts: Sequence[int],
    recorded: Collection[tuple[int, int, int]] = (),
    recordings: str | None = None,
) -> list[ParticipantTask]:
    """Every participant of a design: for each replicate and study size ``n``, ``n`` fresh ones.

    Participant ``i`` of replicate ``r``'s study of ``n`` is a task with ``study_size=n``,
    seeded from (seed, r, n, i); those in ``recorded`` write MCAP files into ``recordings``.
    """
    return [
        ParticipantTask(
            text,
            simulated,
            seed,
            r,
            i,
            recordings if (r, n, i) in recorded else None,
            study_size=n,
        )
        for r in range(replicates)
        for n in counts
        for i in range(n)
    ]


def dry_run_table(records: Sequence[dict[str, Any]], protocol: Protocol) -> pd.DataFrame:
    """Per task and condition: trial durations, prompts and critical-state frequency."""
    rows = [
        {**t, "participant": r["code"], "replicate": r["replicate"]}
        for r in records
        for t in r["trials"]
        if not t["practice"]
    ]
    columns = [
        "task",
        "condition",
        "trials",
        "duration_mean_s",
        "duration_sd_s",
        "duration_max_s",
        "time_limit_reached",
        "prompts_per_trial",
        "critical_fraction",
    ]
    if not rows:
        return pd.DataFrame(columns=columns)
    frame = pd.DataFrame(rows)
    out = []
    for (task, condition), g in frame.groupby(["task", "condition"], sort=False):
        out.append(
            {
                "task": task,
                "condition": condition,
                "trials": len(g),
                "duration_mean_s": g["duration_s"].mean(),
                "duration_sd_s": g["duration_s"].std(),
                "duration_max_s": g["duration_s"].max(),
                "time_limit_reached": int((g["end_reason"] == "time_limit").sum()),
                "prompts_per_trial": g["prompt_count"].mean(),
                "critical_fraction": g["critical_ticks"].sum() / max(int(g["ticks"].sum()), 1),
            }
        )
    table = pd.DataFrame(out, columns=columns)
    tasks = {t: i for i, t in enumerate(protocol.task_ids)}
    conditions = {c: i for i, c in enumerate(protocol.condition_ids)}
    return table.sort_values(
        ["task", "condition"], key=lambda s: s.map(tasks if s.name == "task" else conditions)
    ).reset_index(drop=True)


def effects_table(analyses: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """Every replicate's estimated effect and p per contrast and ``n`` (``effects.csv``).

    ``effect`` is a hypothesis's :math:`d_z`, a pair's Hedges' g and the omnibus's partial
    η² (:mod:`labkit.design.power`); ``wrong_sign`` is set for hypotheses only.
    """
    rows = [
        {"replicate": a["replicate"], "n": a["n"], "kind": "two-sided", **c}
        for a in analyses
        for c in a["contrasts"]
    ]
    columns = ["replicate", "n", "kind", "measure", "contrast", "effect", "p", "significant"]
    return pd.DataFrame(rows, columns=[*columns, "wrong_sign"])


def simulate(
    protocol_path: str | Path,
    *,
    participants: Sequence[int],
    replicates: int,
    simulated: ParticipantFactory,
    params_sha256: str | None = None,
    seed: int = 0,
    out: Path | None = None,
    scheduler: str | None = None,
    workers: int | None = None,
    record: int = 0,
    report: bool = True,
    on_progress: Callable[[int, int], None] | None = None,
    validation: Validation | None = None,
    validation_source: str = "no validation was given for the simulated participants",
) -> SimulationResult:
    """Simulate ``replicates`` studies of the protocol and estimate its contrasts' power.

    Parameters
    ----------
    protocol_path : path-like
        The protocol file.
    participants : sequence of int
        The study sizes ``n`` to evaluate (e.g. 8, 12, 16, 24, 32).
    replicates : int
        Simulated studies (1: a dry run of the protocol).
    simulated : ParticipantFactory
        Builds each simulated participant (``SimulatedParticipant.from_protocol``, or a
        fitted parameters file's factory); handed down by the caller.
    params_sha256 : str, optional
        The parameters file's hash (recorded in the manifest: other parameters, other run).
    seed : int
        The design's seed; participant ``i`` of replicate ``r``'s study of ``n`` is seeded
        from (seed, r, n, i).
    out : Path, optional
        The run's folder (default :func:`default_out`); an earlier run there is resumed.
    scheduler : str, optional
        A Dask scheduler (``tcp://HOST:PORT``); default: a local process pool.
    workers : int, optional
        Local worker processes (default: one per core).
    record : int
        Keep this many participants, drawn from the seed, as MCAP files under
        ``out/recordings/``.
    report : bool
        Write the figures and ``report.html``.
    on_progress : callable, optional
        ``on_progress(done, total)`` participants, after each one.
    validation, validation_source :
        The simulated model's validation (:func:`labkit.design.validation.read_validation`
        of the parameters file) and where it came from, or why there is none: the report's
        first line (:func:`labkit.design.validation.headline`).
    """
    if replicates < 1:
        raise SimError(f"--replicates must be at least 1; got {replicates}")
    if seed < 0:
        raise SimError(f"--seed must be a non-negative integer; got {seed}")
    if record < 0:
        raise SimError(f"--record must be 0 or more participants; got {record}")
    path = Path(protocol_path)
    text = path.read_text("utf-8")
    protocol = parse_protocol(text, str(path))
    counts = _participant_counts(participants, protocol)
    folder = require_folder(Path(out) if out is not None else default_out(protocol.id))
    manifest = {
        "protocol_id": protocol.id,
        # each N from participants of its own (a run before had the first N of the largest)
        "participants_per_n": "fresh",
        "protocol_sha256": protocol.sha256,
        "participants": counts,
        "replicates": replicates,
        "seed": seed,
        "sim_params_sha256": params_sha256,
        "record": record,
        "labkit_version": labkit.__version__,
        # the code itself: a run resumed after an edit would mix two simulators' participants
        "labkit_source_sha256": source_sha256(),
        # Where the run started; each recorded trial file holds its own worker's.
        "numeric_environment": numeric_environment(),
    }
    check_manifest(folder, manifest)
    started = time.perf_counter()
    participants_log = JsonLines(folder / "participants.jsonl")
    analyses_log = JsonLines(folder / "analyses.jsonl")
    records: dict[tuple[int, int, int], dict[str, Any]] = {
        (r["replicate"], r["n"], r["index"]): r for r in participants_log
    }
    analysed = {(a["replicate"], a["n"]) for a in analyses_log}
    recorded = _recorded_keys(seed, replicates, counts, record)
    recordings = str(folder / "recordings")
    tasks = [
        t
        for t in design_tasks(text, simulated, seed, replicates, counts, recorded, recordings)
        if t.key not in records
    ]
    resumed = len(records)
    total = replicates * sum(counts)

    def analyze_ready(replicate: int, n: int) -> None:
        if (replicate, n) in analysed:
            return
        batch = [records[(replicate, n, i)] for i in range(n) if (replicate, n, i) in records]
        if len(batch) < n:
            return
        contrasts, dropped = analyze_study(batch, protocol, n)
        analyses_log.append(
            {"replicate": replicate, "n": n, "contrasts": contrasts, "dropped_scales": dropped}
        )
        analysed.add((replicate, n))

    for replicate in range(replicates):  # finish what an interrupted run had simulated
        for n in counts:
            analyze_ready(replicate, n)
    if on_progress is not None:
        on_progress(len(records), total)

    def on_result(task: ParticipantTask, result: dict[str, Any]) -> None:
        participants_log.append(result)
        records[task.key] = result
        analyze_ready(task.replicate, task.study_size or 0)
        if on_progress is not None:
            on_progress(len(records), total)

    if tasks:
        with open_executor(scheduler, workers=workers) as executor_factory:
            run_tasks(tasks, run_participant_task, executor_factory, on_result)
    ordered = [records[k] for k in sorted(records)]
    analyses = sorted(analyses_log, key=lambda a: (a["replicate"], a["n"]))
    power = power_table(analyses)
    power.to_csv(folder / "power.csv", index=False)
    effects = effects_table(analyses)
    effects.to_csv(folder / "effects.csv", index=False)
    dry = dry_run_table(ordered, protocol)
    dry.to_csv(folder / "dry_run.csv", index=False)
    cpu = sum(float(r.get("cpu_s", 0.0)) for r in ordered) / max(len(ordered), 1)
    result = SimulationResult(
        folder, power, dry, len(tasks), resumed, time.perf_counter() - started, cpu
    )
    if report:
        cycle = cycle_length(
            len(protocol.counterbalancing.conditions or protocol.condition_ids),
            protocol.counterbalancing.scheme,
        )
        result.report = write_report(
            folder,
            protocol,
            power,
            effects,
            dry,
            cycle=cycle,
            manifest=manifest,
            cpu_s_per_participant=cpu,
            validation=headline(validation, validation_source, power=True),
            dropped_scales=dropped_scales_table(analyses),
        )
    return result


def file_sha256(path: Path) -> str:
    """The sha256 of a file's bytes (hex)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()

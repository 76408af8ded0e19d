"""The unit of work of a simulated study design: one simulated participant's whole session.

A :class:`ParticipantTask` is small and picklable, so it can run in this process, in a local
process pool or on a Dask worker on another machine: it carries the protocol's text (parsed
once per worker), the factory of the simulated participant and the task's coordinates.
:func:`run_participant_task` seeds the session from (study seed, replicate, participant) only —
never from where or when it runs — enrols it in its counterbalanced order (the Williams row of
its enrolment index), runs it with
:func:`~labkit.study.simulated_session.run_simulated_session` (the real trial loop on the
virtual clock) and returns a JSON-ready record of every trial's measures and every answer.
"""

from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from labkit.design.quiet_ticks import QuietTicks
from labkit.design.recorders import CountingRecorder
from labkit.feedback.stack import recorded_topics
from labkit.protocol.model import Protocol, parse_protocol
from labkit.record.planned_trial import PlannedTrial
from labkit.record.recorder import TrialRecorder
from labkit.seeding import component_rng
from labkit.study.allocation import protocol_slot
from labkit.study.counterbalance import condition_order
from labkit.study.participant import ParticipantFactory
from labkit.study.simulated_session import run_simulated_session

__all__ = ["ParticipantTask", "participant_code", "run_participant_task", "task_seed"]

#: The trial-loop measures a task keeps per trial (``TrialResult.metrics`` keys).
TRIAL_MEASURES = (
    "interaction_time_s",
    "final_belief_true_goal",
    "teaching_efficiency",
    "distractor_score",
    "prompt_count",
    "distance_to_goal_m",
)

_PROTOCOLS: dict[str, Protocol] = {}


@dataclass(frozen=True)
class ParticipantTask:
    """One simulated participant of one replicate.

    Attributes
    ----------
    protocol_text : str
        The protocol file's text (its sha256 identifies the protocol).
    simulated : ParticipantFactory
        Builds the simulated participant (picklable: a module-level function or a
        ``labkit.sim`` factory object).
    seed : int
        The design's seed.
    replicate : int
        Which simulated study (0-based).
    index : int
        The participant's enrolment index in it (0-based; its counterbalancing row).
    record_dir : str or None
        Write this participant's trials as MCAP files into this folder; ``None``: keep only
        the measures.
    quiet_ticks : bool
        Run the ticks at which only the robot and the inference are due in
        one compiled call (:mod:`labkit.design.quiet_ticks`; the same ticks bit for bit;
        unused while recording); ``False``: every tick is a step of the loop.
    """

    protocol_text: str
    simulated: ParticipantFactory
    seed: int
    replicate: int
    index: int
    record_dir: str | None = None
    quiet_ticks: bool = True
    #: The study size ``N`` it belongs to when each ``N`` has participants of its own
    #: (``labkit simulate``); ``None``: one pool of participants per replicate (the fit).
    study_size: int | None = None

    @property
    def key(self) -> tuple[int, int, int]:
        """``(replicate, N, index)``: the task's identity in a design's results (N 0: none)."""
        return self.replicate, self.study_size or 0, self.index


def task_seed(seed: int, replicate: int, index: int, study_size: int | None = None) -> int:
    """The session seed of participant ``index`` of replicate ``replicate`` under ``seed``.

    With ``study_size`` the participant belongs to that replicate's study of ``N``: each
    ``N`` has fresh participants, seeded from (seed, replicate, N, index).

    Examples
    --------
    >>> task_seed(1, 0, 0) == task_seed(1, 0, 0), task_seed(1, 0, 0) == task_seed(1, 1, 0)
    (True, False)
    >>> task_seed(1, 0, 0, study_size=4) == task_seed(1, 0, 0, study_size=6)
    False
    """
    if study_size is None:
        rng = component_rng(seed, "design", replicate, index)
    else:
        rng = component_rng(seed, "design", replicate, "n", study_size, index)
    return int(rng.integers(0, 2**31))


def participant_code(index: int) -> str:
    """The participant's id, as ``labkit demo`` names them (``P01`` for index 0)."""
    return f"P{index + 1:02d}"


def _protocol(text: str) -> Protocol:
    """The parsed protocol, once per process."""

    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
    protocol = _PROTOCOLS.get(digest)
    if protocol is None:
        protocol = _PROTOCOLS[digest] = parse_protocol(text, f"<protocol {digest[:12]}>")
    return protocol


def run_participant_task(task: ParticipantTask) -> dict[str, Any]:
    """Run one task (see the module docstring); its JSON-ready record.

    Returns
    -------
    dict
        ``replicate``, ``n`` (the study size, or ``None``), ``index``, ``code``, ``seed``,
        ``order``, ``trials`` (one dict per
        trial: ``position, block, condition, task, practice, end_reason, ticks, duration_s,
        critical_ticks`` and the :data:`TRIAL_MEASURES`), ``answers`` (per condition, item →
        answer) and ``cpu_s`` (this process's CPU time for the task; the only field that
        depends on where it ran).
    """
    cpu_start = time.process_time()
    protocol = _protocol(task.protocol_text)
    scheme = protocol.counterbalancing
    conditions = list(scheme.conditions or protocol.condition_ids)
    # Every simulated enrolment is fresh: its group, and its row within the group.
    group, square_row = protocol_slot(protocol, task.index)
    order = condition_order(conditions, square_row, scheme.scheme, seed=scheme.seed or 0)
    code = participant_code(task.index)
    seed = task_seed(task.seed, task.replicate, task.index, task.study_size)
    counters: dict[int, CountingRecorder] = {}

    def recorder_for(position: int, planned: PlannedTrial) -> CountingRecorder:
        inner = None
        if task.record_dir is not None:
            folder = Path(task.record_dir)
            folder.mkdir(parents=True, exist_ok=True)
            size = "" if task.study_size is None else f"n{task.study_size:03d}_"
            name = (
                f"r{task.replicate:04d}_{size}{code}_p{position:02d}_{planned.condition}_"
                f"{planned.task}.mcap"
            )
            path = folder / name
            if path.exists():  # a rerun of a task killed mid-trial: its file starts afresh
                os.remove(path)
            inner = TrialRecorder(
                path,
                topics=recorded_topics(protocol.condition(planned.condition).channels),
                metadata={
                    "study": f"{protocol.id} design, replicate {task.replicate}",
                    "participant": code,
                    "session": 1,
                    "trial": position,
                    "protocol_sha256": protocol.sha256,
                    "seed": seed,
                    "replicate": task.replicate,
                    **({} if task.study_size is None else {"study_size": task.study_size}),
                    "condition": planned.condition,
                    "task": planned.task,
                    "clock": "virtual",
                    "practice": planned.practice,
                },
            )
        counters[position] = recorder = CountingRecorder(inner)
        return recorder

    # Quiet ticks run compiled where they apply (not while recording every tick).
    session = run_simulated_session(
        protocol,
        order,
        task.simulated,
        enrolment_index=task.index,
        seed=seed,
        code=code,
        recorder_for=recorder_for,
        fast_path=QuietTicks.for_trial if task.quiet_ticks else None,
    )
    trials = []
    for trial in session.trials:
        result = trial.result
        row: dict[str, Any] = {
            "position": trial.position,
            "block": trial.block,
            "condition": trial.condition,
            "task": trial.task,
            "practice": trial.practice,
            "end_reason": result.end_reason,
            "ticks": result.ticks,
            "duration_s": result.duration_s,
            "critical_ticks": counters[trial.position].critical_ticks,
        }
        row.update({m: result.metrics.get(m) for m in TRIAL_MEASURES})
        trials.append(row)
    return {
        "replicate": task.replicate,
        "n": task.study_size,
        "index": task.index,
        "code": code,
        "seed": seed,
        "order": list(order),
        **({"between_level": group} if group is not None else {}),
        "trials": trials,
        "answers": session.answers,
        "cpu_s": time.process_time() - cpu_start,
    }

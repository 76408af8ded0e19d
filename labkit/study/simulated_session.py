"""A simulated participant's whole session in memory: no ledger, recording by choice.

:func:`run_simulated_session` is what :func:`~labkit.study.session.run_session` does for a
simulated participant — the same plan (:func:`~labkit.study.plan.plan_session`), the same
devices (:class:`~labkit.study.session_devices.SessionDevices`), one virtual clock for the
session, the same trial specs and seeds (:func:`~labkit.study.session_trials.session_trial_spec`),
the real trial loop, the questionnaire after each block
(:func:`~labkit.study.questionnaire_phase.simulated_answers`) — without a study folder, and
without the interactive runner (:mod:`labkit.study.session`), which it never imports. Each trial
records into whatever ``recorder_for`` returns (a null recorder for a power analysis, a
``TrialRecorder`` for the few participants kept as files). With the same seed and enrolment
index, every trial's metrics equal those the ledger records for ``run_session``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from labkit.clock import VirtualClock
from labkit.errors import StudyError
from labkit.protocol.model import Protocol
from labkit.record.planned_trial import PlannedTrial
from labkit.study.fast_path import FastPathFactory
from labkit.study.participant import ParticipantFactory
from labkit.study.plan import plan_session
from labkit.study.questionnaire_phase import simulated_answers
from labkit.study.session_devices import SessionDevices
from labkit.study.session_options import SessionOptions
from labkit.study.session_trials import session_trial_spec
from labkit.study.trial import Recorder, TrialResult
from labkit.study.trial_controller import AutonomyFactory
from labkit.study.trial_loop import TrialLoop

__all__ = ["SessionTrial", "SimulatedSession", "run_simulated_session"]

#: ``recorder_for(position, planned)``: the recorder of the session's trial at ``position``.
RecorderFactory = Callable[[int, PlannedTrial], Recorder]


@dataclass(frozen=True)
class SessionTrial:
    """One trial of a simulated session: where it was in the plan and how it went."""

    position: int
    block: int
    condition: str
    task: str
    practice: bool
    result: TrialResult


@dataclass
class SimulatedSession:
    """What :func:`run_simulated_session` ran.

    Attributes
    ----------
    code : str
        The participant's id (it seeds the trials' streams, as in a study).
    order : list of str
        The condition order.
    trials : list of SessionTrial
        Every trial, in the order run.
    answers : dict of str to dict of str to int
        Per condition, the questionnaire's answers item by item (1..points).
    """

    code: str
    order: list[str]
    trials: list[SessionTrial] = field(default_factory=list)
    answers: dict[str, dict[str, int | None]] = field(default_factory=dict)


@dataclass(frozen=True)
class _Enrolled:
    """The part of a ledger's participant row the session's devices read."""

    enrolment_index: int


def run_simulated_session(
    protocol: Protocol,
    order: list[str],
    simulated: ParticipantFactory,
    *,
    enrolment_index: int,
    seed: int,
    code: str,
    recorder_for: RecorderFactory,
    familiarisation: bool = False,
    autonomy: AutonomyFactory | None = None,
    fast_path: FastPathFactory | None = None,
) -> SimulatedSession:
    """Run one simulated participant's session on the virtual clock (see the module doc).

    Parameters
    ----------
    protocol : Protocol
    order : list of str
        The participant's condition order (``labkit.study.counterbalance.condition_order``).
    simulated : ParticipantFactory
        Builds the participant (``labkit.sim.SimulatedParticipant.from_protocol``).
    enrolment_index : int
        Its enrolment index (seeds its parameters, as in a study).
    seed : int
        The session's seed.
    code : str
        The participant's id.
    recorder_for : callable
        ``recorder_for(position, planned)`` → the trial's recorder; a recorder with a
        ``close()`` is closed after its trial.
    familiarisation : bool
        Run each block's familiarisation trial first.
    autonomy : callable, optional
        Builds each trial's inference in place of :class:`~labkit.autonomy.SharedAutonomy`
        (a test's traced subclass, say).
    fast_path : callable, optional
        Builds each trial's fast path (:mod:`labkit.study.fast_path`; design runs inject
        :meth:`labkit.design.quiet_ticks.QuietTicks.for_trial`).

    Returns
    -------
    SimulatedSession
    """
    options = SessionOptions(
        participant="sim",
        clock="virtual",
        yes=True,
        familiarisation=familiarisation,
        seed=seed,
        simulated=simulated,
    )
    session = SimulatedSession(code, list(order))
    plan = plan_session(protocol, list(order), familiarisation=familiarisation)
    clock = VirtualClock()
    with SessionDevices(protocol, options, _Enrolled(enrolment_index), seed) as devices:
        respondent = devices.simulated
        if respondent is None:  # options with participant="sim" always make one
            raise StudyError(f"the simulated participant of {code} was not made")
        for position, planned in enumerate(plan):
            spec = session_trial_spec(protocol, planned, seed=seed, names=(code, position, 1))
            recorder = recorder_for(position, planned)
            try:
                loop = TrialLoop(
                    spec,
                    devices.for_trial(clock, planned.condition),
                    recorder,
                    clock,
                    realtime=False,
                    fast_path=fast_path,
                )
                if autonomy is not None:
                    loop.autonomy_factory = autonomy
                result = loop.run()
            finally:
                close: Callable[[], object] | None = getattr(recorder, "close", None)
                if close is not None:
                    close()
            if result.aborted:
                raise StudyError(
                    f"simulated trial {position} ({planned.task} in "
                    f"{planned.condition}) of {code} aborted: {result.end_reason}: "
                    f"{result.detail}"
                )
            session.trials.append(
                SessionTrial(
                    position,
                    planned.block,
                    planned.condition,
                    planned.task,
                    planned.practice,
                    result,
                )
            )
            last_of_block = position + 1 == len(plan) or plan[position + 1].block != planned.block
            if last_of_block:
                session.answers[planned.condition] = simulated_answers(
                    protocol, respondent, planned.condition
                )
    return session

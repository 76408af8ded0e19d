"""Planning and resuming a session: its ledger row, its plan, what a crash left behind.

A session is unfinished until it is stamped ended (after its last questionnaire), so running
the same command after any interruption finds it again: :func:`open_session` resumes it (and
plans it, if a kill came before its plan was stored) or starts and plans a new one;
:func:`recover_interrupted` marks a trial left ``running`` by a crash, SIGKILL or power loss as
aborted, recovers its file beside it (the original is never touched) and so plans its rerun;
:func:`session_clock` continues a virtual timeline after what the session already recorded;
:func:`restore_memory` gives a resumed simulated participant what it remembered.
"""

from __future__ import annotations

import hashlib
import json
import secrets
from dataclasses import dataclass

from labkit.clock import Clock, VirtualClock, WallClock
from labkit.errors import StudyError
from labkit.record.models import EndReason, TrialState
from labkit.record.recover import recover_trial_file
from labkit.seeding import check_seed
from labkit.study.participant import Respondent
from labkit.study.plan import plan_session
from labkit.study.session_context import SessionContext
from labkit.study.session_outcome import SessionOutcome
from labkit.study.session_trials import memory_path

__all__ = [
    "OpenSession",
    "open_session",
    "recover_interrupted",
    "restore_memory",
    "session_clock",
    "session_seed",
]


def session_seed(study_name: str, code: str, seed: int | None, *, simulated: bool) -> int:
    """The session's seed: ``seed`` when given; reproducible for simulated participants.

    A simulated participant's seed is derived from the study's name and the participant's id
    (so a dry run is repeatable); a person's is drawn at random. Either way it is recorded.
    """
    if seed is not None:
        return check_seed(seed)
    if simulated:
        digest = hashlib.sha256(f"{study_name}/{code}".encode()).digest()
        return int.from_bytes(digest[:4], "little")
    return secrets.randbits(32)


@dataclass(frozen=True)
class OpenSession:
    """The session :func:`open_session` found or started."""

    session_id: int
    seed: int
    resumed: bool


def open_session(ctx: SessionContext) -> OpenSession:
    """The participant's unfinished session, or a new planned one."""
    ledger, code, options = ctx.ledger, ctx.code, ctx.options
    p = ledger.runnable_participant(code)
    sessions = ledger.sessions(code)
    # A session is unfinished until it is stamped ended (after its last questionnaire),
    # so a kill after its last trial, or before its plan was stored, still resumes it.
    unfinished = [s for s in sessions if s.ended_utc_ns is None]
    if unfinished:
        session = unfinished[-1]
        if session.clock_kind != options.clock_kind:
            raise StudyError(
                f"session {session.id} of {code} ran on the {session.clock_kind} clock; "
                f"resume it with --clock {session.clock_kind}"
            )
        if not ledger.trials(code, session_id=session.id):
            # opened but never planned (a kill came first, or `labkit demo` opened it in the
            # participants' order): nothing of it ran, so it is new to the participant
            _plan(ctx, session.id, session.seed, list(p.condition_order))
            return OpenSession(session.id, session.seed, False)
        return OpenSession(session.id, session.seed, True)
    if sessions:
        raise StudyError(
            f"participant {code!r} has completed every planned trial; "
            f"see `labkit session status {ledger.folder} {code}`"
        )
    seed = session_seed(ctx.study_name, code, options.seed, simulated=options.participant == "sim")
    session = ledger.start_session(
        code,
        seed=seed,
        clock_kind=options.clock_kind,
        robot_backend=options.robot,
        participant_kind=options.participant,
        wristband=options.wristband,
    )
    _plan(ctx, session.id, seed, list(p.condition_order))
    return OpenSession(session.id, seed, False)


def _plan(ctx: SessionContext, session_id: int, seed: int, order: list[str]) -> None:
    # One transaction for the plan, then the provenance; a kill between start_session
    # and here leaves a session without trials, which open_session plans again.
    ctx.ledger.plan_trials(
        session_id, plan_session(ctx.protocol, order, familiarisation=ctx.options.familiarisation)
    )
    ctx.ledger.record_provenance(
        session_id=session_id,
        seeds={"session": seed},
        sim_params_sha256=ctx.options.sim_params_sha256,
    )


def recover_interrupted(ctx: SessionContext, outcome: SessionOutcome) -> None:
    """Mark every trial left ``running`` aborted (a crash) and recover its file beside it."""

    ledger = ctx.ledger
    for trial in ledger.trials(ctx.code, session_id=outcome.session_id):
        if trial.state is not TrialState.RUNNING:
            continue
        report = recover_trial_file(ledger.folder / trial.mcap_path) if trial.mcap_path else None
        detail = "no recording was written"
        if report is not None:
            span = ((report.last_log_time_ns or 0) - (report.first_log_time_ns or 0)) / 1e9
            detail = f"kept {report.message_count} messages ({span:.2f} s) in {report.output.name}"
        ledger.trial_aborted(
            trial.id,
            "interrupted: the session process ended during the trial "
            f"(crash, SIGKILL or power loss); {detail}",
            end_reason=EndReason.CRASH,
            summary=report,
            file_written=report is not None,
        )
        outcome.recovered.append(f"trial {trial.id}: {detail}")
        ctx.ui.trial_recovered(trial, detail)


def session_clock(ctx: SessionContext, session_id: int) -> Clock:
    """The session's clock: the wall clock, or a virtual one past what it recorded."""
    if ctx.options.clock_kind == "wall":
        return WallClock()
    # Continue the virtual timeline after whatever this session already recorded, so
    # a resumed session's log times stay increasing.
    last = max(
        (t.last_log_time_ns or 0 for t in ctx.ledger.trials(ctx.code, session_id=session_id)),
        default=0,
    )
    clock = VirtualClock()
    if last > clock.now_ns():
        clock.advance(last - clock.now_ns() + 1_000_000_000)
    return clock


def restore_memory(ctx: SessionContext, session_id: int, simulated: Respondent) -> None:
    """Give a resumed simulated participant what it remembered after its last trial."""
    done = [
        t
        for t in ctx.ledger.trials(ctx.code, session_id=session_id)
        if t.state is TrialState.COMPLETE and t.mcap_path
    ]
    for trial in sorted(done, key=lambda t: t.id, reverse=True):
        path = memory_path(ctx.ledger.folder / str(trial.mcap_path))
        if path.is_file():
            simulated.remember(json.loads(path.read_text("utf-8")))
            return

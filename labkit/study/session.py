"""The session runner: one participant's counterbalanced session, trial by trial, resumable.

A session is the participant's condition order (fixed at enrolment) unrolled into blocks; each
block is an optional familiarisation (a practice trial, recorded like any other and left out of
analysis), one trial per task, then the questionnaire about that condition. The ledger holds
the plan, so the runner is a loop over "the next unfinished trial":

1. the participant must be active and have consented;
2. a trial left ``running`` by a crash, SIGKILL or Ctrl-C is marked ``aborted`` with its
   reason, its file is recovered beside it (``.recovered.mcap``; the original is never
   touched), and its rerun (attempt + 1) is planned;
3. for each unfinished trial: the experimenter confirms (the robot is reset, start), the trial
   is marked ``running`` before its first message, the trial loop runs, the ledger records it
   complete (file hash, counts, metrics) or aborted (and plans its rerun);
4. after a block's last trial, its questionnaire, item by item, answers validated 1..points
   and stored raw, plus an optional comment.

Running the same command again after any interruption resumes at step 2. Nothing recorded is
ever overwritten: every attempt has its own file.

A session holds its participant's :class:`~labkit.record.session_lock.SessionLock` from before
step 1 to its end, so a second ``session run`` for the same participant is refused (naming the
holder) instead of aborting and recovering the first one's running trial. Another command can
stop the session with :func:`~labkit.record.session_lock.request_stop` (a withdrawal): the
running trial ends at once as ``aborted`` with the reason, and :class:`SessionStoppedError` is
raised.

A wall-clock session must have passed the checks before a person's session first
(:func:`labkit.preflight.run_preflight`: the devices ready, this PC's timing), and any session
given them is refused as they say (:mod:`labkit.study.clearance`), so a script is refused what
``labkit session run`` is refused, with the same message.

The experimenter-facing side (prompts, progress, the key that ends a trial) is a
:class:`SessionUI`; the CLI passes a rich console UI, the demo a quiet one.

This module holds the order of the steps; each step is its own module: the options
(:mod:`~labkit.study.session_options`), stop requests and Ctrl-C
(:mod:`~labkit.study.stop_requests`), planning and resuming (:mod:`~labkit.study.resume`), a
trial's attempts (:mod:`~labkit.study.attempts`, :mod:`~labkit.study.trial_attempt`), the
questionnaire (:mod:`~labkit.study.questionnaire_phase`). A design run, which has no ledger and
nobody to ask, runs the same trials through :mod:`labkit.study.simulated_session` instead.
"""

from __future__ import annotations

from pathlib import Path

from labkit.devices.distractor.cards import PhaseCard
from labkit.errors import RecordError
from labkit.record.disk import DiskReserve, disk_full_error, is_disk_full
from labkit.record.models import TrialState
from labkit.record.session_lock import SessionLock, SessionStoppedError
from labkit.record.study_folder import open_study
from labkit.study.attempts import EndSession, run_until_done
from labkit.study.clearance import (
    Clearance,
    PreflightError,
    record_simulated,
    record_timing,
    require_clearance,
    timing_start_data,
)
from labkit.study.participant_screen import ParticipantScreen
from labkit.study.plan import plan_session
from labkit.study.questionnaire_phase import run_questionnaire, simulated_answers
from labkit.study.resume import (
    open_session,
    recover_interrupted,
    restore_memory,
    session_clock,
    session_seed,
)
from labkit.study.session_context import SessionContext
from labkit.study.session_devices import SessionDevices
from labkit.study.session_options import CLOCKS, PARTICIPANT_KINDS, LiveLink, SessionOptions
from labkit.study.session_outcome import SessionOutcome
from labkit.study.session_trials import session_trial_spec
from labkit.study.session_ui import BACK, AbortChoice, QuietUI, SessionUI
from labkit.study.stop_requests import SessionInterruptedError, StopRequests
from labkit.study.trial_attempt import TrialAttempts

__all__ = [
    "BACK",
    "CLOCKS",
    "PARTICIPANT_KINDS",
    "AbortChoice",
    "LiveLink",
    "PreflightError",
    "QuietUI",
    "SessionInterruptedError",
    "SessionOptions",
    "SessionOutcome",
    "SessionStoppedError",
    "SessionUI",
    "plan_session",
    "run_session",
    "session_seed",
    "session_trial_spec",
    "simulated_answers",
]


class _Session:
    """One call of :func:`run_session`: the steps in order, each done by its own module."""

    def __init__(self, ctx: SessionContext, lock: SessionLock, preflight: Clearance | None) -> None:
        self.ctx = ctx
        self.stops = StopRequests(lock, ctx.code)
        #: Space held on the study's disk, given back to record a trial's end when it fills.
        self.reserve = DiskReserve(lock.path.with_suffix(".reserve"))
        self.timing = require_clearance(ctx.options, preflight)
        self.attempts = TrialAttempts(ctx, self.stops, self.reserve, timing_start_data(self.timing))

    def run(self) -> SessionOutcome:
        with self.stops.watch(), self.reserve:
            try:
                return self._run()
            except KeyboardInterrupt:
                raise self.stops.interrupted() from None
            except EndSession as ended:
                ended.outcome.ended_early = True
                self.ctx.ui.session_finished(ended.outcome)
                return ended.outcome
            except OSError as error:  # a write outside the recorder and the ledger
                if is_disk_full(error):
                    raise disk_full_error(self.ctx.ledger.folder, "writing the session") from None
                raise RecordError(f"writing the session failed: {error}") from None

    def _run(self) -> SessionOutcome:
        ctx, ledger, code = self.ctx, self.ctx.ledger, self.ctx.code
        opened = open_session(ctx)
        session_id, seed = opened.session_id, opened.seed
        record_timing(ctx, session_id, self.timing)
        record_simulated(ctx, session_id)
        outcome = SessionOutcome(code, session_id, opened.resumed)
        ctx.ui.session_started(
            code,
            list(ctx.participant.condition_order),
            opened.resumed,
            ledger.trials(code, session_id=session_id),
        )
        recover_interrupted(ctx, outcome)
        clock = session_clock(ctx, session_id)
        answered = {r.block_id for r, _ in ledger.answers(session_id)}
        blocks = ledger.blocks(session_id)
        with SessionDevices(ctx.protocol, ctx.options, ctx.participant, seed) as devices:
            if opened.resumed and devices.simulated is not None:
                restore_memory(ctx, session_id, devices.simulated)
            screen: ParticipantScreen | None = None
            for block in blocks:
                trials = [
                    t for t in ledger.trials(code, session_id=session_id) if t.block_id == block.id
                ]
                pending = [t for t in trials if t.state is TrialState.PLANNED]
                if not pending and block.id in answered:
                    continue
                name = ctx.protocol.condition(block.condition).name
                ctx.ui.block_started(block.position, block.condition, name)
                for trial in pending:
                    run_until_done(
                        ctx, self.stops, self.attempts, trial, seed, clock, devices, outcome
                    )
                screen = ParticipantScreen.for_session(ctx, devices, clock, block.condition)
                if block.id not in answered:
                    with self.stops.asking_person(
                        f"the questionnaire on {name} was asked (its answers are saved "
                        "only once it is complete, so it is asked again)"
                    ):
                        run_questionnaire(ctx, session_id, block, devices.simulated, screen)
                    outcome.questionnaires += 1
                if block is not blocks[-1]:
                    screen.show(PhaseCard.of("break"))
            if screen is not None:
                screen.show(PhaseCard.of("done"))
        ledger.end_session(session_id)
        outcome.finished = True
        ctx.ui.session_finished(outcome)
        return outcome


def run_session(
    folder: str | Path,
    code: str,
    options: SessionOptions,
    ui: SessionUI | None = None,
    *,
    preflight: Clearance | None = None,
) -> SessionOutcome:
    """Run (or resume) participant ``code``'s session in the study at ``folder``.

    Parameters
    ----------
    folder : path-like
        The study folder.
    code : str
        The participant's pseudonymous id.
    options : SessionOptions
        Robot backend, participant kind, clock, confirmations.
    ui : SessionUI, optional
        The experimenter's side; :class:`QuietUI` by default.
    preflight : PreflightResult, optional
        The checks before the session (:func:`labkit.preflight.run_preflight` with the same
        options): required of a wall-clock session; a session given them is refused when a
        device is not ready or this PC's timing failed without ``accept_timing``
        (:class:`PreflightError`, with the message ``labkit session run`` prints).

    Returns
    -------
    SessionOutcome
        What ran in this call.
    """
    with open_study(folder) as ledger:
        ledger.participant(code)  # an unknown id: "no participant ...", before any file
        with SessionLock(ledger.folder, code) as lock:
            ctx = SessionContext.open(ledger, code, options, ui or QuietUI())
            return _Session(ctx, lock, preflight).run()

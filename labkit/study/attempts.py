"""A planned trial until it is done: confirmed, run, and after an abort retried, skipped or the
session ended.

The experimenter confirms each trial (the robot's reset is announced first); a familiarisation
may be declined. When an attempt aborts, its rerun is already planned (attempt + 1), and the
experimenter chooses: run it again now, skip it with a reason (recorded as a protocol deviation)
or end the session here (:class:`EndSession`; the same command resumes at this trial).
"""

from __future__ import annotations

from labkit.clock import Clock
from labkit.errors import StudyError
from labkit.protocol.goal_words import goal_words
from labkit.record.models import EndReason, Trial, TrialState
from labkit.record.numbering import TrialNumber
from labkit.study.participant_screen import ParticipantScreen
from labkit.study.session_context import SessionContext
from labkit.study.session_devices import SessionDevices
from labkit.study.session_outcome import SessionOutcome
from labkit.study.stop_requests import StopRequests
from labkit.study.trial_attempt import TrialAttempts

__all__ = ["EndSession", "run_until_done"]


class EndSession(Exception):  # noqa: N818 - control flow, not an error
    """The experimenter chose to end the session after an abort."""

    def __init__(self, outcome: SessionOutcome) -> None:
        super().__init__("session ended by the experimenter")
        self.outcome = outcome


def run_until_done(
    ctx: SessionContext,
    stops: StopRequests,
    attempts: TrialAttempts,
    trial: Trial,
    seed: int,
    clock: Clock,
    devices: SessionDevices,
    outcome: SessionOutcome,
) -> None:
    """Run ``trial``; after an abort the experimenter retries it, skips it or ends."""
    ledger = ctx.ledger
    current: Trial | None = trial
    while current is not None:
        number = ctx.number(current)
        # The participant's screen says what comes (and, before practice, every key) while
        # the experimenter is asked to start; what it showed goes in the trial's start event.
        screen = ParticipantScreen.for_session(ctx, devices, clock, current.condition)
        shown = screen.get_ready(current.task, number)
        goal = goal_words(ctx.protocol.task(current.task))
        ctx.ui.announce_trial(current, number, _robot_note(ctx, current), goal=goal)
        if ctx.options.participant == "human":
            _record_goal_shown(ctx, current, number, goal)
        with stops.asking_person(f"waiting to start {number}"):
            confirmed = ctx.ui.confirm_trial(current, practice=current.practice)
        if not confirmed:
            if not current.practice:
                raise StudyError("only a familiarisation may be skipped")
            ledger.trial_aborted(
                current.id,
                "familiarisation skipped by the experimenter",
                end_reason=EndReason.SKIPPED,
                retry=False,
            )
            return
        stops.running = f"{number} ({current.task} in {current.condition})"
        try:
            attempts.run(current, seed, clock, devices, outcome, screen_shown=shown)
        except BaseException:
            # A withdrawal, Ctrl-C or a failure ends the session inside the trial: the robot
            # is stopped, and the window's last card must say so, not "the next trial is
            # being prepared" (the screen's default once its game stops).
            screen.stopped_card()
            raise
        stops.running = None
        done = ledger.trial(current.id)
        screen.after_trial(aborted=done.state is not TrialState.COMPLETE)
        if done.state is TrialState.COMPLETE:
            return
        rerun = ledger.next_unfinished_trial(ctx.code)
        if rerun is None or rerun.retry_of_id != done.id:
            return
        with stops.asking_person(f"asking what to do after {number} aborted"):
            choice = ctx.ui.after_abort(done, number)
        if choice.action == "end":
            raise EndSession(outcome)
        if choice.action == "skip":
            _skip(ctx, rerun, number, done, choice.reason, outcome)
            return
        current = rerun


def _record_goal_shown(ctx: SessionContext, trial: Trial, number: TrialNumber, goal: str) -> None:
    """What the experimenter's terminal showed before the trial, as a ``shown`` ledger note on
    the attempt (the trial's start event already records the true goal's id)."""
    task = ctx.protocol.task(trial.task)
    ctx.ledger.add_note(
        f"[{ctx.code}] before {number} ({trial.task} in {trial.condition}), attempt "
        f"{trial.attempt}, the experimenter's terminal showed the goal {task.true_goal!r}: {goal}",
        kind="shown",
        session_id=trial.session_id,
        trial_id=trial.id,
    )


def _skip(
    ctx: SessionContext,
    rerun: Trial,
    number: TrialNumber,
    aborted: Trial,
    reason: str,
    outcome: SessionOutcome,
) -> None:
    """Go on without the trial: its planned rerun is aborted as skipped, a deviation noted."""
    ctx.ledger.trial_aborted(
        rerun.id,
        f"skipped by the experimenter: {reason}",
        end_reason=EndReason.SKIPPED,
        retry=False,
    )
    ctx.ledger.add_note(
        f"[{ctx.code}] {number} ({aborted.task} in {aborted.condition}) skipped after "
        f"attempt {aborted.attempt} ended by {aborted.end_reason}: {reason}",
        kind="deviation",
        session_id=aborted.session_id,
        trial_id=aborted.id,
    )
    outcome.skipped.append(f"{number}: {reason}")


def _robot_note(ctx: SessionContext, trial: Trial) -> str:
    """How the robot gets to the trial's start pose, for the experimenter."""
    task = ctx.protocol.task(trial.task)
    if ctx.options.robot == "franka":
        return (
            f"The robot drives itself to the start pose of {task.name} when the trial "
            "starts: make sure its workspace is clear and the object is in its gripper."
        )
    return (
        f"The simulated robot ({ctx.options.robot}) resets itself to the start pose "
        "automatically: nothing to do."
    )

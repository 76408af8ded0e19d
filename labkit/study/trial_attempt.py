"""One attempt at a trial: recorded from its first message, its end in the ledger at once.

The trial is marked ``running`` (with its file's name) before its recorder writes anything, the
trial loop runs it, and its end is committed: complete (the file's hash, counts, metrics), or
aborted with its reason (which plans its rerun). Its devices are opened before it is marked
running: one that cannot be (a device gone) leaves the trial planned, without a file, and the
same command resumes at it. A trial that raises — Ctrl-C, a full disk, a device error — is
closed as far as possible and recorded aborted before the error goes on, so nothing recorded is
lost and the same command resumes at its rerun. A session stopped from outside ends the trial
as ``aborted`` with the stop's reason and end reason.
"""

from __future__ import annotations

import contextlib
import json

from labkit.clock import Clock
from labkit.errors import TrialStateError
from labkit.feedback.stack import recorded_topics
from labkit.record.atomic import write_atomic
from labkit.record.disk import DiskFullError, DiskReserve, disk_full_error, is_disk_full
from labkit.record.models import EndReason, Trial
from labkit.record.recorder import RecordingSummary, TrialRecorder
from labkit.study.scheduler import DeadlineRule
from labkit.study.session_context import SessionContext
from labkit.study.session_devices import SessionDevices
from labkit.study.session_outcome import SessionOutcome
from labkit.study.session_trials import memory_path, recording_path, session_trial_spec
from labkit.study.stop_requests import StopRequests
from labkit.study.trial import Recorder, TrialResult
from labkit.study.trial_loop import TrialLoop

__all__ = ["TrialAttempts"]


class TrialAttempts:
    """Runs attempts at a session's trials, recording each and its end in the ledger.

    Parameters
    ----------
    ctx : SessionContext
    stops : StopRequests
        The session's stop requests (a stop ends the running trial).
    reserve : DiskReserve
        Space held on the study's disk, given back to record a trial's end when it fills.
    start_data : dict
        Added to every trial's start event (the session's timing check).
    """

    def __init__(
        self,
        ctx: SessionContext,
        stops: StopRequests,
        reserve: DiskReserve,
        start_data: dict[str, object],
    ) -> None:
        self.ctx = ctx
        self.stops = stops
        self.reserve = reserve
        self.start_data = start_data

    def run(
        self,
        trial: Trial,
        seed: int,
        clock: Clock,
        devices: SessionDevices,
        outcome: SessionOutcome,
        *,
        screen_shown: dict[str, object] | None = None,
    ) -> None:
        """Run attempt ``trial`` and record how it ended (see the module doc).

        ``screen_shown`` is the card the participant's screen showed before it (the
        instruction, the key bindings), recorded in the start event as ``screen``.
        """
        ctx, options = self.ctx, self.ctx.options
        path = recording_path(ctx.ledger.folder, ctx.code, trial, ctx.number(trial))
        metadata = {
            "study": ctx.study_name,
            "participant": ctx.code,
            "session": trial.session_id,
            "condition": trial.condition,
            "task": trial.task,
            "trial": trial.id,
            "protocol_sha256": ctx.protocol.sha256,
            "seed": seed,
            "attempt": trial.attempt,
            "practice": trial.practice,
            "clock": options.clock_kind,
            "robot": options.robot,
            "wristband": options.wristband,
        }
        spec = session_trial_spec(
            ctx.protocol, trial, seed=seed, names=(ctx.code, trial.position, trial.attempt)
        )
        # The channels' topics (a plugin channel that no longer loads fails here, still planned).
        topics = recorded_topics(ctx.protocol.condition(trial.condition).channels)
        self.stops.check()
        # The devices first: one that cannot be opened (a wristband gone just before the trial)
        # raises while the trial is still planned, with no file, and the same command resumes.
        trial_devices = devices.for_trial(clock, trial.condition)
        ctx.ledger.trial_running(trial.id, path, nominal_rate_hz=ctx.protocol.control_rate_hz)
        recorder = TrialRecorder(path, metadata=metadata, topics=topics)
        live = options.live
        sink: Recorder = recorder
        if live is not None:
            live.begin_trial(recorder.write, clock.now_ns)
            sink = live.tap(recorder)
        loop = TrialLoop(
            spec,
            trial_devices,
            sink,
            clock,
            realtime=options.realtime,
            deadline_rule=DeadlineRule.from_timing(ctx.protocol.timing),
            start_data=self.start_data
            if screen_shown is None
            else {**self.start_data, "screen": screen_shown},
        )
        try:
            try:
                with self.stops.running_trial(loop), ctx.ui.watch_trial(trial, loop):
                    result = loop.run()
            finally:
                if live is not None:
                    live.end_trial()
            summary = recorder.close()
            if devices.simulated is not None:  # before the ledger: what the trial's end records
                write_atomic(memory_path(path), json.dumps(devices.simulated.memory()).encode())
        except BaseException as error:
            self._abort_failed(trial, recorder, error)
            raise
        try:
            self._end_trial(trial, result, summary, outcome)
        except DiskFullError as error:
            # The ledger could not record the trial's end: give back the reserve and record
            # it as aborted (its file is complete and kept), then stop.
            self.reserve.release()
            with contextlib.suppress(TrialStateError):
                ctx.ledger.trial_aborted(
                    trial.id, f"error: {error}", end_reason=EndReason.ERROR, summary=summary
                )
            raise

    def _abort_failed(self, trial: Trial, recorder: TrialRecorder, error: BaseException) -> None:
        """A trial that raised: close its file if possible and record it aborted, at once."""
        ledger = self.ctx.ledger
        full = is_disk_full(error)
        if full:
            self.reserve.release()  # room to finish the file and commit the abort
        summary = _close_quietly(recorder)
        if isinstance(error, KeyboardInterrupt):
            reason, end = "interrupted by the experimenter (Ctrl-C)", EndReason.INTERRUPTED
        elif full:
            reason, end = f"the disk is full: {error}", EndReason.ERROR
        else:
            reason, end = f"error: {error}", EndReason.ERROR
        ledger.trial_aborted(trial.id, reason, end_reason=end, summary=summary)
        if full and not isinstance(error, DiskFullError):
            raise disk_full_error(ledger.folder, f"recording trial {trial.id}") from error

    def _end_trial(
        self, trial: Trial, result: TrialResult, summary: RecordingSummary, outcome: SessionOutcome
    ) -> None:
        ledger = self.ctx.ledger
        self._record_faults(trial, result)
        if self.stops.reason is not None:
            ledger.trial_aborted(
                trial.id,
                f"session stopped: {self.stops.reason}",
                end_reason=self.stops.end_reason,
                summary=summary,
            )
            self.stops.check()
        if result.aborted:
            ledger.trial_aborted(
                trial.id,
                f"{result.end_reason}: {result.detail}",
                end_reason=result.end_reason,
                summary=summary,
            )
            outcome.trials_aborted += 1
        else:
            metrics = {
                k: float(v)
                for k, v in result.metrics.items()
                if isinstance(v, int | float) and not isinstance(v, bool)
            }
            ledger.trial_complete(trial.id, summary, metrics, end_reason=result.end_reason)
        outcome.trials_run += 1
        self.ctx.ui.trial_finished(trial, result)

    def _record_faults(self, trial: Trial, result: TrialResult) -> None:
        ledger = self.ctx.ledger
        if result.end_reason in ("joystick_lost", "deadline_missed", "safety_stop", "error"):
            ledger.add_fault(
                "controller",
                result.end_reason,
                detail=result.detail,
                session_id=trial.session_id,
                trial_id=trial.id,
                log_time_ns=result.end_ns,
            )
        # Faults that did not stop the trial (the wristband's): recorded, and the trial is
        # marked degraded rather than aborted; the robot never stopped for them.
        for device, code, log_time_ns, detail in result.device_faults:
            ledger.add_fault(
                device,
                code,
                detail=detail or None,
                severity="warning",
                session_id=trial.session_id,
                trial_id=trial.id,
                log_time_ns=log_time_ns,
            )
        if result.device_faults:
            ledger.mark_degraded(trial.id)


def _close_quietly(recorder: TrialRecorder) -> RecordingSummary | None:
    """Close the recorder after a failure; its summary, or ``None`` if it failed too."""
    try:
        return recorder.close()
    except Exception:
        return None

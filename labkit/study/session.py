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

The experimenter-facing side (prompts, progress, the key that ends a trial) is a
:class:`SessionUI`; the CLI passes a rich console UI, the demo a quiet one.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import secrets
import signal
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from labkit.clock import Clock, VirtualClock, WallClock
from labkit.errors import RecordError, StudyError, TrialStateError
from labkit.record.atomic import write_atomic
from labkit.record.disk import DiskFullError, DiskReserve, disk_full_error, is_disk_full
from labkit.record.ledger import Ledger
from labkit.record.models import EndReason, Trial, TrialState
from labkit.record.numbering import TrialNumber, trial_numbers
from labkit.record.paths import inside
from labkit.record.recorder import TrialRecorder
from labkit.record.session_lock import SessionLock, SessionStoppedError
from labkit.record.study_folder import open_study
from labkit.seeding import check_seed
from labkit.spec.protocol import Protocol as StudyProtocol
from labkit.spec.questionnaire import Item
from labkit.study.enrolment import study_protocol
from labkit.study.participant import ParticipantFactory, Respondent
from labkit.study.plan import plan_session
from labkit.study.scheduler import DeadlineRule
from labkit.study.timing_check import TimingCheck, TimingError
from labkit.study.trial import TrialResult, TrialSpec
from labkit.study.trial_loop import TrialLoop

__all__ = [
    "BACK",
    "CLOCKS",
    "PARTICIPANT_KINDS",
    "AbortChoice",
    "LiveLink",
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

CLOCKS = ("wall", "virtual")
#: What :meth:`SessionUI.ask_answer` returns to go back and correct the previous answer.
BACK = "back"
PARTICIPANT_KINDS = ("human", "sim")
_QUESTIONNAIRE = "post_condition"



class LiveLink(Protocol):
    """What a session needs from the live server (``labkit.live.LiveServer``; the CLI makes it,
    so the study layer does not depend on the live package)."""

    def begin_trial(self, write: Callable[[str, int, Any], None],
                    clock_ns: Callable[[], int]) -> None:
        """Record the clients' echoes and calibration with ``write``, stamped on ``clock_ns``."""

    def tap(self, recorder: Any) -> Any:
        """``recorder`` wrapped so that every message written is also published live."""

    def end_trial(self) -> None:
        """Stop recording into the trial's file (it is about to close)."""

    def status(self) -> Any:
        """The headset's state for the devices check."""

@dataclass(frozen=True)
class SessionOptions:
    """How to run a session.

    Attributes
    ----------
    robot : str
        Robot backend: ``sim`` (kinematic, default), ``pybullet`` or ``franka``.
    participant : str
        ``human`` (joystick, mouse, questionnaire at the terminal) or ``sim`` (the simulated
        participant drives joystick and mouse and answers the questionnaire).
    clock : str or None
        ``virtual`` (as fast as possible; the default with a simulated participant) or ``wall``
        (real time; the default with a person).
    yes : bool
        Skip the experimenter's confirmations (dry runs and tests).
    familiarisation : bool
        Run each condition's familiarisation (a practice trial) before its trials.
    seed : int or None
        The session's seed; by default derived from the study and participant for simulated
        participants (reproducible) and drawn at random for people. Always recorded.
    joystick : str
        ``pygame`` (a gamepad) or ``keyboard`` (the fallback), for a person.
    window : bool
        Open the distractor window for a person (``False``: a model without a screen).
    fullscreen : bool
        Open the distractor window full screen.
    realtime : bool
        Run wall-clock trials under ``SCHED_FIFO`` where the process is permitted
        (:mod:`labkit.study.realtime`); each trial's start event records whether it did.
    wristband : str
        Where the haptic prompts go: ``sim`` (the twin, default) or the serial port of a
        wristband with labkit's firmware, ``PORT[@BAUD]`` (``/dev/rfcomm0``; needs the wall
        clock). Recorded with the session and in every trial file's metadata.
    simulated : ParticipantFactory or None
        With ``participant="sim"``: builds the simulated participant
        (``labkit.sim.SimulatedParticipant.from_protocol``). The caller hands it down, so the
        study layer never imports :mod:`labkit.sim`.
    live : LiveLink or None
        A started live server (``labkit.live.LiveServer``, from ``session run --live``): every
        recorded message is also offered to it, and it records the headset's echoes and
        calibration in the trial's file. Wall-clock sessions only.
    timing : TimingCheck or None
        The start-up timing check of this PC (``labkit.bench.loop.check_timing``); a
        wall-clock session refuses to run without one, and with a failing one unless
        ``accept_timing``. Virtual-clock sessions need none.
    accept_timing : bool
        Run although the timing check failed (recorded in the ledger and each start event).
    sim_params_sha256 : str or None
        The sha256 of the parameters file ``simulated`` draws from (``--sim-params``); it is
        recorded in the session's provenance.
    """

    robot: str = "sim"
    participant: str = "human"
    clock: str | None = None
    yes: bool = False
    familiarisation: bool = True
    seed: int | None = None
    joystick: str = "pygame"
    window: bool = True
    fullscreen: bool = False
    realtime: bool = True
    simulated: ParticipantFactory | None = None
    live: LiveLink | None = None
    timing: TimingCheck | None = None
    accept_timing: bool = False
    sim_params_sha256: str | None = None
    wristband: str = "sim"

    def __post_init__(self) -> None:
        if self.participant not in PARTICIPANT_KINDS:
            raise StudyError(f"--participant must be one of {', '.join(PARTICIPANT_KINDS)}; "
                             f"got {self.participant!r}")
        if self.clock is not None and self.clock not in CLOCKS:
            raise StudyError(f"--clock must be one of {', '.join(CLOCKS)}; got {self.clock!r}")
        if self.participant == "sim" and self.simulated is None:
            raise StudyError("a simulated session needs the simulated participant's factory: "
                             "SessionOptions(participant='sim', "
                             "simulated=labkit.sim.SimulatedParticipant.from_protocol)")
        if self.wristband != "sim":
            from labkit.devices.wristband_serial import parse_port_spec

            parse_port_spec(self.wristband)  # a malformed PORT@BAUD: one clear error now
            if self.clock_kind != "wall":
                raise StudyError(f"a serial wristband ({self.wristband}) plays in real time; "
                                 "run the session with --clock wall (or --wristband sim)")
        if self.participant == "human" and self.clock_kind == "virtual":
            raise StudyError("a person cannot take part on a virtual clock; use --clock wall "
                             "or --participant sim")
        if self.live is not None and self.clock_kind != "wall":
            raise StudyError("--live needs a wall-clock session (a virtual clock runs faster "
                             "than anyone could watch); add --clock wall or drop --live")

    @property
    def clock_kind(self) -> str:
        """The clock this session runs on."""
        return self.clock or ("virtual" if self.participant == "sim" else "wall")


@dataclass
class SessionOutcome:
    """What one call of :func:`run_session` did."""

    participant: str
    session_id: int
    resumed: bool
    trials_run: int = 0
    trials_aborted: int = 0
    recovered: list[str] = field(default_factory=list)
    questionnaires: int = 0
    finished: bool = False
    #: Trials skipped by the experimenter after an abort (``"trial 3 of 16: reason"``).
    skipped: list[str] = field(default_factory=list)
    #: Set when the experimenter ended the session before its end (it resumes later).
    ended_early: bool = False


@dataclass(frozen=True)
class AbortChoice:
    """What the experimenter chose after an aborted trial.

    Attributes
    ----------
    action : str
        ``retry`` (run it again now), ``skip`` (go on without it; ``reason`` is required and
        recorded as a protocol deviation) or ``end`` (end the session here; the same command
        resumes it, at this trial).
    reason : str
        Why the trial is skipped.
    """

    action: str
    reason: str = ""

    def __post_init__(self) -> None:
        if self.action not in ("retry", "skip", "end"):
            raise StudyError(f"after an abort the choice is retry, skip or end; "
                             f"got {self.action!r}")
        if self.action == "skip" and not self.reason.strip():
            raise StudyError("skipping a trial needs a reason (it is recorded as a deviation)")


class SessionInterruptedError(StudyError):
    """Ctrl-C (SIGINT) ended the session; the message says what was running and what is kept."""


class SessionUI(Protocol):
    """The experimenter's side of a session."""

    def session_started(self, code: str, order: list[str], resumed: bool,
                        trials: list[Trial]) -> None:
        """Show the participant, their condition order and the plan."""
        ...

    def trial_recovered(self, trial: Trial, detail: str) -> None:
        """An interrupted trial was marked aborted and its file recovered."""
        ...

    def block_started(self, position: int, condition: str, name: str) -> None:
        """A new condition starts."""
        ...

    def announce_trial(self, trial: Trial, number: TrialNumber, robot_note: str) -> None:
        """Say which trial is next (the participant's own number) and how the robot resets."""
        ...

    def confirm_trial(self, trial: Trial, *, practice: bool) -> bool:
        """Ask to start the trial; ``False`` skips it (allowed for familiarisation only)."""
        ...

    def after_abort(self, trial: Trial, number: TrialNumber) -> AbortChoice:
        """The trial aborted (``trial.end_reason``): retry it, skip it with a reason, or end."""
        ...

    def watch_trial(self, trial: Trial, loop: TrialLoop) -> contextlib.AbstractContextManager[Any]:
        """Show progress while ``loop`` runs, and let the experimenter end it (``loop.stop``)."""
        ...

    def trial_finished(self, trial: Trial, result: TrialResult) -> None:
        """Show how the trial ended."""
        ...

    def ask_answer(self, item: Item, points: int, condition_name: str, *,
                   position: tuple[int, int], can_decline: bool = False,
                   previous: str | None = None) -> int | str | None:
        """One questionnaire answer (item ``k`` of ``n`` = ``position``): an integer in
        1..``points``, ``None`` for "prefer not to answer" (only when ``can_decline``), or
        :data:`BACK` to correct the previous item's answer first. ``previous`` is the answer
        given before, as text, when the item is asked again to be corrected."""
        ...

    def ask_comment(self, condition_name: str) -> str | None:
        """The participant's optional free-text comment."""
        ...

    def session_finished(self, outcome: SessionOutcome) -> None:
        """The session is complete."""
        ...


class QuietUI:
    """A :class:`SessionUI` that confirms everything and shows nothing (the demo's workers)."""

    def session_started(self, code: str, order: list[str], resumed: bool,
                        trials: list[Trial]) -> None:
        """Nothing to show."""

    def trial_recovered(self, trial: Trial, detail: str) -> None:
        """Nothing to show."""

    def block_started(self, position: int, condition: str, name: str) -> None:
        """Nothing to show."""

    def announce_trial(self, trial: Trial, number: TrialNumber, robot_note: str) -> None:
        """Nothing to show."""

    def confirm_trial(self, trial: Trial, *, practice: bool) -> bool:
        """Always start."""
        return True

    def after_abort(self, trial: Trial, number: TrialNumber) -> AbortChoice:
        """Always run it again (a dry run's reruns)."""
        return AbortChoice("retry")

    def watch_trial(self, trial: Trial, loop: TrialLoop) -> contextlib.AbstractContextManager[Any]:
        """No display."""
        return contextlib.nullcontext()

    def trial_finished(self, trial: Trial, result: TrialResult) -> None:
        """Nothing to show."""

    def ask_answer(self, item: Item, points: int, condition_name: str, *,
                   position: tuple[int, int], can_decline: bool = False,
                   previous: str | None = None) -> int | str | None:
        """A quiet UI has nobody to ask."""
        raise StudyError("QuietUI cannot ask a person; run with --participant sim")

    def ask_comment(self, condition_name: str) -> str | None:
        """No comment."""
        return None

    def session_finished(self, outcome: SessionOutcome) -> None:
        """Nothing to show."""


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


def session_trial_spec(protocol: StudyProtocol, trial: Any, *, seed: int,
                       names: tuple[str | int, ...]) -> TrialSpec:
    """The :class:`TrialSpec` of a planned session trial (``task``, ``condition``, ``practice``).

    A familiarisation runs for the protocol's maximum and does not end at the goal; ``names``
    (participant, position, attempt) seed the trial's own streams.
    """
    return TrialSpec(
        protocol=protocol, task_id=trial.task, condition_id=trial.condition, seed=seed,
        practice=trial.practice,
        time_limit_s=protocol.familiarisation_max_s if trial.practice else None,
        end_at_goal=not trial.practice, names=names,
    )


def simulated_answers(protocol: StudyProtocol, respondent: Respondent,
                      condition: str) -> dict[str, int | None]:
    """A simulated participant's questionnaire about ``condition``, every answer validated."""
    questionnaire = protocol.questionnaire
    return {item.id: questionnaire.check_answer(item.id, respondent.answer(item, condition))
            for item in questionnaire.items}


# ---------------------------------------------------------------------------- the runner
class _Runner:
    def __init__(self, ledger: Ledger, code: str, options: SessionOptions, ui: SessionUI,
                 lock: SessionLock) -> None:
        self.ledger = ledger
        self.code = code
        self.options = options
        self.ui = ui
        self.lock = lock
        self.protocol = study_protocol(ledger)
        self.study_name = ledger.study().name
        self.participant = ledger.participant(code)
        # A stop request (request_stop from another process) and what it must interrupt.
        self._stop_reason: str | None = None
        # How the stop request says the running trial ended (withdrawn, excluded...): the one
        # source for both the trial's file and its ledger row.
        self._stop_end = EndReason.INTERRUPTED
        self._state = threading.Lock()
        self._loop: TrialLoop | None = None
        self._waiting = False
        #: Space held on the study's disk, given back to record a trial's end when it fills.
        self.reserve = DiskReserve(lock.path.with_suffix(".reserve"))
        self._main = (threading.get_ident()
                      if threading.current_thread() is threading.main_thread() else None)
        if self._main is not None and signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
            # A process started in the background (nohup, `cmd &` in a script, a CI job)
            # inherits SIGINT ignored, and then a withdrawal could not interrupt a question
            # (see _on_stop): the session takes SIGINT back.
            signal.signal(signal.SIGINT, signal.default_int_handler)
        self.timing = self._check_timing()
        self._start_data = {} if self.timing is None else {"timing_check":
                                                           self.timing.as_dict()}
        # What the session is doing, for an accurate message if Ctrl-C ends it.
        self._doing = "starting the session (nothing recorded yet)"
        self._running: Trial | None = None

    # -- a stop requested by another command ------------------------------------------------
    def _on_stop(self, reason: str) -> None:
        """Called on the lock's watcher thread: end the trial, or interrupt a wait for input."""
        with self._state:
            # The end reason first: the main thread reads it once it sees _stop_reason.
            self._stop_end = EndReason(self.lock.requested_end_reason())
            self._stop_reason = reason
            if self._loop is not None:
                self._loop.stop.set(f"session stopped: {reason}", self._stop_end.value)
            elif self._waiting and self._main is not None:
                # A person is being asked something (a blocking read on the main thread):
                # interrupt it as Ctrl-C would; nothing half-answered is stored.
                signal.pthread_kill(self._main, signal.SIGINT)

    @contextlib.contextmanager
    def _asking_person(self) -> Iterator[None]:
        with self._state:
            self._check_stop()
            self._waiting = True
        try:
            yield
        finally:
            with self._state:
                self._waiting = False

    def _stopped(self) -> SessionStoppedError:
        return SessionStoppedError(
            f"the session of {self.code!r} was stopped: {self._stop_reason}; its running "
            f"trial is kept as aborted and nothing more was recorded")

    def _check_stop(self) -> None:
        if self._stop_reason is not None:
            raise self._stopped()

    # -- the session row ----------------------------------------------------------------
    def open_session(self) -> tuple[int, int, bool]:
        """(session id, seed, resumed): the unfinished session, or a new planned one."""
        p = self.ledger.runnable_participant(self.code)
        sessions = self.ledger.sessions(self.code)
        # A session is unfinished until it is stamped ended (after its last questionnaire),
        # so a kill after its last trial, or before its plan was stored, still resumes it.
        unfinished = [s for s in sessions if s.ended_utc_ns is None]
        if unfinished:
            session = unfinished[-1]
            if session.clock_kind != self.options.clock_kind:
                raise StudyError(
                    f"session {session.id} of {self.code} ran on the {session.clock_kind} clock; "
                    f"resume it with --clock {session.clock_kind}")
            if not self.ledger.trials(self.code, session_id=session.id):
                self._plan(session.id, session.seed, list(p.condition_order))
            return session.id, session.seed, True
        if sessions:
            raise StudyError(f"participant {self.code!r} has completed every planned trial; "
                             f"see `labkit session status {self.ledger.folder} {self.code}`")
        seed = session_seed(self.study_name, self.code, self.options.seed,
                            simulated=self.options.participant == "sim")
        session = self.ledger.start_session(self.code, seed=seed,
                                            clock_kind=self.options.clock_kind,
                                            robot_backend=self.options.robot,
                                            participant_kind=self.options.participant,
                                            wristband=self.options.wristband)
        self._plan(session.id, seed, list(p.condition_order))
        return session.id, seed, False

    def _plan(self, session_id: int, seed: int, order: list[str]) -> None:
        # One transaction for the plan, then the provenance; a kill between start_session
        # and here leaves a session without trials, which open_session plans again.
        self.ledger.plan_trials(session_id, plan_session(
            self.protocol, order, familiarisation=self.options.familiarisation))
        self.ledger.record_provenance(session_id=session_id, seeds={"session": seed},
                                      sim_params_sha256=self.options.sim_params_sha256)

    # -- recovery -------------------------------------------------------------------------
    def recover_interrupted(self, outcome: SessionOutcome) -> None:
        from labkit.record.recover import recover_trial_file

        for trial in self.ledger.trials(self.code, session_id=outcome.session_id):
            if trial.state is not TrialState.RUNNING:
                continue
            report = (recover_trial_file(self.ledger.folder / trial.mcap_path)
                      if trial.mcap_path else None)
            detail = "no recording was written"
            if report is not None:
                span = ((report.last_log_time_ns or 0) - (report.first_log_time_ns or 0)) / 1e9
                detail = (f"kept {report.message_count} messages ({span:.2f} s) in "
                          f"{report.output.name}")
            self.ledger.trial_aborted(
                trial.id, "interrupted: the session process ended during the trial "
                f"(crash, SIGKILL or power loss); {detail}", end_reason=EndReason.CRASH,
                summary=report, file_written=report is not None)
            outcome.recovered.append(f"trial {trial.id}: {detail}")
            self.ui.trial_recovered(trial, detail)

    # -- one trial ------------------------------------------------------------------------
    def _clock(self, session_id: int) -> Clock:
        if self.options.clock_kind == "wall":
            return WallClock()
        # Continue the virtual timeline after whatever this session already recorded, so
        # a resumed session's log times stay increasing.
        last = max((t.last_log_time_ns or 0 for t in self.ledger.trials(
            self.code, session_id=session_id)), default=0)
        clock = VirtualClock()
        if last > clock.now_ns():
            clock.advance(last - clock.now_ns() + 1_000_000_000)
        return clock

    def recording_path(self, trial: Trial) -> Path:
        kind = "practice" if trial.practice else trial.task
        # Every part is validated (the participant id at enrolment and by the session lock,
        # the condition and task ids by the protocol's schema); inside() checks the result.
        name = (f"{self.code}_s{trial.session_id}_p{trial.position:02d}_{trial.condition}_"
                f"{kind}_t{trial.id}_a{trial.attempt}.mcap")
        return inside(self.ledger.folder, "recordings", name)

    def run_trial(self, trial: Trial, seed: int, clock: Clock, devices: Any,
                  outcome: SessionOutcome) -> None:
        path = self.recording_path(trial)
        metadata = {
            "study": self.study_name, "participant": self.code, "session": trial.session_id,
            "condition": trial.condition, "task": trial.task, "trial": trial.id,
            "protocol_sha256": self.protocol.sha256, "seed": seed,
            "attempt": trial.attempt, "practice": trial.practice,
            "clock": self.options.clock_kind, "robot": self.options.robot,
            "wristband": self.options.wristband,
        }
        spec = session_trial_spec(self.protocol, trial, seed=seed,
                                  names=(self.code, trial.position, trial.attempt))
        self._check_stop()
        self.ledger.trial_running(trial.id, path, nominal_rate_hz=self.protocol.control_rate_hz)
        recorder = TrialRecorder(path, metadata=metadata)
        live = self.options.live
        sink: Any = recorder
        if live is not None:
            live.begin_trial(recorder.write, clock.now_ns)
            sink = live.tap(recorder)
        loop = TrialLoop(spec, devices.for_trial(clock, trial.condition), sink, clock,
                         realtime=self.options.realtime,
                         deadline_rule=DeadlineRule.from_timing(self.protocol.timing),
                         start_data=self._start_data)
        with self._state:
            self._loop = loop
            if self._stop_reason is not None:  # requested while the trial was being set up
                loop.stop.set(f"session stopped: {self._stop_reason}", self._stop_end.value)
        try:
            try:
                with self.ui.watch_trial(trial, loop):
                    result = loop.run()
            finally:
                with self._state:
                    self._loop = None
                if live is not None:
                    live.end_trial()
            summary = recorder.close()
            if devices.simulated is not None:  # before the ledger: what the trial's end records
                write_atomic(_memory_path(path), json.dumps(devices.simulated.memory()).encode())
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
                self.ledger.trial_aborted(trial.id, f"error: {error}", end_reason=EndReason.ERROR,
                                          summary=summary)
            raise

    def _abort_failed(self, trial: Trial, recorder: TrialRecorder, error: BaseException) -> None:
        """A trial that raised: close its file if possible and record it aborted, at once."""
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
        self.ledger.trial_aborted(trial.id, reason, end_reason=end, summary=summary)
        if full and not isinstance(error, DiskFullError):
            raise disk_full_error(self.ledger.folder, f"recording trial {trial.id}") from error

    def _end_trial(self, trial: Trial, result: TrialResult, summary: Any,
                   outcome: SessionOutcome) -> None:
        self._record_faults(trial, result)
        if self._stop_reason is not None:
            self.ledger.trial_aborted(trial.id, f"session stopped: {self._stop_reason}",
                                      end_reason=self._stop_end, summary=summary)
            self._check_stop()
        if result.aborted:
            self.ledger.trial_aborted(trial.id, f"{result.end_reason}: {result.detail}",
                                      end_reason=result.end_reason, summary=summary)
            outcome.trials_aborted += 1
        else:
            metrics = {k: float(v) for k, v in result.metrics.items()
                       if isinstance(v, int | float) and not isinstance(v, bool)}
            self.ledger.trial_complete(trial.id, summary, metrics, end_reason=result.end_reason)
        outcome.trials_run += 1
        self.ui.trial_finished(trial, result)

    def _record_faults(self, trial: Trial, result: TrialResult) -> None:
        if result.end_reason in ("joystick_lost", "deadline_missed", "safety_stop", "error"):
            self.ledger.add_fault("controller", result.end_reason, detail=result.detail,
                                  session_id=trial.session_id, trial_id=trial.id,
                                  log_time_ns=result.end_ns)
        # Faults that did not stop the trial (the wristband's): recorded, and the trial is
        # marked degraded rather than aborted; the robot never stopped for them.
        for device, code, log_time_ns, detail in result.device_faults:
            self.ledger.add_fault(device, code, detail=detail or None, severity="warning",
                                  session_id=trial.session_id, trial_id=trial.id,
                                  log_time_ns=log_time_ns)
        if result.device_faults:
            self.ledger.mark_degraded(trial.id)

    # -- the questionnaire ----------------------------------------------------------------
    def questionnaire(self, session_id: int, block: Any, devices: Any) -> None:
        questionnaire = self.protocol.questionnaire
        condition = self.protocol.condition(block.condition)
        answers: dict[str, int | None]
        if devices.simulated is not None:
            answers = dict(simulated_answers(self.protocol, devices.simulated, block.condition))
            comment = devices.simulated.comment(block.condition) or None
        else:
            answers = self._ask_questionnaire(condition.name)
            comment = self.ui.ask_comment(condition.name)
        self.ledger.add_answers(session_id, _QUESTIONNAIRE, answers,
                                block_position=block.position, comment=comment,
                                scale_max=questionnaire.points,
                                may_decline=questionnaire.may_decline)

    def _ask_questionnaire(self, condition_name: str) -> dict[str, int | None]:
        """A person's answers, item k of n; BACK asks the previous item again (nothing is
        stored until the whole block is answered)."""
        questionnaire = self.protocol.questionnaire
        items = questionnaire.items
        answers: dict[str, int | None] = {}
        k = 0
        while k < len(items):
            item = items[k]
            previous = None
            if item.id in answers:  # asked again after BACK: show what it was
                given = answers[item.id]
                previous = "prefer not to answer" if given is None else str(given)
            value = self.ui.ask_answer(item, questionnaire.points, condition_name,
                                       position=(k + 1, len(items)),
                                       can_decline=item.can_decline, previous=previous)
            if value == BACK:
                k = max(k - 1, 0)
                continue
            answers[item.id] = questionnaire.check_answer(
                item.id, value if isinstance(value, int) else None)
            k += 1
        return answers

    # -- the whole session ----------------------------------------------------------------
    def run(self) -> SessionOutcome:
        with self.lock.watch(self._on_stop), self.reserve:
            try:
                return self._run()
            except KeyboardInterrupt:
                if self._stop_reason is None:
                    raise self._interrupted() from None
                raise self._stopped() from None
            except _EndSession as ended:
                ended.outcome.ended_early = True
                self.ui.session_finished(ended.outcome)
                return ended.outcome
            except OSError as error:  # a write outside the recorder and the ledger
                if is_disk_full(error):
                    raise disk_full_error(self.ledger.folder, "writing the session") from None
                raise RecordError(f"writing the session failed: {error}") from None

    def _check_timing(self) -> TimingCheck | None:
        """The PC's timing check, required of wall-clock sessions (see SessionOptions)."""
        if self.options.clock_kind != "wall":
            return None
        if self.options.timing is None:
            raise TimingError("a wall-clock session needs the PC's timing check first "
                              "(labkit.bench.loop.check_timing); `labkit session run` runs it")
        return self.options.timing.require(self.options.accept_timing)

    def _record_timing(self, session_id: int) -> None:
        if self.timing is None:
            return
        accepted = " Started anyway: --accept-timing." if self.timing.accepted else ""
        self.ledger.add_note(f"[{self.code}] {self.timing.summary()}{accepted}",
                             kind="deviation" if self.timing.accepted else "note",
                             session_id=session_id)

    def _interrupted(self) -> SessionInterruptedError:
        resume = "Run the same command to resume"
        if self._running is not None:
            t = self._running
            return SessionInterruptedError(
                f"Interrupted (Ctrl-C) during {self._number(t)} ({t.task} in {t.condition}): "
                f"the robot was stopped, the trial is marked aborted (interrupted) and its file "
                f"kept. {resume}; it offers that trial again.")
        return SessionInterruptedError(
            f"Interrupted (Ctrl-C) while {self._doing}: no trial was running and nothing "
            f"recorded was lost. {resume}.")

    def _number(self, trial: Trial) -> TrialNumber:
        return trial_numbers(self.ledger.trials(self.code))[trial.id]

    def _robot_note(self, trial: Trial) -> str:
        task = self.protocol.task(trial.task)
        if self.options.robot == "franka":
            return (f"The robot drives itself to the start pose of {task.name} when the trial "
                    "starts: make sure its workspace is clear and the object is in its gripper.")
        return (f"The simulated robot ({self.options.robot}) resets itself to the start pose "
                "automatically: nothing to do.")

    def _run(self) -> SessionOutcome:
        from labkit.study.session_devices import SessionDevices

        session_id, seed, resumed = self.open_session()
        self._record_timing(session_id)
        outcome = SessionOutcome(self.code, session_id, resumed)
        self.ui.session_started(self.code, list(self.participant.condition_order), resumed,
                                self.ledger.trials(self.code, session_id=session_id))
        self.recover_interrupted(outcome)
        clock = self._clock(session_id)
        answered = {r.block_id for r, _ in self.ledger.answers(session_id)}
        blocks = self.ledger.blocks(session_id)
        with SessionDevices(self.protocol, self.options, self.participant, seed) as devices:
            if resumed and devices.simulated is not None:
                self._restore_memory(session_id, devices.simulated)
            for block in blocks:
                trials = [t for t in self.ledger.trials(self.code, session_id=session_id)
                          if t.block_id == block.id]
                pending = [t for t in trials if t.state is TrialState.PLANNED]
                if not pending and block.id in answered:
                    continue
                self.ui.block_started(block.position, block.condition,
                                      self.protocol.condition(block.condition).name)
                for trial in pending:
                    self._run_until_done(trial, seed, clock, devices, outcome)
                if block.id not in answered:
                    self._doing = (f"the questionnaire on "
                                   f"{self.protocol.condition(block.condition).name} was asked "
                                   "(its answers are saved only once it is complete, so it is "
                                   "asked again)")
                    with self._asking_person():
                        self.questionnaire(session_id, block, devices)
                    outcome.questionnaires += 1
        self.ledger.end_session(session_id)
        outcome.finished = True
        self.ui.session_finished(outcome)
        return outcome

    def _restore_memory(self, session_id: int, simulated: Any) -> None:
        """Give a resumed simulated participant what it remembered after its last trial."""
        done = [t for t in self.ledger.trials(self.code, session_id=session_id)
                if t.state is TrialState.COMPLETE and t.mcap_path]
        for trial in sorted(done, key=lambda t: t.id, reverse=True):
            path = _memory_path(self.ledger.folder / str(trial.mcap_path))
            if path.is_file():
                simulated.remember(json.loads(path.read_text("utf-8")))
                return

    def _run_until_done(self, trial: Trial, seed: int, clock: Clock, devices: Any,
                        outcome: SessionOutcome) -> None:
        """Run ``trial``; after an abort the experimenter retries it, skips it or ends."""
        current: Trial | None = trial
        while current is not None:
            number = self._number(current)
            self.ui.announce_trial(current, number, self._robot_note(current))
            self._doing = f"waiting to start {number}"
            with self._asking_person():
                confirmed = self.ui.confirm_trial(current, practice=current.practice)
            if not confirmed:
                if not current.practice:
                    raise StudyError("only a familiarisation may be skipped")
                self.ledger.trial_aborted(current.id, "familiarisation skipped by the "
                                          "experimenter", end_reason=EndReason.SKIPPED,
                                          retry=False)
                return
            self._running = current
            self.run_trial(current, seed, clock, devices, outcome)
            self._running = None
            done = self.ledger.trial(current.id)
            if done.state is TrialState.COMPLETE:
                return
            rerun = self.ledger.next_unfinished_trial(self.code)
            if rerun is None or rerun.retry_of_id != done.id:
                return
            self._doing = f"asking what to do after {number} aborted"
            with self._asking_person():
                choice = self.ui.after_abort(done, number)
            if choice.action == "end":
                raise _EndSession(outcome)
            if choice.action == "skip":
                self._skip(rerun, number, done, choice.reason, outcome)
                return
            current = rerun

    def _skip(self, rerun: Trial, number: TrialNumber, aborted: Trial, reason: str,
              outcome: SessionOutcome) -> None:
        """Go on without the trial: its planned rerun is aborted as skipped, a deviation noted."""
        self.ledger.trial_aborted(rerun.id, f"skipped by the experimenter: {reason}",
                                  end_reason=EndReason.SKIPPED, retry=False)
        self.ledger.add_note(
            f"[{self.code}] {number} ({aborted.task} in {aborted.condition}) skipped after "
            f"attempt {aborted.attempt} ended by {aborted.end_reason}: {reason}",
            kind="deviation", session_id=aborted.session_id, trial_id=aborted.id)
        outcome.skipped.append(f"{number}: {reason}")


class _EndSession(Exception):  # noqa: N818 - control flow, not an error
    """The experimenter chose to end the session after an abort."""

    def __init__(self, outcome: SessionOutcome) -> None:
        super().__init__("session ended by the experimenter")
        self.outcome = outcome


def _memory_path(recording: Path) -> Path:
    """Where a simulated participant's memory after a trial is kept (beside its file)."""
    return recording.with_name(recording.stem + ".participant.json")


def _close_quietly(recorder: TrialRecorder) -> Any:
    """Close the recorder after a failure; its summary, or ``None`` if it failed too."""
    try:
        return recorder.close()
    except Exception:
        return None


def run_session(
    folder: str | Path, code: str, options: SessionOptions, ui: SessionUI | None = None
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

    Returns
    -------
    SessionOutcome
        What ran in this call.
    """
    with open_study(folder) as ledger:
        ledger.participant(code)  # an unknown id: "no participant ...", before any file
        with SessionLock(ledger.folder, code) as lock:
            return _Runner(ledger, code, options, ui or QuietUI(), lock).run()

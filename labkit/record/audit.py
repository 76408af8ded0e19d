"""Audit a study: is every recorded trial complete, intact and traceable to its protocol?

For every trial of the ledger that has (or should have) a file, :func:`audit_study` checks the
file against the database and the protocol, and names each problem with a code from
:data:`PROBLEM_CODES` (a fixed list; the CLI's ``--json`` output uses these codes):

==================== ======== ==================================================================
code                 severity meaning
==================== ======== ==================================================================
missing_file         error    the trial's MCAP file does not exist
hash_mismatch        error    the file's sha256 differs from the one the ledger stored (for an
                              aborted trial, the ``FILE.recovered.mcap`` that ``labkit recover``
                              rebuilt beside it may be the one the ledger describes: it is
                              checked instead)
invalid_mcap         error    the file is structurally damaged: magic, CRCs, a chunk, the
                              summary, statistics, chunk or message indexes (a warning for an
                              aborted trial, whose file a crash may have cut short)
count_mismatch       error    a channel's message count in the file differs from the ledger's
non_monotonic        error    log_time goes backwards within a channel
gap                  warning  the control-tick stream (``/control/tick``) skips periods of the
                              trial's nominal rate: count and longest; an *error* when one gap
                              reaches the watchdog's limit or the gaps add up to more than 1% of
                              the trial
missing_channel      error    a topic the trial's condition requires has no message (or, for an
                              event-driven topic, is not declared); a haptic condition run on a
                              serial wristband (metadata ``wristband`` not ``sim``) requires
                              messages on ``/wristband/frames``, unless the ledger records
                              that its link was down (a ``link_lost`` or ``link_down`` fault
                              of the trial): then a warning
metadata_mismatch    error    the file's ``labkit.trial`` metadata names another trial,
                              participant, condition or task than the ledger (a swapped file)
state_inconsistent   error    the trial's state disagrees with its file or its ledger fields
                              (complete without hash or counts, or without a start and an end
                              event on ``/trial/events``, or with an abort; planned with a file)
protocol_mismatch    error    the stored protocol text does not hash to its stored sha256, or
                              the file was recorded under another protocol
trial_interrupted    warning  the trial is still ``running`` in the ledger (in progress, or the
                              process died: ``labkit session run`` resumes it)
orphan_file          warning  a file in ``recordings/`` that no trial refers to
distractor_slow      warning  the trial's distractor game was drawn below the protocol's
                              ``distractor.min_fps`` (a ``low_frame_rate`` fault of the
                              trial; the trial is degraded): its game time is right, but the
                              participant saw a jerky target
ledger_behind        error    a file of the trial (the one it was recovered from, or another
                              recovery) holds more messages than the ledger records: something
                              went on writing after the ledger was closed on it (two sessions
                              of one participant at once)
plugin_changed       warning  a plugin the study's provenance records (a channel, a robot, ...)
                              is not installed now, or is another version than recorded, or
                              changed between the study's sessions (labkit's own plugins
                              change with labkit's version and are not compared)
simulated_device     warning  a person's session ran with the simulated twin of a device the
                              participant must perceive (``--allow-simulated``: the headset in
                              the AR conditions, the wristband in the haptic ones), as its
                              ledger deviation records; those conditions' trials lack it
participant_erased   info     a withdrawn participant's data was erased (the protocol's
                              ``enrolment.on_withdrawal: erase``; the ledger's tombstone says
                              when and how much): their trials are not checked against files,
                              only that none is left
erasure_incomplete   error    a file of an erased participant's trial is still in
                              ``recordings/`` (the erasure was cut short: withdrawing them
                              again deletes it)
==================== ======== ==================================================================

Examples
--------
>>> PROBLEM_CODES["ledger_behind"], PROBLEM_CODES["orphan_file"]
('error', 'warning')
"""

from __future__ import annotations

import hashlib
import itertools
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypedDict

import numpy as np
import orjson
from numpy.typing import NDArray

from labkit.channels import (
    CONTROL_TICK,
    CORE_TOPICS,
    TRIAL_EVENTS,
    WRISTBAND_FRAMES,
    channel,
    required_topics,
)
from labkit.clock import utc_iso
from labkit.devices.distractor.game import LOW_FRAME_RATE
from labkit.devices.wristband import LINK_DOWN_FAULTS
from labkit.errors import StudyError
from labkit.feedback.channel import FeedbackError
from labkit.feedback.stack import channel_type
from labkit.protocol.model import parse_protocol
from labkit.record.erasure import leftover_files
from labkit.record.ledger import Ledger
from labkit.record.mcap_scan import McapScan, scan_mcap
from labkit.record.models import Trial, TrialState
from labkit.record.provenance import plugin_changes, plugin_versions, recorded_plugins
from labkit.record.recorder import METADATA_NAME
from labkit.record.recover import recovered_copies, recovered_from
from labkit.record.study_folder import open_study

__all__ = [
    "ALLOWED_TWIN_MARK",
    "GAP_ERROR_FRACTION",
    "PROBLEM_CODES",
    "AuditReport",
    "AuditReportDict",
    "Problem",
    "TrialAudit",
    "TrialAuditDict",
    "audit_study",
    "control_tick_gaps",
]

#: Every code the audit can report, with its usual severity.
PROBLEM_CODES: dict[str, str] = {
    "missing_file": "error",
    "hash_mismatch": "error",
    "invalid_mcap": "error",
    "count_mismatch": "error",
    "non_monotonic": "error",
    "gap": "warning",
    "missing_channel": "error",
    "metadata_mismatch": "error",
    "state_inconsistent": "error",
    "protocol_mismatch": "error",
    "trial_interrupted": "warning",
    "orphan_file": "warning",
    "ledger_behind": "error",
    "plugin_changed": "warning",
    "simulated_device": "warning",
    "distractor_slow": "warning",
    "participant_erased": "info",
    "erasure_incomplete": "error",
}
#: How the ledger's deviation for an allowed simulated twin begins, after ``[code] ``
#: (``labkit.study.simulated_devices`` writes it; the audit warns of each).
ALLOWED_TWIN_MARK = "--allow-simulated"
#: Gaps adding up to more than this fraction of a trial are an error.
GAP_ERROR_FRACTION = 0.01
# A tick interval longer than this many periods counts as a gap (jitter is not a gap).
_GAP_PERIODS = 1.5


@dataclass(frozen=True)
class Problem:
    """One finding: a code from :data:`PROBLEM_CODES`, ``error``, ``warning`` or ``info``
    (a fact the auditor should know, never a fault), a detail."""

    code: str
    severity: str
    detail: str

    def as_dict(self) -> dict[str, str]:
        return {"code": self.code, "severity": self.severity, "detail": self.detail}


class TrialAuditDict(TypedDict):
    """:meth:`TrialAudit.as_dict`: one trial of the ``--json`` document."""

    trial: int | None
    file: str | None
    state: str | None
    ok: bool
    problems: list[dict[str, str]]
    channels: dict[str, int]


class AuditReportDict(TypedDict):
    """:meth:`AuditReport.as_dict`: the ``--json`` document."""

    ok: bool
    study: str
    problems: list[dict[str, str]]
    trials: list[TrialAuditDict]


@dataclass
class TrialAudit:
    """The audit of one trial (``trial`` is ``None`` for a study-level finding)."""

    trial: int | None
    file: str | None
    state: str | None
    problems: list[Problem] = field(default_factory=list)
    channels: dict[str, int] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not any(p.severity == "error" for p in self.problems)

    def add(self, code: str, detail: str, severity: str | None = None) -> None:
        self.problems.append(Problem(code, severity or PROBLEM_CODES[code], detail))

    def as_dict(self) -> TrialAuditDict:
        return {
            "trial": self.trial,
            "file": self.file,
            "state": self.state,
            "ok": self.ok,
            "problems": [p.as_dict() for p in self.problems],
            "channels": self.channels,
        }


@dataclass
class AuditReport:
    """Every trial's audit and the study-level findings; ``ok`` when no error was found."""

    study: str
    trials: list[TrialAudit]
    #: Findings about the study rather than one trial (protocol, orphan files).
    problems: list[Problem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(t.ok for t in self.trials) and not any(
            p.severity == "error" for p in self.problems
        )

    def codes(self) -> set[str]:
        """Every problem code found, study-level and per trial."""
        return {p.code for p in self.problems} | {p.code for t in self.trials for p in t.problems}

    def as_dict(self) -> AuditReportDict:
        """The ``--json`` document: ``{"ok", "study", "problems": [...], "trials": [...]}``."""
        return {
            "ok": self.ok,
            "study": self.study,
            "problems": [p.as_dict() for p in self.problems],
            "trials": [t.as_dict() for t in self.trials],
        }


def control_tick_gaps(
    log_times_ns: NDArray[np.int64], nominal_rate_hz: float
) -> tuple[int, float, float]:
    """Gaps in a control-tick stream: (count, longest in periods, missing time in seconds).

    An interval counts as a gap when it is longer than 1.5 periods; the time a gap misses is
    its length less one period.

    Examples
    --------
    >>> times = np.array([0, 1, 2, 5, 6, 10]) * 1_000_000  # ms ticks at 1 kHz
    >>> control_tick_gaps(times, 1000.0)
    (2, 4.0, 0.005)
    """
    period_ns = 1e9 / nominal_rate_hz
    intervals = np.diff(np.asarray(log_times_ns, dtype=np.int64)).astype(np.float64)
    gaps = intervals[intervals > _GAP_PERIODS * period_ns]
    if gaps.size == 0:
        return 0, 0.0, 0.0
    missing_s = float(np.sum(gaps - period_ns)) / 1e9
    return int(gaps.size), float(gaps.max() / period_ns), round(missing_s, 9)


def _file_sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


class _Auditor:
    def __init__(self, ledger: Ledger, watchdog_periods: int) -> None:
        self.ledger = ledger
        self.watchdog_periods = watchdog_periods
        protocol = ledger.protocol()
        self.protocol_sha256 = protocol.sha256
        self.protocol_hash_ok = (
            hashlib.sha256(protocol.content.encode()).hexdigest() == protocol.sha256
        )
        self.conditions: dict[str, tuple[str, ...]] | None = None
        try:
            parsed = parse_protocol(protocol.content, require_plugins=False)
            self.conditions = {c.id: tuple(c.channels) for c in parsed.conditions}
        except Exception as error:  # a protocol that no longer parses is itself a finding
            self.protocol_error = str(error)
        else:
            self.protocol_error = ""
        #: Plugin feedback channels of the protocol that do not load here: id → why. Loading
        #: the others registers their topics, which their conditions' trials must hold.
        self.unloadable: dict[str, str] = {}
        for cid in sorted({c for chans in (self.conditions or {}).values() for c in chans}):
            try:
                channel_type(cid)
            except FeedbackError as error:
                self.unloadable[cid] = str(error)
        self.participants = {p.id: p.code for p in ledger.participants()}
        #: Trials whose wristband link the ledger records as down: trial id → fault code.
        self.link_down = {
            f.trial_id: f.code
            for f in ledger.faults()
            if f.trial_id is not None and f.device == "wristband" and f.code in LINK_DOWN_FAULTS
        }
        #: Trials whose distractor was drawn below the protocol's minimum: trial id → detail.
        self.slow_distractor = {
            f.trial_id: f.detail or ""
            for f in ledger.faults()
            if f.trial_id is not None and f.device == "distractor" and f.code == LOW_FRAME_RATE
        }
        self.session_participant = {
            s.id: s.participant_id
            for code in self.participants.values()
            for s in ledger.sessions(code)
        }
        self.erasures = ledger.erasures()

    def study_level(self) -> TrialAudit:
        audit = TrialAudit(trial=None, file=None, state=None)
        if not self.protocol_hash_ok:
            audit.add(
                "protocol_mismatch",
                "the stored protocol text does not hash to the "
                "stored sha256 (the database was edited)",
            )
        if self.protocol_error:
            audit.add(
                "protocol_mismatch",
                f"the stored protocol does not validate any more: {self.protocol_error}",
            )
        for detail in self._plugin_changes():
            audit.add("plugin_changed", detail)
        for cid, why in self.unloadable.items():
            audit.add(
                "plugin_changed",
                f"the protocol's feedback channel {cid!r} does not load, so its trials' own "
                f"topics are not checked: {why}",
            )
        for note in self.ledger.notes():
            if note.kind == "deviation" and f"] {ALLOWED_TWIN_MARK} " in note.text:
                audit.add("simulated_device", f"session {note.session_id}: {note.text}")
        for code, erasure in self.erasures.items():
            audit.add(
                "participant_erased",
                f"{code}'s data was erased at withdrawal on {utc_iso(erasure.erased_utc_ns)} "
                f"(the protocol's enrolment.on_withdrawal: erase): {erasure.recordings} "
                f"recording(s), {erasure.answers} questionnaire answer(s); their trials are "
                "checked to have no file left",
            )
        return audit

    def _plugin_changes(self) -> list[str]:
        """The plugins recorded in the provenance against each other and against now."""
        records = [recorded_plugins(p.packages) for p in self.ledger.provenance()]
        if not records:
            return []
        details: list[str] = []
        for before, after in itertools.pairwise(records):
            for change in plugin_changes(before, after, gone="not in a later session's record"):
                detail = f"between the study's sessions: {change}"
                if detail not in details:
                    details.append(detail)
        installed = plugin_versions()
        for change in plugin_changes(records[-1], installed):
            details.append(f"since the last session: {change} (resume and reanalysis use it)")
        return details

    def trial(self, trial: Trial) -> TrialAudit:
        audit = TrialAudit(trial=trial.id, file=trial.mcap_path, state=trial.state.value)
        code = self.participants.get(self.session_participant.get(trial.session_id, -1))
        if code in self.erasures:
            if trial.mcap_path:
                for path in leftover_files(self.ledger.folder, [trial.mcap_path]):
                    audit.add(
                        "erasure_incomplete",
                        f"{path.relative_to(self.ledger.folder).as_posix()} of erased "
                        f"participant {code} is still there; `labkit participant withdraw` "
                        "again deletes it",
                    )
            return audit
        state = trial.state
        if state is TrialState.RUNNING:
            audit.add(
                "trial_interrupted",
                "the trial is still running in the ledger (in "
                "progress, or the process ended during it)",
            )
        if trial.id in self.slow_distractor:
            audit.add("distractor_slow", self.slow_distractor[trial.id], "warning")
        if state is TrialState.PLANNED:
            if trial.mcap_path:
                audit.add("state_inconsistent", "a planned trial already has a file path")
            return audit
        if not trial.mcap_path:
            if state is not TrialState.ABORTED:
                audit.add("state_inconsistent", f"a {state.value} trial has no file path")
            return audit
        path = self.ledger.folder / trial.mcap_path
        if not path.is_file():
            audit.add("missing_file", f"{trial.mcap_path} does not exist")
            return audit
        if state is TrialState.COMPLETE:
            missing = [
                name
                for name in ("sha256", "message_counts", "first_log_time_ns")
                if getattr(trial, name) is None
            ]
            if missing:
                audit.add("state_inconsistent", f"a complete trial lacks {', '.join(missing)}")
        original = path
        if trial.sha256 is not None and _file_sha256(path) != trial.sha256:
            recovered = next(
                (copy for copy in recovered_copies(path) if _file_sha256(copy) == trial.sha256),
                None,
            )
            if state is TrialState.ABORTED and recovered is not None:
                # An interrupted trial: the ledger stored the summary of the file `labkit
                # recover` rebuilt beside the killed one; that copy is what to check.
                path = recovered
                audit.file = recovered.relative_to(self.ledger.folder).as_posix()
            else:
                audit.add(
                    "hash_mismatch",
                    f"{trial.mcap_path} does not hash to the sha256 the "
                    f"ledger stored when the trial ended",
                )
        self._ledger_behind(audit, trial, path, [original, *recovered_copies(original)])
        times: dict[int, list[NDArray[np.int64]]] = {}
        events: list[bytes] = []

        def collect(batch: list[tuple[int, int, bytes]]) -> None:
            by_channel: dict[int, list[int]] = {}
            for channel_id, log_time, data in batch:
                by_channel.setdefault(channel_id, []).append(log_time)
                if data:
                    events.append(data)
            for channel_id, values in by_channel.items():
                times.setdefault(channel_id, []).append(np.asarray(values, dtype=np.int64))

        scan = scan_mcap(path, on_messages=collect, keep_data=frozenset({TRIAL_EVENTS}))
        if scan.problems or not scan.summary_ok:
            severity = "warning" if state is not TrialState.COMPLETE else "error"
            audit.add("invalid_mcap", "; ".join(scan.problems) or "no valid summary", severity)
        audit.channels = scan.message_counts()
        self._counts(audit, trial, audit.channels)
        topic_times = {
            scan.channels[cid].topic: np.concatenate(parts)
            for cid, parts in times.items()
            if cid in scan.channels
        }
        for topic, values in sorted(topic_times.items()):
            backwards = int(np.sum(np.diff(values) < 0))
            if backwards:
                audit.add("non_monotonic", f"{topic}: log_time goes backwards {backwards} times")
        if state is TrialState.COMPLETE:
            self._channels(audit, trial, scan)
            self._gaps(audit, trial, topic_times.get(CONTROL_TICK))
            self._events(audit, events)
        self._metadata(audit, trial, dict(scan.metadata).get(METADATA_NAME))
        return audit

    @staticmethod
    def _ledger_behind(audit: TrialAudit, trial: Trial, checked: Path, files: list[Path]) -> None:
        """A file of the same trial that holds more messages than the ledger says."""
        if trial.message_counts is None:
            return
        recorded = sum(trial.message_counts.values())
        for other in files:
            if other == checked:
                continue
            scan = scan_mcap(other, keep_data=False)
            # Messages whose channel record was lost are not recoverable: not counted.
            held = sum(n for cid, n in scan.counts.items() if cid in scan.channels)
            if held > recorded:
                audit.add(
                    "ledger_behind",
                    f"{other.name} holds {held} messages but the ledger "
                    f"records {recorded} for this trial (from {checked.name}): it was "
                    f"written to after the trial was closed; was a second session of "
                    f"this participant running?",
                )

    @staticmethod
    def _events(audit: TrialAudit, events: list[bytes]) -> None:
        kinds = []
        for data in events:
            try:
                kinds.append(orjson.loads(data).get("event"))
            except (orjson.JSONDecodeError, AttributeError):
                audit.add("invalid_mcap", f"a {TRIAL_EVENTS} message is not a JSON object")
        missing = [k for k in ("start", "end") if k not in kinds]
        if missing:
            audit.add(
                "state_inconsistent",
                f"the trial is complete but its file has no "
                f"{' or '.join(missing)} event on {TRIAL_EVENTS}",
            )
        if "abort" in kinds:
            audit.add(
                "state_inconsistent", "the trial is complete but its file records an abort event"
            )

    def _counts(self, audit: TrialAudit, trial: Trial, found: dict[str, int]) -> None:
        if trial.message_counts is None:
            return
        stored = {k: int(v) for k, v in trial.message_counts.items()}
        for topic in sorted(set(stored) | set(found)):
            a, b = stored.get(topic, 0), found.get(topic, 0)
            if a != b:
                audit.add(
                    "count_mismatch", f"{topic}: the ledger says {a} messages, the file holds {b}"
                )

    def _channels(self, audit: TrialAudit, trial: Trial, scan: McapScan) -> None:
        meta = dict(scan.metadata).get(METADATA_NAME) or {}
        if meta.get("source"):
            # Imported from another study's logs (``labkit import``): that study recorded no
            # feedback streams (the original Mullen et al. logs have no AR frames), so only
            # the core streams are required of it.
            required = CORE_TOPICS
        elif self.conditions is not None and trial.condition in self.conditions:
            loaded = [c for c in self.conditions[trial.condition] if c not in self.unloadable]
            required = required_topics(loaded)
        else:
            required = CORE_TOPICS
        if meta.get("wristband", "sim") != "sim" and "haptic" in (
            (self.conditions or {}).get(trial.condition, ())
        ):
            # A serial wristband's frames are the evidence of what reached the device.
            required = required | {WRISTBAND_FRAMES}
        declared = {c.topic for c in scan.channels.values()}
        counts = audit.channels
        for topic in sorted(required):
            if topic == WRISTBAND_FRAMES:
                if counts.get(topic, 0) == 0 and trial.id in self.link_down:
                    # Nothing could go over a link that was down; the fault record says so.
                    audit.add(
                        "missing_channel",
                        f"{topic} has no message: the wristband's link was down (fault "
                        f"{self.link_down[trial.id]} recorded; the trial is degraded)",
                        "warning",
                    )
                elif counts.get(topic, 0) == 0:
                    audit.add(
                        "missing_channel",
                        f"{topic} has no message; a haptic condition "
                        f"run on a serial wristband ({meta.get('wristband')}) records "
                        "every frame sent and received",
                    )
                continue
            if channel(topic).event_driven:
                if topic not in declared:
                    audit.add("missing_channel", f"{topic} is not declared in the file")
            elif counts.get(topic, 0) == 0:
                audit.add(
                    "missing_channel",
                    f"{topic} has no message; condition {trial.condition!r} requires it",
                )

    def _gaps(self, audit: TrialAudit, trial: Trial, ticks: NDArray[np.int64] | None) -> None:
        if ticks is None or ticks.size < 2 or not trial.nominal_rate_hz:
            return
        count, longest, missing_s = control_tick_gaps(ticks, trial.nominal_rate_hz)
        if count == 0:
            return
        duration_s = (int(ticks[-1]) - int(ticks[0])) / 1e9
        fraction = missing_s / duration_s if duration_s > 0 else 1.0
        severity = (
            "error"
            if (longest >= self.watchdog_periods or fraction > GAP_ERROR_FRACTION)
            else "warning"
        )
        audit.add(
            "gap",
            f"{count} gaps in {CONTROL_TICK} at {trial.nominal_rate_hz:g} Hz, "
            f"longest {longest:.1f} periods, {missing_s * 1000:.1f} ms missing "
            f"({fraction:.2%} of the trial)",
            severity,
        )

    def _metadata(self, audit: TrialAudit, trial: Trial, meta: dict[str, str] | None) -> None:
        if meta is None:
            audit.add("metadata_mismatch", f"the file has no {METADATA_NAME} metadata record")
            return
        expected = {
            "trial": str(trial.id),
            "session": str(trial.session_id),
            "participant": self.participants.get(
                self.session_participant.get(trial.session_id, -1), "?"
            ),
            "condition": trial.condition,
            "task": trial.task,
        }
        wrong = [
            f"{k} {meta.get(k)!r} (ledger: {v!r})" for k, v in expected.items() if meta.get(k) != v
        ]
        if wrong:
            audit.add(
                "metadata_mismatch", "the file was recorded for another trial: " + ", ".join(wrong)
            )
        if meta.get("protocol_sha256") != self.protocol_sha256:
            audit.add(
                "protocol_mismatch",
                "the file was recorded under protocol "
                f"{meta.get('protocol_sha256', '?')[:12]}…, the study's is "
                f"{self.protocol_sha256[:12]}…",
            )


def audit_study(
    folder: str | os.PathLike[str], *, trial_id: int | None = None, watchdog_periods: int = 10
) -> AuditReport:
    """Audit the study in ``folder`` (or only ``trial_id``); never modifies anything.

    Parameters
    ----------
    folder : path-like
        A study folder (see :func:`labkit.record.study_folder.create_study`).
    trial_id : int, optional
        Audit only this trial.
    watchdog_periods : int
        A control-tick gap of this many periods or more is an error (the robot's watchdog
        stops it after this long without a command; see ``labkit.devices.robot.safety``).
    """
    with open_study(folder, read_only=True) as ledger:
        auditor = _Auditor(ledger, watchdog_periods)
        trials = ledger.trials()
        if trial_id is not None:
            trials = [t for t in trials if t.id == trial_id]
            if not trials:
                raise StudyError(
                    f"no trial {trial_id} in {folder}; `labkit session status` lists the trials"
                )
        audits = [auditor.trial(t) for t in trials]
        study_level = auditor.study_level()
        if trial_id is None:
            known = {t.mcap_path for t in trials if t.mcap_path}
            recordings = ledger.folder / "recordings"
            for path in sorted(recordings.glob("*.mcap")) if recordings.is_dir() else []:
                name = path.relative_to(ledger.folder).as_posix()
                if name in known or (recovered_from(name) or "") in known:
                    continue  # a recovered copy sits beside the file it was rebuilt from
                study_level.add("orphan_file", f"{name} belongs to no trial")
        return AuditReport(study=ledger.study().name, trials=audits, problems=study_level.problems)

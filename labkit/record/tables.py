"""A study folder read into tidy pandas DataFrames: the ledger's rows and the trials' samples.

:func:`read_study` reads the database (participants, trials, questionnaire answers item by
item, scored with the protocol's reverse flags, demographics kept apart, notes, faults,
provenance); :func:`read_samples` reads the trials' MCAP files with the ``mcap`` library's
reader into one row per control tick, per prompt decision and per distractor frame. These are
the tables :mod:`analysis` computes on and :mod:`labkit.record.export` writes.

Times in the sample tables are seconds since the trial's first control tick (``t_s``), plus the
raw ``log_time_ns`` on the session clock.
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import functools
import gc
import multiprocessing
import os
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, TypedDict

import numpy as np
import orjson
import pandas as pd
from numpy.typing import NDArray

from labkit.channels import (
    BELIEF,
    CONTROL_TICK,
    CRITICALITY,
    DISTRACTOR_FRAME,
    JOYSTICK,
    PROMPT,
    ROBOT_STATE,
    TRIAL_EVENTS,
)
from labkit.errors import AnalysisInputError, RecordError
from labkit.record.mcap_scan import scan_mcap

if TYPE_CHECKING:  # read_study imports it when called (see there)
    from labkit.protocol.model import Protocol

__all__ = [
    "ProvenanceRow",
    "Samples",
    "StudyData",
    "TrialFileError",
    "add_factor_columns",
    "check_columns",
    "read_samples",
    "read_study",
    "read_trial_samples",
]

_TICK_TOPICS = (CONTROL_TICK, JOYSTICK, BELIEF, CRITICALITY, ROBOT_STATE)


class TrialFileError(RecordError):
    """A trial's MCAP file is missing, unreadable or lacks the control-tick channels."""


def check_columns(data: pd.DataFrame, columns: Sequence[str]) -> None:
    """Raise :class:`~labkit.errors.AnalysisInputError` unless ``data`` is a DataFrame with
    ``columns`` (the check every consumer of a tidy table starts with)."""
    if not isinstance(data, pd.DataFrame):
        raise AnalysisInputError(
            f"expected a pandas DataFrame in long format, found {type(data).__name__}"
        )
    missing = [column for column in columns if column not in data.columns]
    if missing:
        raise AnalysisInputError(
            f"expected columns {list(columns)}; missing {missing} (have {list(data.columns)})"
        )


@dataclass(frozen=True)
class Samples:
    """The per-tick, per-prompt and per-frame tables of some trials.

    Attributes
    ----------
    ticks : DataFrame
        ``trial, tick, log_time_ns, t_s, a_h_<i>, a_h_norm, C, critical, belief_<g>,
        state_<i>`` — one row per control tick (belief after the tick's update; NaN beyond a
        task's goal count or dimension).
    prompts : DataFrame
        ``trial, tick, log_time_ns, t_s, prompt_id, delivered`` — one row per prompt decision.
    frames : DataFrame
        ``trial, frame, log_time_ns, t_s, on_target, running`` — one row per distractor frame.
    end_s : dict
        Trial id → seconds from its first tick to its last recorded message.
    """

    ticks: pd.DataFrame
    prompts: pd.DataFrame
    frames: pd.DataFrame
    end_s: dict[int, float] = field(default_factory=dict)


class ProvenanceRow(TypedDict):
    """One provenance record of :attr:`StudyData.provenance` (the ledger's ``provenance``)."""

    labkit_version: str
    git_commit: str | None
    python_version: str
    platform: str
    packages: dict[str, str]
    seeds: dict[str, int]
    session: int | None
    created_utc_ns: int
    sim_params_sha256: str | None


@dataclass(frozen=True)
class StudyData:
    """A study's ledger as DataFrames (see :func:`read_study`)."""

    folder: Path
    name: str
    protocol: Protocol
    protocol_sha256: str
    participants: pd.DataFrame
    trials: pd.DataFrame
    questionnaire: pd.DataFrame
    demographics: pd.DataFrame
    notes: pd.DataFrame
    faults: pd.DataFrame
    provenance: list[ProvenanceRow]
    #: ``session, participant, participant_kind, clock_kind, robot_backend, started_utc_ns``.
    sessions: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: Free-text comments given with the questionnaires: ``participant, condition, comment``.
    comments: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: Standard instruments' answers: ``participant, condition, instrument, scale, item, raw,
    #: scored`` (:mod:`labkit.record.instrument_scores`).
    instrument_answers: pd.DataFrame = field(default_factory=pd.DataFrame)
    #: Their scores: ``participant, condition, instrument, score, value, unit``.
    instrument_scores: pd.DataFrame = field(default_factory=pd.DataFrame)

    @property
    def simulated(self) -> bool:
        """Whether simulated participants produced any of the study's sessions.

        Sessions record who took part (``participant_kind``); in sessions recorded before that
        column existed, a virtual clock on a simulated robot means a simulated participant
        (the session runner refuses a person on the virtual clock).
        """
        return bool(self.simulated_sessions().any())

    def simulated_sessions(self) -> pd.Series:
        """Whether a simulated participant ran each session (bool, indexed by session id);
        see :attr:`simulated`."""
        if self.sessions.empty:
            return pd.Series(dtype=bool)
        kind = self.sessions["participant_kind"]
        legacy = (
            kind.isna()
            & (self.sessions["clock_kind"] == "virtual")
            & (self.sessions["robot_backend"] != "franka")
        )
        return pd.Series(
            ((kind == "sim") | legacy).to_numpy(dtype=bool), index=self.sessions["session"]
        )

    def simulated_participants(self) -> dict[str, bool]:
        """Whether a simulated participant ran any of each participant's sessions, by code
        (a participant with no session yet: ``False``)."""
        found = {str(code): False for code in self.participants["participant"]}
        if self.sessions.empty:
            return found
        owners = self.sessions["participant"].to_numpy()
        for code, simulated in zip(owners, self.simulated_sessions(), strict=True):
            found[str(code)] = found.get(str(code), False) or bool(simulated)
        return found

    def participant_left_out(self) -> dict[str, str]:
        """Why the analysis leaves each participant out (``""``: analysed), by code.

        ``participant excluded``; ``participant withdrawn``, unless the protocol's
        ``enrolment.on_withdrawal`` is ``keep`` (what they recorded is analysed); ``participant
        erased`` when their data was erased at withdrawal (``on_withdrawal: erase``).
        """
        keep = self.protocol.enrolment.on_withdrawal == "keep"
        reasons = {}
        for row in self.participants.itertuples(index=False):
            erased = "erased_utc_ns" in self.participants and not pd.isna(row.erased_utc_ns)
            if row.status == "active" or (row.status == "withdrawn" and keep and not erased):
                reasons[row.participant] = ""
            else:
                reasons[row.participant] = f"participant {'erased' if erased else row.status}"
        return reasons

    def analysed_questionnaire(self) -> pd.DataFrame:
        """The questionnaire answers the analysis uses: those of the participants it keeps
        (:meth:`participant_left_out`)."""
        reasons = self.participant_left_out()
        if self.questionnaire.empty:
            return self.questionnaire
        keep = self.questionnaire["participant"].map(lambda c: reasons.get(c, "") == "")
        return self.questionnaire[keep].reset_index(drop=True)

    def analysed_instrument_scores(self) -> pd.DataFrame:
        """The instrument scores the analysis uses: those of the participants it keeps."""
        if self.instrument_scores.empty:
            return self.instrument_scores
        reasons = self.participant_left_out()
        keep = self.instrument_scores["participant"].map(lambda c: reasons.get(c, "") == "")
        return self.instrument_scores[keep].reset_index(drop=True)

    def trial_selection(self) -> pd.DataFrame:
        """Every recorded attempt with why the analysis leaves it out (``""``: analysed).

        The analysis uses a trial when its participant is analysed (active, or withdrawn under
        ``enrolment.on_withdrawal: keep``), it is complete, it is not practice, and it is the
        last attempt at its planned trial (a rerun replaces an earlier attempt). Otherwise
        ``left_out`` gives the first reason that applies, in this order: the participant's
        (:meth:`participant_left_out`: ``participant withdrawn``, ``participant excluded``,
        ``participant erased``), ``not run`` (planned or still running),
        ``aborted`` (``aborted: <end_reason>`` when one was recorded), ``practice``,
        ``superseded by a later attempt``, and ``degraded`` when the protocol's analysis plan
        says ``degraded_trials: exclude``.

        Returns
        -------
        DataFrame
            :attr:`trials` plus ``period`` (the condition's place in the participant's order,
            from 1), ``trial_number`` (the participant's own trial number, from 1, in the
            order run; practice trials are numbered apart, also from 1) and ``left_out``.
        """
        trials = self.trials.copy()
        if trials.empty:
            return trials.assign(
                period=pd.Series(dtype="Int64"),
                trial_number=pd.Series(dtype="Int64"),
                left_out=pd.Series(dtype=str),
            )
        people = self.participants.set_index("participant")
        orders = people["condition_order"].to_dict()
        trials["period"] = [
            (list(orders.get(p) or []).index(c) + 1) if c in (orders.get(p) or []) else pd.NA
            for p, c in zip(trials["participant"], trials["condition"], strict=True)
        ]
        trials["period"] = trials["period"].astype("Int64")
        planned = trials[["participant", "session", "position", "practice"]].drop_duplicates()
        planned = planned.sort_values(["participant", "session", "position"])
        planned["trial_number"] = planned.groupby(["participant", "practice"]).cumcount() + 1
        trials = trials.merge(
            planned, on=["participant", "session", "position", "practice"], how="left"
        )
        trials["trial_number"] = trials["trial_number"].astype("Int64")
        last = trials.groupby(["session", "position"])["attempt"].transform("max")
        exclude_degraded = self.protocol.analysis.degraded_trials == "exclude"
        status = trials["participant"].map(self.participant_left_out())
        reasons = []
        for row, person, latest in zip(trials.itertuples(index=False), status, last, strict=True):
            if person:
                reasons.append(person)
            elif row.state in ("planned", "running"):
                reasons.append("not run")
            elif row.state == "aborted":
                why = row.end_reason or row.abort_reason
                reasons.append(f"aborted: {why}" if isinstance(why, str) and why else "aborted")
            elif row.practice:
                reasons.append("practice")
            elif row.attempt < latest:
                reasons.append("superseded by a later attempt")
            elif exclude_degraded and bool(getattr(row, "degraded", False)):
                reasons.append("degraded")
            else:
                reasons.append("")
        trials["left_out"] = reasons
        return trials

    def analysed_trials(self) -> pd.DataFrame:
        """The trials the analysis uses (see :meth:`trial_selection`): complete, not practice,
        the last attempt, of active participants."""
        selection = self.trial_selection()
        chosen = selection[selection["left_out"] == ""] if len(selection) else selection
        return chosen.reset_index(drop=True)

    def with_pseudonyms(self, pseudonyms: Mapping[str, str]) -> StudyData:
        """The same study with every participant code replaced by its pseudonym.

        ``pseudonyms`` maps every participant's code to a pseudonym
        (:func:`labkit.record.pseudonyms.study_pseudonyms`). The ``participant`` column of
        every table is replaced, and so is every whole-word mention of a code in the free
        text that names participants (notes, comments, status reasons, fault details).

        Raises
        ------
        RecordError
            When a participant of the study has no pseudonym (nothing is left unreplaced).
        """
        from labkit.record.pseudonyms import pseudonymise_text

        missing = sorted(set(self.participants["participant"]) - set(pseudonyms))
        if missing:
            raise RecordError(f"no pseudonym for {len(missing)} participant(s) of the study")

        def recode(frame: pd.DataFrame, *texts: str) -> pd.DataFrame:
            changed = {}
            if "participant" in frame:
                changed["participant"] = frame["participant"].map(lambda c: pseudonyms.get(c, c))
            for column in texts:
                if column in frame:
                    changed[column] = frame[column].map(
                        lambda t: pseudonymise_text(t, pseudonyms) if isinstance(t, str) else t
                    )
            return frame.assign(**changed) if changed else frame

        return replace(
            self,
            participants=recode(self.participants, "status_reason"),
            trials=recode(self.trials),
            questionnaire=recode(self.questionnaire),
            demographics=recode(self.demographics),
            notes=recode(self.notes, "text"),
            faults=recode(self.faults, "detail"),
            sessions=recode(self.sessions),
            comments=recode(self.comments, "comment"),
            instrument_answers=recode(self.instrument_answers),
            instrument_scores=recode(self.instrument_scores),
        )

    def excluded(self) -> pd.DataFrame:
        """Participants not analysed (withdrawn or excluded; see :meth:`participant_left_out`),
        with the recorded reason."""
        reasons = self.participant_left_out()
        rows = self.participants[self.participants["participant"].map(reasons) != ""]
        return rows[["participant", "status", "status_reason"]].reset_index(drop=True)


@contextlib.contextmanager
def _collector_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector (if it runs) for the block, then resume it."""
    running = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if running:
            gc.enable()


def _matrix(values: Sequence[object]) -> NDArray[np.float64]:
    """Rows of equal-or-ragged lists as an ``(n, width)`` float64 matrix, NaN-padded.

    ``width`` is the longest list's length; a row that is not a list is all NaN.
    """
    lengths = [len(v) if isinstance(v, list) else -1 for v in values]
    width = max(lengths, default=0)
    if width > 0 and min(lengths) == width:  # the usual case: one list per row, all alike
        return np.array(values, dtype=np.float64)
    matrix = np.full((len(values), max(width, 0)), np.nan)
    for i, v in enumerate(values):
        if isinstance(v, list):
            matrix[i, : len(v)] = v
    return matrix


def _row_norms(
    matrix: NDArray[np.float64], present: NDArray[np.bool_], lengths: NDArray[np.int64]
) -> NDArray[np.float64]:
    """Each row's Euclidean norm over its first ``lengths[i]`` entries, NaN where not ``present``.

    :math:`\\lVert v \\rVert = \\sqrt{((v_0^2 + v_1^2) + v_2^2) + \\dots}`, summed column by column
    in index order with element-wise float64 arithmetic (each step exactly rounded), so each
    row gets the same bits as :func:`labkit.autonomy.kernel.norm` of its list (no BLAS call,
    whose rounding would depend on the CPU's kernel).
    """
    total = np.zeros(matrix.shape[0])
    for j in range(matrix.shape[1]):
        column = matrix[:, j]
        total = total + np.where(lengths > j, column * column, 0.0)
    return np.where(present, np.sqrt(total), np.nan)


def _payloads(
    batches: Iterable[list[tuple[int, int, bytes]]], wanted: Mapping[int, str]
) -> dict[str, tuple[list[int], list[dict]]]:
    """Each wanted topic's log times and decoded JSON payloads, in file order.

    Each message's body is decoded on its own, as one JSON document: decoding a topic's
    bodies joined into one array was a little faster, but a crafted body (empty, two values,
    or brackets that close in the next body) then gave other values or errors than the
    message alone would.
    """
    loads = orjson.loads
    by_topic: dict[str, list[tuple[int, int, bytes]]] = {t: [] for t in wanted.values()}
    groups = {cid: by_topic[topic] for cid, topic in wanted.items()}
    for batch in batches:
        for message in batch:
            group = groups.get(message[0])
            if group is not None:
                group.append(message)
    return {
        topic: (
            [m[1] for m in messages],
            [loads(m[2]) for m in messages],
        )
        for topic, messages in by_topic.items()
    }


def _by_tick(ticks: Sequence[int], payloads: Sequence[dict], key: str) -> list[object]:
    """``payload[key]`` of each tick's payload (the last one when a tick has several), or
    ``None`` for a tick without one."""
    value = {p["tick"]: p[key] for p in payloads}
    return [value.get(t) for t in ticks]


def read_trial_samples(
    path: str | os.PathLike[str], trial: int, *, robot_state: bool = True
) -> Samples:
    """Read one trial's MCAP file into :class:`Samples` (``trial`` labels its rows).

    ``robot_state=False`` skips ``/robot/state`` (no ``state_<i>`` columns), which the
    metrics do not need, for a faster read.

    Ticks are joined on the ``tick`` index of ``/joystick``, ``/autonomy/belief``,
    ``/autonomy/criticality`` and ``/robot/state``; a tick's time is its ``/control/tick``
    log time, else its belief's.
    """
    # The read makes ~10 Python objects a message and keeps most till the tables are built:
    # the cyclic garbage collector would walk them again and again and find no cycle (it
    # cost the read about as much as the rest of its work did), so it waits until the end.
    with _collector_paused():
        return _read_trial_samples(Path(path), trial, robot_state=robot_state)


def _read_trial_samples(path: Path, trial: int, *, robot_state: bool) -> Samples:
    """:func:`read_trial_samples`, with the garbage collector paused."""
    if not path.is_file():
        raise TrialFileError(f"trial {trial}: recording {path} does not exist")
    topics = frozenset(
        t
        for t in (*_TICK_TOPICS, PROMPT, DISTRACTOR_FRAME, TRIAL_EVENTS)
        if robot_state or t != ROBOT_STATE
    )
    batches: list[list[tuple[int, int, bytes]]] = []
    try:
        # labkit's own scanner, not the mcap package's reader: ~1 µs a message instead of
        # ~25 µs, which decides whether a 3-million-tick study is analysed in seconds.
        scan = scan_mcap(path, on_messages=batches.append, keep_data=topics)
    except OSError as error:
        raise TrialFileError(f"trial {trial}: cannot read {path}: {error}") from error
    if not scan.complete:
        raise TrialFileError(
            f"trial {trial}: {path} is damaged ({'; '.join(scan.problems)}); "
            f"check it with `labkit audit` or rebuild it with `labkit recover`"
        )
    wanted = {cid: c.topic for cid, c in scan.channels.items() if c.topic in topics}
    per_topic = _payloads(batches, wanted)
    del batches
    # The trial ends at its end (or abort) event, as the trial loop's measures say; a file
    # cut short by a crash ends at its last message.
    event_times, events = per_topic.get(TRIAL_EVENTS, ([], []))
    last_ns: int | None = next(
        (
            t
            for t, p in zip(reversed(event_times), reversed(events), strict=True)
            if p.get("event") in ("end", "abort")
        ),
        scan.end_ns,
    )
    belief_times, beliefs = per_topic.get(BELIEF, ([], []))
    if not beliefs:
        raise TrialFileError(f"trial {trial}: {path} has no {BELIEF} messages")
    ticks = [p["tick"] for p in beliefs]
    # The ticks in tick order (pandas' sort_values: numpy's default argsort).
    order = np.argsort(np.asarray(ticks, dtype=np.int64))
    tick = np.asarray(ticks, dtype=np.int64)[order]
    sorted_ticks = tick.tolist()
    timing_times, timing = per_topic.get(CONTROL_TICK, ([], []))
    tick_ns = {p["tick"]: t for t, p in zip(timing_times, timing, strict=True)}
    log_time_ns = np.array(
        [tick_ns.get(t, b) for t, b in zip(ticks, belief_times, strict=True)], dtype=np.int64
    )[order]
    t0 = int(log_time_ns[0])
    columns: dict[str, NDArray[np.float64] | NDArray[np.int64] | NDArray[np.bool_]] = {
        "trial": np.full(len(tick), trial, dtype=np.int64),
        "tick": tick,
        "updated": np.array([bool(p.get("updated", False)) for p in beliefs], dtype=bool)[order],
        "t_s": (log_time_ns - t0) / 1e9,
        "log_time_ns": log_time_ns,
    }
    crit = per_topic.get(CRITICALITY, ([], []))[1]
    columns["C"] = np.array(_by_tick(sorted_ticks, crit, "C"), dtype=np.float64)
    columns["critical"] = np.array(
        [False if c is None else bool(c) for c in _by_tick(sorted_ticks, crit, "critical")],
        dtype=bool,
    )
    a_h = _by_tick(sorted_ticks, per_topic.get(JOYSTICK, ([], []))[1], "a_h")
    a_h_matrix = _matrix(a_h)
    columns.update((f"a_h_{j}", a_h_matrix[:, j]) for j in range(a_h_matrix.shape[1]))
    present = np.array([isinstance(v, list) for v in a_h], dtype=bool)
    lengths = np.array([len(v) if isinstance(v, list) else 0 for v in a_h], dtype=np.int64)
    columns["a_h_norm"] = _row_norms(a_h_matrix, present, lengths)
    belief = _matrix([beliefs[i]["belief"] for i in order.tolist()])
    columns.update((f"belief_{j}", belief[:, j]) for j in range(belief.shape[1]))
    if robot_state:
        robot = per_topic.get(ROBOT_STATE, ([], []))[1]
        state = _matrix(_by_tick(sorted_ticks, robot, "state"))
        columns.update((f"state_{j}", state[:, j]) for j in range(state.shape[1]))
    prompt_times, prompt_payloads = per_topic.get(PROMPT, ([], []))
    prompts = pd.DataFrame(
        [
            {
                "trial": trial,
                "tick": p["tick"],
                "log_time_ns": t,
                "t_s": (t - t0) / 1e9,
                "prompt_id": p["prompt_id"],
                "delivered": bool(p["delivered"]),
            }
            for t, p in zip(prompt_times, prompt_payloads, strict=True)
            if p.get("event", "decided") == "decided"
        ],
        columns=["trial", "tick", "log_time_ns", "t_s", "prompt_id", "delivered"],
    )
    frame_times, frame_payloads = per_topic.get(DISTRACTOR_FRAME, ([], []))
    frames = (
        pd.DataFrame(
            [
                {
                    "trial": trial,
                    "frame": p["frame"],
                    "log_time_ns": t,
                    "t_s": (t - t0) / 1e9,
                    "on_target": bool(p["on_target"]),
                    "running": bool(p.get("running", True)),
                }
                for t, p in zip(frame_times, frame_payloads, strict=True)
            ],
            columns=["trial", "frame", "log_time_ns", "t_s", "on_target", "running"],
        )
        .sort_values("log_time_ns", kind="stable")
        .reset_index(drop=True)
    )
    prompts = prompts.sort_values("log_time_ns", kind="stable").reset_index(drop=True)
    end = (last_ns - t0) / 1e9 if last_ns is not None else float(columns["t_s"][-1])
    return Samples(pd.DataFrame(columns), prompts, frames, {trial: end})


_FIXED = ("trial", "tick", "log_time_ns", "t_s")
_GROUPS = ("a_h_", "a_h_norm", "C", "critical", "belief_", "state_")


def _column_rank(column: str) -> tuple[int, int]:
    """Sort key: fixed columns, then each group in order, vectors by index."""
    if column in _FIXED:
        return (_FIXED.index(column), 0)
    for rank, prefix in enumerate(_GROUPS, start=len(_FIXED)):
        if column == prefix:
            return (rank, 0)
        tail = column[len(prefix) :]
        if prefix.endswith("_") and column.startswith(prefix) and tail.isdigit():
            return (rank, int(tail))
    return (len(_FIXED) + len(_GROUPS), 0)


#: Below this many trials per worker, one process reads them faster than starting workers.
_TRIALS_PER_WORKER = 16


def _read_job(job: tuple[Path, int], *, robot_state: bool) -> Samples:
    return read_trial_samples(job[0], job[1], robot_state=robot_state)


def read_samples(
    study: StudyData,
    trials: pd.DataFrame | None = None,
    *,
    robot_state: bool = True,
    on_progress: Callable[[int, int], None] | None = None,
) -> Samples:
    """Read the samples of ``trials`` (default: :meth:`StudyData.analysed_trials`).

    ``on_progress(done, total)`` is called with the count of trials read, at the start and
    after each trial (a long command shows it).
    """
    chosen = study.analysed_trials() if trials is None else trials
    jobs = [
        (study.folder / row.mcap_path, int(row.trial)) for row in chosen.itertuples(index=False)
    ]
    workers = min(os.cpu_count() or 1, len(jobs) // _TRIALS_PER_WORKER)
    parts: list[Samples] = []

    def read_all(results: Iterable[Samples]) -> None:
        if on_progress is not None:
            on_progress(0, len(jobs))
        for part in results:
            parts.append(part)
            if on_progress is not None:
                on_progress(len(parts), len(jobs))

    if workers > 1:
        # Parsing JSON samples is CPU-bound Python: spread the trials over the cores.
        read = functools.partial(_read_job, robot_state=robot_state)
        with concurrent.futures.ProcessPoolExecutor(
            workers, mp_context=multiprocessing.get_context("spawn")
        ) as pool:
            read_all(pool.map(read, jobs, chunksize=4))
    else:
        read_all(_read_job(job, robot_state=robot_state) for job in jobs)
    if not parts:
        empty = pd.DataFrame(columns=["trial", "t_s"])
        return Samples(empty, empty.copy(), empty.copy(), {})
    end: dict[int, float] = {}
    for part in parts:
        end.update(part.end_s)
    ticks = pd.concat([p.ticks for p in parts], ignore_index=True)
    return Samples(
        ticks[sorted(ticks.columns, key=_column_rank)],
        pd.concat(
            [p.prompts for p in parts if len(p.prompts)] or [parts[0].prompts], ignore_index=True
        ),
        pd.concat(
            [p.frames for p in parts if len(p.frames)] or [parts[0].frames], ignore_index=True
        ),
        end,
    )


def add_factor_columns(
    frame: pd.DataFrame, protocol: Protocol, groups: Mapping[str, str | None]
) -> pd.DataFrame:
    """``frame`` with one column per factor of ``protocol``'s design, after ``condition``.

    Each column is named by its factor's id and holds the row's level id: a within factor's
    from the row's ``condition`` (a crossed id), the between factor's from the row's
    ``participant`` (``groups``: participant → level). A flat protocol, or a frame without a
    ``condition`` column, is returned as it is. A condition the protocol does not know (none)
    gives an empty cell.
    """
    columns = protocol.factor_columns
    if not columns or "condition" not in frame.columns:
        return frame
    out = frame.drop(columns=[c for c in columns if c in frame.columns])
    at = list(out.columns).index("condition") + 1
    between = protocol.between_factor
    levels = {c.id: dict(c.level_items) for c in protocol.conditions}
    for k, factor in enumerate(columns):
        if between is not None and factor == between.id:
            values = out["participant"].map(dict(groups)) if "participant" in out else None
        else:
            values = out["condition"].map(lambda c, f=factor: levels.get(c, {}).get(f))
        out.insert(at + k, factor, pd.Series(values, index=out.index, dtype=object))
    return out


def read_study(folder: str | os.PathLike[str]) -> StudyData:
    """Read a study folder's ledger into :class:`StudyData`.

    Returns
    -------
    StudyData
        ``participants``: ``participant, status, status_reason, enrolment_index,
        condition_order, erased_utc_ns`` (when their data was erased at withdrawal; empty
        otherwise). ``trials``: every attempt, ``trial`` (ledger id), ``participant,
        session, block, position, attempt, condition, task, practice, state, end_reason,
        abort_reason, started_utc_ns, degraded, true_goal_index, mcap_path, sha256,
        nominal_rate_hz`` and
        one ``recorded_<measure>`` column per metric stored with the trials
        (``distractor_score`` is a copy of the recorded distractor score, whichever name the
        ledger stores it under, in the unit of the protocol's distractor measure).
        ``questionnaire``: ``participant, condition, scale, item, reverse, raw, scored``
        (scored = reverse-coded with the protocol's flags): the protocol's own items only;
        ``instrument_answers`` and ``instrument_scores`` hold the standard instruments'
        (:mod:`labkit.record.instrument_scores`). ``demographics``: one row per
        participant who gave any. A protocol with a ``design`` adds one column per factor
        (:func:`add_factor_columns`) to ``trials``, ``questionnaire``, ``comments`` and the
        two instrument tables, after ``condition``; ``participants`` gets the between
        factor's column.
    """
    # Imported here: the sample-reading workers (spawned processes) import this module, and
    # SQLAlchemy, Alembic and the protocol parser would only slow each one's start.
    from labkit.protocol.model import parse_protocol
    from labkit.record.instrument_scores import (
        ANSWER_COLUMNS,
        SCORE_COLUMNS,
        InstrumentItems,
        split_response,
    )
    from labkit.record.study_folder import open_study

    folder = Path(folder)
    with open_study(folder, read_only=True) as ledger:
        study = ledger.study()
        protocol_row = ledger.protocol()
        protocol = parse_protocol(protocol_row.content, f"{folder.name}:protocol")
        people = ledger.participants()
        erased = {code: row.erased_utc_ns for code, row in ledger.erasures().items()}
        participants = pd.DataFrame(
            [
                {
                    "participant": p.code,
                    "status": p.status.value,
                    "status_reason": p.status_reason,
                    "enrolment_index": p.enrolment_index,
                    "condition_order": list(p.condition_order),
                    "erased_utc_ns": erased.get(p.code),
                }
                for p in people
            ],
            columns=[
                "participant",
                "status",
                "status_reason",
                "enrolment_index",
                "condition_order",
                "erased_utc_ns",
            ],
        ).astype({"erased_utc_ns": "Int64"})
        groups = {p.code: p.between_level for p in people}
        if protocol.between_factor is not None:
            participants[protocol.between_factor.id] = participants["participant"].map(groups)
        # Rows of DataFrames: each value is passed on to pandas as it is.
        trial_rows: list[dict[str, object]] = []
        answer_rows: list[dict[str, object]] = []
        session_rows: list[dict[str, object]] = []
        comment_rows: list[dict[str, object]] = []
        demographic_rows: list[dict[str, object]] = []
        items = {item.id: item for item in protocol.questionnaire.items}
        instruments = InstrumentItems(protocol.questionnaire)
        instrument_answer_rows: list[dict[str, object]] = []
        instrument_score_rows: list[dict[str, object]] = []
        for person in people:
            demographics = ledger.demographics(person.code)
            if demographics:
                demographic_rows.append({"participant": person.code, **demographics})
            for session in ledger.sessions(person.code):
                session_rows.append(
                    {
                        "session": session.id,
                        "participant": person.code,
                        "participant_kind": session.participant_kind,
                        "clock_kind": session.clock_kind,
                        "robot_backend": session.robot_backend,
                        "started_utc_ns": session.started_utc_ns,
                    }
                )
                blocks = {b.id: b for b in ledger.blocks(session.id)}
                for trial in ledger.trials(person.code, session_id=session.id):
                    task = protocol.task(trial.task)
                    row = {
                        "trial": trial.id,
                        "participant": person.code,
                        "session": session.id,
                        "block": blocks[trial.block_id].position,
                        "position": trial.position,
                        "attempt": trial.attempt,
                        "condition": trial.condition,
                        "task": trial.task,
                        "practice": bool(trial.practice),
                        "state": trial.state.value,
                        "end_reason": trial.end_reason,
                        "abort_reason": trial.abort_reason,
                        "started_utc_ns": trial.started_utc_ns,
                        "degraded": bool(trial.degraded),
                        "true_goal_index": task.true_goal_index,
                        "mcap_path": trial.mcap_path,
                        "sha256": trial.sha256,
                        "nominal_rate_hz": trial.nominal_rate_hz,
                    }
                    for measure, value in ledger.metrics(trial.id).items():
                        row[f"recorded_{measure}"] = np.nan if value is None else value
                    trial_rows.append(row)
                for response, answers in ledger.answers(session.id):
                    block = blocks.get(response.block_id) if response.block_id else None
                    if response.comment:
                        comment_rows.append(
                            {
                                "participant": person.code,
                                "condition": block.condition if block else None,
                                "comment": response.comment,
                                "submitted_utc_ns": response.submitted_utc_ns,
                            }
                        )
                    condition = block.condition if block else None
                    own, scores = split_response(instruments, person.code, condition, answers)
                    instrument_answer_rows.extend(own)
                    instrument_score_rows.extend(scores)
                    for item_id, raw in answers.items():
                        if item_id in instruments:
                            continue
                        item = items.get(item_id)
                        if item is None:
                            raise RecordError(
                                f"participant {person.code}: answer to {item_id!r}, which the "
                                f"study's protocol {protocol.id!r} does not define"
                            )
                        answer_rows.append(
                            {
                                "participant": person.code,
                                "condition": block.condition if block else None,
                                "scale": item.scale,
                                "item": item_id,
                                "reverse": item.reverse,
                                "raw": np.nan if raw is None else raw,
                                "scored": np.nan
                                if raw is None
                                else protocol.questionnaire.score(item_id, raw),
                            }
                        )
        trials = pd.DataFrame(trial_rows)
        if trials.empty:
            trials = pd.DataFrame(
                columns=[
                    "trial",
                    "participant",
                    "condition",
                    "task",
                    "practice",
                    "state",
                    "true_goal_index",
                    "mcap_path",
                ]
            )
        # the recorded distractor score, in the unit of the protocol's distractor measure: the
        # trial loop stores it as distractor_score, an import under its measure's name
        for stored in [c for c in trials.columns if str(c).startswith("recorded_distractor_")]:
            trials["distractor_score"] = trials[stored]
        notes = pd.DataFrame(
            [
                {
                    "id": n.id,
                    "kind": n.kind,
                    "session": n.session_id,
                    "trial": n.trial_id,
                    "text": n.text,
                    "created_utc_ns": n.created_utc_ns,
                }
                for n in ledger.notes()
            ],
            columns=["id", "kind", "session", "trial", "text", "created_utc_ns"],
        ).astype({"session": "Int64", "trial": "Int64"})  # a note without one: empty, not 1.0
        faults = pd.DataFrame(
            [
                {
                    "device": f.device,
                    "code": f.code,
                    "severity": f.severity,
                    "detail": f.detail,
                    "session": f.session_id,
                    "trial": f.trial_id,
                }
                for f in ledger.faults()
            ],
            columns=["device", "code", "severity", "detail", "session", "trial"],
        ).astype({"session": "Int64", "trial": "Int64"})
        provenance: list[ProvenanceRow] = [
            {
                "labkit_version": p.labkit_version,
                "git_commit": p.git_commit,
                "python_version": p.python_version,
                "platform": p.platform,
                "packages": dict(p.packages),
                "seeds": dict(p.seeds),
                "session": p.session_id,
                "created_utc_ns": p.created_utc_ns,
                "sim_params_sha256": p.sim_params_sha256,
            }
            for p in ledger.provenance()
        ]
    return StudyData(
        folder=folder,
        name=study.name,
        protocol=protocol,
        protocol_sha256=protocol_row.sha256,
        participants=participants,
        trials=add_factor_columns(trials, protocol, groups),
        questionnaire=add_factor_columns(
            pd.DataFrame(
                answer_rows,
                columns=["participant", "condition", "scale", "item", "reverse", "raw", "scored"],
            ),
            protocol,
            groups,
        ),
        demographics=pd.DataFrame(demographic_rows),
        notes=notes,
        faults=faults,
        provenance=provenance,
        sessions=pd.DataFrame(
            session_rows,
            columns=[
                "session",
                "participant",
                "participant_kind",
                "clock_kind",
                "robot_backend",
                "started_utc_ns",
            ],
        ),
        comments=add_factor_columns(
            pd.DataFrame(
                comment_rows, columns=["participant", "condition", "comment", "submitted_utc_ns"]
            ),
            protocol,
            groups,
        ),
        instrument_answers=add_factor_columns(
            pd.DataFrame(instrument_answer_rows, columns=list(ANSWER_COLUMNS)), protocol, groups
        ),
        instrument_scores=add_factor_columns(
            pd.DataFrame(instrument_score_rows, columns=list(SCORE_COLUMNS)), protocol, groups
        ),
    )

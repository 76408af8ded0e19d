"""Export a study as tidy files (CSV or Parquet) in a Frictionless Data Package.

:func:`export_study` writes, into one folder:

- ``trials.<ext>``: one row per recorded trial attempt of every participant (practice,
  aborted and withdrawn or excluded participants' attempts included, flagged by ``practice``,
  ``end_reason``, ``analysed`` and ``left_out``), with ``participant, session, period,
  condition, task, trial, trial_id, attempt, practice, end_reason, degraded, start_time_utc,
  analysed, left_out, simulated`` and one column per measure, recomputed from the recordings
  by :func:`labkit.record.measures.trial_metrics` (a measure only the trial loop records, such
  as ``distance_to_goal_m``, from the ledger) and written at the measure's precision;
- ``questionnaire.<ext>``: ``participant, condition, scale, item, reverse, raw, scored,
  analysed, left_out, simulated``;
- when the protocol names standard instruments (``questionnaire.instruments``):
  ``instrument_answers.<ext>`` (``participant, condition, instrument, scale, item, raw,
  scored``: the raw answers, scored item by item as published) and
  ``instrument_scores.<ext>`` (``participant, condition, instrument, score, value, unit``:
  each score per participant × condition), both with the participant flags; the data
  dictionary lists every score's unit, range, reliability and citation;
- with ``include_notes=True`` only (and never with ``anonymise=True``): ``comments.<ext>``
  (the questionnaires' free-text comments) and ``notes.<ext>`` (experimenter notes and
  deviations);
- with ``samples=True``: ``ticks.<ext>``, ``prompts.<ext>``, ``frames.<ext>`` (the per-tick,
  per-prompt and per-frame streams of :func:`labkit.record.tables.read_samples`);
- with ``per_condition=True``: the same tables split into ``<table>_<condition>.<ext>``;
- with ``include_demographics=True`` only: ``demographics.<ext>``;
- ``datapackage.json``: a Frictionless Data Package, one resource per file with its Table
  Schema (types, units, descriptions, missing values), and ``data_dictionary.md``, the same
  definitions (:mod:`labkit.record.dictionary`) for people.

``anonymise=True`` replaces every participant code by its pseudonym
(:mod:`labkit.record.pseudonyms`; the key stays in the study folder), drops notes and comments
whatever else is asked, replaces ``start_time_utc`` by ``start_min`` (minutes from the
participant's first trial) and drops the sample streams' ``log_time_ns``. Withdrawn and
excluded participants' rows are exported flagged, never dropped: what the analysis leaves out
is said in the data dictionary and to ``report`` (:func:`left_out_lines`); an erased
participant (``enrolment.on_withdrawal: erase``) keeps their trial rows, without measures, and
has no answers left to export. Every column the dictionary calls an integer is
written as one (an empty cell stays empty, never turning the others into ``1.0``), and in CSV
files a text cell a spreadsheet would run as a formula is defused
(:mod:`labkit.record.spreadsheet_safety`). A study with no trials yet gives the same files
with their headers only.
"""

from __future__ import annotations

import json
import os
import re
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TypedDict

import numpy as np
import pandas as pd

from labkit.clock import utc_iso
from labkit.errors import RecordError
from labkit.record.dictionary import (
    FIELDS,
    Field,
    TableSchema,
    field_for,
    markdown_dictionary,
    measure_fields,
    table_schema,
)
from labkit.record.measures import DISTRACTOR_MEASURES, MEASURES, plugin_measures, trial_metrics
from labkit.record.paths import output_folder
from labkit.record.pseudonyms import PSEUDONYM_FILE, study_pseudonyms
from labkit.record.spreadsheet_safety import DICTIONARY_NOTE, defuse_formulas
from labkit.record.tables import (
    Samples,
    StudyData,
    TrialFileError,
    read_samples,
    read_study,
    read_trial_samples,
)

__all__ = ["FORMATS", "PARTICIPANT_FLAGS", "TRIAL_COLUMNS", "export_study", "left_out_lines"]

FORMATS = ("csv", "parquet")

#: The per-trial columns of ``trials.<ext>`` before the measures, in order.
TRIAL_COLUMNS = (
    "participant",
    "session",
    "period",
    "condition",
    "task",
    "trial",
    "trial_id",
    "attempt",
    "practice",
    "end_reason",
    "degraded",
    "start_time_utc",
    "analysed",
    "left_out",
    "simulated",
)

#: Columns every participant-keyed table (questionnaire, comments, demographics) gets: whether
#: the analysis uses the row, why not, and whether a simulated participant gave it.
PARTICIPANT_FLAGS = ("analysed", "left_out", "simulated")

# notes.<ext>: a note may be made outside any session and trial
_NOTE_FIELDS = {
    name: Field(name, "integer", FIELDS[name].description, missing=missing)
    for name, missing in (
        ("session", "the note was made outside a session"),
        ("trial_id", "the note was made outside a trial"),
    )
}

_MEDIA = {"csv": "text/csv", "parquet": "application/vnd.apache.parquet"}
_STREAMS = ("ticks", "prompts", "frames")


def _at_precision(frame: pd.DataFrame, fields: dict[str, Field]) -> pd.DataFrame:
    """Every number column the dictionary gives decimals for, rounded to them (so a file says
    ``8.223``, not ``8.222999999999999``)."""
    rounded = {}
    for column in frame.columns:
        field = field_for(str(column), fields)
        if field.decimals is not None and pd.api.types.is_float_dtype(frame[column]):
            rounded[str(column)] = frame[column].round(field.decimals)
    return frame.assign(**rounded) if rounded else frame


def _write(frame: pd.DataFrame, path: Path, fmt: str) -> Path:
    if fmt == "csv":
        defuse_formulas(frame).to_csv(path, index=False)
    else:
        frame.to_parquet(path, index=False)
    return path


def _units(study: StudyData) -> dict[str, str]:
    """Each measure of the study's unit: the registry's, or the one the protocol's axis label
    names; of the two distractor measures, only the study's."""
    other = set(DISTRACTOR_MEASURES) - {study.protocol.analysis.distractor_measure}
    units = {name: m.unit for name, m in MEASURES.items() if name not in other}
    # a plugin measure the plan names (labkit.measures) is exported too
    units.update({m.name: m.unit for m in plugin_measures(study.protocol.analysis.measures)})
    for measure, label in study.protocol.analysis.measure_labels.items():
        found = re.search(r"\(([^)]*)\)\s*$", label)
        if found and measure in units:
            units[measure] = found.group(1)
    return units


def _demographic_fields(study: StudyData) -> dict[str, Field]:
    """The Table Schema field of each demographic the protocol asks (an integer range is an
    integer column; choices and free text are strings)."""
    return {
        name: Field(
            name,
            "integer" if f.integer is not None else "string",
            f"demographic {name!r} as the participant gave it"
            + (f" ({f.integer[0]} to {f.integer[1]})" if f.integer is not None else "")
            + (f" (one of {', '.join(f.choices)})" if f.choices else ""),
            missing="not given",
        )
        for name, f in study.protocol.enrolment.demographics.items()
    }


def _integers_stay_integers(frame: pd.DataFrame, fields: dict[str, Field]) -> pd.DataFrame:
    """Every column the dictionary calls an integer as pandas' nullable ``Int64``: a column
    with an empty cell would otherwise be written as floats (``1.0``), which is not an
    integer to a Table Schema validator."""
    typed = {}
    for column in frame.columns:
        if field_for(str(column), fields).type == "integer":
            try:
                typed[str(column)] = frame[column].astype("Int64")
            except (TypeError, ValueError):  # not whole numbers after all: written as they are
                continue
    return frame.assign(**typed) if typed else frame


def _empty_table(columns: list[str], fields: dict[str, Field]) -> pd.DataFrame:
    """No rows, ``columns`` typed as the dictionary defines them."""
    dtypes = {"integer": "Int64", "number": "float64", "boolean": "boolean"}
    return pd.DataFrame(
        {c: pd.Series(dtype=dtypes.get(field_for(c, fields).type, "object")) for c in columns}
    )


def _measures(
    study: StudyData,
    chosen: pd.DataFrame,
    *,
    samples: bool,
    on_progress: Callable[[int, int], None] | None = None,
) -> tuple[pd.DataFrame, Samples]:
    """Per-trial measures of every chosen attempt whose recording can be read (wide), and the
    samples of the complete ones (``on_progress``: :func:`read_samples`'s)."""
    complete = chosen[chosen["state"] == "complete"]
    data = read_samples(study, complete, robot_state=samples, on_progress=on_progress)
    parts = [data]
    for row in chosen[chosen["state"] == "aborted"].itertuples(index=False):
        if not isinstance(row.mcap_path, str):
            continue
        try:
            parts.append(
                read_trial_samples(study.folder / row.mcap_path, int(row.trial), robot_state=False)
            )
        except TrialFileError:
            continue  # an aborted attempt whose file is gone or damaged: no measures
    ticks = pd.concat([p.ticks for p in parts if len(p.ticks)] or [data.ticks], ignore_index=True)
    prompts = pd.concat(
        [p.prompts for p in parts if len(p.prompts)] or [data.prompts], ignore_index=True
    )
    end = {k: v for p in parts for k, v in p.end_s.items()}
    recorded = chosen[chosen["trial"].isin(end)]
    if recorded.empty:
        return pd.DataFrame(columns=["trial"]), data
    long = trial_metrics(
        recorded.assign(end_s=recorded["trial"].map(end)),
        ticks,
        input_deadband=study.protocol.autonomy.input_deadband,
        prompts=prompts if len(prompts) else None,
        nominal_period_s=1.0 / study.protocol.control_rate_hz,
        include_practice=True,
        distractor_measure=study.protocol.analysis.distractor_measure,
        extra=plugin_measures(study.protocol.analysis.measures),
    )
    wide = long.pivot_table(
        index="trial", columns="measure", values="value", aggfunc="first", dropna=False
    )
    wide.columns.name = None
    return wide.reset_index(), data


def _factor_fields(study: StudyData) -> dict[str, Field]:
    """The Table Schema field of each factor column of a designed protocol (its level ids)."""
    protocol = study.protocol
    factors = [*protocol.design_within, *filter(None, [protocol.between_factor])]
    return {
        f.id: Field(
            f.id,
            "string",
            f"level of the {f.kind}-subjects factor {f.name!r} (one of "
            f"{', '.join(f.level_ids)}; the protocol's design)",
            missing="the row has no condition of the design"
            if f.kind == "within"
            else "the participant was enrolled without a level",
        )
        for f in factors
    }


def _trials_table(
    chosen: pd.DataFrame,
    wide: pd.DataFrame,
    units: dict[str, str],
    simulated: pd.Series,
    *,
    anonymise: bool,
    factors: Sequence[str] = (),
) -> pd.DataFrame:
    """``trials.<ext>``: :data:`TRIAL_COLUMNS` (with ``factors`` after ``condition``), then
    the measures."""
    measures = list(units)
    at = TRIAL_COLUMNS.index("condition") + 1
    if chosen.empty:  # a study with no trials yet: the file with its header only
        columns = [*TRIAL_COLUMNS[:at], *factors, *TRIAL_COLUMNS[at:]]
        if anonymise:
            columns[columns.index("start_time_utc")] = "start_min"
        return _empty_table([*columns, *measures], measure_fields(units))
    table = chosen.sort_values(["participant", "session", "position", "attempt"]).rename(
        columns={"trial": "trial_id", "trial_number": "trial"}
    )
    # an imported trial's start is the import's clock, not when it ran: unknown
    started = table["started_utc_ns"].where(table.get("end_reason") != "imported")
    table["start_time_utc"] = started.map(utc_iso)
    table["analysed"] = table["left_out"] == ""
    table["left_out"] = table["left_out"].replace("", None)
    table["simulated"] = table["session"].map(simulated).fillna(False).astype(bool)
    if "end_reason" not in table:
        table["end_reason"] = None
    table["degraded"] = (
        table["degraded"].fillna(False).astype(bool) if "degraded" in table else False
    )
    columns = [*TRIAL_COLUMNS[:at], *factors, *TRIAL_COLUMNS[at:]]
    if anonymise:
        first = started.groupby(table["participant"]).transform("min")
        table["start_min"] = ((started - first) / 60e9).round(3)
        columns[columns.index("start_time_utc")] = "start_min"
    # the ledger's copy of a recorded measure gives way to the recomputed one
    table = table.drop(columns=[m for m in measures if m in table]).merge(
        wide.rename(columns={"trial": "trial_id"}), on="trial_id", how="left"
    )
    for measure in measures:
        if measure not in table:  # recorded by the trial loop only, or never
            recorded = f"recorded_{measure}"
            table[measure] = table.get(recorded, np.nan)
    counts = [m for m in measures if units.get(m) == "count"]  # integers in the files
    for column in ("session", "period", "trial", "trial_id", "attempt", *counts):
        table[column] = table[column].astype("Int64")
    table["practice"] = table["practice"].astype(bool)
    return table[[*columns, *measures]].reset_index(drop=True)


def _any_erased(study: StudyData) -> bool:
    erased = study.participants.get("erased_utc_ns")
    return erased is not None and bool(erased.notna().any())


def _participant_flags(study: StudyData) -> pd.DataFrame:
    """``participant`` and :data:`PARTICIPANT_FLAGS`, one row per participant."""
    reasons = study.participant_left_out()
    simulated = study.simulated_participants()
    return pd.DataFrame(
        {
            "participant": list(reasons),
            "analysed": [not r for r in reasons.values()],
            "left_out": [r or None for r in reasons.values()],
            "simulated": [simulated.get(c, False) for c in reasons],
        }
    ).astype({"analysed": bool, "simulated": bool, "left_out": object})


def _flagged(frame: pd.DataFrame, flags: pd.DataFrame) -> pd.DataFrame:
    """``frame`` (keyed by ``participant``) with :data:`PARTICIPANT_FLAGS` after its columns."""
    if frame.empty:
        typed = {"analysed": "boolean", "left_out": "object", "simulated": "boolean"}
        return frame.reset_index(drop=True).assign(
            **{c: pd.Series(dtype=typed[c]) for c in PARTICIPANT_FLAGS}
        )
    return frame.merge(flags, on="participant", how="left").reset_index(drop=True)


def left_out_lines(trials: pd.DataFrame, questionnaire: pd.DataFrame) -> list[str]:
    """What the analysis leaves out of the exported rows and why, one line per reason (none
    when every row is analysed): the reason, how many trial attempts and questionnaire
    answers, and for a participant's reason, who.

    Examples
    --------
    >>> import pandas as pd
    >>> trials = pd.DataFrame({"participant": ["P01", "P01", "P02", "P02"],
    ...                        "left_out": ["participant withdrawn", "participant withdrawn",
    ...                                     "practice", None]})
    >>> answers = pd.DataFrame({"participant": ["P01", "P02"],
    ...                         "left_out": ["participant withdrawn", None]})
    >>> for line in left_out_lines(trials, answers): print(line)
    participant withdrawn (P01): 2 trial attempts, 1 questionnaire answer
    practice: 1 trial attempt
    """
    lines = []
    frames = {"trial attempt": trials, "questionnaire answer": questionnaire}
    reasons = sorted(
        {str(r) for f in frames.values() if "left_out" in f for r in f["left_out"].dropna()},
        key=lambda r: (not r.startswith("participant "), r),
    )
    for reason in reasons:
        counts = []
        who: set[str] = set()
        for noun, frame in frames.items():
            rows = frame[frame["left_out"] == reason] if "left_out" in frame else frame[:0]
            if len(rows):
                counts.append(f"{len(rows)} {noun}{'' if len(rows) == 1 else 's'}")
                who |= set(rows["participant"].astype(str))
        names = f" ({', '.join(sorted(who))})" if reason.startswith("participant ") else ""
        lines.append(f"{reason}{names}: {', '.join(counts)}")
    return lines


class DataResource(TypedDict):
    """One file of the Data Package (``datapackage.json``'s ``resources``)."""

    name: str
    path: str
    profile: str
    format: str
    mediatype: str
    encoding: str
    description: str
    schema: TableSchema


def _resource(
    name: str, path: Path, frame: pd.DataFrame, fmt: str, extra: dict[str, Field], description: str
) -> DataResource:
    key = ["trial_id"] if name.startswith("trials") else []
    if name.startswith("notes"):
        extra = {**extra, **_NOTE_FIELDS}
    return {
        "name": re.sub(r"[^a-z0-9._-]", "-", name.lower()),
        "path": path.name,
        "profile": "tabular-data-resource",
        "format": fmt,
        "mediatype": _MEDIA[fmt],
        "encoding": "utf-8",
        "description": description,
        "schema": table_schema([str(c) for c in frame.columns], extra, key),
    }


def export_study(
    folder: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    fmt: str = "csv",
    per_condition: bool = False,
    samples: bool = False,
    include_demographics: bool = False,
    include_notes: bool = False,
    anonymise: bool = False,
    report: Callable[[str], None] | None = None,
    on_progress: Callable[[int, int], None] | None = None,
) -> list[Path]:
    """Export the study in ``folder`` into ``out``; returns the files written.

    ``on_progress(done, total)`` counts the complete trials read and then the writing of the
    files as one more step (``total`` = trials + 1), for a long command's progress.

    Parameters
    ----------
    folder : path-like
        The study folder.
    out : path-like
        Output folder (created; existing files of the same names are replaced).
    fmt : {"csv", "parquet"}
    per_condition : bool
        Also split every table by condition (``trials_<condition>.<ext>``, ...).
    samples : bool
        Also write the per-tick, per-prompt and per-frame streams.
    include_demographics : bool
        Write ``demographics.<ext>`` (never written otherwise).
    include_notes : bool
        Write ``comments.<ext>`` and ``notes.<ext>`` (free text that may identify someone;
        never written otherwise, and never with ``anonymise``).
    anonymise : bool
        Replace participant codes by pseudonyms; drop notes and comments, and every exact
        timestamp (``start_time_utc`` becomes ``start_min``; the streams lose
        ``log_time_ns``).
    report : callable, optional
        Called with each line of what the analysis leaves out of the exported rows and why
        (:func:`left_out_lines`), after the files are written; the data dictionary says the
        same.
    """
    if fmt not in FORMATS:
        raise RecordError(f"export format must be one of {FORMATS}; got {fmt!r}")
    study = read_study(folder)
    if anonymise and Path(out).resolve() == study.folder.resolve():
        raise RecordError(
            f"--anonymise would write into the study folder {study.folder}, which keeps the "
            f"key to the pseudonyms ({PSEUDONYM_FILE}); export into its exports/ folder or "
            f"another one"
        )
    out = output_folder(out)
    if anonymise:
        study = study.with_pseudonyms(study_pseudonyms(study.folder))
    chosen = study.trial_selection()
    units = _units(study)
    extra = {**_demographic_fields(study), **measure_fields(units), **_factor_fields(study)}
    # an erased participant's recordings are gone: their rows stay, without measures
    readable = chosen[chosen["left_out"] != "participant erased"] if len(chosen) else chosen
    steps = int((readable["state"] == "complete").sum()) + 1 if len(readable) else 1

    def trials_read(done: int, _total: int) -> None:
        if on_progress is not None:
            on_progress(done, steps)

    if len(readable):
        wide, data = _measures(study, readable, samples=samples, on_progress=trials_read)
    else:
        wide, data = pd.DataFrame(columns=["trial"]), None
    flags = _participant_flags(study)
    questionnaire = _flagged(study.questionnaire, flags)
    published = bool(study.protocol.analysis.published_likert)
    notes_for: dict[str, str] = {
        "questionnaire": ""
        if len(questionnaire)
        else (
            "Empty on purpose: the source study published only each condition's mean and SD "
            "of the questionnaire (the protocol's analysis.published.likert), not the answers "
            "item by item, so there is nothing to export."
            if published
            else "Empty: no questionnaire answers are recorded in this study"
            + (" (those of erased participants were deleted)." if _any_erased(study) else ".")
        ),
    }
    tables: dict[str, pd.DataFrame] = {
        "trials": _trials_table(
            chosen,
            wide,
            units,
            study.simulated_sessions(),
            anonymise=anonymise,
            factors=study.protocol.factor_columns,
        ),
        "questionnaire": questionnaire,
    }
    instruments = study.protocol.questionnaire.instruments
    if instruments:
        tables["instrument_answers"] = _flagged(study.instrument_answers, flags)
        tables["instrument_scores"] = _flagged(study.instrument_scores, flags)
    if include_notes and not anonymise:
        comments = _flagged(study.comments, flags)
        tables["comments"] = comments.assign(
            submitted_utc=comments["submitted_utc_ns"].map(utc_iso)
        ).drop(columns="submitted_utc_ns")
        tables["notes"] = (
            study.notes.rename(columns={"id": "note_id", "trial": "trial_id"})
            .assign(created_utc=lambda f: f["created_utc_ns"].map(utc_iso))
            .drop(columns="created_utc_ns")
        )
    if samples and data is not None:
        condition_of = chosen.set_index("trial")["condition"]
        for name, frame in (
            ("ticks", data.ticks),
            ("prompts", data.prompts),
            ("frames", data.frames),
        ):
            if anonymise and "log_time_ns" in frame:
                frame = frame.drop(columns="log_time_ns")
            if "trial" in frame:  # the ledger's id, as trials.<ext> calls it
                frame = frame.rename(columns={"trial": "trial_id"})
            tables[name] = (
                frame.assign(condition=frame["trial_id"].map(condition_of))
                if per_condition and "trial_id" in frame
                else frame
            )
    if include_demographics:
        tables["demographics"] = _flagged(
            study.demographics
            if len(study.demographics)
            else _empty_table(["participant", *study.protocol.enrolment.demographics], extra),
            flags,
        )
    ext = "csv" if fmt == "csv" else "parquet"
    written: dict[str, tuple[pd.DataFrame, str]] = {}
    left_out = left_out_lines(tables["trials"], tables["questionnaire"])
    for name, frame in tables.items():
        frame = _at_precision(_integers_stay_integers(frame, extra), extra)
        split = per_condition and "condition" in frame and name != "demographics"
        whole = frame.drop(columns="condition") if split and name in _STREAMS else frame
        written[f"{name}.{ext}"] = (whole, notes_for.get(name, ""))
        if split:
            for condition in study.protocol.condition_ids:
                part = frame[frame["condition"] == condition]
                if name in _STREAMS:
                    part = part.drop(columns="condition")
                written[f"{name}_{condition}.{ext}"] = (
                    part,
                    f"the {condition} rows of {name}.{ext}",
                )
    paths = [_write(frame, out / file, fmt) for file, (frame, _) in written.items()]
    simulated = study.simulated
    label = "SIMULATED DATA (simulated participants, labkit.sim): " if simulated else ""
    title = f"{label}labkit export of study {study.name}"
    preamble = [
        f"Study `{study.name}`, protocol `{study.protocol.id}` (sha256 `{study.protocol_sha256}`)."
    ]
    if simulated:
        preamble.insert(
            0,
            "**Simulated data.** Every session was run by simulated "
            "participants; nothing here was measured on people.",
        )
    if anonymise:
        preamble.append(
            "Anonymised: participant codes are replaced by pseudonyms drawn for exports "
            f"(the key stays in the study folder's {PSEUDONYM_FILE}, never in an export); "
            "notes, comments and exact timestamps are left out."
        )
    preamble.append(
        "Every recorded row is exported; the analysis leaves some out (analysed = false, "
        "left_out says why): " + "; ".join(left_out) + "."
        if left_out
        else "Every exported row is analysed (analysed = true)."
    )
    if fmt == "csv":
        preamble.append(DICTIONARY_NOTE)
    package = {
        "profile": "tabular-data-package",
        "name": re.sub(r"[^a-z0-9._-]", "-", f"labkit-{study.name}".lower()),
        "title": title,
        "description": " ".join(preamble).replace("**", "").replace("`", ""),
        "created": utc_iso(time.time_ns()),
        "simulated": simulated,
        "resources": [
            _resource(file.rsplit(".", 1)[0], out / file, frame, fmt, extra, note)
            for file, (frame, note) in written.items()
        ],
    }
    package_path = out / "datapackage.json"
    package_path.write_text(json.dumps(package, indent=1, ensure_ascii=False), encoding="utf-8")
    dictionary = out / "data_dictionary.md"
    dictionary.write_text(
        markdown_dictionary(
            {file: [str(c) for c in frame.columns] for file, (frame, _) in written.items()},
            measures=measure_fields(units),
            column_fields=extra,
            title=f"Data dictionary: {title}",
            preamble=preamble,
            notes={file: note for file, (_, note) in written.items()},
            instruments=instruments,
        ),
        encoding="utf-8",
    )
    if report is not None:
        for line in left_out:
            report(line)
    if on_progress is not None:
        on_progress(steps, steps)
    return [*paths, package_path, dictionary]

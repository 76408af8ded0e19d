"""Export a study as tidy files (CSV or Parquet) with a data dictionary.

:func:`export_study` writes, into one folder:

- ``trials.<ext>``: one row per (non-practice) trial and measure, ``participant, condition,
  task, trial, measure, value``, recomputed from the recordings by
  :func:`labkit.record.measures.trial_metrics`;
- ``questionnaire.<ext>``: ``participant, condition, scale, item, reverse, raw, scored``;
- with ``samples=True``: ``ticks.<ext>``, ``prompts.<ext>``, ``frames.<ext>`` (the per-tick,
  per-prompt and per-frame streams of :func:`labkit.record.tables.read_samples`);
- with ``per_condition=True``: the same tables split into ``<table>_<condition>.<ext>``;
- with ``include_demographics=True`` only: ``demographics.<ext>``;
- ``data_dictionary.md``: every column of every file written, with meaning, unit and type.

Only complete trials of active participants are exported (withdrawn and excluded participants
are left out, as in the analysis).
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from labkit.errors import RecordError
from labkit.record.measures import Measure

__all__ = ["COLUMNS", "FORMATS", "export_study"]

FORMATS = ("csv", "parquet")

#: Column → (meaning, unit, type) for the data dictionary. ``<i>`` / ``<g>`` stand for indices.
COLUMNS: dict[str, tuple[str, str, str]] = {
    "participant": ("pseudonymous participant code", "", "string"),
    "condition": ("feedback condition id (protocol)", "", "string"),
    "task": ("task id (protocol)", "", "string"),
    "trial": ("trial id in the study database (one per attempt)", "", "integer"),
    "measure": ("name of the measure; see the measures table below", "", "string"),
    "value": ("value of the measure for this trial", "see measure", "float"),
    "scale": ("questionnaire scale id", "", "string"),
    "item": ("questionnaire item id", "", "string"),
    "reverse": ("item is reverse-coded", "", "boolean"),
    "raw": ("answer as given", "scale points (1..points)", "integer"),
    "scored": ("answer after reverse-coding (points + 1 - raw when reverse)", "scale points",
               "integer"),
    "tick": ("control-tick index within the trial, from 0", "", "integer"),
    "frame": ("distractor frame index within the trial, from 0", "", "integer"),
    "log_time_ns": ("log time on the session clock (UTC-anchored)", "ns since the Unix epoch",
                    "integer"),
    "t_s": ("time since the trial's first control tick", "s", "float"),
    "a_h_<i>": ("component i of the human command a_h (task state space)",
                "m/s (imports: the source's units)", "float"),
    "a_h_norm": ("norm of a_h", "as a_h", "float"),
    "C": ("criticality C(s) (eq. 5)", "m^2", "float"),
    "critical": ("C above the protocol's sigma", "", "boolean"),
    "belief_<g>": ("belief b(g) in goal g (protocol goal order) after this tick's update; "
                   "empty beyond the task's goal count", "probability", "float"),
    "state_<i>": ("component i of the task state s (position, weighted rotation vector)",
                  "m", "float"),
    "prompt_id": ("prompt chosen (up_down, left_right, circular)", "", "string"),
    "delivered": ("prompt sent to the wristband", "", "boolean"),
    "on_target": ("cursor inside the distractor target this frame", "", "boolean"),
    "running": ("distractor game running (not paused)", "", "boolean"),
}


def _describe(column: str) -> tuple[str, str, str]:
    if column in COLUMNS:
        return COLUMNS[column]
    pattern = re.sub(r"_\d+$", "_<i>", column)
    if pattern in COLUMNS:
        return COLUMNS[pattern]
    pattern = re.sub(r"_\d+$", "_<g>", column)
    if pattern in COLUMNS:
        return COLUMNS[pattern]
    return ("participant-supplied field" if column else "", "", "as given")


def _write(frame: pd.DataFrame, path: Path, fmt: str) -> Path:
    if fmt == "csv":
        frame.to_csv(path, index=False)
    else:
        frame.to_parquet(path, index=False)
    return path


def _dictionary(written: dict[str, pd.DataFrame], measures: Mapping[str, Measure]) -> str:
    lines = ["# Data dictionary", "",
             "Files written by `labkit export`; one section per file, one row per column.", ""]
    for name, frame in written.items():
        lines += [f"## `{name}`", "", f"{len(frame)} rows.", "",
                  "| column | meaning | unit | type |", "|---|---|---|---|"]
        for column in frame.columns:
            meaning, unit, kind = _describe(str(column))
            lines.append(f"| `{column}` | {meaning} | {unit} | {kind} |")
        lines.append("")
    lines += ["## Measures (`measure` column of the trials files)", "",
              "| measure | unit | definition |", "|---|---|---|"]
    lines += [f"| `{m.name}` | {m.unit} | {m.definition} |" for m in measures.values()]
    lines.append("")
    return "\n".join(lines)


def export_study(
    folder: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    fmt: str = "csv",
    per_condition: bool = False,
    samples: bool = False,
    include_demographics: bool = False,
) -> list[Path]:
    """Export the study in ``folder`` into ``out``; returns the files written.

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
    """
    from labkit.record.measures import MEASURES, trial_metrics
    from labkit.record.tables import read_samples, read_study

    if fmt not in FORMATS:
        raise RecordError(f"export format must be one of {FORMATS}; got {fmt!r}")
    study = read_study(folder)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    trials = study.analysed_trials()
    data = read_samples(study, trials, robot_state=samples)
    if len(trials):
        trials = trials.assign(end_s=trials["trial"].map(data.end_s))
        metrics = trial_metrics(
            trials, data.ticks, input_deadband=study.protocol.autonomy.input_deadband,
            prompts=data.prompts,
            nominal_period_s=1.0 / study.protocol.control_rate_hz,
        )
    else:
        metrics = pd.DataFrame(columns=["participant", "condition", "task", "trial", "measure",
                                        "value"])
    active = set(study.participants.loc[study.participants.status == "active", "participant"])
    questionnaire = study.questionnaire[study.questionnaire.participant.isin(active)]
    tables: dict[str, pd.DataFrame] = {"trials": metrics, "questionnaire": questionnaire}
    if samples:
        condition_of = trials.set_index("trial")["condition"] if len(trials) else pd.Series()
        for name, frame in (("ticks", data.ticks), ("prompts", data.prompts),
                            ("frames", data.frames)):
            tables[name] = frame.assign(condition=frame["trial"].map(condition_of)) \
                if per_condition and "trial" in frame else frame
    if include_demographics:
        tables["demographics"] = study.demographics[
            study.demographics.get("participant", pd.Series(dtype=str)).isin(active)
        ] if len(study.demographics) else study.demographics
    ext = "csv" if fmt == "csv" else "parquet"
    written: dict[str, pd.DataFrame] = {}
    paths: list[Path] = []
    for name, frame in tables.items():
        paths.append(_write(frame, out / f"{name}.{ext}", fmt))
        written[f"{name}.{ext}"] = frame
        if per_condition and "condition" in frame and name != "demographics":
            for condition in study.protocol.condition_ids:
                part = frame[frame["condition"] == condition]
                if name in ("ticks", "prompts", "frames"):
                    part = part.drop(columns="condition")
                file = f"{name}_{condition}.{ext}"
                paths.append(_write(part, out / file, fmt))
                written[file] = part
        if per_condition and name in ("ticks", "prompts", "frames") and "condition" in frame:
            # the unsplit stream file keeps its documented columns
            _write(frame.drop(columns="condition"), out / f"{name}.{ext}", fmt)
            written[f"{name}.{ext}"] = frame.drop(columns="condition")
    dictionary = out / "data_dictionary.md"
    dictionary.write_text(_dictionary(written, MEASURES), encoding="utf-8")
    paths.append(dictionary)
    return paths

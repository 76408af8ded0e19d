"""The export's data dictionary, defined once: every column and every measure.

:data:`FIELDS` defines each column an export file may hold (type, unit, meaning, what an empty
cell means); :func:`measure_fields` adds one column per measure, from the one registry of
measures, :data:`labkit.record.measures.MEASURES`. The same definitions are
written twice by :mod:`labkit.record.export`: as the Table Schemas of a Frictionless Data
Package (``datapackage.json``, the field's standard, which tools such as ``frictionless
validate`` check) and as the human-readable ``data_dictionary.md``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import NotRequired, TypedDict

from labkit.protocol.instrument import Instrument
from labkit.record.measures import describe_measure
from labkit.record.models import EndReason

__all__ = [
    "FIELDS",
    "NEVER_MISSING",
    "Field",
    "FieldConstraints",
    "FieldDescriptor",
    "TableSchema",
    "field_for",
    "markdown_dictionary",
    "measure_fields",
    "table_schema",
]


class FieldConstraints(TypedDict):
    """A Table Schema field's ``constraints`` (the standard keys labkit uses)."""

    required: bool


class FieldDescriptor(TypedDict):
    """A Table Schema field descriptor (:meth:`Field.schema`)."""

    name: str
    type: str
    description: str
    format: NotRequired[str]
    unit: NotRequired[str]
    constraints: NotRequired[FieldConstraints]


class TableSchema(TypedDict):
    """A Table Schema (:func:`table_schema`)."""

    fields: list[FieldDescriptor]
    missingValues: list[str]
    primaryKey: NotRequired[list[str]]


#: :attr:`Field.missing` of a column that always has a value.
NEVER_MISSING = "never missing"


@dataclass(frozen=True)
class Field:
    """One column: Table Schema type, unit, meaning, what a missing (empty) value means, and
    for a number the decimals it is written with (``None``: as computed)."""

    name: str
    type: str
    description: str
    unit: str = ""
    missing: str = NEVER_MISSING
    decimals: int | None = None

    @property
    def required(self) -> bool:
        """The column always has a value (an empty cell is an error)."""
        return self.missing == NEVER_MISSING

    def schema(self) -> FieldDescriptor:
        """The Table Schema field descriptor: a column that always has a value is
        ``constraints.required``, which validators check; what an empty cell of another
        column means ends its description (the schema's ``missingValues`` says an empty cell
        is missing). ``unit`` is a custom property, which the specification allows."""
        description = self.description
        if self.decimals is not None:
            description += f" (to {self.decimals} decimals)"
        if not self.required:
            description += f"; empty: {self.missing}"
        out: FieldDescriptor = {
            "name": self.name,
            "type": self.type,
            "description": description,
        }
        if self.type == "datetime":
            out["format"] = "%Y-%m-%dT%H:%M:%SZ"
        if self.unit:
            out["unit"] = self.unit
        if self.required:
            out["constraints"] = {"required": True}
        return out


def _fields(*fields: Field) -> dict[str, Field]:
    return {f.name: f for f in fields}


#: Every column an export may write, by name (``<i>``, ``<g>``: a component or goal index).
FIELDS: dict[str, Field] = _fields(
    Field("participant", "string", "pseudonymous participant code"),
    Field("session", "integer", "session id in the study database (one sitting)"),
    Field(
        "period",
        "integer",
        "the condition's place in this participant's counterbalanced order, from 1",
    ),
    Field("condition", "string", "feedback condition id (the protocol's)"),
    Field("task", "string", "task id (the protocol's)"),
    Field(
        "trial",
        "integer",
        "the participant's own trial number, from 1, in the order run; "
        "practice trials are numbered apart (also from 1); the attempts at one planned "
        "trial share it",
    ),
    Field("trial_id", "integer", "trial id in the study database: one per attempt"),
    Field(
        "attempt",
        "integer",
        "attempt at this planned trial, from 1 (a rerun after an aborted attempt is 2, ...)",
    ),
    Field("practice", "boolean", "a familiarisation (practice) trial, never analysed"),
    Field(
        "end_reason",
        "string",
        "how the trial ended: "
        + ", ".join(e.value for e in EndReason if not e.aborts)
        + " (complete) or "
        + ", ".join(e.value for e in EndReason if e.aborts)
        + " (aborted)",
        missing="the trial was recorded before labkit stored how trials end, or never ran",
    ),
    Field(
        "degraded",
        "boolean",
        "a device fault that did not stop the trial happened during "
        "it (the wristband's: a refused or lost prompt, its fail-safe, a reset, a lost link; "
        "see the ledger's device_fault table)",
    ),
    Field(
        "start_time_utc",
        "datetime",
        "when the trial started (the study computer's clock "
        "as the ledger recorded it), ISO 8601 UTC",
        missing="the trial never started, or it was imported from a study that did not "
        "record when it ran",
    ),
    Field(
        "start_min",
        "number",
        "minutes from the participant's first trial's start to this "
        "trial's start (the anonymised export's replacement of start_time_utc)",
        "min",
        missing="as start_time_utc",
        decimals=3,
    ),
    Field(
        "analysed",
        "boolean",
        "the analysis plan uses this row (a trial: complete, not practice, the last attempt; "
        "of a participant it analyses: active, or withdrawn under the protocol's "
        "enrolment.on_withdrawal: keep)",
    ),
    Field(
        "left_out",
        "string",
        "why the analysis plan leaves the row out: participant withdrawn, participant "
        "excluded, participant erased (withdrawn, their recordings and answers deleted), "
        "and for a trial not run, aborted: <end_reason>, practice, superseded by a later "
        "attempt",
        missing="the row is analysed",
    ),
    Field(
        "simulated",
        "boolean",
        "recorded by a simulated participant (labkit.sim), not measured on a person",
    ),
    Field("scale", "string", "questionnaire scale id (the protocol's)"),
    Field("item", "string", "questionnaire item id (the protocol's)"),
    Field("reverse", "boolean", "the item is reverse-coded"),
    Field(
        "raw",
        "integer",
        "the answer as given",
        "scale points (1 to the scale's points; an instrument's item: its own range, e.g. "
        "0 to 100 for a NASA-TLX subscale)",
        missing="the participant preferred not to answer (where the protocol offers it)",
    ),
    Field(
        "scored",
        "integer",
        "the answer after reverse-coding (points + 1 - raw when reverse); an instrument's "
        "item: its published item score (SUS: raw - 1 for odd items, 5 - raw for even ones)",
        "scale points",
        missing="as raw",
    ),
    Field("instrument", "string", "the standard instrument (questionnaire.instruments)"),
    Field(
        "score",
        "string",
        "the instrument's score (sus; nasa_tlx, the raw TLX, and nasa_tlx_<subscale>; "
        "godspeed_<scale>): see the data dictionary's instrument scores",
    ),
    Field(
        "value",
        "number",
        "the score of the participant's answers about the condition, as published",
        "the score's unit (column unit)",
        decimals=3,
    ),
    Field("unit", "string", "the score's unit"),
    Field("comment", "string", "the participant's free-text comment with a questionnaire"),
    Field("submitted_utc", "datetime", "when the questionnaire was submitted, ISO 8601 UTC"),
    Field("note_id", "integer", "note id in the study database"),
    Field(
        "kind",
        "string",
        "note (an experimenter's note), deviation (from the protocol) or shown (what a "
        "screen showed, e.g. the goal named to the experimenter before a trial)",
    ),
    Field("text", "string", "the note as the experimenter wrote it"),
    Field("created_utc", "datetime", "when the note was written, ISO 8601 UTC"),
    Field("tick", "integer", "control-tick index within the trial, from 0"),
    Field("frame", "integer", "distractor frame index within the trial, from 0"),
    Field(
        "log_time_ns",
        "integer",
        "log time on the session clock (UTC-anchored)",
        "ns since the Unix epoch",
    ),
    Field("t_s", "number", "time since the trial's first control tick", "s", decimals=9),
    Field(
        "a_h_<i>",
        "number",
        "component i of the human command a_h (the task's state space)",
        "m/s (imports: the source's units)",
        missing="the task has fewer dimensions",
    ),
    Field("a_h_norm", "number", "norm of a_h", "as a_h", missing="no joystick sample at the tick"),
    Field(
        "C",
        "number",
        "criticality C(s) of the tick (eq. 5 of Mullen et al. 2021)",
        "m^2",
        missing="no criticality message at the tick",
    ),
    Field("critical", "boolean", "C above the protocol's sigma"),
    Field(
        "belief_<g>",
        "number",
        "belief b(g) in goal g (the protocol's goal order) after the tick's update",
        "probability",
        missing="the task has fewer goals",
    ),
    Field(
        "state_<i>",
        "number",
        "component i of the task state s (position, weighted rotation vector)",
        "m",
        missing="the task has fewer dimensions",
    ),
    Field("prompt_id", "string", "prompt chosen (up_down, left_right, circular)"),
    Field("delivered", "boolean", "the prompt was sent to the wristband"),
    Field("on_target", "boolean", "cursor inside the distractor target this frame"),
    Field("running", "boolean", "distractor game running (not paused)"),
)


def measure_fields(units: Mapping[str, str]) -> dict[str, Field]:
    """One numeric column per measure of ``units`` (measure → unit, the registry's unless a
    protocol names another), defined by :data:`labkit.record.measures.MEASURES` or, for a
    plugin's measure, by the plugin (:func:`labkit.record.measures.describe_measure`)."""
    fields = {}
    for name, unit in units.items():
        measure = describe_measure(name)  # labkit's own, or a plugin's (labkit.measures)
        kind = "integer" if unit == "count" else "number"
        decimals = None if kind == "integer" else measure.decimals
        fields[name] = Field(name, kind, measure.definition, unit, measure.missing, decimals)
    return fields


def field_for(column: str, extra: Mapping[str, Field] | None = None) -> Field:
    """The definition of ``column`` (vector columns by their pattern, e.g. ``belief_3``)."""
    known = {**FIELDS, **(extra or {})}
    if column in known:
        return known[column]
    for placeholder in ("<i>", "<g>"):
        pattern = re.sub(r"_\d+$", f"_{placeholder}", column)
        if pattern in known:
            template = known[pattern]
            return Field(
                column,
                template.type,
                template.description,
                template.unit,
                template.missing,
                template.decimals,
            )
    return Field(
        column, "any", "a field as the participant gave it (demographics)", missing="not given"
    )


def table_schema(
    columns: Sequence[str],
    extra: Mapping[str, Field] | None = None,
    primary_key: Sequence[str] = (),
) -> TableSchema:
    """The Table Schema of a file with ``columns`` (missing values: the empty cell)."""
    schema: TableSchema = {
        "fields": [field_for(str(c), extra).schema() for c in columns],
        "missingValues": [""],
    }
    if primary_key:
        schema["primaryKey"] = list(primary_key)
    return schema


def markdown_dictionary(
    files: Mapping[str, Sequence[str]],
    *,
    measures: Mapping[str, Field],
    title: str,
    preamble: Sequence[str] = (),
    notes: Mapping[str, str] | None = None,
    column_fields: Mapping[str, Field] | None = None,
    instruments: Sequence[Instrument] = (),
) -> str:
    """The dictionary as Markdown: the files, then every column once (with the files that hold
    it), then every measure, then every score of ``instruments`` (name, unit, range,
    reliability, citation). ``column_fields`` defines columns beyond :data:`FIELDS` (the
    protocol's demographics)."""
    lines = [
        f"# {title}",
        "",
        *preamble,
        "",
        "The same definitions, machine-readable, are the Table Schemas in "
        "`datapackage.json` (a Frictionless Data Package). An empty cell is a missing "
        "value; the last column says what it means.",
        "",
        "## Files",
        "",
        "| file | rows are | note |",
        "|---|---|---|",
    ]
    for name in files:
        lines.append(
            f"| `{name}` | {_ROWS.get(name.split('.')[0].split('_')[0], '')} | "
            f"{(notes or {}).get(name, '')} |"
        )
    lines += [
        "",
        "## Columns",
        "",
        "| column | type | unit | meaning | empty means | files |",
        "|---|---|---|---|---|---|",
    ]
    seen: dict[str, list[str]] = {}
    for name, columns in files.items():
        for column in columns:
            if str(column) not in measures:
                seen.setdefault(str(column), []).append(name)
    for column, where in seen.items():
        f = field_for(column, column_fields)
        lines.append(
            f"| `{column}` | {f.type} | {f.unit} | {f.description} | {f.missing} | "
            f"{', '.join(f'`{w}`' for w in where)} |"
        )
    lines += [
        "",
        "## Measures (one column each in the trials files)",
        "",
        "| measure | unit | decimals | definition | empty means |",
        "|---|---|---|---|---|",
    ]
    for measure, f in measures.items():
        decimals = "" if f.decimals is None else str(f.decimals)
        lines.append(f"| `{measure}` | {f.unit} | {decimals} | {f.description} | {f.missing} |")
    if instruments:
        lines += [
            "",
            "## Instrument scores (rows of the instrument_scores files)",
            "",
            "| score | instrument | unit | range | Cronbach's alpha | citation |",
            "|---|---|---|---|---|---|",
        ]
        for instrument in instruments:
            for score in instrument.scores:
                alpha = "reported in the analysis" if score.alpha else f"not reported: {score.note}"
                lines.append(
                    f"| `{score.name}` | {instrument.name} | {score.unit} | "
                    f"{score.low:g} to {score.high:g} | {alpha} | {instrument.citation} |"
                )
    lines.append("")
    return "\n".join(lines)


_ROWS = {
    "trials": "one per trial attempt",
    "questionnaire": "one per answered item",
    "instrument": "one per answered instrument item (answers) or per score (scores), per "
    "participant and condition",
    "comments": "one per questionnaire comment",
    "notes": "one per note, deviation or record of what was shown",
    "demographics": "one per participant",
    "ticks": "one per control tick",
    "prompts": "one per prompt decision",
    "frames": "one per distractor frame",
}

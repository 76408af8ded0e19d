"""Checking a protocol file: YAML with line numbers, the JSON Schema, then the semantic rules.

A protocol is checked in three passes, each of which reports *located* problems (file, line,
key path, what was expected, what was found) instead of raising on the first one:

1. **YAML.** The file is composed with PyYAML's safe loader, which keeps each node's position,
   so every later problem points at a line. Empty files, YAML syntax errors, a top level that is
   not a mapping and duplicate keys (which PyYAML would silently resolve to the last one) are
   reported here.
2. **Schema.** The document is checked against ``protocol.schema.json`` (JSON Schema draft
   2020-12; the file is ``data_schema/protocol.schema.json``): unknown keys, missing sections,
   wrong types and out-of-range numbers.
3. **Semantics.** Rules a schema cannot express: a prior has one entry per goal and sums to 1,
   ids are unique, references (true goal, prompt ids, condition ids) resolve, every condition's
   feedback channel is installed (a ``labkit.channels`` plugin; :mod:`labkit.plugins`; the
   message names the package to install, from ``feedback.plugin_packages`` when given),
   vectors have one entry per state component, the stated evidence rate equals β × control
   rate, and so on; a ``design`` section's factors are checked by
   :func:`labkit.protocol.design.design_problems` (the limits on factors, two levels setting
   one key), and each level's tasks resolve. This pass runs only on a document that passed the
   schema, so it can rely on the types.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from labkit import bundled, plugins
from labkit.errors import ProtocolError
from labkit.protocol.design import design_problems, raw_conditions
from labkit.protocol.instrument import instrument_items, load_instrument
from labkit.protocol.sim_domains import spread_problem
from labkit.protocol.tasks import state_point
from labkit.protocol.workspace import Workspace

__all__ = [
    "KNOWN_PROMPTS",
    "ORIENTATION_COMPONENTS",
    "POSITION_COMPONENTS",
    "ProtocolProblem",
    "ProtocolValidationError",
    "check_protocol_text",
    "hypothesis_conditions",
    "protocol_schema",
    "read_protocol_text",
]

#: State components a task may use, in the order a pose provides them.
POSITION_COMPONENTS = ("x", "y", "z")
ORIENTATION_COMPONENTS = ("rx", "ry", "rz")

#: Prompt ids the wristband knows, each with the orientation need of its response pair.
KNOWN_PROMPTS = {"up_down": False, "left_right": False, "circular": True}

# Relative tolerance of "sums to 1" and of "evidence rate = beta x rate".
_SUM_TOLERANCE = 1e-6


@dataclass(frozen=True, slots=True)
class ProtocolProblem:
    """One located problem in a protocol file.

    Attributes
    ----------
    file : str
        The file's path as given.
    line : int
        1-based line of the offending node (0 when the whole file is at fault).
    key_path : str
        Where in the document, e.g. ``tasks[2].prior`` (empty for the whole file).
    expected : str
        What a valid protocol has there.
    found : str
        What the file has there.
    message : str
        One sentence saying what is wrong and how to fix it.
    """

    file: str
    line: int
    key_path: str
    expected: str
    found: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        path = f" {self.key_path}:" if self.key_path else ""
        return f"{where}:{path} {self.message} (expected {self.expected}; found {self.found})"


class ProtocolValidationError(ProtocolError):
    """A protocol file did not validate; :attr:`problems` lists every located problem."""

    def __init__(self, problems: list[ProtocolProblem]) -> None:
        self.problems = list(problems)
        shown = "\n".join(f"  {p}" for p in self.problems)
        super().__init__(f"the protocol has {len(self.problems)} problem(s):\n{shown}")


@cache
def protocol_schema() -> dict[str, Any]:
    """The protocol's JSON Schema (``data_schema/protocol.schema.json``), parsed."""
    text = bundled.schema_file("protocol.schema").read_text("utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


# --------------------------------------------------------------------------- YAML with marks
Path_ = tuple[str | int, ...]


def _format_path(path: Path_) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _describe(value: Any) -> str:
    """A short description of a found value: its YAML type and, if small, its value."""
    kind = {
        bool: "boolean",
        int: "integer",
        float: "number",
        str: "string",
        list: "list",
        dict: "mapping",
        type(None): "null",
    }.get(type(value), type(value).__name__)
    if isinstance(value, list | dict):
        return f"a {kind} of {len(value)} entries"
    text = repr(value)
    return f"{kind} {text if len(text) <= 40 else text[:37] + '...'}"


class _Marked:
    """The document as Python values plus the line of every key path."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.lines: dict[Path_, int] = {}
        self.problems: list[ProtocolProblem] = []
        self.built = 0

    def line(self, path: Path_) -> int:
        """Line of ``path``, or of its nearest ancestor that exists in the file."""
        while path not in self.lines and path:
            path = path[:-1]
        return self.lines.get(path, 0)

    def problem(self, path: Path_, expected: str, found: str, message: str) -> None:
        self.problems.append(
            ProtocolProblem(
                self.file, self.line(path), _format_path(path), expected, found, message
            )
        )

    def build(self, loader: _BoundedLoader, node: yaml.Node, path: Path_) -> Any:
        self.built += 1
        if self.built > MAX_YAML_NODES:  # aliases expand: count what is built, not read
            raise _YamlBoundError(
                f"more than {MAX_YAML_NODES} values once its aliases are expanded",
                node.start_mark.line + 1,
            )
        self.lines[path] = node.start_mark.line + 1
        if isinstance(node, yaml.MappingNode):
            out: dict[Any, Any] = {}
            for key_node, value_node in node.value:
                key = loader.construct_object(key_node, deep=True)
                if not isinstance(key, str):
                    self.lines[(*path, str(key))] = key_node.start_mark.line + 1
                    self.problem(
                        (*path, str(key)),
                        "a string key",
                        _describe(key),
                        "mapping keys must be strings",
                    )
                    continue
                if key in out:
                    self.lines[(*path, key)] = key_node.start_mark.line + 1
                    self.problem(
                        (*path, key),
                        "each key once",
                        f"{key!r} again",
                        f"duplicate key {key!r}; remove one of them",
                    )
                    continue
                out[key] = self.build(loader, value_node, (*path, key))
                # A key's own line is more useful than its value's (a nested mapping starts
                # on the next line).
                self.lines[(*path, key)] = key_node.start_mark.line + 1
            return out
        if isinstance(node, yaml.SequenceNode):
            return [self.build(loader, item, (*path, i)) for i, item in enumerate(node.value)]
        value = loader.construct_object(node, deep=True)
        if isinstance(value, float) and not math.isfinite(value):
            # JSON Schema's range checks are all false for NaN, so catch it here.
            self.problem(
                path,
                "a finite number",
                _describe(value),
                "numbers must be finite (no .nan or .inf)",
            )
        return value


#: Bounds on a protocol file, checked before any object is built (a protocol is a few kB).
MAX_PROTOCOL_BYTES = 1 << 20
MAX_YAML_DEPTH = 32
MAX_YAML_ALIASES = 100
MAX_YAML_NODES = 200_000


class _YamlBoundError(yaml.YAMLError):
    def __init__(self, what: str, line: int) -> None:
        super().__init__(what)
        self.what, self.line = what, line


try:
    # libyaml's reader, scanner and parser, in C: composing a bundled protocol from its events
    # took 4 ms where PyYAML's own took 31 ms, and every labkit command reads a protocol.
    from yaml.cyaml import CParser as _YamlEvents
except ImportError:  # a PyYAML built without libyaml: the same events, from Python

    class _YamlEvents(yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser):  # type: ignore[no-redef]
        def __init__(self, stream: str) -> None:
            yaml.reader.Reader.__init__(self, stream)
            yaml.scanner.Scanner.__init__(self)
            yaml.parser.Parser.__init__(self)


class _BoundedLoader(
    yaml.composer.Composer, _YamlEvents, yaml.constructor.SafeConstructor, yaml.resolver.Resolver
):
    """PyYAML's safe loader that refuses deep nesting and many aliases while composing.

    Composing is recursive in PyYAML (50,000 nested ``[`` would exhaust Python's stack) and an
    alias is a pointer, so a few hundred bytes can describe billions of nodes (the "billion
    laughs"); both are refused here, as the nodes are read, before anything is built. The nodes
    are composed by PyYAML's Python composer (first in the bases, so libyaml's own recursive
    composer is never used) from the events of :data:`_YamlEvents`.
    """

    def __init__(self, stream: str) -> None:
        _YamlEvents.__init__(self, stream)
        yaml.constructor.SafeConstructor.__init__(self)
        yaml.resolver.Resolver.__init__(self)
        yaml.composer.Composer.__init__(self)
        self._depth = 0
        self._aliases = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > MAX_YAML_ALIASES:
                raise _YamlBoundError(
                    f"more than {MAX_YAML_ALIASES} aliases (*name)",
                    self.peek_event().start_mark.line + 1,
                )
        self._depth += 1
        if self._depth > MAX_YAML_DEPTH:
            raise _YamlBoundError(_TOO_DEEP, self.peek_event().start_mark.line + 1)
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


_TOO_DEEP = f"nesting deeper than {MAX_YAML_DEPTH} levels"


def _refused(file: str, what: str, line: int) -> ProtocolProblem:
    """The problem of a file refused by a bound of :class:`_BoundedLoader` or libyaml."""
    return ProtocolProblem(
        file,
        line,
        "",
        "a plain protocol file",
        what,
        "the file is refused before it is read: a protocol needs no deep "
        "nesting and few aliases (is it the file you meant?)",
    )


def _parse(text: str, file: str) -> tuple[Any, _Marked]:
    marked = _Marked(file)
    if len(text) > MAX_PROTOCOL_BYTES:
        marked.problem(
            (),
            f"a protocol file of at most {MAX_PROTOCOL_BYTES} characters",
            f"{len(text)} characters",
            "the file is far too large to be a protocol",
        )
        return None, marked
    if not text.strip():
        marked.problem(
            (),
            "a YAML mapping of protocol sections",
            "an empty file",
            "the file is empty; start from protocols/demo-quick.yaml",
        )
        return None, marked
    try:
        loader = _BoundedLoader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                marked.problem(
                    (),
                    "a YAML mapping of protocol sections",
                    "a document with no content",
                    "the file holds no YAML content (only comments or '---')",
                )
                return None, marked
            data = marked.build(loader, node, ())
        finally:
            loader.dispose()
    except _YamlBoundError as error:
        marked.problems.append(_refused(file, error.what, error.line))
        return None, marked
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 0
        reason = getattr(error, "problem", None) or str(error).splitlines()[0]
        if "maximum nesting depth" in reason:
            # libyaml's own bound (1,000 levels), met when its scanner reads far ahead of
            # the composer: the same refusal as the composer's.
            marked.problems.append(_refused(file, _TOO_DEEP, line))
        else:
            marked.problems.append(
                ProtocolProblem(
                    file,
                    line,
                    "",
                    "valid YAML",
                    f"a YAML syntax error: {reason}",
                    "the file is not valid YAML; fix the syntax at this line",
                )
            )
        return None, marked
    if not isinstance(data, dict):
        marked.problem(
            (),
            "a YAML mapping of protocol sections",
            _describe(data),
            "the top level of a protocol must be a mapping (key: value lines)",
        )
        return None, marked
    return data, marked


# --------------------------------------------------------------------------- schema pass
_JSON_TYPES = {
    "object": "a mapping",
    "array": "a list",
    "string": "a string",
    "integer": "an integer",
    "number": "a number",
    "boolean": "true or false",
    "null": "null",
}


def _schema_problems(data: dict[str, Any], marked: _Marked) -> None:
    import jsonschema

    validator = jsonschema.Draft202012Validator(protocol_schema())
    errors = sorted(
        validator.iter_errors(data),
        key=lambda e: (marked.line(tuple(e.path)), list(map(str, e.path))),
    )
    required_seen: set[tuple[Any, ...]] = set()
    for error in errors:
        if error.validator == "required":
            # jsonschema raises one 'required' error per missing key, each carrying the
            # whole list; report the missing keys of a mapping once.
            where = tuple(error.absolute_path)
            if where in required_seen:
                continue
            required_seen.add(where)
        _report_schema_error(error, marked)


def _report_schema_error(error: Any, marked: _Marked) -> None:
    path: Path_ = tuple(error.absolute_path)
    value = error.instance
    kind = error.validator
    spec = error.validator_value
    if kind == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        for key in sorted(set(value) - set(allowed)):
            marked.problem(
                (*path, key),
                "one of: " + ", ".join(allowed),
                repr(key),
                f"unknown key {key!r}; remove it or fix its spelling",
            )
    elif kind == "required":
        missing = [k for k in spec if k not in value]
        for key in missing:
            marked.problem(path, f"a key {key!r}", "no such key", f"missing required key {key!r}")
    elif kind == "type":
        types = spec if isinstance(spec, list) else [spec]
        expected = " or ".join(_JSON_TYPES.get(str(t), str(t)) for t in types)
        marked.problem(path, expected, _describe(value), f"wrong type: use {expected}")
    elif kind in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        relation = {
            "minimum": ">=",
            "maximum": "<=",
            "exclusiveMinimum": ">",
            "exclusiveMaximum": "<",
        }[kind]
        marked.problem(path, f"a number {relation} {spec}", _describe(value), "number out of range")
    elif kind in ("minItems", "maxItems"):
        relation = "at least" if kind == "minItems" else "at most"
        marked.problem(
            path,
            f"{relation} {spec} entries",
            f"{len(value)} entries",
            f"the list needs {relation} {spec} entries",
        )
    elif kind == "enum":
        marked.problem(
            path, "one of: " + ", ".join(map(str, spec)), _describe(value), "not an allowed value"
        )
    elif kind == "const":
        marked.problem(path, repr(spec), _describe(value), "the value is fixed")
    elif kind == "pattern":
        marked.problem(
            path,
            f"a string matching {spec}",
            _describe(value),
            "ids are lower-case letters, digits and underscores"
            + (" (a crossed condition's joins its level ids with '-')" if "-" in str(spec) else ""),
        )
    elif kind == "minLength":
        marked.problem(path, "a non-empty string", _describe(value), "the string is empty")
    elif kind == "uniqueItems":
        marked.problem(path, "no repeated entries", _describe(value), "the list repeats an entry")
    elif kind in ("oneOf", "anyOf"):
        marked.problem(
            path,
            error.schema.get("description", "one of the allowed forms"),
            _describe(value),
            "does not match any allowed form",
        )
    else:  # Any other keyword: jsonschema's own message is specific enough.
        marked.problem(path, f"to satisfy '{kind}'", _describe(value), error.message)


# --------------------------------------------------------------------------- semantic pass
def _unique_ids(items: list[dict[str, Any]], path: Path_, what: str, marked: _Marked) -> None:
    seen: dict[str, int] = {}
    for i, item in enumerate(items):
        ident = item["id"]
        if ident in seen:
            marked.problem(
                (*path, i, "id"),
                f"unique {what} ids",
                f"{ident!r} again (first at {_format_path((*path, seen[ident]))})",
                f"duplicate {what} id {ident!r}; give each {what} its own id",
            )
        else:
            seen[ident] = i


def _check_vector(value: list[float], size: int, path: Path_, what: str, marked: _Marked) -> bool:
    if len(value) != size:
        marked.problem(
            path,
            f"{size} numbers ({what})",
            f"{len(value)} numbers",
            f"wrong vector length: give one number per {what}",
        )
        return False
    return True


def _check_distribution(
    values: list[float], goals: int, path: Path_, task_id: str, name: str, marked: _Marked
) -> None:
    """A belief over a task's goals (its ``prior``, a scripted belief): one probability per
    goal, summing to 1."""
    if len(values) != goals:
        marked.problem(
            path,
            f"{goals} entries (one per goal)",
            f"{len(values)} entries",
            f"tasks.{task_id}.goals has {goals} entries but {name} has "
            f"{len(values)}; give one probability per goal",
        )
    total = math.fsum(values)
    if not math.isclose(total, 1.0, rel_tol=0, abs_tol=_SUM_TOLERANCE):
        marked.problem(
            path,
            "entries summing to 1",
            f"a sum of {total:.6g}",
            f"the {name} must be a probability distribution",
        )


def _check_task(task: dict[str, Any], path: Path_, prompt_ids: set[str], marked: _Marked) -> None:
    state: list[str] = task["state"]
    dim = len(state)
    if len(set(state)) != dim:
        marked.problem(
            (*path, "state"), "each component once", repr(state), "a state component is repeated"
        )
    if not set(state) & set(POSITION_COMPONENTS):
        marked.problem(
            (*path, "state"),
            "at least one of x, y, z",
            repr(state),
            "a task's state needs a position component",
        )
    has_orientation = bool(set(state) & set(ORIENTATION_COMPONENTS))
    if has_orientation and "orientation_weight" not in task:
        marked.problem(
            path,
            "a key 'orientation_weight' (metres per radian)",
            "no such key",
            "the task's state includes orientation, so it needs orientation_weight",
        )
    goals: list[dict[str, Any]] = task["goals"]
    _unique_ids(goals, (*path, "goals"), "goal", marked)
    for j, goal in enumerate(goals):
        gpath = (*path, "goals", j)
        if "path" in goal:
            if has_orientation:
                marked.problem(
                    (*gpath, "path"),
                    "a static pose (position, rpy)",
                    "a moving goal in a task with orientation",
                    "moving goals are supported only for position-only states",
                )
            for k, point in enumerate(goal["path"]):
                _check_vector(point, dim, (*gpath, "path", k), "state component", marked)
        elif has_orientation and "rpy" not in goal:
            marked.problem(
                gpath,
                "a key 'rpy'",
                "no such key",
                "the task's state includes orientation, so each goal needs rpy",
            )
    moving = ["path" in goal for goal in goals]
    if any(moving) and not all(moving):
        marked.problem(
            (*path, "goals"),
            "all goals static or all moving",
            "a mixture",
            "mix of static and moving goals; use one kind per task",
        )
    if any(moving) and "lookahead_m" not in task:
        marked.problem(
            path,
            "a key 'lookahead_m'",
            "no such key",
            "moving goals need lookahead_m (metres along each path)",
        )
    if has_orientation and "rpy" not in task["start"]:
        marked.problem(
            (*path, "start"),
            "a key 'rpy'",
            "no such key",
            "the task's state includes orientation, so the start needs rpy",
        )
    goal_ids = [goal["id"] for goal in goals]
    if task["true_goal"] not in goal_ids:
        marked.problem(
            (*path, "true_goal"),
            "one of: " + ", ".join(goal_ids),
            repr(task["true_goal"]),
            "true_goal names no goal of this task",
        )
    prior = task.get("prior", "uniform")
    if isinstance(prior, list):
        _check_distribution(prior, len(goals), (*path, "prior"), task["id"], "prior", marked)
    toward = (task.get("forgetting") or {}).get("toward")
    if toward is not None and toward not in goal_ids:
        marked.problem(
            (*path, "forgetting", "toward"),
            "one of: " + ", ".join(goal_ids),
            repr(toward),
            "forgetting.toward names no goal of this task",
        )
    scripted = task.get("scripted_belief")
    if scripted:
        _check_distribution(
            scripted["belief"],
            len(goals),
            (*path, "scripted_belief", "belief"),
            task["id"],
            "scripted_belief.belief",
            marked,
        )
        if scripted["at_s"] >= task["end"]["time_limit_s"]:
            marked.problem(
                (*path, "scripted_belief", "at_s"),
                f"a time < the time limit {task['end']['time_limit_s']} s",
                _describe(scripted["at_s"]),
                "the scripted belief would never be set",
            )
    delay = task.get("start_delay_s")
    if delay:
        if delay["min"] > delay["max"]:
            marked.problem(
                (*path, "start_delay_s", "max"),
                f"a time >= min ({delay['min']} s)",
                _describe(delay["max"]),
                "the start delay's range is empty: swap min and max",
            )
        elif delay["max"] >= task["end"]["time_limit_s"]:
            marked.problem(
                (*path, "start_delay_s", "max"),
                f"a time < the time limit {task['end']['time_limit_s']} s",
                _describe(delay["max"]),
                "the robot would be held for the whole trial",
            )
    for pid, prompt in task.get("prompts", {}).items():
        ppath = (*path, "prompts", pid)
        if pid not in prompt_ids:
            marked.problem(
                ppath,
                "a prompt id declared under 'prompts': " + ", ".join(sorted(prompt_ids)),
                repr(pid),
                "unknown prompt id",
            )
            continue
        if KNOWN_PROMPTS.get(pid) and not has_orientation:
            marked.problem(
                ppath,
                "a task whose state includes orientation",
                f"state {state!r}",
                f"prompt {pid!r} answers with rotations; drop it from this task",
            )
        responses = prompt["responses"]
        ok = all(
            _check_vector(r, dim, (*ppath, "responses", k), "state component", marked)
            for k, r in enumerate(responses)
        )
        if ok and all(v == 0 for r in responses for v in r):
            marked.problem(
                (*ppath, "responses"),
                "non-zero response vectors",
                "zeros",
                "a prompt's responses must be actions (state units per second)",
            )
    forgetting = task.get("forgetting")
    if forgetting and forgetting.get("at_s", 0) >= task["end"]["time_limit_s"]:
        marked.problem(
            (*path, "forgetting", "at_s"),
            f"a time < the time limit {task['end']['time_limit_s']} s",
            _describe(forgetting["at_s"]),
            "the reset would never happen",
        )


def hypothesis_conditions(expect: str) -> tuple[str, str, str]:
    """``(lower, "<", higher)`` of a hypothesis's ``expect`` (``"A < B"`` or ``"A > B"``).

    >>> hypothesis_conditions("gui > ar_haptic")
    ('ar_haptic', '<', 'gui')
    """
    a, relation, b = expect.split()
    return (a, "<", b) if relation == "<" else (b, "<", a)


#: A plan measure that is not a ``labkit.measures`` entry point: the older name of the
#: distractor score (read as ``distractor_play_fraction``, see ``analysis.measures``).
_LEGACY_MEASURES = ("distractor_score",)


def _check_instruments(
    questionnaire: Mapping[str, Any], own_ids: set[str], marked: _Marked, require_plugins: bool
) -> None:
    """Every named instrument is installed, and none of its ids is one of the protocol's own
    scales or items (installed instruments are loaded to check this)."""
    names: list[str] = questionnaire.get("instruments", [])
    if not names and not questionnaire["scales"]:
        marked.problem(
            ("questionnaire", "scales"),
            "at least one scale, or an instrument under questionnaire.instruments",
            "no scale and no instrument",
            "the questionnaire asks nothing",
        )
    packages: Mapping[str, str] = questionnaire.get("plugin_packages", {})
    installed = plugins.names("instruments")
    for i, name in enumerate(names):
        path: Path_ = ("questionnaire", "instruments", i)
        if name not in installed:
            if require_plugins:
                marked.problem(
                    path,
                    "an installed questionnaire instrument: " + ", ".join(installed),
                    repr(name),
                    f"no installed package provides the instrument {name!r}; "
                    + plugins.install_hint("instruments", name, packages.get(name)),
                )
            continue
        try:
            instrument = load_instrument(name)
        except plugins.PluginError as error:
            marked.problem(path, "an instrument that loads", repr(name), str(error))
            continue
        ids = {s.id for s in instrument.scales} | {i.id for i in instrument_items(instrument)}
        clash = sorted(ids & own_ids)
        if clash:
            marked.problem(
                path,
                f"scale and item ids other than the instrument's ({', '.join(clash)})",
                repr(name),
                f"the protocol's own scales or items reuse ids of the instrument {name!r}; "
                "rename them",
            )
        own_ids |= ids


def _check_measures(analysis: Mapping[str, Any], marked: _Marked, require_plugins: bool) -> None:
    """Every plan measure is labkit's own or an installed ``labkit.measures`` plugin's."""
    if not require_plugins:
        return
    installed = plugins.names("measures")
    packages: Mapping[str, str] = analysis.get("plugin_packages", {})
    for i, name in enumerate(analysis["measures"]):
        if name not in installed and name not in _LEGACY_MEASURES:
            marked.problem(
                ("analysis", "measures", i),
                "a measure of labkit's or of an installed plugin: " + ", ".join(installed),
                repr(name),
                f"no installed package provides the measure {name!r}; "
                + plugins.install_hint("measures", name, packages.get(name)),
            )


def _condition_settings(data: dict[str, Any]) -> list[tuple[Path_, dict[str, Any]]]:
    """Every place that sets a condition's channels and overrides: each flat condition, or each
    level of each within factor, with its key path."""
    if "design" in data:
        return [
            (("design", "within", i, "levels", j), level)
            for i, factor in enumerate(data["design"]["within"])
            for j, level in enumerate(factor["levels"])
        ]
    return [(("conditions", i), c) for i, c in enumerate(data.get("conditions", []))]


def _condition_problems(data: dict[str, Any], marked: _Marked, require_plugins: bool) -> None:
    """The design's own rules, then each condition's (or level's) channels and task subset."""
    design_problems(data, marked.problem)
    if "conditions" in data:
        _unique_ids(data["conditions"], ("conditions",), "condition", marked)
    installed = plugins.names("channels")
    packages: dict[str, str] = data["feedback"].get("plugin_packages", {})
    task_ids = [t["id"] for t in data["tasks"]]
    for path, setting in _condition_settings(data):
        channels = setting.get("channels", [])
        if len(set(channels)) != len(channels):
            marked.problem(
                (*path, "channels"), "each channel once", repr(channels), "a channel is repeated"
            )
        for j, cid in enumerate(channels):
            if require_plugins and cid not in installed:
                marked.problem(
                    (*path, "channels", j),
                    "an installed feedback channel: " + ", ".join(installed),
                    repr(cid),
                    f"no installed package provides the feedback channel {cid!r}; "
                    + plugins.install_hint("channels", cid, packages.get(cid)),
                )
        tasks = setting.get("tasks", [])
        for j, tid in enumerate(tasks):
            if tid not in task_ids:
                marked.problem(
                    (*path, "tasks", j),
                    "one of the protocol's tasks: " + ", ".join(task_ids),
                    repr(tid),
                    "unknown task id; use a task of this protocol's tasks list",
                )
        if len(set(tasks)) != len(tasks):
            marked.problem(
                (*path, "tasks"), "each task once", repr(tasks), "a task is listed twice"
            )


def _semantic_problems(data: dict[str, Any], marked: _Marked, require_plugins: bool) -> None:
    _unique_ids(data["tasks"], ("tasks",), "task", marked)
    _condition_problems(data, marked, require_plugins)
    condition_ids = [c.id for c in raw_conditions(data)]
    prompt_ids = set(data["prompts"])
    for pid in prompt_ids - set(KNOWN_PROMPTS):
        marked.problem(
            ("prompts", pid),
            "one of: " + ", ".join(KNOWN_PROMPTS),
            repr(pid),
            "unknown prompt id; the wristband has no such pattern",
        )
    for i, task in enumerate(data["tasks"]):
        _check_task(task, ("tasks", i), prompt_ids & set(KNOWN_PROMPTS), marked)

    autonomy = data["autonomy"]
    implied = autonomy["beta"] * data["control_rate_hz"]
    stated = autonomy.get("evidence_rate_per_s")
    if stated is not None and not math.isclose(stated, implied, rel_tol=_SUM_TOLERANCE):
        marked.problem(
            ("autonomy", "evidence_rate_per_s"),
            f"beta x control_rate_hz = {implied:g}",
            _describe(stated),
            "the stated evidence rate per second disagrees with beta and the rate",
        )
    laws = (autonomy.get("assistance", "mean_goal"), autonomy.get("criticality", "quadratic"))
    if "rotation_max_speed" in autonomy and laws != ("per_goal", "distance"):
        marked.problem(
            ("autonomy", "rotation_max_speed"),
            "assistance: per_goal and criticality: distance beside it",
            f"assistance: {laws[0]}, criticality: {laws[1]}",
            "the split clip of rotation is a rule of the per-goal law and its distance"
            " criticality; set both, or remove rotation_max_speed",
        )

    _geometry_problems(data, marked)
    familiarisation = data["familiarisation"].get("task")
    task_ids = [t["id"] for t in data["tasks"]]
    if familiarisation is not None and familiarisation not in task_ids:
        marked.problem(
            ("familiarisation", "task"),
            "one of: " + ", ".join(task_ids),
            repr(familiarisation),
            "the familiarisation task is not a task of this protocol",
        )
    joystick = data["joystick"]
    if (
        joystick.get("mode_button") is not None
        and joystick["mode_button"] == joystick["stop_button"]
    ):
        marked.problem(
            ("joystick", "mode_button"),
            "a button other than the stop button",
            _describe(joystick["mode_button"]),
            "the mode and stop buttons are the same button: switching mode would stop the trial",
        )

    pattern = data.get("enrolment", {}).get("id_pattern")
    if pattern is not None:
        try:
            re.compile(pattern)
        except re.error as error:
            marked.problem(
                ("enrolment", "id_pattern"),
                "a regular expression",
                _describe(pattern),
                f"the pattern does not compile: {error}",
            )

    deadline = data.get("timing", {}).get("deadline", {})
    margin, hard = deadline.get("margin_ms", 2.0), deadline.get("hard_limit_ms", 50.0)
    if hard < margin:
        marked.problem(
            ("timing", "deadline", "hard_limit_ms"),
            f"at least margin_ms ({margin:g})",
            _describe(hard),
            "a tick cannot be too late before it is late",
        )

    for name, spec in data.get("enrolment", {}).get("demographics", {}).items():
        kinds = [k for k in ("choices", "integer", "text") if k in spec]
        if len(kinds) != 1:
            marked.problem(
                ("enrolment", "demographics", name),
                "exactly one of choices, integer, text",
                ", ".join(kinds) or "none",
                "say what the field accepts",
            )
        elif kinds == ["integer"] and spec["integer"]["min"] > spec["integer"]["max"]:
            marked.problem(
                ("enrolment", "demographics", name, "integer"),
                "min <= max",
                _describe(spec["integer"]),
                "an empty range",
            )

    counterbalancing = data["counterbalancing"]
    if counterbalancing["scheme"] == "random" and counterbalancing.get("seed") is None:
        marked.problem(
            ("counterbalancing", "seed"),
            "an integer seed for scheme 'random'",
            "no seed",
            "a random order must be seeded to be reproducible",
        )
    order = counterbalancing.get("conditions")
    for k, cid in enumerate(order or []):
        if cid not in condition_ids:
            marked.problem(
                ("counterbalancing", "conditions", k),
                "one of: " + ", ".join(condition_ids),
                repr(cid),
                "unknown condition id",
            )
    if order is not None and len(set(order)) != len(order):
        marked.problem(
            ("counterbalancing", "conditions"),
            "each condition once",
            repr(order),
            "a condition is listed twice",
        )

    questionnaire = data["questionnaire"]
    _unique_ids(questionnaire["scales"], ("questionnaire", "scales"), "scale", marked)
    items = [
        (i, j, item)
        for i, scale in enumerate(questionnaire["scales"])
        for j, item in enumerate(scale["items"])
    ]
    seen: dict[str, str] = {}
    for i, j, item in items:
        where = _format_path(("questionnaire", "scales", i, "items", j))
        if item["id"] in seen:
            marked.problem(
                ("questionnaire", "scales", i, "items", j, "id"),
                "unique item ids",
                f"{item['id']!r} again (first at {seen[item['id']]})",
                "duplicate questionnaire item id",
            )
        seen.setdefault(item["id"], where)

    scale_ids = [scale["id"] for scale in questionnaire["scales"]]
    _check_instruments(questionnaire, set(scale_ids) | set(seen), marked, require_plugins)
    _check_measures(data["analysis"], marked, require_plugins)
    published = data["analysis"].get("published", {}).get("likert", {})
    for scale, by_condition in published.items():
        likert_path: Path_ = ("analysis", "published", "likert", scale)
        if scale not in scale_ids:
            marked.problem(
                likert_path,
                "one of the questionnaire's scales: " + ", ".join(scale_ids),
                repr(scale),
                "a published value for an unknown scale",
            )
        for cid in by_condition:
            if cid not in condition_ids:
                marked.problem(
                    (*likert_path, cid),
                    "one of: " + ", ".join(condition_ids),
                    repr(cid),
                    "a published value for an unknown condition",
                )

    plan_measures = data["analysis"]["measures"]
    for i, hypothesis in enumerate(data["analysis"].get("hypotheses", [])):
        h_path: Path_ = ("analysis", "hypotheses", i)
        measure = hypothesis["measure"]
        scale = measure.removeprefix("scale:")
        if measure not in plan_measures and not (measure != scale and scale in scale_ids):
            marked.problem(
                (*h_path, "measure"),
                "one of the plan's measures ("
                + ", ".join(plan_measures)
                + ") or scale:<id> of a questionnaire scale ("
                + ", ".join(scale_ids)
                + ")",
                repr(measure),
                "a hypothesis on a measure the plan does not analyse",
            )
        low, _, high = hypothesis_conditions(hypothesis["expect"])
        for cid in (low, high):
            if cid not in condition_ids:
                marked.problem(
                    (*h_path, "expect"),
                    "two of the conditions: " + ", ".join(condition_ids),
                    repr(cid),
                    "a hypothesis on an unknown condition",
                )
        if low == high:
            marked.problem(
                (*h_path, "expect"),
                "two different conditions",
                repr(hypothesis["expect"]),
                "a hypothesis compares a condition with itself",
            )

    for name, spec in data["simulated_participant"].items():
        problem = spread_problem(name, spec) if isinstance(spec, Mapping) else None
        if problem is not None:
            marked.problem(
                ("simulated_participant", name, problem.field),
                problem.expected,
                _describe(problem.value),
                "the simulated participant cannot take this value (see the designer guide)",
            )


def _geometry_problems(data: dict[str, Any], marked: _Marked) -> None:
    """Start poses and goals inside the workspace; goals apart from each other and the start."""

    box = Workspace.from_section(data.get("robot"))
    if not all(a < b for a, b in zip(box.min, box.max, strict=True)):
        marked.problem(
            ("robot", "workspace"),
            "min below max on every axis",
            f"min {list(box.min)}, max {list(box.max)}",
            "the workspace box is empty",
        )
        return
    where = f"the workspace {list(box.min)}..{list(box.max)} m"
    for i, task in enumerate(data["tasks"]):
        path: Path_ = ("tasks", i)
        state: list[str] = task["state"]
        weight = float(task.get("orientation_weight", 1.0))

        def inside(position: list[float], at: Path_, what: str) -> bool:
            if len(position) == 3 and box.contains(position):
                return True
            marked.problem(
                at,
                f"a position inside {where}",
                _describe(position),
                f"{what} is outside the robot's workspace; move it or widen robot.workspace",
            )
            return False

        start = task["start"]
        inside(start["position"], (*path, "start", "position"), "the start pose")
        targets: list[tuple[str, np.ndarray]] = []
        for j, goal in enumerate(task["goals"]):
            gpath = (*path, "goals", j)
            if "path" in goal:
                for k, p in enumerate(goal["path"]):
                    full = dict(zip(state, p, strict=False))
                    if all(c in full for c in ("x", "y", "z")):
                        inside(
                            [full["x"], full["y"], full["z"]],
                            (*gpath, "path", k),
                            f"goal {goal['id']!r}'s path point {k}",
                        )
                continue
            if inside(goal["position"], (*gpath, "position"), f"goal {goal['id']!r}"):
                targets.append(
                    (goal["id"], state_point(state, weight, goal["position"], goal.get("rpy")))
                )
        minimum = box.min_goal_separation_m
        s0 = state_point(state, weight, start["position"], start.get("rpy"))
        for j, (gid, g) in enumerate(targets):
            near = float(np.linalg.norm(g - s0))
            if near < minimum:
                marked.problem(
                    (*path, "goals", j),
                    f"at least {minimum} m from the start",
                    f"{near:.3f} m",
                    f"goal {gid!r} is too close to the start pose (robot.min_goal_separation_m)",
                )
            for hid, h in targets[j + 1 :]:
                apart = float(np.linalg.norm(g - h))
                if apart < minimum:
                    marked.problem(
                        (*path, "goals", j),
                        f"at least {minimum} m from every other goal",
                        f"{apart:.3f} m from {hid!r}",
                        f"goals {gid!r} and {hid!r} are too close to tell apart "
                        f"(robot.min_goal_separation_m)",
                    )


def check_protocol_text(
    text: str, file: str, *, require_plugins: bool = True
) -> tuple[dict[str, Any] | None, list[ProtocolProblem]]:
    """Check a protocol's text; return the parsed document (when it parsed) and its problems.

    Parameters
    ----------
    text : str
        The file's content.
    file : str
        The name to put in each problem.
    require_plugins : bool
        Whether a feedback channel that no installed package provides is a problem.

    Returns
    -------
    data : dict or None
        The parsed mapping, or ``None`` when the text is not a YAML mapping.
    problems : list of ProtocolProblem
        Empty when the protocol is valid; otherwise ordered by pass, then by line.

    Examples
    --------
    >>> _, problems = check_protocol_text("id: x\\nid: y\\n", "p.yaml")
    >>> print(problems[0])
    p.yaml:2: id: duplicate key 'id'; remove one of them (expected each key once; found 'id' again)
    """
    data, marked = _parse(text, file)
    if data is None or marked.problems:
        return data, marked.problems
    _schema_problems(data, marked)
    if not marked.problems:
        _semantic_problems(data, marked, require_plugins)
    return data, marked.problems


def read_protocol_text(path: Path) -> str:
    """The file's text, or a :class:`ProtocolValidationError` saying why it cannot be read."""
    try:
        return path.read_bytes().decode("utf-8")
    except OSError as error:
        raise ProtocolValidationError(
            [
                ProtocolProblem(
                    str(path),
                    0,
                    "",
                    "a readable file",
                    error.strerror or str(error),
                    "cannot read the protocol file",
                )
            ]
        ) from None
    except UnicodeDecodeError as error:
        raise ProtocolValidationError(
            [
                ProtocolProblem(
                    str(path),
                    0,
                    "",
                    "UTF-8 text",
                    f"undecodable byte at offset {error.start}",
                    "the file is not UTF-8 text (is it a YAML file?)",
                )
            ]
        ) from None

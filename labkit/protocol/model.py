"""The study protocol: a YAML file, validated, loaded into frozen dataclasses.

:func:`load_protocol` reads a protocol file, checks it (see :mod:`labkit.protocol.schema`)
and returns a :class:`Protocol`, or raises :class:`ProtocolValidationError` listing every located
problem. :func:`validate_protocol` returns the problems instead.

The shipped protocols (``mullen2021``, ``demo-quick``, ``mullen2021-original``) are the files of
``protocols/`` at the repository's top, and the protocol's JSON Schema is
``data_schema/protocol.schema.json``; :mod:`labkit.bundled` finds them in a checkout and in an
installed wheel alike, so ``labkit demo`` works after a non-editable install.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, TypedDict, TypeVar

import numpy as np

from labkit import bundled
from labkit.errors import ProtocolError
from labkit.protocol.demographics import DEFAULT_DEMOGRAPHICS, DemographicField
from labkit.protocol.design import FLAT_FACTOR, raw_conditions
from labkit.protocol.participant_id import DEFAULT_ID_PATTERN
from labkit.protocol.questionnaire import Item, Questionnaire, Scale
from labkit.protocol.schema import (
    ProtocolProblem,
    ProtocolValidationError,
    check_protocol_text,
    hypothesis_conditions,
    read_protocol_text,
)
from labkit.protocol.tasks import (
    Forgetting,
    Goal,
    Instruction,
    Obstacle,
    Prompt,
    ScriptedBelief,
    ScriptedCertainty,
    StartDelay,
    Task,
    state_point,
)
from labkit.protocol.workspace import Workspace

__all__ = [
    "DEFAULT_DEMOGRAPHICS",
    "AnalysisPlan",
    "AutonomyParams",
    "AxisMap",
    "Condition",
    "Counterbalancing",
    "DemographicField",
    "DistractorSettings",
    "Enrolment",
    "Factor",
    "FeedbackSettings",
    "Hypothesis",
    "JoystickConfig",
    "Level",
    "Protocol",
    "ProtocolError",
    "ProtocolProblem",
    "ProtocolValidationError",
    "SharedAutonomyKwargs",
    "SpreadParam",
    "Timing",
    "bundled_protocol",
    "bundled_protocol_names",
    "load_protocol",
    "parse_protocol",
    "protocols_dir",
    "validate_protocol",
]

_T = TypeVar("_T")


_EMPTY: Mapping[str, Any] = MappingProxyType({})


@dataclass(frozen=True, slots=True)
class Level:
    """One level of a factor: an id, a name and what it sets in the conditions it is part of.

    ``autonomy`` overrides the protocol's autonomy parameters, ``tasks`` (task ids, in the
    order run) replaces the protocol's task list, ``distractor`` overrides the distractor
    settings (``{"enabled": False}`` runs without the game). A flat protocol's condition is a
    level of its one factor, ``condition``.
    """

    id: str
    name: str
    channels: tuple[str, ...] = ()
    autonomy: Mapping[str, float] = field(default_factory=lambda: _EMPTY)
    tasks: tuple[str, ...] | None = None
    distractor: Mapping[str, object] = field(default_factory=lambda: _EMPTY)


@dataclass(frozen=True, slots=True)
class Factor:
    """A factor of the design: ``kind`` is ``within`` (crossed into the conditions) or
    ``between`` (one level per participant, allocated by ``allocation``)."""

    id: str
    name: str
    kind: str
    levels: tuple[Level, ...]
    allocation: str | None = None

    @property
    def level_ids(self) -> tuple[str, ...]:
        """The levels' ids, in protocol order."""
        return tuple(level.id for level in self.levels)


@dataclass(frozen=True, slots=True)
class Condition:
    """A condition: an id, a display name, the channels it enables and what it overrides.

    A crossed condition's id is its levels' ids joined by ``-``; ``level_items`` holds its
    level of each within factor (:attr:`levels`). ``autonomy_overrides``, ``task_ids`` and
    ``distractor_overrides`` are its levels' (or the flat condition's own) overrides, applied
    by :meth:`Protocol.autonomy_for`, :meth:`Protocol.tasks_for` and
    :meth:`Protocol.distractor_for`.
    """

    id: str
    name: str
    channels: tuple[str, ...]
    description: str = ""
    level_items: tuple[tuple[str, str], ...] = ()
    autonomy_overrides: tuple[tuple[str, float], ...] = ()
    task_ids: tuple[str, ...] | None = None
    distractor_overrides: tuple[tuple[str, float | bool], ...] = ()

    def has(self, channel: str) -> bool:
        """Whether the condition enables ``channel`` (``gui``, ``ar`` or ``haptic``)."""
        return channel in self.channels

    @property
    def levels(self) -> Mapping[str, str]:
        """Within factor id → this condition's level id (flat: ``{"condition": id}``)."""
        return MappingProxyType(dict(self.level_items) or {FLAT_FACTOR: self.id})


class SharedAutonomyKwargs(TypedDict):
    """:meth:`AutonomyParams.shared_autonomy_kwargs`: ``SharedAutonomy``'s keyword arguments."""

    alpha: float
    beta: float
    horizon: float
    max_speed: float
    deadband: float
    sigma: float
    refractory_s: float
    assistance: str
    criticality: str
    prompt_once: bool
    rotation_max_speed: float | None
    prompt_beta: float | None
    belief_normaliser: str


@dataclass(frozen=True, slots=True)
class AutonomyParams:
    """The shared-autonomy parameters (ARCHITECTURE.md, paper §IV).

    Attributes
    ----------
    alpha : float
        Blending weight of the assistance, eq. (1).
    beta : float
        Rationality per belief update (per control tick), eq. (3).
    horizon_s : float
        Δ of the transition model, seconds.
    max_speed : float
        Speed bound of all actions, m/s.
    input_deadband : float
        ‖a_h‖ (m/s) at or below which the belief is not updated.
    sigma : float
        Criticality threshold, m².
    refractory_s : float
        Minimum seconds between two prompts.
    control_rate_hz : float
        The protocol's control rate, for :attr:`evidence_rate_per_s`.
    assistance : str
        The robot's assistance law: ``"mean_goal"`` (eq. 2, the default) or ``"per_goal"``
        (each goal's clipped action averaged, as the original study's code did; see
        :func:`labkit.autonomy.assistive_action`).
    criticality : str
        :math:`C(s)`: ``"quadratic"`` (eq. 5, m², the default) or ``"distance"`` (the original
        study's code's loss in distance to go, m; see :class:`labkit.autonomy.SharedAutonomy`).
    prompt_once : bool
        Each prompt at most once a trial (the original code's trigger flags); default False.
    rotation_max_speed : float or None
        With ``per_goal`` and ``distance``: each goal's action clips its rotation at this speed
        (the state's rotation units per second, rad/s at ``orientation_weight`` 1) apart from
        its translation at ``max_speed``, as the original study's Placing code did; None
        (default): one clip of the whole action.
    prompt_beta : float or None
        The prompts' response model's rationality (their information gain), set by
        :meth:`for_task` from a task's ``prompt_beta``; None (default): ``beta``.
    belief_normaliser : str
        What the belief update measures the input against: ``"optimal_action"`` (eqs. 3-4,
        the default) or ``"no_action"`` (the original study's code); see
        :class:`labkit.autonomy.SharedAutonomy`.
    """

    alpha: float
    beta: float
    horizon_s: float
    max_speed: float
    input_deadband: float
    sigma: float
    refractory_s: float
    control_rate_hz: float
    assistance: str = "mean_goal"
    criticality: str = "quadratic"
    prompt_once: bool = False
    rotation_max_speed: float | None = None
    prompt_beta: float | None = None
    belief_normaliser: str = "optimal_action"

    @property
    def evidence_rate_per_s(self) -> float:
        """β × control rate: how much evidence one second of input contributes."""
        return self.beta * self.control_rate_hz

    def for_task(self, task: Task) -> AutonomyParams:
        """These parameters with task ``task``'s own ``sigma``, ``beta`` and ``prompt_beta``
        where it gives them."""
        sigma = self.sigma if task.sigma is None else task.sigma
        beta = self.beta if task.beta is None else task.beta
        prompt_beta = task.prompt_beta
        if (sigma, beta, prompt_beta) == (self.sigma, self.beta, self.prompt_beta):
            return self
        return dataclasses.replace(self, sigma=sigma, beta=beta, prompt_beta=prompt_beta)

    def shared_autonomy_kwargs(self) -> SharedAutonomyKwargs:
        """Keyword arguments of ``labkit.autonomy.SharedAutonomy`` (besides goals/prompts)."""
        return {
            "alpha": self.alpha,
            "beta": self.beta,
            "horizon": self.horizon_s,
            "max_speed": self.max_speed,
            "deadband": self.input_deadband,
            "sigma": self.sigma,
            "refractory_s": self.refractory_s,
            "assistance": self.assistance,
            "criticality": self.criticality,
            "prompt_once": self.prompt_once,
            "rotation_max_speed": self.rotation_max_speed,
            "prompt_beta": self.prompt_beta,
            "belief_normaliser": self.belief_normaliser,
        }


@dataclass(frozen=True, slots=True)
class AxisMap:
    """One joystick axis driving one state component: ``sign × scale × axis value``."""

    axis: int
    component: str
    sign: int = 1
    scale: float = 1.0


@dataclass(frozen=True, slots=True)
class JoystickConfig:
    """Joystick axes → state components in translation and rotation mode, and the buttons."""

    axis_deadband: float
    translation: tuple[AxisMap, ...]
    rotation: tuple[AxisMap, ...]
    mode_button: int | None
    stop_button: int


@dataclass(frozen=True, slots=True)
class FeedbackSettings:
    """Rates and durations of the feedback channels.

    ``gui_alert`` is what the GUI's alert says while the state is critical: ``"critical"``
    (labkit's, a fixed text) or ``"prompt"`` (the original study's GUI: it names the most
    informative prompt, "Critical State Z!", for as long as the criticality stays over the
    threshold, whether or not the wristband gave that prompt before;
    :class:`labkit.feedback.gui.GuiChannel`).
    """

    ar_frame_rate_hz: float
    gui_update_hz: float
    haptic_squeeze_s: float
    haptic_pattern_s: float
    haptic_power: int
    gui_alert: str = "critical"


@dataclass(frozen=True, slots=True)
class DistractorSettings:
    """The distractor game: frame rate, target size and speed (normalised screen units).

    ``min_fps`` is the lowest achieved frame rate a trial may have and still count as the
    protocol's distractor: a trial below it is marked degraded in the ledger (a
    ``low_frame_rate`` fault of the ``distractor``) and ``labkit audit`` warns of it.
    """

    frame_rate_hz: float
    target_radius: float
    target_speed: float
    points_per_s: float
    min_fps: float = 30.0
    #: Whether the participant plays the game in the trial (a condition may switch it off).
    enabled: bool = True


@dataclass(frozen=True, slots=True)
class Counterbalancing:
    """How the order of conditions is counterbalanced across participants."""

    scheme: str
    seed: int | None
    conditions: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class AnalysisPlan:
    """The pre-registered analysis: measures, aggregation, tests and correction.

    ``published_likert`` holds what a source publication reports of the questionnaire
    (``{scale: {condition: (mean, sd)}}``), shown beside the figures and never analysed;
    ``measure_labels`` replaces labkit's axis label of some measures (a measure kept in an
    imported study's unit). ``hypotheses`` are the directional predictions a power analysis
    counts (:mod:`labkit.design.power`), corrected as one family by ``family_correction``
    and, with ``gate_by_omnibus``, supported only when their measure's omnibus test is.
    ``degraded_trials`` (``keep`` or ``exclude``) says whether the trials marked degraded (a
    device fault that did not stop them, a distractor drawn below ``distractor.min_fps``) are
    analysed; the report counts them either way.
    """

    measures: tuple[str, ...]
    aggregate_over: str
    aggregate_statistic: str
    test: str
    posthoc_test: str
    correction: str
    reliability_statistic: str
    reliability_min: float
    significance: float
    published_likert: Mapping[str, Mapping[str, tuple[float, float]]] = field(default_factory=dict)
    measure_labels: Mapping[str, str] = field(default_factory=dict)
    hypotheses: tuple[Hypothesis, ...] = ()
    family_correction: str = "holm"
    gate_by_omnibus: bool = False
    degraded_trials: str = "keep"

    @property
    def distractor_measure(self) -> str:
        """The distractor measure of the study: ``distractor_points_per_s`` when the plan
        names it (an imported original study), else ``distractor_play_fraction`` (labkit's
        game)."""
        named = {*self.measures, *self.measure_labels}
        return next((m for m in _DISTRACTOR_MEASURES[::-1] if m in named), _DISTRACTOR_MEASURES[0])


@dataclass(frozen=True, slots=True)
class Hypothesis:
    """A directional prediction: ``measure``'s mean is lower in ``lower`` than in ``higher``.

    ``measure`` is a plan measure or ``scale:<id>``; ``text`` is the protocol's own words
    (``ar_haptic < gui``).
    """

    measure: str
    lower: str
    higher: str
    text: str


#: labkit's game's distractor measure, and the original study's: the names of
#: ``labkit.record.measures.DISTRACTOR_MEASURES`` (a test holds them equal; the protocol
#: package sits below the record package and does not import it).
_DISTRACTOR_MEASURES = ("distractor_play_fraction", "distractor_points_per_s")


def _measure_name(name: str, labels: Mapping[str, str]) -> str:
    """A measure's name in the plan: the legacy ``distractor_score`` (one name for two units)
    is ``distractor_points_per_s`` when its label says points, else
    ``distractor_play_fraction``.

    Examples
    --------
    >>> _measure_name("distractor_score", {"distractor_score": "Distractor (points/s)"})
    'distractor_points_per_s'
    >>> _measure_name("distractor_score", {}), _measure_name("trial_time_s", {})
    ('distractor_play_fraction', 'trial_time_s')
    """
    if name != "distractor_score":
        return name
    points = "points" in labels.get("distractor_score", "")
    return _DISTRACTOR_MEASURES[1] if points else _DISTRACTOR_MEASURES[0]


@dataclass(frozen=True, slots=True)
class SpreadParam:
    """A simulated-participant parameter that varies between participants.

    A participant's value is drawn from a normal distribution (mean, sd), clipped to
    [min, max].
    """

    mean: float
    sd: float
    min: float
    max: float

    def draw(self, rng: np.random.Generator) -> float:
        """One participant's value."""
        return float(np.clip(rng.normal(self.mean, self.sd), self.min, self.max))


@dataclass(frozen=True, slots=True)
class Enrolment:
    """How participants join the study (the protocol's optional ``enrolment`` section).

    Attributes
    ----------
    id_pattern : str
        Regular expression every participant id matches in full
        (:func:`labkit.protocol.participant_id.check_participant_id`).
    name_like_ids : {"warn", "refuse"}
        What enrolment does with an id that looks like a person's name
        (:func:`labkit.protocol.participant_id.name_likeness`).
    on_withdrawal : {"exclude", "keep", "erase"}
        What a withdrawal means for the participant's data:
        ``exclude`` (the default) keeps it, marked, and leaves it out of the analysis;
        ``keep`` keeps it and analyses what was recorded before the withdrawal; ``erase``
        deletes their recordings, answers and demographics, leaving a tombstone in the ledger
        (:meth:`labkit.record.ledger.Ledger.erase_participant`).
    """

    id_pattern: str = DEFAULT_ID_PATTERN
    replace_withdrawn: bool = True
    name_like_ids: str = "warn"
    on_withdrawal: str = "exclude"
    demographics: Mapping[str, DemographicField] = field(
        default_factory=lambda: DEFAULT_DEMOGRAPHICS
    )


@dataclass(frozen=True, slots=True)
class Timing:
    """The protocol's timing rule (its optional ``timing`` section), in milliseconds.

    A tick later than ``margin_ms`` is late; more than ``max_late`` late ticks within
    ``window_ms``, or one later than ``hard_limit_ms``, stop the robot (``deadline_missed``).
    A wall-clock session first measures ``check_s`` seconds of the PC's loop against it.
    """

    margin_ms: float = 2.0
    max_late: int = 10
    window_ms: float = 1000.0
    hard_limit_ms: float = 50.0
    check_s: float = 3.0

    def describe(self) -> str:
        """The rule in words."""
        return (
            f"at most {self.max_late} ticks later than {self.margin_ms:g} ms within "
            f"{self.window_ms:g} ms, and none later than {self.hard_limit_ms:g} ms"
        )


@dataclass(frozen=True, eq=False)
class Protocol:
    """A validated study protocol.

    Attributes
    ----------
    id, name, description : str
    version : int
    control_rate_hz : float
    conditions : tuple of Condition
    tasks : tuple of Task
    autonomy : AutonomyParams
    joystick : JoystickConfig
    feedback : FeedbackSettings
    distractor : DistractorSettings
    familiarisation_max_s : float
        Up to this many seconds of familiarisation per condition.
    familiarisation_task : str or None
    counterbalancing : Counterbalancing
    questionnaire : Questionnaire
    analysis : AnalysisPlan
    simulated_participant : Mapping of str to SpreadParam
    prompt_patterns : Mapping of str to str
        Prompt id → wristband pattern name.
    text : str
        The file's text, as loaded.
    sha256 : str
        Hex SHA-256 of the file's bytes (recorded with every study).
    path : str
        Where it was loaded from.
    enrolment : Enrolment
        How participants are enrolled (the id pattern, replacements, demographics).
    timing : Timing
        The deadline rule and the start-up timing check.
    workspace : Workspace
        The robot's workspace box and the goals' minimum separation (``robot`` section).
    design_within : tuple of Factor
        The ``design`` section's within factors (empty for a flat protocol; see
        :attr:`within_factors`).
    design_between : Factor or None
        The ``design`` section's between factor.
    """

    id: str
    name: str
    description: str
    version: int
    control_rate_hz: float
    conditions: tuple[Condition, ...]
    tasks: tuple[Task, ...]
    autonomy: AutonomyParams
    joystick: JoystickConfig
    feedback: FeedbackSettings
    distractor: DistractorSettings
    familiarisation_max_s: float
    familiarisation_task: str | None
    counterbalancing: Counterbalancing
    questionnaire: Questionnaire
    analysis: AnalysisPlan
    simulated_participant: Mapping[str, SpreadParam]
    prompt_patterns: Mapping[str, str]
    text: str
    sha256: str
    path: str
    enrolment: Enrolment = field(default_factory=Enrolment)
    timing: Timing = field(default_factory=Timing)
    workspace: Workspace = field(default_factory=Workspace)
    design_within: tuple[Factor, ...] = ()
    design_between: Factor | None = None

    @property
    def within_factors(self) -> tuple[Factor, ...]:
        """The within-subjects factors; a flat protocol's one is ``condition``, a level per
        condition."""
        if self.design_within:
            return self.design_within
        levels = tuple(
            Level(
                c.id,
                c.name,
                c.channels,
                MappingProxyType(dict(c.autonomy_overrides)),
                c.task_ids,
                MappingProxyType(dict(c.distractor_overrides)),
            )
            for c in self.conditions
        )
        return (Factor(FLAT_FACTOR, "Condition", "within", levels),)

    @property
    def between_factor(self) -> Factor | None:
        """The between-subjects factor, or ``None``."""
        return self.design_between

    @property
    def factor_columns(self) -> tuple[str, ...]:
        """The factor columns the exported and analysed tables carry beside ``condition``: each
        declared factor's id (within, then between); none for a flat protocol."""
        between = (self.design_between.id,) if self.design_between is not None else ()
        return (*(f.id for f in self.design_within), *between)

    def factor_levels(self, condition_id: str, group: str | None = None) -> dict[str, str]:
        """The :attr:`factor_columns` of condition ``condition_id`` for a participant in
        between-subjects level ``group``: factor id → level id (``""`` for an unknown group)."""
        levels = {f: v for f, v in self.condition(condition_id).level_items}
        if self.design_between is not None:
            levels[self.design_between.id] = group or ""
        return levels

    def autonomy_for(self, condition_id: str) -> AutonomyParams:
        """The protocol's autonomy parameters with condition ``condition_id``'s overrides."""
        # Numbers only (AUTONOMY_KEYS): the assistance law is the protocol's.
        overrides: dict[str, Any] = dict(self.condition(condition_id).autonomy_overrides)
        return dataclasses.replace(self.autonomy, **overrides) if overrides else self.autonomy

    def tasks_for(self, condition_id: str) -> tuple[str, ...]:
        """The task ids condition ``condition_id`` runs, in order (default: every task)."""
        tasks = self.condition(condition_id).task_ids
        return tasks if tasks is not None else self.task_ids

    def distractor_for(self, condition_id: str) -> DistractorSettings:
        """The distractor settings in condition ``condition_id`` (``enabled`` false: no game)."""
        overrides: dict[str, Any] = dict(self.condition(condition_id).distractor_overrides)
        return dataclasses.replace(self.distractor, **overrides) if overrides else self.distractor

    def condition(self, condition_id: str) -> Condition:
        """The condition with id ``condition_id``."""
        return self._by_id(self.conditions, condition_id, "condition")

    def task(self, task_id: str) -> Task:
        """The task with id ``task_id``."""
        return self._by_id(self.tasks, task_id, "task")

    def _by_id(self, items: tuple[_T, ...], ident: str, what: str) -> _T:
        for item in items:
            if item.id == ident:  # type: ignore[attr-defined]
                return item
        known = [item.id for item in items]  # type: ignore[attr-defined]
        raise ProtocolError(f"protocol {self.id!r} has no {what} {ident!r}; it has {known}")

    @property
    def condition_ids(self) -> tuple[str, ...]:
        """Condition ids in protocol order."""
        return tuple(c.id for c in self.conditions)

    @property
    def task_ids(self) -> tuple[str, ...]:
        """Task ids in protocol order."""
        return tuple(t.id for t in self.tasks)

    @property
    def dt_s(self) -> float:
        """One control period, seconds."""
        return 1.0 / self.control_rate_hz


# --------------------------------------------------------------------------- building
def _hypothesis(raw: Mapping[str, str]) -> Hypothesis:
    lower, _, higher = hypothesis_conditions(raw["expect"])
    return Hypothesis(raw["measure"], lower, higher, raw["expect"])


def _forgetting(raw: Mapping[str, Any], goals: list[Any]) -> Forgetting:
    """A task's ``forgetting`` section; ``toward`` names one of its goals (checked by the
    schema stage)."""
    toward = raw.get("toward")
    return Forgetting(
        raw.get("at_s"),
        raw.get("progress_fraction"),
        None if toward is None else [g.id for g in goals].index(toward),
        float(raw.get("weight", 0.0)),
    )


def _task(raw: dict[str, Any], patterns: Mapping[str, str]) -> Task:
    state = tuple(raw["state"])
    weight = float(raw.get("orientation_weight", 1.0))
    zero = [0.0, 0.0, 0.0]

    def target(position: list[float], rpy: list[float] | None) -> np.ndarray:
        return state_point(state, weight, position, rpy)

    goals = []
    for g in raw["goals"]:
        if "path" in g:
            path = np.array(g["path"], dtype=float)
            path.setflags(write=False)
            goals.append(
                Goal(g["id"], g["name"], None, path=path, description=g.get("description", ""))
            )
        else:
            goals.append(
                Goal(
                    g["id"],
                    g["name"],
                    target(g["position"], g.get("rpy")),
                    position=np.array(g["position"], float),
                    rpy=np.array(g.get("rpy", zero), float),
                    description=g.get("description", ""),
                )
            )
    prior_raw = raw.get("prior", "uniform")
    prior = (
        np.full(len(goals), 1.0 / len(goals))
        if prior_raw == "uniform"
        else np.array(prior_raw, dtype=float)
    )
    prior = prior / prior.sum()
    prior.setflags(write=False)
    prompts = tuple(
        Prompt(
            pid,
            np.array(p["responses"], dtype=float),
            patterns[pid],
            float(p["sigma"]) if "sigma" in p else None,
        )
        for pid, p in raw["prompts"].items()
    )
    for p in prompts:
        p.responses.setflags(write=False)
    forgetting = raw.get("forgetting")
    obstacle = raw.get("obstacle")
    certain = raw.get("scripted_certainty")
    scripted = raw.get("scripted_belief")
    delay = raw.get("start_delay_s")
    return Task(
        id=raw["id"],
        name=raw["name"],
        description=raw.get("description", ""),
        state=state,
        orientation_weight=weight,
        start_position=np.array(raw["start"]["position"], float),
        start_rpy=np.array(raw["start"].get("rpy", zero), float),
        goals=tuple(goals),
        true_goal=raw["true_goal"],
        prior=prior,
        tolerance=float(raw["end"]["tolerance"]),
        time_limit_s=float(raw["end"]["time_limit_s"]),
        prompts=prompts,
        lookahead_m=raw.get("lookahead_m"),
        forgetting=_forgetting(forgetting, goals) if forgetting else None,
        obstacle=Obstacle(
            tuple(obstacle["center"]),
            tuple(obstacle["half_extents"]),
            float(obstacle.get("opening_radius", 0.0)),
        )
        if obstacle
        else None,
        scripted_certainty=ScriptedCertainty(float(certain["after_effort_s"])) if certain else None,
        instruction=Instruction(instruction["text"], instruction.get("image"))
        if (instruction := raw.get("instruction"))
        else None,
        scripted_belief=ScriptedBelief(
            float(scripted["at_s"]), tuple(float(b) for b in scripted["belief"])
        )
        if scripted
        else None,
        start_delay=StartDelay(float(delay["min"]), float(delay["max"])) if delay else None,
        sigma=float(raw["sigma"]) if "sigma" in raw else None,
        beta=float(raw["beta"]) if "beta" in raw else None,
        prompt_beta=float(raw["prompt_beta"]) if "prompt_beta" in raw else None,
    )


def _axes(raw: list[dict[str, Any]]) -> tuple[AxisMap, ...]:
    return tuple(
        AxisMap(a["axis"], a["component"], a["sign"], float(a.get("scale", 1.0))) for a in raw
    )


def _build(data: dict[str, Any], text: str, path: str) -> Protocol:
    rate = float(data["control_rate_hz"])
    patterns = MappingProxyType({pid: p["pattern"] for pid, p in data["prompts"].items()})
    a = data["autonomy"]
    j = data["joystick"]
    f = data["feedback"]
    d = data["distractor"]
    q = data["questionnaire"]
    an = data["analysis"]
    labels: dict[str, str] = dict(an.get("measure_labels", {}))
    cb = data["counterbalancing"]
    design = data.get("design")
    conditions = tuple(
        Condition(
            c.id,
            c.name,
            c.channels,
            c.description,
            level_items=tuple(c.levels.items()) if design is not None else (),
            autonomy_overrides=tuple((k, float(v)) for k, v in c.autonomy.items()),
            task_ids=c.tasks,
            distractor_overrides=tuple(
                (k, v if isinstance(v, bool) else float(v)) for k, v in c.distractor.items()
            ),
        )
        for c in raw_conditions(data)
    )
    scales = tuple(
        Scale(
            s["id"],
            s["name"],
            tuple(
                Item(
                    i["id"],
                    s["id"],
                    i["text"],
                    bool(i.get("reverse", False)),
                    bool(i.get("prefer_not_to_answer", s.get("prefer_not_to_answer", False))),
                )
                for i in s["items"]
            ),
            s.get("description", ""),
        )
        for s in q["scales"]
    )
    e = data.get("enrolment", {})
    deadline = data.get("timing", {}).get("deadline", {})
    comment = q.get("comment", {})
    return Protocol(
        id=data["id"],
        name=data["name"],
        description=data.get("description", ""),
        version=data["version"],
        control_rate_hz=rate,
        conditions=conditions,
        tasks=tuple(_task(t, patterns) for t in data["tasks"]),
        autonomy=AutonomyParams(
            a["alpha"],
            a["beta"],
            a["horizon_s"],
            a["max_speed"],
            a["input_deadband"],
            a["sigma"],
            a["refractory_s"],
            rate,
            a.get("assistance", "mean_goal"),
            a.get("criticality", "quadratic"),
            bool(a.get("prompt_once", False)),
            a.get("rotation_max_speed"),
            belief_normaliser=a.get("belief_normaliser", "optimal_action"),
        ),
        joystick=JoystickConfig(
            j["axis_deadband"],
            _axes(j["translation"]),
            _axes(j.get("rotation", [])),
            j.get("mode_button"),
            j["stop_button"],
        ),
        feedback=FeedbackSettings(
            f["ar_frame_rate_hz"],
            f["gui_update_hz"],
            f["haptic"]["squeeze_s"],
            f["haptic"]["pattern_s"],
            f["haptic"]["power"],
            f.get("gui_alert", "critical"),
        ),
        distractor=DistractorSettings(
            d["frame_rate_hz"],
            d["target_radius"],
            d["target_speed"],
            d["points_per_s"],
            float(d.get("min_fps", 30.0)),
        ),
        familiarisation_max_s=float(data["familiarisation"]["max_s_per_condition"]),
        familiarisation_task=data["familiarisation"].get("task"),
        counterbalancing=Counterbalancing(
            cb["scheme"], cb.get("seed"), tuple(cb.get("conditions") or [c.id for c in conditions])
        ),
        questionnaire=Questionnaire(
            q["points"],
            (q["anchors"][0], q["anchors"][1]),
            scales,
            comment.get("prompt") if comment.get("enabled") else None,
            where=q.get("where", "participant_screen"),
            instrument_ids=tuple(q.get("instruments", [])),
            plugin_packages=MappingProxyType(dict(q.get("plugin_packages", {}))),
        ),
        analysis=AnalysisPlan(
            tuple(_measure_name(m, labels) for m in an["measures"]),
            an["aggregation"]["over"],
            an["aggregation"]["statistic"],
            an["test"],
            an["posthoc"]["test"],
            an["posthoc"]["correction"],
            an["reliability"]["statistic"],
            an["reliability"]["min"],
            an["significance"],
            published_likert=MappingProxyType(
                {
                    scale: MappingProxyType({c: (float(m), float(sd)) for c, (m, sd) in by.items()})
                    for scale, by in an.get("published", {}).get("likert", {}).items()
                }
            ),
            measure_labels=MappingProxyType(
                {_measure_name(m, labels): label for m, label in labels.items()}
            ),
            hypotheses=tuple(_hypothesis(h) for h in an.get("hypotheses", [])),
            family_correction=an.get("family_correction", "holm"),
            gate_by_omnibus=bool(an.get("gate_by_omnibus", False)),
            degraded_trials=an.get("degraded_trials", "keep"),
        ),
        simulated_participant=MappingProxyType(
            {
                name: SpreadParam(p["mean"], p["sd"], p["min"], p["max"])
                for name, p in data["simulated_participant"].items()
            }
        ),
        prompt_patterns=patterns,
        text=text,
        sha256=hashlib.sha256(text.encode("utf-8")).hexdigest(),
        path=path,
        enrolment=Enrolment(
            id_pattern=e.get("id_pattern", DEFAULT_ID_PATTERN),
            replace_withdrawn=bool(e.get("replace_withdrawn", True)),
            name_like_ids=str(e.get("name_like_ids", "warn")),
            on_withdrawal=str(e.get("on_withdrawal", "exclude")),
            demographics=MappingProxyType(
                {
                    name: DemographicField(
                        tuple(f.get("choices", ())),
                        (f["integer"]["min"], f["integer"]["max"]) if "integer" in f else None,
                    )
                    for name, f in e["demographics"].items()
                }
            )
            if "demographics" in e
            else DEFAULT_DEMOGRAPHICS,
        ),
        timing=Timing(
            **{
                k: v
                for k, v in {
                    "margin_ms": deadline.get("margin_ms"),
                    "max_late": deadline.get("max_late"),
                    "window_ms": deadline.get("window_ms"),
                    "hard_limit_ms": deadline.get("hard_limit_ms"),
                    "check_s": data.get("timing", {}).get("check_s"),
                }.items()
                if v is not None
            }
        ),
        workspace=Workspace.from_section(data.get("robot")),
        design_within=tuple(_factor(f, "within") for f in design["within"]) if design else (),
        design_between=_factor(design["between"], "between")
        if design and "between" in design
        else None,
    )


def _factor(raw: Mapping[str, Any], kind: str) -> Factor:
    return Factor(
        raw["id"],
        raw["name"],
        kind,
        tuple(
            Level(
                level["id"],
                level["name"],
                tuple(level.get("channels", ())),
                MappingProxyType({k: float(v) for k, v in level.get("autonomy", {}).items()}),
                tuple(level["tasks"]) if "tasks" in level else None,
                MappingProxyType(dict(level.get("distractor", {}))),
            )
            for level in raw["levels"]
        ),
        raw.get("allocation", "balanced") if kind == "between" else None,
    )


# --------------------------------------------------------------------------- public API
def validate_protocol(path: str | Path) -> list[ProtocolProblem]:
    """Check a protocol file; return its located problems (empty when it is valid).

    Examples
    --------
    >>> validate_protocol(bundled_protocol("demo-quick"))
    []
    """
    path = Path(path)
    try:
        text = read_protocol_text(path)
    except ProtocolValidationError as error:
        return error.problems
    return check_protocol_text(text, str(path))[1]


def parse_protocol(
    text: str, path: str = "<protocol>", *, require_plugins: bool = True
) -> Protocol:
    """Validate protocol ``text`` and build the :class:`Protocol`; raise on any problem.

    ``require_plugins=False`` accepts a feedback channel no installed package provides (the
    audit reads a study's stored protocol so, and reports the missing plugin itself).
    """
    data, problems = check_protocol_text(text, path, require_plugins=require_plugins)
    if problems or data is None:
        raise ProtocolValidationError(problems)
    return _build(data, text, path)


def load_protocol(path: str | Path) -> Protocol:
    """Load and validate a protocol file.

    Parameters
    ----------
    path : str or Path
        A YAML protocol file.

    Returns
    -------
    Protocol

    Raises
    ------
    ProtocolValidationError
        With every located problem, when the file cannot be read or does not validate.

    Examples
    --------
    >>> p = load_protocol(bundled_protocol("mullen2021"))
    >>> p.condition_ids, p.autonomy.evidence_rate_per_s
    (('gui', 'ar', 'haptic', 'ar_haptic'), 100.0)
    """
    path = Path(path)
    return parse_protocol(read_protocol_text(path), str(path))


def protocols_dir() -> Path:
    """The folder of the bundled protocols (``protocols/``; see :mod:`labkit.bundled`)."""
    return bundled.protocols_dir()


def bundled_protocol_names() -> tuple[str, ...]:
    """Names of the bundled protocols (file names without ``.yaml``)."""
    return tuple(sorted(p.stem for p in protocols_dir().glob("*.yaml")))


def bundled_protocol(name: str) -> Path:
    """The path of the bundled protocol ``name`` (e.g. ``mullen2021`` or ``demo-quick``)."""
    path = protocols_dir() / f"{name.removesuffix('.yaml')}.yaml"
    if not path.is_file():
        raise ProtocolError(
            f"no bundled protocol {name!r}; there are: {', '.join(bundled_protocol_names())}"
        )
    return path

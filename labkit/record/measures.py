"""The measures of a trial: one registry (name, unit, label, definition) and one definition each.

The trial loop (:class:`~labkit.study.trial_controller.TrialController`, the ledger's per-trial
values), the importer, the export and the analysis all compute a trial's measures here:

* :data:`MEASURES` — every measure's unit, axis label and definition (the export's data
  dictionary and the figures' labels read it);
* :func:`tick_durations_s`, :func:`interaction_time_s`, :func:`teaching_efficiency`,
  :func:`prompts_delivered` — the definitions on plain arrays, which the trial loop calls on
  its own ticks at a trial's end;
* :func:`trial_metrics` — the same on the tidy per-tick tables of
  :mod:`labkit.record.tables` (one row per control tick, per prompt), for whole studies;
* :class:`TrialMeasure` — a plugin's measure (entry-point group ``labkit.measures``, where
  labkit's own are listed too, as :data:`BUILTIN`): given one trial's records
  (:class:`TrialRecords`), it returns one number; :func:`plugin_measures` loads the ones a
  plan names and :func:`trial_metrics` computes them beside labkit's.

Every time-based measure integrates the measured tick durations instead of assuming the
protocol's rate, so a late or skipped tick counts for the time it really lasted.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType, SimpleNamespace
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit import plugins
from labkit.autonomy import kernel
from labkit.errors import AnalysisInputError

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "BUILTIN",
    "DISTRACTOR_MEASURES",
    "MEASURES",
    "RECORDED_DISTRACTOR_SCORE",
    "TRIAL_COLUMNS",
    "Measure",
    "TrialMeasure",
    "TrialRecords",
    "belief_columns",
    "describe_measure",
    "interaction_time_s",
    "plugin_measures",
    "prompts_delivered",
    "teaching_efficiency",
    "tick_durations_s",
    "trial_metrics",
]

#: Columns of the long table :func:`trial_metrics` returns.
TRIAL_COLUMNS = ("participant", "condition", "task", "trial", "measure", "value")


@dataclass(frozen=True, slots=True)
class Measure:
    """One per-trial measure: its name, unit, axis label (with the unit), definition (one
    sentence), what a missing value means, and its precision: the decimals the exports write
    (what the recording resolves, e.g. a millisecond for a time from ~1 kHz ticks; more digits
    would be rounding noise such as ``8.222999999999999``)."""

    name: str
    unit: str
    label: str
    definition: str
    missing: str = "the trial's recording could not be read"
    decimals: int = 4


#: The distractor measures: a labkit study's, then an imported original study's.
DISTRACTOR_MEASURES = ("distractor_play_fraction", "distractor_points_per_s")
#: The name the trial loop records its game's score under (``TrialResult.metrics``, the
#: ledger's ``trial_metric``): kept, so that recorded studies and the golden digests stay as
#: they are; it is the measure ``distractor_play_fraction``.
RECORDED_DISTRACTOR_SCORE = "distractor_score"

#: Every per-trial measure labkit computes, by name.
MEASURES: Mapping[str, Measure] = MappingProxyType(
    {
        m.name: m
        for m in (
            Measure(
                "interaction_time_s",
                "s",
                "Interaction time (s)",
                "time the joystick was used: the summed measured durations of the ticks with "
                "‖a_h‖ above the input deadband (each tick lasts until the next; the last until "
                "the trial's end)",
                decimals=3,
            ),
            Measure(
                "interaction_time_nominal_s",
                "s",
                "Interaction time, 0.1 s/sample (s)",
                "the protocol's tick period × the number of ticks above the deadband (the "
                "original study's definition)",
                decimals=3,
            ),
            Measure(
                "trial_time_s",
                "s",
                "Trial time (s)",
                "time from the first tick to the trial's end",
                decimals=3,
            ),
            Measure(
                "final_belief_true_goal",
                "probability",
                "Final belief in the true goal (probability)",
                "b(true goal) after the last tick",
            ),
            Measure(
                "teaching_efficiency",
                "1/s",
                "Teaching efficiency (1/s)",
                "final belief in the true goal ÷ interaction time (none for 0 s)",
                "no interaction in the trial (interaction time 0 s)",
            ),
            Measure(
                "teaching_efficiency_nominal",
                "1/s",
                "Teaching efficiency, 0.1 s/sample (1/s)",
                "final belief in the true goal ÷ nominal interaction time",
                "no interaction in the trial (interaction time 0 s)",
            ),
            # two games, two measures: a study records one of them (its protocol's
            # Protocol.distractor_measure), never both under one name
            Measure(
                "distractor_play_fraction",
                "fraction of play time",
                "Distractor score (fraction of play time)",
                "labkit's distractor game's final score: time on target ÷ play time, by the "
                "game's clock (0 to 1)",
                "no distractor score was recorded for the trial",
            ),
            Measure(
                "distractor_points_per_s",
                "points/s",
                "Distractor score (points/s, original game)",
                "the original study's distractor game's score: on-target events per second "
                "(an imported study's)",
                "no distractor score was recorded for the trial",
                decimals=3,
            ),
            Measure(
                "prompt_count",
                "count",
                "Prompts per trial (count)",
                "prompts delivered to the participant in the trial (a decision in a condition "
                "without haptic feedback reaches no one and is not counted)",
                decimals=0,
            ),
            Measure(
                "time_to_first_prompt_s",
                "s",
                "Time to first prompt (s)",
                "trial time of the first prompt delivered (none without one)",
                "no prompt was delivered in the trial",
                decimals=3,
            ),
            Measure(
                "critical_time_s",
                "s",
                "Time in critical states (s)",
                "summed durations of the ticks with C(s) > σ",
                decimals=3,
            ),
            Measure(
                "mean_belief_entropy_bits",
                "bits",
                "Mean belief entropy (bits)",
                "time-weighted mean entropy of the belief",
            ),
            Measure(
                "distance_to_goal_m",
                "m",
                "Final distance to the true goal (m)",
                "distance in the task's state space from the robot's last state to the true goal's "
                "final target (recorded by the trial loop)",
                "not recorded (the trial loop records it; imports and older studies may not)",
            ),
        )
    }
)


#: labkit's measures by attribute, for their entry points
#: (``labkit.record.measures:BUILTIN.<name>``).
BUILTIN = SimpleNamespace(**MEASURES)


@dataclass(frozen=True, slots=True)
class TrialRecords:
    """What a :class:`TrialMeasure` is given: one trial's records, as the analysis reads them.

    Attributes
    ----------
    trial : object
        The trial's ledger id.
    participant, condition, task : str
    true_goal_index : int
        0-based index of the true goal into the belief.
    end_s : float or None
        The trial's end, seconds after its start (``None``: its last tick).
    ticks : DataFrame
        Its control ticks, sorted by time: ``t_s``, ``a_h_norm``, ``critical``, ``belief_<i>``
        and, in labkit's recordings, ``updated`` (see :func:`trial_metrics`).
    prompts : DataFrame
        Its prompt decisions: ``t_s``, ``delivered`` (empty when it had none).
    """

    trial: object
    participant: str
    condition: str
    task: str
    true_goal_index: int
    end_s: float | None
    ticks: pd.DataFrame
    prompts: pd.DataFrame


@runtime_checkable
class TrialMeasure(Protocol):
    """A plugin's per-trial measure (entry-point group ``labkit.measures``).

    It describes itself as a :class:`Measure` does (its ``name`` is the entry point's name,
    what ``analysis.measures`` names; ``unit``; an axis ``label`` with the unit; a one-sentence
    ``definition``; what a ``missing`` value means; the ``decimals`` the exports write) and
    computes its value from one trial's records; NaN when it has none for the trial.
    """

    @property
    def name(self) -> str: ...
    @property
    def unit(self) -> str: ...
    @property
    def label(self) -> str: ...
    @property
    def definition(self) -> str: ...
    @property
    def missing(self) -> str: ...
    @property
    def decimals(self) -> int: ...

    def compute(self, records: TrialRecords) -> float:
        """The trial's value (NaN: none)."""
        ...


def describe_measure(name: str) -> Measure | TrialMeasure:
    """The description of measure ``name``: labkit's own, else an installed plugin's.

    Raises
    ------
    labkit.plugins.PluginError
        When no installed package provides it (the message says what to install).
    """
    if name in MEASURES:
        return MEASURES[name]
    return plugin_measures([name])[0]


def plugin_measures(names: Sequence[str]) -> list[TrialMeasure]:
    """The installed plugin measures of ``names`` that are not labkit's own, loaded.

    Raises
    ------
    labkit.plugins.PluginError
        A name no installed package provides, or whose object is not a :class:`TrialMeasure`.
    """
    out: list[TrialMeasure] = []
    for name in names:
        if name in MEASURES:
            continue
        measure = plugins.load("measures", name)
        if not isinstance(measure, TrialMeasure) or measure.name != name:
            info = plugins.describe("measures", name)
            raise plugins.PluginLoadError(
                f"the labkit.measures plugin {name!r} ({info.package} {info.version}, "
                f"{info.target}) is not a TrialMeasure named {name!r} (it needs name, unit, "
                f"label, definition, missing, decimals and compute(records)); fix that package"
            )
        out.append(measure)
    return out


def belief_columns(ticks: pd.DataFrame) -> list[str]:
    """The ``belief_<i>`` columns of a tick table, in goal order."""
    columns = [c for c in ticks.columns if c.startswith("belief_") and c[7:].isdigit()]
    return sorted(columns, key=lambda c: int(c[7:]))


def tick_durations_s(t_s: ArrayLike, end_s: float | None = None) -> NDArray[np.float64]:
    """How long each tick lasted: the time to the next tick, seconds.

    The last tick lasts until ``end_s`` (the trial's end) when given and later than it, else
    the median spacing of the others (a one-tick trial without ``end_s`` lasts 0 s).

    Examples
    --------
    >>> import pandas as pd
    >>> tick_durations_s(pd.Series([0.0, 0.1, 0.25, 0.35])).round(3).tolist()
    [0.1, 0.15, 0.1, 0.1]
    >>> tick_durations_s(pd.Series([0.0, 0.1]), end_s=0.3).round(3).tolist()
    [0.1, 0.2]
    """
    times = np.asarray(t_s, dtype=float)
    if times.size == 0:
        return times
    if np.any(np.diff(times) < 0):
        raise AnalysisInputError("tick times must be sorted within a trial")
    durations = np.diff(times)
    if end_s is not None and np.isfinite(end_s) and end_s >= times[-1]:
        last = end_s - times[-1]
    else:
        last = float(np.median(durations)) if durations.size else 0.0
    return np.append(durations, last)


def interaction_time_s(
    t_s: NDArray[np.float64], active: NDArray[np.bool_], end_s: float | None
) -> float:
    """Time the joystick was used: ``interaction_time_s`` of :data:`MEASURES`, seconds.

    Parameters
    ----------
    t_s : array of float
        Each tick's time, seconds (sorted).
    active : array of bool
        Whether the tick's ‖a_h‖ was above the input deadband.
    end_s : float or None
        The trial's end; see :func:`tick_durations_s`.

    Notes
    -----
    With tick times :math:`t_i` and durations :math:`\\Delta_i = t_{i+1} - t_i`,
    :math:`T_{int} = \\sum_i \\Delta_i\\,[\\lVert a_{h,i} \\rVert > d]`.

    Examples
    --------
    >>> interaction_time_s(np.array([0.0, 0.1, 0.3]), np.array([True, False, True]), end_s=0.4)
    0.2
    """
    dt = tick_durations_s(t_s, end_s)
    return float(dt[np.asarray(active, dtype=bool)].sum())


def teaching_efficiency(final_belief: float, interaction_s: float) -> float:
    """``teaching_efficiency`` of :data:`MEASURES`: final belief ÷ interaction time, 1/s.

    NaN when there was no interaction (Sena & Howard 2020, as in Mullen et al. 2021).

    Examples
    --------
    >>> teaching_efficiency(0.8, 0.4), teaching_efficiency(0.8, 0.0)
    (2.0, nan)
    """
    return final_belief / interaction_s if interaction_s > 0 else float("nan")


def _entropy_bits(beliefs: NDArray[np.float64]) -> NDArray[np.float64]:
    flat = np.ascontiguousarray(beliefs, dtype=np.float64).reshape(-1)
    logs = kernel.log2_of(np.where(flat > 0, flat, 1.0)).reshape(beliefs.shape)
    terms = np.where(beliefs > 0, -beliefs * logs, 0.0)
    bits: NDArray[np.float64] = np.nansum(terms, axis=1)
    return bits


def _per_trial(
    ticks: pd.DataFrame,
    end_s: float | None,
    true_goal: int,
    deadband: float,
    nominal_period_s: float | None,
) -> dict[str, float]:
    dt = tick_durations_s(ticks["t_s"], end_s)
    # The inference's own record of which ticks taught it (‖a_h‖ > deadband), where there is
    # one (labkit's recordings); imported ticks have only ‖a_h‖.
    active = (
        ticks["updated"].to_numpy(dtype=bool)
        if "updated" in ticks
        else ticks["a_h_norm"].to_numpy(dtype=float) > deadband
    )
    interaction = interaction_time_s(ticks["t_s"].to_numpy(dtype=float), active, end_s)
    total = float(dt.sum())
    beliefs = ticks[belief_columns(ticks)].to_numpy(dtype=float)
    final = float(beliefs[-1, true_goal]) if beliefs.size else np.nan
    out = {
        "interaction_time_s": interaction,
        "trial_time_s": total,
        "final_belief_true_goal": final,
        "teaching_efficiency": teaching_efficiency(final, interaction),
        "critical_time_s": float(dt[ticks["critical"].to_numpy(dtype=bool)].sum()),
        "mean_belief_entropy_bits": (
            float(np.average(_entropy_bits(beliefs), weights=dt)) if total > 0 else np.nan
        ),
    }
    if nominal_period_s is not None:
        nominal = float(active.sum()) * nominal_period_s
        out["interaction_time_nominal_s"] = nominal
        out["teaching_efficiency_nominal"] = teaching_efficiency(final, nominal)
    return out


def prompts_delivered(delivered: ArrayLike) -> int:
    """Prompts per trial: the prompt decisions that reached the participant.

    ``delivered`` holds one flag per decision (``/autonomy/prompt``'s ``delivered``): a
    decision in a condition without a haptic channel reaches no one and is no prompt, as in
    the original study's data, whose trigger flags record only prompts the wristband played.

    >>> prompts_delivered([True, False, True])
    2
    """
    return int(np.count_nonzero(np.asarray(delivered, dtype=bool)))


def trial_metrics(
    trials: pd.DataFrame,
    ticks: pd.DataFrame,
    *,
    input_deadband: float,
    prompts: pd.DataFrame | None = None,
    nominal_period_s: float | None = None,
    include_practice: bool = False,
    distractor_measure: str = DISTRACTOR_MEASURES[0],
    extra: Sequence[TrialMeasure] = (),
) -> pd.DataFrame:
    """Objective measures of every (non-practice) trial, as a tidy long DataFrame.

    Parameters
    ----------
    trials : :py:class:`pandas.DataFrame`
        One row per trial: ``trial`` (id), ``participant``, ``condition``, ``task``,
        ``practice`` (bool), ``true_goal_index`` (0-based index into the belief); optional
        ``end_s`` (trial end, seconds after its start: bounds the last tick) and
        ``distractor_score`` (the trial's recorded distractor score: the game's, or an
        import's, in the unit of ``distractor_measure``).
    ticks : :py:class:`pandas.DataFrame`
        One row per control tick: ``trial``, ``t_s`` (seconds since the trial's start, from the
        log times), ``a_h_norm`` (‖a_h‖, the task's action units: m/s in labkit), ``critical``
        (bool), optional ``updated`` (bool: the inference updated its belief, i.e.
        ‖a_h‖ > deadband; used instead of ``a_h_norm`` when present), and ``belief_0`` …
        ``belief_<G-1>`` (the belief after the tick's update; NaN
        beyond a task's goal count).
    input_deadband : float
        ‖a_h‖ at or below which a tick is not interaction (the protocol's ``input_deadband``).
    prompts : :py:class:`pandas.DataFrame`, optional
        One row per prompt decision: ``trial``, ``t_s``, ``delivered`` (bool); only delivered
        ones count (:func:`prompts_delivered`).
    nominal_period_s : float, optional
        Also return ``interaction_time_nominal_s`` (this period × the number of ticks above the
        deadband: the original study's definition, 0.1 s per sample) and
        ``teaching_efficiency_nominal``.
    include_practice : bool
        Keep practice trials (default: dropped).
    distractor_measure : str
        Which of :data:`DISTRACTOR_MEASURES` the recorded score is (the study protocol's
        ``distractor_measure``).
    extra : sequence of TrialMeasure
        Plugin measures (:func:`plugin_measures`) to compute too, each from the trial's
        :class:`TrialRecords`.

    Returns
    -------
    long : :py:class:`pandas.DataFrame`
        Columns ``participant, condition, task, trial, measure, value``; one row per trial and
        measure (see :data:`MEASURES` for units and definitions):

        * ``interaction_time_s``: time with ‖a_h‖ > deadband, s
        * ``trial_time_s``: time from the first tick to the trial's end, s
        * ``final_belief_true_goal``: b(true goal) after the last tick
        * ``teaching_efficiency``: final belief ÷ interaction time, 1/s (NaN for 0 s)
        * ``distractor_play_fraction`` (labkit's game: fraction of play time on target) or
          ``distractor_points_per_s`` (an imported original study's), as
          ``distractor_measure`` names: the trial's recorded ``distractor_score``
        * ``prompt_count``: prompts delivered; ``time_to_first_prompt_s``: the first
          delivered one's time (NaN without one)
        * ``critical_time_s``: time in critical states, s
        * ``mean_belief_entropy_bits``: time-weighted mean entropy of the belief, bits

    Notes
    -----
    With tick start times :math:`t_i` and durations :math:`\\Delta_i = t_{i+1} - t_i`,

    .. math::
        T_{int} = \\sum_i \\Delta_i\\,[\\lVert a_{h,i} \\rVert > d], \\qquad
        \\eta = b_{end}(g^*) / T_{int}, \\qquad
        \\bar H = \\frac{\\sum_i \\Delta_i H(b_i)}{\\sum_i \\Delta_i},\\;
        H(b) = -\\sum_g b(g) \\log_2 b(g)

    Teaching efficiency follows Sena & Howard (2020), as in Mullen et al. (2021).

    References
    ----------
    .. [1] Sena, A., & Howard, M. (2020). Quantifying teaching behavior in robot learning from
       demonstration. IJRR, 39(1), 54-72.
    .. [2] Mullen, J. F., Mosier, J., Chakrabarti, S., Chen, A., White, T., & Losey, D. P.
       (2021). Communicating inferred goals with passive augmented reality and active haptic
       feedback. IEEE RA-L, 6(4), 8522-8529.

    Examples
    --------
    >>> import pandas as pd
    >>> from labkit.record.measures import trial_metrics
    >>> trials = pd.DataFrame({"trial": [1], "participant": ["P01"], "condition": ["ar"],
    ...                        "task": ["sorting"], "practice": [False], "true_goal_index": [1]})
    >>> ticks = pd.DataFrame({"trial": 1, "t_s": [0.0, 0.1, 0.3, 0.4],
    ...                       "a_h_norm": [0.0, 0.05, 0.05, 0.0],
    ...                       "critical": [False, True, False, False],
    ...                       "belief_0": [0.5, 0.4, 0.2, 0.2], "belief_1": [0.5, 0.6, 0.8, 0.8]})
    >>> m = trial_metrics(trials, ticks, input_deadband=0.01, nominal_period_s=0.1)
    >>> m.set_index("measure")["value"].round(3)[["interaction_time_s",
    ...     "interaction_time_nominal_s", "teaching_efficiency", "critical_time_s"]]
    measure
    interaction_time_s            0.3
    interaction_time_nominal_s    0.2
    teaching_efficiency           2.667
    critical_time_s               0.2
    Name: value, dtype: float64
    """
    # Here, not at the top: the trial loop uses this module's array measures, without pandas.
    import pandas as pd

    from labkit.record.tables import check_columns

    check_columns(
        trials, ["trial", "participant", "condition", "task", "practice", "true_goal_index"]
    )
    check_columns(ticks, ["trial", "t_s", "a_h_norm", "critical"])
    if not belief_columns(ticks):
        raise AnalysisInputError("ticks has no belief_<i> columns (belief_0, belief_1, ...)")
    if input_deadband < 0:
        raise AnalysisInputError(f"input_deadband must be >= 0; found {input_deadband}")
    kept = trials if include_practice else trials[~trials["practice"].astype(bool)]
    by_trial = dict(tuple(ticks.sort_values(["trial", "t_s"]).groupby("trial", sort=False)))
    # Per trial: (prompts delivered, the first one's time).
    prompt_stats: dict[object, tuple[int, float]] = {}
    if prompts is not None:
        check_columns(prompts, ["trial", "t_s", "delivered"])
        for trial_id, group in prompts.groupby("trial", sort=False):
            delivered = group["delivered"].astype(bool).to_numpy()
            count = prompts_delivered(delivered)
            first = float(group["t_s"].to_numpy()[delivered].min()) if count else np.nan
            prompt_stats[trial_id] = (count, first)
    # end_s and distractor_score are optional columns: a ledger row has them, a bare table of
    # trials need not (then the trial ends at its last tick and has no score).
    has_end, has_score = "end_s" in kept.columns, "distractor_score" in kept.columns
    no_prompts = pd.DataFrame({"t_s": pd.Series(dtype=float), "delivered": pd.Series(dtype=bool)})
    by_prompt_trial: dict[object, pd.DataFrame] = {}
    if extra and prompts is not None:
        by_prompt_trial = {
            key: group.sort_values("t_s").reset_index(drop=True)
            for key, group in prompts.groupby("trial", sort=False)
        }
    rows = []
    for trial in kept.itertuples(index=False):
        trial_ticks = by_trial.get(trial.trial)
        if trial_ticks is None or trial_ticks.empty:
            raise AnalysisInputError(
                f"trial {trial.trial!r} has no ticks; record or re-export it, or drop it from "
                f"trials before computing metrics"
            )
        end_s = trial.end_s if has_end else None
        values = _per_trial(
            trial_ticks, end_s, int(trial.true_goal_index), input_deadband, nominal_period_s
        )
        values[distractor_measure] = float(trial.distractor_score) if has_score else np.nan
        count, first = prompt_stats.get(trial.trial, (0, np.nan))
        values["prompt_count"], values["time_to_first_prompt_s"] = float(count), first
        if extra:
            records = TrialRecords(
                trial.trial,
                trial.participant,
                trial.condition,
                trial.task,
                int(trial.true_goal_index),
                end_s,
                trial_ticks.reset_index(drop=True),
                by_prompt_trial.get(trial.trial, no_prompts),
            )
            for plugin in extra:
                values[plugin.name] = float(plugin.compute(records))
        for measure, value in values.items():
            rows.append(
                (trial.participant, trial.condition, trial.task, trial.trial, measure, value)
            )
    return pd.DataFrame(rows, columns=list(TRIAL_COLUMNS))

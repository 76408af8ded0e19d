"""``labkit fit-model``: the simulated participant's parameters, fitted to a recorded study.

Method: the simulated method of moments (McFadden 1989; Gouriéroux & Monfort 1996).

Moments. For each condition ``c`` and measure ``m`` (interaction time, teaching efficiency,
distractor score, trial duration, prompt count per trial) the study gives the mean and the
between-participant SD of the participants' per-condition values (each participant's mean over
the condition's trials). The distractor score is divided by its grand mean, in the observed
and in the simulated data alike, because an imported study keeps the source's unit (the
original game's events per second) and labkit's game scores a fraction of time: only its
pattern over conditions is comparable.

Objective. With the observed moment :math:`\\hat m_j`, its standard error :math:`s_j`
(:math:`SD/\\sqrt n` for a mean, :math:`SD/\\sqrt{2(n-1)}` for an SD) and the moment
:math:`\\tilde m_j(\\theta)` of :math:`S` simulated participants,

.. math::
    J(\\theta) = \\sum_j \\frac{(\\tilde m_j(\\theta) - \\hat m_j)^2}
                              {s_j^2\\,(1 + n/S)}

(the factor :math:`1 + n/S` is the simulation noise of :math:`\\tilde m_j`). The simulated
participants keep the same seeds for every :math:`\\theta` (common random numbers), so
:math:`J` changes only with :math:`\\theta`.

Parameters :math:`\\theta`: the population means of the parameters whose mechanisms the
measures inform (:func:`fitted_names`: the need-driven participant's, ``NEED_DRIVEN_FITTED``,
when the protocol's participant is need-driven, else the attention-and-effort participant's,
``FITTED``), each within the protocol's range for it, and one factor that scales every
between-participant SD of the protocol. Condition enters only through the mechanisms (what
each channel lets it see and feel); no parameter is set per condition.

A zero SE (all participants agreed, e.g. no prompt in GUI or AR) gets a floor
(:func:`floor_se`) instead of leaving the moment out; :func:`moment_count` is the number of
moments in :math:`J`.

Optimiser (seeded, within the protocol's ranges): a Latin hypercube over the box
(``scipy.stats.qmc``) for half the budget, then Nelder–Mead (``scipy.optimize.minimize``) from
the best point for the rest; ``budget`` counts simulated studies (evaluations of :math:`J`),
by default :data:`BUDGET_PER_PARAMETER` per fitted parameter. Each simulated participant is
kept on disk (:mod:`labkit.design.fit_cache`: an interrupted fit resumes) and runs on the
executor ``simulate`` uses (:mod:`labkit.design.executor`: a local pool or Dask).

Uncertainty: the Jacobian :math:`G` of the moments by forward differences (one evaluation per
parameter) decides which parameters are identified (:mod:`labkit.design.identification`: not
at a bound, moving some moment, not collinear); only those get a standard error, from the
asymptotic SMM covariance with this diagonal weight restricted to them,
:math:`(1 + n/S)\\,(G^\\top \\Omega^{-1} G)^{-1}`, :math:`\\Omega = \\mathrm{diag}(s_j^2)`.

Validation (:mod:`labkit.design.validation`): :math:`J` against its parametric bootstrap
(``bootstrap`` studies of the observed size at the estimate, fresh participants); a k-fold
held-out check (each fold's fit on the other participants, with ``budget // folds``
evaluations, predicts the fold's moments); and the share of the bootstrap studies in which
each of the plan's hypotheses holds.

References
----------
.. [1] McFadden, D. (1989). A method of simulated moments for estimation of discrete response
   models without numerical integration. Econometrica, 57(5), 995-1026.
.. [2] Gouriéroux, C., & Monfort, A. (1996). Simulation-Based Econometric Methods. Oxford.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from labkit.design.executor import open_executor, run_tasks
from labkit.design.fit_cache import FitCache, cache_folder
from labkit.design.identification import Identification, flat_columns, identify, moment_shift
from labkit.design.task import ParticipantTask, run_participant_task
from labkit.design.validation import Direction, Validation, bootstrap_p
from labkit.design.validation import folds as folds_of
from labkit.errors import SimError
from labkit.protocol.model import AnalysisPlan, Hypothesis, Protocol, SpreadParam
from labkit.record.measures import DISTRACTOR_MEASURES
from labkit.record.study_folder import open_study
from labkit.record.tables import read_study
from labkit.sim.params import NEED_DRIVEN
from labkit.sim.params_file import FittedParticipants, write_sim_params

__all__ = [
    "FITTED",
    "FIT_MEASURES",
    "NEED_DRIVEN_FITTED",
    "FitPlan",
    "FitResult",
    "fit_model",
    "fit_values",
    "fitted_names",
    "observed_values",
    "simulated_values",
]

#: The attention-and-effort participant's (:mod:`labkit.sim.participant`) parameters whose
#: population means are fitted (the others keep the protocol's values).
FITTED = (
    "rationality",
    "teach_guess_s",
    "teach_effort_s",
    "confidence_threshold",
    "glance_rate_hz",
    "glance_rate_with_alerts_hz",
    "prompt_answer_s",
    "distractor_skill",
)
#: The need-driven participant's (:mod:`labkit.sim.need_driven`) fitted parameters, with
#: their unit and where their plausible range (the protocol's ``min``-``max``) comes from;
#: each drives a mechanism one of the measures sees. Its others stay as the logs give them
#: (``python -m labkit.design.calibrate_participant``): a threshold defined by a percentile
#: (``wrong_way_deg``), the stops' and the low bar's hazards and the patience, the direction's
#: precision, the within-participant spread of bouts, and the literature's reaction time. The
#: attention model's (``FITTED``) drive nothing in this participant.
NEED_DRIVEN_FITTED: dict[str, tuple[str, str]] = {
    "first_input_s": ("s", "the logs: the participants' median first input on their own"),
    "bout_s": ("s", "the logs: the participants' median bout length"),
    "gap_s": ("s", "the logs: the participants' median gap between bouts"),
    "prompt_latency_s": ("s", "the logs: the participants' median prompt-to-input latency"),
    "answer_bout_s": ("s", "the logs: the lognormal median of the participants' first answers"),
    "answer_repeat": ("probability", "the logs: 1 - prompts answered / bouts in their windows"),
    "gui_alert_latency_s": ("s", "the logs: the participants' median first input, GUI alert"),
    "wristband_reliance": ("probability", "the logs: 1 - own bouts with / without the wristband"),
    "low_belief_threshold": ("belief", "the logs: belief in the true goal at an own bout's start"),
    "wrong_way_hazard_hz": ("1/s", "the logs: wrong-way episodes acted on per second at risk"),
    "distractor_skill": ("fraction of the target", "not in the logs: labkit's placeholder range"),
    "glance_rate_hz": ("1/s", "the logs: the wristband's distractor gain at a fixed input share"),
}


def fitted_names(protocol: Protocol) -> tuple[str, ...]:
    """The parameters :func:`fit_model` fits for ``protocol``'s simulated participant: the
    need-driven participant's (:data:`NEED_DRIVEN_FITTED`) when the protocol gives the
    need-driven parameters, else :data:`FITTED`; those the protocol has a range for."""
    spreads = protocol.simulated_participant
    need_driven = all(n in spreads for n in NEED_DRIVEN)
    pool = tuple(NEED_DRIVEN_FITTED) if need_driven else FITTED
    return tuple(n for n in pool if n in spreads)


#: The measures matched, as named in the fit report.
FIT_MEASURES = (
    "interaction_time_s",
    "teaching_efficiency",
    "distractor_score",
    "trial_time_s",
    "prompt_count",
)
_SPREAD_RANGE = (0.25, 3.0)  # the factor on the protocol's between-participant SDs
_NORMALISED = "distractor_score"


@dataclass
class FitResult:
    """What :func:`fit_model` found (see the module docstring)."""

    protocol_id: str
    estimate: dict[str, float]
    stderr: dict[str, float]
    objective: float
    evaluations: int
    moments: pd.DataFrame
    heldout: pd.DataFrame
    history: list[tuple[dict[str, float], float]] = field(default_factory=list)
    spread: dict[str, SpreadParam] = field(default_factory=dict)
    messages: list[str] = field(default_factory=list)
    #: The simulated protocol's sha256 (the study's own, or ``--protocol``'s).
    protocol_sha256: str = ""
    #: Each parameter's identification and SE (:mod:`labkit.design.identification`).
    identification: list[Identification] = field(default_factory=list)
    #: The model's validation (:mod:`labkit.design.validation`).
    validation: Validation | None = None
    #: J of each bootstrap study (its null distribution).
    bootstrap_j: list[float] = field(default_factory=list)
    #: Each held-out fold's fit's budget (0: no held-out check), and the main fit's.
    fold_budget: int = 0
    budget: int = 0
    #: Each held-out fold: its training and test participants, and its fit's moments.
    folds: list[tuple[list[str], list[str], pd.DataFrame]] = field(default_factory=list)


@dataclass(frozen=True)
class FitPlan:
    """What a fit's budget costs, known before it starts: its simulated studies by stage.

    Every simulated study the fit runs: the main fit's budget (Nelder–Mead may stop sooner),
    the best point, the Jacobian (one study per parameter), at most two more per parameter for
    those the Jacobian finds flat (:func:`_whole_range`), the bootstrap (``B`` studies of
    the observed size), and with the held-out check each fold's fit and best point. Each
    stage is ``(name, studies, participants per study)``.
    """

    stages: tuple[tuple[str, int, int], ...]
    #: Simulated participants kept from an earlier run of the fit, and their mean CPU time.
    found: int = 0
    cpu_s: float | None = None

    @classmethod
    def of(
        cls,
        budget: int,
        parameters: int,
        size: int,
        cache: FitCache,
        *,
        bootstrap: int = 0,
        observed: int = 0,
        folds: int = 0,
        fold_budget: int = 0,
    ) -> FitPlan:
        """The plan of a fit of ``parameters`` parameters (the spread factor counted)."""
        stages = [
            ("main fit", budget, size),
            ("best point", 1, size),
            ("standard errors", parameters, size),
            ("whole-range checks, for flat parameters only", 2 * parameters, size),
        ]
        if bootstrap:
            stages.append(("bootstrap", bootstrap, observed))
        if folds:
            stages.append((f"held-out fits ({folds} folds)", folds * (fold_budget + 1), size))
        return cls(tuple(stages), len(cache.records), cache.mean_cpu_s())

    @property
    def studies(self) -> int:
        """Simulated studies, all stages."""
        return sum(n for _, n, _ in self.stages)

    @property
    def participants(self) -> int:
        """Simulated participants, all stages."""
        return sum(n * size for _, n, size in self.stages)

    def describe(self, workers: int) -> str:
        """One line: the studies by stage, the participants, and a time when one is known.

        The time is the participants still to run × the mean CPU time of those kept from an
        earlier run ÷ ``workers`` (on a busy machine it takes longer).
        """
        parts = ", ".join(f"{name} {n} × {size}" for name, n, size in self.stages)
        text = (
            f"up to {self.studies} simulated studies ({parts} simulated participants): "
            f"{self.participants} simulated participants"
        )
        if self.found:
            text += f"; {self.found} kept from an earlier run are not simulated again"
        if self.cpu_s is not None:
            left = max(self.participants - self.found, 0) * self.cpu_s / max(workers, 1)
            text += (
                f"; about {_minutes(left)} at the {self.cpu_s:.1f} s of CPU a simulated "
                f"participant took before, on {workers} worker(s)"
            )
        else:
            text += "; the time left shows once the first ones finish"
        return text


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.0f} min" if seconds >= 90 else f"{seconds:.0f} s"


# ------------------------------------------------------------------------ the data
def observed_values(folder: str | Path) -> tuple[pd.DataFrame, Protocol]:
    """Per participant × condition, each measure's mean over its trials, from a study folder.

    Reads the ledger's per-trial metrics (``labkit.record.tables.read_study``); the trial
    duration is the recorded ``trial_time_s`` (an import's) or the span of the trial's log
    times (a labkit study's), prompts the recorded prompt count.
    """

    study = read_study(folder)
    trials = study.analysed_trials()
    trials = trials[~trials["practice"].astype(bool)]
    if trials.empty:
        raise SimError(f"{folder}: no complete trials of active participants to fit to")
    columns = {
        "interaction_time_s": "recorded_interaction_time_s",
        "teaching_efficiency": "recorded_teaching_efficiency",
        # the recorded score, whichever distractor measure it is (the fit compares it
        # normalised, so the two games' units do not meet)
        "distractor_score": "distractor_score",
        "trial_time_s": "recorded_trial_time_s",
        "prompt_count": ("recorded_prompt_count", "recorded_prompts"),
    }
    frame = pd.DataFrame({"participant": trials["participant"], "condition": trials["condition"]})
    if "recorded_trial_time_s" not in trials:
        # A labkit study's ledger has each trial's first and last log time (session clock).

        with open_study(folder) as ledger:
            spans = {
                t.id: ((t.last_log_time_ns or 0) - (t.first_log_time_ns or 0)) / 1e9
                for t in ledger.trials()
            }
        trials = trials.assign(recorded_trial_time_s=trials["trial"].map(spans))
    for measure, source in columns.items():
        names = source if isinstance(source, tuple) else (source,)
        found = next((n for n in names if n in trials), None)
        if found is None:
            raise SimError(
                f"{folder}: the trials have no {measure} ({' or '.join(names)}); "
                f"the fit needs {list(FIT_MEASURES)}"
            )
        frame[measure] = pd.to_numeric(trials[found], errors="coerce").to_numpy()
    per = frame.groupby(["participant", "condition"], sort=False).mean().reset_index()
    return per, study.protocol


def simulated_values(records: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """The same table from simulated participants' records, in participant order.

    The records arrive in the order their tasks finished, which differs from run to run on a
    pool; sorting them first makes the moments' sums the same in every run, to the last bit
    (else a parameter that moves nothing gets a Jacobian column of rounding noise).
    """
    rows = []
    for record in sorted(records, key=lambda r: (r["replicate"], r["index"])):
        for trial in record["trials"]:
            if trial["practice"]:
                continue
            rows.append(
                {
                    "participant": f"{record['replicate']}/{record['code']}",
                    "condition": trial["condition"],
                    "interaction_time_s": trial["interaction_time_s"],
                    "teaching_efficiency": trial["teaching_efficiency"],
                    "distractor_score": trial["distractor_score"],
                    "trial_time_s": trial["duration_s"],
                    "prompt_count": trial["prompt_count"],
                }
            )
    frame = pd.DataFrame(rows).astype({m: float for m in FIT_MEASURES})
    return frame.groupby(["participant", "condition"], sort=False).mean().reset_index()


def moments(values: pd.DataFrame, order: Sequence[str]) -> pd.DataFrame:
    """``condition, measure, statistic (mean|sd), value, se, n`` of a per-condition table."""
    data = values.copy()
    grand = float(data[_NORMALISED].mean())
    data[_NORMALISED] = data[_NORMALISED] / grand if grand else np.nan
    rows = []
    for condition in order:
        part = data[data["condition"] == condition]
        for measure in FIT_MEASURES:
            x = part[measure].dropna().to_numpy(dtype=float)
            n = len(x)
            mean = float(x.mean()) if n else math.nan
            sd = float(x.std(ddof=1)) if n > 1 else math.nan
            rows.append((condition, measure, "mean", mean, sd / math.sqrt(n) if n else math.nan, n))
            rows.append(
                (
                    condition,
                    measure,
                    "sd",
                    sd,
                    sd / math.sqrt(2 * (n - 1)) if n > 1 else math.nan,
                    n,
                )
            )
    return pd.DataFrame(rows, columns=["condition", "measure", "statistic", "value", "se", "n"])


#: The floor's share of the typical SE of the same measure and statistic (see floor_se).
FLOOR_SHARE = 0.5


def floor_se(observed: pd.DataFrame) -> pd.DataFrame:
    """The observed moments with every SE raised to at least a floor (``se_raw``, ``floored``).

    A zero SE (every participant the same: no prompt at all in GUI and AR) says the ``n``
    participants agreed, not that the moment is known exactly; as a weight :math:`1/s_j^2`
    it would be infinite, and dropping the moment instead lets a model that is wrong there
    (prompts where the data have none) pay nothing. The floor is

    .. math:: s^{floor} = \\tfrac12 \\sqrt{\\operatorname{mean}_{c:\\,s_c>0} s_c^2}

    half the root-mean-square SE of the same measure and statistic over the conditions where
    people did differ: the nearest estimate of how precisely the measure is known, halved so
    that an agreed moment still weighs more than a typical one. Every SE below it is raised
    to it (a zero one, and one that is zero but for rounding, ≤ 1e-9 of the value). When no
    condition has a positive SE it is :math:`1/n` of the measure's unit (one participant's
    value one unit away, e.g. one prompt a trial). A NaN SE (fewer than 2 participants) stays
    NaN and its moment out of :math:`J`.
    """
    out = observed.copy()
    out["se_raw"] = out["se"]
    out["floored"] = False
    for _, group in out.groupby(["measure", "statistic"], sort=False):
        se = group["se"].to_numpy(dtype=float)
        value = np.abs(group["value"].to_numpy(dtype=float))
        finite = np.isfinite(se)
        positive = finite & (se > _ROUNDING * np.fmax(value, 1.0))
        if positive.any():
            floor = FLOOR_SHARE * float(np.sqrt(np.mean(se[positive] ** 2)))
        else:
            floor = 1.0 / max(float(group["n"].max()), 1.0)
        low = group.index[finite & (se < floor)]
        out.loc[low, "se"] = floor
        out.loc[low, "floored"] = True
    return out


#: An SE this small relative to its moment (or to 1) is zero but for rounding.
_ROUNDING = 1e-9


def moment_count(observed: pd.DataFrame) -> int:
    """The moments in :math:`J`: those with a finite value and a positive (floored) SE."""
    se = observed["se"].to_numpy(dtype=float)
    value = observed["value"].to_numpy(dtype=float)
    return int(np.sum(np.isfinite(value) & np.isfinite(se) & (se > 0)))


# ------------------------------------------------------------------------ the objective
@dataclass
class _Problem:
    protocol: Protocol
    observed: pd.DataFrame
    participants: int
    seed: int
    workers: int | None
    scheduler: str | None
    lower: np.ndarray
    upper: np.ndarray
    names: tuple[str, ...]
    evaluations: int = 0
    history: list[tuple[dict[str, float], float]] = field(default_factory=list)
    #: Called with the number of simulated participants just run or found in the cache.
    on_simulated: Callable[[int, bool], None] | None = None  # (count, found in the cache)
    #: The simulated participants run before (an interrupted fit's), and where new ones go.
    cache: FitCache = field(default_factory=lambda: FitCache(None))

    def spread(self, theta: np.ndarray) -> dict[str, SpreadParam]:
        base = self.protocol.simulated_participant
        k = float(theta[-1])
        out = {}
        for name, p in base.items():
            mean = float(theta[self.names.index(name)]) if name in self.names else p.mean
            out[name] = SpreadParam(mean, p.sd * k, p.min, p.max)
        return out

    def theta_dict(self, theta: np.ndarray) -> dict[str, float]:
        return {
            **{n: float(theta[i]) for i, n in enumerate(self.names)},
            "spread_factor": float(theta[-1]),
        }

    def simulate(self, thetas: Sequence[np.ndarray]) -> list[pd.DataFrame]:
        """Simulated moments for each parameter vector (one simulated study each).

        Common random numbers: participant ``i`` has the same seed under every theta
        (replicate 0 of the fit's seed).
        """
        self.evaluations += len(thetas)
        order = list(self.protocol.condition_ids)
        studies = self.simulate_values([(theta, 0) for theta in thetas], self.participants)
        return [moments(values, order) for values in studies]

    def simulate_values(
        self, studies: Sequence[tuple[np.ndarray, int]], size: int
    ) -> list[pd.DataFrame]:
        """Per participant × condition values of each ``(theta, replicate)`` study of ``size``.

        Replicate 0 is the fit's common random numbers; the bootstrap's studies are
        replicates 1, 2, … (fresh participants). Every participant is looked up in the cache
        first; the others run on the executor, and are cached as they finish.
        """
        pairs = [
            (
                j,
                ParticipantTask(
                    self.protocol.text,
                    FittedParticipants(self.spread(theta)),
                    self.seed,
                    replicate,
                    i,
                ),
            )
            for j, (theta, replicate) in enumerate(studies)
            for i in range(size)
        ]
        owner = {id(task): j for j, task in pairs}
        results: dict[int, list[dict[str, Any]]] = {j: [] for j in range(len(studies))}
        todo = []
        for j, task in pairs:
            found = self.cache.get(task)
            if found is None:
                todo.append(task)
            else:
                results[j].append(found)
        self._simulated(len(pairs) - len(todo), found=True)

        def finished(task: ParticipantTask, result: dict[str, Any]) -> None:
            self.cache.put(task, result)
            results[owner[id(task)]].append(result)
            self._simulated(1)

        if todo:
            with open_executor(self.scheduler, workers=self.workers) as factory:
                run_tasks(todo, run_participant_task, factory, finished)
        return [simulated_values(results[j]) for j in range(len(studies))]

    def _simulated(self, count: int, *, found: bool = False) -> None:
        if count and self.on_simulated is not None:
            self.on_simulated(count, found)

    def objective(self, simulated: pd.DataFrame, observed: pd.DataFrame | None = None) -> float:
        obs = self.observed if observed is None else observed
        return float(np.nansum(self.terms(simulated, obs)))

    def terms(
        self,
        simulated: pd.DataFrame,
        observed: pd.DataFrame,
        weights: pd.DataFrame | None = None,
    ) -> np.ndarray:
        """:math:`J`'s terms of ``simulated`` against ``observed``.

        ``weights`` (default ``observed``) gives each moment's :math:`s_j` and ``n``: the
        bootstrap compares two simulated tables with the observed study's weights.
        """
        w = observed if weights is None else weights
        n = w["n"].to_numpy(dtype=float)
        se2 = w["se"].to_numpy(dtype=float) ** 2 * (1.0 + n / self.participants)
        diff = simulated["value"].to_numpy(dtype=float) - observed["value"].to_numpy(dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            terms = np.where(se2 > 0, diff * diff / se2, np.nan)
        return terms


def _fit(problem: _Problem, budget: int, seed: int) -> tuple[np.ndarray, float]:
    from scipy.optimize import minimize
    from scipy.stats import qmc

    lower, upper = problem.lower, problem.upper
    dim = len(lower)
    n_init = max(1, budget // 2)
    unit = qmc.LatinHypercube(d=dim, seed=np.random.default_rng(seed)).random(n_init)
    starts = [lower + u * (upper - lower) for u in unit]
    scores = [problem.objective(m) for m in problem.simulate(starts)]
    for theta, score in zip(starts, scores, strict=True):
        problem.history.append((problem.theta_dict(theta), score))
    best = int(np.nanargmin(scores))
    x0 = (starts[best] - lower) / (upper - lower)
    remaining = budget - n_init
    if remaining <= 0:
        return starts[best], scores[best]

    def f(u: np.ndarray) -> float:
        theta = lower + np.clip(u, 0.0, 1.0) * (upper - lower)
        score = problem.objective(problem.simulate([theta])[0])
        problem.history.append((problem.theta_dict(theta), score))
        return score

    result = minimize(
        f,
        x0,
        method="Nelder-Mead",
        bounds=[(0.0, 1.0)] * dim,
        options={
            "maxfev": remaining,
            "initial_simplex": _simplex(x0),
            "xatol": 1e-3,
            "fatol": 1e-3,
        },
    )
    theta = lower + np.clip(result.x, 0.0, 1.0) * (upper - lower)
    if result.fun <= scores[best]:
        return theta, float(result.fun)
    return starts[best], scores[best]


def _simplex(x0: np.ndarray, step: float = 0.15) -> np.ndarray:
    """A Nelder–Mead start simplex of ``step`` of each range around ``x0``, inside the box."""
    points = [x0]
    for i in range(len(x0)):
        p = x0.copy()
        p[i] = p[i] + step if p[i] + step <= 1.0 else p[i] - step
        points.append(p)
    return np.array(points)


def _jacobian(problem: _Problem, theta: np.ndarray, base: pd.DataFrame) -> np.ndarray:
    """:math:`G_{ji} = \\partial \\tilde m_j / \\partial \\theta_i` by forward differences
    (a step of 5 % of each range, backward at the upper bound); moments × parameters."""
    lower, upper = problem.lower, problem.upper
    h = 0.05 * (upper - lower)
    shifted = []
    for i in range(len(theta)):
        t = theta.copy()
        t[i] = t[i] + h[i] if t[i] + h[i] <= upper[i] else t[i] - h[i]
        shifted.append(t)
    columns = []
    for t, sim in zip(shifted, problem.simulate(shifted), strict=True):
        step = t - theta
        i = int(np.flatnonzero(step)[0])
        columns.append((sim["value"].to_numpy() - base["value"].to_numpy()) / step[i])
    return np.column_stack(columns)


def _whole_range(
    problem: _Problem, theta: np.ndarray, jacobian: np.ndarray, se: np.ndarray
) -> dict[int, float]:
    """For each parameter whose Jacobian column is flat (:func:`flat_columns`), the moments'
    change in SEs between its range's two ends, the others at the estimate: two simulated
    studies each (see :mod:`labkit.design.identification`, "no local slope")."""
    lower, upper = problem.lower, problem.upper
    flat = flat_columns(jacobian, se, lower, upper)
    ends = []
    for i in flat:
        for bound in (lower[i], upper[i]):
            t = theta.copy()
            t[i] = bound
            ends.append(t)
    sims = problem.simulate(ends) if ends else []
    return {
        i: moment_shift(
            sims[2 * k]["value"].to_numpy(), sims[2 * k + 1]["value"].to_numpy(), jacobian, se
        )
        for k, i in enumerate(flat)
    }


#: Simulated studies per fitted parameter in the default budget (the spread factor counted).
BUDGET_PER_PARAMETER = 50
#: Bootstrap studies for J's null distribution (p resolves to 1/40).
BOOTSTRAP = 39
#: Folds of the held-out check.
FOLDS = 5


def default_budget(parameters: int) -> int:
    """:data:`BUDGET_PER_PARAMETER` simulated studies per fitted parameter."""
    return BUDGET_PER_PARAMETER * parameters


def _column(measure: str) -> str | None:
    """The fit table's column of a plan measure (``None``: the fit does not simulate it)."""
    if measure in DISTRACTOR_MEASURES:
        return _NORMALISED
    return measure if measure in FIT_MEASURES else None


def _holds(values: pd.DataFrame, hypothesis: Hypothesis) -> bool | None:
    """Whether a study's mean per-participant difference is in the hypothesis's direction."""
    column = _column(hypothesis.measure)
    if column is None:
        return None
    table = values.pivot_table(index="participant", columns="condition", values=column)
    if hypothesis.lower not in table or hypothesis.higher not in table:
        return None
    d = (table[hypothesis.higher] - table[hypothesis.lower]).dropna()
    return bool(len(d) and d.mean() > 0)


def directions(
    observed: pd.DataFrame, studies: Sequence[pd.DataFrame], plan: AnalysisPlan
) -> tuple[Direction, ...]:
    """Each hypothesis of ``plan``: in what share of the simulated ``studies`` it holds."""
    out = []
    for h in plan.hypotheses:
        found = [_holds(values, h) for values in studies]
        counted = [x for x in found if x is not None]
        rate = sum(counted) / len(counted) if counted else math.nan
        out.append(Direction(h.text, h.measure, rate, _holds(observed, h)))
    return tuple(out)


def fit_model(
    study: str | Path,
    *,
    budget: int | None = None,
    seed: int = 0,
    participants: int | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    out: Path | None = None,
    folds: int = FOLDS,
    bootstrap: int = BOOTSTRAP,
    protocol: Protocol | None = None,
    on_progress: Callable[[int, int, int], None] | None = None,
    on_plan: Callable[[FitPlan], None] | None = None,
) -> FitResult:
    """Fit the simulated participant to the study at ``study`` (see the module docstring).

    Parameters
    ----------
    study : path-like
        A study folder (an imported one, or any labkit study).
    budget : int, optional
        Simulated studies for the main fit (default :func:`default_budget`: 50 per fitted
        parameter); each held-out fold's fit gets ``budget // folds`` (at least 2), the
        standard errors one per parameter more.
    seed : int
        Seeds the optimiser and the simulated participants.
    participants : int, optional
        Simulated participants per simulated study (default: as many as the study has).
    workers, scheduler :
        Where the simulations run (:func:`labkit.design.executor.open_executor`).
    out : Path, optional
        Write the parameters file here, and keep every simulated participant in the folder
        beside it (:func:`labkit.design.fit_cache.cache_folder`, ``params.fit/``): the same
        call again after an interruption resumes (:mod:`labkit.design.fit_cache`).
    folds : int
        Folds of the held-out check (0: none; capped at half the participants, so that each
        held-out part has 2, :func:`labkit.design.validation.folds`).
    bootstrap : int
        Studies of the observed size simulated at the estimate for J's null distribution
        and the directions (at least 1).
    protocol : Protocol, optional
        The protocol to simulate (default: the study's own, as recorded). It must have the
        study's conditions; its ``simulated_participant`` is the fit's start and box.
    on_progress : callable, optional
        ``on_progress(done, planned, found)`` simulated participants of all stages, after
        each one and after those found done in the cache (``found`` of ``done``, so a
        resumed fit's time left goes by the ones it simulates).
    on_plan : callable, optional
        Called once, before any simulation, with the :class:`FitPlan` (what the budget costs).
    """
    per, recorded = observed_values(study)
    protocol = recorded if protocol is None else protocol
    if set(protocol.condition_ids) != set(recorded.condition_ids):
        raise SimError(
            f"--protocol {protocol.id} has conditions {list(protocol.condition_ids)}"
            f" but the study was run with {list(recorded.condition_ids)}; the fit "
            f"matches moments per condition, so give a protocol with the same "
            f"condition ids"
        )
    return fit_values(
        per,
        protocol,
        study=str(study),
        budget=budget,
        seed=seed,
        participants=participants,
        workers=workers,
        scheduler=scheduler,
        out=out,
        folds=folds,
        bootstrap=bootstrap,
        on_progress=on_progress,
        on_plan=on_plan,
    )


def fit_values(
    per: pd.DataFrame,
    protocol: Protocol,
    *,
    study: str,
    budget: int | None = None,
    seed: int = 0,
    participants: int | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    out: Path | None = None,
    folds: int = FOLDS,
    bootstrap: int = BOOTSTRAP,
    on_progress: Callable[[int, int, int], None] | None = None,
    on_plan: Callable[[FitPlan], None] | None = None,
) -> FitResult:
    """:func:`fit_model` on a table of observed values (:func:`observed_values`'s).

    ``study`` names where they came from (in the parameters file).
    """
    if bootstrap < 1:
        raise SimError(f"--bootstrap must be at least 1 simulated study; got {bootstrap}")
    if folds < 0:
        raise SimError(f"--folds must be 0 (no held-out check) or more; got {folds}")
    order = list(protocol.condition_ids)
    codes = sorted(per["participant"].unique())
    size = participants or len(codes)
    spreads = protocol.simulated_participant
    names = fitted_names(protocol)
    all_names = (*names, "spread_factor")
    budget = default_budget(len(all_names)) if budget is None else budget
    if budget < 2:
        raise SimError(f"--budget must be at least 2 simulated studies; got {budget}")
    lower = np.array([spreads[n].min for n in names] + [_SPREAD_RANGE[0]])
    upper = np.array([spreads[n].max for n in names] + [_SPREAD_RANGE[1]])

    splits = folds_of(codes, folds, seed) if folds and len(codes) >= 4 else []
    fold_budget = max(2, budget // max(len(splits), 1))
    cache = FitCache(None if out is None else cache_folder(Path(out)))
    plan = FitPlan.of(
        budget,
        len(all_names),
        size,
        cache,
        bootstrap=bootstrap,
        observed=len(codes),
        folds=len(splits),
        fold_budget=fold_budget,
    )
    if on_plan is not None:
        on_plan(plan)
    planned = [plan.participants]  # an upper bound, lowered as stages turn out smaller
    done, found = [0], [0]

    def simulated(count: int, from_cache: bool = False) -> None:
        done[0] += count
        found[0] += count if from_cache else 0
        if on_progress is not None:
            on_progress(done[0], max(planned[0], done[0]), found[0])

    def problem_for(rows: pd.DataFrame) -> _Problem:
        return _Problem(
            protocol,
            floor_se(moments(rows, order)),
            size,
            seed,
            workers,
            scheduler,
            lower,
            upper,
            names,
            on_simulated=simulated,
            cache=cache,
        )

    main = problem_for(per)
    simulated(0)  # shown at once: the first batch (the Latin hypercube) takes a while
    theta, score = _fit(main, budget, seed)
    best_sim = main.simulate([theta])[0]
    jacobian = _jacobian(main, theta, best_sim)
    n_obs = len(codes)
    observed_se = main.observed["se"].to_numpy(dtype=float)
    whole_range = _whole_range(main, theta, jacobian, observed_se)
    planned[0] -= 2 * (len(all_names) - len(whole_range)) * size  # the checks not needed
    status = identify(
        all_names,
        theta,
        lower,
        upper,
        jacobian,
        observed_se,
        1.0 + n_obs / size,
        whole_range=whole_range,
    )
    table = main.observed[["condition", "measure", "statistic", "n"]].copy()
    table["observed"] = main.observed["value"]
    table["observed_se"] = main.observed["se_raw"]
    table["se_used"] = main.observed["se"]
    table["simulated"] = best_sim["value"].to_numpy()
    scale = table["se_used"] * np.sqrt(1.0 + table["n"] / size)
    table["z"] = ((table["simulated"] - table["observed"]) / scale).where(scale > 0)

    # J's null distribution: studies of the observed size at the estimate, fresh participants.
    boot = main.simulate_values([(theta, b + 1) for b in range(bootstrap)], n_obs)
    null = [float(np.nansum(main.terms(moments(v, order), best_sim, main.observed))) for v in boot]
    j_percentile, j_p = bootstrap_p(score, null)

    held_rows = []
    fold_fits: list[tuple[list[str], list[str], pd.DataFrame]] = []
    held_null = np.zeros(bootstrap)
    for k, (train, test) in enumerate(splits):
        part = problem_for(per[per["participant"].isin(train)])
        theta_k, _ = _fit(part, fold_budget, seed + 1 + k)
        sim_k = part.simulate([theta_k])[0]
        test_obs = floor_se(moments(per[per["participant"].isin(test)], order))
        held_terms = part.terms(sim_k, test_obs)
        fold_fits.append((train, test, sim_k))
        held_rows.append(
            {
                "fold": k + 1,
                "test": ", ".join(test),
                "train_j": float(np.nansum(part.terms(sim_k, part.observed))),
                "heldout_j": float(np.nansum(held_terms)),
                "moments": int(np.isfinite(held_terms).sum()),
            }
        )
        # The fold's null: studies of the test's size (the bootstrap studies' first
        # participants) against the estimate's moments, with the test's weights.
        held_null += np.array(
            [
                np.nansum(main.terms(moments(_first(v, len(test)), order), best_sim, test_obs))
                for v in boot
            ]
        )
    held = pd.DataFrame(held_rows, columns=["fold", "test", "train_j", "heldout_j", "moments"])
    heldout_j = float(held["heldout_j"].mean()) if len(held) else math.nan
    h_percentile, h_p = (
        bootstrap_p(heldout_j, (held_null / len(splits)).tolist())
        if splits
        else (math.nan, math.nan)
    )
    validation = Validation(
        moments=moment_count(main.observed),
        j=score,
        j_p=j_p,
        j_percentile=j_percentile,
        bootstrap=bootstrap,
        heldout_j=heldout_j,
        heldout_p=h_p,
        heldout_percentile=h_percentile,
        folds=len(splits),
        directions=directions(per, boot, protocol.analysis),
    )
    messages = _unreproduced(table, order, _Reach(jacobian, theta, lower, upper, all_names))
    result = FitResult(
        protocol.id,
        main.theta_dict(theta),
        {s.name: s.se for s in status},
        score,
        main.evaluations,
        table,
        held,
        main.history,
        main.spread(theta),
        messages,
        protocol.sha256,
        identification=status,
        validation=validation,
        bootstrap_j=null,
        fold_budget=fold_budget if splits else 0,
        budget=budget,
        folds=fold_fits,
    )
    if out is not None:
        write_sim_params(
            out,
            result.spread,
            protocol_id=protocol.id,
            fit={
                "method": "simulated method of moments (see labkit.design.fit)",
                "study": study,
                "protocol_sha256": protocol.sha256,
                "protocol_path": str(protocol.path) if protocol.path else None,
                "budget": budget,
                "seed": seed,
                "simulated_participants_per_study": size,
                "objective": score,
                "moments": validation.moments,
                "floored_moments": int(main.observed["floored"].sum()),
                "evaluations": main.evaluations,
                "estimate": result.estimate,
                "stderr": result.stderr,
                "identification": {s.name: f"{s.status}: {s.reason}" for s in status},
                "validation": validation.to_json(),
            },
        )
    if on_progress is not None:  # the plan was an upper bound (Nelder–Mead may stop sooner)
        on_progress(done[0], done[0], found[0])
    return result


def _first(values: pd.DataFrame, count: int) -> pd.DataFrame:
    """The rows of a study's first ``count`` participants (in participant order)."""
    keep = list(dict.fromkeys(values["participant"]))[:count]
    return values[values["participant"].isin(keep)]


#: What moves each measure in the model, named when no fitted parameter can close a gap.
MECHANISMS = {
    "interaction_time_s": "how long it teaches: until the AR overlay looks confident "
    "(confidence_threshold) or for its guess (teach_guess_s), stepping in "
    "after glances, answering prompts (prompt_answer_s), at most "
    "teach_effort_s a trial when the protocol bounds the effort",
    "teaching_efficiency": "belief gained per second of teaching: the robot's inference (the "
    "protocol's beta and alpha) and how well the input points at the "
    "goal (rationality)",
    "distractor_score": "time on the screen (glance rates and durations, time spent teaching) "
    "and distractor_skill",
    "trial_time_s": "the robot's speed and assistance (the protocol) and how soon the belief "
    "points at the true goal",
    "prompt_count": "the robot's criticality and refractory period (the protocol); the "
    "participant only answers prompts",
}


#: The same for the need-driven participant (:mod:`labkit.sim.need_driven`).
NEED_DRIVEN_MECHANISMS = {
    "interaction_time_s": "bouts of input: when they start (first_input_s, the needs it sees: "
    "a wrong heading (wrong_way_hazard_hz), a low shown belief (low_belief_threshold; a low "
    "GUI bar at low_bar_hazard_hz), the GUI's alert (gui_alert_latency_s), a stop), how long "
    "they last (bout_s) and the gap between (gap_s); with the wristband, how often it waits "
    "for a prompt (wristband_reliance) and how soon it answers one (prompt_latency_s)",
    "teaching_efficiency": "belief gained per second of input: the robot's inference (the "
    "tasks' beta, alpha) and which axis a bout pushes (single_axis_fraction, the shown belief)",
    "distractor_score": "time on the screen: time spent teaching, glances at the robot "
    "(glance_rate_hz, fewer with the wristband by wristband_reliance), and distractor_skill",
    "trial_time_s": "the robot's speed and assistance (the protocol) and how soon the belief "
    "points at the true goal",
    "prompt_count": "the robot's criticality and prompt rule (the protocol); the participant "
    "only answers prompts",
}


@dataclass(frozen=True)
class _Reach:
    """How far the fitted parameters can move a moment, by the Jacobian at the estimate.

    A gap :math:`d = \\hat m_j - \\tilde m_j` closes, to first order, by moving one
    parameter alone by :math:`d / G_{ji}`; it can when that stays inside the parameter's range.
    """

    jacobian: np.ndarray
    theta: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    names: tuple[str, ...]

    def closers(self, gradient: np.ndarray, gap: float) -> tuple[list[str], list[str]]:
        """(parameters that could close ``gap`` alone in range, those that move it at all)."""
        able, moving = [], []
        for i, name in enumerate(self.names):
            g = float(gradient[i])
            if not math.isfinite(g) or g == 0.0:
                continue
            moving.append(name)
            target = self.theta[i] + gap / g
            if self.lower[i] <= target <= self.upper[i]:
                able.append(name)
        return able, moving

    def diagnosis(self, measure: str, gradient: np.ndarray, gap: float) -> str:
        """Whether a fitted parameter could close the gap, else which mechanism is missing."""
        if not np.isfinite(gradient).any():
            return "not diagnosed: the simulated moment was not computable near the estimate"
        able, moving = self.closers(gradient, gap)
        need_driven = any(n in NEED_DRIVEN_FITTED and n not in FITTED for n in self.names)
        mechanisms = NEED_DRIVEN_MECHANISMS if need_driven else MECHANISMS
        model = f"the model's mechanisms for {measure}: {mechanisms[measure]}"
        if able:
            return (
                f"{', '.join(able)} could close it alone within range, so the fit traded "
                f"it for other moments"
            )
        if not moving:
            return (
                f"no fitted parameter moves it, so a mechanism outside the fitted ones "
                f"is missing ({model})"
            )
        return (
            f"{', '.join(moving)} move it, but none far enough within its range, so a "
            f"mechanism is missing ({model})"
        )


def _unreproduced(
    table: pd.DataFrame,
    order: Sequence[str],
    reach: _Reach | None = None,
) -> list[str]:
    """Effects of the study the fitted model does not reproduce, in words, each with why.

    With ``reach`` (the fit's Jacobian), each says whether some fitted parameter could close
    the gap within its range (the fit traded it against other moments) or none can (a
    mechanism is missing, and which measure's mechanisms it belongs to).
    """
    means = table[table["statistic"] == "mean"]
    rows = {
        key: j
        for j, key in enumerate(
            zip(table["condition"], table["measure"], table["statistic"], strict=True)
        )
    }
    notes = []
    for measure in FIT_MEASURES:
        part = means[means["measure"] == measure].set_index("condition")
        if part.empty or part["observed"].isna().all() or part["simulated"].isna().all():
            continue
        lower_is_better = measure in ("interaction_time_s", "trial_time_s")
        obs_best = part["observed"].idxmin() if lower_is_better else part["observed"].idxmax()
        sim_best = part["simulated"].idxmin() if lower_is_better else part["simulated"].idxmax()
        if obs_best != sim_best:
            note = (
                f"{measure}: the study's best condition is {obs_best}, the fitted "
                f"model's is {sim_best}"
            )
            if reach is not None:
                a, b = rows[(obs_best, measure, "mean")], rows[(sim_best, measure, "mean")]
                gap = float(
                    (part.loc[obs_best, "observed"] - part.loc[sim_best, "observed"])
                    - (part.loc[obs_best, "simulated"] - part.loc[sim_best, "simulated"])
                )
                note += " — " + reach.diagnosis(measure, reach.jacobian[a] - reach.jacobian[b], gap)
            notes.append(note)
        off = part[part["z"].abs() > 3] if "z" in part else part.iloc[0:0]
        for condition, row in off.iterrows():
            note = (
                f"{measure} in {condition}: observed {row['observed']:.3g}, "
                f"simulated {row['simulated']:.3g} (z = {row['z']:.1f})"
            )
            if reach is not None:
                j = rows[(condition, measure, "mean")]
                note += " — " + reach.diagnosis(
                    measure, reach.jacobian[j], float(row["observed"] - row["simulated"])
                )
            notes.append(note)
    return notes

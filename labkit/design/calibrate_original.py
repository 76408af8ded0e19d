"""The original study's physics, measured from its raw logs (``protocols/CALIBRATION-original.md``).

``protocols/mullen2021-original.yaml`` states the robot's speed law, the human's
full-deflection speed, the goal tolerance, the belief's rationality β and the scripted
certainty of ``sorting_certain``. This module measures each of them from the authors' logged
rows (``../shared/datasets/mullen2021/users``), so the protocol's numbers can be reproduced::

    python -m labkit.design.calibrate_original /work/shared/datasets/mullen2021/users

Every measurement reads the rows as the authors' loop wrote them (one row per 0.1 s:
``[t, joints, pose, goals, a_h, a_star, a_r, belief, cost, flags...]``, ``users/README.md``);
a_h is in the authors' joystick units (each axis in [-1, 1]) and is converted to m/s with the
original code's ``action_scale`` of 0.05 m/s (tasks 1 and 3), the unit
:data:`LOGGED_ACTION_UNIT_MPS` the importer records it in.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from labkit.record.importers.mullen2021 import (
    CONDITIONS,
    LOGGED_ACTION_UNIT_MPS,
    TASKS,
    load_pickle,
)

__all__ = [
    "Calibration",
    "LoggedTrial",
    "PeopleMeasures",
    "calibrate",
    "fit_beta",
    "forgetting_confusion",
    "gain_matched_beta",
    "input_bouts",
    "logged_trials",
    "main",
    "people_measures",
    "scripted_belief",
    "start_motion_s",
]

FloatArray = NDArray[np.float64]

#: The authors' test for "the joystick was used" (their analysis script), authors' units.
USED = 0.01
#: The tasks whose logged belief is a Bayesian update of position input, which β is fitted
#: to. Placing's is not: teleop_task1.py adds a position posterior and an orientation
#: posterior and normalises the sum, so no single update of labkit's form reproduces it.
BETA_TASKS = ("avoiding", "sorting", "forgetting")
#: What labkit's update measures the logged input against, as the original code did
#: (``teleop_task1-3.py``: ``exp(-BETA cost_to_go(s, a_h)) / exp(-BETA cost_to_go(s, 0))``):
#: the protocol's ``autonomy.belief_normaliser``. Its rows fit better without eqs. 3-4's regret
#: term (:attr:`Calibration.beta_optimal_action` is the same fit with it).
NORMALISER = "no_action"
#: The true goal's index per source folder (the authors' analysis script).
TRUE_GOAL = {"task1": 5, "task2": 2, "task3": 3}


@dataclass(frozen=True)
class LoggedTrial:
    """One logged trial as arrays (positions only: the first three pose components)."""

    user: str
    condition: str
    task: str
    t: FloatArray  # (T,) s
    position: FloatArray  # (T, 3) m
    goals: FloatArray  # (T, G, 3) m, each goal's logged target position
    a_h: FloatArray  # (T, D) authors' units
    a_star: FloatArray  # (T, G, D) the robot's per-goal action, m/s
    a_r: FloatArray  # (T, D) m/s
    belief: FloatArray  # (T, G)
    flags: NDArray[np.bool_]  # (T, F) the haptic prompts' trigger flags (users/README.md)
    cost: FloatArray  # (T,) the original code's criticality C (m; its GUI's alert: C > sigma)

    @property
    def true_goal(self) -> int:
        """Index of the true goal."""
        folder = next(f for (f, _), task in TASKS.items() if task == self.task)
        return TRUE_GOAL[folder]


def logged_trials(
    users: Path, *, participants: Sequence[str] | None = None, tasks: Sequence[str] | None = None
) -> Iterator[LoggedTrial]:
    """The logged trials of the numbered participants (``userN``), optionally a subset."""
    folders = sorted(
        (p for p in users.iterdir() if p.is_dir() and p.name[4:].isdigit()),
        key=lambda p: int(p.name[4:]),
    )
    for folder in folders:
        if participants is not None and folder.name not in participants:
            continue
        for method, condition in CONDITIONS.items():
            for (source, prior), task in TASKS.items():
                if tasks is not None and task not in tasks:
                    continue
                name = f"data_method_{method}" + (f"_prior_{prior}" if prior else "") + ".pkl"
                rows = load_pickle(folder / source / name)
                if not isinstance(rows, list):
                    raise ValueError(f"{folder / source / name}: expected a list of rows")
                yield LoggedTrial(
                    folder.name,
                    condition,
                    task,
                    np.array([float(r[0]) for r in rows]),
                    np.array([np.asarray(r[2], float)[:3] for r in rows]),
                    np.array([[np.asarray(g, float)[:3] for g in r[3]] for r in rows]),
                    np.array([np.asarray(r[4], float) for r in rows]),
                    np.array([np.asarray(r[5], float) for r in rows]),
                    np.array([np.asarray(r[6], float) for r in rows]),
                    np.array([np.asarray(r[7], float) for r in rows]),
                    np.array([[bool(x) for x in r[9:]] for r in rows], dtype=bool),
                    np.array([float(r[8]) for r in rows]),
                )


def _velocities(trial: LoggedTrial) -> tuple[FloatArray, NDArray[np.bool_]]:
    """The realised end-effector velocity between consecutive rows (m/s), and its row mask."""
    dt = np.diff(trial.t)
    v = np.diff(trial.position, axis=0) / dt[:, None]
    return v, dt > 0


def _evidence_per_beta(
    s: FloatArray,
    goals: FloatArray,
    a_h_mps: FloatArray,
    horizon: float,
    max_speed: float,
    normaliser: str = NORMALISER,
) -> FloatArray:
    """labkit's log-likelihood of ``a_h`` per unit β, per goal (kernel.infer's update).

    :math:`L_g = 2\\Delta\\, d_g \\cdot a_h - \\rho_g`, with :math:`d_g = g - s`,
    :math:`\\rho_g = m_g (2 r_g - m_g)`, :math:`m_g = \\min(r_g, \\Delta v_{max})`, or without
    :math:`\\rho_g` for the ``"no_action"`` normaliser: so
    :math:`\\log b'(g) = \\log b(g) + \\beta L_g - \\log Z`.
    """
    d = goals - s
    along = 2.0 * horizon * (d @ a_h_mps)
    if normaliser == "no_action":
        return along  # type: ignore[no-any-return]
    r = np.linalg.norm(d, axis=1)
    m = np.minimum(r, horizon * max_speed)
    return along - m * (2.0 * r - m)  # type: ignore[no-any-return]


@dataclass(frozen=True)
class BetaFit:
    """β per logged row fitted by least squares to the logged belief changes."""

    beta: float
    rows: int
    correlation: float
    rms_log_error: float

    def __str__(self) -> str:
        return (
            f"beta {self.beta:.4g} per row over {self.rows} rows "
            f"(correlation {self.correlation:.2f}, rms log-belief error {self.rms_log_error:.3f})"
        )


def _learning_rows(
    trials: Sequence[LoggedTrial], *, horizon: float, max_speed: float, normaliser: str
) -> Iterator[tuple[LoggedTrial, NDArray[np.bool_], FloatArray, FloatArray, FloatArray]]:
    """The rows :func:`belief_change_rows` counts: ``(trial, alive, b0, b1, L)`` with ``L``
    labkit's evidence per β of the row's input, per goal (all goals)."""
    for trial in trials:
        for k in range(1, len(trial.t)):
            b0, b1 = trial.belief[k - 1], trial.belief[k]
            a_h = trial.a_h[k]
            if np.linalg.norm(a_h) <= USED:
                continue
            alive = b0 > 1e-12
            if not np.array_equal(alive, b1 > 1e-12) or alive.sum() < 2:
                continue
            if abs(b0.sum() - 1.0) > 1e-6 or abs(b1.sum() - 1.0) > 1e-6:
                continue
            # Placing's belief mixes position and orientation; the position evidence only.
            lik = _evidence_per_beta(
                trial.position[k],
                trial.goals[k],
                a_h[:3] * LOGGED_ACTION_UNIT_MPS,
                horizon,
                max_speed,
                normaliser,
            )
            yield trial, alive, b0, b1, lik


def gain_matched_beta(
    trials: Sequence[LoggedTrial],
    *,
    horizon: float,
    max_speed: float,
    normaliser: str = NORMALISER,
) -> tuple[float, float, int]:
    """β at which labkit's update of the logged input gains the logged belief in the true goal.

    Over the rows of :func:`belief_change_rows`, the logged gain is
    :math:`G = \\sum_k (b_k(g^*) - b_{k-1}(g^*))`, and labkit's from each row's logged
    belief, state and input :math:`\\hat G(\\beta) = \\sum_k (b'_k(g^*; \\beta) -
    b_{k-1}(g^*))`, :math:`\\log b'(g) = \\log b_{k-1}(g) + \\beta L_g - \\log Z`.
    :math:`\\hat G` grows with β where the input leads toward the true goal; the root of
    :math:`\\hat G(\\beta) = G` is found by bisection on [0, 100]. Returns ``(β, G per row,
    rows)``; β NaN when no β in the range gains as much. The least-squares β
    (:func:`fit_beta`) weighs every goal's change; this one the quantity a teaching
    efficiency is made of.
    """
    rows = [
        (alive, b0, b1, lik, trial.true_goal)
        for trial, alive, b0, b1, lik in _learning_rows(
            trials, horizon=horizon, max_speed=max_speed, normaliser=normaliser
        )
    ]
    if not rows:
        return math.nan, math.nan, 0
    logged = sum(float(b1[g] - b0[g]) for _, b0, b1, _, g in rows)

    def gained(beta: float) -> float:
        total = 0.0
        for alive, b0, _, lik, g in rows:
            log_b = np.where(alive, np.log(np.where(alive, b0, 1.0)) + beta * lik, -np.inf)
            post = np.exp(log_b - log_b.max())
            total += float(post[g] / post.sum() - b0[g])
        return total

    lo, hi = 0.0, 100.0
    if gained(hi) < logged:
        return math.nan, logged / len(rows), len(rows)
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gained(mid) < logged else (lo, mid)
    return 0.5 * (lo + hi), logged / len(rows), len(rows)


def belief_change_rows(
    trials: Sequence[LoggedTrial],
    *,
    horizon: float,
    max_speed: float,
    normaliser: str = NORMALISER,
) -> tuple[FloatArray, FloatArray]:
    """Centred logged log-belief changes and labkit's evidence per β, stacked over goals.

    A row counts when its a_h is used (‖a_h‖ > 0.01 authors' units), the goals it has not
    ruled out are the same before and after (a scripted reset — a prior set, certainty, the
    Forgetting manipulation — changes which goals are at 0 or moves the belief without
    input, and is excluded), and both beliefs sum to 1 (the Forgetting manipulation's rows do
    not). Entries at 0 take no part.
    """
    changes, evidence = [], []
    for _, alive, b0, b1, evidence_all in _learning_rows(
        trials, horizon=horizon, max_speed=max_speed, normaliser=normaliser
    ):
        lik = evidence_all[alive]
        dl = np.log(b1[alive]) - np.log(b0[alive])
        changes.append(dl - dl.mean())
        evidence.append(lik - lik.mean())
    if not changes:
        return np.zeros(0), np.zeros(0)
    return np.concatenate(changes), np.concatenate(evidence)


def fit_beta(
    trials: Sequence[LoggedTrial],
    *,
    horizon: float,
    max_speed: float,
    normaliser: str = NORMALISER,
) -> BetaFit:
    """β of labkit's belief update per logged row, by least squares on the logged changes.

    With :math:`y` the centred logged change of :math:`\\log b` and :math:`x` labkit's
    centred log-likelihood per unit β (:func:`belief_change_rows`), stacked over rows and
    goals, :math:`\\hat\\beta = \\sum x y / \\sum x^2` (the centring removes the normaliser).
    """
    y, x = belief_change_rows(trials, horizon=horizon, max_speed=max_speed, normaliser=normaliser)
    if x.size == 0 or not np.any(x):
        return BetaFit(math.nan, 0, math.nan, math.nan)
    beta = float(x @ y / (x @ x))
    corr = float(np.corrcoef(x, y)[0, 1])
    rms = float(np.sqrt(np.mean((y - beta * x) ** 2)))
    return BetaFit(beta, int(np.count_nonzero(x)), corr, rms)


def loop_iterations_per_row(trials: Sequence[LoggedTrial]) -> FloatArray:
    """How many of the original loop's own belief updates each logged row holds.

    The original update (teleop_task3.py, task 3 priors A and C: β = 0.05, a_h scaled by 0.4
    in the cost, a Euclidean cost-to-go) is :math:`\\log b'(g) = \\log b(g) - \\beta
    (\\lVert s + 0.4 a_h - g \\rVert - \\lVert s - g \\rVert)` per iteration; the logged change
    over one row, regressed on one iteration's, gives the number of iterations per row.
    """
    counts = []
    for trial in trials:
        for k in range(1, len(trial.t)):
            b0, b1, a_h = trial.belief[k - 1], trial.belief[k], trial.a_h[k]
            if np.linalg.norm(a_h) <= USED or b0.min() < 1e-6 or b1.min() < 1e-6:
                continue
            s, goals = trial.position[k], trial.goals[k]
            step = -0.05 * (
                np.linalg.norm(s + 0.4 * a_h - goals, axis=1) - np.linalg.norm(s - goals, axis=1)
            )
            dl = np.log(b1) - np.log(b0)
            step, dl = step - step.mean(), dl - dl.mean()
            if step @ step > 1e-12:
                counts.append(float(dl @ step / (step @ step)))
    return np.array(counts)


@dataclass(frozen=True)
class Calibration:
    """What :func:`calibrate` measured (see :func:`report` for the text)."""

    trials: int
    per_goal_cap_mps: dict[str, float]
    free_speed_mps: list[tuple[float, float, float, int]]  # (from m, to m, median m/s, rows)
    assistance_norm_mps: tuple[float, float]  # median, p90 of logged ||a_r|| when far
    gains: dict[str, tuple[float, float]]  # task -> (m/s per a_h unit, share of a_r realised)
    final_distance_m: tuple[float, float, float]  # min, median, max
    beta: BetaFit
    beta_by_task: dict[str, BetaFit]
    iterations_per_row: tuple[float, float, float]  # p25, median, p75
    certainty_effort_s: tuple[float, float, float, int]  # min, median, max, trials
    people: PeopleMeasures
    scripted_belief: ScriptedBeliefMeasure | None = None
    forgetting: ForgettingMeasure | None = None
    start_motion: tuple[float, float, float, int] | None = None  # min, median, max s; trials
    per_goal_error_mps: float | None = None  # max ||logged a_r - sum_g b(g) a*_g||
    #: task -> (gain-matched β, logged gain per row, rows): :func:`gain_matched_beta`
    beta_gain_by_task: dict[str, tuple[float, float, int]] = field(default_factory=dict)
    #: :attr:`beta` and :attr:`beta_by_task` with eqs. 3-4's normaliser (the optimal action),
    #: for comparison.
    beta_optimal_action: dict[str, BetaFit] = field(default_factory=dict)

    def report(self) -> str:
        """The numbers as text."""
        lines = [f"{self.trials} logged trials"]
        caps = ", ".join(f"{k} {v:.4f}" for k, v in self.per_goal_cap_mps.items())
        lines.append(f"robot's per-goal action a* = clip(g - s, cap): cap (max ||a*||) m/s: {caps}")
        med, p90 = self.assistance_norm_mps
        lines.append(
            f"robot's own command ||a_r|| >= 0.1 m from every goal: "
            f"median {med:.4f}, p90 {p90:.4f} m/s"
        )
        lines.append("free speed (no input, robot moving) by distance to the true goal:")
        for lo, hi, speed, n in self.free_speed_mps:
            lines.append(f"  {lo:.1f}-{hi:.1f} m: median {speed:.4f} m/s over {n} rows")
        for task, (k_h, k_r) in self.gains.items():
            lines.append(
                f"realised velocity = k_h a_h + k_r a_r ({task}): "
                f"k_h {k_h:.4f} m/s per unit, k_r {k_r:.3f}"
            )
        lo, mid, hi = self.final_distance_m
        lines.append(
            f"final distance to the true goal: min {lo:.4f}, median {mid:.4f}, max {hi:.4f} m"
        )
        p25, p50, p75 = self.iterations_per_row
        lines.append(
            f"original loop iterations per logged row: "
            f"p25 {p25:.1f}, median {p50:.1f}, p75 {p75:.1f}"
        )
        lines.append(
            f"labkit beta (horizon 1 s, max_speed 0.05 m/s, belief_normaliser {NORMALISER}), "
            f"{', '.join(BETA_TASKS)}: {self.beta}"
        )
        for task, fit in self.beta_by_task.items():
            lines.append(f"  {task}: {fit}")
        if self.beta_optimal_action:
            lines.append("the same with eqs. 3-4's normaliser (optimal_action):")
        for task, fit in self.beta_optimal_action.items():
            lines.append(f"  {task}: {fit}")
        if self.beta_gain_by_task:
            lines.append(
                "labkit beta at which the logged input gains the logged belief in the true goal:"
            )
        for task, (beta, per_row, n) in self.beta_gain_by_task.items():
            lines.append(
                f"  {task}: beta {beta:.3g} per row ({n} rows, logged gain {per_row:.4f} a row)"
            )
        lo, mid, hi, n = self.certainty_effort_s
        lines.append(
            f"sorting_certain: logged effort (s of rows with a_h != 0) before the belief is "
            f"certain: min {lo:.2f}, median {mid:.2f}, max {hi:.2f} over {n} trials"
        )
        if self.scripted_belief is not None:
            lines.append(self.scripted_belief.line())
        if self.forgetting is not None:
            lines.append(self.forgetting.line())
        if self.start_motion is not None:
            lo, mid, hi, n = self.start_motion
            lines.append(
                f"start delay: the robot first moved ({START_MOVE_M * 1000:.0f} mm) after min "
                f"{lo:.2f} / median {mid:.2f} / max {hi:.2f} s from the first row, {n} trials"
            )
        if self.per_goal_error_mps is not None:
            lines.append(
                f"logged a_r against sum_g b(g) a*_g (the per-goal assistance law), every row "
                f"with a normalised belief: largest difference {self.per_goal_error_mps:.2g} m/s"
            )
        return "\n".join(lines)


@dataclass(frozen=True)
class ScriptedBeliefMeasure:
    """When task 3's script set the belief without input, and to what (:func:`scripted_belief`)."""

    times_s: tuple[float, ...]  # per trial, from the first row
    belief: tuple[float, ...]  # the most common belief set
    share: float  # of the trials with a scripted belief, those that set ``belief``

    def line(self) -> str:
        """One line of text."""
        t = np.asarray(self.times_s)
        return (
            f"task 3 scripted belief (first change without input, before any input): "
            f"{list(self.belief)} in {self.share:.0%} of {t.size} trials, at min "
            f"{t.min():.1f} / median {np.median(t):.1f} / max {t.max():.1f} s"
        )


#: The tasks of the original task 3 script, which set the belief partway (teleop_task3.py).
SCRIPTED_TASKS = ("sorting", "sorting_certain", "forgetting")


def scripted_belief(trials: Sequence[LoggedTrial]) -> ScriptedBeliefMeasure | None:
    """The belief task 3's script set without input: in each trial of :data:`SCRIPTED_TASKS`
    whose belief first changes on a row without input (‖a_h‖ ≤ USED) and before any input,
    that row's time (from the first row) and belief (rounded to 3 decimals)."""
    times: list[float] = []
    beliefs: list[tuple[float, ...]] = []
    for t in trials:
        if t.task not in SCRIPTED_TASKS:
            continue
        used = np.linalg.norm(t.a_h, axis=1) > USED
        changed = np.flatnonzero(np.any(np.abs(np.diff(t.belief, axis=0)) > 1e-9, axis=1)) + 1
        if changed.size == 0:
            continue
        k = int(changed[0])
        if used[: k + 1].any():
            continue
        times.append(float(t.t[k] - t.t[0]))
        beliefs.append(tuple(round(float(b), 3) for b in t.belief[k]))
    if not times:
        return None
    common = max(set(beliefs), key=beliefs.count)
    return ScriptedBeliefMeasure(tuple(times), common, beliefs.count(common) / len(beliefs))


@dataclass(frozen=True)
class ForgettingMeasure:
    """When and how the Forgetting script confused the belief (:func:`forgetting_confusion`)."""

    goal: int  # the goal the belief was moved onto (most common)
    times_s: tuple[float, ...]  # per trial toward ``goal``, from the first row
    weights: tuple[float, ...]  # per trial toward ``goal``, the share w moved onto it
    covered: tuple[float, ...]  # per trial toward ``goal``, the fraction of the way covered
    share: float  # of the trials with a reset, those toward ``goal``

    def line(self) -> str:
        """One line of text."""
        t, w, c = np.asarray(self.times_s), np.asarray(self.weights), np.asarray(self.covered)
        early = int(np.sum(t <= np.min(t) + 0.2))
        return (
            f"forgetting: b' = (1 - w) b + w e_g toward goal {self.goal} in {self.share:.0%} of "
            f"{w.size} trials; w min {w.min():.3f} / median {np.median(w):.3f} / max "
            f"{w.max():.3f}; at min {t.min():.2f} / median {np.median(t):.2f} / max "
            f"{t.max():.2f} s ({early} within 0.2 s of the first); covered min {c.min():.2f} "
            f"/ median {np.median(c):.2f} / max {c.max():.2f} of the way"
        )


#: A goal whose belief was under FROM_BELIEF and rises by more than RESET_RISE in one row
#: without being taught there (the script's confusion; the scripted belief raises goals that
#: were at 0.25).
RESET_RISE = 0.2
FROM_BELIEF = 0.05


def forgetting_confusion(trials: Sequence[LoggedTrial]) -> ForgettingMeasure | None:
    """The Forgetting script's reset: in each ``forgetting`` trial, the first row on which a
    goal :math:`g` with belief under :data:`FROM_BELIEF` gains more than :data:`RESET_RISE`;
    with :math:`b, b'` the beliefs before and after, the share moved onto it
    :math:`w = (b'_g - b_g) / (1 - b_g)` (:meth:`labkit.protocol.tasks.Forgetting.reset_belief`
    is :math:`b' = (1 - w)\\, b + w\\, e_g`; a row with input adds its own small update),
    the row's time from the first row, and the fraction of the start's distance to the true
    goal covered by then."""
    rows: list[tuple[int, float, float, float]] = []
    for t in trials:
        if t.task != "forgetting":
            continue
        rise = np.diff(t.belief, axis=0)
        jumps = (rise > RESET_RISE) & (t.belief[:-1] < FROM_BELIEF)
        hits = np.flatnonzero(jumps.any(axis=1))
        if hits.size == 0:
            continue
        k = int(hits[0]) + 1
        g = int(np.argmax(rise[k - 1]))
        before, after = float(t.belief[k - 1, g]), float(t.belief[k, g])
        start = float(np.linalg.norm(t.goals[0, t.true_goal] - t.position[0]))
        now = float(np.linalg.norm(t.goals[k, t.true_goal] - t.position[k]))
        rows.append(
            (g, float(t.t[k] - t.t[0]), (after - before) / (1.0 - before), (start - now) / start)
        )
    if not rows:
        return None
    goals = [r[0] for r in rows]
    common = max(set(goals), key=goals.count)
    keep = [r for r in rows if r[0] == common]
    return ForgettingMeasure(
        common,
        tuple(r[1] for r in keep),
        tuple(r[2] for r in keep),
        tuple(r[3] for r in keep),
        len(keep) / len(rows),
    )


#: How far (m) the robot must have moved from its first logged position to count as started.
START_MOVE_M = 0.002


def start_motion_s(trial: LoggedTrial) -> float | None:
    """Seconds from the first row to the first row :data:`START_MOVE_M` from the start: the
    scripts' start delay (a random 1-5 s sleep) plus the robot getting under way."""
    moved = np.flatnonzero(
        np.linalg.norm(trial.position - trial.position[0], axis=1) > START_MOVE_M
    )
    return float(trial.t[moved[0]] - trial.t[0]) if moved.size else None


def certainty_effort(trial: LoggedTrial) -> float | None:
    """Seconds of input (rows with a_h ≠ 0, each its time step) before b(true) first hits 1.

    The original script (teleop_task3.py, prior B) accumulated wall-clock time over its loop
    iterations with a_h ≠ 0 and set the belief to certainty once that exceeded its threshold.
    """
    hit = np.flatnonzero(trial.belief[:, trial.true_goal] >= 1.0 - 1e-12)
    if hit.size == 0:
        return None
    k = int(hit[0])
    dt = np.diff(trial.t[: k + 1])
    used = np.linalg.norm(trial.a_h[1 : k + 1], axis=1) > 0
    return float(dt[used].sum())


#: Two rows of input this far apart (s) belong to two bouts of teaching.
BOUT_GAP_S = 0.3


def input_bouts(t: FloatArray, used: NDArray[np.bool_]) -> list[tuple[float, float]]:
    """The bouts of input in rows at times ``t`` with input where ``used``: (start, duration)
    s, rows with input closer than :data:`BOUT_GAP_S` joined, each row counting its 0.1 s
    (the logs' row period; a 10 Hz simulation's tick)."""
    rows = np.flatnonzero(used)
    if rows.size == 0:
        return []
    bouts, first, last = [], rows[0], rows[0]
    for k in rows[1:]:
        if t[k] - t[last] > BOUT_GAP_S:
            bouts.append((float(t[first]), float(t[last] - t[first]) + 0.1))
            first = k
        last = k
    bouts.append((float(t[first]), float(t[last] - t[first]) + 0.1))
    return bouts


def _bouts(trial: LoggedTrial) -> list[tuple[float, float]]:
    """The trial's bouts of input (:func:`input_bouts` of its rows with ‖a_h‖ > USED)."""
    return input_bouts(trial.t, np.linalg.norm(trial.a_h, axis=1) > USED)


@dataclass(frozen=True)
class PeopleMeasures:
    """How the original participants taught, per condition (the need-driven participant's
    parameters, measured directly; times from the trial's first logged row)."""

    first_input_s: dict[str, tuple[float, float, float]]  # p25, median, p75
    bouts_per_trial: dict[str, tuple[float, float]]  # median, mean
    bout_s: dict[str, tuple[float, float, float]]  # p25, median, p75
    answer_s: dict[str, tuple[float, float, float, int]]  # p25, median, p75, prompts
    cosine_to_goal: dict[str, tuple[float, float]]  # p10, median of a_h . (g* - s) direction
    deflection: dict[str, float]  # median |a_h| of the rows with input, authors' units
    spread_first_input_s: float  # SD over participants of their median first-input latency
    spread_bout_s: float  # SD over participants of their median bout length

    def report(self) -> str:
        """The numbers as text."""
        lines = ["the participants' teaching (per condition):"]
        for c in self.first_input_s:
            f, b, d = self.first_input_s[c], self.bout_s[c], self.cosine_to_goal[c]
            a = self.answer_s.get(c)
            answer = (
                f", prompt answered after p25 {a[0]:.2f} / median {a[1]:.2f} / p75 {a[2]:.2f} s"
                f" ({a[3]} prompts)"
                if a
                else ""
            )
            lines.append(
                f"  {c}: first input p25 {f[0]:.1f} / median {f[1]:.1f} / p75 {f[2]:.1f} s; "
                f"bouts per trial median {self.bouts_per_trial[c][0]:.1f}, mean "
                f"{self.bouts_per_trial[c][1]:.2f}; bout p25 {b[0]:.2f} / median {b[1]:.2f} / "
                f"p75 {b[2]:.2f} s; cosine to the true goal p10 {d[0]:.2f} / median {d[1]:.2f}; "
                f"|a_h| median {self.deflection[c]:.2f}{answer}"
            )
        lines.append(
            f"  spread over participants (SD of their medians): first input "
            f"{self.spread_first_input_s:.2f} s, bout length {self.spread_bout_s:.2f} s"
        )
        return "\n".join(lines)


def _range(values: Sequence[float]) -> tuple[float, float, float]:
    """The smallest, the median and the largest of ``values``."""
    return float(np.min(values)), float(np.median(values)), float(np.max(values))


def _spread(by_user: dict[str, list[float]]) -> float:
    """The SD over participants of each one's median (NaN with fewer than two)."""
    medians = [float(np.median(v)) for v in by_user.values() if v]
    return float(np.std(medians, ddof=1)) if len(medians) >= 2 else math.nan


def people_measures(trials: Sequence[LoggedTrial]) -> PeopleMeasures:
    """First-input latency, bouts, prompt-answer latency, direction and deflection of input.

    A prompt's answer latency is the time from the row where its trigger flag turns true to
    the next row with input (the original wristband's pattern blocked the loop meanwhile).
    """
    conditions = list(dict.fromkeys(t.condition for t in trials))
    first: dict[str, list[float]] = {c: [] for c in conditions}
    counts: dict[str, list[int]] = {c: [] for c in conditions}
    lengths: dict[str, list[float]] = {c: [] for c in conditions}
    answers: dict[str, list[float]] = {c: [] for c in conditions}
    cosines: dict[str, list[float]] = {c: [] for c in conditions}
    deflections: dict[str, list[float]] = {c: [] for c in conditions}
    by_user_first: dict[str, list[float]] = {}
    by_user_bout: dict[str, list[float]] = {}
    for t in trials:
        c = t.condition
        bouts = _bouts(t)
        counts[c].append(len(bouts))
        if bouts:
            first[c].append(bouts[0][0] - float(t.t[0]))
            by_user_first.setdefault(t.user, []).append(bouts[0][0] - float(t.t[0]))
        lengths[c].extend(d for _, d in bouts)
        by_user_bout.setdefault(t.user, []).extend(d for _, d in bouts)
        used = np.linalg.norm(t.a_h, axis=1) > USED
        way = t.goals[:, t.true_goal] - t.position
        a = t.a_h[:, :3]
        ok = used & (np.linalg.norm(a, axis=1) > 0) & (np.linalg.norm(way, axis=1) > 0.05)
        cos = (a[ok] * way[ok]).sum(axis=1) / (
            np.linalg.norm(a[ok], axis=1) * np.linalg.norm(way[ok], axis=1)
        )
        cosines[c].extend(cos.tolist())
        deflections[c].extend(np.linalg.norm(t.a_h[used], axis=1).tolist())
        for f in range(t.flags.shape[1]):
            on = np.flatnonzero(t.flags[:, f])
            if on.size:
                after = np.flatnonzero(used[on[0] :])
                if after.size:
                    answers[c].append(float(t.t[on[0] + after[0]] - t.t[on[0]]))

    def q3(x: list[float]) -> tuple[float, float, float]:
        p = np.percentile(x, [25, 50, 75])
        return float(p[0]), float(p[1]), float(p[2])

    return PeopleMeasures(
        first_input_s={c: q3(first[c]) for c in conditions},
        bouts_per_trial={
            c: (float(np.median(counts[c])), float(np.mean(counts[c]))) for c in conditions
        },
        bout_s={c: q3(lengths[c]) for c in conditions},
        answer_s={c: (*q3(answers[c]), len(answers[c])) for c in conditions if answers[c]},
        cosine_to_goal={
            c: (float(np.percentile(cosines[c], 10)), float(np.median(cosines[c])))
            for c in conditions
        },
        deflection={c: float(np.median(deflections[c])) for c in conditions},
        spread_first_input_s=_spread(by_user_first),
        spread_bout_s=_spread(by_user_bout),
    )


def calibrate(users: Path) -> Calibration:
    """Measure the original protocol's physics from the logs in ``users``."""
    trials = list(logged_trials(users))
    caps: dict[str, float] = {}
    for t in trials:
        caps[t.task] = max(
            caps.get(t.task, 0.0), float(np.linalg.norm(t.a_star[..., :3], axis=2).max())
        )
    bins = [(0.8, 0.6), (0.6, 0.4), (0.4, 0.2), (0.2, 0.1)]
    speeds: dict[int, list[float]] = {i: [] for i in range(len(bins))}
    far_norms: list[float] = []
    design: dict[str, tuple[list[FloatArray], list[FloatArray]]] = {}
    finals: list[float] = []
    for t in trials:
        v, ok = _velocities(t)
        dist = np.linalg.norm(t.position - t.goals[:, t.true_goal], axis=1)
        finals.append(float(dist[-1]))
        nearest = np.linalg.norm(t.position[:, None, :] - t.goals, axis=2).min(axis=1)
        far_norms.extend(np.linalg.norm(t.a_r[:, :3], axis=1)[nearest >= 0.1].tolist())
        quiet = np.linalg.norm(t.a_h[1:], axis=1) <= USED
        moving = np.linalg.norm(v, axis=1) > 0.002
        for i, (hi, lo) in enumerate(bins):
            sel = ok & quiet & moving & (dist[1:] <= hi) & (dist[1:] > lo)
            speeds[i].extend(np.linalg.norm(v[sel], axis=1).tolist())
        if t.task in ("placing",):
            continue  # rotation mode moves no position; its gains are not those of position
        xs, ys = design.setdefault(t.task if t.task == "avoiding" else "task3", ([], []))
        sel = ok & moving
        ah, ar = t.a_h[1:, :3][sel], t.a_r[1:, :3][sel]
        # Per component: v_k = k_h a_h,k + k_r a_r,k, stacked over components.
        xs.append(np.column_stack([ah.ravel(), ar.ravel()]))
        ys.append(v[sel].ravel())
    gains = {}
    for task, (xs, ys) in design.items():
        coef, *_ = np.linalg.lstsq(np.vstack(xs), np.concatenate(ys), rcond=None)
        gains[task] = (float(coef[0]), float(coef[1]))
    free = [
        (lo, hi, float(np.median(speeds[i])) if speeds[i] else math.nan, len(speeds[i]))
        for i, (hi, lo) in enumerate(bins)
    ]
    learning = [t for t in trials if t.task != "sorting_certain"]
    by_task = {
        task: fit_beta([t for t in learning if t.task == task], horizon=1.0, max_speed=0.05)
        for task in ("placing", "avoiding", "sorting", "forgetting")
    }
    laplace = {
        task: fit_beta(
            [t for t in learning if t.task in tasks],
            horizon=1.0,
            max_speed=0.05,
            normaliser="optimal_action",
        )
        for task, tasks in (("all", BETA_TASKS), *((k, (k,)) for k in by_task))
    }
    iters = loop_iterations_per_row([t for t in trials if t.task in ("sorting", "forgetting")])
    efforts = [
        e for t in trials if t.task == "sorting_certain" and (e := certainty_effort(t)) is not None
    ]
    starts = [s for t in trials if (s := start_motion_s(t)) is not None]
    weighted = [
        float(np.linalg.norm(t.a_r[k] - t.belief[k] @ t.a_star[k]))
        for t in trials
        for k in range(len(t.t))
        if abs(float(t.belief[k].sum()) - 1.0) <= 1e-6
    ]
    return Calibration(
        trials=len(trials),
        per_goal_cap_mps=caps,
        free_speed_mps=free,
        assistance_norm_mps=(float(np.median(far_norms)), float(np.percentile(far_norms, 90))),
        gains=gains,
        final_distance_m=_range(finals),
        beta=fit_beta([t for t in learning if t.task in BETA_TASKS], horizon=1.0, max_speed=0.05),
        beta_by_task=by_task,
        beta_gain_by_task={
            task: gain_matched_beta(
                [t for t in learning if t.task == task], horizon=1.0, max_speed=0.05
            )
            for task in ("placing", "avoiding", "sorting", "forgetting")
        },
        iterations_per_row=tuple(float(x) for x in np.percentile(iters, [25, 50, 75])),  # type: ignore[arg-type]
        certainty_effort_s=(*_range(efforts), len(efforts)),
        people=people_measures(trials),
        scripted_belief=scripted_belief(trials),
        forgetting=forgetting_confusion(trials),
        start_motion=(*_range(starts), len(starts)),
        per_goal_error_mps=max(weighted),
        beta_optimal_action=laplace,
    )


def main(argv: Sequence[str] | None = None) -> int:
    """Print the measurements; ``users`` is the dataset's ``users/`` folder."""
    parser = argparse.ArgumentParser(prog="python -m labkit.design.calibrate_original")
    parser.add_argument("users", type=Path, help="the original study's users/ folder")
    args = parser.parse_args(argv)
    if not args.users.is_dir():
        print(
            f"error: {args.users} is not a folder; pass the dataset's users/ folder",
            file=sys.stderr,
        )
        return 2
    calibration = calibrate(args.users)
    print(calibration.report())
    print(calibration.people.report())
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Calibration of horizon, sigma and prompt speed for the mullen2021 protocol (CALIBRATION.md).

With the paper's alpha = 0.4 and beta = 0.1 per update at 1 kHz fixed, this runs the study's
trial loop (:func:`labkit.bench.dry_run.dry_run`: the kinematic robot, the real inference and
feedback, recorded in memory) with scripted input on every task of the protocol and prints, per
candidate horizon and sigma:

* ``directed``: full-speed input toward the true goal for the whole trial. How fast does the
  belief move (seconds to b(true) >= 0.5 and >= 0.9), how much of the trial is critical?
* ``brief``: two seconds of directed input, then hands off. Does the robot finish alone, and
  where does it become critical (distance to the true goal, and the prompt's id)?
* ``answer``: hands off from the start; the first prompt after the first second is answered
  with the response that leads to the true goal, at the prompt speed, for 1.5 s; hands off
  again. How much did the answer move the belief, and does the robot then finish?

The run for one horizon records C(s) every 10 ms, so the critical fraction of every sigma comes
from the same trajectories. Run ``labkit bench calibration`` (``--quick``: demo-quick only).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

import numpy as np

from labkit.bench.dry_run import dry_run
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.protocol.tasks import rotvec_from_rpy

__all__ = ["main"]

HORIZONS_S = (0.5, 1.0, 2.0)
SIGMAS = (0.001, 0.002, 0.003, 0.005, 0.008)
TEACH_S = 2.0
ANSWER_S = 1.5
SLOW_RADIUS_M = 0.05
LIMIT_S = 60.0


def _toward_true(task: Any, max_speed: float) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    true = task.true_goal_index

    def direction(s: np.ndarray, goals: np.ndarray) -> np.ndarray:
        way = goals[true] - s
        d = float(np.linalg.norm(way))
        return np.zeros_like(way) if d < 1e-9 else way / d * max_speed * min(1.0, d / SLOW_RADIUS_M)

    return direction


def _with(protocol: Any, **autonomy: float) -> Any:
    return dataclasses.replace(
        protocol, autonomy=dataclasses.replace(protocol.autonomy, **autonomy)
    )


def _first(times: np.ndarray, mask: np.ndarray) -> float:
    return float(times[np.argmax(mask)]) if mask.any() else float("nan")


def _scenarios(protocol: Any, task: Any, condition: Any) -> dict[str, Any]:

    v = protocol.autonomy.max_speed
    toward = _toward_true(task, v)
    true = task.true_goal_index
    directed = dry_run(
        protocol,
        task,
        condition,
        lambda t, s, g: toward(s, g),
        sample_every=10,
        time_limit_s=LIMIT_S,
    )
    brief = dry_run(
        protocol,
        task,
        condition,
        lambda t, s, g: toward(s, g) if t < TEACH_S else np.zeros_like(s),
        sample_every=10,
        time_limit_s=LIMIT_S,
    )
    return {"directed": directed, "brief": brief, "true": true}


def _idle_run(protocol: Any, task: Any, condition: Any) -> Any:
    """Hands off for the whole trial."""
    return dry_run(
        protocol,
        task,
        condition,
        lambda t, s, g: np.zeros_like(s),
        sample_every=10,
        time_limit_s=LIMIT_S,
    )


def _answer_run(
    protocol: Any, task: Any, condition: Any, idle: Any, speed_factor: float = 1.0
) -> tuple[Any, float, str]:
    """Hands off; answer the first prompt after 1 s correctly for ANSWER_S; hands off.

    ``idle`` is the task's hands-off run (:func:`_idle_run`), whose first prompt after 1 s is
    the one answered (it does not depend on ``speed_factor``).
    """
    later = [(t, pid) for t, pid in idle.prompts if t >= 1.0]
    if not later:
        return idle, float("nan"), "-"
    t_prompt, pid = later[0]
    responses = task.prompt(pid).responses * speed_factor

    def answer(t: float, s: np.ndarray, goals: np.ndarray) -> np.ndarray:
        if not t_prompt <= t < t_prompt + ANSWER_S:
            return np.zeros_like(s)
        way = goals[task.true_goal_index] - s
        return responses[int(np.argmax(responses @ way))]

    run = dry_run(protocol, task, condition, answer, sample_every=10, time_limit_s=LIMIT_S)
    return run, t_prompt, pid


def main(quick: bool) -> None:
    """Print the calibration tables (see the module docstring)."""

    name = "demo-quick" if quick else "mullen2021"
    base = load_protocol(bundled_protocol(name))
    condition = base.conditions[-1]
    horizons = (base.autonomy.horizon_s,) if quick else HORIZONS_S
    a = base.autonomy
    print(
        f"protocol {name}: alpha {a.alpha}, beta {a.beta} per update at "
        f"{base.control_rate_hz:g} Hz = {a.evidence_rate_per_s:g} per s, max speed "
        f"{a.max_speed} m/s; chosen horizon {a.horizon_s} s, sigma {a.sigma} m^2, "
        f"refractory {a.refractory_s} s"
    )
    print()
    print(
        "directed / brief: full-speed input toward the true goal (whole trial / first "
        f"{TEACH_S:g} s)"
    )
    header = (
        f"{'task':<11}{'H s':>5}  {'dir t50':>7} {'t90':>5} {'end':>5} {'b_end':>5}  "
        f"{'brief end':>9} {'b_end':>5} {'reached':>7}  critical % (directed | brief) "
        "at sigma " + " ".join(f"{s:g}" for s in SIGMAS)
    )
    print(header)
    # Each dry run is deterministic (seeded), so a run this needs twice is run once: the
    # chosen horizon's directed runs are reused below, each task's hands-off run by both
    # prompt speeds.
    chosen: dict[str, Any] = {}
    for H in horizons:
        protocol = _with(base, horizon_s=H)
        for task in protocol.tasks:
            r = _scenarios(protocol, task, condition)
            if a.horizon_s == H:
                chosen[task.id] = r
            d, b, true = r["directed"], r["brief"], r["true"]
            t50 = _first(d.times_s, d.beliefs[:, true] >= 0.5)
            t90 = _first(d.times_s, d.beliefs[:, true] >= 0.9)
            crit = " ".join(
                f"{100 * np.mean(d.criticality > s):3.0f}|{100 * np.mean(b.criticality > s):<3.0f}"
                for s in SIGMAS
            )
            print(
                f"{task.id:<11}{H:>5g}  {t50:>7.2f} {t90:>5.2f} {d.duration_s:>5.1f} "
                f"{d.final_belief[true]:>5.2f}  {b.duration_s:>9.1f} "
                f"{b.final_belief[true]:>5.2f} {b.reached_goal!s:>7}  {crit}"
            )
    print()
    print(
        f"when and where the directed run is critical at the chosen sigma {a.sigma}: "
        "intervals (start-end s, distance to the true goal at their start, m)"
    )
    protocol = base
    for task in protocol.tasks:
        if task.id not in chosen:
            chosen[task.id] = _scenarios(protocol, task, condition)
        d = chosen[task.id]["directed"]
        dist = np.linalg.norm(d.states - task.final_target(), axis=1)
        mask = np.r_[0, (d.criticality > a.sigma).astype(int), 0]
        edges = np.flatnonzero(np.diff(mask))
        spans = [
            f"{d.times_s[i]:.2f}-{d.times_s[j - 1]:.2f} s at {dist[i]:.2f} m"
            for i, j in zip(edges[::2], edges[1::2], strict=True)
        ]
        print(
            f"  {task.id:<11} trial {d.duration_s:.1f} s, start {dist[0]:.2f} m: "
            + ("; ".join(spans) or "never critical")
        )
    print()
    print(
        f"answer: hands off; the first prompt after 1 s answered toward the true goal for "
        f"{ANSWER_S:g} s at the prompt speed (H {a.horizon_s} s, sigma {a.sigma})"
    )
    print(
        f"  {'task':<11}{'prompt':>11} {'at s':>6} {'b before':>8} {'b after':>8} "
        f"{'end s':>6} {'reached':>7} {'prompts':>7}"
    )
    idle = {task.id: _idle_run(protocol, task, condition) for task in protocol.tasks}
    for task, factor in [(t, 1.0) for t in protocol.tasks] + [(t, 0.5) for t in protocol.tasks[:2]]:
        run, t_prompt, pid = _answer_run(protocol, task, condition, idle[task.id], factor)
        true = task.true_goal_index
        if np.isnan(t_prompt):
            print(f"  {task.id:<11}{'none':>11}")
            continue
        before = run.beliefs[np.searchsorted(run.times_s, t_prompt), true]
        after = run.beliefs[
            min(np.searchsorted(run.times_s, t_prompt + ANSWER_S), len(run.times_s) - 1), true
        ]
        speed = factor * float(np.linalg.norm(task.prompt(pid).responses[0]))
        print(
            f"  {task.id:<11}{pid:>11} {t_prompt:>6.2f} {before:>8.2f} {after:>8.2f} "
            f"{run.duration_s:>6.1f} {run.reached_goal!s:>7} {len(run.prompts):>7}"
            f"   (prompt speed {speed:.3g} m/s)"
        )
    placing = next((t for t in base.tasks if t.has_orientation), None)
    if placing is not None:
        upright = rotvec_from_rpy(np.array([1.59, 0.766, 0.058]))
        side = rotvec_from_rpy(np.array([1.59, -0.795, 0.027]))
        unit = (side - upright) / np.linalg.norm(side - upright)
        print()
        print(
            f"circular prompt response direction (rotation-vector space, upright -> side): "
            f"{np.round(unit * a.max_speed, 4).tolist()} at {a.max_speed} m/s"
        )

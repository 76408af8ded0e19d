"""Stops, wrong-way headings and low bars: what a person, hands off, may act on.

One definition, used on the original study's logs (:mod:`labkit.design.calibrate_participant`
measures the need-driven participant's stop parameters with it) and on simulated trials
(:mod:`labkit.bench.teaching_profile` profiles both sides with it), and the same one the
need-driven participant perceives (:mod:`labkit.sim.need_driven`'s ``stalled`` need).

A row :math:`k` (time :math:`t_k`) is *stopped* when, with :math:`j` the first row at or after
:math:`t_k - W` (:data:`~labkit.sim.need_driven.HEADING_WINDOW_S`, :math:`W` = 0.5 s) and at
least two rows between them,

* the robot is farther than the task's tolerance from the true goal,
* it made less than :math:`v_{stall}` (:data:`~labkit.sim.need_driven.STALL_FRACTION` × full
  deflection's speed) over the window:
  :math:`\\lVert p_k - p_j \\rVert / (t_k - t_j) < v_{stall}`,
* and no row :math:`j..k` has input (the stop is the robot's, not the person's).

A *stop* is a maximal run of stopped rows :math:`a..b`. It ends at row :math:`b + 1`: *acted
on* (on one's own initiative) when that row has input and no prompt was felt in the
:data:`ANSWER_WINDOW_S` before it, else it ended by itself (the robot moved off; censored).
Its wait is :math:`t_{b+1} - t_a` (to the trial's last row when it lasted to the end, censored
too). A prompt felt during a stop ends it there, censored: what follows answers the prompt
(in a wristband condition the prompt often came first: 44 of the 173 logged Haptic stops, 32
of the 117 AR+Haptic ones).

Only the stops of an *engaged* person count toward the hazard the need-driven participant
draws (:func:`engaged`): those that begin after the trial's first input. Before it the logs'
stops are mostly the original script's start delay (a random 1-5 s with the robot's command on:
about one a trial, 3 s long at the median, acted on in 16 of 222), which the simulated
participant's first-input latency covers.

A row is *heading the wrong way* (:func:`wrong_way_episodes`) when, over the same window and
with no input in it, the robot is farther than :data:`~labkit.sim.need_driven.NEAR_M` from the
true goal, makes at least :math:`v_{stall}` and its velocity
:math:`v = (p_k - p_j) / (t_k - t_j)` points more than :math:`\\theta_{ww}` (``wrong_way_deg``)
off the way :math:`w_k` to the true goal: :math:`v \\cdot w_k < \\lVert v \\rVert \\lVert
w_k \\rVert \\cos\\theta_{ww}` (the need-driven participant's ``wrong_way`` need). Its maximal
runs are *wrong-way episodes*, ended, acted on or censored, as stops are.

A row is *under a low bar* (:func:`low_bar_episodes`) when it has no input and the GUI shows
no alert and the true goal's belief :math:`b_k < b_{low}` (``low_belief_threshold``): the
need-driven participant's ``low_bar`` need. What a row *shows* is the caller's (the
calibration gives a logged row the GUI of the row before, the loop's last update). Its
maximal runs are *low-bar episodes*, ended, acted on or censored, as stops are: one ends
acted on at a row with input, censored when the bar rises to the threshold or the alert
comes up first.

With exponential waits (a constant hazard :math:`\\lambda` of acting, per second of stop) the
maximum-likelihood hazard of stops some of which were censored is the number acted on over the
total time at risk: :math:`\\hat\\lambda = \\sum_i \\delta_i / \\sum_i w_i`
(:func:`stop_hazard`; :math:`\\delta_i` = 1 when stop :math:`i` was acted on); the same for
wrong-way and low-bar episodes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from labkit.sim.need_driven import ANSWER_WINDOW_S, HEADING_WINDOW_S, NEAR_M

__all__ = [
    "ANSWER_WINDOW_S",
    "Stop",
    "engaged",
    "low_bar_episodes",
    "stop_episodes",
    "stop_hazard",
    "wrong_way_episodes",
]


@dataclass(frozen=True, slots=True)
class Stop:
    """One stop (or wrong-way episode): when it began (s), how long it lasted (s) and whether
    it was acted on."""

    start_s: float
    wait_s: float
    acted: bool


def stop_episodes(
    t: NDArray[np.float64],
    position: NDArray[np.float64],
    distance: NDArray[np.float64],
    used: NDArray[np.bool_],
    *,
    tolerance: float,
    stall_mps: float,
    prompts: Sequence[float] = (),
    window_s: float = HEADING_WINDOW_S,
) -> list[Stop]:
    """A trial's stops (module docstring) from its rows: times ``t`` (T,) s, the robot's
    ``position`` (T, 3) m, its ``distance`` (T,) m to the true goal, ``used`` (T,) rows with
    input, the task's ``tolerance`` (m), the stall speed ``stall_mps`` (m/s) and the times
    (s, on ``t``'s clock) of the prompts felt."""
    flagged = np.zeros(len(t), dtype=bool)
    for k, j in _left_alone(t, used, window_s):
        if distance[k] > tolerance:
            flagged[k] = _speed(t, position, j, k) < stall_mps
    return _episodes(t, flagged, used, prompts)


def wrong_way_episodes(
    t: NDArray[np.float64],
    position: NDArray[np.float64],
    way: NDArray[np.float64],
    used: NDArray[np.bool_],
    *,
    stall_mps: float,
    wrong_way_deg: float,
    prompts: Sequence[float] = (),
    window_s: float = HEADING_WINDOW_S,
    near_m: float = NEAR_M,
) -> list[Stop]:
    """A trial's wrong-way episodes (module docstring): as :func:`stop_episodes`, with ``way``
    (T, 3) m the way from the robot to the true goal at each row and ``wrong_way_deg`` the
    heading error (deg) beyond which the robot heads the wrong way."""
    flagged = np.zeros(len(t), dtype=bool)
    limit = np.cos(np.radians(wrong_way_deg))
    for k, j in _left_alone(t, used, window_s):
        distance = float(np.linalg.norm(way[k]))
        speed = _speed(t, position, j, k)
        if distance <= near_m or speed < stall_mps:
            continue
        v = (position[k] - position[j]) / float(t[k] - t[j])
        flagged[k] = float(v @ way[k]) < speed * distance * limit
    return _episodes(t, flagged, used, prompts)


def low_bar_episodes(
    t: NDArray[np.float64],
    shown: NDArray[np.float64],
    alert: NDArray[np.bool_],
    used: NDArray[np.bool_],
    *,
    threshold: float,
    prompts: Sequence[float] = (),
) -> list[Stop]:
    """A trial's low-bar episodes (module docstring): as :func:`stop_episodes`, with ``shown``
    (T,) the true goal's belief the GUI shows at each row, ``alert`` (T,) whether it shows its
    alert there and ``threshold`` the belief below which the bar is low.

    Rows every 0.5 s, input on the third: an episode acted on, then one to the trial's end.

    >>> used, alert = np.array([False, False, True, False, False, False]), np.zeros(6, bool)
    >>> low_bar_episodes(0.5 * np.arange(6), np.full(6, 0.2), alert, used, threshold=0.4)
    [Stop(start_s=0.0, wait_s=1.0, acted=True), Stop(start_s=1.5, wait_s=1.0, acted=False)]
    """
    flagged = ~used & ~alert & (shown < threshold)
    return _episodes(t, flagged, used, prompts)


def _left_alone(
    t: NDArray[np.float64], used: NDArray[np.bool_], window_s: float
) -> list[tuple[int, int]]:
    """``(k, j)`` for each row ``k`` whose window starts at row ``j``, at least two rows
    back, with no input in rows ``j..k``."""
    if not len(t):
        return []
    starts = np.searchsorted(t, t - window_s - 1e-9)
    with_input = np.concatenate(([0], np.cumsum(used)))
    return [
        (k, int(j))
        for k, j in enumerate(starts)
        if k - j >= 2 and with_input[k + 1] == with_input[j]
    ]


def _speed(t: NDArray[np.float64], position: NDArray[np.float64], j: int, k: int) -> float:
    """The robot's mean speed from row ``j`` to row ``k`` (m/s)."""
    return float(np.linalg.norm(position[k] - position[j])) / float(t[k] - t[j])


def _episodes(
    t: NDArray[np.float64],
    flagged: NDArray[np.bool_],
    used: NDArray[np.bool_],
    prompts: Sequence[float],
) -> list[Stop]:
    """The maximal runs of ``flagged`` rows, each ended acted on or censored (module
    docstring)."""
    n = len(t)
    out: list[Stop] = []
    k = 0
    while k < n:
        if not flagged[k]:
            k += 1
            continue
        a = k
        while k < n and flagged[k]:
            k += 1
        start, end = float(t[a]), float(t[k if k < n else n - 1])
        felt = [p for p in prompts if start <= p <= end]
        if felt:  # the prompt came first
            out.append(Stop(start, min(felt) - start, False))
            continue
        answering = any(0.0 <= end - p <= ANSWER_WINDOW_S for p in prompts)
        out.append(Stop(start, end - start, bool(k < n and used[k] and not answering)))
    return out


def engaged(stops: Sequence[Stop], t: NDArray[np.float64], used: NDArray[np.bool_]) -> list[Stop]:
    """The stops that begin after the trial's first row with input (none without input)."""
    rows = np.flatnonzero(used)
    if rows.size == 0:
        return []
    first = float(t[rows[0]])
    return [s for s in stops if s.start_s > first]


def stop_hazard(stops: Sequence[Stop]) -> float:
    """The hazard of acting on a stop (1/s): stops acted on over the time at risk (NaN when
    there was no time at risk).

    >>> stop_hazard([Stop(0.0, 2.0, True), Stop(5.0, 6.0, False)])
    0.125
    """
    exposure = sum(s.wait_s for s in stops)
    if exposure <= 0.0:
        return float("nan")
    return sum(s.acted for s in stops) / exposure

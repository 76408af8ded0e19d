"""The need-driven participant's parameters, estimated directly from the original study's logs.

:mod:`labkit.sim.need_driven` teaches in bouts triggered by a need. Each of its parameters is
measured here per participant from the logged rows (:func:`~labkit.design.calibrate_original.
logged_trials`), and the population is given as the mean of the participants' values with
their SD (the between-participant spread a protocol's ``{mean, sd, min, max}`` states), and
the range of the participants' values as ``min``/``max`` (a drawn participant is clipped to
the people measured, so no simulated one teaches in 0.1 s bouts no one used)::

    python -m labkit.design.calibrate_participant /work/shared/datasets/mullen2021/users \\
        --write-protocol protocols/mullen2021-original.yaml

Definitions (a *bout* is :func:`~labkit.design.calibrate_original._bouts`'s: rows with input
less than 0.3 s apart; a *prompt* is a rising edge of a trigger flag; a bout is *prompted*
when it starts within :data:`ANSWER_WINDOW_S` after a prompt, else *on its own initiative*):

* ``first_input_s``: a trial's first bout's start, from the first row, when that bout is on
  its own initiative; the participant's median.
* ``bout_s``: the participant's median length of the bouts that do not open an answer (its
  own and the follow-ups below); ``bout_log_sd``: the SD of
  :math:`\\log L - \\overline{\\log L}_{participant}` over all bouts (within-participant).
* ``longest_bout_s`` (a check, not a parameter): the participant's longest bout; the largest
  of them is the need-driven participant's :data:`~labkit.sim.need_driven.LONGEST_BOUT_S`, the
  length no drawn bout exceeds (printed with :data:`CHECKS`, not written into a protocol).
* ``answer_bout_s``: the median :math:`A_{50}` of the model's lognormal answer
  (:math:`A_{50} e^{\\sigma_L z}`, ``bout_log_sd`` :math:`\\sigma_L`) whose mean is the
  participant's mean length :math:`\\bar A` of a prompt's *first answer*, the first bout
  starting in the prompt's *answer window* (from its row to :data:`ANSWER_WINDOW_S` later or
  the next prompt, whichever is first): :func:`lognormal_median`,
  :math:`A_{50} = \\bar A\\, e^{-\\sigma_L^2/2}`. The people's answers were not lognormal
  (their mean 1.08-1.16 times their median, the lognormal's 1.45), and the answers' time is
  what the interaction time sums.
* ``answer_repeat``: :func:`repeat_probability` of the participant's answered prompts and the
  bouts in their answer windows: the probability that an answer is followed by another.
* ``gap_s``: the time from a bout's end to the next bout's start in the same trial; median.
* ``answer_gap_s``: the same between two bouts in one prompt's answer window (an answer and
  its follow-up); median.
* ``prompt_latency_s``: from a prompt's row to the next row with input; median.
* ``direction_noise_rad``: the :math:`\\sigma` of the model's :math:`|N(0, \\sigma)|` below 90°
  whose RMS is that of the logged angles :math:`\\theta < 90°` between a row's input and the
  way to the true goal (rows with input more than 5 cm from it, the 3-D tasks, moving more
  than one stick axis): :func:`truncated_sigma`.
* ``single_axis_fraction``: the share of those rows moving one stick axis only; mean.
* ``deflection``: the median of :math:`\\min(\\lVert a_h \\rVert, 1)` over rows with input.
* ``wrong_way_deg``: the 90th percentile of the robot's heading error on rows left alone (no
  input in the 0.5 s before, robot moving, more than 5 cm from the true goal): the angle
  between its velocity over those 0.5 s and the way to the true goal, the error people let
  pass without acting 90 % of the time (at the start of a bout on one's own initiative the
  error was only slightly larger than on rows left alone: median 21-29° against 10-21°).
* ``low_belief_threshold``: the logged belief in the true goal at the start of a bout on its
  own initiative in a condition without prompts (GUI, AR); median.
* ``ar_belief_threshold``: the shown belief in the true goal below which the participant
  starts bouts on the AR overlay: :func:`rate_change_point` of its AR rows left alone (no input
  on the row before) from its own ``first_input_s`` on (the model's gate), each a bout's start
  or not; per participant. Of what the overlay shows, the true goal's belief separates the
  rows people started bouts on from those they let pass best (a two-rate log-likelihood gain
  of 89 over one rate, pooled; the margin to the next goal 85, the top goal's belief 61): 0.19
  starts a second below the pooled cut 0.575, 0.007 above it. The median belief at a bout's
  start (``low_belief_threshold``, 0.44) lies below the cut: half of the bouts begin above it.
* ``wristband_reliance``: :func:`reliance` of the participant's bouts on its own initiative a
  trial with the wristband (Haptic, AR+Haptic) and without it (GUI, AR): the share of the
  needs it let pass, waiting for a prompt.
* ``stall_hazard_hz`` and ``stall_hazard_wristband_hz``: the hazard of acting on one's own on
  a stop (:mod:`labkit.sim.stops`: the robot standing short of the goal, hands off) after the
  trial's first input (:func:`~labkit.sim.stops.engaged`), stops acted on over the time at
  risk (:func:`~labkit.sim.stops.stop_hazard`), in GUI and AR and in Haptic and AR+Haptic; per
  participant.
* ``wrong_way_hazard_hz`` (and, a check, not a parameter, ``wrong_way_hazard_wristband_hz``):
  the hazard of acting on one's own on a wrong-way episode
  (:func:`~labkit.sim.stops.wrong_way_episodes`: the robot, hands off, more than 5 cm from
  the goal and moving, heading more than the participant's own ``wrong_way_deg`` off the way
  to the true goal over 0.5 s) after the trial's first input, episodes acted on over their
  time at risk, in GUI and AR (and in Haptic and AR+Haptic); per participant. Most episodes
  are short (0.6 s on average) and end by themselves: people acted on about a fifth of them
  without the wristband. With the wristband the model acts at the same hazard on an episode
  its reliance did not let pass (an effective :math:`(1 - r) \\lambda`); the wristband's own
  hazard is printed beside it (:data:`CHECKS`), not written into a protocol.
* ``low_bar_hazard_hz``: the hazard of starting a bout on one's own on a low bar
  (:func:`~labkit.sim.stops.low_bar_episodes`: GUI trials, hands off, the GUI showing the
  true goal's belief below the participant's own ``low_belief_threshold`` and no alert) after
  the trial's first input, episodes acted on over their time at risk; per participant. What
  a logged row shows is the original GUI's last update, the row before's: its belief, and its
  alert, up while the logged cost C was over the task's threshold (the protocol's ``sigma``,
  as the importer records ``/gui/state``).
* ``stall_patience_s``: the participant's longest such stop (acted on or not; five of the ten
  logged participants ended their longest themselves, after 12-33 s): no one was seen to wait
  longer, and the model acts on every stop by then, prompted or not.

``wrong_way_reaction_s`` (now the latency of acting on a low belief on the AR overlay; a wrong
heading has its hazard) is not in the logs (they do not say when a person saw the overlay
change); it is the literature's: :data:`LITERATURE`.
"""

from __future__ import annotations

import argparse
import itertools
import math
import re
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from labkit.design.calibrate_original import BOUT_GAP_S, USED, LoggedTrial, _bouts, logged_trials
from labkit.protocol.model import load_protocol
from labkit.record.importers.mullen2021 import LOGGED_ACTION_UNIT_MPS, default_protocol_path
from labkit.sim.need_driven import HEADING_WINDOW_S, NEAR_M, STALL_FRACTION
from labkit.sim.stops import (
    ANSWER_WINDOW_S,
    Stop,
    engaged,
    low_bar_episodes,
    stop_episodes,
    stop_hazard,
    wrong_way_episodes,
)

__all__ = [
    "ANSWER_WINDOW_S",
    "CHECKS",
    "LITERATURE",
    "NEAR_M",
    "Estimate",
    "answer_windows",
    "lognormal_median",
    "main",
    "participant_estimates",
    "prompt_onsets",
    "rate_change_point",
    "reliance",
    "repeat_probability",
    "truncated_rms",
    "truncated_sigma",
    "write_protocol_section",
]

#: The conditions whose channels deliver prompts (the wristband).
PROMPTED = ("haptic", "ar_haptic")
#: The conditions whose GUI shows the belief bars and the alert (labkit's GUI condition; the
#: original left its window open in every condition, but it was the GUI method's display).
GUI_SHOWN = ("gui",)
#: The window of the robot's velocity (s), and (NEAR_M) the distance to the goal within which
#: heading and direction are not judged: the simulated participant's own.
WINDOW_S = HEADING_WINDOW_S
_MOVING_MPS = 0.002  # the calibration's "robot moving"
#: The original tasks' goal tolerance (m: no logged trial ended nearer than 0.0298 m;
#: protocols/mullen2021-original.yaml's ``tolerance``) and full deflection's speed (m/s), by
#: which a stop is judged in the logs as the simulated participant judges it.
LOGGED_TOLERANCE_M = 0.03
LOGGED_FULL_SPEED_MPS = LOGGED_ACTION_UNIT_MPS
#: Beyond this sigma (rad) |N(0, sigma)| below 90° is all but uniform (RMS 0.90 of 0.907).
SIGMA_CAP_RAD = 3.0


@dataclass(frozen=True)
class Estimate:
    """One parameter: the mean of the participants' values, their SD, and what it means.

    ``low`` and ``high`` are the range a protocol clips a drawn participant to: the range of
    the measured participants' own values (with two or more), within the plausible range.
    """

    name: str
    mean: float
    sd: float
    low: float
    high: float
    unit: str
    how: str
    participants: int

    def line(self) -> str:
        """``name: mean (SD sd over n participants) unit — how``."""
        return (
            f"{self.name}: {self.mean:.3g} {self.unit} (SD {self.sd:.3g} over "
            f"{self.participants} participants; range {self.low:.3g}-{self.high:.3g}) - {self.how}"
        )


#: The parameter the logs cannot give, with its source: (mean, sd, low, high, unit, how).
LITERATURE = {
    "wrong_way_reaction_s": (
        0.7,
        0.15,
        0.3,
        1.5,
        "s",
        "the latency of acting on a low belief on the AR overlay (a wrong heading has its "
        "hazard); not in the logs; visual choice reaction to an unexpected change, 0.4-1.0 s "
        "(Green 2000, 'How long does it take to stop?', Transp. Hum. Factors 2(3))",
    ),
}

#: Estimates printed as checks of the model, not written into a protocol (not its parameters).
CHECKS = ("wrong_way_hazard_wristband_hz", "longest_bout_s")

#: Plausible ranges (low, high) a drawn participant is clipped to, and the unit.
_RANGES = {
    "first_input_s": (0.0, 60.0, "s"),
    "bout_s": (0.1, 5.0, "s"),
    "bout_log_sd": (0.0, 2.0, "log s"),
    "longest_bout_s": (0.1, 60.0, "s"),
    "gap_s": (BOUT_GAP_S, 30.0, "s"),  # shorter gaps join two bouts into one
    "prompt_latency_s": (0.5, 10.0, "s"),
    "direction_noise_rad": (0.0, SIGMA_CAP_RAD, "rad"),
    "single_axis_fraction": (0.0, 1.0, "of bouts"),
    "deflection": (0.5, 1.0, "of full deflection"),
    "wrong_way_deg": (5.0, 90.0, "deg"),
    "low_belief_threshold": (0.05, 0.95, "belief"),
    "wristband_reliance": (0.0, 1.0, "probability"),
    "stall_hazard_hz": (0.0, 2.0, "1/s"),
    "stall_hazard_wristband_hz": (0.0, 2.0, "1/s"),
    "stall_patience_s": (1.0, 60.0, "s"),
    "wrong_way_hazard_hz": (0.0, 5.0, "1/s"),
    "wrong_way_hazard_wristband_hz": (0.0, 5.0, "1/s"),
    "low_bar_hazard_hz": (0.0, 5.0, "1/s"),
    "answer_bout_s": (0.1, 5.0, "s"),
    "answer_repeat": (0.0, 0.9, "probability"),
    "answer_gap_s": (BOUT_GAP_S, 10.0, "s"),
    "ar_belief_threshold": (0.05, 0.95, "belief"),
}

#: The cuts :func:`rate_change_point` tries (belief).
CUTS = tuple(round(0.05 + 0.025 * i, 3) for i in range(37))


def prompt_onsets(trial: LoggedTrial) -> list[int]:
    """Rows where a prompt's trigger flag turns on (any flag; rising edges)."""
    flags = trial.flags
    if flags.size == 0:
        return []
    rising = flags[1:] & ~flags[:-1]
    rows = {int(k) + 1 for k in np.flatnonzero(rising.any(axis=1))}
    if flags[0].any():
        rows.add(0)
    return sorted(rows)


def _row_at(trial: LoggedTrial, t: float) -> int:
    return int(np.searchsorted(trial.t, t - 1e-9))


def _own_initiative(trial: LoggedTrial, start: float, prompts: list[int]) -> bool:
    return not any(0.0 <= start - trial.t[k] <= ANSWER_WINDOW_S for k in prompts)


def reliance(with_wristband: float, without: float) -> float:
    """The share of bouts on one's own initiative the wristband took away:
    :math:`r = 1 - n_{with} / n_{without}` (bouts a trial), clipped to [0, 1] (0 when the
    participant taught nothing on its own without it).

    >>> reliance(1.0, 4.0), reliance(5.0, 4.0), reliance(1.0, 0.0)
    (0.75, 0.0, 0.0)
    """
    if without <= 0.0:
        return 0.0
    return min(1.0, max(0.0, 1.0 - with_wristband / without))


def repeat_probability(answered: int, bouts: int) -> float:
    """The probability :math:`q` that an answer is followed by another, from ``answered``
    prompts answered with ``bouts`` bouts in all: a geometric count of bouts a prompt,
    :math:`1/(1-q)` on average, so :math:`q = 1 - n_{answered} / n_{bouts}` (NaN without an
    answered prompt).

    >>> repeat_probability(4, 6), repeat_probability(4, 4), repeat_probability(0, 0)
    (0.33333333333333337, 0.0, nan)
    """
    if answered <= 0:
        return math.nan
    return 1.0 - answered / bouts


def rate_change_point(
    x: Sequence[float], started: Sequence[bool], dt: Sequence[float], cuts: Sequence[float] = CUTS
) -> float:
    """The cut :math:`c` of ``x`` below which bouts start at one rate and above it at another:
    with :math:`n_<, T_<` the starts and the time (s) of the rows with :math:`x < c` (each row
    ``dt`` long; ``started`` where a bout starts on it) and :math:`n_\\ge, T_\\ge` the rest,
    the :math:`c` among ``cuts`` that maximises the two-rate Poisson log-likelihood
    :math:`\\sum_{part} n \\log(n / T) - n` (NaN without a start).

    >>> rate_change_point([0.2, 0.3, 0.6, 0.8], [True, True, False, False], [1, 1, 1, 1])
    0.325
    """
    xs, hit, w = np.asarray(x, float), np.asarray(started, bool), np.asarray(dt, float)
    if not hit.any():
        return math.nan

    def loglik(cut: float) -> float:
        total = 0.0
        for part in (xs < cut, xs >= cut):
            n, time = float(hit[part].sum()), float(w[part].sum())
            if n > 0:
                total += n * math.log(n / time) - n
        return total

    return max(cuts, key=loglik)


def lognormal_median(mean: float, log_sd: float) -> float:
    """The median of the lognormal with log SD ``log_sd`` whose mean is ``mean``:
    :math:`m\\, e^{-\\sigma^2/2}`.

    >>> round(lognormal_median(2.0, 0.0), 6), round(lognormal_median(math.e ** 0.5, 1.0), 6)
    (2.0, 1.0)
    """
    return mean * math.exp(-0.5 * log_sd**2)


def answer_windows(
    starts: Sequence[float], prompts: Sequence[float], window_s: float = ANSWER_WINDOW_S
) -> list[list[int]]:
    """For each prompt (its time, sorted), the indices of the bouts (by start) in its answer
    window: from the prompt to ``window_s`` later or the next prompt, whichever is first.

    >>> answer_windows([0.5, 2.0, 3.0, 12.0], [1.0, 2.5])
    [[1], [2]]
    """
    out = []
    for i, p in enumerate(prompts):
        end = min(p + window_s, prompts[i + 1] if i + 1 < len(prompts) else math.inf)
        out.append([k for k, s in enumerate(starts) if p <= s < end])
    return out


def truncated_rms(sigma: float) -> float:
    """RMS of :math:`|N(0, \\sigma)|` conditioned below :math:`\\pi/2` (rad), by quadrature.

    It rises with :math:`\\sigma` from 0 to :math:`\\pi / (2\\sqrt 3) \\approx 0.907` (the
    uniform angle's).
    """
    theta = np.linspace(0.0, 0.5 * math.pi, 2001)
    weight = np.exp(-0.5 * (theta / sigma) ** 2)
    weight[[0, -1]] *= 0.5  # the trapezoidal rule
    return math.sqrt(float(np.sum(weight * theta**2) / np.sum(weight)))


def truncated_sigma(rms: float, high: float = SIGMA_CAP_RAD) -> float:
    """The :math:`\\sigma` whose :func:`truncated_rms` is ``rms`` (bisection; ``high`` when
    ``rms`` is at or beyond the uniform's)."""
    lo, hi = 1e-6, high
    if truncated_rms(hi) <= rms:
        return hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if truncated_rms(mid) < rms else (lo, mid)
    return 0.5 * (lo + hi)


def _quiet_headings(
    trial: LoggedTrial, used: np.ndarray, way: np.ndarray, distance: np.ndarray
) -> list[float]:
    """The robot's heading error (deg) on rows left alone: no input in the :data:`WINDOW_S`
    before, the robot moving and more than :data:`NEAR_M` from the true goal.

    The heading is the robot's velocity over the window against the way to the true goal."""
    out = []
    for k in range(1, len(trial.t)):
        j = _row_at(trial, float(trial.t[k]) - WINDOW_S)
        if k - j < 2 or distance[k] <= NEAR_M or used[j : k + 1].any():
            continue
        v = (trial.position[k] - trial.position[j]) / (trial.t[k] - trial.t[j])
        speed = float(np.linalg.norm(v))
        if speed > _MOVING_MPS:
            cos = float(v @ way[k]) / (speed * distance[k])
            out.append(math.degrees(math.acos(max(-1.0, min(1.0, cos)))))
    return out


def _hazards(
    episodes: dict[tuple[str, bool], list[Stop]], wristband: bool
) -> dict[str, list[float]]:
    """Each participant's hazard (:func:`~labkit.sim.stops.stop_hazard`) with or without the
    wristband; a participant with no time at risk there has none (left out, not NaN)."""
    out = {}
    for (user, with_it), own in episodes.items():
        hazard = stop_hazard(own)
        if with_it == wristband and math.isfinite(hazard):
            out[user] = [hazard]
    return out


def _alert_thresholds() -> dict[str, float]:
    """Each task's criticality threshold (m) in the original protocol: the GUI's alert is up
    while C is over it."""
    protocol = load_protocol(default_protocol_path())
    return {task.id: protocol.autonomy_for("gui").for_task(task).sigma for task in protocol.tasks}


def _shown_bar(trial: LoggedTrial, sigma: float) -> tuple[np.ndarray, np.ndarray]:
    """What the GUI showed at each logged row: the true goal's belief and the alert of the row
    before (the loop's last update; the first row shows its own)."""
    belief = trial.belief[:, trial.true_goal]
    alert = trial.cost > sigma
    return np.concatenate((belief[:1], belief[:-1])), np.concatenate((alert[:1], alert[:-1]))


def participant_estimates(trials: Sequence[LoggedTrial]) -> list[Estimate]:
    """Each need-driven parameter's estimate (module docstring), in ``NEED_DRIVEN`` order
    with ``deflection`` last."""
    per: dict[str, dict[str, list[float]]] = {name: {} for name in _RANGES}
    log_lengths: dict[str, list[float]] = {}
    headings: dict[str, list[float]] = {}
    # Per participant and wristband (with, without): bouts on its own initiative, trials.
    own_bouts: dict[tuple[str, bool], list[int]] = {}
    # Per participant: prompts answered, and the bouts in their answer windows.
    answers: dict[str, list[int]] = {}
    stops: dict[tuple[str, bool], list[Stop]] = {}
    # What a wrong-way episode is judged on, per trial, once each participant's threshold is
    # known: (participant, wristband, times, positions, ways, rows with input, prompts).
    motions: list[tuple[str, bool, np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[float]]]
    motions = []
    # AR rows left alone, per participant: (trial seconds, shown belief, a bout starts there, dt).
    shown: dict[str, list[tuple[float, float, bool, float]]] = {}
    # What the GUI showed, per GUI trial, once each participant's threshold is known:
    # (participant, times, the true goal's bar, the alert, rows with input, prompts).
    bars: list[tuple[str, np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[float]]] = []
    alert_sigma = _alert_thresholds()

    def add(name: str, user: str, value: float) -> None:
        per[name].setdefault(user, []).append(value)

    for trial in trials:
        user, t0 = trial.user, float(trial.t[0])
        bouts = _bouts(trial)
        prompts = prompt_onsets(trial)
        used = np.linalg.norm(trial.a_h, axis=1) > USED
        way = trial.goals[:, trial.true_goal] - trial.position
        distance = np.linalg.norm(way, axis=1)
        if bouts and _own_initiative(trial, bouts[0][0], prompts):
            add("first_input_s", user, bouts[0][0] - t0)
        own_bouts.setdefault((user, trial.condition in PROMPTED), []).append(
            sum(_own_initiative(trial, start, prompts) for start, _ in bouts)
        )
        windows = answer_windows([s for s, _ in bouts], [float(trial.t[k]) for k in prompts])
        opens = {w[0] for w in windows if w}
        tally = answers.setdefault(user, [0, 0])
        for w in windows:
            if w:
                add("answer_bout_s", user, bouts[w[0]][1])
                tally[0], tally[1] = tally[0] + 1, tally[1] + len(w)
            for i, j in itertools.pairwise(w):
                add("answer_gap_s", user, bouts[j][0] - (bouts[i][0] + bouts[i][1]))
        for index, (_, length) in enumerate(bouts):
            if index not in opens:
                add("bout_s", user, length)
            log_lengths.setdefault(user, []).append(math.log(length))
        for (s0, l0), (s1, _) in itertools.pairwise(bouts):
            add("gap_s", user, s1 - (s0 + l0))
        for p in prompts:
            after = np.flatnonzero(used[p:])
            if after.size:
                add("prompt_latency_s", user, float(trial.t[p + after[0]] - trial.t[p]))
        for k in np.flatnonzero(used):
            add("deflection", user, min(float(np.linalg.norm(trial.a_h[k])), 1.0))
        if trial.task != "placing":  # 3-D input; Placing's a_h may be rotation
            a = trial.a_h[:, :3]
            ok = used & (np.linalg.norm(a, axis=1) > 0) & (distance > NEAR_M)
            for k in np.flatnonzero(ok):
                single = int(np.count_nonzero(np.abs(a[k]) > USED)) == 1
                add("single_axis_fraction", user, float(single))
                cos = a[k] @ way[k] / (np.linalg.norm(a[k]) * distance[k])
                angle = math.acos(max(-1.0, min(1.0, float(cos))))
                if not single and angle < 0.5 * math.pi:  # the model's angles are below 90°
                    add("direction_noise_rad", user, angle)
        for start, _ in bouts:
            if _own_initiative(trial, start, prompts) and trial.condition not in PROMPTED:
                row = _row_at(trial, start)
                add("low_belief_threshold", user, float(trial.belief[row, trial.true_goal]))
        if trial.condition == "ar":
            starts = {_row_at(trial, start) for start, _ in bouts}
            rows = shown.setdefault(user, [])
            for row in range(1, len(trial.t)):
                if not used[row - 1]:
                    belief = float(trial.belief[row - 1, trial.true_goal])
                    dt = float(trial.t[row] - trial.t[row - 1])
                    rows.append((float(trial.t[row]) - t0, belief, row in starts, dt))
        if trial.condition in GUI_SHOWN:
            bar, alert = _shown_bar(trial, alert_sigma[trial.task])
            felt = [float(trial.t[k]) - t0 for k in prompts]
            bars.append((user, trial.t - t0, bar, alert, used, felt))
        headings[user] = headings.get(user, []) + _quiet_headings(trial, used, way, distance)
        episodes = stop_episodes(
            trial.t - t0,
            trial.position,
            distance,
            used,
            tolerance=LOGGED_TOLERANCE_M,
            stall_mps=STALL_FRACTION * LOGGED_FULL_SPEED_MPS,
            prompts=[float(trial.t[k]) - t0 for k in prompts],
        )
        stops.setdefault((user, trial.condition in PROMPTED), []).extend(
            engaged(episodes, trial.t - t0, used)
        )
        motions.append(
            (
                user,
                trial.condition in PROMPTED,
                trial.t - t0,
                trial.position,
                way,
                used,
                [float(trial.t[k]) - t0 for k in prompts],
            )
        )

    per["wrong_way_deg"] = {u: [float(np.percentile(h, 90))] for u, h in headings.items() if h}
    per["wristband_reliance"] = {
        u: [reliance(float(np.mean(own_bouts[u, True])), float(np.mean(own_bouts[u, False])))]
        for u, wristband in own_bouts
        if wristband and (u, False) in own_bouts
    }

    for name, wristband in (("stall_hazard_hz", False), ("stall_hazard_wristband_hz", True)):
        per[name] = _hazards(stops, wristband)
    wrong_ways: dict[tuple[str, bool], list[Stop]] = {}
    for user, wristband, t, position, way, used, felt in motions:
        if user not in per["wrong_way_deg"]:
            continue
        episodes = wrong_way_episodes(
            t,
            position,
            way,
            used,
            stall_mps=STALL_FRACTION * LOGGED_FULL_SPEED_MPS,
            wrong_way_deg=per["wrong_way_deg"][user][0],
            prompts=felt,
        )
        wrong_ways.setdefault((user, wristband), []).extend(engaged(episodes, t, used))
    for name, wristband in (
        ("wrong_way_hazard_hz", False),
        ("wrong_way_hazard_wristband_hz", True),
    ):
        per[name] = _hazards(wrong_ways, wristband)
    lows: dict[tuple[str, bool], list[Stop]] = {}
    for user, t, bar, alert, used, felt in bars:
        if user not in per["low_belief_threshold"]:
            continue
        threshold = float(np.median(per["low_belief_threshold"][user]))
        episodes = low_bar_episodes(t, bar, alert, used, threshold=threshold, prompts=felt)
        lows.setdefault((user, False), []).extend(engaged(episodes, t, used))
    per["low_bar_hazard_hz"] = _hazards(lows, False)
    longest: dict[str, list[float]] = {}
    for (u, _), v in stops.items():
        longest.setdefault(u, []).extend(s.wait_s for s in v)
    per["stall_patience_s"] = {u: [max(v)] for u, v in longest.items() if v}
    per["answer_repeat"] = {u: [repeat_probability(*n)] for u, n in answers.items() if n[0] > 0}
    per["longest_bout_s"] = {u: [math.exp(max(v))] for u, v in log_lengths.items() if v}
    for user, rows in shown.items():
        if user not in per["first_input_s"]:
            continue
        gate = float(np.median(per["first_input_s"][user]))
        late = [r for r in rows if r[0] >= gate]
        cut = rate_change_point([r[1] for r in late], [r[2] for r in late], [r[3] for r in late])
        if math.isfinite(cut):
            per["ar_belief_threshold"][user] = [cut]

    def summary(name: str, values: dict[str, list[float]], statistic: str, how: str) -> Estimate:
        if statistic == "mean":
            each = [float(np.mean(v)) for v in values.values() if v]
        elif statistic == "truncated":
            each = [
                truncated_sigma(math.sqrt(float(np.mean(np.square(v)))))
                for v in values.values()
                if v
            ]
        else:
            each = [float(np.median(v)) for v in values.values() if v]
        low, high, unit = _RANGES[name]
        sd = float(np.std(each, ddof=1)) if len(each) >= 2 else 0.0
        mean = float(np.mean(each)) if each else math.nan
        if len(each) >= 2:  # the range of the people measured, within the plausible one
            low, high = max(low, min(each)), min(high, max(each))
        return Estimate(name, mean, sd, low, high, unit, how, len(each))

    within = [x - float(np.mean(v)) for v in log_lengths.values() for x in v]
    log_sd = float(np.std(within, ddof=1)) if len(within) >= 2 else 0.0
    # The answer's median as the model draws it: the lognormal with the bouts' log SD whose
    # mean is the participant's mean first answer (the people's answers were not lognormal:
    # mean 1.08-1.16 times their median, not exp(sd^2 / 2) = 1.45 times).
    per["answer_bout_s"] = {
        u: [lognormal_median(float(np.mean(v)), log_sd)] for u, v in per["answer_bout_s"].items()
    }
    low, high, unit = _RANGES["bout_log_sd"]
    mean_rt, sd_rt, low_rt, high_rt, unit_rt, how_rt = LITERATURE["wrong_way_reaction_s"]
    return [
        summary(
            "first_input_s",
            per["first_input_s"],
            "median",
            "start of a trial's first bout, when on its own initiative; participant median",
        ),
        summary(
            "bout_s",
            per["bout_s"],
            "median",
            "length of a bout that does not open a prompt's answer (its own, a follow-up); "
            "participant median",
        ),
        Estimate(
            "bout_log_sd",
            log_sd,
            0.0,
            low,
            high,
            unit,
            "SD of log bout length about each participant's mean (within-participant)",
            len(log_lengths),
        ),
        summary(
            "longest_bout_s",
            per["longest_bout_s"],
            "mean",
            "the participant's longest bout, a check: the largest (the range's max) is the "
            "model's LONGEST_BOUT_S, which no drawn bout exceeds; per participant",
        ),
        summary("gap_s", per["gap_s"], "median", "end of a bout to the next; participant median"),
        summary(
            "wrong_way_deg",
            per["wrong_way_deg"],
            "median",
            "90th percentile of the robot's heading error (velocity over 0.5 s against the "
            "way to the true goal) on rows left alone, the error people let pass 90 % of the "
            "time; per participant",
        ),
        Estimate("wrong_way_reaction_s", mean_rt, sd_rt, low_rt, high_rt, unit_rt, how_rt, 0),
        summary(
            "low_belief_threshold",
            per["low_belief_threshold"],
            "median",
            "logged belief in the true goal at the start of a bout on its own initiative, "
            "GUI/AR; participant median",
        ),
        summary(
            "prompt_latency_s",
            per["prompt_latency_s"],
            "median",
            "prompt's row to the next row with input; participant median",
        ),
        summary(
            "direction_noise_rad",
            per["direction_noise_rad"],
            "truncated",
            "sigma of |N(0, sigma)| below 90 deg with the RMS of the logged angles of the input "
            "to the way to the true goal below 90 deg, rows moving more than one axis (3-D "
            "tasks, > 5 cm); per participant",
        ),
        summary(
            "single_axis_fraction",
            per["single_axis_fraction"],
            "mean",
            "share of the rows with input moving one stick axis only (3-D tasks, > 5 cm); "
            "per participant",
        ),
        summary(
            "wristband_reliance",
            per["wristband_reliance"],
            "mean",
            "1 - (bouts on its own initiative a trial with the wristband, Haptic and AR+Haptic) / "
            "(without it, GUI and AR), clipped to [0, 1]; per participant",
        ),
        summary(
            "stall_hazard_hz",
            per["stall_hazard_hz"],
            "mean",
            "hazard of acting on one's own on a stop (robot under 2.5 mm/s over 0.5 s short of "
            "the goal, hands off, after the trial's first input; labkit.sim.stops): stops "
            "acted on / time at risk, GUI and AR; per participant",
        ),
        summary(
            "stall_hazard_wristband_hz",
            per["stall_hazard_wristband_hz"],
            "mean",
            "the same with the wristband (Haptic and AR+Haptic; a prompt ends a stop, "
            "censored); per participant",
        ),
        summary(
            "wrong_way_hazard_hz",
            per["wrong_way_hazard_hz"],
            "mean",
            "hazard of acting on one's own on a wrong-way episode (hands off, the robot > 5 cm "
            "from the goal and moving, heading more than the participant's wrong_way_deg off "
            "the way over 0.5 s, after the trial's first input; labkit.sim.stops): episodes "
            "acted on / time at risk, GUI and AR; per participant",
        ),
        summary(
            "wrong_way_hazard_wristband_hz",
            per["wrong_way_hazard_wristband_hz"],
            "mean",
            "the same with the wristband (Haptic and AR+Haptic), a check: the model's is "
            "(1 - wristband_reliance) x wrong_way_hazard_hz; per participant",
        ),
        summary(
            "low_bar_hazard_hz",
            per["low_bar_hazard_hz"],
            "mean",
            "hazard of starting a bout on one's own on a low bar (GUI trials, hands off, the "
            "GUI showing the true goal's belief below the participant's low_belief_threshold "
            "and no alert, after the trial's first input; labkit.sim.stops): episodes acted "
            "on / time at risk; per participant",
        ),
        summary(
            "stall_patience_s",
            per["stall_patience_s"],
            "mean",
            "the participant's longest stop after the first input (acted on or not): the "
            "model acts on a stop by then at the latest; per participant",
        ),
        summary(
            "answer_bout_s",
            per["answer_bout_s"],
            "median",
            f"median of the lognormal (log SD bout_log_sd) whose mean is the participant's mean "
            f"length of a prompt's first answer (the first bout within {ANSWER_WINDOW_S:g} s "
            "after it, before the next prompt); per participant",
        ),
        summary(
            "answer_repeat",
            per["answer_repeat"],
            "mean",
            "1 - (prompts answered) / (bouts in their answer windows): the probability that "
            "an answer is followed by another; per participant",
        ),
        summary(
            "answer_gap_s",
            per["answer_gap_s"],
            "median",
            "from the end of a bout to the next one's start within the same prompt's answer "
            "window (an answer's follow-ups); participant median",
        ),
        summary(
            "ar_belief_threshold",
            per["ar_belief_threshold"],
            "mean",
            "the shown belief in the true goal below which bouts start on the AR overlay: the "
            "change point of the bout-start rate (two-rate Poisson likelihood) over the AR rows "
            "left alone from the participant's first_input_s on; per participant",
        ),
        summary(
            "deflection",
            per["deflection"],
            "median",
            "min(|a_h|, 1) of rows with input; participant median",
        ),
    ]


_COMMENTS = ("  # from the logs:", "  # from the literature:")
_COMMENT = re.compile(r"^  # from the (?:logs|literature): ([a-z_]+) ")


def _clip_sd(e: Estimate) -> float:
    return 0.0 if not math.isfinite(e.sd) else e.sd


def write_protocol_section(path: Path, estimates: Sequence[Estimate]) -> None:
    """Set the estimates in a protocol's ``simulated_participant`` section, each with a comment.

    An entry already there (``  name: {...}`` and its comment lines) is replaced; a new one is
    added at the section's end. An estimate the rows could not give (no participant had any
    time at risk: its mean is NaN) is not written, so the entry there stays. The rest of the
    file is left as it was, and so are the :data:`CHECKS`, which are not parameters.
    """
    estimates = [e for e in estimates if math.isfinite(e.mean) and e.name not in CHECKS]
    lines = path.read_text("utf-8").splitlines()
    try:
        start = next(i for i, s in enumerate(lines) if s.startswith("simulated_participant:"))
    except StopIteration:
        raise ValueError(f"{path}: no simulated_participant section") from None
    end = next(
        (i for i in range(start + 1, len(lines)) if lines[i] and not lines[i].startswith(" ")),
        len(lines),
    )
    names = {e.name for e in estimates}
    entry = re.compile(r"^  ([a-z_]+):")
    kept: list[str] = []
    for line in lines[start + 1 : end]:
        m = entry.match(line)
        if m and m.group(1) in names:
            continue
        c = _COMMENT.match(line)
        if c and c.group(1) in names:  # an estimate's own comment (another's stays)
            continue
        kept.append(line)
    while kept and not kept[-1].strip():
        kept.pop()
    added = []
    for e in estimates:
        mean = min(max(e.mean, e.low), e.high)
        source = _COMMENTS[0] if e.participants else _COMMENTS[1]
        added.append(f"{source} {e.name} ({e.unit}), {e.how}")
        added.append(
            f"  {e.name}: {{mean: {mean:.4g}, sd: {_clip_sd(e):.3g}, min: {e.low:.4g}, "
            f"max: {e.high:.4g}}}"
        )
    tail = ["", *lines[end:]] if end < len(lines) else []
    text = "\n".join([*lines[: start + 1], *kept, *added, *tail]) + "\n"
    path.write_text(text, "utf-8")


def main(argv: Sequence[str] | None = None) -> int:
    """Print the estimates; with ``--write-protocol`` set them in a protocol."""
    parser = argparse.ArgumentParser(prog="python -m labkit.design.calibrate_participant")
    parser.add_argument("users", type=Path, help="the original study's users/ folder")
    parser.add_argument(
        "--write-protocol",
        type=Path,
        metavar="YAML",
        help="set the estimates in this protocol's simulated_participant section "
        "(e.g. protocols/mullen2021-original.yaml)",
    )
    args = parser.parse_args(argv)
    if not args.users.is_dir():
        print(
            f"error: {args.users} is not a folder; pass the dataset's users/ folder",
            file=sys.stderr,
        )
        return 2
    if args.write_protocol is not None and not args.write_protocol.is_file():
        print(f"error: {args.write_protocol} is not a protocol file", file=sys.stderr)
        return 2
    estimates = participant_estimates(list(logged_trials(args.users)))
    print("the need-driven participant's parameters (mean of the participants' values, SD):")
    for estimate in estimates:
        if estimate.name not in CHECKS:
            print(f"  {estimate.line()}")
    print("checks of the model (not written):")
    for estimate in estimates:
        if estimate.name in CHECKS:
            print(f"  {estimate.line()}")
    if args.write_protocol is not None:
        try:
            write_protocol_section(args.write_protocol, estimates)
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        print(f"written into {args.write_protocol}'s simulated_participant section")
    return 0


if __name__ == "__main__":
    sys.exit(main())

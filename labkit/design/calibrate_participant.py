"""The need-driven participant's parameters, estimated directly from the original study's logs.

:mod:`labkit.sim.need_driven` teaches in bouts triggered by a need. Each of its parameters is
measured here per participant from the logged rows (:func:`~labkit.design.calibrate_original.
logged_trials`), and the population is given as the mean of the participants' values with
their SD (the between-participant spread a protocol's ``{mean, sd, min, max}`` states)::

    python -m labkit.design.calibrate_original /work/shared/datasets/mullen2021/users \\
        --write-protocol protocols/mullen2021-original.yaml

Definitions (a *bout* is :func:`~labkit.design.calibrate_original._bouts`'s: rows with input
less than 0.3 s apart; a *prompt* is a rising edge of a trigger flag; a bout is *prompted*
when it starts within :data:`ANSWER_WINDOW_S` after a prompt, else *on its own initiative*):

* ``first_input_s``: a trial's first bout's start, from the first row, when that bout is on
  its own initiative; the participant's median.
* ``bout_s``: the participant's median bout length; ``bout_log_sd``: the SD of
  :math:`\\log L - \\overline{\\log L}_{participant}` over all bouts (within-participant).
* ``gap_s``: the time from a bout's end to the next bout's start in the same trial; median.
* ``prompt_latency_s``: from a prompt's row to the next row with input; median.
* ``direction_noise_rad``: :math:`\\sqrt{\\overline{\\theta^2}}`, with :math:`\\theta` the angle
  between a row's input and the way to the true goal (rows with input more than 5 cm from it,
  the 3-D tasks), which is the :math:`\\sigma` of the model's :math:`|N(0, \\sigma)|`.
* ``deflection``: the median of :math:`\\min(\\lVert a_h \\rVert, 1)` over rows with input.
* ``wrong_way_deg``: the angle between the robot's velocity over the 0.5 s before a bout on
  its own initiative and the way to the true goal then (more than 5 cm from it, robot moving);
  median.
* ``low_belief_threshold``: the logged belief in the true goal at the start of a bout on its
  own initiative in a condition that shows the belief (GUI, AR, AR+Haptic); median.

``wrong_way_reaction_s`` is not in the logs (they do not say when a person saw the robot turn);
it is the literature's: :data:`LITERATURE`.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from labkit.design.calibrate_original import USED, LoggedTrial, _bouts

__all__ = [
    "ANSWER_WINDOW_S",
    "LITERATURE",
    "Estimate",
    "participant_estimates",
    "prompt_onsets",
    "write_protocol_section",
]

#: A bout starting this soon after a prompt answers it (s); the logged answers took 2.7-4.2 s.
ANSWER_WINDOW_S = 8.0
#: Nearer the goal than this (m), heading and direction are not judged (the robot slows).
NEAR_M = 0.05
#: The window of the robot's velocity before a bout (s) (labkit.sim.need_driven's).
WINDOW_S = 0.5
_MOVING_MPS = 0.002  # the calibration's "robot moving"


@dataclass(frozen=True)
class Estimate:
    """One parameter: the mean of the participants' values, their SD, and what it means.

    ``low`` and ``high`` are the plausible range a protocol clips a drawn participant to.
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
            f"{self.participants} participants; range {self.low:g}-{self.high:g}) - {self.how}"
        )


#: The parameter the logs cannot give, with its source: (mean, sd, low, high, unit, how).
LITERATURE = {
    "wrong_way_reaction_s": (
        0.7,
        0.15,
        0.3,
        1.5,
        "s",
        "not in the logs; visual choice reaction to an unexpected motion, 0.4-1.0 s "
        "(Green 2000, 'How long does it take to stop?', Transp. Hum. Factors 2(3))",
    ),
}

#: Plausible ranges (low, high) a drawn participant is clipped to, and the unit.
_RANGES = {
    "first_input_s": (0.0, 60.0, "s"),
    "bout_s": (0.1, 5.0, "s"),
    "bout_log_sd": (0.0, 2.0, "log s"),
    "gap_s": (0.0, 30.0, "s"),
    "prompt_latency_s": (0.5, 10.0, "s"),
    "direction_noise_rad": (0.0, 1.5, "rad"),
    "deflection": (0.5, 1.0, "of full deflection"),
    "wrong_way_deg": (5.0, 90.0, "deg"),
    "low_belief_threshold": (0.05, 0.95, "belief"),
}


def prompt_onsets(trial: LoggedTrial) -> list[int]:
    """Rows where a prompt's trigger flag turns on (any flag; rising edges)."""
    flags = trial.flags
    if flags.size == 0:
        return []
    rising = flags[1:] & ~flags[:-1]
    rows = set(np.flatnonzero(rising.any(axis=1)) + 1)
    if flags[0].any():
        rows.add(0)
    return sorted(int(k) for k in rows)


def _row_at(trial: LoggedTrial, t: float) -> int:
    return int(np.searchsorted(trial.t, t - 1e-9))


def _own_initiative(trial: LoggedTrial, start: float, prompts: list[int]) -> bool:
    return not any(0.0 <= start - trial.t[k] <= ANSWER_WINDOW_S for k in prompts)


def participant_estimates(trials: Sequence[LoggedTrial]) -> list[Estimate]:
    """Each need-driven parameter's estimate (module docstring), in ``NEED_DRIVEN`` order
    with ``deflection`` last."""
    per: dict[str, dict[str, list[float]]] = {name: {} for name in _RANGES}
    log_lengths: dict[str, list[float]] = {}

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
        for _, length in bouts:
            add("bout_s", user, length)
            log_lengths.setdefault(user, []).append(math.log(length))
        for (s0, l0), (s1, _) in itertools.pairwise(bouts):
            add("gap_s", user, s1 - (s0 + l0))
        for k in prompts:
            after = np.flatnonzero(used[k:])
            if after.size:
                add("prompt_latency_s", user, float(trial.t[k + after[0]] - trial.t[k]))
        for k in np.flatnonzero(used):
            add("deflection", user, min(float(np.linalg.norm(trial.a_h[k])), 1.0))
        if trial.task != "placing":  # 3-D input; Placing's a_h may be rotation
            a = trial.a_h[:, :3]
            ok = used & (np.linalg.norm(a, axis=1) > 0) & (distance > NEAR_M)
            for k in np.flatnonzero(ok):
                cos = a[k] @ way[k] / (np.linalg.norm(a[k]) * distance[k])
                add("direction_noise_rad", user, math.acos(max(-1.0, min(1.0, float(cos)))))
        for start, _ in bouts:
            if not _own_initiative(trial, start, prompts):
                continue
            k = _row_at(trial, start)
            if trial.condition != "haptic":
                add("low_belief_threshold", user, float(trial.belief[k, trial.true_goal]))
            j = _row_at(trial, start - WINDOW_S)
            if k - j < 2 or distance[k] <= NEAR_M:
                continue
            v = (trial.position[k] - trial.position[j]) / (trial.t[k] - trial.t[j])
            speed = float(np.linalg.norm(v))
            if speed > _MOVING_MPS:
                cos = float(v @ way[k]) / (speed * distance[k])
                add("wrong_way_deg", user, math.degrees(math.acos(max(-1.0, min(1.0, cos)))))

    def summary(name: str, values: dict[str, list[float]], statistic: str, how: str) -> Estimate:
        if statistic == "rms":
            each = [math.sqrt(float(np.mean(np.square(v)))) for v in values.values() if v]
        else:
            each = [float(np.median(v)) for v in values.values() if v]
        low, high, unit = _RANGES[name]
        sd = float(np.std(each, ddof=1)) if len(each) >= 2 else 0.0
        mean = float(np.mean(each)) if each else math.nan
        return Estimate(name, mean, sd, low, high, unit, how, len(each))

    within = [x - float(np.mean(v)) for v in log_lengths.values() for x in v]
    log_sd = float(np.std(within, ddof=1)) if len(within) >= 2 else 0.0
    low, high, unit = _RANGES["bout_log_sd"]
    mean_rt, sd_rt, low_rt, high_rt, unit_rt, how_rt = LITERATURE["wrong_way_reaction_s"]
    return [
        summary(
            "first_input_s",
            per["first_input_s"],
            "median",
            "start of a trial's first bout, when on its own initiative; participant median",
        ),
        summary("bout_s", per["bout_s"], "median", "bout length; participant median"),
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
        summary("gap_s", per["gap_s"], "median", "end of a bout to the next; participant median"),
        summary(
            "wrong_way_deg",
            per["wrong_way_deg"],
            "median",
            "angle of the robot's velocity (0.5 s before a bout on its own initiative) to the "
            "way to the true goal; participant median",
        ),
        Estimate("wrong_way_reaction_s", mean_rt, sd_rt, low_rt, high_rt, unit_rt, how_rt, 0),
        summary(
            "low_belief_threshold",
            per["low_belief_threshold"],
            "median",
            "logged belief in the true goal at the start of a bout on its own initiative, "
            "GUI/AR/AR+Haptic; participant median",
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
            "rms",
            "RMS angle of the input to the way to the true goal (3-D tasks, > 5 cm); "
            "participant RMS",
        ),
        summary(
            "deflection",
            per["deflection"],
            "median",
            "min(|a_h|, 1) of rows with input; participant median",
        ),
    ]


def _clip_sd(e: Estimate) -> float:
    return 0.0 if not math.isfinite(e.sd) else e.sd


def write_protocol_section(path: Path, estimates: Sequence[Estimate]) -> None:
    """Set the estimates in a protocol's ``simulated_participant`` section, each with a comment.

    An entry already there (``  name: {...}`` and its comment lines) is replaced; a new one is
    added at the section's end. The rest of the file is left as it was.
    """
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
        if line.startswith("  # measured:"):
            continue
        kept.append(line)
    while kept and not kept[-1].strip():
        kept.pop()
    added = []
    for e in estimates:
        mean = min(max(e.mean, e.low), e.high)
        added.append(f"  # measured: {e.name} ({e.unit}), {e.how}")
        added.append(
            f"  {e.name}: {{mean: {mean:.4g}, sd: {_clip_sd(e):.3g}, min: {e.low:g}, "
            f"max: {e.high:g}}}"
        )
    tail = ["", *lines[end:]] if end < len(lines) else []
    text = "\n".join([*lines[: start + 1], *kept, *added, *tail]) + "\n"
    path.write_text(text, "utf-8")

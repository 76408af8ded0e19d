"""How participants taught, measured the same way on the original study's logs and on simulated
participants: the diagnosis of the need-driven participant (issue 26).

Both sides are turned into one per-tick form, a :class:`TeachingTape` (times, the human input
and the robot's own command in m/s, the belief in the true goal, the delivered prompts), and
profiled by one function, :func:`trial_profile`, whose interaction time and teaching efficiency
are :mod:`labkit.record.measures`' own. Per condition it reports (means of the participants'
means, as the paper's figures are):

* ``interaction_time_s``, ``teaching_efficiency``, ``final_belief`` (the measures);
* ``self_bouts`` and ``prompted_bouts`` a trial: bouts of input
  (:func:`~labkit.design.calibrate_original.input_bouts`) started within
  :data:`~labkit.design.calibrate_participant.ANSWER_WINDOW_S` after a delivered prompt are
  *prompted*, the others *on its own initiative*;
* ``self_input_s`` and ``prompted_input_s``: the input time in each kind of bout;
* ``bout_s``: mean bout length; ``first_input_s``: the first bout's start;
* ``magnitude``: mean :math:`\\lVert a_h \\rVert / v_{max}` of the rows with input;
* ``gain_per_s``: the belief in the true goal gained on rows with input per second of input,
  :math:`\\sum_{k\\,\\text{used}} (b_k - b_{k-1}) / T_{int}` (row :math:`k`'s belief is the
  one updated with its input, in the logs as in labkit);
* ``right_share``: the share of bouts on its own initiative that began with the belief in the
  true goal already above :data:`RIGHT_BELIEF` (teaching a robot that was already right);
* ``against_share``: the share of rows with input whose input points against the robot's own
  command (:math:`a_h \\cdot a_r < 0`);
* ``stops`` a trial and ``stops_acted`` (a trial, on one's own initiative), and
  ``stop_hazard_hz`` (the condition's stops after a trial's first input acted on over their
  time at risk, pooled over its participants: what the need-driven participant's stop hazard
  is measured on): :mod:`labkit.sim.stops`, the robot standing short of the goal, hands off;
* ``wrong_ways`` a trial, ``wrong_ways_acted`` and ``wrong_way_hazard_hz``: the same for the
  robot heading the wrong way (:func:`labkit.sim.stops.wrong_way_episodes`), judged on both
  sides at one threshold, the protocol's mean ``wrong_way_deg``.

Run ``python -m labkit.bench.teaching_profile USERS -n 4`` (users: the dataset's ``users/``
folder; ``-n``: simulated participants, each running every condition and task once).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from labkit.bench.dry_run import DryRunResult, dry_run
from labkit.channels import ASSISTANCE, BELIEF, JOYSTICK, PROMPT, ROBOT_STATE
from labkit.design.calibrate_original import LoggedTrial, input_bouts, logged_trials
from labkit.design.calibrate_participant import LOGGED_TOLERANCE_M, prompt_onsets
from labkit.protocol.model import Protocol, bundled_protocol, load_protocol
from labkit.record.importers.mullen2021 import LOGGED_ACTION_UNIT_MPS
from labkit.record.measures import interaction_time_s, teaching_efficiency
from labkit.sim.need_driven import STALL_FRACTION
from labkit.sim.participant import SimulatedParticipant
from labkit.sim.stops import (
    ANSWER_WINDOW_S,
    Stop,
    engaged,
    stop_episodes,
    stop_hazard,
    wrong_way_episodes,
)

__all__ = [
    "PROFILE",
    "RIGHT_BELIEF",
    "TeachingTape",
    "condition_profile",
    "logged_tape",
    "main",
    "simulated_tape",
    "trial_profile",
]

FloatArray = NDArray[np.float64]

#: A bout on its own initiative that starts with the belief in the true goal above this taught
#: a robot that was already right.
RIGHT_BELIEF = 0.5
#: The profile's entries, in the order reported.
PROFILE = (
    "interaction_time_s",
    "teaching_efficiency",
    "final_belief",
    "self_bouts",
    "prompted_bouts",
    "self_input_s",
    "prompted_input_s",
    "bout_s",
    "first_input_s",
    "magnitude",
    "gain_per_s",
    "right_share",
    "against_share",
    "stops",
    "stops_acted",
    "stop_hazard_hz",
    "wrong_ways",
    "wrong_ways_acted",
    "wrong_way_hazard_hz",
)


@dataclass(frozen=True)
class TeachingTape:
    """One trial's teaching, tick by tick (times from the trial's first tick, s).

    ``a_h`` and ``a_r`` are in m/s; ``belief`` is the belief in the true goal after each tick's
    update; ``prompts`` the delivered prompts' times; ``deadband`` the input deadband (m/s) and
    ``max_speed`` full deflection's speed (m/s). ``taught`` says which ticks taught the
    inference where it kept that record (labkit's ``/autonomy/belief`` ``updated``, as
    :mod:`labkit.record.measures` reads it); else it is ‖a_h‖ above the deadband. ``end_s``
    is the trial's end when recorded (the last tick lasts until then), else None (it lasts the
    median tick spacing). ``position`` (T, 3) m is the robot's, ``distance`` (T,) m its
    distance to the true goal, and ``tolerance`` (m) the task's (for the stops); ``way``
    (T, 3) m the way from the robot to the true goal (for the wrong-way episodes).
    """

    participant: str
    condition: str
    task: str
    t: FloatArray
    a_h: FloatArray
    a_r: FloatArray
    belief: FloatArray
    prompts: tuple[float, ...]
    deadband: float
    max_speed: float
    position: FloatArray
    distance: FloatArray
    tolerance: float
    taught: NDArray[np.bool_] | None = None
    end_s: float | None = None
    way: FloatArray | None = None

    @property
    def used(self) -> NDArray[np.bool_]:
        """The ticks whose input taught the inference."""
        if self.taught is not None:
            return self.taught
        used: NDArray[np.bool_] = np.linalg.norm(self.a_h, axis=1) > self.deadband
        return used

    def stops(self) -> list[Stop]:
        """The trial's stops (:func:`labkit.sim.stops.stop_episodes`), judged at
        :data:`~labkit.sim.need_driven.STALL_FRACTION` of full deflection's speed."""
        return stop_episodes(
            self.t,
            self.position,
            self.distance,
            self.used,
            tolerance=self.tolerance,
            stall_mps=STALL_FRACTION * self.max_speed,
            prompts=self.prompts,
        )

    def wrong_ways(self, wrong_way_deg: float) -> list[Stop]:
        """The trial's wrong-way episodes (:func:`labkit.sim.stops.wrong_way_episodes`) beyond
        ``wrong_way_deg``; none without ``way`` or a threshold (NaN)."""
        if self.way is None or math.isnan(wrong_way_deg):
            return []
        return wrong_way_episodes(
            self.t,
            self.position,
            self.way,
            self.used,
            stall_mps=STALL_FRACTION * self.max_speed,
            wrong_way_deg=wrong_way_deg,
            prompts=self.prompts,
        )


def logged_tape(trial: LoggedTrial, max_speed: float) -> TeachingTape:
    """A logged trial's tape (a_h converted from the authors' units to m/s)."""
    t = trial.t - trial.t[0]
    return TeachingTape(
        trial.user,
        trial.condition,
        trial.task,
        t,
        trial.a_h * LOGGED_ACTION_UNIT_MPS,
        trial.a_r,
        trial.belief[:, trial.true_goal],
        tuple(float(t[k]) for k in prompt_onsets(trial)),
        0.01 * LOGGED_ACTION_UNIT_MPS,
        max_speed,
        trial.position,
        np.linalg.norm(trial.goals[:, trial.true_goal] - trial.position, axis=1),
        LOGGED_TOLERANCE_M,
        way=trial.goals[:, trial.true_goal] - trial.position,
    )


def simulated_tape(
    result: DryRunResult, protocol: Protocol, participant: str, condition: str, task: str
) -> TeachingTape:
    """A dry run's tape (run with ``sample_every=1`` and ``topics=(JOYSTICK, ASSISTANCE)``)."""
    messages = result.messages
    start = messages[JOYSTICK][0][0]
    spec = protocol.task(task)
    true_goal = spec.true_goal_index
    translation = [i for i, c in enumerate(spec.state) if c in ("x", "y", "z")]
    states = np.array([p["state"] for _, p in messages[ROBOT_STATE]], dtype=float)
    times = [(ns - start) / 1e9 for ns, _ in messages[ROBOT_STATE]]
    goals = np.array([spec.goals_at(t, s)[true_goal] for t, s in zip(times, states, strict=True)])
    return TeachingTape(
        participant,
        condition,
        task,
        np.array([(ns - start) / 1e9 for ns, _ in messages[JOYSTICK]]),
        np.array([p["a_h"] for _, p in messages[JOYSTICK]], dtype=float),
        np.array([p["a_r"] for _, p in messages[ASSISTANCE]], dtype=float),
        np.array([p["belief"][true_goal] for _, p in messages[BELIEF]], dtype=float),
        tuple(
            (ns - start) / 1e9
            for ns, p in messages[PROMPT]
            if p["event"] == "decided" and p["delivered"]
        ),
        protocol.autonomy.input_deadband,
        protocol.autonomy.max_speed,
        states[:, translation],
        np.linalg.norm((goals - states)[:, translation], axis=1),
        spec.tolerance,
        np.array([bool(p["updated"]) for _, p in messages[BELIEF]]),
        result.duration_s,
        (goals - states)[:, translation],
    )


def trial_profile(tape: TeachingTape, wrong_way_deg: float = math.nan) -> dict[str, float]:
    """One trial's profile (the module docstring's entries; NaN where there is nothing; the
    wrong-way entries judged beyond ``wrong_way_deg``, NaN without it)."""
    used = tape.used
    interaction = interaction_time_s(tape.t, used, tape.end_s)
    final = float(tape.belief[-1])
    bouts = input_bouts(tape.t, used)
    prompted = [
        any(0.0 <= start - p <= ANSWER_WINDOW_S for p in tape.prompts) for start, _ in bouts
    ]
    own = [b for b, p in zip(bouts, prompted, strict=True) if not p]
    answers = [b for b, p in zip(bouts, prompted, strict=True) if p]
    rows = np.flatnonzero(used)
    gained = float(np.sum(tape.belief[rows[rows > 0]] - tape.belief[rows[rows > 0] - 1]))
    starts = [int(np.searchsorted(tape.t, s - 1e-9)) for s, _ in own]
    before = [float(tape.belief[max(k - 1, 0)]) for k in starts]
    dots = np.sum(tape.a_h[rows] * tape.a_r[rows], axis=1)
    stops = tape.stops()
    judged = tape.way is not None and not math.isnan(wrong_way_deg)
    wrong = tape.wrong_ways(wrong_way_deg)
    return {
        "interaction_time_s": interaction,
        "teaching_efficiency": teaching_efficiency(final, interaction),
        "final_belief": final,
        "self_bouts": float(len(own)),
        "prompted_bouts": float(len(answers)),
        "self_input_s": float(sum(d for _, d in own)),
        "prompted_input_s": float(sum(d for _, d in answers)),
        "bout_s": float(np.mean([d for _, d in bouts])) if bouts else math.nan,
        "first_input_s": bouts[0][0] if bouts else math.nan,
        "magnitude": (
            float(np.mean(np.linalg.norm(tape.a_h[rows], axis=1))) / tape.max_speed
            if rows.size
            else math.nan
        ),
        "gain_per_s": gained / interaction if interaction > 0 else math.nan,
        "right_share": float(np.mean([b > RIGHT_BELIEF for b in before])) if own else math.nan,
        "against_share": float(np.mean(dots < 0)) if rows.size else math.nan,
        "stops": float(len(stops)),
        "stops_acted": float(sum(s.acted for s in stops)),
        "wrong_ways": float(len(wrong)) if judged else math.nan,
        "wrong_ways_acted": float(sum(s.acted for s in wrong)) if judged else math.nan,
    }


def condition_profile(
    tapes: Iterable[TeachingTape], wrong_way_deg: float = math.nan
) -> dict[str, dict[str, float]]:
    """Per condition, each entry's mean over participants of their trials' mean (NaNs left
    out), in the order the conditions first appear; wrong-way episodes judged beyond
    ``wrong_way_deg`` (NaN: not judged)."""
    per: dict[str, dict[str, dict[str, list[float]]]] = {}
    stops: dict[str, list[Stop]] = {}
    wrong: dict[str, list[Stop]] = {}
    for tape in tapes:
        profile = trial_profile(tape, wrong_way_deg)
        stops.setdefault(tape.condition, []).extend(engaged(tape.stops(), tape.t, tape.used))
        wrong.setdefault(tape.condition, []).extend(
            engaged(tape.wrong_ways(wrong_way_deg), tape.t, tape.used)
        )
        by_user = per.setdefault(tape.condition, {})
        for name, value in profile.items():
            by_user.setdefault(name, {}).setdefault(tape.participant, []).append(value)
    out: dict[str, dict[str, float]] = {}
    for condition, entries in per.items():
        out[condition] = {}
        for name in PROFILE:
            if name in ("stop_hazard_hz", "wrong_way_hazard_hz"):
                episodes = stops if name == "stop_hazard_hz" else wrong
                out[condition][name] = stop_hazard(episodes[condition])
                continue
            means = [
                float(np.nanmean(v)) for v in entries[name].values() if not np.all(np.isnan(v))
            ]
            out[condition][name] = float(np.mean(means)) if means else math.nan
    return out


def simulated_tapes(
    protocol: Protocol, participants: int, seed: int
) -> Iterable[tuple[TeachingTape, SimulatedParticipant]]:
    """Every condition and task of ``participants`` simulated participants, as tapes (with the
    participant, whose ``bouts`` then hold the trial's bouts and their reasons)."""
    for index in range(participants):
        sim = SimulatedParticipant.from_protocol(protocol, index, seed)
        for c, condition in enumerate(protocol.conditions):
            for k, task in enumerate(protocol.tasks):
                result = dry_run(
                    protocol,
                    task,
                    condition,
                    sim,
                    sample_every=1,
                    seed=1000 * index + 10 * c + k,
                    topics=(JOYSTICK, ASSISTANCE),
                )
                yield simulated_tape(result, protocol, f"s{index}", condition.id, task.id), sim


def format_table(columns: dict[str, dict[str, dict[str, float]]]) -> str:
    """Rows: the profile's entries; columns: each side's value per condition."""
    conditions = list(next(iter(columns.values())))
    head = ["entry".ljust(20)] + [f"{side}: " + " / ".join(conditions) for side in columns]
    lines = [" | ".join(head)]
    for name in PROFILE:
        cells = [name.ljust(20)]
        for side in columns.values():
            cells.append(" / ".join(f"{side[c][name]:.3g}" for c in conditions))
        lines.append(" | ".join(cells))
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Print the logged and the simulated profile side by side."""
    parser = argparse.ArgumentParser(prog="python -m labkit.bench.teaching_profile")
    parser.add_argument("users", type=Path, help="the original study's users/ folder")
    parser.add_argument("-n", type=int, default=4, help="simulated participants (default 4)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--protocol", default="mullen2021-original")
    args = parser.parse_args(argv)
    if not args.users.is_dir():
        print(f"error: {args.users} is not a folder; pass the dataset's users/ folder")
        return 2
    protocol = load_protocol(bundled_protocol(args.protocol))
    speed = protocol.autonomy.max_speed
    threshold = protocol.simulated_participant.get("wrong_way_deg")
    deg = threshold.mean if threshold is not None else math.nan
    logged = condition_profile((logged_tape(t, speed) for t in logged_trials(args.users)), deg)
    reasons: dict[str, dict[str, int]] = {}
    tapes = []
    for tape, sim in simulated_tapes(protocol, args.n, args.seed):
        tapes.append(tape)
        count = reasons.setdefault(tape.condition, {})
        for bout in getattr(sim, "bouts", []):
            count[bout.reason] = count.get(bout.reason, 0) + 1
    simulated = condition_profile(tapes, deg)
    print(format_table({"logged": logged, "simulated": simulated}))
    trials = len(protocol.tasks) * args.n
    print("simulated bouts a trial by their reason:")
    for condition, count in reasons.items():
        print(f"  {condition}: " + ", ".join(f"{r} {n / trials:.2f}" for r, n in count.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())

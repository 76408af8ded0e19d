"""The teaching profile (labkit.bench.teaching_profile): one measure of how a trial was taught,
for logged and simulated trials alike."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from labkit.bench.dry_run import dry_run
from labkit.bench.teaching_profile import (
    TeachingTape,
    condition_profile,
    simulated_tape,
    trial_profile,
)
from labkit.channels import ASSISTANCE, JOYSTICK
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import SimulatedParticipant

V = 0.05  # full deflection, m/s


def _tape(condition: str = "haptic", participant: str = "p1") -> TeachingTape:
    """20 ticks of 0.1 s: a bout on rows 3-5 (own initiative), a prompt at 1.0 s answered by
    a bout on rows 12-15 pushing against the robot's command on its last two rows."""
    n = 20
    t = 0.1 * np.arange(n)
    a_h = np.zeros((n, 3))
    a_h[3:6, 0] = V
    a_h[12:16, 0] = V
    a_r = np.tile([0.02, 0.0, 0.0], (n, 1))
    a_r[14:16, 0] = -0.02
    belief = np.full(n, 0.3)
    belief[3:] = 0.6  # row 3's input raised it from 0.3 to 0.6: before its bout it was 0.3
    belief[12:] = 0.8  # the answer's first row: +0.2
    position = np.zeros((n, 3))
    position[:, 0] = 0.02 * t  # the robot moves on at 0.02 m/s: no stop
    distance = 1.0 - position[:, 0]
    return TeachingTape(
        participant,
        condition,
        "sorting",
        t,
        a_h,
        a_r,
        belief,
        (1.0,),
        1e-4,
        V,
        position,
        distance,
        0.03,
    )


def test_a_hand_built_trial_gives_its_bouts_gain_and_pushes_against() -> None:
    p = trial_profile(_tape())
    assert p["interaction_time_s"] == pytest.approx(0.7)  # 7 ticks of 0.1 s
    assert p["self_bouts"] == 1 and p["prompted_bouts"] == 1  # 1.2 s is 0.2 s after the prompt
    assert p["self_input_s"] == pytest.approx(0.3) and p["prompted_input_s"] == pytest.approx(0.4)
    assert p["first_input_s"] == pytest.approx(0.3) and p["bout_s"] == pytest.approx(0.35)
    assert p["final_belief"] == 0.8
    assert p["teaching_efficiency"] == pytest.approx(0.8 / 0.7)
    assert p["gain_per_s"] == pytest.approx((0.3 + 0.2) / 0.7)  # belief gained on input rows
    assert p["right_share"] == 0.0  # the one own bout began at 0.3, below 0.5
    assert p["against_share"] == pytest.approx(2 / 7)
    assert p["magnitude"] == pytest.approx(1.0)
    # Per condition: the mean over participants of their trials' means.
    other = _tape(participant="p2")
    other.belief[-1] = 0.4
    table = condition_profile([_tape(), other])
    assert table["haptic"]["final_belief"] == pytest.approx(0.6)


def test_a_dry_run_gives_the_same_tape_its_recorder_kept() -> None:
    protocol = load_protocol(bundled_protocol("mullen2021-original"))
    task, condition = protocol.task("sorting"), protocol.condition("haptic")
    sim = SimulatedParticipant.from_protocol(protocol, 0, 5)
    run = dry_run(protocol, task, condition, sim, sample_every=1, topics=(JOYSTICK, ASSISTANCE))
    tape = simulated_tape(run, protocol, "s0", "haptic", "sorting")
    assert run.trial is not None
    assert len(tape.t) == run.trial.ticks
    assert tape.belief[-1] == pytest.approx(run.final_belief[task.true_goal_index])
    p = trial_profile(tape)
    # The profile's interaction time is the trial loop's (one definition, measures').
    assert p["interaction_time_s"] == pytest.approx(run.interaction_time_s, abs=1e-9)
    assert p["prompted_bouts"] + p["self_bouts"] == pytest.approx(len(sim.bouts), abs=1)
    assert len(tape.prompts) == run.trial.metrics["prompt_count"] > 0  # delivered, as counted


def test_the_profile_counts_a_stop_and_its_hazard_as_labkit_sim_stops_defines_them() -> None:
    # The robot stands at row 4's place (0.4 s) on, hands off, until input on rows 30-39 (3.0 s):
    # one stop from 0.9 s (the 0.5 s window still), acted on after 2.1 s.
    n = 40
    t = 0.1 * np.arange(n)
    a_h = np.zeros((n, 3))
    a_h[0, 0] = V  # a first input before the stop: an engaged person's stop
    a_h[30:, 0] = V
    position = np.zeros((n, 3))
    position[:5, 0] = 0.02 * t[:5]
    position[5:, 0] = position[4, 0]
    distance = 1.0 - position[:, 0]
    zeros, belief = np.zeros((n, 3)), np.full(n, 0.3)
    tape = TeachingTape(
        "p1", "gui", "sorting", t, a_h, zeros, belief, (), 1e-4, V, position, distance, 0.03
    )
    p = trial_profile(tape)
    assert p["stops"] == 1 and p["stops_acted"] == 1
    assert condition_profile([tape])["gui"]["stop_hazard_hz"] == pytest.approx(1 / 2.1)
    # A prompt felt during the stop ends it there; the input then answers it.
    prompted = dataclasses.replace(tape, prompts=(2.0,))
    assert trial_profile(prompted)["stops_acted"] == 0
    assert condition_profile([prompted])["gui"]["stop_hazard_hz"] == 0.0
    # Without the first input the stop is before the person engaged: no time at risk.
    unengaged = dataclasses.replace(tape, a_h=np.where(t[:, None] < 0.1, 0.0, a_h))
    assert trial_profile(unengaged)["stops"] == 1
    assert math.isnan(condition_profile([unengaged])["gui"]["stop_hazard_hz"])

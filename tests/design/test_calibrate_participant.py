"""The need-driven participant's estimates from the logs, against a hand computation."""

from __future__ import annotations

import importlib.util
import itertools
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from labkit.design.calibrate_original import logged_trials
from labkit.design.calibrate_participant import (
    ANSWER_WINDOW_S,
    CHECKS,
    participant_estimates,
    prompt_onsets,
    reliance,
    truncated_rms,
    truncated_sigma,
    write_protocol_section,
)
from labkit.protocol.model import load_protocol
from labkit.sim.stops import Stop, stop_episodes, stop_hazard, wrong_way_episodes

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"


def _require_data() -> None:
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    assert spec is not None and spec.loader is not None
    root = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(root)
    root.require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")


def _hand(trial) -> tuple[list[tuple[float, float]], list[float], list[float]]:
    """Bouts (start, length), prompt-answer latencies and prompt onsets of one trial, by a
    plain loop."""
    rows = [k for k in range(len(trial.t)) if math.hypot(*trial.a_h[k]) > 0.01]
    bouts: list[list[float]] = []
    for k in rows:
        t = float(trial.t[k])
        if bouts and t - bouts[-1][1] <= 0.3:
            bouts[-1][1] = t
        else:
            bouts.append([t, t])
    latencies, onsets = [], []
    for k in range(len(trial.t)):
        rising = [
            bool(f) and (k == 0 or not bool(trial.flags[k - 1][i]))
            for i, f in enumerate(trial.flags[k])
        ]
        if any(rising):
            onsets.append(float(trial.t[k]))
            later = [j for j in rows if j >= k]
            if later:
                latencies.append(float(trial.t[later[0]] - trial.t[k]))
    return [(a, b - a + 0.1) for a, b in bouts], latencies, onsets


def test_bout_gap_and_prompt_estimates_equal_a_hand_computation_on_two_participants() -> None:
    _require_data()
    users = ["user1", "user2"]
    trials = list(logged_trials(USERS, participants=users, tasks=["sorting", "forgetting"]))
    estimates = {e.name: e for e in participant_estimates(trials)}
    lengths: dict[str, list[float]] = {u: [] for u in users}
    gaps: dict[str, list[float]] = {u: [] for u in users}
    answers: dict[str, list[float]] = {u: [] for u in users}
    # each prompt's answer window: to 8 s after it or the next prompt; its first bout opens it
    first_answers: dict[str, list[float]] = {u: [] for u in users}
    answered = {u: [0, 0] for u in users}  # prompts answered, bouts in their windows
    follow_gaps: dict[str, list[float]] = {u: [] for u in users}  # inside an answer window
    logs: dict[str, list[float]] = {u: [] for u in users}
    for trial in trials:
        bouts, latencies, onsets = _hand(trial)
        opening = set()
        for i, p in enumerate(onsets):
            end = min([p + ANSWER_WINDOW_S, *onsets[i + 1 : i + 2]])
            inside = [k for k, (s, _) in enumerate(bouts) if p <= s < end]
            if inside:
                opening.add(inside[0])
                first_answers[trial.user].append(bouts[inside[0]][1])
                answered[trial.user][0] += 1
                answered[trial.user][1] += len(inside)
            for i, j in itertools.pairwise(inside):
                follow_gaps[trial.user].append(bouts[j][0] - (bouts[i][0] + bouts[i][1]))
        lengths[trial.user] += [b[1] for k, b in enumerate(bouts) if k not in opening]
        logs[trial.user] += [math.log(length) for _, length in bouts]
        gaps[trial.user] += [b[0] - (a[0] + a[1]) for a, b in itertools.pairwise(bouts)]
        answers[trial.user] += latencies
    assert all(first_answers[u] for u in users)  # both answered prompts in these tasks
    for name, per in (("bout_s", lengths), ("gap_s", gaps), ("prompt_latency_s", answers)):
        medians = [float(np.median(per[u])) for u in users]
        assert estimates[name].participants == 2
        assert estimates[name].mean == pytest.approx(float(np.mean(medians)), abs=1e-9), name
        assert estimates[name].sd == pytest.approx(float(np.std(medians, ddof=1)), abs=1e-9), name
    # the answers: the lognormal's median whose mean is the participant's mean first answer
    within = [x - float(np.mean(logs[u])) for u in users for x in logs[u]]
    sigma = float(np.std(within, ddof=1))
    assert estimates["bout_log_sd"].mean == pytest.approx(sigma, abs=1e-9)
    medians = [float(np.mean(first_answers[u])) * math.exp(-0.5 * sigma**2) for u in users]
    assert estimates["answer_bout_s"].mean == pytest.approx(float(np.mean(medians)), abs=1e-9)
    repeats = [1.0 - answered[u][0] / answered[u][1] for u in users]
    assert estimates["answer_repeat"].mean == pytest.approx(float(np.mean(repeats)), abs=1e-9)
    assert estimates["answer_repeat"].participants == 2
    gap_medians = [float(np.median(follow_gaps[u])) for u in users if follow_gaps[u]]
    assert gap_medians and estimates["answer_gap_s"].participants == len(gap_medians)
    assert estimates["answer_gap_s"].mean == pytest.approx(float(np.mean(gap_medians)), abs=1e-9)
    # each participant's longest bout (a check: the largest is the model's LONGEST_BOUT_S)
    longest = [max(math.exp(x) for x in logs[u]) for u in users]
    assert "longest_bout_s" in CHECKS
    assert estimates["longest_bout_s"].mean == pytest.approx(float(np.mean(longest)), abs=1e-9)
    assert estimates["longest_bout_s"].high == pytest.approx(max(longest), abs=1e-9)


def test_the_wristband_reliance_equals_a_hand_computation_on_two_participants() -> None:
    _require_data()
    users = ["user4", "user7"]
    trials = list(logged_trials(USERS, participants=users, tasks=["sorting", "avoiding"]))
    estimates = {e.name: e for e in participant_estimates(trials)}
    own: dict[tuple[str, bool], list[int]] = {}
    for trial in trials:
        bouts, _, _ = _hand(trial)
        onsets = [
            float(trial.t[k])
            for k in range(len(trial.t))
            if any(bool(f) and (k == 0 or not bool(trial.flags[k - 1][i]))
                   for i, f in enumerate(trial.flags[k]))
        ]  # fmt: skip
        prompted = [any(0 <= s - p <= ANSWER_WINDOW_S for p in onsets) for s, _ in bouts]
        wristband = trial.condition in ("haptic", "ar_haptic")
        own.setdefault((trial.user, wristband), []).append(prompted.count(False))
    relied = [
        max(0.0, min(1.0, 1.0 - np.mean(own[u, True]) / np.mean(own[u, False]))) for u in users
    ]
    assert estimates["wristband_reliance"].mean == pytest.approx(np.mean(relied), abs=1e-9)
    assert 0.5 < estimates["wristband_reliance"].mean < 1.0  # they waited for the wristband
    assert reliance(1.0, 4.0) == 0.75 and reliance(0.0, 0.0) == 0.0


def test_the_direction_sigma_inverts_the_truncated_rms() -> None:
    for sigma in (0.2, 0.6, 1.2):
        assert truncated_sigma(truncated_rms(sigma)) == pytest.approx(sigma, rel=1e-4)
    assert truncated_rms(0.1) == pytest.approx(0.1, rel=1e-3)  # far from 90°: untruncated
    assert truncated_sigma(0.95) == 3.0  # beyond the uniform's RMS: the cap


def test_the_estimates_written_into_a_protocol_load_back_with_a_comment_each(
    tmp_path: Path,
) -> None:
    _require_data()
    trials = list(logged_trials(USERS, participants=["user3"], tasks=["sorting", "avoiding"]))
    estimates = participant_estimates(trials)
    path = tmp_path / "original.yaml"
    shutil.copy(REPO / "protocols" / "mullen2021-original.yaml", path)
    write_protocol_section(path, estimates)
    write_protocol_section(path, estimates)  # twice: the entries are replaced, not repeated
    text = path.read_text()
    spread = load_protocol(path).simulated_participant
    before = load_protocol(REPO / "protocols" / "mullen2021-original.yaml").simulated_participant
    unmeasured = [e for e in estimates if math.isnan(e.mean) and e.name not in CHECKS]
    # user3's Sorting and Avoiding give every parameter (not the wristband's wrong-way check:
    # no time at risk); an estimate without it (NaN) is not written, the entry staying.
    assert all(spread[e.name] == before[e.name] for e in unmeasured)
    # The checks (the wristband's wrong-way hazard) are not parameters: never written.
    assert all(f"\n  {name}: " not in text for name in CHECKS)
    # An entry it does not write keeps its own comment, however many lines (the GUI alert's)
    original = (REPO / "protocols" / "mullen2021-original.yaml").read_text()
    lines = original.splitlines()
    alert = next(k for k, line in enumerate(lines) if line.startswith("  gui_alert_latency_s:"))
    start = alert
    while lines[start - 1].startswith("  #"):
        start -= 1
    assert "\n".join(lines[start : alert + 1]) in text
    written = [e for e in estimates if not math.isnan(e.mean) and e.name not in CHECKS]
    assert len(written) == len(estimates) - len(CHECKS) - len(unmeasured)
    for e in written:
        assert text.count(f"\n  {e.name}: ") == 1
        assert f" {e.name} ({e.unit}), {e.how}" in text
        assert spread[e.name].mean == pytest.approx(min(max(e.mean, e.low), e.high), rel=1e-3)
        assert spread[e.name].min == pytest.approx(e.low, rel=1e-3)
        assert spread[e.name].max == pytest.approx(e.high, rel=1e-3)


def test_the_stop_estimates_split_by_the_wristband_and_take_each_ones_longest_stop() -> None:
    _require_data()
    users = ["user2", "user9"]
    trials = list(logged_trials(USERS, participants=users, tasks=["sorting", "avoiding"]))
    estimates = {e.name: e for e in participant_estimates(trials)}
    stops: dict[tuple[str, bool], list[Stop]] = {}
    for trial in trials:
        t = trial.t - trial.t[0]
        used = np.linalg.norm(trial.a_h, axis=1) > 0.01
        distance = np.linalg.norm(trial.goals[:, trial.true_goal] - trial.position, axis=1)
        onsets = [float(t[k]) for k in prompt_onsets(trial)]
        episodes = stop_episodes(
            t, trial.position, distance, used, tolerance=0.03, stall_mps=0.0025, prompts=onsets
        )
        first = t[np.flatnonzero(used)[0]] if used.any() else np.inf  # engaged: after it
        stops.setdefault((trial.user, trial.condition in ("haptic", "ar_haptic")), []).extend(
            s for s in episodes if s.start_s > first
        )
    for name, wristband in (("stall_hazard_hz", False), ("stall_hazard_wristband_hz", True)):
        hazards = [stop_hazard(stops[u, wristband]) for u in users]
        assert estimates[name].mean == pytest.approx(np.mean(hazards), abs=1e-12), name
        assert estimates[name].participants == 2
    longest = [max(s.wait_s for w in (False, True) for s in stops[u, w]) for u in users]
    assert estimates["stall_patience_s"].mean == pytest.approx(np.mean(longest), abs=1e-12)


def test_the_wrong_way_hazards_are_the_participants_own_episodes_acted_on_over_their_time() -> None:
    # One participant: the population's values are user2's own, so the hazards can be
    # recomputed from user2's episodes at user2's wrong_way_deg.
    _require_data()
    trials = list(logged_trials(USERS, participants=["user2"]))
    estimates = {e.name: e for e in participant_estimates(trials)}
    deg = estimates["wrong_way_deg"].mean
    episodes: dict[bool, list[Stop]] = {False: [], True: []}
    for trial in trials:
        t = trial.t - trial.t[0]
        used = np.linalg.norm(trial.a_h, axis=1) > 0.01
        way = trial.goals[:, trial.true_goal] - trial.position
        onsets = [float(t[k]) for k in prompt_onsets(trial)]
        found = wrong_way_episodes(
            t, trial.position, way, used, stall_mps=0.0025, wrong_way_deg=deg, prompts=onsets
        )
        first = t[np.flatnonzero(used)[0]] if used.any() else np.inf  # engaged: after it
        episodes[trial.condition in ("haptic", "ar_haptic")].extend(
            e for e in found if e.start_s > first
        )
    for name, wristband in (
        ("wrong_way_hazard_hz", False),
        ("wrong_way_hazard_wristband_hz", True),
    ):
        own = episodes[wristband]
        assert len(own) > 10 and 0 < sum(e.acted for e in own) < len(own)  # some, not all
        assert estimates[name].mean == pytest.approx(stop_hazard(own), abs=1e-12), name


def test_the_ar_belief_threshold_is_the_change_point_of_a_hand_computation() -> None:
    # The cut of the shown belief in the true goal that best splits the AR rows left alone
    # (from the participant's own first-input latency on) into two bout-start rates.
    _require_data()
    users = ["user3", "user4"]
    trials = list(logged_trials(USERS, participants=users, tasks=["sorting", "forgetting"]))
    estimate = {e.name: e for e in participant_estimates(trials)}["ar_belief_threshold"]
    cuts = [0.05 + 0.025 * i for i in range(37)]
    expected = []
    for user in users:
        mine = [t for t in trials if t.user == user]
        firsts = []
        for trial in mine:
            bouts, _, onsets = _hand(trial)
            if bouts and not any(0 <= bouts[0][0] - p <= ANSWER_WINDOW_S for p in onsets):
                firsts.append(bouts[0][0] - float(trial.t[0]))
        gate = float(np.median(firsts))
        rows = []  # (belief shown, a bout starts on the row, the row's length)
        for trial in (t for t in mine if t.condition == "ar"):
            starts = {round(s, 6) for s, _ in _hand(trial)[0]}
            for k in range(1, len(trial.t)):
                quiet = math.hypot(*trial.a_h[k - 1]) <= 0.01
                if quiet and trial.t[k] - trial.t[0] >= gate:
                    start = round(float(trial.t[k]), 6) in starts
                    rows.append(
                        (trial.belief[k - 1][trial.true_goal], start, trial.t[k] - trial.t[k - 1])
                    )

        def loglik(cut: float, rows=rows) -> float:
            total = 0.0
            for below in (True, False):
                part = [r for r in rows if (r[0] < cut) == below]
                n, time = sum(r[1] for r in part), sum(r[2] for r in part)
                total += n * math.log(n / time) - n if n else 0.0
            return total

        best = max(cuts, key=loglik)
        rate = [
            sum(r[1] for r in rows if (r[0] < best) == below)
            / sum(r[2] for r in rows if (r[0] < best) == below)
            for below in (True, False)
        ]
        assert rate[0] > 3 * rate[1]  # they taught far more often below it
        expected.append(best)
    assert estimate.participants == 2
    assert estimate.mean == pytest.approx(float(np.mean(expected)), abs=1e-9)


def test_the_low_bar_hazard_is_a_hand_computation_of_the_gui_starts_under_a_low_bar() -> None:
    # GUI trials, rows without input where the GUI (the row before's update) shows the true
    # goal's belief below the participant's own low_belief_threshold and no alert (the logged
    # cost over the task's sigma): runs of them, after the trial's first input, ended acted on
    # at a row with input, else censored; starts over the time at risk, per participant.
    _require_data()
    users = ["user3", "user4"]
    trials = list(logged_trials(USERS, participants=users, tasks=["placing", "avoiding"]))
    estimate = {e.name: e for e in participant_estimates(trials)}["low_bar_hazard_hz"]
    original = load_protocol(REPO / "protocols" / "mullen2021-original.yaml")
    sigma = {"placing": 0.04, "avoiding": 0.0161}
    assert all(original.task(task).sigma == value for task, value in sigma.items())
    hazards = []
    for user in users:
        mine = [t for t in trials if t.user == user]
        starts = []  # the true goal's belief at a bout's start on its own initiative, GUI/AR
        for trial in (t for t in mine if t.condition in ("gui", "ar")):
            bouts, _, onsets = _hand(trial)
            for start, _ in bouts:
                if not any(0 <= start - p <= ANSWER_WINDOW_S for p in onsets):
                    row = next(k for k in range(len(trial.t)) if trial.t[k] >= start - 1e-9)
                    starts.append(trial.belief[row][trial.true_goal])
        threshold = float(np.median(starts))
        acted, at_risk = 0, 0.0
        for trial in (t for t in mine if t.condition == "gui"):
            assert not trial.flags.any()  # no prompt is felt in GUI
            n = len(trial.t)
            used = [math.hypot(*trial.a_h[k]) > 0.01 for k in range(n)]
            first = next(trial.t[k] for k in range(n) if used[k])
            low = [
                not used[k]
                and trial.belief[max(k - 1, 0)][trial.true_goal] < threshold
                and not trial.cost[max(k - 1, 0)] > sigma[trial.task]
                for k in range(n)
            ]
            k = 0
            while k < n:
                if not low[k]:
                    k += 1
                    continue
                a = k
                while k < n and low[k]:
                    k += 1
                if trial.t[a] > first:
                    at_risk += trial.t[min(k, n - 1)] - trial.t[a]
                    acted += k < n and used[k]
        assert 0 < acted < at_risk  # some starts, at under one a second
        hazards.append(acted / at_risk)
    assert estimate.participants == 2 and estimate.unit == "1/s"
    assert estimate.mean == pytest.approx(float(np.mean(hazards)), abs=1e-12)
    assert estimate.sd == pytest.approx(float(np.std(hazards, ddof=1)), abs=1e-12)

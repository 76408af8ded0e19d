"""Per-trial measures from tidy tick tables: hand-computed cases and rate independence."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.errors import AnalysisInputError
from labkit.protocol.model import _DISTRACTOR_MEASURES
from labkit.record.measures import DISTRACTOR_MEASURES, MEASURES, TRIAL_COLUMNS, trial_metrics


def _trials(**extra) -> pd.DataFrame:
    base = {
        "trial": [1, 2],
        "participant": ["P01", "P01"],
        "condition": ["gui", "gui"],
        "task": ["placing", "placing"],
        "practice": [False, True],
        "true_goal_index": [0, 0],
    }
    base.update(extra)
    return pd.DataFrame(base)


def _ticks(trial: int, t_s, a_h, belief0, critical=None) -> pd.DataFrame:
    n = len(t_s)
    belief0 = np.asarray(belief0, dtype=float)
    return pd.DataFrame(
        {
            "trial": trial,
            "t_s": t_s,
            "a_h_norm": a_h,
            "critical": critical if critical is not None else [False] * n,
            "belief_0": belief0,
            "belief_1": 1 - belief0,
            "belief_2": np.nan,
        }
    )


def _values(long: pd.DataFrame, trial: int = 1) -> pd.Series:
    return long[long.trial == trial].set_index("measure")["value"]


def test_measures_by_hand_and_practice_excluded() -> None:
    ticks = pd.concat(
        [
            _ticks(
                1,
                [0.0, 0.1, 0.2, 0.5, 0.6],
                [0, 0.5, 0.5, 0, 0.2],
                [0.5, 0.6, 0.7, 0.7, 1.0],
                critical=[False, True, True, False, False],
            ),
            _ticks(2, [0.0, 0.1], [1, 1], [0.5, 0.5]),
        ]
    )
    # Three decisions, two delivered: a prompt is what reaches the participant.
    prompts = pd.DataFrame(
        {"trial": [1, 1, 1], "t_s": [0.1, 0.2, 0.5], "delivered": [False, True, True]}
    )
    long = trial_metrics(_trials(end_s=[0.8, 0.2]), ticks, input_deadband=0.01, prompts=prompts)
    assert list(long.columns) == list(TRIAL_COLUMNS)
    assert set(long.trial) == {1}  # the practice trial is dropped
    v = _values(long)
    # durations 0.1, 0.1, 0.3, 0.1, 0.2 (last tick until end_s = 0.8)
    assert v["interaction_time_s"] == pytest.approx(0.1 + 0.3 + 0.2)
    assert v["trial_time_s"] == pytest.approx(0.8)
    assert v["final_belief_true_goal"] == pytest.approx(1.0)
    assert v["teaching_efficiency"] == pytest.approx(1.0 / 0.6)
    assert v["critical_time_s"] == pytest.approx(0.1 + 0.3)
    assert v["prompt_count"] == 2
    assert v["time_to_first_prompt_s"] == pytest.approx(0.2)
    entropy = [1.0, 0.970951, 0.881291, 0.881291, 0.0]  # H(b) in bits, NaN goal ignored
    assert v["mean_belief_entropy_bits"] == pytest.approx(
        np.average(entropy, weights=[0.1, 0.1, 0.3, 0.1, 0.2]), abs=1e-6
    )
    assert np.isnan(v["distractor_play_fraction"])
    assert "interaction_time_nominal_s" not in v.index


def test_zero_interaction_gives_nan_efficiency_and_no_prompt_gives_nan_latency() -> None:
    ticks = _ticks(1, [0.0, 0.1, 0.2], [0.0, 0.01, 0.005], [0.5, 0.5, 0.5])
    v = _values(
        trial_metrics(
            _trials(),
            pd.concat([ticks, _ticks(2, [0.0], [0], [1])]),
            input_deadband=0.01,
            nominal_period_s=0.1,
        )
    )
    assert v["interaction_time_s"] == 0  # 0.01 is not above the deadband
    assert np.isnan(v["teaching_efficiency"]) and np.isnan(v["teaching_efficiency_nominal"])
    assert v["prompt_count"] == 0 and np.isnan(v["time_to_first_prompt_s"])


def test_the_recorded_score_is_the_distractor_measure_and_missing_ticks_are_an_error() -> None:
    ticks = pd.concat([_ticks(1, [0.0, 1.0], [0, 0], [1, 1]), _ticks(2, [0.0], [0], [1])])
    v = _values(trial_metrics(_trials(distractor_score=[0.55, 1.0]), ticks, input_deadband=0))
    assert v["distractor_play_fraction"] == 0.55 and "distractor_points_per_s" not in v
    # the original game's score (an import's) is a measure of its own, with its own unit
    v = _values(
        trial_metrics(
            _trials(distractor_score=[5.5, 1.0]),
            ticks,
            input_deadband=0,
            distractor_measure="distractor_points_per_s",
        )
    )
    assert v["distractor_points_per_s"] == 5.5 and "distractor_play_fraction" not in v
    assert MEASURES["distractor_points_per_s"].unit == "points/s"
    assert MEASURES["distractor_play_fraction"].unit == "fraction of play time"
    assert "distractor_score" not in MEASURES  # one name, one unit
    with pytest.raises(AnalysisInputError, match="no ticks"):
        trial_metrics(_trials(), ticks[ticks.trial == 2], input_deadband=0)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(0.001, 0.2), min_size=2, max_size=40), st.integers(1, 10))
def test_interaction_time_does_not_depend_on_the_tick_rate(durations, split) -> None:
    # the same continuous input sampled with every tick split into `split` sub-ticks
    starts = np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    end = float(np.sum(durations))
    active = (np.arange(len(durations)) % 3 != 0).astype(float)
    coarse = _ticks(1, starts, active, np.full(len(starts), 0.5))
    fine_t = np.concatenate(
        [s + np.arange(split) * d / split for s, d in zip(starts, durations, strict=True)]
    )
    fine = _ticks(1, fine_t, np.repeat(active, split), np.full(len(fine_t), 0.5))
    trials = _trials(end_s=[end, 0.0]).iloc[:1]
    a = _values(trial_metrics(trials, coarse, input_deadband=0.5))
    b = _values(trial_metrics(trials, fine, input_deadband=0.5))
    assert a["interaction_time_s"] == pytest.approx(b["interaction_time_s"], abs=1e-9)
    assert a["interaction_time_s"] == pytest.approx(float(np.dot(durations, active)), abs=1e-9)


def test_the_protocol_names_the_same_distractor_measures_as_the_registry() -> None:
    # the protocol package keeps its own copy (it sits below labkit.record)
    assert _DISTRACTOR_MEASURES == DISTRACTOR_MEASURES
    assert set(DISTRACTOR_MEASURES) <= set(MEASURES)

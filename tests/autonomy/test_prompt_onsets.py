"""When the original robot prompted, replayed: the logged rows through labkit's autonomy.

The original study's code (``teleop_task1-3.py``) prompted when its cost, the distance to go
lost by following the assistance for one step, exceeded a threshold per task, chose the prompt
with a distance-to-go response model and gave each prompt once (its trigger flag).
``protocols/mullen2021-original.yaml`` states that rule (``criticality: distance``, the tasks'
and the rotation prompt's thresholds, ``prompt_once``). Here the logged rows of the wristband
trials of user1-user3 (30 trials) go through :class:`labkit.autonomy.SharedAutonomy` as a trial
builds it (:mod:`labkit.design.prompt_onsets`), with the logged state, goals and belief.

Measured over all 100 wristband trials (``python -m labkit.design.prompt_onsets``): task 3's
60 first and 20 second prompts at the logged row (within 0.1 s); Avoiding's 20 0.5-0.6 s
early; Placing's rotation prompt 0.6-0.9 s early (19 of 19, one more where the log has none)
and its depth prompt 0-3.9 s late (18 of 18). Placing's up-down prompt comes 9.8-27.9 s late
(labkit's 6-D Placing state is not the original's pose), which is reported, not asserted.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.design.prompt_onsets import ReplayedTrial, replayed_trials
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.importers.mullen2021 import load_pickle

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"
PROTOCOL = load_protocol(bundled_protocol("mullen2021-original"))
WRISTBAND = ("haptic", "ar_haptic")
#: labkit's onset minus the logged one (s), per (task, prompt): a little wider than measured.
WINDOW = {
    ("sorting", "up_down"): (-0.15, 0.15),
    ("sorting_certain", "up_down"): (-0.15, 0.15),
    ("forgetting", "up_down"): (-0.15, 0.15),
    ("forgetting", "left_right"): (-0.15, 0.15),
    ("avoiding", "left_right"): (-1.0, 0.0),
    ("placing", "circular"): (-1.2, 0.0),
    ("placing", "left_right"): (-0.15, 4.5),
}


@pytest.fixture(scope="module")
def replayed(external_part: Callable[[bool, str], None]) -> list[ReplayedTrial]:
    external_part(USERS.is_dir(), f"the original study's data is not at {USERS}")
    return list(
        replayed_trials(
            USERS, PROTOCOL, participants=["user1", "user2", "user3"], conditions=WRISTBAND
        )
    )


def test_every_logged_prompt_onset_is_reproduced_within_its_window(
    replayed: list[ReplayedTrial],
) -> None:
    assert len(replayed) == 30
    checked = 0
    for trial in replayed:
        for prompt, logged in trial.logged.items():
            window = WINDOW.get((trial.task, prompt))
            if window is None:  # Placing's up-down prompt: not reproduced (see the docstring)
                continue
            where = f"{trial.user} {trial.condition} {trial.task} {prompt}"
            assert prompt in trial.replayed, f"{where}: logged at {logged.t_s:.1f} s, none here"
            lag = trial.replayed[prompt].t_s - logged.t_s
            assert window[0] <= lag <= window[1], f"{where}: {lag:+.2f} s off"
            checked += 1
    # 3 users x 2 conditions x (Avoiding 1, Sorting 1, sorting_certain 1, Forgetting 2,
    # Placing 2 of its 3): every one logged
    assert checked == 42


def test_no_prompt_where_the_logs_have_none(replayed: list[ReplayedTrial]) -> None:
    # Sorting never asked left-right, nor Avoiding twice; a prompt fires once a trial.
    for trial in replayed:
        extra = set(trial.replayed) - set(trial.logged)
        assert not extra, f"{trial.user} {trial.condition} {trial.task}: {sorted(extra)}"


def test_labkit_s_criticality_is_the_logged_cost_on_every_row_of_task_3(
    external_part: Callable[[bool, str], None],
) -> None:
    # The first prompt of every task-3 trial comes at the first row over 0.011; that is only
    # reproducible because labkit's "distance" criticality is the original's cost itself.
    external_part(USERS.is_dir(), f"the original study's data is not at {USERS}")
    [trial] = replayed_trials(
        USERS, PROTOCOL, participants=["user2"], tasks=["forgetting"], conditions=["haptic"]
    )
    rows = load_pickle(USERS / "user2" / "task3" / "data_method_B_prior_C.pkl")
    assert isinstance(rows, list)
    first = trial.logged["up_down"]
    cost = np.array([float(r[8]) for r in rows])
    assert first.row == int(np.argmax(cost > 0.011))
    assert first.criticality == pytest.approx(first.logged_cost, abs=1e-12)
    assert trial.replayed["up_down"].row == first.row

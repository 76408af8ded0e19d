"""When the original robot prompted, replayed: the logged rows through labkit's autonomy.

The original study's code (``teleop_task1-3.py``) prompted when its cost, the distance to go
lost by following the assistance for one step, exceeded a threshold per task, chose the prompt
with a distance-to-go response model and gave each prompt once (its trigger flag).
``protocols/mullen2021-original.yaml`` states that rule (``criticality: distance``, the tasks'
and the rotation prompt's thresholds, ``prompt_once``, no refractory gap, Placing's split clip
``rotation_max_speed``). Here the logged rows of the wristband trials of user1-user3 (30
trials), and Placing's of all ten, go through :class:`labkit.autonomy.SharedAutonomy` as a
trial builds it (:mod:`labkit.design.prompt_onsets`), with the logged state, goals and belief.

Measured over all 100 wristband trials (``python -m labkit.design.prompt_onsets``): task 3's
60 first and 20 second prompts at the logged row (within 0.1 s); Avoiding's 20 0.5-0.6 s
early; Placing's rotation prompt (19 of 19) and its depth prompt (18 of 18) within 0.1 s of the
logged row, its up-down prompt in 19 of 20 within 0.1 s. The twentieth (user3, AR+Haptic) was
triggered between two logged rows: the loop ran faster than it logged, and on the logged row
the cost is already below Placing's 0.04 (0.0376), so the replay gives it 21.3 s late.
Before the split clip and the refractory gap's removal Placing's up-down prompt came 9.8-27.9 s
late in all 20.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.design.prompt_onsets import ReplayedTrial, alert_follow_share, replayed_trials
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.importers.mullen2021 import load_pickle
from labkit.sim.need_driven import GUI_ALERT_FOLLOW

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
    ("placing", "circular"): (-0.15, 0.15),
    ("placing", "left_right"): (-0.15, 0.15),
    ("placing", "up_down"): (-0.15, 0.15),
}
#: Placing's threshold (teleop_task1.py: C > 0.04).
PLACING_SIGMA = 0.04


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
    checked = between_rows = 0
    for trial in replayed:
        for prompt, logged in trial.logged.items():
            window = WINDOW[(trial.task, prompt)]
            where = f"{trial.user} {trial.condition} {trial.task} {prompt}"
            assert prompt in trial.replayed, f"{where}: logged at {logged.t_s:.1f} s, none here"
            lag = trial.replayed[prompt].t_s - logged.t_s
            if not window[0] <= lag <= window[1]:
                # only where the original crossed its threshold on a row it did not keep
                assert trial.task == "placing" and logged.logged_cost <= PLACING_SIGMA, (
                    f"{where}: {lag:+.2f} s off"
                )
                between_rows += 1
            checked += 1
    # 3 users x 2 conditions x (Avoiding 1, Sorting 1, sorting_certain 1, Forgetting 2,
    # Placing 3): every one logged; user3's AR+Haptic up-down triggered between logged rows
    assert checked == 48 and between_rows == 1


def test_placing_s_prompts_come_at_the_logged_row_in_all_ten_participants(
    external_part: Callable[[bool, str], None],
) -> None:
    # Each of Placing's three prompts within 0.15 s of its logged onset, in every wristband
    # trial, except where the logged row at the onset is below the threshold: the original's
    # loop ran faster than it logged and crossed it on a row that was not kept (one trial).
    external_part(USERS.is_dir(), f"the original study's data is not at {USERS}")
    trials = list(replayed_trials(USERS, PROTOCOL, tasks=["placing"], conditions=WRISTBAND))
    assert len(trials) == 20
    within: dict[str, int] = {"circular": 0, "up_down": 0, "left_right": 0}
    between_rows = []
    for trial in trials:
        assert set(trial.replayed) == set(trial.logged), f"{trial.user} {trial.condition}"
        for prompt, logged in trial.logged.items():
            lag = trial.replayed[prompt].t_s - logged.t_s
            if abs(lag) <= 0.15:
                within[prompt] += 1
            else:
                assert logged.logged_cost <= PLACING_SIGMA, f"{trial.user} {prompt} {lag:+.1f} s"
                between_rows.append((trial.user, trial.condition, prompt))
    assert within == {"circular": 19, "up_down": 19, "left_right": 18}
    assert between_rows == [("user3", "ar_haptic", "up_down")]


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


def test_the_share_of_bouts_that_follow_the_gui_s_named_alert_is_the_model_s(
    external_part: Callable[[bool, str], None],
) -> None:
    # People pushed the named prompt's axis on 122 of the 182 bouts they began under the GUI's
    # alert naming it (Placing 31 of 73: the other axis under up_down and left_right, the
    # pitch under circular); the need-driven participant follows it at that share.
    external_part(USERS.is_dir(), f"the original study's data is not at {USERS}")
    gui = list(replayed_trials(USERS, PROTOCOL, conditions=("gui",)))
    along, bouts = alert_follow_share(gui)
    assert (along, bouts) == (122, 182)
    assert along / bouts == pytest.approx(GUI_ALERT_FOLLOW, abs=0.005)
    placing = [b for r in gui if r.task == "placing" for b in r.alert_bouts]
    assert sum(a for _, a in placing) == 31 and len(placing) == 73
    assert not any(a for p, a in placing if p == "circular")

"""The measurements of ``labkit.design.calibrate_original`` on made-up rows and on real ones."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from labkit.design.calibrate_original import (
    LoggedTrial,
    _bouts,
    certainty_effort,
    logged_trials,
    people_measures,
    scripted_belief,
)

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"


def _trial(a_h: list[float], belief_true: list[float] | None = None) -> LoggedTrial:
    n = len(a_h)
    t = 10.0 + 0.1 * np.arange(n)
    belief = np.full((n, 4), 0.25)
    if belief_true is not None:
        belief[:, 3] = belief_true
    return LoggedTrial(
        "user0",
        "haptic",
        "sorting_certain",
        t,
        np.zeros((n, 3)),
        np.tile(np.eye(4, 3), (n, 1, 1)) + 1.0,
        np.column_stack([np.array(a_h), np.zeros(n), np.zeros(n)]),
        np.zeros((n, 4, 3)),
        np.zeros((n, 3)),
        belief,
        np.zeros((n, 1), dtype=bool),
        np.zeros(n),
    )


def test_bouts_join_rows_closer_than_the_gap_and_count_each_row() -> None:
    # input on rows 2-4, a one-row pause (joined), rows 6-7; then 5 rows without, row 13
    a_h = [0, 0, 1, 1, 1, 0, 1, 1, 0, 0, 0, 0, 0, 0.5, 0]
    bouts = _bouts(_trial(a_h))
    assert [round(s, 6) for s, _ in bouts] == [10.2, 11.3]
    assert [round(d, 6) for _, d in bouts] == [0.6, 0.1]
    measures = people_measures([_trial(a_h)])
    assert measures.first_input_s["haptic"][1] == pytest.approx(0.2)
    assert measures.bouts_per_trial["haptic"] == (2.0, 2.0)


def test_the_scripted_belief_is_the_first_change_without_input_before_any_input() -> None:
    def trial(a_h: list[float], set_at: int) -> LoggedTrial:
        base = _trial(a_h)
        belief = base.belief.copy()
        belief[set_at:] = [0.0, 0.0, 0.5, 0.5]
        return LoggedTrial(*[getattr(base, f) for f in ("user", "condition")], "sorting",
                           base.t, base.position, base.goals, base.a_h, base.a_star, base.a_r,
                           belief, base.flags, base.cost)  # fmt: skip

    quiet = [0.0] * 12
    measure = scripted_belief([trial(quiet, 5), trial(quiet, 9), trial([0, 1, *quiet[2:]], 8)])
    assert measure is not None
    # the third trial had input before its change: not the script's (or not only)
    assert measure.times_s == pytest.approx((0.5, 0.9))
    assert measure.belief == (0.0, 0.0, 0.5, 0.5) and measure.share == 1.0
    assert scripted_belief([trial(quiet, 12)]) is None  # never changed


def test_certainty_effort_counts_the_time_of_rows_with_input_before_certainty() -> None:
    a_h = [0, 1, 1, 0, 1, 1, 1, 0]
    belief_true = [0.25] * 6 + [1.0, 1.0]  # certain from row 6
    assert certainty_effort(_trial(a_h, belief_true)) == pytest.approx(0.5)
    assert certainty_effort(_trial(a_h)) is None


def test_the_first_trials_were_certain_after_about_1_5_s_and_the_later_after_3() -> None:
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    assert spec is not None and spec.loader is not None
    root = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(root)
    root.require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    early = [
        certainty_effort(t)
        for t in logged_trials(USERS, participants=["user1"], tasks=["sorting_certain"])
    ]
    late = [
        certainty_effort(t)
        for t in logged_trials(USERS, participants=["user5"], tasks=["sorting_certain"])
    ]
    assert all(e is not None and 1.4 <= e <= 1.7 for e in early), early
    assert all(e is not None and 3.0 <= e <= 3.3 for e in late), late

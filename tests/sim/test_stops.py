"""Stops and wrong-way episodes (labkit.sim.stops): the robot standing short of the goal, or
heading off the way, with hands off, on hand-built rows whose episodes can be read off by
hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from labkit.sim.stops import Stop, engaged, stop_episodes, stop_hazard, wrong_way_episodes

DT = 0.1  # the logs' row period (s)
STALL = 0.0025  # m/s: 5 % of 0.05 m/s
TOL = 0.03  # m


def _rows(
    n: int = 60, stand: tuple[int, int] = (10, 40), input_rows: tuple[int, ...] = ()
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The robot moving at 0.02 m/s along x toward a goal 1 m away, making no way into rows
    ``stand[0]``..``stand[1] - 1`` (it stands at row 9's place from 0.9 s until row 40, 4.0 s,
    moves on), with input on ``input_rows``."""
    t = DT * np.arange(n)
    speed = np.full(n, 0.02)
    speed[stand[0] : stand[1]] = 0.0
    x = np.concatenate(([0.0], np.cumsum(speed[1:] * DT)))
    position = np.zeros((n, 3))
    position[:, 0] = x
    used = np.zeros(n, dtype=bool)
    used[list(input_rows)] = True
    return t, position, 1.0 - x, used


def _stops(
    t: np.ndarray,
    position: np.ndarray,
    distance: np.ndarray,
    used: np.ndarray,
    prompts: tuple[float, ...] = (),
) -> list[Stop]:
    return stop_episodes(
        t, position, distance, used, tolerance=TOL, stall_mps=STALL, prompts=prompts
    )


def test_a_stop_begins_when_the_window_shows_no_way_and_ends_acted_on_at_the_first_input() -> None:
    # Standing from 0.9 s: the 0.5 s window first shows under 2.5 mm/s at 1.4 s (rows 9-14
    # still; at 1.3 s it shows 2 mm in 0.5 s, 4 mm/s).
    stops = _stops(*_rows(input_rows=tuple(range(30, 45))))
    assert len(stops) == 1
    stop = stops[0]
    assert stop.start_s == pytest.approx(1.4)
    assert stop.wait_s == pytest.approx(3.0 - 1.4)  # input from row 30
    assert stop.acted


def test_a_stop_the_robot_ends_itself_is_not_acted_on() -> None:
    stops = _stops(*_rows())
    assert len(stops) == 1
    # It moves on row 40 (4.0 s): the window [3.5, 4.0] shows 2 mm in 0.5 s, 4 mm/s.
    assert stops[0].start_s == pytest.approx(1.4)
    assert stops[0].wait_s == pytest.approx(4.0 - 1.4)
    assert not stops[0].acted
    assert stop_hazard(stops) == 0.0


def test_a_prompt_during_a_stop_ends_it_there_and_an_answer_is_not_acted_on() -> None:
    rows = _rows(input_rows=tuple(range(30, 45)))
    felt = _stops(*rows, prompts=(2.0,))
    assert len(felt) == 1 and not felt[0].acted
    assert felt[0].wait_s == pytest.approx(2.0 - 1.4)
    # A prompt felt just before the stop: the input at 3.0 s answers it.
    answered = _stops(*rows, prompts=(1.2,))
    assert len(answered) == 1 and not answered[0].acted
    # One felt more than the answer window (8 s) before is not what the input answers.
    late = _stops(
        *_rows(n=140, stand=(100, 130), input_rows=tuple(range(120, 135))), prompts=(1.0,)
    )
    assert len(late) == 1 and late[0].acted


def test_near_the_goal_or_with_hands_on_the_stick_it_is_not_a_stop() -> None:
    t, position, distance, used = _rows()
    assert _stops(t, position, np.full_like(distance, TOL), used) == []
    # Input on rows 10-20 while the robot stands: the stop begins 0.5 s after it (row 26).
    # (The stand begins at 0.9 s here: row 9's place is kept from row 10 on.)
    t, position, distance, used = _rows(input_rows=tuple(range(10, 21)))
    stops = _stops(t, position, distance, used)
    assert [s.start_s for s in stops] == [pytest.approx(2.6)]


def test_the_hazard_is_the_stops_acted_on_over_the_time_at_risk() -> None:
    stops = [Stop(0.0, 2.0, True), Stop(5.0, 6.0, False), Stop(20.0, 2.0, True)]
    assert stop_hazard(stops) == pytest.approx(2 / 10)
    assert math.isnan(stop_hazard([]))


def test_only_the_stops_after_the_first_input_are_an_engaged_persons() -> None:
    # Standing from 0.9 s to 4.0 s, input on rows 20-24 (2.0-2.4 s): the stop before it and
    # the one after it (from 3.0 s, a whole window after the last input row).
    t, position, distance, used = _rows(input_rows=tuple(range(20, 25)))
    stops = _stops(t, position, distance, used)
    assert [round(s.start_s, 6) for s in stops] == [1.4, 3.0]
    assert engaged(stops, t, used) == stops[1:]
    assert engaged(stops, t, np.zeros_like(used)) == []


def _astray(
    n: int = 60, off: tuple[int, int] = (10, 30), input_rows: tuple[int, ...] = ()
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The robot moving at 0.02 m/s toward a goal 1 m along x, but 90° off (along y) on the
    steps into rows ``off[0]``..``off[1] - 1``; the way to the goal at each row; input on
    ``input_rows``."""
    t = DT * np.arange(n)
    step = np.zeros((n, 3))
    step[1:, 0] = 0.02 * DT
    step[off[0] : off[1]] = [0.0, 0.02 * DT, 0.0]
    position = np.cumsum(step, axis=0)
    used = np.zeros(n, dtype=bool)
    used[list(input_rows)] = True
    return t, position, np.array([1.0, 0.0, 0.0]) - position, used


def _wrong_ways(
    t: np.ndarray, position: np.ndarray, way: np.ndarray, used: np.ndarray, deg: float = 45.0
) -> list[Stop]:
    return wrong_way_episodes(t, position, way, used, stall_mps=STALL, wrong_way_deg=deg)


def test_a_wrong_way_episode_spans_the_rows_whose_window_heads_off_the_way() -> None:
    # Off on the steps into rows 10-29. Row k's 0.5 s window holds the steps into rows
    # k-4..k: 3 of 5 along y (56°, beyond 45°) first at row 12, last at row 31 (58°, the way
    # tilted 2° by the 4 cm drift); at row 32 it is 2 of 5 (36°): the robot ended it itself.
    episodes = _wrong_ways(*_astray())
    assert len(episodes) == 1
    assert episodes[0].start_s == pytest.approx(1.2)
    assert episodes[0].wait_s == pytest.approx(3.2 - 1.2)
    assert not episodes[0].acted
    # No window heads more than 90° off (all five steps along y): nothing beyond 95°.
    assert _wrong_ways(*_astray(), deg=95.0) == []


def test_a_wrong_way_episode_ended_by_input_is_acted_on() -> None:
    # Input on rows 20-22 ends it there; the windows holding input (rows 20-27) are the
    # person's, not the robot's; rows 28-31 are a second episode the robot ends itself.
    episodes = _wrong_ways(*_astray(input_rows=(20, 21, 22)))
    assert [(e.start_s, e.wait_s, e.acted) for e in episodes] == [
        (pytest.approx(1.2), pytest.approx(0.8), True),
        (pytest.approx(2.8), pytest.approx(0.4), False),
    ]

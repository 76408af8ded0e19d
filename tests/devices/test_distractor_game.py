"""The distractor game model: seeded path, bounds, smoothness, score, pause, payloads, and
the target kept off the GUI panel in every condition."""

from __future__ import annotations

import itertools
import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from labkit.channels import DISTRACTOR_FRAME, DISTRACTOR_SCORE, validate_message
from labkit.devices.distractor import (
    DistractorConfig,
    DistractorError,
    DistractorGame,
)
from labkit.devices.distractor.layout import GUI_PANEL, Rect

FRAME_NS = 1e9 / 60


def _path(game: DistractorGame, frames: int) -> list[tuple[float, float]]:
    return [game.step((0.0, 0.0)).target_xy for _ in range(frames)]


def test_same_seed_same_path_and_other_names_another() -> None:
    a = _path(DistractorGame.from_seed(3, "P01", 1), 300)
    b = _path(DistractorGame.from_seed(3, "P01", 1), 300)
    c = _path(DistractorGame.from_seed(3, "P01", 2), 300)
    assert a == b
    assert a != c


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**31),
    width=st.integers(200, 2000),
    height=st.integers(200, 1200),
    mean_speed=st.floats(0.05, 3.0),
)
@pytest.mark.slow
def test_target_stays_on_screen_and_moves_smoothly(
    seed: int, width: int, height: int, mean_speed: float
) -> None:
    radius = 0.08 * min(width, height)
    config = DistractorConfig(size_px=(width, height), radius_px=radius, mean_speed=mean_speed)
    game = DistractorGame.from_seed(seed, config=config)
    path = _path(game, 60 * 120)
    # The whole circle stays on screen, in pixels.
    for x, y in path:
        assert radius - 1e-6 <= x * width <= width - radius + 1e-6
        assert radius - 1e-6 <= y * height <= height - radius + 1e-6
    # Smooth: the sinusoids' speed never exceeds sum |A_i w_i| <= sqrt(12) x their RMS speed
    # (Cauchy-Schwarz over the six components), in screen heights per second, played
    # speed_up times faster; the bend around the panel scales x by at most 1 and adds at most
    # max|c'(y)| x the vertical speed (see DistractorGame's Notes).
    aspect = width / height
    bend_slope = (
        1.5 * (1 - GUI_PANEL.left) / (1 - radius / height - GUI_PANEL.bottom - radius / height)
    )
    steps = [math.hypot((q[0] - p[0]) * aspect, q[1] - p[1]) for p, q in itertools.pairwise(path)]
    bound = math.sqrt(12) * mean_speed * game.speed_up * (1 + bend_slope * aspect)
    assert max(steps) * 60 <= bound * (1 + 1e-9)
    # And it does move: over two minutes the target visits a good part of the screen.
    xs, ys = zip(*path, strict=True)
    assert max(xs) - min(xs) > 0.1 and max(ys) - min(ys) > 0.1


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_rms_speed_matches_the_configured_mean_speed(seed: int) -> None:
    # The bend around the GUI panel slows the target; the game plays its path speed_up times
    # faster to make up for it (measured: speed_up 1.06-1.10, RMS within 3 % of mean_speed).
    config = DistractorConfig(mean_speed=0.2)
    game = DistractorGame.from_seed(seed, config=config)
    path = _path(game, 60 * 600)
    width, height = config.size_px
    speeds2 = [
        (((q[0] - p[0]) * width / height) ** 2 + (q[1] - p[1]) ** 2) * 3600
        for p, q in itertools.pairwise(path)
    ]
    rms = math.sqrt(sum(speeds2) / len(speeds2))
    print(
        f"seed {seed}: RMS speed {rms:.4f} screen heights/s for mean_speed 0.2, "
        f"speed_up {game.speed_up:.3f}"
    )
    assert 1.0 < game.speed_up < 1.5
    assert rms == pytest.approx(0.2, rel=0.1)


def _gap_px(
    target_xy: tuple[float, float], radius_px: float, size_px: tuple[int, int], rect: Rect
) -> float:
    """Distance in pixels from the target's circle to ``rect`` (negative: they overlap)."""
    width, height = size_px
    x, y = target_xy[0] * width, target_xy[1] * height
    dx = max(rect.left * width - x, 0.0, x - rect.right * width)
    dy = max(rect.top * height - y, 0.0, y - rect.bottom * height)
    return math.hypot(dx, dy) - radius_px


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**63 - 1),
    width=st.integers(320, 2560),
    height=st.integers(240, 1440),
    radius_frac=st.floats(0.02, 0.12),
    mean_speed=st.floats(0.05, 1.0),
)
@pytest.mark.slow
def test_no_target_ever_overlaps_the_gui_panel(
    seed: int, width: int, height: int, radius_frac: float, mean_speed: float
) -> None:
    """Two minutes of play per seed: the target's circle never touches the GUI panel's rect
    (the rectangle the screen draws the belief panel in), in pixels, in any condition (the
    game has no condition: it is the same for all)."""
    radius = radius_frac * height
    # Only screens where the target fits beside the panel (others are refused: see below).
    assume(2 * radius / width < GUI_PANEL.left)
    config = DistractorConfig(size_px=(width, height), radius_px=radius, mean_speed=mean_speed)
    game = DistractorGame.from_seed(seed, "P01", 3, config=config)
    gaps = [
        _gap_px(game.step((0.5, 0.5)).target_xy, radius, config.size_px, GUI_PANEL)
        for _ in range(60 * 120)
    ]
    assert min(gaps) >= -1e-6


@pytest.mark.slow
def test_the_target_comes_close_to_the_panel_and_roams_under_it() -> None:
    """The keep-out is not bought by shrinking the game: over ten minutes the target passes
    close by the panel and roams from the left fifth to the right fifth, top to bottom."""
    config = DistractorConfig()
    radius = config.radius_px
    game = DistractorGame.from_seed(0, "P01", 1, config=config)
    path = _path(game, 60 * 600)
    gaps = [_gap_px(xy, radius, config.size_px, GUI_PANEL) for xy in path]
    print(f"closest approach to the GUI panel: {min(gaps):.1f} px")
    assert 0 <= min(gaps) < 10
    xs, ys = zip(*path, strict=True)
    assert max(xs) > 0.8 and max(ys) > 0.8 and min(xs) < 0.2 and min(ys) < 0.2
    # Under the panel (right of its left edge) the target does go.
    assert any(x > GUI_PANEL.left + 0.1 and y > GUI_PANEL.bottom for x, y in path)


def test_score_is_the_fraction_of_play_time_on_target() -> None:
    game = DistractorGame.from_seed(5)
    for k in range(600):  # on target for the first 150 frames of every 200
        cursor = game.target_xy if k % 200 < 150 else (0.0, 1.0)
        game.step(cursor)
    score = game.stop()
    assert score.frames == 600 and score.frames_on_target == 450
    assert score.elapsed_ns == 10_000_000_000  # 600 frames at 60 Hz, no drift
    assert score.score == pytest.approx(0.75, abs=1e-9)
    assert score.on_target_s == pytest.approx(7.5, abs=1e-6)
    assert score.play_s == 10.0
    assert score.points == pytest.approx(75.0, abs=1e-6)
    assert score.final


def test_a_slow_screen_plays_the_game_in_real_time_with_fewer_frames() -> None:
    # 10 frames a second for 3 s (a screen drawing a sixth of its 60 Hz): the game is where
    # the 60 Hz game is after 3 s, and the score and the frame rate say what happened.
    fast = DistractorGame.from_seed(4, "P01")
    for _ in range(180):
        fast.step((0.0, 0.0))
    slow = DistractorGame.from_seed(4, "P01")
    scores = []
    for k in range(30):
        cursor = slow.target_xy if k < 15 else (0.0, 1.0)
        slow.step(cursor, 100_000_000)
        if (due := slow.take_score()) is not None:
            scores.append(due.elapsed_ns)
    assert slow.target_xy == pytest.approx(fast.target_xy, abs=1e-9)
    score = slow.stop()
    assert score.elapsed_ns == 3_000_000_000 and score.frames == 30
    assert score.frame_rate_hz == pytest.approx(10.0)
    assert score.score == pytest.approx(0.5)  # 1.5 s of 3 s on target, not 15 of 180 frames
    assert scores == [1_000_000_000, 2_000_000_000, 3_000_000_000]  # once a second of play
    assert fast.stop().frame_rate_hz == pytest.approx(60.0)
    assert score.to_payload()["frame_rate_hz"] == pytest.approx(10.0)
    validate_message(DISTRACTOR_SCORE, score.to_payload())


def test_a_frame_refuses_a_negative_elapsed_time() -> None:
    game = DistractorGame.from_seed(1)
    with pytest.raises(DistractorError, match=r"elapsed time must be >= 0 ns.*-5"):
        game.step((0.5, 0.5), -5)


def test_on_target_is_measured_in_pixels_on_a_wide_screen() -> None:
    config = DistractorConfig(size_px=(1600, 400), radius_px=40.0)
    game = DistractorGame.from_seed(0, config=config)
    tx, ty = game.target_xy
    # 39 px to the right is inside; 41 px is outside (in normalised x that is 39/1600 vs 41/1600).
    assert game.step((tx + 39 / 1600, ty)).on_target
    tx, ty = game.target_xy
    assert not game.step((tx + 41 / 1600, ty)).on_target
    tx, ty = game.target_xy
    assert game.step((tx, ty + 39 / 400)).on_target
    tx, ty = game.target_xy
    assert not game.step((tx, ty - 41 / 400)).on_target


def test_paused_time_does_not_count_and_the_target_freezes_then_continues() -> None:
    reference = _path(DistractorGame.from_seed(9), 120)
    game = DistractorGame.from_seed(9)
    played = [game.step(game.target_xy) for _ in range(60)]
    game.pause()
    paused = [game.step(game.target_xy) for _ in range(30)]
    game.resume()
    played += [game.step(game.target_xy) for _ in range(60)]
    assert all(not f.running and not f.on_target for f in paused)
    assert {f.target_xy for f in paused} == {reference[60]}  # frozen where play left it
    # The frame index counts every frame; the path over play time is the unpaused path.
    assert [f.frame for f in played[60:]] == list(range(90, 150))
    assert [f.target_xy for f in played] == reference
    score = game.stop()
    assert score.frames == 120 and score.frames_on_target == 120 and score.score == 1.0
    assert score.elapsed_ns == 2_000_000_000


def test_stop_ends_the_game() -> None:
    game = DistractorGame.from_seed(1)
    game.step((0.5, 0.5))
    final = game.stop()
    assert game.stop() == final
    with pytest.raises(DistractorError, match="stopped"):
        game.step((0.5, 0.5))
    with pytest.raises(DistractorError, match="stopped"):
        game.resume()


def test_a_score_is_due_once_per_second_of_play() -> None:
    game = DistractorGame.from_seed(2)
    due = []
    for k in range(180):
        if k == 100:
            game.pause()
        if k == 130:
            game.resume()
        game.step((0.5, 0.5))
        score = game.take_score()
        if score is not None:
            due.append((k, score.frames))
    assert due == [(59, 60), (149, 120)]


def test_payloads_match_the_recording_schemas() -> None:
    config = DistractorConfig(size_px=(1000, 500), radius_px=30.0)
    game = DistractorGame.from_seed(4, config=config)
    frame = game.step((0.25, 0.5))
    payload = frame.to_payload()
    validate_message(DISTRACTOR_FRAME, payload)
    assert payload["cursor_px"] == [250.0, 250.0]
    assert payload["target_radius_px"] == 30.0
    game.pause()
    validate_message(DISTRACTOR_FRAME, game.step((0.25, 0.5)).to_payload())
    validate_message(DISTRACTOR_SCORE, game.score().to_payload())
    validate_message(DISTRACTOR_SCORE, game.stop().to_payload())


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"size_px": (0, 100)}, "size_px"),
        ({"radius_px": 400.0}, "radius_px"),
        ({"size_px": (1280, 300), "radius_px": 80.0}, "below the GUI panel"),
        ({"frame_rate_hz": 0.0}, "frame_rate_hz"),
        ({"frequency_spread": 0.5}, "frequency_spread"),
        ({"mean_speed": 0.0}, "mean_speed"),
    ],
)
def test_bad_configs_are_refused_with_the_field_named(kwargs: dict, message: str) -> None:
    with pytest.raises(DistractorError, match=message):
        DistractorConfig(**kwargs)

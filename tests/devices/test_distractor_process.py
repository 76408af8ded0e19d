"""ScreenProcess: the distractor window in its own (spawned) process, under the dummy driver."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from labkit.devices.distractor import (
    DistractorConfig,
    GuiChannelOffError,
    ScreenMessage,
    ScreenProcess,
    ScreenProcessError,
    ScreenSpec,
)
from labkit.devices.distractor.process import START_TIMEOUT_S
from labkit.devices.distractor.screen import ALERT_COLOUR, BAR_COLOUR
from labkit.devices.keyboard import GAMEPAD_AXES
from labkit.devices.views import GuiView

# A target that barely moves, so the test can put the mouse on it from the frames it receives.
STILL = DistractorConfig(size_px=(640, 360), radius_px=30.0, mean_speed=0.002)
GOALS = ("left shelf", "right shelf", "top shelf")


def _spec(gui_channel: bool, keyboard: bool = False) -> ScreenSpec:
    return ScreenSpec(
        seed=5, gui_channel=gui_channel, config=STILL, keyboard=keyboard, video_driver="dummy"
    )


#: The window's start deadline here: the product's own (generous: on a loaded machine starting
#: the child, spawn, pygame and the first frame, took over 30 s).
START_S = START_TIMEOUT_S


@pytest.fixture
def gui_screen() -> Iterator[ScreenProcess]:
    with ScreenProcess(_spec(gui_channel=True, keyboard=True), start_timeout_s=START_S) as process:
        yield process


def _frames_until(
    process: ScreenProcess, n: int, *, after_ns: int = 0, timeout_s: float = 60.0
) -> list[ScreenMessage]:
    """Poll until ``n`` frames flipped after ``after_ns`` (session clock) have arrived (the
    deadline is generous: a hang fails, a slow machine does not)."""
    messages: list[ScreenMessage] = []
    deadline = time.monotonic() + timeout_s
    while sum(m.frame is not None and m.log_time_ns > after_ns for m in messages) < n:
        assert time.monotonic() < deadline, "the screen process sent too few frames"
        messages += process.poll()
        time.sleep(0.01)
    return messages


def _mouse_to(process: ScreenProcess, xy: tuple[float, float]) -> None:
    w, h = STILL.size_px
    process.inject_event(
        "MOUSEMOTION", pos=(round(xy[0] * w), round(xy[1] * h)), rel=(0, 0), buttons=(0, 0, 0)
    )


def test_a_trial_round_trip_records_every_frame_and_the_final_score(
    gui_screen: ScreenProcess, artifacts_dir: Path
) -> None:
    process = gui_screen
    before_ns = process.clock.now_ns()
    process.start_trial("P01", "trial-1")
    first = _frames_until(process, 1)
    target = next(m.frame for m in first if m.frame is not None).target_xy
    _mouse_to(process, target)
    messages = first + _frames_until(process, 30)
    process.pause()
    messages += _frames_until(process, 10)
    process.resume()
    _mouse_to(process, (0.0, 0.0) if target[0] > 0.5 else (1.0, 1.0))
    messages += _frames_until(process, 20)
    final = process.stop()
    messages += process.poll()

    frames = [m.frame for m in messages if m.frame is not None]
    assert [f.frame for f in frames] == list(range(len(frames)))  # none lost, none repeated
    played = [f for f in frames if f.running]
    assert any(not f.running for f in frames)  # the pause reached the game
    assert final.final and final.frames == len(played)
    assert final.frames_on_target == sum(f.on_target for f in played)
    assert 0 < final.frames_on_target < final.frames  # on target, then off it
    # The game plays elapsed time, not frames: each frame is scored for the play time it
    # added, so the score is time on target over play time, frame by frame.
    added, previous = [], 0
    for f in played:
        added.append(f.play_ns - previous)
        previous = f.play_ns
    assert final.elapsed_ns == played[-1].play_ns
    assert final.time_on_target_ns == sum(
        a for a, f in zip(added, played, strict=True) if f.on_target
    )
    assert final.frame_rate_hz == pytest.approx(final.frames / (final.elapsed_ns / 1e9))
    # Frames are stamped on the parent's session clock when they flipped: in order,
    # after the trial started, and no later than now (the rate is `labkit bench screen`'s).
    times = [m.log_time_ns for m in messages if m.frame is not None]
    assert times == sorted(times)
    assert before_ns < times[0] and times[-1] <= process.clock.now_ns()


def test_gui_views_reach_the_child_through_shared_memory(
    gui_screen: ScreenProcess, artifacts_dir: Path
) -> None:
    import pygame

    process = gui_screen
    process.start_trial("P01", "gui")
    process.show_gui(GuiView(GOALS, np.array([0.2, 0.5, 0.3]), alert=False))
    _frames_until(process, 2, after_ns=process.clock.now_ns())
    process.show_gui(GuiView(GOALS, np.array([0.0, 1.0, 0.0]), alert=True))
    _frames_until(process, 2, after_ns=process.clock.now_ns())
    shot = process.screenshot(artifacts_dir / "distractor_process_gui.png")
    pixels = np.transpose(pygame.surfarray.array3d(pygame.image.load(str(shot))), (1, 0, 2))
    rows = np.flatnonzero(np.all(pixels == np.array(BAR_COLOUR), axis=-1).any(axis=1))
    # The second view: a single bar (one contiguous band of rows) and the alert banner.
    assert rows.size > 0 and rows[-1] - rows[0] + 1 == rows.size
    assert np.all(pixels == np.array(ALERT_COLOUR), axis=-1).any()
    process.show_gui(None)
    _frames_until(process, 2, after_ns=process.clock.now_ns())
    shot = process.screenshot(artifacts_dir / "distractor_process_cleared.png")
    pixels = np.transpose(pygame.surfarray.array3d(pygame.image.load(str(shot))), (1, 0, 2))
    assert not np.all(pixels == np.array(BAR_COLOUR), axis=-1).any()


def test_the_keyboard_fallback_is_shared_with_the_parent(gui_screen: ScreenProcess) -> None:
    import pygame

    keyboard = gui_screen.keyboard
    keyboard.connect()
    gui_screen.inject_event("KEYDOWN", key=pygame.K_LEFT, mod=0)
    deadline = time.monotonic() + 60
    while keyboard.read().axes[GAMEPAD_AXES.index("left_x")] != -1.0:
        assert time.monotonic() < deadline
        time.sleep(0.01)
    assert keyboard.read().connected
    gui_screen.close()
    assert keyboard.read().connected is False  # the trial loop stops the robot


def test_each_trial_gets_only_its_own_frames(gui_screen: ScreenProcess) -> None:
    process = gui_screen
    with pytest.raises(ScreenProcessError, match="start_trial"):
        process.poll()  # a loop polling a screen that plays nothing would record nothing
    process.start_trial("P01", 1)
    _frames_until(process, 5)
    time.sleep(0.2)  # frames of trial 1 pile up unpolled...
    process.start_trial("P01", 2)  # ...and are dropped: they are not trial 2's
    messages = _frames_until(process, 10)
    frames = [m.frame for m in messages if m.frame is not None]
    assert [f.frame for f in frames] == list(range(len(frames)))
    final = process.stop()
    assert final.final and final.frames >= len(frames)
    process.start_trial("P01", 3)
    later = _frames_until(process, 3)
    assert not any(m.score is not None and m.score.final for m in later)  # trial 2's final is gone
    assert next(m.frame for m in later if m.frame is not None).frame == 0


def test_a_screen_without_the_gui_channel_refuses_views() -> None:
    with ScreenProcess(_spec(gui_channel=False), start_timeout_s=START_S) as process:
        with pytest.raises(GuiChannelOffError):
            process.show_gui(GuiView(GOALS, np.array([0.2, 0.5, 0.3])))
        process.show_gui(None)
        with pytest.raises(Exception, match="keyboard=True"):
            process.keyboard.connect()


def _exit_before_the_window(*args: object) -> None:
    """A child that dies while it starts (a crash in SDL, the OOM killer): spawned in place of
    the screen process's own entry point."""
    os._exit(3)


def test_a_child_that_dies_before_its_window_opens_is_reported_at_once(monkeypatch) -> None:
    """The start deadline is for a child that hangs; one that died is said at once, with its
    exit code (it used to be waited for to the deadline and called slow)."""
    import labkit.devices.distractor.process as process_module

    monkeypatch.setattr(process_module, "_child_main", _exit_before_the_window)
    process = ScreenProcess(_spec(gui_channel=False), start_timeout_s=3600)
    with pytest.raises(ScreenProcessError, match=r"exited \(code 3\) before it opened its window"):
        process.connect()
    assert not process.alive


def test_a_child_that_dies_is_reported() -> None:
    process = ScreenProcess(_spec(gui_channel=False), start_timeout_s=START_S)
    process.connect()
    try:
        process.start_trial("doomed")
        os.kill(process.pid, signal.SIGKILL)  # type: ignore[arg-type]
        deadline = time.monotonic() + 60
        with pytest.raises(ScreenProcessError, match="died"):
            while time.monotonic() < deadline:  # the frames it sent before it died come first
                process.poll()
                time.sleep(0.01)
        with pytest.raises(ScreenProcessError):
            process.stop(timeout_s=0.5)
    finally:
        process.close()
    assert not process.alive


@pytest.mark.slow
def test_the_child_dies_with_its_parent(tmp_path: Path) -> None:
    script = tmp_path / "parent.py"
    script.write_text(
        textwrap.dedent("""
        import sys, time
        from labkit.devices.distractor import ScreenProcess, ScreenSpec
        if __name__ == "__main__":
            spec = ScreenSpec(seed=1, gui_channel=False, video_driver="dummy")
            process = ScreenProcess(spec, start_timeout_s=120)
            process.connect()
            print(process.pid, flush=True)
            time.sleep(60)
    """)
    )
    parent = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    try:
        child_pid = int(parent.stdout.readline())  # type: ignore[union-attr]
        assert _alive(child_pid)
        parent.kill()
        parent.wait(10)
        deadline = time.monotonic() + 60
        while _alive(child_pid):
            assert time.monotonic() < deadline, "the screen process outlived its parent"
            time.sleep(0.05)
    finally:
        parent.kill()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie (exited, not yet reaped by init) counts as gone.
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().split(") ")[1][0] != "Z"
    except FileNotFoundError:
        return False


def test_a_virtual_clock_is_refused() -> None:
    from labkit.clock import VirtualClock

    with pytest.raises(ScreenProcessError, match="wall clock"):
        ScreenProcess(_spec(gui_channel=False), VirtualClock())

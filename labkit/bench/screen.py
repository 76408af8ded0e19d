"""1 kHz control-tick lateness with the distractor window: none, on a thread, in its own process.

Each run ticks a :class:`~labkit.study.scheduler.FixedRateScheduler` at 1 kHz on the wall
clock. A tick does what a control tick does: one :class:`~labkit.autonomy.SharedAutonomy` step
(8 goals, 6-D state: the Placing task), the GUI view from its belief, and the tick's messages
queued on a real :class:`~labkit.record.recorder.TrialRecorder` (its writer thread running, so
recording is on). The distractor window (1280x720, SDL's dummy video driver unless
``SDL_VIDEODRIVER`` says otherwise) renders at 60 Hz:

* ``none``: no window (the reference);
* ``thread``: the window rendering on a thread of the controller's process, as one process
  would do it; its frames are recorded by the same recorder;
* ``process``: the window in a :class:`~labkit.devices.distractor.ScreenProcess`; the tick
  writes the GUI view into shared memory and, every 16 ticks, records the frames that arrived.

Lateness is the tick's start minus its deadline. Goal: p99 <= 0.5 ms and p99.9 <= 2 ms.
"""

from __future__ import annotations

import os
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["main", "run_mode"]

MODES = ("none", "thread", "process")
_GOAL_NAMES = tuple(
    f"{depth} {height} {pose}"
    for depth in ("front", "back") for height in ("top", "bottom") for pose in ("upright", "side")
)


def _autonomy() -> Any:
    from labkit.autonomy import SharedAutonomy

    rng = np.random.default_rng(0)
    goals = rng.uniform(-0.3, 0.3, (8, 6))
    speed = 0.1
    prompts = np.array([
        [np.eye(6)[2] * speed, -np.eye(6)[2] * speed],
        [np.eye(6)[1] * speed, -np.eye(6)[1] * speed],
    ])
    return SharedAutonomy(
        goals, alpha=0.4, beta=0.1, horizon=1.0, max_speed=speed, deadband=0.01, sigma=0.01,
        prompts=prompts, refractory_s=2.0,
    )


def run_mode(mode: str, duration_s: float, folder: Path) -> dict[str, Any]:
    """Tick at 1 kHz for ``duration_s`` seconds with the window in ``mode``; return the stats."""
    from labkit.clock import WallClock
    from labkit.devices.distractor import (
        DistractorConfig,
        DistractorGame,
        DistractorScreen,
        ScreenProcess,
        ScreenSpec,
    )
    from labkit.feedback.views import GuiView
    from labkit.record.channels import BELIEF, CONTROL_TICK, DISTRACTOR_FRAME
    from labkit.record.recorder import METADATA_KEYS, TrialRecorder
    from labkit.study.scheduler import FixedRateScheduler

    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}; got {mode!r}")
    clock = WallClock()
    config = DistractorConfig(size_px=(1280, 720))
    recorder = TrialRecorder(
        folder / f"bench-{mode}.mcap", metadata=dict.fromkeys(METADATA_KEYS, "bench")
    )
    sa = _autonomy()
    s = np.zeros(6)
    a_h = np.array([0.1, 0.0, 0.0, 0.0, 0.0, 0.0])
    frames = [0]
    stop = threading.Event()
    show_gui: Callable[[GuiView], None] = lambda view: None  # noqa: E731
    drain: Callable[[], None] = lambda: None  # noqa: E731
    screen_thread = None
    process = None

    if mode == "thread":
        holder: dict[str, Any] = {}

        def render() -> None:
            screen = DistractorScreen(
                DistractorGame.from_seed(0, "bench", config=config), gui_channel=True
            )
            screen.connect()
            holder["screen"] = screen
            period_ns = round(1e9 / config.frame_rate_hz)
            next_ns = time.monotonic_ns()
            while not stop.is_set():
                view = holder.get("view")
                if view is not None:
                    screen.show_gui(view)
                frame = screen.frame()
                recorder.write(DISTRACTOR_FRAME, clock.now_ns(), frame.to_payload())
                frames[0] += 1
                next_ns += period_ns
                time.sleep(max(0.0, (next_ns - time.monotonic_ns()) / 1e9))
            screen.close()

        screen_thread = threading.Thread(target=render, name="screen", daemon=True)
        screen_thread.start()
        while "screen" not in holder:
            time.sleep(0.01)
        show_gui = lambda view: holder.__setitem__("view", view)  # noqa: E731
    elif mode == "process":
        driver = os.environ.get("SDL_VIDEODRIVER")
        process = ScreenProcess(
            ScreenSpec(seed=0, gui_channel=True, config=config, video_driver=driver), clock
        )
        process.connect()
        process.start_trial("bench")
        show_gui = process.show_gui

        def drain() -> None:
            for message in process.poll():
                if message.frame is not None:
                    recorder.write(DISTRACTOR_FRAME, message.log_time_ns,
                                   message.frame.to_payload())
                    frames[0] += 1

    scheduler = FixedRateScheduler(clock, 1000.0)
    ticks = round(duration_s * 1000)
    time.sleep(0.2)  # let the window settle before measuring
    scheduler.start()
    try:
        for k in range(ticks):
            due = scheduler.wait()
            actual = clock.now_ns()
            tick = sa.step(k / 1000.0, s, a_h)
            show_gui(GuiView(_GOAL_NAMES, tick.belief, alert=bool(tick.critical)))
            recorder.write_many(due, [
                (CONTROL_TICK, {"tick": k, "scheduled_ns": due, "actual_ns": actual,
                                "lateness_ns": actual - due}),
                (BELIEF, {"tick": k, "belief": tick.belief, "updated": True}),
            ])
            if k % 16 == 0:
                drain()
    finally:
        stop.set()
        if screen_thread is not None:
            screen_thread.join(5.0)
        if process is not None:
            drain()
            process.close()
        recorder.close()
    stats: dict[str, Any] = dict(scheduler.lateness_stats())
    stats.update(frames=frames[0], mode=mode)
    return stats


def main(quick: bool) -> None:
    """Print tick lateness per mode (quick: 2 s per mode; full: 30 s per mode)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    duration_s = 2.0 if quick else 30.0
    print(f"1 kHz tick lateness, {duration_s:.0f} s per mode, SDL_VIDEODRIVER="
          f"{os.environ['SDL_VIDEODRIVER']}, {os.cpu_count()} CPUs; goal p99 <= 500 us, "
          "p99.9 <= 2000 us")
    header = (f"{'window':<8} {'ticks':>6} {'p50 us':>7} {'p99 us':>7} {'p99.9 us':>9} "
              f"{'max us':>8} {'>5ms':>5} {'skipped':>7} {'frames':>6}")
    print(header)
    with tempfile.TemporaryDirectory() as tmp:
        for mode in MODES:
            r = run_mode(mode, duration_s, Path(tmp))
            print(f"{mode:<8} {r['ticks']:>6} {r['p50_ns'] / 1e3:>7.1f} {r['p99_ns'] / 1e3:>7.1f} "
                  f"{r['p999_ns'] / 1e3:>9.1f} {r['max_ns'] / 1e3:>8.1f} {r['over_5ms']:>5} "
                  f"{r['skipped']:>7} {r['frames']:>6}")

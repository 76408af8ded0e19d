"""1 kHz trial-loop tick lateness with the distractor window: none, on a thread, own process.

Each segment runs the real trial loop (:class:`~labkit.study.trial_loop.TrialLoop`) on the wall
clock: the mullen2021 protocol's *Sorting* task in the *GUI* condition at its 1 kHz control
rate, the kinematic robot, a steering hand on the joystick interface (full deflection toward
the true goal), MCAP recording on (a real :class:`~labkit.record.recorder.TrialRecorder`), and
the GUI channel computing its view. The distractor window (the protocol's 60 Hz, 1280x720,
SDL's dummy video driver unless ``SDL_VIDEODRIVER`` says otherwise) is:

* ``none``: no window; the loop steps the distractor model itself (the window-less demo's path);
* ``thread``: as ``none``, plus a :class:`~labkit.devices.distractor.DistractorScreen` rendering
  the GUI view at 60 Hz on a thread of the loop's process — one process for everything;
* ``process``: the window in a :class:`~labkit.devices.distractor.ScreenProcess`; the loop hands
  it GUI views through shared memory and records the frames it sends back.

The modes run interleaved, round after round, so a change in the machine's other load affects
all of them alike; the load average is printed before and after. Lateness is the tick's start
minus its deadline (the loop's scheduler). Goal: p99 <= 0.5 ms and p99.9 <= 2 ms. The last
column is the window's frame rate (frames over the seconds it drew them; goal: the protocol's
60 Hz), which a loaded machine lowers: the test suite checks only that frames arrive, this
benchmark says how many.
"""

from __future__ import annotations

import os
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from labkit.channels import DISTRACTOR_FRAME
from labkit.clock import WallClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.distractor import DistractorGame, DistractorScreen, ScreenProcess, ScreenSpec
from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.recorder import METADATA_KEYS, TrialRecorder
from labkit.study.distractor_drivers import distractor_config
from labkit.study.realtime import realtime_available
from labkit.study.scheduler import DeadlineRule, lateness_summary
from labkit.study.trial import TrialDevices, TrialSpec
from labkit.study.trial_loop import TrialLoop

__all__ = ["MODES", "main", "run_segment"]

MODES = ("none", "thread", "process")
_TASK, _CONDITION = "sorting", "gui"


class _SteeringHand:
    """A joystick twin: full deflection toward the task's true goal (as people mostly steer)."""

    source = "simulated"

    def __init__(self, robot: Any, task: Any, mapping: Any, max_speed: float) -> None:
        self._robot, self._task, self._mapping = robot, task, mapping
        self._max_speed = max_speed

    def connect(self) -> None: ...

    def close(self) -> None: ...

    def read(self) -> Any:

        pose = self._robot.state().pose
        offset = self._task.final_target() - self._task.state_from_pose(
            pose.position, pose.orientation
        )
        norm = float(np.linalg.norm(offset))
        velocity = offset * (self._max_speed / norm) if norm > 1e-3 else offset * 0.0
        return JoystickReading(self._mapping.axes_for(velocity), self._mapping.buttons_for())


class _CentrePointer:
    def connect(self) -> None: ...

    def close(self) -> None: ...

    def position(self) -> tuple[float, float]:
        return (0.5, 0.5)


class _ThreadedScreen:
    """A DistractorScreen rendering on a thread of this process (the one-process design)."""

    def __init__(self, config: Any) -> None:
        self._config = config
        self._view: Any = None
        self._stop = threading.Event()
        self._ready = threading.Event()
        self.frames = 0
        #: Seconds from the first frame to the last (the render thread's life).
        self.render_s = 0.0
        #: CPU time of each frame on the render thread (it holds the interpreter lock for
        #: most of it), nanoseconds.
        self.frame_cpu_ns: list[int] = []
        self._thread = threading.Thread(target=self._render, name="screen", daemon=True)

    def start(self) -> None:
        self._thread.start()
        self._ready.wait(30)

    def show_gui(self, view: Any) -> None:
        self._view = view  # one reference store: the render thread draws the latest

    def close(self) -> None:
        self._stop.set()
        self._thread.join(10)

    def _render(self) -> None:

        screen = DistractorScreen(
            DistractorGame.from_seed(0, "bench", config=self._config), gui_channel=True
        )
        screen.connect()
        self._ready.set()
        period_ns = 1e9 / self._config.frame_rate_hz
        start_ns = time.monotonic_ns()
        try:
            while not self._stop.is_set():
                screen.show_gui(self._view)
                cpu_ns = time.thread_time_ns()
                screen.frame()
                self.frame_cpu_ns.append(time.thread_time_ns() - cpu_ns)
                self.frames += 1
                next_ns = start_ns + round(self.frames * period_ns)
                time.sleep(max(0.0, (next_ns - time.monotonic_ns()) / 1e9))
        finally:
            self.render_s = (time.monotonic_ns() - start_ns) / 1e9
            screen.close()


def run_segment(
    mode: str, duration_s: float, folder: Path, *, realtime: bool = False
) -> dict[str, Any]:
    """Run one trial of ``duration_s`` seconds with the window in ``mode``.

    With ``realtime`` every thread of this process runs under ``SCHED_FIFO`` (the loop at 50,
    the recorder's writer and a render thread at 40; ``SCHED_RESET_ON_FORK``, so the screen
    process stays at normal priority): the machine's other load can no longer take the loop's
    core or a thread holding the interpreter lock, and what remains is what the design costs.

    Returns a dict: ``lateness_ns`` (array), ``skipped``, ``frames`` (drawn by the window;
    ``none``: stepped by the loop), ``frame_s`` (the wall seconds those frames span: the
    render thread's life, or the trial's), ``recorded_frames`` (in the recording) and, for
    ``thread``, ``frame_cpu_ns`` (the render thread's CPU per frame).
    """

    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}; got {mode!r}")
    protocol = load_protocol(bundled_protocol("mullen2021"))
    task = protocol.task(_TASK)
    config = distractor_config(protocol.distractor, size_px=(1280, 720))
    clock = WallClock()
    folder.mkdir(parents=True, exist_ok=True)
    # The bench measures lateness; it must not end the trial on missed deadlines.
    never = DeadlineRule(max_late=10**9, hard_limit_ns=10**15)
    threaded = process = None
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock) as band,
        SimulatedHeadset() as headset,
    ):
        mapping = JoystickMapping.from_protocol(
            protocol.joystick, task.state, protocol.autonomy.max_speed
        )
        hand = _SteeringHand(robot, task, mapping, protocol.autonomy.max_speed)
        devices = TrialDevices(
            robot, joystick=hand, pointer=_CentrePointer(), wristband=band, ar_sink=headset
        )
        if mode == "thread":
            threaded = _ThreadedScreen(config)
            threaded.start()
            devices.gui_screen = threaded.show_gui
        elif mode == "process":
            driver = os.environ.get("SDL_VIDEODRIVER")
            process = ScreenProcess(
                ScreenSpec(seed=0, gui_channel=True, config=config, video_driver=driver), clock
            )
            process.connect()
            process.start_trial("bench")
            devices.screen, devices.gui_screen = process, process.show_gui
        try:
            time.sleep(0.2)  # let the window settle
            spec = TrialSpec(
                protocol, _TASK, _CONDITION, time_limit_s=duration_s, end_at_goal=False
            )
            metadata = dict.fromkeys(METADATA_KEYS, "bench")
            path = folder / f"{mode}-{'fifo' if realtime else 'normal'}.mcap"
            recorder = TrialRecorder(path, metadata=metadata)
            try:
                loop = TrialLoop(
                    spec, devices, recorder, clock, deadline_rule=never, realtime=realtime
                )
                trial_started = time.monotonic()
                loop.run()
                trial_s = time.monotonic() - trial_started
            finally:
                summary = recorder.close()
        finally:
            if threaded is not None:
                threaded.close()
            if process is not None:
                process.close()
    scheduler = loop.scheduler
    recorded = summary.message_counts.get(DISTRACTOR_FRAME, 0)
    return {
        "lateness_ns": scheduler.lateness_ns.copy(),
        "skipped": scheduler.skipped,
        "frames": threaded.frames if threaded is not None else recorded,
        "frame_s": threaded.render_s if threaded is not None else trial_s,
        "recorded_frames": recorded,
        "frame_cpu_ns": threaded.frame_cpu_ns if threaded is not None else [],
    }


def main(quick: bool) -> None:
    """Print tick lateness per mode (quick: one 1 s trial each; full: 10 rounds of 3 s).

    The full run measures each mode twice: with the loop at normal priority, and (where the
    process may) under ``SCHED_FIFO``, which takes the machine's other load out of the picture.
    """

    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    rounds, segment_s = (1, 1.0) if quick else (10, 3.0)

    priorities = ["normal"] + (["fifo"] if not quick and realtime_available() else [])
    load_before = os.getloadavg()[0]
    print(
        f"trial-loop tick lateness at 1 kHz, {rounds} x {segment_s:.0f} s per row "
        f"(interleaved), SDL_VIDEODRIVER={os.environ['SDL_VIDEODRIVER']}, {os.cpu_count()} "
        f"CPUs, load {load_before:.2f}; goal p99 <= 500 us, p99.9 <= 2000 us"
    )
    rows = [(mode, priority) for priority in priorities for mode in MODES]
    results: dict[tuple[str, str], list[dict[str, Any]]] = {row: [] for row in rows}
    with tempfile.TemporaryDirectory(prefix="labkit-bench-screen-") as tmp:
        for r in range(rounds):
            for mode, priority in rows:
                results[mode, priority].append(
                    run_segment(mode, segment_s, Path(tmp) / str(r), realtime=priority == "fifo")
                )
    print(
        f"{'window':<8} {'loop':<7} {'ticks':>6} {'p50 us':>7} {'p99 us':>7} {'p99.9 us':>9} "
        f"{'max us':>8} {'>5ms':>5} {'skipped':>7} {'frames':>6} {'fps':>5}"
    )
    for (mode, priority), runs in results.items():
        stats = lateness_summary(
            np.concatenate([run["lateness_ns"] for run in runs]),
            skipped=sum(run["skipped"] for run in runs),
        )
        frames = sum(run["frames"] for run in runs)
        fps = frames / max(sum(run["frame_s"] for run in runs), 1e-9)
        print(
            f"{mode:<8} {priority:<7} {stats.ticks:>6} {stats.p50_ns / 1e3:>7.1f} "
            f"{stats.p99_ns / 1e3:>7.1f} {stats.p999_ns / 1e3:>9.1f} "
            f"{stats.max_ns / 1e3:>8.1f} {stats.over_5ms:>5} {stats.skipped:>7} {frames:>6} "
            f"{fps:>5.1f}"
        )
    cpu = np.concatenate(
        [
            np.asarray(run["frame_cpu_ns"], float)
            for (mode, _), runs in results.items()
            if mode == "thread"
            for run in runs
        ]
    )
    if cpu.size:
        print(
            f"render thread CPU per frame (ms): p50 {np.percentile(cpu, 50) / 1e6:.2f}, "
            f"p99 {np.percentile(cpu, 99) / 1e6:.2f}, max {cpu.max() / 1e6:.2f}"
        )
    print(f"load average after: {os.getloadavg()[0]:.2f}")

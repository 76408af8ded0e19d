"""The quiet-tick fast path of design runs against the trial loop without it, tick by tick.

:mod:`labkit.design.quiet_ticks` runs the ticks at which only the robot and the inference are
due in one compiled call. Most tests here run the same seeded trials twice through the real
trial loop — once tick by tick, once with quiet ticks — and
require the same ticks bit for bit: each tick's time, task state, belief, criticality and
prompt (the ordinary ticks seen by ``SharedAutonomy.step``, the quiet ones by the stretch's
trace), every recorded message but the per-tick ones, and the same results, critical-tick
counts, answers and robot. They cover every task kind (static goals, 6-D and partial poses
that turn the gripper, moving goals, forgetting by progress and by the clock), every
condition with frame rates that do not share a grid, clips of each kind, prompts and time
limits between frames, and a stretch longer than its buffer. The others start a trial and
put it where the stretch must stop before a tick (a clip that would begin inside it, the goal
reached exactly at its tolerance) or decide as the loop would (a tie between two path points).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import numpy as np
import orjson
import pytest

import labkit.design._quiet_kernel
import labkit.design.quiet_ticks
from labkit.autonomy import SharedAutonomy, kernel
from labkit.channels import PROMPT
from labkit.clock import VirtualClock
from labkit.design.quiet_ticks import QuietTicks
from labkit.design.recorders import CountingRecorder
from labkit.design.task import ParticipantTask, participant_code, run_participant_task, task_seed
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import Protocol, bundled_protocol, load_protocol, parse_protocol
from labkit.sim import SimulatedParticipant
from labkit.study.counterbalance import condition_order
from labkit.study.scheduler import FixedRateScheduler, SchedulerError
from labkit.study.simulated_session import run_simulated_session
from labkit.study.trial import TrialDevices, TrialSpec
from labkit.study.trial_loop import TrialLoop

Trace = list[tuple[Any, ...]]

#: The length of mullen2021's trials in the sessions compared here, in seconds: most compare
#: the ticks of trials that end at the limit; in 12 s some reach their goal too.
SHORT_S = 7
GOAL_S = 12


@pytest.fixture
def trace(monkeypatch: pytest.MonkeyPatch) -> Trace:
    """Every tick in the order it ran: ``(t_s, s, belief, critical[, prompt])``, ordinary
    (with its prompt) and quiet (which never prompts)."""
    ticks: Trace = []
    step = SharedAutonomy.step

    def traced(self: SharedAutonomy, t: float, s: Any, a_h: Any) -> Any:
        tick = step(self, t, s, a_h)
        ticks.append((t, s.copy(), tick.belief.copy(), tick.critical, tick.prompt))
        return tick

    monkeypatch.setattr(SharedAutonomy, "step", traced)
    return ticks


@pytest.fixture
def quiet_count() -> Callable[[], int]:
    """The number of ticks the stretch has run since the test began (so a test knows the fast
    path did run)."""
    before = QuietTicks.ticks_run
    return lambda: QuietTicks.ticks_run - before


def _assert_same_ticks(slow: Trace, fast: Trace) -> None:
    assert len(fast) == len(slow)
    for i, (ours, theirs) in enumerate(zip(fast, slow, strict=True)):
        t, s, belief, critical, prompt = theirs
        t2, s2, belief2, critical2, prompt2 = ours if len(ours) == 5 else (*ours, None)
        assert (t2, critical2, prompt2) == (t, critical, prompt), (
            f"tick {i}: time, criticality or prompt differs"
        )
        assert np.array_equal(s2, s), f"tick {i}: state {s2} != {s}"
        assert np.array_equal(belief2, belief), f"tick {i}: belief {belief2} != {belief}"


class KeepingCounter(CountingRecorder):
    """A null recorder (no tick messages) that keeps every other message, serialised: the
    trial events, prompt decisions and the wristband's reports, AR and GUI frames, the
    distractor's frames and scores."""

    def __init__(self) -> None:
        super().__init__()
        self.messages: list[tuple[str, int, bytes]] = []

    def write(self, topic: str, log_time_ns: int, payload: Any) -> None:
        self.messages.append(
            (topic, log_time_ns, orjson.dumps(payload, option=orjson.OPT_SERIALIZE_NUMPY))
        )


def _session(protocol: Protocol, index: int, seed: int, quiet: bool, trace: Trace) -> dict:
    trace.clear()
    scheme = protocol.counterbalancing
    order = condition_order(
        list(scheme.conditions or protocol.condition_ids),
        index,
        scheme.scheme,
        seed=scheme.seed or 0,
    )
    counters: list[KeepingCounter] = []

    def recorder_for(position: int, planned: Any) -> CountingRecorder:
        counters.append(KeepingCounter())
        return counters[-1]

    session = run_simulated_session(
        protocol,
        order,
        SimulatedParticipant.from_protocol,
        enrolment_index=index,
        seed=task_seed(seed, 0, index),
        code=participant_code(index),
        recorder_for=recorder_for,
        autonomy=SharedAutonomy,
        fast_path=QuietTicks.tracing(trace) if quiet else None,
    )
    return {
        "ticks": list(trace),
        "answers": session.answers,
        "critical": [c.critical_ticks for c in counters],
        "messages": [c.messages for c in counters],
        "results": [
            (
                t.result.end_reason,
                t.result.ticks,
                t.result.end_ns,
                t.result.duration_s,
                t.result.metrics,
                t.result.final_belief,
            )
            for t in session.trials
        ],
    }


def _assert_same_sessions(slow: dict, fast: dict) -> None:
    _assert_same_ticks(slow["ticks"], fast["ticks"])
    assert fast["results"] == slow["results"]
    assert fast["critical"] == slow["critical"]
    assert fast["answers"] == slow["answers"]
    topics = {topic for trial in slow["messages"] for topic, _, _ in trial}
    assert {"/autonomy/prompt", "/ar/scene", "/distractor/frame"} <= topics, topics
    for i, (ours, theirs) in enumerate(zip(fast["messages"], slow["messages"], strict=True)):
        assert ours == theirs, f"trial {i}: the recorded messages differ"


@pytest.mark.slow
@pytest.mark.parametrize(("index", "seed"), [(0, 3), (1, 11)])
def test_quiet_ticks_run_demo_quick_as_the_loop_does(
    index: int, seed: int, trace: Trace, quiet_count: Callable[[], int]
) -> None:
    protocol = load_protocol(bundled_protocol("demo-quick"))
    slow = _session(protocol, index, seed, False, trace)
    assert quiet_count() == 0
    fast = _session(protocol, index, seed, True, trace)
    total = len(slow["ticks"])
    assert total > 10_000 and quiet_count() > total // 2  # most ticks ran in the stretch
    _assert_same_sessions(slow, fast)


@pytest.mark.slow
def test_quiet_ticks_run_every_mullen2021_task_as_the_loop_does(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    text = bundled_protocol("mullen2021").read_text()
    short, count = re.subn(r"time_limit_s: \d+", f"time_limit_s: {GOAL_S}", text)
    assert count >= 4
    protocol = parse_protocol(short, f"<mullen2021, {GOAL_S} s trials>")
    slow = _session(protocol, 2, 7, False, trace)
    fast = _session(protocol, 2, 7, True, trace)
    assert quiet_count() > len(slow["ticks"]) // 2
    reasons = {r[0] for r in slow["results"]}
    assert reasons == {"goal_reached", "time_limit"}  # trials ended both ways
    assert {r[4]["forgetting_applied"] for r in slow["results"]} == {True, False}
    assert any(r[4]["prompt_count"] for r in slow["results"])
    _assert_same_sessions(slow, fast)


@pytest.mark.slow
def test_quiet_ticks_run_the_per_goal_assistance_as_the_loop_does(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # mullen2021-original's law (each goal's clipped action averaged), in mullen2021's tasks.
    text = bundled_protocol("mullen2021").read_text()
    short, count = re.subn(r"time_limit_s: \d+", f"time_limit_s: {SHORT_S}", text)
    short, laws = re.subn(r"(\n  refractory_s: [^\n]*\n)", r"\1  assistance: per_goal\n", short)
    assert count >= 4 and laws == 1
    protocol = parse_protocol(short, f"<mullen2021, {SHORT_S} s trials, per-goal assistance>")
    assert protocol.autonomy.assistance == "per_goal"
    slow = _session(protocol, 2, 7, False, trace)
    fast = _session(protocol, 2, 7, True, trace)
    assert quiet_count() > len(slow["ticks"]) // 2
    _assert_same_sessions(slow, fast)


@pytest.mark.slow
def test_quiet_ticks_run_the_original_prompt_rule_as_the_loop_does(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # mullen2021-original's prompt rule (its distance criticality, each prompt once, a task's
    # and the prompts' own thresholds), in mullen2021's tasks. The prompts' thresholds are far
    # below the protocol's, so they come on ticks that are not critical.
    text = bundled_protocol("mullen2021").read_text()
    short, count = re.subn(r"time_limit_s: \d+", f"time_limit_s: {SHORT_S}", text)
    short, rules = re.subn(
        r"\n  sigma: [^\n]*\n",
        "\n  sigma: 0.5\n  criticality: distance\n  prompt_once: true\n",
        short,
    )
    short, own = re.subn(
        r"(\n      (up_down|left_right|circular):\n)", r"\1        sigma: 0.01\n", short
    )
    assert count >= 4 and rules == 1 and own >= 4
    protocol = parse_protocol(
        short, f"<mullen2021, {SHORT_S} s trials, the original's prompt rule>"
    )
    assert protocol.autonomy.criticality == "distance" and protocol.autonomy.prompt_once
    assert {p.sigma for t in protocol.tasks for p in t.prompts} == {0.01}
    slow = _session(protocol, 2, 7, False, trace)
    fast = _session(protocol, 2, 7, True, trace)
    assert quiet_count() > len(slow["ticks"]) // 2
    assert any(r[4]["prompt_count"] for r in slow["results"])
    _assert_same_sessions(slow, fast)


@pytest.mark.slow
def test_quiet_ticks_run_the_split_clip_as_the_loop_does(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # mullen2021-original's Placing law (each goal's rotation clipped apart from its
    # translation, autonomy.rotation_max_speed), in mullen2021's tasks (Placing is 6-D).
    text = bundled_protocol("mullen2021").read_text()
    short, count = re.subn(r"time_limit_s: \d+", f"time_limit_s: {SHORT_S}", text)
    short, rules = re.subn(
        r"\n  sigma: [^\n]*\n",
        "\n  sigma: 0.04\n  criticality: distance\n  assistance: per_goal\n"
        "  rotation_max_speed: 0.25\n",
        short,
    )
    assert count >= 4 and rules == 1
    protocol = parse_protocol(short, f"<mullen2021, {SHORT_S} s trials, the split clip>")
    assert protocol.autonomy.rotation_max_speed == 0.25
    slow = _session(protocol, 2, 7, False, trace)
    fast = _session(protocol, 2, 7, True, trace)
    assert quiet_count() > len(slow["ticks"]) // 2
    _assert_same_sessions(slow, fast)


def _trial(
    task_id: str,
    quiet: bool,
    limits: dict[str, Any],
    condition: str = "haptic",
    protocol: Protocol | None = None,
    trace: Trace | None = None,
) -> tuple[Any, ...]:
    """One mullen2021 trial on a robot with ``limits``: its result, the robot's safety counts
    and final pose, every message but the per-tick ones, the critical-tick count and the
    haptic channel's next poll.

    Its time limit, 12.005 s, falls on no frame or poll of the trial: the stretch itself must
    stop at it.
    """
    protocol = protocol or load_protocol(bundled_protocol("mullen2021"))
    clock = VirtualClock()
    sim = SimulatedParticipant.from_protocol(protocol, 0, seed=4)
    recorder = KeepingCounter()
    with make_robot("sim", limits=limits) as robot, SimulatedWristband(clock, seed=4) as band:
        loop = TrialLoop(
            TrialSpec(protocol, task_id, condition, seed=4, time_limit_s=12.005),
            TrialDevices(robot, participant=sim, wristband=band),
            recorder,
            clock,
            fast_path=(QuietTicks.tracing(trace) if trace is not None else QuietTicks.for_trial)
            if quiet
            else None,
        )
        loop.autonomy_factory = SharedAutonomy
        result = loop.run()
        pose = robot.state().pose
        haptic = loop.stack.get("haptic")
        return (
            result,
            robot.safety_counts,
            [*pose.position.tolist(), *pose.orientation.tolist()],
            recorder.messages,
            recorder.critical_ticks,
            None if haptic is None else haptic._next_poll_ns,
        )


def _assert_same_trials(
    task_id: str, limits: dict[str, Any], condition: str, protocol: Protocol | None, trace: Trace
) -> tuple[Any, ...]:
    """The trial without and with quiet ticks: the same ticks and everything else."""
    return _same_trials_and_ticks(task_id, limits, condition, protocol, trace)[0]


def _same_trials_and_ticks(
    task_id: str, limits: dict[str, Any], condition: str, protocol: Protocol | None, trace: Trace
) -> tuple[tuple[Any, ...], Trace]:
    """As :func:`_assert_same_trials`, with the loop's own ticks (time, state, belief, ...)."""
    slow = _trial(task_id, False, limits, condition, protocol)
    slow_ticks = list(trace)
    trace.clear()
    fast = _trial(task_id, True, limits, condition, protocol, trace)
    _assert_same_ticks(slow_ticks, trace)
    assert fast == slow
    return slow, slow_ticks


@pytest.mark.parametrize(
    ("task_id", "condition", "limits", "clip"),
    [
        ("sorting", "haptic", {"workspace_min": (0.20, -0.80, 0.30)}, "workspace_clip"),
        ("sorting", "ar", {"workspace_max": (0.40, 0.20, 1.00)}, "workspace_clip"),
        ("placing", "haptic", {"max_linear_speed_mps": 0.07}, "speed_clip"),
        ("placing", "ar", {"max_angular_speed_radps": 0.05}, "speed_clip"),
    ],
)
@pytest.mark.slow
def test_the_stretch_stops_at_every_clip(
    task_id: str,
    condition: str,
    limits: dict[str, Any],
    clip: str,
    trace: Trace,
    quiet_count: Callable[[], int],
) -> None:
    slow = _assert_same_trials(task_id, limits, condition, None, trace)
    assert slow[1][clip] > 100  # the safety stage clipped many ticks
    assert quiet_count() > 1000  # and the stretch ran the others
    clips = [m for topic, _, m in slow[3] if topic == "/device/status" and clip.encode() in m]
    assert clips  # each clip episode's start was recorded, at the same ticks


@pytest.mark.slow
@pytest.mark.parametrize("condition", ["gui", "ar", "haptic", "ar_haptic"])
def test_each_channel_ends_a_stretch_on_its_own(
    condition: str, trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # A 31 Hz distractor, a 47 Hz AR view and a 23 Hz GUI: no grid hides another's frames
    # (at the shipped rates every AR, GUI and poll tick is also a distractor frame).
    text = bundled_protocol("mullen2021").read_text()
    text, n = re.subn(r"(\n  frame_rate_hz:) 60", r"\1 31", text)
    text = text.replace("ar_frame_rate_hz: 30", "ar_frame_rate_hz: 47")
    text = text.replace("gui_update_hz: 30", "gui_update_hz: 23")
    assert n == 1 and "ar_frame_rate_hz: 47" in text and "gui_update_hz: 23" in text
    protocol = parse_protocol(text, "<mullen2021, co-prime frame rates>")
    slow = _assert_same_trials("sorting", {}, condition, protocol, trace)
    assert quiet_count() > 1000
    frames = {
        "gui": "/gui/state",
        "ar": "/ar/scene",
        "haptic": "/autonomy/prompt",
        "ar_haptic": "/ar/scene",
    }[condition]
    assert any(topic == frames for topic, _, _ in slow[3])


@pytest.mark.slow
def test_a_task_of_some_pose_components_runs_as_the_loop_does(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # demo-quick's Placing with the state x, y, z, rz: the "selected" layout, and a twist
    # that turns the gripper about z alone.
    text = bundled_protocol("demo-quick").read_text()
    for old, new in [
        ("state: [x, y, z, rx, ry, rz]", "state: [x, y, z, rz]"),
        ("[[0, 0.1, 0, 0, 0, 0], [0, -0.1, 0, 0, 0, 0]]", "[[0, 0.1, 0, 0], [0, -0.1, 0, 0]]"),
        (
            "[[0, 0, 0, 0.0015, -0.0714, 0.07], [0, 0, 0, -0.0015, 0.0714, -0.07]]",
            "[[0, 0, 0, 0.07], [0, 0, 0, -0.07]]",
        ),
    ]:
        assert text.count(old) == 1
        text = text.replace(old, new)
    protocol = parse_protocol(text, "<demo-quick, Placing in x, y, z, rz>")
    assert protocol.task("placing")._layout == "selected"
    slow = _assert_same_trials("placing", {}, "ar_haptic", protocol, trace)
    assert quiet_count() > 1000
    assert abs(slow[2][3:] - np.asarray(protocol.task("placing").start_rotvec)).max() > 1e-3


@pytest.mark.slow
def test_a_stretch_longer_than_its_buffer_is_several_calls(
    monkeypatch: pytest.MonkeyPatch, trace: Trace, quiet_count: Callable[[], int]
) -> None:
    monkeypatch.setattr(labkit.design.quiet_ticks, "_MAX_TICKS", 3)
    _assert_same_trials("placing", {}, "ar_haptic", None, trace)
    assert quiet_count() > 1000


@pytest.mark.slow
def test_the_stretch_stops_at_every_prompt(trace: Trace, quiet_count: Callable[[], int]) -> None:
    # Every tick with C > 0 is critical and prompts come every 0.255 s: on the 1 kHz grid the
    # gate t - t_last >= refractory opens exactly on a tick, between the frames.
    text = bundled_protocol("mullen2021").read_text()
    text, n = re.subn(r"sigma: [0-9.]+", "sigma: 0.0", text)
    text, m = re.subn(r"refractory_s: [0-9.]+", "refractory_s: 0.255", text)
    assert n == m == 1
    protocol = parse_protocol(text, "<mullen2021, a prompt every 0.255 s>")
    slow = _assert_same_trials("sorting", {}, "ar", protocol, trace)
    # Decided on the loop (the AR condition delivers none, so its prompt count is 0).
    decided = [m for t, _, m in slow[3] if t == PROMPT and orjson.loads(m)["event"] == "decided"]
    assert len(decided) > 20 and slow[0].metrics["prompt_count"] == 0
    assert quiet_count() > 1000


@pytest.mark.slow
def test_the_stretch_stops_at_forgetting_by_the_clock(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # The shipped protocols forget at a fraction of the way; this one at 3.005 s, a tick on
    # no frame's or decision's grid.
    text = bundled_protocol("mullen2021").read_text()
    text, n = re.subn(r"forgetting: \{progress_fraction: 0.5\}", "forgetting: {at_s: 3.005}", text)
    assert n == 1
    protocol = parse_protocol(text, "<mullen2021, forgetting at 3.005 s>")
    slow = _assert_same_trials("forgetting", {}, "ar", protocol, trace)
    assert slow[0].metrics["forgetting_applied"] and quiet_count() > 1000


@pytest.mark.slow
def test_the_stretch_stops_at_a_scripted_belief(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # mullen2021-original's task 3 sets the belief at 7.4 s at 10 Hz; here mullen2021's
    # Forgetting (1 kHz) sets it at 3.0005 s, a tick on no frame's or decision's grid.
    text = bundled_protocol("mullen2021").read_text()
    old = "    forgetting: {progress_fraction: 0.5}\n"
    new = old + "    scripted_belief: {at_s: 3.0005, belief: [0, 0, 0.5, 0.5]}\n"
    assert text.count(old) == 1
    protocol = parse_protocol(text.replace(old, new), "<mullen2021, a belief set at 3.0005 s>")
    _, slow_ticks = _same_trials_and_ticks("forgetting", {}, "ar", protocol, trace)
    assert quiet_count() > 1000
    # It was set at its tick, and the goals it ruled out stayed out until forgetting.
    after = [b for t, _, b, *_ in slow_ticks if t >= 3.0005]
    assert after and all(b[0] == 0.0 and b[1] == 0.0 for b in after[:100])
    assert all(b[0] > 0.0 for t, _, b, *_ in slow_ticks if t < 3.0005)


@pytest.mark.slow
def test_no_stretch_runs_while_the_robot_is_held_at_the_start(
    trace: Trace, quiet_count: Callable[[], int]
) -> None:
    # mullen2021-original holds the robot for a random 1-5 s; here mullen2021's Forgetting
    # (1 kHz) for 2.5-3.5 s: the stretch starts only after it, and the trials agree.
    text = bundled_protocol("mullen2021").read_text()
    old = "    forgetting: {progress_fraction: 0.5}\n"
    new = old + "    start_delay_s: {min: 2.5, max: 3.5}\n"
    assert text.count(old) == 1
    protocol = parse_protocol(text.replace(old, new), "<mullen2021, a start delay>")
    _, slow_ticks = _same_trials_and_ticks("forgetting", {}, "ar", protocol, trace)
    assert quiet_count() > 1000
    start = slow_ticks[0][1]
    held = [t for t, s, *_ in slow_ticks if np.array_equal(s, start)]
    assert 2.5 <= max(held) <= 3.5  # it stood still until the drawn delay


def test_the_fast_path_applies_only_where_it_is_exact() -> None:
    protocol = load_protocol(bundled_protocol("demo-quick"))
    spec = TrialSpec(protocol, protocol.tasks[0].id, "gui", seed=1)

    def quiet(recorder: Any, autonomy: type, clock: Any = None) -> QuietTicks | None:
        clock = clock or VirtualClock()
        with make_robot("sim") as robot:
            loop = TrialLoop(
                spec,
                TrialDevices(
                    robot, participant=SimulatedParticipant.from_protocol(protocol, 0, seed=1)
                ),
                recorder,
                clock,
                fast_path=QuietTicks.for_trial,
            )
            loop.autonomy_factory = autonomy
            loop.controller.start(period_ns=1_000_000)
            return loop.controller.quiet

    assert isinstance(quiet(CountingRecorder(), SharedAutonomy), QuietTicks)

    class Traced(SharedAutonomy):  # a subclass may do more per tick than the stretch knows
        pass

    assert quiet(CountingRecorder(), Traced) is None
    keeps = CountingRecorder(inner=_Dropping())
    assert quiet(keeps, SharedAutonomy) is None  # a recorder that keeps tick messages


def test_a_robot_on_the_session_clock_runs_every_tick() -> None:
    # On the clock, the twin's watchdog and times follow the clock, which the stretch does
    # not model: such a robot gets no quiet ticks.
    protocol = load_protocol(bundled_protocol("demo-quick"))
    clock = VirtualClock()
    with make_robot("sim", clock=clock) as robot:
        loop = TrialLoop(
            TrialSpec(protocol, protocol.tasks[0].id, "gui", seed=1),
            TrialDevices(
                robot, participant=SimulatedParticipant.from_protocol(protocol, 0, seed=1)
            ),
            CountingRecorder(),
            clock,
            fast_path=QuietTicks.for_trial,
        )
        loop.autonomy_factory = SharedAutonomy
        loop.controller.start(period_ns=1_000_000)
        assert loop.controller.quiet is None


class _Dropping:
    def write(self, *args: Any) -> None:
        pass

    def write_many(self, *args: Any) -> None:
        pass


@pytest.mark.slow
def test_design_tasks_run_quiet_ticks(
    quiet_count: Callable[[], int], monkeypatch: pytest.MonkeyPatch
) -> None:
    task = ParticipantTask(
        bundled_protocol("demo-quick").read_text(),
        SimulatedParticipant.from_protocol,
        seed=2,
        replicate=0,
        index=0,
    )
    fast = run_participant_task(task)
    ran = quiet_count()
    assert ran > sum(t["ticks"] for t in fast["trials"]) // 4
    monkeypatch.setattr(QuietTicks, "for_trial", classmethod(lambda cls, controller: None))
    slow = run_participant_task(task)
    assert quiet_count() == ran  # the second run went tick by tick
    fast.pop("cpu_s"), slow.pop("cpu_s")
    assert fast == slow  # the same record, with the kernel on every tick


def test_skip_hands_out_ticks_as_waits_do() -> None:
    waited, skipped = VirtualClock(), VirtualClock()
    a, b = FixedRateScheduler(waited, 1000), FixedRateScheduler(skipped, 1000)
    a.start()
    b.start()
    times = [a.wait() for _ in range(5)]
    b.wait()
    assert b.skip(4) == times[-1]
    assert (b.ticks, b.next_due_ns, skipped.now_ns()) == (a.ticks, a.next_due_ns, waited.now_ns())
    with pytest.raises(SchedulerError, match="at least one tick"):
        b.skip(0)
    from labkit.clock import WallClock

    with pytest.raises(SchedulerError, match="virtual clock"):
        FixedRateScheduler(WallClock(), 1000).skip(1)


def _started(task_id: str) -> tuple[TrialLoop, Any]:
    """A mullen2021 trial in the AR condition, started, after its first ordinary tick."""
    protocol = load_protocol(bundled_protocol("mullen2021"))
    robot = make_robot("sim")
    robot.connect()
    loop = TrialLoop(
        TrialSpec(protocol, task_id, "ar", seed=4),
        TrialDevices(robot, participant=SimulatedParticipant.from_protocol(protocol, 0, seed=4)),
        CountingRecorder(),
        VirtualClock(),
        fast_path=QuietTicks.for_trial,
    )
    loop.autonomy_factory = SharedAutonomy
    controller, scheduler = loop.controller, loop.scheduler
    scheduler.start(controller.start(period_ns=scheduler.period_ns))
    due = scheduler.wait()
    assert controller.step(due, due, 0) == ""
    assert controller.quiet is not None
    return loop, robot


def test_exactly_at_the_goal_tolerance_the_stretch_stops_and_the_loop_ends_the_trial() -> None:
    # The stretch and the step compute the goal distance with the same kernel function, so
    # at a distance equal to the tolerance both say "reached": the stretch stops before the
    # tick and the loop's step ends the trial on it.
    loop, robot = _started("sorting")
    controller, quiet = loop.controller, loop.controller.quiet
    final = controller.task.final_target()
    position = final + np.array([0.0123, -0.0071, 0.0049])
    robot._p = position.tolist()
    reached_sq = kernel.sq_distance(position, final)
    quiet._fc[labkit.design._quiet_kernel.F_TOLERANCE_SQ] = reached_sq
    controller._tolerance_sq = reached_sq
    next_due = loop.scheduler.next_due_ns
    assert quiet.run(loop.scheduler) == 0  # stopped before the tick
    assert loop.scheduler.next_due_ns == next_due
    due = loop.scheduler.wait()
    assert controller.step(due, due, 0) == "goal_reached"  # the loop's step ends the trial
    robot.close()


@pytest.mark.parametrize(
    ("task_id", "a_h", "limit"),
    [
        ("sorting", [2.0, 0.0, 0.0], "max_linear_speed_mps"),
        ("placing", [0.0, 0.0, 0.0, 0.0, 0.0, 2.0], "max_angular_speed_radps"),
    ],
)
def test_a_clip_that_would_begin_inside_a_stretch_ends_it(
    task_id: str, a_h: list[float], limit: str
) -> None:
    loop, robot = _started(task_id)
    controller, quiet = loop.controller, loop.controller.quiet
    assert not robot._safety._active  # the ordinary tick was not clipped
    controller._a_h = np.array(a_h)  # held from the next tick on: a twist over the limit
    before = (list(robot._p), robot._q, robot._time_ns, loop.scheduler.next_due_ns)
    assert quiet.run(loop.scheduler) == 0
    assert (list(robot._p), robot._q, robot._time_ns, loop.scheduler.next_due_ns) == before
    due = loop.scheduler.wait()
    controller.step(due, due, 0)
    assert robot.safety_counts["speed_clip"] == 1, getattr(robot.limits, limit)
    robot.close()


def test_the_gripper_turns_by_one_compiled_implementation_exactly_as_written() -> None:
    # The twin and the stretch call the same compiled pose functions; compiled, they equal
    # their own Python source bit for bit (no reordering, no fused multiply-add).
    from labkit.devices.robot import pose

    rng = np.random.default_rng(1)
    for k in range(2000):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = [1e-12, 1e-7, 1e-3, 0.5, 3.0, np.pi][k % 6]
        start = pose.quat_from_rotvec(*(axis * angle).tolist())
        assert start == pose.quat_from_rotvec.py_func(*(axis * angle).tolist())
        if k % 2:  # the same rotation with w < 0
            start = tuple(-c for c in start)
        step = (
            (0.0, 0.0, 1e-4 * (k % 7 - 3))
            if k % 3 == 0
            else tuple((rng.normal(size=3) * [1e-9, 1e-3, 0.1][k % 3]).tolist())
        )
        assert pose.quat_to_rotvec(start) == pose.quat_to_rotvec.py_func(start)
        assert pose.turned(start, *step) == pose.turned.py_func(start, *step), (start, step)


def test_between_two_path_points_the_stretch_chooses_the_loops_moving_target() -> None:
    # Halfway between two points of a moving goal's path the nearest point is a tie; the
    # stretch and Task.goals_at break it with the same kernel function, the same way.
    loop, robot = _started("avoiding")
    controller, quiet, task = loop.controller, loop.controller.quiet, loop.controller.task
    dense, m = task._dense[0], task._dense.shape[1] // 2
    assert not np.array_equal(dense[m], dense[m + 1])
    robot._p = ((dense[m] + dense[m + 1]) / 2).tolist()
    assert quiet.run(loop.scheduler) > 0
    assert np.array_equal(controller.sa.goals, task.goals_at(0.0, controller.s))
    robot.close()

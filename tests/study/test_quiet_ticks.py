"""The quiet-tick fast path of design runs against the trial loop without it, tick by tick.

:mod:`labkit.study.quiet_ticks` runs the ticks at which only the robot and the inference are
due in one compiled call. Every test here runs the same seeded trials twice through the real
trial loop with the compiled inference — once tick by tick, once with quiet ticks — and
requires the same ticks bit for bit: each tick's time, task state, belief and criticality
(the ordinary ticks seen by ``SharedAutonomy.step``, the quiet ones by the stretch's trace),
and the same trial results, critical-tick counts, answers and robot. The protocols cover every
task kind: static goals (demo-quick; mullen2021's Sorting), 6-D poses that turn the gripper
(Placing), moving goals (Avoiding) and the forgetting reset; robots with a tight workspace and
speed limit make the stretch stop at clips.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np
import orjson
import pytest

from labkit.autonomy.compiled import CompiledSharedAutonomy
from labkit.clock import VirtualClock
from labkit.design.recorders import CountingRecorder
from labkit.design.task import ParticipantTask, participant_code, run_participant_task, task_seed
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.sim import SimulatedParticipant
from labkit.spec.protocol import Protocol, bundled_protocol, load_protocol, parse_protocol
from labkit.study.counterbalance import condition_order
from labkit.study.quiet_ticks import QuietTicks
from labkit.study.scheduler import FixedRateScheduler, SchedulerError
from labkit.study.simulated_session import run_simulated_session
from labkit.study.trial import TrialDevices, TrialSpec
from labkit.study.trial_loop import TrialLoop

Trace = list[tuple[Any, ...]]


@pytest.fixture
def trace(monkeypatch: pytest.MonkeyPatch) -> Trace:
    """Every tick in the order it ran: ``(t_s, s, belief, critical[, prompt])``, ordinary
    (with its prompt) and quiet (which never prompts)."""
    ticks: Trace = []
    step = CompiledSharedAutonomy.step

    def traced(self: CompiledSharedAutonomy, t: float, s: Any, a_h: Any) -> Any:
        tick = step(self, t, s, a_h)
        ticks.append((t, s.copy(), tick.belief.copy(), tick.critical, tick.prompt))
        return tick

    monkeypatch.setattr(CompiledSharedAutonomy, "step", traced)
    monkeypatch.setattr(QuietTicks, "trace", ticks)
    return ticks


@pytest.fixture
def quiet_count(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """The number of ticks the stretch ran (so a test knows the fast path did run)."""
    count = [0]
    commit = QuietTicks._commit

    def counted(self: QuietTicks, scheduler: Any, first_ns: int, n: int, critical: int) -> None:
        count[0] += n
        commit(self, scheduler, first_ns, n, critical)

    monkeypatch.setattr(QuietTicks, "_commit", counted)
    return count


def _assert_same_ticks(slow: Trace, fast: Trace) -> None:
    assert len(fast) == len(slow)
    for i, (ours, theirs) in enumerate(zip(fast, slow, strict=True)):
        t, s, belief, critical, prompt = theirs
        t2, s2, belief2, critical2, prompt2 = ours if len(ours) == 5 else (*ours, None)
        assert (t2, critical2, prompt2) == (t, critical, prompt), (
            f"tick {i}: time, criticality or prompt differs")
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
        self.messages.append((topic, log_time_ns,
                              orjson.dumps(payload, option=orjson.OPT_SERIALIZE_NUMPY)))


def _session(protocol: Protocol, index: int, seed: int, quiet: bool, trace: Trace) -> dict:
    trace.clear()
    scheme = protocol.counterbalancing
    order = condition_order(list(scheme.conditions or protocol.condition_ids), index,
                            scheme.scheme, seed=scheme.seed or 0)
    counters: list[KeepingCounter] = []

    def recorder_for(position: int, planned: Any) -> CountingRecorder:
        counters.append(KeepingCounter())
        return counters[-1]

    session = run_simulated_session(
        protocol, order, SimulatedParticipant.from_protocol, enrolment_index=index,
        seed=task_seed(seed, 0, index), code=participant_code(index),
        recorder_for=recorder_for, autonomy=CompiledSharedAutonomy, quiet_ticks=quiet)
    return {"ticks": list(trace), "answers": session.answers,
            "critical": [c.critical_ticks for c in counters],
            "messages": [c.messages for c in counters],
            "results": [(t.result.end_reason, t.result.ticks, t.result.end_ns,
                         t.result.duration_s, t.result.metrics, t.result.final_belief)
                        for t in session.trials]}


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
        index: int, seed: int, trace: Trace, quiet_count: list[int]) -> None:
    protocol = load_protocol(bundled_protocol("demo-quick"))
    slow = _session(protocol, index, seed, False, trace)
    assert quiet_count == [0]
    fast = _session(protocol, index, seed, True, trace)
    total = len(slow["ticks"])
    assert total > 10_000 and quiet_count[0] > total // 2  # most ticks ran in the stretch
    _assert_same_sessions(slow, fast)


@pytest.mark.slow
def test_quiet_ticks_run_every_mullen2021_task_as_the_loop_does(
        trace: Trace, quiet_count: list[int]) -> None:
    text = bundled_protocol("mullen2021").read_text()
    short, count = re.subn(r"time_limit_s: \d+", "time_limit_s: 12", text)
    assert count >= 4
    protocol = parse_protocol(short, "<mullen2021, 12 s trials>")
    slow = _session(protocol, 2, 7, False, trace)
    fast = _session(protocol, 2, 7, True, trace)
    assert quiet_count[0] > len(slow["ticks"]) // 2
    reasons = {r[0] for r in slow["results"]}
    assert reasons == {"goal_reached", "time_limit"}  # trials ended both ways
    assert {r[4]["forgetting_applied"] for r in slow["results"]} == {True, False}
    assert any(r[4]["prompt_count"] for r in slow["results"])
    _assert_same_sessions(slow, fast)


def _trial(task_id: str, quiet: bool, limits: dict[str, Any], condition: str = "haptic",
           protocol: Protocol | None = None) -> tuple[Any, dict, list]:
    """One mullen2021 trial on a robot with ``limits``: result, safety counts, final pose.

    Its time limit, 12.005 s, falls on no frame or poll of the trial: the stretch itself must
    stop at it.
    """
    protocol = protocol or load_protocol(bundled_protocol("mullen2021"))
    clock = VirtualClock()
    sim = SimulatedParticipant.from_protocol(protocol, 0, seed=4)
    with make_robot("sim", limits=limits) as robot, SimulatedWristband(clock, seed=4) as band:
        loop = TrialLoop(TrialSpec(protocol, task_id, condition, seed=4, time_limit_s=12.005),
                         TrialDevices(robot, participant=sim, wristband=band),
                         CountingRecorder(), clock, quiet_ticks=quiet)
        loop.autonomy_factory = CompiledSharedAutonomy
        result = loop.run()
        pose = robot.state().pose
        return result, robot.safety_counts, [*pose.position.tolist(),
                                             *pose.orientation.tolist()]


@pytest.mark.parametrize(("task_id", "limits", "clip"), [
    ("sorting", {"workspace_min": (0.20, -0.80, 0.30)}, "workspace_clip"),
    ("placing", {"max_linear_speed_mps": 0.07}, "speed_clip"),
])
def test_the_stretch_stops_at_every_clip(
        task_id: str, limits: dict[str, Any], clip: str, trace: Trace,
        quiet_count: list[int]) -> None:
    slow = _trial(task_id, False, limits)
    slow_ticks = list(trace)
    trace.clear()
    fast = _trial(task_id, True, limits)
    assert slow[1][clip] > 100  # the safety stage clipped many ticks
    assert quiet_count[0] > 1000  # and the stretch ran the others
    _assert_same_ticks(slow_ticks, trace)
    assert fast == slow


def test_the_stretch_stops_at_every_prompt(trace: Trace, quiet_count: list[int]) -> None:
    # Every tick with C > 0 is critical and prompts come every 0.255 s: on the 1 kHz grid the
    # gate t - t_last >= refractory opens exactly on a tick, between the frames.
    text = bundled_protocol("mullen2021").read_text()
    text, n = re.subn(r"sigma: [0-9.]+", "sigma: 0.0", text)
    text, m = re.subn(r"refractory_s: [0-9.]+", "refractory_s: 0.255", text)
    assert n == m == 1
    protocol = parse_protocol(text, "<mullen2021, a prompt every 0.255 s>")
    slow = _trial("sorting", False, {}, "ar", protocol)
    slow_ticks = list(trace)
    trace.clear()
    fast = _trial("sorting", True, {}, "ar", protocol)
    assert slow[0].metrics["prompt_count"] > 20
    assert quiet_count[0] > 1000
    _assert_same_ticks(slow_ticks, trace)
    assert fast == slow


def test_the_stretch_stops_at_forgetting_by_the_clock(
        trace: Trace, quiet_count: list[int]) -> None:
    # The shipped protocols forget at a fraction of the way; this one at 3.005 s, a tick on
    # no frame's or decision's grid.
    text = bundled_protocol("mullen2021").read_text()
    text, n = re.subn(r"forgetting: \{progress_fraction: 0.5\}", "forgetting: {at_s: 3.005}", text)
    assert n == 1
    protocol = parse_protocol(text, "<mullen2021, forgetting at 3.005 s>")
    slow = _trial("forgetting", False, {}, "ar", protocol)
    slow_ticks = list(trace)
    trace.clear()
    fast = _trial("forgetting", True, {}, "ar", protocol)
    assert slow[0].metrics["forgetting_applied"] and quiet_count[0] > 1000
    _assert_same_ticks(slow_ticks, trace)
    assert fast == slow


def test_the_fast_path_applies_only_where_it_is_exact() -> None:
    protocol = load_protocol(bundled_protocol("demo-quick"))
    spec = TrialSpec(protocol, protocol.tasks[0].id, "gui", seed=1)

    def quiet(recorder: Any, autonomy: type, clock: Any = None) -> QuietTicks | None:
        clock = clock or VirtualClock()
        with make_robot("sim") as robot:
            loop = TrialLoop(spec, TrialDevices(robot, participant=SimulatedParticipant.
                                                from_protocol(protocol, 0, seed=1)),
                             recorder, clock, quiet_ticks=True)
            loop.autonomy_factory = autonomy
            loop.controller.start(period_ns=1_000_000)
            return loop.controller.quiet

    assert isinstance(quiet(CountingRecorder(), CompiledSharedAutonomy), QuietTicks)
    from labkit.autonomy import SharedAutonomy

    assert quiet(CountingRecorder(), SharedAutonomy) is None  # the numpy reference
    keeps = CountingRecorder(inner=_Dropping())
    assert quiet(keeps, CompiledSharedAutonomy) is None  # a recorder that keeps tick messages


class _Dropping:
    def write(self, *args: Any) -> None:
        pass

    def write_many(self, *args: Any) -> None:
        pass


@pytest.mark.slow
def test_design_tasks_run_quiet_ticks(quiet_count: list[int],
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    task = ParticipantTask(bundled_protocol("demo-quick").read_text(),
                           SimulatedParticipant.from_protocol, seed=2, replicate=0, index=0)
    fast = run_participant_task(task)
    ran = quiet_count[0]
    assert ran > sum(t["ticks"] for t in fast["trials"]) // 4
    monkeypatch.setattr(QuietTicks, "for_trial", classmethod(lambda cls, controller: None))
    slow = run_participant_task(task)
    assert quiet_count[0] == ran  # the second run went tick by tick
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

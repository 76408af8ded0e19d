"""The trial loop on the kinematic robot, the recorder and real MCAP files read back.

The participant here is a steering hand: a joystick twin that pushes the stick toward the true
goal at full deflection (as the ARCHITECTURE notes people mostly do), or that misbehaves on
purpose (unplugs, raises). Tests of the loop with the simulated participant of ``labkit.sim``
are in ``test_trial_loop_sim.py``.
"""

from __future__ import annotations

import threading
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np
import orjson
import pytest
from mcap.reader import make_reader

from labkit.channels import (
    AR_SCENE,
    BELIEF,
    CHANNELS,
    CONTROL_TICK,
    CORE_TOPICS,
    DEVICE_STATUS,
    DISTRACTOR_FRAME,
    GUI_STATE,
    JOYSTICK,
    PROMPT,
    TRIAL_EVENTS,
    required_topics,
    validate_message,
)
from labkit.clock import VirtualClock, WallClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.devices.robot.factory import make_robot
from labkit.devices.wristband import SimulatedWristband
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.recorder import TrialRecorder
from labkit.study.scheduler import DeadlineRule
from labkit.study.trial import StopRequest, TrialDevices, TrialError, TrialSpec
from labkit.study.trial_loop import run_trial

PROTOCOL = load_protocol(bundled_protocol("mullen2021"))
MS = 1_000_000
PER_TICK = (
    CONTROL_TICK,
    JOYSTICK,
    "/robot/state",
    BELIEF,
    "/autonomy/assistance",
    "/autonomy/criticality",
)


class SteeringHand:
    """A joystick twin: full deflection toward the true goal; faults on request."""

    source = "simulated"

    def __init__(
        self,
        robot,
        task,
        *,
        unplug_at: int | None = None,
        unplug_for: int | None = None,
        raise_at: int | None = None,
        on_read=None,
        stop_at: int | None = None,
    ) -> None:
        self.robot, self.task = robot, task
        self.map = JoystickMapping.from_protocol(
            PROTOCOL.joystick, task.state, PROTOCOL.autonomy.max_speed
        )
        self.unplug_at, self.raise_at, self.on_read = unplug_at, raise_at, on_read
        self.unplug_for = unplug_for
        self.stop_at = stop_at
        self.reads = 0

    def connect(self) -> None: ...

    def close(self) -> None: ...

    def read(self) -> JoystickReading:
        n = self.reads
        self.reads += 1
        if self.on_read is not None:
            self.on_read(n)
        if n == self.raise_at:
            raise RuntimeError("the joystick driver crashed")
        if (
            self.unplug_at is not None
            and n >= self.unplug_at
            and (self.unplug_for is None or n < self.unplug_at + self.unplug_for)
        ):
            return JoystickReading((0.0,) * self.map.n_axes, (), connected=False)
        st = self.robot.state()
        s = self.task.state_from_pose(st.pose.position, st.pose.orientation)
        v = self.task.final_target() - s
        norm = float(np.linalg.norm(v))
        v = v / norm * PROTOCOL.autonomy.max_speed if norm > 0 else v
        # Quantise like a real stick, so a held direction repeats the same reading.
        axes = tuple(round(a, 2) for a in self.map.axes_for(v))
        stop = self.stop_at is not None and n >= self.stop_at
        return JoystickReading(axes, self.map.buttons_for(stop_pressed=stop))


def _trial(
    tmp_path: Path,
    task_id="sorting",
    condition_id="ar_haptic",
    *,
    seed=1,
    clock=None,
    name="t.mcap",
    hand_kwargs=None,
    validate=False,
    **run_kwargs,
):
    clock = clock or VirtualClock()
    meta = dict(
        study="s",
        participant="P01",
        session=1,
        condition=condition_id,
        task=task_id,
        trial=1,
        protocol_sha256="0" * 64,
        seed=seed,
    )
    task = PROTOCOL.task(task_id)
    spec_kwargs = {k: run_kwargs.pop(k) for k in ("time_limit_s", "end_at_goal") if k in run_kwargs}
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock, seed=seed) as band,
        SimulatedHeadset() as headset,
    ):
        hand = SteeringHand(robot, task, **(hand_kwargs or {}))
        devices = TrialDevices(robot, joystick=hand, wristband=band, ar_sink=headset)
        spec = TrialSpec(PROTOCOL, task_id, condition_id, seed=seed, **spec_kwargs)
        with TrialRecorder(tmp_path / name, metadata=meta, validate=validate) as recorder:
            result = run_trial(spec, devices, recorder, clock, close_recorder=True, **run_kwargs)
        stopped = robot.state().stopped
    return result, tmp_path / name, stopped


def _messages(path: Path) -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (c.topic, m.log_time, m.data)
            for _, c, m in make_reader(f).iter_messages(log_time_order=False)
        ]


@pytest.mark.slow
def test_a_trial_reaches_its_goal_and_records_every_tick(tmp_path: Path) -> None:
    result, path, stopped = _trial(tmp_path)
    assert result.end_reason == "goal_reached" and not result.aborted
    assert stopped
    assert result.metrics["final_belief_true_goal"] > 0.9
    assert result.metrics["distance_to_goal_m"] <= PROTOCOL.task("sorting").tolerance
    messages = _messages(path)
    counts = Counter(t for t, _, _ in messages)
    for topic in PER_TICK:  # no decimation
        assert counts[topic] == result.ticks, topic
    # Every required topic has messages, but the event-driven ones (the live headset's echoes
    # and calibration: no live server here) need only be declared.
    assert {t for t in required_topics(["ar", "haptic"]) if not CHANNELS[t].event_driven} <= set(
        counts
    )
    assert counts[GUI_STATE] == 0  # not this condition's channel
    # Frame-rate streams: AR at 30 Hz, the distractor at 60 Hz (±1 frame).
    assert abs(counts[AR_SCENE] - 1 - result.duration_s * 30) <= 2
    assert abs(counts[DISTRACTOR_FRAME] - result.duration_s * 60) <= 2
    assert result.recording.message_counts == {
        t: counts.get(t, 0) for t in result.recording.message_counts
    }
    by_topic: dict[str, list[int]] = defaultdict(list)
    for topic, log_time, _ in messages:
        by_topic[topic].append(log_time)
    for topic, times in by_topic.items():
        assert times == sorted(times), f"{topic} log times go backwards"
    ticks = by_topic[CONTROL_TICK]
    assert ticks == [result.start_ns + k * MS for k in range(result.ticks)]
    events = [orjson.loads(d) for t, _, d in messages if t == TRIAL_EVENTS]
    assert [e["event"] for e in events] == ["start", "end"]
    # The file shows that the robot was stopped at the end, after the last tick, and at rest.
    robot = events[-1]["data"]["robot"]
    assert robot["stopped"] is True and robot["stop_time_ns"] >= ticks[-1]


@pytest.mark.slow
def test_the_next_trial_on_the_same_robot_starts_without_the_last_ones_stop(tmp_path: Path) -> None:
    # A session runs its trials on one robot: the stop that ended a trial belongs to that
    # trial's end event, not to a fault at the start of the next one.
    clock = VirtualClock()
    task = PROTOCOL.task("sorting")
    with make_robot("sim", clock=clock) as robot, SimulatedWristband(clock, seed=1) as band:
        devices = TrialDevices(robot, joystick=SteeringHand(robot, task), wristband=band)
        for name in ("first.mcap", "second.mcap"):
            spec = TrialSpec(PROTOCOL, "sorting", "haptic", seed=1)
            meta = dict(
                study="s",
                participant="P01",
                session=1,
                condition="haptic",
                task="sorting",
                trial=1,
                protocol_sha256="0" * 64,
                seed=1,
            )
            with TrialRecorder(tmp_path / name, metadata=meta) as recorder:
                run_trial(spec, devices, recorder, clock, close_recorder=True)
    files = {name: _messages(tmp_path / name) for name in ("first.mcap", "second.mcap")}
    for name, messages in files.items():
        faults = [
            f["code"]
            for t, _, d in messages
            if t == DEVICE_STATUS
            for f in orjson.loads(d).get("faults", [])
        ]
        assert "stop" not in faults, (name, faults)
    for messages in files.values():
        end = [orjson.loads(d) for t, _, d in messages if t == TRIAL_EVENTS][-1]
        assert end["event"] == "end" and end["data"]["robot"]["stopped"] is True


@pytest.mark.slow
def test_every_recorded_payload_validates(tmp_path: Path) -> None:
    result, path, _ = _trial(tmp_path, "avoiding", "ar_haptic", time_limit_s=1.5)
    seen: Counter = Counter()
    for topic, _, data in _messages(path):
        # Validate each kind of message, a few of each (the AR frames are large).
        if seen[topic] < 50 or topic in (PROMPT, TRIAL_EVENTS, DEVICE_STATUS):
            validate_message(topic, orjson.loads(data))
        seen[topic] += 1
    assert seen[CONTROL_TICK] == result.ticks


@pytest.mark.slow
def test_a_seeded_virtual_run_reproduces_its_stream_exactly(tmp_path: Path) -> None:
    a, path_a, _ = _trial(tmp_path, "forgetting", "ar_haptic", name="a.mcap", time_limit_s=4)
    b, path_b, _ = _trial(tmp_path, "forgetting", "ar_haptic", name="b.mcap", time_limit_s=4)
    assert _messages(path_a) == _messages(path_b)
    assert a.metrics == b.metrics
    _, path_c, _ = _trial(
        tmp_path, "forgetting", "ar_haptic", name="c.mcap", seed=2, time_limit_s=4
    )
    assert _messages(path_c) != _messages(path_a)  # the seed reaches the distractor and band


@pytest.mark.slow
def test_forgetting_resets_the_belief_and_is_recorded(tmp_path: Path) -> None:
    result, path, _ = _trial(tmp_path, "forgetting", "haptic")
    assert result.metrics["forgetting_applied"]
    messages = _messages(path)
    events = [orjson.loads(d) for t, _, d in messages if t == TRIAL_EVENTS]
    assert [e["event"] for e in events] == ["start", "forgetting", "end"]
    at = events[1]["tick"]
    beliefs = [orjson.loads(d) for t, _, d in messages if t == BELIEF]
    assert beliefs[at].get("reset") is True
    prior = PROTOCOL.task("forgetting").prior
    before = beliefs[at - 1]["belief"]
    assert max(before) > 2 * max(prior)  # it had learned something before the reset
    assert np.allclose(beliefs[at]["belief"], prior, atol=0.05)


@pytest.mark.slow
def test_moving_goals_follow_the_robot(tmp_path: Path) -> None:
    _, path, _ = _trial(tmp_path, "avoiding", "ar", time_limit_s=3)
    beliefs = [orjson.loads(d) for t, _, d in _messages(path) if t == BELIEF]
    first, last = np.array(beliefs[0]["targets"]), np.array(beliefs[-1]["targets"])
    assert first.shape == (4, 3) and not np.allclose(first, last)


@pytest.mark.slow
def test_prompt_decisions_are_recorded_without_a_haptic_channel(tmp_path: Path) -> None:
    result, path, _ = _trial(tmp_path, "placing", "gui", time_limit_s=20)
    prompts = [orjson.loads(d) for t, _, d in _messages(path) if t == PROMPT]
    # Decided and recorded, but no prompt reached the participant: none is counted.
    assert prompts and result.metrics["prompt_count"] == 0
    assert all(
        p["event"] == "decided" and p["delivered"] is False and p["pattern"] is None
        for p in prompts
    )


def test_time_limit_and_experimenter_stop(tmp_path: Path) -> None:
    result, _, _ = _trial(tmp_path, "sorting", "gui", time_limit_s=0.5, name="a.mcap")
    assert result.end_reason == "time_limit" and result.ticks == 501
    stop = StopRequest()
    result, _, stopped = _trial(
        tmp_path,
        "sorting",
        "gui",
        name="b.mcap",
        stop=stop,
        hand_kwargs={"on_read": lambda n: n == 300 and stop.set("experimenter pressed s")},
    )
    assert result.end_reason == "experimenter" and result.ticks == 301
    assert result.detail == "experimenter pressed s" and stopped


def test_a_withdrawal_stop_aborts_the_trial_stops_the_robot_and_says_so_in_the_file(
    tmp_path: Path,
) -> None:
    # A stop request from another command carries its end reason into the trial's end event.
    stop = StopRequest()
    result, path, stopped = _trial(
        tmp_path,
        "sorting",
        "gui",
        stop=stop,
        hand_kwargs={
            "on_read": lambda n: n == 300 and stop.set("participant withdrawn: x", "withdrawn")
        },
    )
    assert result.end_reason == "withdrawn" and result.aborted and stopped
    events = [orjson.loads(d) for t, _, d in _messages(path) if t == TRIAL_EVENTS]
    assert events[-1]["event"] == "abort"
    assert events[-1]["data"]["end_reason"] == "withdrawn"
    with pytest.raises(ValueError, match="end_reason must be one of"):
        StopRequest().set("a typo", "withdrew")


def test_the_stop_button_aborts_the_trial_and_stops_the_robot(tmp_path: Path) -> None:
    # Observed: the stop button (Esc on the keyboard fallback) ended the trial as complete.
    result, path, stopped = _trial(tmp_path, "sorting", "gui", hand_kwargs={"stop_at": 400})
    assert result.end_reason == "stop_button" and result.aborted and stopped
    assert result.ticks == 400
    events = [orjson.loads(d) for t, _, d in _messages(path) if t == TRIAL_EVENTS]
    assert events[-1]["event"] == "abort"
    assert events[-1]["data"]["end_reason"] == "stop_button"


def test_stop_from_another_thread_under_the_wall_clock(tmp_path: Path) -> None:
    stop = StopRequest()
    timer = threading.Timer(0.3, stop.set, args=("from the terminal",))

    def start_timer(n: int) -> None:
        if n == 0:  # 0.3 s after the first tick
            timer.start()

    try:
        # This test is about the stop request: tolerate any stall of a loaded CI machine.
        lenient = DeadlineRule(max_late=10**6, hard_limit_ns=10**10)
        result, path, stopped = _trial(
            tmp_path,
            "sorting",
            "ar",
            clock=WallClock(),
            stop=stop,
            end_at_goal=False,
            deadline_rule=lenient,
            hand_kwargs={"on_read": start_timer},
        )
    finally:
        timer.cancel()
    assert result.end_reason == "experimenter" and stopped
    # At least 0.3 s of 1 ms grid points passed: each one ran or was skipped after a stall.
    assert 299 <= result.ticks + result.lateness["skipped"] < 5000
    assert result.lateness["ticks"] == result.ticks
    ticks = [orjson.loads(d) for t, _, d in _messages(path) if t == CONTROL_TICK]
    assert all(t["lateness_ns"] >= 0 and "compute_ns" in t for t in ticks)


def test_lost_joystick_stops_the_robot_and_records_a_fault(tmp_path: Path) -> None:
    result, path, stopped = _trial(
        tmp_path, "sorting", "ar", hand_kwargs={"unplug_at": 250}, joystick_timeout_s=2.0
    )
    assert result.end_reason == "joystick_lost" and result.aborted and stopped
    assert result.ticks == 250 + 2000
    messages = _messages(path)
    faults = [orjson.loads(d) for t, _, d in messages if t == DEVICE_STATUS]
    assert any(f["device"] == "joystick" and f["status"] == "disconnected" for f in faults)
    assert [orjson.loads(d)["event"] for t, _, d in messages if t == TRIAL_EVENTS] == [
        "start",
        "pause",
        "abort",
    ]
    states = [orjson.loads(d) for t, _, d in messages if t == "/robot/state"]
    # Not one command reached the robot after the disconnect.
    assert all(s["position_m"] == states[250]["position_m"] for s in states[250:])
    assert {s["safety"] for s in states[250:]} == {"stopped"}


@pytest.mark.slow
def test_a_reconnected_joystick_resumes_the_trial(tmp_path: Path) -> None:
    result, path, _ = _trial(
        tmp_path, "sorting", "ar", hand_kwargs={"unplug_at": 250, "unplug_for": 300}
    )
    assert result.end_reason == "goal_reached" and not result.aborted
    messages = _messages(path)
    events = [orjson.loads(d) for t, _, d in messages if t == TRIAL_EVENTS]
    assert [(e["event"], e.get("tick")) for e in events[:3]] == [
        ("start", 0),
        ("pause", 250),
        ("resume", 550),
    ]
    joystick = [orjson.loads(d) for t, _, d in messages if t == JOYSTICK]
    assert [j.get("connected", True) for j in joystick[249:552:50]] == [
        True,
        False,
        False,
        False,
        False,
        False,
        False,
    ]
    assert len(joystick) == result.ticks  # every tick recorded through the pause


@pytest.mark.slow
def test_an_exception_stops_the_robot_and_reaches_the_caller(tmp_path: Path) -> None:
    clock = VirtualClock()
    task = PROTOCOL.task("sorting")
    meta = dict(
        study="s",
        participant="P01",
        session=1,
        condition="haptic",
        task="sorting",
        trial=1,
        protocol_sha256="0" * 64,
        seed=1,
    )
    with make_robot("sim", clock=clock) as robot, SimulatedWristband(clock) as band:
        hand = SteeringHand(robot, task, raise_at=400)
        with (
            pytest.raises(RuntimeError, match="joystick driver crashed"),
            TrialRecorder(tmp_path / "x.mcap", metadata=meta) as recorder,
        ):
            run_trial(
                TrialSpec(PROTOCOL, "sorting", "haptic"),
                TrialDevices(robot, joystick=hand, wristband=band),
                recorder,
                clock,
            )
        assert robot.state().stopped
        # The retry on the same robot: its file starts without the crashed trial's stops.
        with TrialRecorder(tmp_path / "retry.mcap", metadata=meta) as recorder:
            run_trial(
                TrialSpec(PROTOCOL, "sorting", "haptic"),
                TrialDevices(robot, joystick=SteeringHand(robot, task), wristband=band),
                recorder,
                clock,
            )
    events = [orjson.loads(d) for t, _, d in _messages(tmp_path / "x.mcap") if t == TRIAL_EVENTS]
    assert events[-1]["event"] == "abort" and "RuntimeError" in events[-1]["detail"]
    assert events[-1]["data"]["robot"]["stopped"] is True  # the file shows the stop
    counts = Counter(t for t, _, _ in _messages(tmp_path / "x.mcap"))
    assert counts[CONTROL_TICK] == 400  # everything before the failure is kept
    retry = [
        f["code"]
        for t, _, d in _messages(tmp_path / "retry.mcap")
        if t == DEVICE_STATUS
        for f in orjson.loads(d).get("faults", [])
    ]
    assert "stop" not in retry, retry


class StallingClock:
    """A wall-like clock that stalls on chosen ticks (the OS taking the CPU away)."""

    virtual = False

    def __init__(self, stall_every: int, stall_ns: int) -> None:
        self.anchor_utc_ns = 1_700_000_000 * 10**9
        self._now = self.anchor_utc_ns
        self._n = 0
        self._every, self._stall = stall_every, stall_ns

    def now_ns(self) -> int:
        return self._now

    def sleep_until(self, t_ns: int) -> None:
        self._n += 1
        self._now = max(self._now, t_ns) + (self._stall if self._n % self._every == 0 else 0)


def test_persistent_deadline_misses_stop_the_robot(tmp_path: Path) -> None:
    clock = StallingClock(stall_every=40, stall_ns=4 * MS)
    result, path, stopped = _trial(
        tmp_path,
        "sorting",
        "ar",
        clock=clock,
        deadline_rule=DeadlineRule(margin_ns=2 * MS, max_late=5),
    )
    assert result.end_reason == "deadline_missed" and result.aborted and stopped
    assert "within 1000 ms" in result.detail
    assert result.lateness["skipped"] > 0
    faults = [orjson.loads(d) for t, _, d in _messages(path) if t == DEVICE_STATUS]
    assert any(f["device"] == "controller" and f["status"] == "fault" for f in faults)


@pytest.mark.slow
def test_isolated_stalls_do_not_end_a_trial(tmp_path: Path) -> None:
    clock = StallingClock(stall_every=1500, stall_ns=15 * MS)
    result, _, _ = _trial(tmp_path, "sorting", "ar", clock=clock, time_limit_s=4)
    assert result.end_reason == "time_limit"
    assert result.lateness["max_ns"] == 15 * MS


def test_haptic_condition_without_wristband_is_refused(tmp_path: Path) -> None:
    clock = VirtualClock()
    with make_robot("sim", clock=clock) as robot:
        hand = SteeringHand(robot, PROTOCOL.task("sorting"))
        with pytest.raises(TrialError, match="no wristband"):
            run_trial(
                TrialSpec(PROTOCOL, "sorting", "haptic"),
                TrialDevices(robot, joystick=hand),
                None,
                clock,
            )  # type: ignore[arg-type]
        with pytest.raises(TrialError, match="needs a participant"):
            run_trial(TrialSpec(PROTOCOL, "sorting", "ar"), TrialDevices(robot), None, clock)


def test_core_topics_are_present_in_every_condition(tmp_path: Path) -> None:
    for condition in PROTOCOL.conditions:
        _, path, _ = _trial(
            tmp_path, "sorting", condition.id, name=f"{condition.id}.mcap", time_limit_s=0.3
        )
        topics = {t for t, _, _ in _messages(path)}
        assert CORE_TOPICS - {PROMPT} <= topics, condition.id
        assert (GUI_STATE in topics) == condition.has("gui")
        assert (AR_SCENE in topics) == condition.has("ar")


class _StopAfterFrames:
    """A screen process, seen by the loop, that asks for the trial's end once ``n`` frames
    and ``n`` GUI views have passed (events, not a duration: a loaded machine is slower)."""

    def __init__(self, screen, stop: StopRequest, n: int) -> None:
        self._screen, self._stop, self._n = screen, stop, n
        self.frames = self.views = 0

    def start_trial(self, *names) -> None:
        self._screen.start_trial(*names)

    def poll(self):
        messages = self._screen.poll()
        self.frames += sum(m.frame is not None for m in messages)
        self._check()
        return messages

    def show_gui(self, view) -> None:
        self._screen.show_gui(view)
        self.views += 1
        self._check()

    def stop(self):
        return self._screen.stop()

    def show_robot_scene(self, scene) -> None:
        self._screen.show_robot_scene(scene)

    def show_robot(self, xyz) -> None:
        self._screen.show_robot(xyz)

    def _check(self) -> None:
        if self.frames >= self._n and self.views >= self._n:
            self._stop.set("enough frames")


@pytest.mark.slow
def test_an_external_screen_process_is_started_polled_and_recorded(tmp_path: Path) -> None:
    from labkit.devices.distractor.process import ScreenProcess, ScreenSpec
    from labkit.study.distractor_drivers import distractor_config

    clock = WallClock()
    spec = ScreenSpec(
        seed=1,
        gui_channel=True,
        video_driver="dummy",
        config=distractor_config(PROTOCOL.distractor),
    )
    meta = dict(
        study="s",
        participant="P01",
        session=1,
        condition="gui",
        task="sorting",
        trial=1,
        protocol_sha256="0" * 64,
        seed=1,
    )
    lenient = DeadlineRule(max_late=10**6, hard_limit_ns=10**10)
    stop = StopRequest()
    with (
        ScreenProcess(spec, clock) as process,
        make_robot("sim", clock=clock) as robot,
        TrialRecorder(tmp_path / "s.mcap", metadata=meta) as recorder,
    ):
        hand = SteeringHand(robot, PROTOCOL.task("sorting"))
        screen = _StopAfterFrames(process, stop, 5)
        # The time limit is only a generous deadline: the trial ends once 5 frames came back.
        result = run_trial(
            TrialSpec(PROTOCOL, "sorting", "gui", seed=1, time_limit_s=120, end_at_goal=False),
            TrialDevices(robot, joystick=hand, screen=screen, gui_screen=screen.show_gui),
            recorder,
            clock,
            deadline_rule=lenient,
            close_recorder=True,
            stop=stop,
        )
    counts = Counter(t for t, _, _ in _messages(tmp_path / "s.mcap"))
    assert result.end_reason == "experimenter", result.end_reason
    # Every frame the loop polled is recorded, and every GUI view it drew (how many a
    # second the screen draws is `labkit bench screen`'s).
    assert counts[DISTRACTOR_FRAME] >= screen.frames >= 5, counts
    assert counts[GUI_STATE] == screen.views >= 5, counts
    scores = [
        orjson.loads(d) for t, _, d in _messages(tmp_path / "s.mcap") if t == "/distractor/score"
    ]
    assert scores and scores[-1]["final"] is True

"""Feedback channels: a condition enables exactly its channels; AR, GUI and haptic payloads."""

from __future__ import annotations

import itertools
from collections import Counter

import numpy as np
import pytest

from labkit.autonomy import SharedAutonomy
from labkit.channels import (
    AR_SCENE,
    CHANNELS,
    CONDITION_TOPICS,
    DEVICE_STATUS,
    GUI_STATE,
    PROMPT,
    TF,
    validate_message,
)
from labkit.clock import VirtualClock
from labkit.devices.ar_sink import SimulatedHeadset
from labkit.devices.wristband import SimulatedWristband
from labkit.feedback import (
    CHANNEL_TYPES,
    FeedbackContext,
    FeedbackError,
    FeedbackStack,
    PromptLog,
    build_scene_update,
)
from labkit.feedback.ar import belief_colour
from labkit.protocol.model import bundled_protocol, load_protocol

MS = 1_000_000
PROTOCOL = load_protocol(bundled_protocol("mullen2021"))


class Collector:
    """A recorder's ``write`` that keeps the messages and validates each against its schema."""

    def __init__(self) -> None:
        self.messages: list[tuple[str, int, dict]] = []

    def __call__(self, topic: str, log_time_ns: int, payload: dict) -> None:
        # AR frames are large and slow to validate: every 10th, which covers every shape.
        if topic != AR_SCENE or sum(t == AR_SCENE for t, _, _ in self.messages[-400:]) % 10 == 0:
            validate_message(topic, payload)
        self.messages.append((topic, log_time_ns, payload))

    def topics(self) -> Counter:
        return Counter(t for t, _, _ in self.messages)

    def on(self, topic: str) -> list[dict]:
        return [p for t, _, p in self.messages if t == topic]


def _run(
    channel_ids,
    task_id="placing",
    seconds=3.0,
    *,
    wristband_kwargs=None,
    keeps_frames=True,
    with_headset=True,
    shown=None,
):
    """Drive a condition's stack with a real SharedAutonomy for ``seconds`` at 1 kHz
    (``shown``, a list, gets the AR channel's shown belief after every tick)."""
    task = PROTOCOL.task(task_id)
    clock = VirtualClock()
    write = Collector()
    headset = SimulatedHeadset()
    headset.connect()
    band = SimulatedWristband(clock, seed=3, **(wristband_kwargs or {}))
    band.connect()
    screen_views = []
    params = PROTOCOL.autonomy.shared_autonomy_kwargs()
    params["sigma"] = -np.inf  # every tick critical: prompts every refractory period
    params["refractory_s"] = 2.0
    sa = SharedAutonomy(
        task.goals_at(0.0, task.start_state), prompts=task.prompt_array, prior=task.prior, **params
    )
    stack = FeedbackStack.from_ids(channel_ids)
    ctx = FeedbackContext.for_task(
        task,
        PROTOCOL.feedback,
        write=write,
        clock=clock,
        targets=lambda: sa.goals,
        start_ns=clock.now_ns(),
        ar_sink=headset if with_headset else None,
        wristband=band,
        screen=screen_views.append,
        keeps_frames=keeps_frames,
    )
    log = PromptLog(task.prompt_ids, ctx.prompt_patterns, delivered=stack.delivers_prompts)
    stack.start(ctx)
    s = task.start_state.copy()
    a_h = np.zeros(task.dim)
    a_h[2] = 0.1
    for i in range(int(seconds * 1000)):
        t_ns = clock.now_ns()
        tick = sa.step(i / 1000, s, a_h)
        s = s + tick.a / 1000
        if tick.prompt is not None:
            write(PROMPT, t_ns, log.decision(i, tick.prompt, tick.information_gain))
        stack.on_tick(i, tick, s, t_ns)
        if shown is not None:
            shown.append(stack.get("ar").shown_belief.tobytes())
        clock.advance(MS)
    stack.stop()
    return write, headset, band, screen_views, stack


CONDITIONS = [c.channels for c in PROTOCOL.conditions]


# labkit's own channels (a plugin channel installed beside them has tests of its own).
ALL_SUBSETS = [c for k in range(4) for c in itertools.combinations(sorted(CONDITION_TOPICS), k)]


@pytest.mark.parametrize("ids", ALL_SUBSETS, ids=lambda c: "+".join(c) or "none")
def test_a_condition_enables_exactly_its_channels(ids: tuple[str, ...]) -> None:
    channels = set(ids)
    write, headset, band, screen_views, stack = _run(ids, seconds=2.1)
    assert set(stack.ids) == channels
    topics = set(write.topics())
    for cid, extra in CONDITION_TOPICS.items():
        for topic in extra:
            if CHANNELS[topic].event_driven:  # the headset's echoes: only with a live server
                assert topic not in topics
                continue
            assert (topic in topics) == (cid in channels), (cid, topic)
    assert (headset.frames_received > 0) == ("ar" in channels)
    assert bool(screen_views) == ("gui" in channels)  # no inference on the screen otherwise
    assert bool(band.played) == ("haptic" in channels)
    # The decisions are recorded in every condition; delivered only with the haptic channel.
    decided = [p for p in write.on(PROMPT) if p["event"] == "decided"]
    assert decided, "sigma = -inf makes every refractory period end in a prompt"
    assert {p["delivered"] for p in decided} == {"haptic" in channels}


def test_protocol_conditions_build_their_stacks() -> None:
    for condition in PROTOCOL.conditions:
        assert FeedbackStack.from_ids(condition.channels).ids == condition.channels


def test_unknown_channel_is_refused() -> None:
    with pytest.raises(FeedbackError, match="unknown feedback channel 'vr'"):
        FeedbackStack.from_ids(["ar", "vr"])
    with pytest.raises(FeedbackError, match="at most once"):
        FeedbackStack([CHANNEL_TYPES["ar"](), CHANNEL_TYPES["ar"]()])


def test_ar_frames_at_the_frame_rate_with_alpha_equal_to_belief() -> None:
    write, headset, *_ = _run(["ar"], seconds=2.0)
    frames = [(t, p) for topic, t, p in write.messages if topic == AR_SCENE]
    live = [(t, p) for t, p in frames if p["entities"]]
    assert len(live) == 60  # 30 Hz over 2 s
    assert frames[-1][1]["deletions"][0]["type"] == 1  # the scene is cleared at the end
    gaps = {b - a for (a, _), (b, _) in itertools.pairwise(live)}
    assert gaps <= {33 * MS, 34 * MS}
    last = live[-1][1]
    assert [e["id"] for e in last["entities"]] == [
        f"goal/{g}" for g in PROTOCOL.task("placing").goal_ids
    ]
    beliefs = [float(e["metadata"][1]["value"]) for e in last["entities"]]
    assert sum(beliefs) == pytest.approx(1.0, abs=1e-4)
    for entity, b in zip(last["entities"], beliefs, strict=True):
        assert len(entity["spheres"]) == 5 and len(entity["arrows"]) == 5  # 6-D: orientation
        assert [s["color"]["a"] for s in entity["spheres"]] == pytest.approx([b] * 5, abs=1e-6)
    assert headset.latest is frames[-1][1]


def test_ar_frames_nobody_keeps_are_paced_and_counted_but_not_written() -> None:
    # A recorder that keeps no frame (a power analysis's): with no headset, the channel shows
    # the same belief at the same ticks and counts the same frames, but writes none of them
    # (the scene is still cleared at the end); with a headset, it gets every frame.
    kept_shown: list[bytes] = []
    quiet_shown: list[bytes] = []
    write, headset, _, _, kept = _run(["ar"], seconds=2.0, shown=kept_shown)
    quiet_write, _, _, _, quiet = _run(
        ["ar"], seconds=2.0, keeps_frames=False, with_headset=False, shown=quiet_shown
    )
    assert quiet_shown == kept_shown and len(kept_shown) == 2000
    assert quiet.get("ar").frames == kept.get("ar").frames == 60
    assert write.topics()[AR_SCENE] == 61 and headset.latest is not None
    assert write.topics()[TF] == 60 and TF not in quiet_write.topics()
    assert quiet_write.topics()[AR_SCENE] == 1
    assert quiet_write.on(AR_SCENE)[0]["deletions"][0]["type"] == 1
    seen_write, seen, _, _, _ = _run(["ar"], seconds=2.0, keeps_frames=False)
    assert seen.frames_received == headset.frames_received == 60 + 1  # and the clearing one
    assert seen.latest == headset.latest
    assert seen_write.topics()[AR_SCENE] == 1 and TF not in seen_write.topics()


def test_ar_waypoints_start_at_the_end_effector_and_end_at_the_goal() -> None:
    effector = np.array([0.3, 0.1, 0.5, 0.0, 0.0, 0.0])
    goals = np.array([[0.45, -0.5, 0.65, 0.1, 0.0, 0.0], [0.45, -0.65, 0.19, 0.0, 0.2, 0.0]])
    frame = build_scene_update(
        0,
        effector,
        goals,
        np.array([0.9, 0.1]),
        ("a", "b"),
        orientation=True,
        orientation_weight=0.1,
    )
    validate_message(AR_SCENE, frame)
    for entity, goal in zip(frame["entities"], goals, strict=True):
        first = entity["spheres"][0]["pose"]["position"]
        last = entity["spheres"][-1]["pose"]["position"]
        assert [first["x"], first["y"], first["z"]] == pytest.approx(effector[:3].tolist())
        assert [last["x"], last["y"], last["z"]] == pytest.approx(goal[:3].tolist())
        q = entity["arrows"][-1]["pose"]["orientation"]
        # The goal's rotation vector is goal[3:] / orientation_weight: angle 1 rad or 2 rad.
        angle = 2 * np.arccos(q["w"])
        assert angle == pytest.approx(np.linalg.norm(goal[3:]) / 0.1)
    none = build_scene_update(
        0, effector[:6], goals, np.array([0.5, 0.5]), ("a", "b"), orientation=False
    )
    assert all(e["arrows"] == [] for e in none["entities"])


def test_colour_runs_from_grey_to_orange_with_belief() -> None:
    b = np.linspace(0, 1, 11)
    rgba = belief_colour(b)
    assert np.allclose(rgba[:, 3], b)
    assert np.all(np.diff(rgba[:, 0]) > 0) and np.all(np.diff(rgba[:, 2]) < 0)  # more orange
    # Linear in b: the midpoint colour is the mean of the ends.
    assert np.allclose(rgba[5, :3], (rgba[0, :3] + rgba[10, :3]) / 2)


def test_gui_alert_follows_criticality_and_is_recorded() -> None:
    write, _, _, views, _ = _run(["gui"], seconds=1.0)
    states = write.on(GUI_STATE)
    assert len(states) == 30 == len(views)
    assert all(s["alert"] and s["alert_text"] for s in states)  # sigma = -inf: always critical
    assert views[-1].goal_names == PROTOCOL.task("placing").goal_names
    assert states[-1]["goal_ids"] == PROTOCOL.task("placing").goal_ids


def test_haptic_records_ack_and_latency_for_every_prompt() -> None:
    write, _, band, _, _ = _run(["haptic"], seconds=7.0)
    prompts = write.on(PROMPT)
    decided = [p for p in prompts if p["event"] == "decided"]
    acked = [p for p in prompts if p["event"] == "acknowledged"]
    assert len(decided) >= 3  # refractory_s of the protocol between prompts
    assert [p["seq"] for p in acked] == [p["seq"] for p in decided]
    for d, a in zip(decided, acked, strict=True):
        assert a["prompt_id"] == d["prompt_id"] and a["pattern"] == d["pattern"]
        assert d["pattern"].startswith("squeeze+")
        assert a["ack"] is True and 2 * MS < a["ack_latency_ns"] < 100 * MS
        assert a["tick"] - d["tick"] == pytest.approx(a["ack_latency_ns"] / MS, abs=1.01)
    assert len(band.played) == len(decided)
    assert (
        band.played[0].duration_s
        == PROTOCOL.feedback.haptic_squeeze_s + PROTOCOL.feedback.haptic_pattern_s
    )


def test_haptic_latencies_are_seeded() -> None:
    lat = [
        [
            p["ack_latency_ns"]
            for p in _run(["haptic"], seconds=5.0)[0].on(PROMPT)
            if p["event"] == "acknowledged"
        ]
        for _ in range(2)
    ]
    assert lat[0] == lat[1] and len(set(lat[0])) > 1


def test_lost_commands_are_recorded_as_failed() -> None:
    write, *_ = _run(["haptic"], seconds=4.0, wristband_kwargs={"drop_probability": 1.0})
    prompts = write.on(PROMPT)
    assert [p["event"] for p in prompts if p["event"] != "decided"] == ["failed"] * sum(
        p["event"] == "decided" for p in prompts
    )
    assert any(f["code"] == "ack_timeout" for s in write.on(DEVICE_STATUS) for f in s["faults"])


def test_haptic_needs_a_wristband() -> None:
    task = PROTOCOL.task("sorting")
    ctx = FeedbackContext.for_task(
        task,
        PROTOCOL.feedback,
        write=Collector(),
        clock=VirtualClock(),
        targets=lambda: task.goals_at(0, None),
    )
    with pytest.raises(FeedbackError, match="needs a wristband"):
        FeedbackStack.from_ids(["haptic"]).start(ctx)


def test_the_participant_is_given_the_newest_cue_of_any_prompting_channel() -> None:
    from labkit.devices.views import HapticCue
    from labkit.feedback import FeedbackChannel

    class Cueing(FeedbackChannel):
        id = "cueing"
        delivers_prompts = True

        def start(self, ctx: FeedbackContext) -> None: ...

        def on_tick(self, index, tick, state, t_ns) -> None: ...

        def stop(self) -> None: ...

    class Showing(Cueing):
        id = "showing"
        delivers_prompts = False  # a cue of a channel that does not prompt is not a prompt

    def cue(onset_s: float) -> HapticCue:
        return HapticCue("up_down", np.zeros((2, 3)), onset_s=onset_s, duration_s=1.0)

    cueing, showing, haptic = Cueing(), Showing(), CHANNEL_TYPES["haptic"]()
    stack = FeedbackStack([cueing, showing, haptic])
    assert stack.delivers_prompts and stack.alerts and stack.last_cue() is None
    showing.last_cue = cue(9.0)
    assert stack.last_cue() is None
    cueing.last_cue, haptic.last_cue = cue(2.0), cue(1.0)
    assert stack.last_cue() is cueing.last_cue
    haptic.last_cue = cue(3.0)
    assert stack.last_cue() is haptic.last_cue
    assert not FeedbackStack([CHANNEL_TYPES["ar"]()]).alerts

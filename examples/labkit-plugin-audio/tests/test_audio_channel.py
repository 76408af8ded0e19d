"""The audio channel as labkit runs it: installed as a plugin, driven by the real inference, its
cues recorded against its own schema, read back from a real trial file, heard by the simulated
participant.

Run after ``pip install -e examples/labkit-plugin-audio`` (the entry point must be installed):
``python -m pytest examples/labkit-plugin-audio/tests -q``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import orjson
import pytest
from labkit_plugin_audio import AUDIO_CUE, AudioChannel, SimulatedSpeaker, SpeakerError
from mcap.reader import make_reader

from labkit import plugins
from labkit.autonomy import SharedAutonomy
from labkit.channels import PROMPT, MessageValidationError, channel, validate_message
from labkit.clock import VirtualClock
from labkit.feedback import FeedbackContext, FeedbackError, FeedbackStack, PromptLog, channel_type
from labkit.protocol.model import bundled_protocol, load_protocol, validate_protocol
from labkit.record.recorder import TrialRecorder

HERE = Path(__file__).resolve().parents[1]
DEMO = HERE / "protocols" / "audio-demo.yaml"
PROTOCOL = load_protocol(bundled_protocol("demo-quick"))
MS = 1_000_000


def test_the_entry_point_is_installed_beside_the_builtins() -> None:
    info = plugins.describe("channels", "audio")
    assert (info.package, info.module) == ("labkit-plugin-audio", "labkit_plugin_audio.channel")
    assert {"gui", "ar", "haptic", "audio"} <= set(plugins.names("channels"))
    assert channel_type("audio") is AudioChannel
    # Loading it registered its topic with labkit's channel registry, schema and all.
    assert channel(AUDIO_CUE.topic) == AUDIO_CUE
    assert AUDIO_CUE.schema["title"] == "labkit_plugin_audio.AudioCue"


def test_the_demo_protocol_validates() -> None:
    assert validate_protocol(DEMO) == []
    assert load_protocol(DEMO).condition("audio").channels == ("audio",)


def _drive(stack: FeedbackStack, write, seconds: float = 5.0):
    """Run ``stack`` under a real SharedAutonomy whose every tick is critical (1 kHz)."""
    task = PROTOCOL.task("placing")
    clock = VirtualClock()
    params = PROTOCOL.autonomy.shared_autonomy_kwargs()
    params["sigma"] = -np.inf  # every tick critical: a prompt every refractory period
    params["refractory_s"] = 2.0
    sa = SharedAutonomy(
        task.goals_at(0.0, task.start_state), prompts=task.prompt_array, prior=task.prior, **params
    )
    ctx = FeedbackContext.for_task(
        task,
        PROTOCOL.feedback,
        write=write,
        clock=clock,
        targets=lambda: sa.goals,
        start_ns=clock.now_ns(),
    )
    log = PromptLog(task.prompt_ids, ctx.prompt_patterns, delivered=stack.delivers_prompts)
    stack.start(ctx)
    s = task.start_state.copy()
    a_h = np.zeros(task.dim)
    a_h[2] = 0.1
    cues_seen = []
    for i in range(int(seconds * 1000)):
        t_ns = clock.now_ns()
        tick = sa.step(i / 1000, s, a_h)
        s = s + tick.a / 1000
        if tick.prompt is not None:
            write(PROMPT, t_ns, log.decision(i, tick.prompt, tick.information_gain))
        stack.on_tick(i, tick, s, t_ns)
        cues_seen.append((t_ns, stack.last_cue()))
        clock.advance(MS)
    stack.stop()
    return cues_seen


def test_each_prompt_is_played_recorded_and_heard_after_the_latency() -> None:
    messages: list[tuple[str, int, dict]] = []

    def write(topic: str, t_ns: int, payload: dict) -> None:
        validate_message(topic, payload)  # the plugin's own schema for /audio/cue
        messages.append((topic, t_ns, payload))

    stack = FeedbackStack.from_ids(["audio"])
    assert stack.delivers_prompts and stack.alerts
    cues_seen = _drive(stack, write)
    decided = [p for t, _, p in messages if t == PROMPT]
    cues = [(t, p) for topic, t, p in messages if topic == AUDIO_CUE.topic]
    assert decided and len(cues) == len(decided)
    assert {p["delivered"] for p in decided} == {True}
    assert [p["seq"] for _, p in cues] == list(range(len(cues)))
    audio = stack.get("audio")
    assert isinstance(audio, AudioChannel) and isinstance(audio.speaker, SimulatedSpeaker)
    assert [onset for *_, onset in audio.speaker.played] == [p["onset_ns"] for _, p in cues]
    latency_ns = audio.speaker.latency_ns
    for t_ns, payload in cues:
        assert payload["onset_ns"] == t_ns + latency_ns
        # The participant hears the cue from its onset on, not at the request.
        before = [cue for t, cue in cues_seen if t_ns <= t < payload["onset_ns"]]
        after = next(cue for t, cue in cues_seen if t >= payload["onset_ns"])
        assert all(c is None or c.onset_s * 1e9 < t_ns for c in before)
        assert after is not None and after.prompt_id == payload["prompt_id"]
    assert audio.speaker.stops == 1 and not audio.speaker.connected


def test_a_bad_payload_fails_the_plugin_schema() -> None:
    channel_type("audio")
    good = {
        "tick": 0,
        "seq": 0,
        "prompt_id": "up_down",
        "prompt_index": 0,
        "tones_hz": [880.0],
        "duration_s": 0.6,
        "onset_ns": 5,
    }
    validate_message(AUDIO_CUE.topic, good)
    with pytest.raises(MessageValidationError, match=r"labkit_plugin_audio\.AudioCue"):
        validate_message(AUDIO_CUE.topic, {**good, "tones_hz": [5.0]})


def test_the_speaker_twin_refuses_what_a_speaker_would() -> None:
    speaker = SimulatedSpeaker()
    with pytest.raises(SpeakerError, match="not connected"):
        speaker.play((440.0,), 0.5, 0)
    speaker.connect()
    with pytest.raises(SpeakerError, match="audible"):
        speaker.play((5.0,), 0.5, 0)
    with pytest.raises(SpeakerError, match="latency_s"):
        SimulatedSpeaker(latency_s=2.0)


def test_a_tick_before_start_is_refused() -> None:
    class Tick:
        prompt = 0

    with pytest.raises(FeedbackError, match="before start"):
        AudioChannel().on_tick(0, Tick(), np.zeros(3), 0)  # type: ignore[arg-type]


def test_a_trial_file_holds_the_cues_with_the_plugin_schema(tmp_path: Path) -> None:
    from labkit.feedback import recorded_topics

    path = tmp_path / "audio.mcap"
    meta = dict(
        study="s", participant="P01", session=1, condition="audio", task="placing", trial=1,
        protocol_sha256="0" * 64, seed=0,
    )  # fmt: skip
    with TrialRecorder(path, metadata=meta, topics=recorded_topics(["audio"])) as recorder:
        _drive(FeedbackStack.from_ids(["audio"]), recorder.write, seconds=3.0)
    with path.open("rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        schemas = {s.name: s for s in summary.schemas.values()}
        embedded = schemas["labkit_plugin_audio.AudioCue"].data
        payloads = [orjson.loads(m.data) for _, _, m in reader.iter_messages([AUDIO_CUE.topic])]
    shipped = (HERE / "labkit_plugin_audio" / "labkit_plugin_audio.AudioCue.json").read_bytes()
    assert embedded == shipped
    assert [p["seq"] for p in payloads] == list(range(len(payloads))) and payloads
    assert {p["prompt_id"] for p in payloads} <= set(PROTOCOL.task("placing").prompt_ids)


def test_the_cue_rate_measure_is_installed_and_counts_delivered_prompts() -> None:
    import pandas as pd
    from labkit_plugin_audio.measures import CUES_PER_MINUTE

    from labkit.record.measures import plugin_measures, trial_metrics

    info = plugins.describe("measures", "cues_per_minute")
    assert (info.package, info.module) == ("labkit-plugin-audio", "labkit_plugin_audio.measures")
    assert plugin_measures(["cues_per_minute"]) == [CUES_PER_MINUTE]
    # Two trials of 45 s: three prompts delivered (one not) in the first, none in the second.
    trials = pd.DataFrame(
        {
            "trial": [1, 2],
            "participant": "P01",
            "condition": "audio",
            "task": "sorting",
            "practice": False,
            "true_goal_index": 0,
            "end_s": 45.0,
        }
    )
    ticks = pd.DataFrame(
        {
            "trial": [1, 1, 2, 2],
            "t_s": [0.0, 44.0, 0.0, 44.0],
            "a_h_norm": 0.1,
            "critical": False,
            "belief_0": 0.6,
            "belief_1": 0.4,
        }
    )
    prompts = pd.DataFrame(
        {"trial": [1, 1, 1, 1], "t_s": [3.0, 10.0, 20.0, 30.0], "delivered": [1, 1, 0, 1]}
    )
    long = trial_metrics(
        trials, ticks, input_deadband=0.01, prompts=prompts, extra=[CUES_PER_MINUTE]
    )
    rate = long[long["measure"] == "cues_per_minute"].set_index("trial")["value"]
    assert rate.to_dict() == {1: pytest.approx(3 / 0.75), 2: 0.0}  # 4 and 0 per minute
    assert validate_protocol(DEMO) == []  # the demo's plan names it
    assert "cues_per_minute" in load_protocol(DEMO).analysis.measures

"""The wristband and AR-sink twins: the interface contract every driver of them must meet."""

from __future__ import annotations

import numpy as np
import pytest

from labkit.clock import VirtualClock
from labkit.devices.ar_sink import ARSink, ARSinkError, SimulatedHeadset
from labkit.devices.views import HapticCue
from labkit.devices.wristband import SimulatedWristband, Wristband, WristbandError

MS = 1_000_000


def _cue(duration_s: float = 3.0) -> HapticCue:
    return HapticCue("up_down", np.zeros((2, 3)), onset_s=0.0, duration_s=duration_s)


def _drain(clock: VirtualClock, band: Wristband, seconds: float) -> list:
    events = []
    for _ in range(int(seconds * 1000)):
        clock.advance(MS)
        events += band.poll()
    return events


WRISTBANDS = [lambda clock: SimulatedWristband(clock, seed=5)]
SINKS = [SimulatedHeadset]


@pytest.mark.parametrize("make", WRISTBANDS)
def test_wristband_acks_then_finishes_without_blocking(make) -> None:
    clock = VirtualClock()
    band = make(clock)
    assert not band.connected  # no I/O in __init__
    with band:
        assert band.connected
        t0 = clock.now_ns()
        cid = band.play(_cue(3.0))
        assert clock.now_ns() == t0  # play() returned at once
        assert band.pending == 1
        events = _drain(clock, band, 3.5)
    assert not band.connected
    kinds = [(e.kind, e.command_id) for e in events]
    assert kinds == [("ack", cid), ("finished", cid)]
    ack, done = events
    assert ack.latency_ns == ack.t_ns - t0 and 2 * MS < ack.latency_ns < 100 * MS
    assert done.t_ns - ack.t_ns == 3_000 * MS
    assert band.pending == 0


@pytest.mark.parametrize("make", WRISTBANDS)
def test_new_cue_preempts_the_playing_one(make) -> None:
    clock = VirtualClock()
    with make(clock) as band:
        first = band.play(_cue())
        _drain(clock, band, 0.5)
        second = band.play(_cue(1.0))
        events = _drain(clock, band, 4.0)
    assert [(e.kind, e.command_id) for e in events] == [
        ("preempted", first),
        ("ack", second),
        ("finished", second),
    ]


@pytest.mark.parametrize("make", WRISTBANDS)
def test_play_while_disconnected_raises(make) -> None:
    clock = VirtualClock()
    band = make(clock)
    with pytest.raises(WristbandError, match="not connected"):
        band.play(_cue())


def test_simulated_latency_is_seeded_and_faults_can_be_injected() -> None:
    def latencies(seed: int) -> list[int]:
        clock = VirtualClock()
        with SimulatedWristband(clock, seed=seed) as band:
            out = []
            for _ in range(5):
                band.play(_cue(0.1))
                out += [e.latency_ns for e in _drain(clock, band, 0.5) if e.kind == "ack"]
        return out

    assert latencies(1) == latencies(1) != latencies(2)
    clock = VirtualClock()
    with SimulatedWristband(clock) as band:
        band.inject_fault("heartbeat_lost")
        events = band.poll()
        assert [(e.kind, e.detail) for e in events] == [("fault", "heartbeat_lost")]
        assert not band.connected


@pytest.mark.parametrize("make", SINKS)
def test_ar_sink_contract(make) -> None:
    sink: ARSink = make()
    assert not sink.connected
    with pytest.raises(ARSinkError):
        sink.push({"deletions": [], "entities": []})
    with sink:
        sink.push({"deletions": [], "entities": []})
    assert not sink.connected


def test_simulated_headset_shows_the_latest_frame() -> None:
    with SimulatedHeadset() as headset:
        assert headset.seen_belief() is None
        for b in (0.2, 0.9):
            headset.push(
                {
                    "deletions": [],
                    "entities": [
                        {
                            "id": "goal/x",
                            "metadata": [
                                {"key": "goal_id", "value": "x"},
                                {"key": "belief", "value": str(b)},
                            ],
                        }
                    ],
                }
            )
        assert headset.seen_belief() == (0.9,) and headset.frames_received == 2


def test_a_belief_shown_alone_is_what_its_frame_would_have_shown() -> None:
    # Where no one keeps the frames (a design run) the AR channel hands the twin the belief
    # alone: the participant must see the same bits as from the frame's metadata, and a
    # frame pushed afterwards is read again.
    from labkit.feedback.ar import belief_as_shown, build_scene_update

    rng = np.random.default_rng(4)
    goals = np.zeros((4, 6))
    for belief in [rng.dirichlet(np.ones(4)) for _ in range(200)] + [
        np.array([1.2, -0.1, 1e-9, 0.4999995])
    ]:
        frame = build_scene_update(
            0, np.zeros(6), goals, belief, ("a", "b", "c", "d"), orientation=False
        )
        with SimulatedHeadset() as from_frame, SimulatedHeadset() as alone:
            from_frame.push(frame)
            alone.show_belief(belief_as_shown(belief))
            assert alone.seen_belief() == from_frame.seen_belief()
            alone.push(frame)
            assert alone.seen_belief() == from_frame.seen_belief()
            assert alone.frames_received == 2
    with pytest.raises(ARSinkError):
        SimulatedHeadset().show_belief((0.5,))  # not connected

"""SCHED_FIFO for wall-clock trials: applied where permitted, always undone, recorded."""

from __future__ import annotations

import os

import pytest

from labkit.study.realtime import LOOP_PRIORITY, realtime_available, realtime_priority


def _policy() -> int:
    return os.sched_getscheduler(0) & ~getattr(os, "SCHED_RESET_ON_FORK", 0)


def test_disabled_changes_nothing():
    before = _policy()
    with realtime_priority(False) as applied:
        assert applied is False
        assert _policy() == before


@pytest.mark.skipif(not realtime_available(), reason="this process may not use SCHED_FIFO")
def test_enabled_runs_the_block_under_fifo_and_restores_the_policy():
    with realtime_priority(True) as applied:
        assert applied is True
        assert _policy() == os.SCHED_FIFO
        assert os.sched_getparam(0).sched_priority == LOOP_PRIORITY
    assert _policy() == os.SCHED_OTHER


def test_a_wall_clock_trial_records_whether_it_ran_realtime(tmp_path):
    import orjson

    from labkit.channels import TRIAL_EVENTS
    from labkit.clock import WallClock
    from labkit.devices.ar_sink import SimulatedHeadset
    from labkit.devices.robot import make_robot
    from labkit.devices.wristband import SimulatedWristband
    from labkit.protocol.model import bundled_protocol, load_protocol
    from labkit.record.mcap_scan import scan_mcap
    from labkit.record.recorder import METADATA_KEYS, TrialRecorder
    from labkit.sim import SimulatedParticipant
    from labkit.study.scheduler import DeadlineRule
    from labkit.study.trial import TrialDevices, TrialSpec
    from labkit.study.trial_loop import TrialLoop

    protocol = load_protocol(bundled_protocol("demo-quick"))
    clock = WallClock()
    participant = SimulatedParticipant.from_protocol(protocol, 0, seed=1)
    path = tmp_path / "t.mcap"
    with (
        make_robot("sim", clock=clock) as robot,
        SimulatedWristband(clock) as band,
        SimulatedHeadset() as headset,
    ):
        recorder = TrialRecorder(path, metadata=dict.fromkeys(METADATA_KEYS, "t"))
        loop = TrialLoop(
            TrialSpec(protocol, "sorting", "gui", time_limit_s=0.2, end_at_goal=False),
            TrialDevices(robot, participant=participant, wristband=band, ar_sink=headset),
            recorder,
            clock,
            close_recorder=True,
            realtime=True,
            deadline_rule=DeadlineRule(max_late=10**9, hard_limit_ns=10**12),
        )
        loop.run()
    assert _policy() == os.SCHED_OTHER  # the caller's thread is back to normal
    batches: list = []
    scan = scan_mcap(path, on_messages=batches.append)
    events = [c for c, ch in scan.channels.items() if ch.topic == TRIAL_EVENTS]
    starts = [orjson.loads(d) for b in batches for c, _, d in b if c in events]
    start = next(e for e in starts if e["event"] == "start")
    assert start["data"]["realtime"] is realtime_available()

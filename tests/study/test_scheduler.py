"""The fixed-rate scheduler (virtual exactness, skip-ahead after stalls) and the deadline rule."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.clock import VirtualClock, WallClock
from labkit.study.scheduler import (
    DeadlineMonitor,
    DeadlineRule,
    FixedRateScheduler,
    SchedulerError,
    lateness_summary,
)

MS = 1_000_000


class StallingClock:
    """A non-virtual clock whose sleeps overshoot by scripted amounts (a stalled OS, on demand).

    ``stalls`` maps a tick number (the n-th call of ``sleep_until``) to how late that wake-up is.
    """

    virtual = False

    def __init__(self, stalls: dict[int, int]) -> None:
        self.anchor_utc_ns = 1_000 * MS
        self._now = self.anchor_utc_ns
        self._calls = 0
        self._stalls = stalls

    def now_ns(self) -> int:
        return self._now

    def sleep_until(self, t_ns: int) -> None:
        self._now = max(self._now, t_ns) + self._stalls.get(self._calls, 0)
        self._calls += 1


def test_virtual_clock_advances_exactly_one_period_per_tick() -> None:
    clock = VirtualClock()
    sched = FixedRateScheduler(clock, rate_hz=1000)
    sched.start()
    times = [sched.wait() for _ in range(1000)]
    assert [t - clock.anchor_utc_ns for t in times] == [k * MS for k in range(1000)]
    assert clock.now_ns() == times[-1]
    assert sched.ticks == 1000 and sched.skipped == 0
    assert sched.lateness_stats()["max_ns"] == 0
    assert not sched.monitor.tripped


def test_odd_rates_round_the_period_to_whole_nanoseconds() -> None:
    sched = FixedRateScheduler(VirtualClock(), rate_hz=60)
    assert sched.period_ns == 16_666_667


def test_skip_ahead_after_a_stall_never_bursts() -> None:
    # The wake-up of tick 5 is 3.5 periods late: ticks 6, 7, 8 are skipped, not fired in a burst.
    clock = StallingClock({5: 3_500_000})
    sched = FixedRateScheduler(clock, rate_hz=1000)
    sched.start()
    due = [sched.wait() - clock.anchor_utc_ns for _ in range(8)]
    assert due == [k * MS for k in (0, 1, 2, 3, 4, 5, 9, 10)]
    assert list(sched.lateness_ns) == [0, 0, 0, 0, 0, 3_500_000, 0, 0]
    assert sched.skipped == 3
    # Scheduled times stay on the grid after the stall.
    assert all(d % MS == 0 for d in due)


def test_isolated_stalls_do_not_trip_but_persistent_ones_do() -> None:
    # Three 19 ms stalls spread over 3 s: tolerated (each below the 50 ms hard limit).
    isolated = {100: 19 * MS, 1100: 7 * MS, 2100: 19 * MS}
    sched = FixedRateScheduler(StallingClock(isolated), rate_hz=1000)
    sched.start()
    for _ in range(3000):
        sched.wait()
    assert not sched.monitor.tripped
    assert sched.monitor.late_ticks == 3

    # A 3 ms stall on every 20th tick: 11 late ticks within a second trips the rule.
    persistent = {k: 3 * MS for k in range(0, 3000, 20)}
    sched = FixedRateScheduler(StallingClock(persistent), rate_hz=1000)
    sched.start()
    tripped_at = None
    for k in range(3000):
        sched.wait()
        if sched.monitor.tripped:
            tripped_at = k
            break
    assert tripped_at is not None
    assert "within 1000 ms" in sched.monitor.reason


def test_one_huge_stall_trips_the_hard_limit() -> None:
    sched = FixedRateScheduler(StallingClock({3: 80 * MS}), rate_hz=1000)
    sched.start()
    for _ in range(5):
        sched.wait()
    assert sched.monitor.tripped
    assert "hard limit" in sched.monitor.reason


def test_monitor_window_slides() -> None:
    mon = DeadlineMonitor(DeadlineRule(margin_ns=MS, max_late=1, window_ns=100 * MS))
    assert not mon.observe(0, 2 * MS)
    assert not mon.observe(150 * MS, 2 * MS)  # the first has left the window
    assert mon.observe(160 * MS, 2 * MS)


def test_wall_clock_records_lateness_per_tick() -> None:
    sched = FixedRateScheduler(WallClock(), rate_hz=1000)
    sched.start()
    for _ in range(50):
        sched.wait()
    stats = sched.lateness_stats()
    assert stats["ticks"] == 50 == sched.lateness_ns.size
    assert min(sched.lateness_ns) >= 0
    assert stats["p50_ns"] <= stats["p99_ns"] <= stats["max_ns"]


def test_summary_percentiles() -> None:
    s = lateness_summary(list(range(1001)))
    assert (s.p50_ns, s.p99_ns, s.p999_ns, s.max_ns) == (500, 990, 999, 1000)
    assert lateness_summary([]).ticks == 0


@pytest.mark.parametrize(
    "make",
    [
        lambda: FixedRateScheduler(VirtualClock(), rate_hz=0),
        lambda: DeadlineRule(margin_ns=0),
        lambda: DeadlineRule(margin_ns=5 * MS, hard_limit_ns=MS),
        lambda: FixedRateScheduler(VirtualClock(), rate_hz=10).wait(),
    ],
)
def test_bad_parameters_raise(make) -> None:
    with pytest.raises(SchedulerError):
        make()


@settings(max_examples=60, deadline=None)
@given(st.dictionaries(st.integers(0, 299), st.integers(0, 30 * MS), max_size=20))
def test_stalls_never_cause_bursts_and_the_grid_holds(stalls: dict[int, int]) -> None:
    clock = StallingClock(stalls)
    sched = FixedRateScheduler(clock, rate_hz=1000)
    sched.start()
    due = [sched.wait() for _ in range(300)]
    offsets = [d - clock.anchor_utc_ns for d in due]
    assert all(o % MS == 0 for o in offsets)  # always on the grid
    # No catch-up burst: each tick's deadline lies after the previous tick's start, so a
    # late tick is never followed by ticks that were already overdue when it ran ...
    starts = [d + late for d, late in zip(due, sched.lateness_ns, strict=True)]
    assert all(d_next > start for start, d_next in zip(starts, due[1:], strict=False))
    assert all(late >= 0 for late in sched.lateness_ns)
    # ... and every grid point is either run or counted as skipped (a late last tick has
    # already skipped the grid points it overran).
    trailing = int(sched.lateness_ns[-1]) // MS
    assert offsets[-1] // MS + 1 + trailing == sched.ticks + sched.skipped

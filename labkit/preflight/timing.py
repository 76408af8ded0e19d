"""Does this PC keep the protocol's timing? The check a wall-clock session runs first.

Before a person's first trial, ``labkit session run`` (and ``labkit devices check``) run the real
trial loop on this machine for a few seconds (``timing.check_s`` of the protocol, default 3) with
a simulated participant and recording on (:func:`~labkit.preflight.loop_run.run_loop`), and
replay each tick's lateness through the protocol's deadline rule (``timing.deadline``,
:class:`~labkit.study.scheduler.DeadlineRule`). A machine whose loop would have tripped the rule
would abort trials with ``deadline_missed`` in front of a participant, so the session refuses to
start unless the experimenter accepts it (``--accept-timing``), which is recorded in the ledger
(a deviation note) and in every trial's start event. Virtual-clock (simulated) runs are exempt:
their timing is exact by construction.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

import numpy as np
import numpy.typing as npt

from labkit.preflight.loop_run import run_loop
from labkit.protocol.model import Protocol, Timing
from labkit.study.clearance import PreflightError
from labkit.study.scheduler import DeadlineRule, lateness_summary

__all__ = ["TimingCheck", "TimingError", "check_timing", "judge_timing"]


class TimingError(PreflightError):
    """This PC misses the protocol's deadline rule and the session was not told to accept it."""


@dataclass(frozen=True)
class TimingCheck:
    """The verdict of a short wall-clock run of the trial loop.

    Attributes
    ----------
    ok : bool
        The loop kept the protocol's deadline rule for the whole run.
    seconds : float
        How long the loop ran, seconds: its ticks and the ticks it skipped after stalls.
    ticks : int
        Ticks run.
    late : int
        Ticks later than the rule's margin.
    p99_ms, max_ms : float
        Tick lateness, milliseconds.
    rule : str
        The protocol's rule in words.
    reason : str
        Why the rule would have stopped the robot (``""`` when ``ok``).
    realtime : bool
        Whether the run had ``SCHED_FIFO``.
    accepted : bool
        The experimenter accepted a failing check (``--accept-timing``).
    """

    ok: bool
    seconds: float
    ticks: int
    late: int
    p99_ms: float
    max_ms: float
    rule: str
    reason: str
    realtime: bool
    accepted: bool = False

    def summary(self) -> str:
        """One plain sentence for the experimenter."""
        measured = (
            f"{self.seconds:.0f} s of the 1 kHz loop on this PC: p99 lateness "
            f"{self.p99_ms:.2f} ms, worst {self.max_ms:.1f} ms, {self.late} late ticks"
        )
        if self.ok:
            return f"Timing OK: {measured}; the protocol's rule ({self.rule}) holds."
        return (
            f"Timing NOT OK: {measured}; the protocol's rule ({self.rule}) would have "
            f"stopped the robot at its first breach: {self.reason}."
        )

    def as_dict(self) -> dict[str, object]:
        """For the ledger and the trial's start event."""
        return asdict(self)

    def require(self, accept: bool) -> TimingCheck:
        """This check, marked accepted; raise :class:`TimingError` when it failed and not
        ``accept``."""
        if self.ok:
            return self
        if not accept:
            raise TimingError(
                f"{self.summary()} Trials would abort with deadline_missed in front of the "
                "participant. Close other programs (or allow SCHED_FIFO) and try again, or "
                "start anyway with --accept-timing (recorded in the ledger and every trial)"
            )
        return replace(self, accepted=True)


def judge_timing(
    lateness_ns: npt.NDArray[np.int64],
    rate_hz: float,
    timing: Timing,
    *,
    realtime: bool,
    skipped: int = 0,
) -> TimingCheck:
    """The verdict on per-tick lateness (ns) of a run at ``rate_hz`` under the protocol's
    ``timing`` (:class:`labkit.protocol.model.Timing`); ``skipped``: the grid ticks the loop
    skipped after stalls (they count in the time it ran, not in the lateness)."""
    rule = DeadlineRule.from_timing(timing)
    period_ns = round(1e9 / rate_hz)
    tripped, reason = rule.first_trip(lateness_ns, period_ns)
    stats = lateness_summary(lateness_ns)
    late = sum(1 for v in lateness_ns if int(v) > rule.margin_ns)
    return TimingCheck(
        ok=tripped is None,
        seconds=(stats.ticks + skipped) / rate_hz,
        ticks=stats.ticks,
        late=late,
        p99_ms=stats.p99_ns / 1e6,
        max_ms=stats.max_ns / 1e6,
        rule=timing.describe(),
        reason=reason,
        realtime=realtime,
    )


def check_timing(protocol: Protocol, duration_s: float | None = None) -> TimingCheck:
    """Measure this PC's loop briefly under ``protocol`` and judge it by its deadline rule.

    Runs :func:`~labkit.preflight.loop_run.run_loop` for ``duration_s`` seconds (default: the
    protocol's ``timing.check_s``) on the protocol's heaviest task and condition (most state
    dimensions and goals; most channels).
    """

    task = max(protocol.tasks, key=lambda t: (t.dim, len(t.goal_ids)))
    condition = max(protocol.conditions, key=lambda c: len(c.channels))
    run = run_loop(
        protocol.timing.check_s if duration_s is None else duration_s,
        task_id=task.id,
        condition_id=condition.id,
        protocol=protocol,
    )
    return judge_timing(
        run.lateness_ns,
        protocol.control_rate_hz,
        protocol.timing,
        realtime=run.realtime,
        skipped=int(run.result.lateness.get("skipped", 0)),
    )

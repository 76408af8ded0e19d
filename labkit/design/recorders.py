"""What a simulated trial records into when it is not kept as a file: nothing, but counts.

A power analysis keeps each trial's metrics in memory (the trial loop's
:class:`~labkit.study.trial_loop.TrialResult`); its messages go to a :class:`CountingRecorder`,
which drops them after counting the critical ticks (a dry run reports how often a task's state
is critical) — or, for a participant kept as files, hands them on to a ``TrialRecorder``.

Without a file it is a null recorder: ``tick_messages`` is False, so the trial loop builds none
of the six per-tick payloads and calls :meth:`CountingRecorder.count_critical` on each critical
tick instead (see :mod:`labkit.study.trial_messages`); a test checks both ways count the same
and run the same ticks.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from labkit.channels import CRITICALITY
from labkit.study.trial_messages import CriticalTickCounter

__all__ = ["CountingRecorder"]


class CountingRecorder(CriticalTickCounter):
    """A trial recorder (``write``/``write_many``) that counts critical ticks.

    Parameters
    ----------
    inner : recorder, optional
        Where the messages go (a ``TrialRecorder``); ``None`` drops them (a null recorder).

    Examples
    --------
    >>> rec = CountingRecorder()
    >>> rec.write_many(0, [("/autonomy/criticality", {"critical": True})])
    >>> rec.write_many(1, [("/autonomy/criticality", {"critical": False})])
    >>> rec.critical_ticks, rec.close()
    (1, None)
    """

    def __init__(self, inner: Any = None) -> None:
        self.inner = inner
        self.critical_ticks = 0

    @property
    def tick_messages(self) -> bool:
        """Whether the per-tick messages are wanted: only to hand them on to a file."""
        return self.inner is not None

    def count_critical(self, ticks: int = 1) -> None:
        """``ticks`` more critical ticks (the loop's call when :attr:`tick_messages` is False)."""
        self.critical_ticks += ticks

    def write(self, topic: str, log_time_ns: int, payload: Any) -> None:
        """Hand one message on (or drop it)."""
        if self.inner is not None:
            self.inner.write(topic, log_time_ns, payload)

    def write_many(self, log_time_ns: int, messages: Iterable[tuple[str, Any]]) -> None:
        """Count a tick's criticality and hand its messages on (or drop them)."""
        for topic, payload in messages:
            if topic == CRITICALITY and payload["critical"]:
                self.critical_ticks += 1
        if self.inner is not None:
            self.inner.write_many(log_time_ns, messages)

    def close(self) -> Any:
        """Close the inner recorder; its summary, or ``None`` without one."""
        return self.inner.close() if self.inner is not None else None

"""Real-time scheduling of a wall-clock trial: ``SCHED_FIFO`` for the controller's threads.

On Linux a privileged process (root, or ``CAP_SYS_NICE``, or an ``rtprio`` limit, as on a
Franka control PC) can run its threads under ``SCHED_FIFO``, so that the machine's other load
cannot take the control loop's core, nor preempt a thread that holds the interpreter lock while
the loop waits for it. The loop thread runs at priority 50 and the process's other threads (the
recorder's writer) at 40; ``SCHED_RESET_ON_FORK`` keeps child processes (the distractor window)
at normal priority. Where it is not permitted, the trial runs normally and says so.
"""

from __future__ import annotations

import contextlib
import os
import threading
from collections.abc import Iterator

__all__ = ["LOOP_PRIORITY", "OTHER_PRIORITY", "realtime_available", "realtime_priority"]

LOOP_PRIORITY = 50
OTHER_PRIORITY = 40


def realtime_available() -> bool:
    """Whether this process may put its threads under ``SCHED_FIFO``."""
    if not hasattr(os, "SCHED_FIFO"):
        return False
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO | os.SCHED_RESET_ON_FORK, os.sched_param(1))
    except OSError:
        return False
    os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    return True


@contextlib.contextmanager
def realtime_priority(enabled: bool = True) -> Iterator[bool]:
    """Run the block with this process's threads under ``SCHED_FIFO``; yield whether it did.

    The calling thread (the control loop) gets :data:`LOOP_PRIORITY`, every other thread of
    the process :data:`OTHER_PRIORITY`; all return to ``SCHED_OTHER`` afterwards.
    """
    if not enabled or not realtime_available():
        yield False
        return
    me = threading.get_native_id()
    changed = []
    try:
        for thread in threading.enumerate():
            tid = thread.native_id
            if tid is None:
                continue
            priority = LOOP_PRIORITY if tid == me else OTHER_PRIORITY
            with contextlib.suppress(OSError):  # a thread that ended meanwhile
                os.sched_setscheduler(
                    tid, os.SCHED_FIFO | os.SCHED_RESET_ON_FORK, os.sched_param(priority)
                )
                changed.append(tid)
        yield True
    finally:
        for tid in changed:
            with contextlib.suppress(OSError):
                os.sched_setscheduler(tid, os.SCHED_OTHER, os.sched_param(0))

"""The live server's taps on a trial's recorder, one each way.

* :class:`LiveTap` — what the trial records goes live too. It wraps the trial's
  :class:`~labkit.record.recorder.TrialRecorder`: the control loop writes to it exactly as to
  the recorder, and each message goes first to the file, then (by reference, nothing encoded on
  the loop thread) to :meth:`LiveServer.offer <labkit.live.server.LiveServer.offer>`. So what
  is shown live is what is recorded, payload for payload, and a slow viewer can only cost the
  loop the price of a dict assignment.
* :class:`TrialLink` — what a client sends (a render echo, a calibration) is recorded in the
  running trial's file, stamped on its session clock, and goes live too. Between trials it is
  only published, stamped on the wall clock.

Examples
--------
>>> class Memory:
...     def __init__(self): self.got = []
...     def write(self, topic, t, payload): self.got.append((topic, t))
...     def write_many(self, t, messages): self.got.extend((m[0], t) for m in messages)
>>> recorder, live = Memory(), Memory()
>>> live.offer, live.offer_many = live.write, live.write_many
>>> tap = LiveTap(recorder, live)
>>> tap.write("/ar/scene", 5, {}); tap.write_many(6, [("/autonomy/belief", {})])
>>> recorder.got == live.got == [("/ar/scene", 5), ("/autonomy/belief", 6)]
True
"""

from __future__ import annotations

import collections
import logging
import threading
import time
from collections.abc import Callable, Iterable
from typing import Any, Protocol

from labkit.live.publisher import Payload

__all__ = ["LiveSink", "LiveTap", "TrialLink", "TrialWriter", "Write"]

_log = logging.getLogger("labkit.live")
# Messages queued for the running trial's tap at most (reports are throttled: a few a second).
_QUEUED = 1024

#: A trial recorder's ``write(topic, log_time_ns, payload)``.
Write = Callable[[str, int, Payload], None]


class LiveSink(Protocol):
    """What the tap needs from the live server."""

    def offer(self, topic: str, log_time_ns: int, payload: Payload) -> None: ...

    def offer_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None: ...


class TrialWriter(Protocol):
    """What the tap needs from the trial's recorder (:class:`~labkit.record.recorder.
    TrialRecorder` and its wrappers)."""

    def write(self, topic: str, log_time_ns: int, payload: Payload) -> None: ...

    def write_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None: ...


class LiveTap:
    """``write``/``write_many`` to ``recorder``, then offer the same message to ``live``.

    Any other attribute (``close``, ``summary``, ``path``) is the recorder's.
    """

    def __init__(
        self,
        recorder: TrialWriter,
        live: LiveSink,
        queued: collections.deque[tuple[str, Payload]] | None = None,
    ) -> None:
        self.recorder = recorder
        self._write = recorder.write
        self._write_many = recorder.write_many
        self._offer = live.offer
        self._offer_many = live.offer_many
        self._queued = queued if queued is not None else collections.deque()

    def write(self, topic: str, log_time_ns: int, payload: Payload) -> None:
        self._write(topic, log_time_ns, payload)
        self._offer(topic, log_time_ns, payload)
        if self._queued:
            self._write_queued(log_time_ns)

    def write_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None:
        # A generator would be consumed by the recorder: keep one sequence for both.
        if not isinstance(messages, tuple | list):
            messages = tuple(messages)
        self._write_many(log_time_ns, messages)
        self._offer_many(log_time_ns, messages)
        if self._queued:
            self._write_queued(log_time_ns)

    def _write_queued(self, log_time_ns: int) -> None:
        """Record what the live server queued (:meth:`TrialLink.queue`) at the loop's own log
        time, on the loop's thread: on a topic the loop writes too, the times stay in order."""
        queued = self._queued
        while queued:
            topic, payload = queued.popleft()
            self._write(topic, log_time_ns, payload)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.recorder, name)


class TrialLink:
    """The running trial's ``write`` and session clock, for what clients send.

    Parameters
    ----------
    offer : callable
        ``offer(topic, log_time_ns, payload)``: the live server's, so a recorded client message
        is also shown live (a viewer sees the verdict the file holds).

    The SDK's threads call :meth:`record` while the session's thread calls :meth:`begin` and
    :meth:`end`: the pair is swapped under a lock, and a recorder already closed costs one
    warning, never the SDK's thread.
    """

    def __init__(self, offer: Write) -> None:
        self._offer = offer
        self._lock = threading.Lock()
        self._write: Write | None = None
        self._clock_ns: Callable[[], int] = time.time_ns
        #: What :meth:`queue` left for the running trial's tap to record.
        self.queued: collections.deque[tuple[str, Payload]] = collections.deque(maxlen=_QUEUED)

    def begin(self, write: Write, clock_ns: Callable[[], int]) -> None:
        """Record with this trial's ``write``, stamped on ``clock_ns``, until :meth:`end`."""
        with self._lock:
            self._write, self._clock_ns = write, clock_ns
            self.queued.clear()

    def end(self) -> None:
        """Stop recording (the trial's recorder is about to close); stamp on the wall clock."""
        with self._lock:
            self._write, self._clock_ns = None, time.time_ns
            self.queued.clear()

    def queue(self, topic: str, payload: Payload) -> None:
        """Offer ``payload`` live now, and have the running trial's :class:`LiveTap` record it
        with the loop's next message, at that message's log time (for a topic the control loop
        writes too, ``/device/status``: written from this thread at the session clock's now,
        it could land before a tick stamped earlier and turn the channel's times backwards).
        Between trials it is only offered; at most ``maxlen`` wait (the oldest go)."""
        with self._lock:
            if self._write is not None:
                self.queued.append((topic, payload))
        self._offer(topic, self._clock_ns(), payload)

    def now_ns(self) -> int:
        """The running trial's session clock (the wall clock between trials), nanoseconds."""
        return self._clock_ns()

    def record(self, topic: str, t_ns: int, payload: Payload) -> None:
        """Write ``payload`` into the running trial's file (if any), then offer it live."""
        with self._lock:
            write = self._write
        if write is not None:
            try:
                write(topic, t_ns, payload)
            except Exception as error:  # a closed recorder must not kill the SDK's thread
                _log.warning("live: could not record %s: %s", topic, error)
        self._offer(topic, t_ns, payload)

"""A trial recorder that also hands every message to the live server.

:class:`LiveTap` wraps the trial's :class:`~labkit.record.recorder.TrialRecorder`: the control
loop writes to it exactly as to the recorder, and each message goes first to the file, then (by
reference, nothing encoded on the loop thread) to :meth:`LiveServer.offer
<labkit.live.server.LiveServer.offer>`. So what is shown live is what is recorded, payload for
payload, and a slow viewer can only cost the loop the price of a dict assignment.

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

from typing import Any, Protocol

__all__ = ["LiveSink", "LiveTap"]


class LiveSink(Protocol):
    """What the tap needs from the live server."""

    def offer(self, topic: str, log_time_ns: int, payload: Any) -> None: ...

    def offer_many(self, log_time_ns: int, messages: Any) -> None: ...


class LiveTap:
    """``write``/``write_many`` to ``recorder``, then offer the same message to ``live``.

    Any other attribute (``close``, ``summary``, ``path``) is the recorder's.
    """

    def __init__(self, recorder: Any, live: LiveSink) -> None:
        self.recorder = recorder
        self._write = recorder.write
        self._write_many = recorder.write_many
        self._offer = live.offer
        self._offer_many = live.offer_many

    def write(self, topic: str, log_time_ns: int, payload: Any) -> None:
        self._write(topic, log_time_ns, payload)
        self._offer(topic, log_time_ns, payload)

    def write_many(self, log_time_ns: int, messages: Any) -> None:
        # A generator would be consumed by the recorder: keep one sequence for both.
        if not isinstance(messages, tuple | list):
            messages = tuple(messages)
        self._write_many(log_time_ns, messages)
        self._offer_many(log_time_ns, messages)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.recorder, name)

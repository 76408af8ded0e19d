"""Publishing off the loop thread: what the control loop hands over, and when it goes out.

The control loop calls :meth:`Publisher.offer` for every message it records. ``offer`` only
stores a reference (a dict assignment or a deque append: no encoding, no lock, no I/O), so it
costs the loop well under a microsecond. A publisher thread then sends each topic at its own
pace:

* ``every`` — every message, in order (events: prompt decisions, trial events, the distractor
  score, calibration results). A bounded queue; if the thread ever fell that far behind, the
  oldest are dropped and counted.
* ``latest`` — each new message as soon as the thread wakes (the AR scene and ``/tf``, one per
  AR frame). If two arrive between wakes, only the newer goes out: a viewer wants the present.
* ``sampled`` — the latest message at most ``rate_hz`` times a second (the 1 kHz channels:
  belief, criticality, joystick, robot state), which is all a plot on a screen can show.

Examples
--------
>>> sent = []
>>> pub = Publisher(lambda topic, t, data: sent.append((topic, t, data)),
...                 {"/a": ("every", 0.0), "/b": ("sampled", 1000.0)})
>>> pub.offer("/a", 1, {"x": 1}); pub.offer("/b", 2, {"y": 2}); pub.offer("/c", 3, {})
>>> pub.flush(); sent
[('/a', 1, b'{"x":1}'), ('/b', 2, b'{"y":2}')]
"""

from __future__ import annotations

import collections
import logging
import threading
import time
from collections.abc import Callable, Iterable, Mapping

import orjson

from labkit.channels import AR_SCENE, CHANNELS, CONTROL_TICK, TF

__all__ = ["POLICIES", "Payload", "Publisher", "default_pacing"]

#: How a topic is paced: see the module's docstring.
POLICIES = ("every", "latest", "sampled")

#: What the loop hands over: a JSON-able message (numpy arrays allowed), or its encoded bytes
#: (a replay's recorded data). Encoded on the publisher thread, never on the loop's.
Payload = Mapping[str, object] | bytes

_log = logging.getLogger("labkit.live")
_EVENT_BACKLOG = 4096


def default_pacing(monitor_rate_hz: float = 30.0) -> dict[str, tuple[str, float]]:
    """How each recorded topic is published live: topic → ``(policy, rate_hz)``.

    The AR scene and ``/tf`` go out frame by frame; per-tick channels at ``monitor_rate_hz``;
    events all. The control loop's own bookkeeping (``/control/tick``) stays in the file.

    Examples
    --------
    >>> pacing = default_pacing(30.0)
    >>> pacing["/ar/scene"], pacing["/trial/events"], pacing["/autonomy/belief"]
    (('latest', 0.0), ('every', 0.0), ('sampled', 30.0))
    >>> "/control/tick" in pacing
    False
    """
    pacing: dict[str, tuple[str, float]] = {}
    for topic, ch in CHANNELS.items():
        if topic == CONTROL_TICK:
            continue
        if topic in (AR_SCENE, TF):
            pacing[topic] = ("latest", 0.0)
        elif ch.rate == "event":
            pacing[topic] = ("every", 0.0)
        else:
            pacing[topic] = ("sampled", monitor_rate_hz)
    return pacing


class Publisher:
    """Takes messages from the loop thread and publishes them from its own thread.

    Parameters
    ----------
    send : callable
        ``send(topic, log_time_ns, json_bytes)``, called on the publisher thread only.
    pacing : mapping
        Topic → ``(policy, rate_hz)``; ``policy`` is one of :data:`POLICIES` (``rate_hz`` is
        used by ``sampled`` only). Other topics are ignored by :meth:`offer`.
    clock_ns : callable
        The monotonic clock ``sampled`` is paced on, nanoseconds (a test gives its own, so a
        slow machine cannot move a sample into the next slot).
    """

    def __init__(
        self,
        send: Callable[[str, int, bytes], None],
        pacing: Mapping[str, tuple[str, float]],
        clock_ns: Callable[[], int] = time.monotonic_ns,
    ) -> None:
        for topic, (policy, rate) in pacing.items():
            if policy not in POLICIES or (policy == "sampled" and rate <= 0):
                raise ValueError(
                    f"{topic}: pacing must be one of {POLICIES} (sampled with a "
                    f"rate > 0); got {policy!r} at {rate} Hz"
                )
        self._send = send
        self._clock_ns = clock_ns
        self._every = {t for t, (p, _) in pacing.items() if p == "every"}
        self._latest = {t for t, (p, _) in pacing.items() if p == "latest"}
        self._period_ns = {t: int(1e9 / r) for t, (p, r) in pacing.items() if p == "sampled"}
        self._queue: collections.deque[tuple[str, int, Payload]] = collections.deque()
        self._slots: dict[str, tuple[int, Payload]] = {}
        self._sent_ns: dict[str, int] = dict.fromkeys(self._period_ns, 0)
        self._wake = threading.Event()
        self._stop = False
        self._thread: threading.Thread | None = None
        #: Messages dropped because the publisher fell behind (events only; see module doc) or
        #: could not encode or send them.
        self.dropped = 0
        #: Messages that could not be encoded or sent, per topic (each warned of on the 1st,
        #: 2nd, 4th, 8th... time, so a stream of them costs the terminal a few lines).
        self.failed: collections.Counter[str] = collections.Counter()
        #: Messages published, per topic.
        self.published: collections.Counter[str] = collections.Counter()
        self._tick_s = min((1.0 / r for p, r in pacing.values() if p == "sampled"), default=0.1)

    # -- the loop thread's side (any thread may call these) ---------------------------------

    def offer(self, topic: str, log_time_ns: int, payload: Payload) -> None:
        """Hand over one message (a JSON-able dict, numpy allowed, or encoded bytes)."""
        if topic in self._period_ns:
            self._slots[topic] = (log_time_ns, payload)
        elif topic in self._latest:
            self._slots[topic] = (log_time_ns, payload)
            self._wake.set()
        elif topic in self._every:
            self._queue.append((topic, log_time_ns, payload))
            self._wake.set()

    def offer_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None:
        """Hand over several ``(topic, payload)`` pairs with one log time (one control tick)."""
        for topic, payload in messages:
            self.offer(topic, log_time_ns, payload)

    # -- the publisher thread ---------------------------------------------------------------

    def start(self) -> None:
        """Start the publisher thread (idempotent)."""
        if self._thread is not None:
            return
        self._stop = False
        self._thread = threading.Thread(target=self._run, name="LivePublisher", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Publish what is pending, then stop the thread."""
        thread, self._thread = self._thread, None
        if thread is None:
            return
        self._stop = True
        self._wake.set()
        thread.join(timeout=5)

    def flush(self) -> None:
        """Publish everything pending now (on the caller's thread; the thread does this too)."""
        now = self._clock_ns()
        while len(self._queue) > _EVENT_BACKLOG:
            self._queue.popleft()
            self.dropped += 1
        while self._queue:
            topic, t, payload = self._queue.popleft()
            self._publish(topic, t, payload)
        for topic in tuple(self._slots):
            period = self._period_ns.get(topic)
            if period is not None and now - self._sent_ns[topic] < period:
                continue
            item = self._slots.pop(topic, None)
            if item is None:
                continue
            if period is not None:
                self._sent_ns[topic] = now
            self._publish(topic, item[0], item[1])

    def _publish(self, topic: str, log_time_ns: int, payload: Payload) -> None:
        # Encoding is inside the guard too: a message orjson cannot encode (an integer beyond
        # 64 bits, say) is dropped and counted, and the thread goes on with the next.
        try:
            data = (
                payload
                if isinstance(payload, bytes | bytearray)
                else orjson.dumps(payload, option=orjson.OPT_SERIALIZE_NUMPY)
            )
            self._send(topic, log_time_ns, bytes(data))
        except Exception as error:  # a viewer's problem must never stop the publisher
            self.dropped += 1
            self.failed[topic] += 1
            if self.failed[topic] & (self.failed[topic] - 1) == 0:  # 1st, 2nd, 4th, 8th, ...
                _log.warning(
                    "live: could not publish %s (%d so far, dropped): %s",
                    topic,
                    self.failed[topic],
                    error,
                )
            return
        self.published[topic] += 1

    def _run(self) -> None:
        while not self._stop:
            self._wake.wait(self._tick_s)
            self._wake.clear()
            self.flush()
        self.flush()

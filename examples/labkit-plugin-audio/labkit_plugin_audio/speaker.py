"""The speaker the audio channel plays on: the interface and its simulated twin.

Like every labkit device, a speaker does no I/O in ``__init__``; :meth:`Speaker.connect` opens
it and :meth:`Speaker.close` silences and releases it. :class:`SimulatedSpeaker` is the twin a
dry run and the tests use: it plays nothing aloud, keeps what it was asked to play, and starts
each sound ``latency_s`` after the request (a sound card's output latency), which is when the
participant can first hear it. A real driver (a sound card through ``sounddevice``, a network
speaker) implements the same four methods.

Examples
--------
>>> speaker = SimulatedSpeaker(latency_s=0.02)
>>> speaker.connect()
>>> speaker.play((880.0, 440.0), duration_s=0.5, t_ns=1_000_000_000)
1020000000
>>> speaker.played
[((880.0, 440.0), 0.5, 1020000000)]
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from labkit.errors import DeviceError

__all__ = ["SimulatedSpeaker", "Speaker", "SpeakerError"]


class SpeakerError(DeviceError):
    """A speaker used before ``connect()``, or asked to play something it cannot."""


@runtime_checkable
class Speaker(Protocol):
    """A device that plays a short sequence of tones."""

    def connect(self) -> None:
        """Open the device; a second call does nothing."""
        ...

    def close(self) -> None:
        """Silence and release the device; a second call does nothing."""
        ...

    def play(self, tones_hz: tuple[float, ...], duration_s: float, t_ns: int) -> int:
        """Play ``tones_hz`` one after the other over ``duration_s`` seconds, asked at session
        time ``t_ns``; return the session time (ns) at which the sound starts."""
        ...

    def stop(self) -> None:
        """Cut any sound that is playing."""
        ...


class SimulatedSpeaker:
    """The speaker's twin: records each request and starts it ``latency_s`` later.

    Parameters
    ----------
    latency_s : float
        Output latency, seconds (0 to 1).
    """

    def __init__(self, latency_s: float = 0.02) -> None:
        if not 0.0 <= latency_s <= 1.0:
            raise SpeakerError(f"latency_s must be in [0, 1] seconds; got {latency_s}")
        self.latency_ns = round(latency_s * 1e9)
        self.connected = False
        #: ``(tones_hz, duration_s, onset_ns)`` of every sound played, in order.
        self.played: list[tuple[tuple[float, ...], float, int]] = []
        #: How many times :meth:`stop` cut a sound.
        self.stops = 0

    def connect(self) -> None:
        self.connected = True

    def close(self) -> None:
        self.connected = False

    def play(self, tones_hz: tuple[float, ...], duration_s: float, t_ns: int) -> int:
        if not self.connected:
            raise SpeakerError("the speaker is not connected; call connect() first")
        if not tones_hz or any(not 20.0 <= f <= 20_000.0 for f in tones_hz):
            raise SpeakerError(f"tones must be audible, 20 Hz to 20 kHz; got {tones_hz}")
        if not duration_s > 0:
            raise SpeakerError(f"a sound lasts more than 0 s; got {duration_s}")
        onset_ns = t_ns + self.latency_ns
        self.played.append((tuple(tones_hz), duration_s, onset_ns))
        return onset_ns

    def stop(self) -> None:
        self.stops += 1

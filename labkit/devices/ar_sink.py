"""Where AR frames go: the headset interface and the simulated headset.

An :class:`ARSink` receives each AR frame (a ``foxglove.SceneUpdate`` as a JSON-ready dict: per
goal, a marker and waypoint spheres/arrows whose opacity is the belief) and shows it to the
participant. :class:`SimulatedHeadset` keeps the latest frame, and the simulated participant
"sees" the belief through it while it looks at the robot. A real headset needs no sink in the
loop: the headset page (``hololens/``) gets the same frames, as they are recorded, from the
live server (:mod:`labkit.live`, ``session run --live``).

Examples
--------
>>> with SimulatedHeadset() as headset:
...     headset.push({"entities": [
...         {"id": "goal/a", "metadata": [{"key": "belief", "value": "0.75"}]},
...         {"id": "goal/b", "metadata": [{"key": "belief", "value": "0.25"}]}]})
...     headset.frames_received, headset.seen_belief()
(1, (0.75, 0.25))
"""

from __future__ import annotations

import abc
from collections.abc import Mapping
from typing import Any

from labkit.devices._link import Link
from labkit.errors import DeviceError

__all__ = ["ARSink", "ARSinkError", "SimulatedHeadset"]


class ARSinkError(DeviceError):
    """The AR sink is not connected or refused a frame."""


class ARSink(Link):
    """What the AR channel needs from a headset link (``connect``/``close``/``with`` as
    :class:`~labkit.devices._link.Link`)."""

    name = "ar"
    #: Whether :meth:`seen_belief` reports what the overlay showed (a twin can; a real link
    #: does not know); otherwise the simulated participant sees what the AR channel sent.
    reports_seen: bool = False
    #: Whether the sink can be handed the shown belief alone (:meth:`show_belief`) when no one
    #: keeps the frames (a design run's twin): the AR channel then builds no frame for it.
    takes_belief_only: bool = False

    @abc.abstractmethod
    def push(self, frame: Mapping[str, Any]) -> None:
        """Hand one frame to the headset without blocking (a slow link drops old frames)."""

    def seen_belief(self) -> tuple[float, ...] | None:
        """The belief per goal as the overlay shows it, when :attr:`reports_seen`; else None."""
        return None

    def show_belief(self, shown: tuple[float, ...]) -> None:
        """Take one frame's shown belief without the frame (:attr:`takes_belief_only`)."""
        raise ARSinkError(f"{type(self).__name__} takes whole frames, not a belief alone")


class SimulatedHeadset(ARSink):
    """A headset twin that keeps the latest frame for the simulated participant to look at."""

    reports_seen = True
    takes_belief_only = True

    def __init__(self) -> None:
        self._connected = False
        #: The most recent frame pushed, or ``None``.
        self.latest: Mapping[str, Any] | None = None
        #: Frames pushed since :meth:`connect`.
        self.frames_received = 0
        self._seen: tuple[float, ...] | None = None

    @property
    def connected(self) -> bool:
        return self._connected

    def connect(self) -> None:
        self._connected = True
        self.latest = None
        self.frames_received = 0
        self._seen = None

    def close(self) -> None:
        self._connected = False

    def push(self, frame: Mapping[str, Any]) -> None:
        if not self._connected:
            raise ARSinkError("AR sink is not connected; call connect() before push()")
        self.latest = frame
        self.frames_received += 1
        self._seen = None

    def show_belief(self, shown: tuple[float, ...]) -> None:
        """Take one frame's shown belief alone (the AR channel's
        :func:`~labkit.feedback.ar.belief_as_shown` of its belief: the values its frame's
        ``belief`` metadata would carry), where no one keeps the frames."""
        if not self._connected:
            raise ARSinkError("AR sink is not connected; call connect() before show_belief()")
        self.latest = None
        self.frames_received += 1
        self._seen = tuple(shown)

    def seen_belief(self) -> tuple[float, ...] | None:
        """The belief per goal as the overlay shows it (each goal entity's ``belief``), or None.

        Goal entities are those whose ``metadata`` carries a ``belief`` key, in frame order.
        The answer is cached until the next frame, so looking every control tick is cheap.
        """
        if self._seen is not None:
            return self._seen
        frame = self.latest
        if frame is None:
            return None
        out = []
        for entity in frame.get("entities", ()):
            for item in entity.get("metadata", ()):
                if item.get("key") == "belief":
                    out.append(float(item["value"]))
                    break
        self._seen = tuple(out)
        return self._seen

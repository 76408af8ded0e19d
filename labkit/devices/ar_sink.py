"""Where AR frames go: the headset interface and the simulated headset.

An :class:`ARSink` receives each AR frame (a ``foxglove.SceneUpdate`` as a JSON-ready dict: per
goal, a marker and waypoint spheres/arrows whose opacity is the belief) and shows it to the
participant. The real headset client (``hololens/``) will connect over a WebSocket; until then,
:class:`SimulatedHeadset` keeps the latest frame, and the simulated participant "sees" the
belief through it while it looks at the robot.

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
import threading
from collections.abc import Mapping
from typing import Any

import orjson

from labkit.devices._link import Link
from labkit.errors import DeviceError

__all__ = ["ARSink", "ARSinkError", "SimulatedHeadset", "WebSocketSink"]


class ARSinkError(DeviceError):
    """The AR sink is not connected or refused a frame."""


class ARSink(Link):
    """What the AR channel needs from a headset link (``connect``/``close``/``with`` as
    :class:`~labkit.devices._link.Link`)."""

    name = "ar"
    #: Whether :meth:`seen_belief` reports what the overlay showed (a twin can; a real link
    #: does not know); otherwise the simulated participant sees what the AR channel sent.
    reports_seen: bool = False

    @abc.abstractmethod
    def push(self, frame: Mapping[str, Any]) -> None:
        """Hand one frame to the headset without blocking (a slow link drops old frames)."""

    def seen_belief(self) -> tuple[float, ...] | None:
        """The belief per goal as the overlay shows it, when :attr:`reports_seen`; else None."""
        return None


class SimulatedHeadset(ARSink):
    """A headset twin that keeps the latest frame for the simulated participant to look at."""

    reports_seen = True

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

    def seen_belief(self) -> tuple[float, ...] | None:
        """The belief per goal as the overlay shows it (each goal entity's ``belief``), or None.

        Goal entities are those whose ``metadata`` carries a ``belief`` key, in frame order.
        The answer is cached until the next frame, so looking every control tick is cheap.
        """
        frame = self.latest
        if frame is None:
            return None
        if self._seen is not None:
            return self._seen
        out = []
        for entity in frame.get("entities", ()):
            for item in entity.get("metadata", ()):
                if item.get("key") == "belief":
                    out.append(float(item["value"]))
                    break
        self._seen = tuple(out)
        return self._seen


class WebSocketSink(ARSink):
    """Serves AR frames over a WebSocket to the headset client (``hololens/``).

    The sink listens on ``host:port``; every client that connects receives each frame pushed
    after it connected, as one JSON text message (the ``foxglove.SceneUpdate`` itself). The loop
    thread's :meth:`push` only stores the frame and wakes the senders: a slow or stalled client
    gets the latest frame when it is ready, never a backlog, and never delays the loop.

    Parameters
    ----------
    host : str
        Interface to listen on.
    port : int
        TCP port; 0 picks a free one (see :attr:`port` after :meth:`connect`).
    """

    def __init__(self, host: str = "127.0.0.1", port: int = 8765) -> None:
        self.host = host
        self._port = port
        self._server: Any = None
        self._thread: threading.Thread | None = None
        self._cond = threading.Condition()
        self._latest: Mapping[str, Any] | None = None
        self._seq = 0
        self._closing = False
        #: Clients connected now.
        self.clients = 0

    @property
    def port(self) -> int:
        """The port listened on (the actual one once connected)."""
        return self._port

    @property
    def connected(self) -> bool:
        return self._server is not None

    def connect(self) -> None:
        if self._server is not None:
            return
        from websockets.sync.server import serve  # only the real sink needs the package

        try:
            self._server = serve(self._serve_client, self.host, self._port)
        except OSError as error:
            raise ARSinkError(
                f"cannot listen for the headset on {self.host}:{self._port}: {error}; choose "
                "another port"
            ) from error
        self._port = int(self._server.socket.getsockname()[1])
        self._closing = False
        self._thread = threading.Thread(target=self._server.serve_forever,
                                        name="WebSocketSink", daemon=True)
        self._thread.start()

    def close(self) -> None:
        server, self._server = self._server, None
        if server is None:
            return
        with self._cond:
            self._closing = True
            self._cond.notify_all()
        server.shutdown()
        if self._thread is not None:
            self._thread.join(timeout=5)

    def push(self, frame: Mapping[str, Any]) -> None:
        if self._server is None:
            raise ARSinkError("AR sink is not connected; call connect() before push()")
        with self._cond:
            self._latest = frame
            self._seq += 1
            self._cond.notify_all()

    def _serve_client(self, websocket: Any) -> None:
        from websockets.exceptions import ConnectionClosed

        with self._cond:
            seen = self._seq
            self.clients += 1
        try:
            while True:
                with self._cond:
                    while self._seq == seen and not self._closing:
                        self._cond.wait()
                    if self._closing:
                        return
                    frame, seen = self._latest, self._seq
                try:
                    websocket.send(orjson.dumps(frame, option=orjson.OPT_SERIALIZE_NUMPY)
                                   .decode())
                except ConnectionClosed:
                    return
        finally:
            with self._cond:
                self.clients -= 1

"""The live server: a session's channels over the Foxglove WebSocket protocol, behind a token.

One :class:`LiveServer` per session (or per replay). It runs ``foxglove-sdk``'s server on a
loopback port and labkit's :class:`~labkit.live.proxy.AuthProxy` on the public one, advertises
the channels with the same JSON Schemas that are recorded in MCAP, and publishes what the
control loop hands to :meth:`LiveServer.offer` from its own thread
(:class:`~labkit.live.publisher.Publisher`). It serves the headset page (``hololens/``, built
into ``labkit/live/web/``) and receives what a client may send:

* ``/ar/rendered`` — the headset's echo of each frame it drew; labkit stamps the receipt on the
  session clock, records it and keeps the round trip;
* ``/ar/calibration`` — placed points; labkit fits the robot base frame in the headset's space
  (:mod:`labkit.live.calibration`), refuses a large residual, records its verdict, stores an
  accepted calibration with the session and publishes it on ``/tf`` (headset → robot_base).

Examples
--------
>>> with LiveServer(port=0) as live:
...     live.ws_url.startswith("ws://127.0.0.1:") and f"token={live.token}" in live.page_url
True
"""

from __future__ import annotations

import collections
import logging
import secrets
import threading
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import foxglove
import orjson
from foxglove.websocket import Capability, ServerListener

from labkit.live.calibration import MAX_RMS_RESIDUAL_M, CalibrationError, check_fit, fit_rigid
from labkit.live.proxy import AuthProxy, LiveServerError, ProxyStats
from labkit.live.publisher import Publisher
from labkit.live.tls import TlsFiles, is_loopback, lan_address, ssl_context, study_certificate
from labkit.spec.channels import (
    AR_CALIBRATION,
    AR_RENDERED,
    AR_SCENE,
    CHANNELS,
    CONTROL_TICK,
    TF,
    schema_bytes,
)

__all__ = [
    "CLIENT_TOPICS",
    "LiveServer",
    "LiveStatus",
    "default_pacing",
    "parse_address",
    "web_file",
]

#: The only topics a client may publish on.
CLIENT_TOPICS = (AR_RENDERED, AR_CALIBRATION)
_CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
                  ".txt": "text/plain; charset=utf-8", ".css": "text/css; charset=utf-8",
                  ".json": "application/json"}
_log = logging.getLogger("labkit.live")


def parse_address(text: str) -> tuple[str, int]:
    """``[HOST:]PORT`` → (host, port); host defaults to loopback.

    Examples
    --------
    >>> parse_address("8765"), parse_address("0.0.0.0:0"), parse_address("[::1]:9000")
    (('127.0.0.1', 8765), ('0.0.0.0', 0), ('::1', 9000))
    >>> parse_address("lab:http")
    Traceback (most recent call last):
    ...
    labkit.live.proxy.LiveServerError: --live expects [HOST:]PORT with PORT 0-65535 ...
    """
    host, sep, port = text.rpartition(":")
    host = host.strip("[]") if sep else "127.0.0.1"
    try:
        number = int(port)
    except ValueError:
        number = -1
    if not 0 <= number <= 65535 or (sep and not host):
        raise LiveServerError(
            f"--live expects [HOST:]PORT with PORT 0-65535 (0 picks a free one); got {text!r}")
    return host, number


def default_pacing(monitor_rate_hz: float = 30.0) -> dict[str, tuple[str, float]]:
    """How each recorded topic is published live (see :mod:`labkit.live.publisher`).

    The AR scene and ``/tf`` go out frame by frame; per-tick channels at ``monitor_rate_hz``;
    events all. The control loop's own bookkeeping (``/control/tick``) stays in the file.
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


def web_file(path: str) -> tuple[bytes, str] | None:
    """The headset page's file at URL ``path`` (``/`` is the page), from the installed package."""
    if path in ("/", "/index.html"):
        name = "index.html"
    elif path.startswith("/assets/") and "/" not in path[8:] and ".." not in path:
        name = path[1:]
    else:
        return None
    file = resources.files("labkit.live").joinpath("web", *name.split("/"))
    try:
        data = file.read_bytes()
    except (FileNotFoundError, IsADirectoryError):
        return None
    suffix = "." + name.rsplit(".", 1)[-1]
    return data, _CONTENT_TYPES.get(suffix, "application/octet-stream")


@dataclass(frozen=True)
class LiveStatus:
    """The live server as ``devices check`` and the session's status line show it."""

    page_url: str
    ws_url: str
    clients: int
    headset_connected: bool
    calibrated: bool
    calibration_rms_m: float | None
    frames_rendered: int
    last_round_trip_ms: float | None
    refused: int
    dropped: int


class _Listener(ServerListener):
    """The SDK's callbacks (they run on the SDK's threads): client channels → handlers."""

    def __init__(self, server: LiveServer) -> None:
        self._server = server
        self._topics: dict[tuple[int, int], str] = {}

    def on_client_advertise(self, client: Any, channel: Any) -> None:
        self._topics[(client.id, channel.id)] = channel.topic

    def on_client_unadvertise(self, client: Any, client_channel_id: int) -> None:
        self._topics.pop((client.id, client_channel_id), None)

    def on_subscribe(self, client: Any, channel: Any) -> None:
        if channel.topic in (AR_CALIBRATION, TF):
            self._server.republish_calibration()

    def on_message_data(self, client: Any, client_channel_id: int, data: bytes) -> None:
        topic = self._topics.get((client.id, client_channel_id))
        if topic == AR_RENDERED:
            self._server.on_rendered(f"ws-{client.id}", data)
        elif topic == AR_CALIBRATION:
            self._server.on_calibration(f"ws-{client.id}", data)


class LiveServer:
    """Serve a session's channels live (see the module's docstring).

    Parameters
    ----------
    host : str
        Interface to listen on; loopback by default. Anything else requires TLS.
    port : int
        Public port; 0 picks a free one (:attr:`port` after :meth:`start`).
    token : str, optional
        The session's token; a fresh random one by default.
    tls : TlsFiles, optional
        The lab's certificate and key.
    tls_folder : path, optional
        Where labkit keeps (and if needed makes) the study's own certificate, used off loopback
        when ``tls`` is not given.
    monitor_rate_hz : float
        Rate of the per-tick channels on the live view.
    client_backlog : int
        Data frames queued per client before its oldest is dropped.
    calibration_file : path, optional
        Where an accepted calibration is stored with the session (and restored from).
    max_rms_residual_m : float
        Calibrations with a larger RMS residual are refused.
    topics : iterable of str, optional
        Recorded topics to advertise; default every topic of :func:`default_pacing`. A replay
        passes ``()`` and advertises the file's channels with :meth:`advertise`.
    """

    def __init__(self, host: str = "127.0.0.1", port: int = 0, *, token: str | None = None,
                 tls: TlsFiles | None = None, tls_folder: Path | None = None,
                 monitor_rate_hz: float = 30.0, client_backlog: int = 8,
                 calibration_file: Path | None = None,
                 max_rms_residual_m: float = MAX_RMS_RESIDUAL_M,
                 topics: Iterable[str] | None = None, name: str = "labkit") -> None:
        self.host, self._port = host, port
        self.token = token or secrets.token_urlsafe(18)
        self._tls, self._tls_folder = tls, tls_folder
        pacing = default_pacing(monitor_rate_hz)
        chosen = pacing if topics is None else {t: pacing[t] for t in topics}
        self._pacing = chosen
        self._backlog = client_backlog
        self._calibration_file = calibration_file
        self.max_rms_residual_m = max_rms_residual_m
        self._name = name
        self._sdk: Any = None
        self._context: Any = None
        self._channels: dict[str, Any] = {}
        self._proxy: AuthProxy | None = None
        self._publisher = Publisher(self._send, chosen)
        self._lock = threading.Lock()
        self._write: Callable[[str, int, Any], None] | None = None
        self._clock_ns: Callable[[], int] = time.time_ns
        self.scheme = "http"
        #: The calibration verdict in use (the ``/ar/calibration`` message), or None.
        self.calibration: dict[str, Any] | None = None
        #: Round trips publish → render → echo, nanoseconds (most recent last).
        self.round_trips_ns: collections.deque[int] = collections.deque(maxlen=100_000)
        #: Echoes received, per client.
        self.rendered: collections.Counter[str] = collections.Counter()

    @classmethod
    def for_study(cls, study: Path | None, host: str = "127.0.0.1", port: int = 0, *,
                  tls: TlsFiles | None = None, **options: Any) -> LiveServer:
        """A server for a study folder: its certificate in ``<study>/live/tls/`` (made when
        needed off loopback) and the headset's calibration stored in
        ``<study>/live/calibration.json``."""
        if study is None:
            return cls(host, port, tls=tls, **options)
        folder = Path(study) / "live"
        folder.mkdir(exist_ok=True)
        return cls(host, port, tls=tls, tls_folder=folder / "tls",
                   calibration_file=folder / "calibration.json", **options)

    # -- lifecycle --------------------------------------------------------------------------

    @property
    def port(self) -> int:
        """The public port (the actual one once started)."""
        return self._port

    @property
    def running(self) -> bool:
        return self._sdk is not None

    def start(self) -> LiveServer:
        """Start the SDK server, the proxy and the publisher; a clear error if it cannot."""
        if self._sdk is not None:
            return self
        context = self._ssl()
        self._context = foxglove.Context()
        try:
            self._sdk = foxglove.start_server(
                name=self._name, host="127.0.0.1", port=0, context=self._context,
                capabilities=[Capability.ClientPublish], supported_encodings=["json"],
                server_listener=_Listener(self),
            )
        except Exception as error:  # the SDK raises RuntimeError for its own failures
            raise LiveServerError(
                f"cannot start the Foxglove server on loopback: {error}") from None
        for topic in self._pacing:
            name = CHANNELS[topic].schema_name
            self.advertise(topic, name, "jsonschema", schema_bytes(name))
        self._proxy = AuthProxy(
            self.host, self._port, upstream_port=int(self._sdk.port), token=self.token,
            files=web_file, ssl_context=context, allowed_topics=CLIENT_TOPICS,
            client_backlog=self._backlog)
        try:
            self._port = self._proxy.start()
        except LiveServerError:
            self._sdk.stop()
            self._sdk = None
            raise
        self._restore_calibration()
        self._publisher.start()
        return self

    def stop(self) -> None:
        """Stop publishing, close every client, free the ports."""
        if self._sdk is None:
            return
        self._publisher.stop()
        if self._proxy is not None:
            self._proxy.stop()
        for channel in self._channels.values():
            channel.close()
        self._channels.clear()
        self._sdk.stop()
        self._sdk = None

    def __enter__(self) -> LiveServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _ssl(self) -> Any:
        files = self._tls
        if files is None and not is_loopback(self.host):
            if self._tls_folder is None:
                raise LiveServerError(
                    f"TLS certificate missing: serving on {self.host} (not loopback) needs "
                    "HTTPS/WSS for WebXR; give --tls-cert/--tls-key, or run inside a study "
                    "folder so labkit can make the study's certificate")
            files = study_certificate(self._tls_folder, self.host)
        if files is None:
            return None
        self.scheme = "https"
        return ssl_context(files)

    # -- URLs -------------------------------------------------------------------------------

    @property
    def _url_host(self) -> str:
        host = lan_address() if self.host in ("", "0.0.0.0", "::") else self.host
        return f"[{host}]" if ":" in host else host

    @property
    def page_url(self) -> str:
        """The headset page's URL, token included."""
        return f"{self.scheme}://{self._url_host}:{self._port}/?token={self.token}"

    @property
    def ws_url(self) -> str:
        """The WebSocket URL (subprotocol ``foxglove.sdk.v1``), token included."""
        ws = "wss" if self.scheme == "https" else "ws"
        return f"{ws}://{self._url_host}:{self._port}/ws?token={self.token}"

    def ready_line(self) -> str:
        """The one JSON line ``labkit live replay`` prints: ``{"ws", "page", "token"}``."""
        return orjson.dumps({"ws": self.ws_url, "page": self.page_url,
                             "token": self.token}).decode()

    # -- publishing -------------------------------------------------------------------------

    def advertise(self, topic: str, schema_name: str, schema_encoding: str, schema: bytes,
                  message_encoding: str = "json") -> None:
        """Advertise a channel (a replay advertises its file's channels this way)."""
        if topic in self._channels:
            return
        self._channels[topic] = foxglove.Channel(
            topic, schema=foxglove.Schema(name=schema_name, encoding=schema_encoding,
                                          data=schema),
            message_encoding=message_encoding, context=self._context)

    def offer(self, topic: str, log_time_ns: int, payload: Any) -> None:
        """Hand a message over for publishing (cheap; any thread; never blocks)."""
        self._publisher.offer(topic, log_time_ns, payload)

    def offer_many(self, log_time_ns: int, messages: Any) -> None:
        """Hand over one control tick's ``(topic, payload)`` pairs."""
        self._publisher.offer_many(log_time_ns, messages)

    def log(self, topic: str, log_time_ns: int, data: bytes) -> None:
        """Publish encoded bytes now, on the caller's thread (replay and server events)."""
        channel = self._channels.get(topic)
        if channel is not None:
            channel.log(data, log_time=log_time_ns)

    _send = log

    def clear_session(self) -> None:
        """Tell every client to reset (a replay starting over)."""
        if self._sdk is not None:
            self._sdk.clear_session()

    # -- trials -----------------------------------------------------------------------------

    def begin_trial(self, write: Callable[[str, int, Any], None],
                    clock_ns: Callable[[], int]) -> None:
        """Record client echoes with this trial's ``write`` and stamp them on ``clock_ns``.

        The calibration in use is recorded at once, so every trial file holds the transform
        its scene was shown with.
        """
        with self._lock:
            self._write, self._clock_ns = write, clock_ns
        if self.calibration is not None:
            t = clock_ns()
            write(AR_CALIBRATION, t, self.calibration)
            write(TF, t, self._headset_tf(t))
        self.republish_calibration()

    def tap(self, recorder: Any) -> Any:
        """``recorder`` wrapped so that every message written to it is also offered here."""
        from labkit.live.tap import LiveTap

        return LiveTap(recorder, self)

    def wait_for_headset(self, timeout_s: float, *, calibrated: bool = True) -> LiveStatus:
        """Wait up to ``timeout_s`` for a headset page to connect (and, by default, to be
        calibrated); return the status either way."""
        deadline = time.monotonic() + timeout_s
        while True:
            status = self.status()
            if status.headset_connected and (status.calibrated or not calibrated):
                return status
            if time.monotonic() >= deadline:
                return status
            time.sleep(0.1)

    def end_trial(self) -> None:
        """Stop recording echoes (the trial's recorder is about to close)."""
        with self._lock:
            self._write, self._clock_ns = None, time.time_ns

    def _record(self, topic: str, t_ns: int, payload: dict[str, Any]) -> None:
        with self._lock:
            write = self._write
        if write is not None:
            try:
                write(topic, t_ns, payload)
            except Exception as error:  # a closed recorder must not kill the SDK's thread
                _log.warning("live: could not record %s: %s", topic, error)
        self.offer(topic, t_ns, payload)

    # -- what clients send ------------------------------------------------------------------

    def on_rendered(self, client: str, data: bytes) -> None:
        """A headset's echo of a rendered frame: stamp, record, keep the round trip."""
        received = self._clock_ns()
        try:
            echo = orjson.loads(data)
            frame = int(echo["log_time_ns"])
            entities = int(echo.get("entities", 0))
            client_ms = echo.get("client_time_ms")
            client_ms = float(client_ms) if client_ms is not None else None
        except (orjson.JSONDecodeError, KeyError, TypeError, ValueError):
            _log.warning("live: ignored a malformed /ar/rendered message from %s: %.80r",
                         client, data)
            return
        message = {"frame_log_time_ns": frame, "received_ns": received,
                   "round_trip_ns": received - frame, "entities": entities, "client": client,
                   "client_time_ms": client_ms}
        self.rendered[client] += 1
        self.round_trips_ns.append(received - frame)
        self._record(AR_RENDERED, received, message)

    def on_calibration(self, client: str | None, data: bytes) -> dict[str, Any]:
        """Fit, check, record and (if accepted) store and publish a calibration request."""
        t = self._clock_ns()
        robot: Any = []
        headset: Any = []
        verdict: dict[str, Any] = {"accepted": False, "reason": None, "rotation": None,
                                   "translation": None, "rms_residual_m": None,
                                   "max_residual_m": None,
                                   "max_rms_residual_m": self.max_rms_residual_m,
                                   "client": client}
        try:
            request = orjson.loads(data)
            robot, headset = request["robot_points"], request["headset_points"]
            fit = fit_rigid(robot, headset)
            verdict.update(fit.as_message())
            check_fit(fit, self.max_rms_residual_m)
        except CalibrationError as error:
            verdict["reason"] = str(error)
        except (orjson.JSONDecodeError, KeyError, TypeError):
            verdict["reason"] = ("calibration: expected {robot_points: [[x, y, z], ...], "
                                 "headset_points: [[x, y, z], ...]}; got a malformed message")
        else:
            verdict["accepted"] = True
        verdict["robot_points"] = _point_list(robot)
        verdict["headset_points"] = _point_list(headset)
        if verdict["accepted"]:
            self.calibration = verdict
            self._store_calibration(verdict)
            _log.info("live: calibration accepted from %s (RMS %.4f m)", client,
                      verdict["rms_residual_m"])
        else:
            _log.warning("live: %s", verdict["reason"])
        self._record(AR_CALIBRATION, t, verdict)
        if verdict["accepted"]:
            self._record(TF, t, self._headset_tf(t))
        return verdict

    def republish_calibration(self) -> None:
        """Publish the calibration in use again (a client that joined late gets it)."""
        if self.calibration is None or self._sdk is None:
            return
        t = self._clock_ns()
        self.offer(AR_CALIBRATION, t, self.calibration)
        self.offer(TF, t, self._headset_tf(t))

    def _headset_tf(self, t_ns: int) -> dict[str, Any]:
        cal = self.calibration or {}
        return {"timestamp": {"sec": t_ns // 1_000_000_000, "nsec": t_ns % 1_000_000_000},
                "parent_frame_id": "headset", "child_frame_id": "robot_base",
                "translation": cal["translation"], "rotation": cal["rotation"]}

    def _store_calibration(self, verdict: Mapping[str, Any]) -> None:
        path = self._calibration_file
        if path is None:
            return
        tmp = path.with_suffix(".tmp")
        tmp.write_bytes(orjson.dumps(verdict, option=orjson.OPT_INDENT_2))
        tmp.replace(path)

    def _restore_calibration(self) -> None:
        path = self._calibration_file
        if path is None or not path.is_file():
            return
        try:
            stored = orjson.loads(path.read_bytes())
            check_fit(fit_rigid(stored["robot_points"], stored["headset_points"]),
                      self.max_rms_residual_m)
        except (CalibrationError, orjson.JSONDecodeError, KeyError, TypeError) as error:
            _log.warning("live: ignored the stored calibration %s (%s); calibrate again", path,
                         error)
            return
        self.calibration = {**stored, "client": None}

    # -- status -----------------------------------------------------------------------------

    def status(self) -> LiveStatus:
        """Clients, headset, calibration, echoes, refusals and drops, now."""
        stats = self._proxy.stats if self._proxy is not None else ProxyStats()
        last = self.round_trips_ns[-1] / 1e6 if self.round_trips_ns else None
        cal = self.calibration
        return LiveStatus(
            page_url=self.page_url, ws_url=self.ws_url, clients=stats.clients,
            headset_connected=stats.headsets > 0, calibrated=cal is not None,
            calibration_rms_m=cal["rms_residual_m"] if cal else None,
            frames_rendered=sum(self.rendered.values()), last_round_trip_ms=last,
            refused=stats.refused, dropped=stats.dropped + self._publisher.dropped)


def _point_list(points: Any) -> list[list[float]]:
    try:
        return [[float(v) for v in p][:3] for p in points if len(p) == 3]
    except (TypeError, ValueError):
        return []

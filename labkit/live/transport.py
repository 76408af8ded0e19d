"""How the live server reaches its clients: the SDK's server on loopback behind labkit's gate.

:class:`Transport` runs ``foxglove-sdk``'s WebSocket server on a loopback port (it speaks the
Foxglove protocol; labkit does not re-implement it) and labkit's
:class:`~labkit.live.proxy.AuthProxy` on the public port (the token, the allow-list of what a
client may publish, per-client queues, the headset page's files, TLS off loopback). It owns the
channels and their schemas, the URLs a client is given, and hands what a client publishes (on
:data:`CLIENT_TOPICS` only) to the callables it was made with, so it knows nothing of what an
echo or a calibration means.

Examples
--------
>>> got = []
>>> with Transport(on_message=lambda *m: got.append(m), on_subscribe=got.append) as link:
...     link.ws_url.startswith("ws://127.0.0.1:") and f"token={link.token}" in link.page_url
True
"""

from __future__ import annotations

import collections
import re
import secrets
import ssl
import threading
from collections.abc import Callable, Iterable
from importlib import resources
from pathlib import Path

import foxglove
import orjson
from foxglove.websocket import (
    Capability,
    ChannelView,
    Client,
    ClientChannel,
    ServerListener,
    WebSocketServer,
)

from labkit.channels import (
    AR_CALIBRATION,
    AR_RENDERED,
    AR_SCENE,
    CHANNELS,
    TF,
    TRIAL_EVENTS,
    schema_bytes,
)
from labkit.live.proxy import AuthProxy, LiveServerError, ProxyStats
from labkit.live.tls import TlsFiles, is_loopback, lan_address, ssl_context, study_certificate

__all__ = [
    "CLIENT_TOPICS",
    "PAGE_CHANNELS_PATH",
    "TRIAL_OVER_EVENTS",
    "Transport",
    "page_channels",
    "parse_address",
    "web_file",
]

#: The only topics a client may publish on.
CLIENT_TOPICS = (AR_RENDERED, AR_CALIBRATION)
#: The ``/trial/events`` events that end a trial (written by ``labkit.study.trial_messages``;
#: how it ended is the event's ``data.end_reason``): the headset page clears its scene on them.
TRIAL_OVER_EVENTS = ("end", "abort")
#: Where the page reads its channel names (served from :func:`page_channels`, not a file).
PAGE_CHANNELS_PATH = "/assets/labkit-channels.json"
#: What a file of the page's bundle may be called: no folders, no dot files, a short name.
_ASSET_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
_CONTENT_TYPES = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".txt": "text/plain; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".json": "application/json",
}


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
            f"--live expects [HOST:]PORT with PORT 0-65535 (0 picks a free one); got {text!r}"
        )
    return host, number


def page_channels() -> bytes:
    """What the headset page needs to know of labkit's channels, as JSON.

    The page subscribes to and publishes on these topics and clears its scene on these events:
    they come from labkit's channel registry at run time, so the page holds no copy of them.

    Examples
    --------
    >>> names = orjson.loads(page_channels())
    >>> names["scene"], names["rendered"], names["trial_over"]
    ('/ar/scene', '/ar/rendered', ['end', 'abort'])
    """
    return orjson.dumps(
        {
            "scene": AR_SCENE,
            "tf": TF,
            "events": TRIAL_EVENTS,
            "calibration": AR_CALIBRATION,
            "rendered": AR_RENDERED,
            "trial_over": list(TRIAL_OVER_EVENTS),
        }
    )


def web_file(path: str) -> tuple[bytes, str] | None:
    """The headset page's file at URL ``path`` (``/`` is the page), from the installed package;
    :data:`PAGE_CHANNELS_PATH` is made from the channel registry."""
    if path == PAGE_CHANNELS_PATH:
        return page_channels(), _CONTENT_TYPES[".json"]
    if path in ("/", "/index.html"):
        name = "index.html"
    elif path.startswith("/assets/") and _ASSET_NAME.fullmatch(path[8:]):
        name = path[1:]
    else:  # no file has such a name (too long, a NUL, a folder, ..): none is opened
        return None
    file = resources.files("labkit.live").joinpath("web", *name.split("/"))
    try:
        data = file.read_bytes()
    except OSError:  # not there, a folder, or unreadable: the page has no such file
        return None
    suffix = "." + name.rsplit(".", 1)[-1]
    return data, _CONTENT_TYPES.get(suffix, "application/octet-stream")


class _Listener(ServerListener):
    """The SDK's callbacks (they run on the SDK's threads): a client's channel id → its topic."""

    def __init__(
        self, on_message: Callable[[str, str, bytes], None], on_subscribe: Callable[[str], None]
    ) -> None:
        self._on_message = on_message
        self._on_subscribe = on_subscribe
        self._topics: dict[tuple[int, int], str] = {}
        self._lock = threading.Lock()
        #: Subscriptions per topic, now (the SDK tells of every one, and of its end).
        self.subscribers: collections.Counter[str] = collections.Counter()

    def on_client_advertise(self, client: Client, channel: ClientChannel) -> None:
        self._topics[(client.id, channel.id)] = channel.topic

    def on_client_unadvertise(self, client: Client, client_channel_id: int) -> None:
        self._topics.pop((client.id, client_channel_id), None)

    def on_subscribe(self, client: Client, channel: ChannelView) -> None:
        with self._lock:
            self.subscribers[channel.topic] += 1
        self._on_subscribe(channel.topic)

    def on_unsubscribe(self, client: Client, channel: ChannelView) -> None:
        with self._lock:
            self.subscribers[channel.topic] -= 1

    def on_message_data(self, client: Client, client_channel_id: int, data: bytes) -> None:
        topic = self._topics.get((client.id, client_channel_id))
        if topic in CLIENT_TOPICS:
            self._on_message(topic, f"ws-{client.id}", data)


class Transport:
    """The SDK server on loopback and the token-checking proxy on the public port.

    Parameters
    ----------
    host : str
        Interface to listen on; loopback by default. Anything else requires TLS.
    port : int
        Public port; 0 picks a free one (:attr:`port` after :meth:`start`).
    on_message : callable
        ``on_message(topic, client, data)``: a client published ``data`` (JSON bytes) on one of
        :data:`CLIENT_TOPICS`; ``client`` names the connection (``ws-<id>``). Called on the
        SDK's thread.
    on_subscribe : callable
        ``on_subscribe(topic)``: a client subscribed to ``topic`` (on the SDK's thread).
    token : str, optional
        The session's token; a fresh random one by default.
    tls : TlsFiles, optional
        The lab's certificate and key.
    tls_folder : path, optional
        Where labkit keeps (and if needed makes) the study's own certificate, used off loopback
        when ``tls`` is not given.
    client_backlog : int
        Data frames queued per client before its oldest is dropped.
    name : str
        The server's name as a Foxglove client shows it.
    """

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 0,
        *,
        on_message: Callable[[str, str, bytes], None],
        on_subscribe: Callable[[str], None],
        token: str | None = None,
        tls: TlsFiles | None = None,
        tls_folder: Path | None = None,
        client_backlog: int = 8,
        name: str = "labkit",
    ) -> None:
        self.host, self._port = host, port
        self.token = token or secrets.token_urlsafe(18)
        self._tls, self._tls_folder = tls, tls_folder
        self._backlog = client_backlog
        self._name = name
        self._listener = _Listener(on_message, on_subscribe)
        self._sdk: WebSocketServer | None = None
        self._context: foxglove.Context | None = None
        self._channels: dict[str, foxglove.Channel] = {}
        self._proxy: AuthProxy | None = None
        #: ``https`` once started with TLS (then the WebSocket is ``wss``).
        self.scheme = "http"

    # -- lifecycle --------------------------------------------------------------------------

    @property
    def port(self) -> int:
        """The public port (the actual one once started)."""
        return self._port

    @property
    def running(self) -> bool:
        return self._sdk is not None

    def start(self, topics: Iterable[str] = ()) -> Transport:
        """Start the SDK server with ``topics`` (recorded channels) advertised, then the proxy.

        The channels exist before the public port opens, so a client's first ``advertise``
        already lists them. A clear :class:`LiveServerError` if either cannot start.
        """
        if self._sdk is not None:
            return self
        context = self._ssl()
        self._context = foxglove.Context()
        try:
            self._sdk = foxglove.start_server(
                name=self._name,
                host="127.0.0.1",
                port=0,
                context=self._context,
                capabilities=[Capability.ClientPublish],
                supported_encodings=["json"],
                server_listener=self._listener,
            )
        except Exception as error:  # the SDK raises RuntimeError for its own failures
            raise LiveServerError(
                f"cannot start the Foxglove server on loopback: {error}"
            ) from None
        for topic in topics:
            name = CHANNELS[topic].schema_name
            self.advertise(topic, name, "jsonschema", schema_bytes(name))
        self._proxy = AuthProxy(
            self.host,
            self._port,
            upstream_port=int(self._sdk.port),
            token=self.token,
            files=web_file,
            ssl_context=context,
            allowed_topics=CLIENT_TOPICS,
            client_backlog=self._backlog,
        )
        try:
            self._port = self._proxy.start()
        except LiveServerError:
            self._sdk.stop()
            self._sdk = None
            raise
        return self

    def stop(self) -> None:
        """Close every client and channel, free the ports."""
        if self._sdk is None:
            return
        if self._proxy is not None:
            self._proxy.stop()
        for channel in self._channels.values():
            channel.close()
        self._channels.clear()
        self._sdk.stop()
        self._sdk = None

    def __enter__(self) -> Transport:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _ssl(self) -> ssl.SSLContext | None:
        files = self._tls
        if files is None and not is_loopback(self.host):
            if self._tls_folder is None:
                raise LiveServerError(
                    f"TLS certificate missing: serving on {self.host} (not loopback) needs "
                    "HTTPS/WSS for WebXR; give --tls-cert/--tls-key, or use a study folder "
                    "(a trial inside one, for replay) so labkit can make the study's "
                    "certificate in <study>/live/tls/"
                )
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
        return orjson.dumps(
            {"ws": self.ws_url, "page": self.page_url, "token": self.token}
        ).decode()

    # -- channels ---------------------------------------------------------------------------

    def advertise(
        self,
        topic: str,
        schema_name: str,
        schema_encoding: str,
        schema: bytes,
        message_encoding: str = "json",
    ) -> None:
        """Advertise a channel (once per topic; a replay advertises its file's channels)."""
        if topic in self._channels:
            return
        self._channels[topic] = foxglove.Channel(
            topic,
            schema=foxglove.Schema(name=schema_name, encoding=schema_encoding, data=schema),
            message_encoding=message_encoding,
            context=self._context,
        )

    def log(self, topic: str, log_time_ns: int, data: bytes) -> None:
        """Send encoded bytes on ``topic`` now, on the caller's thread (unknown topics: none)."""
        channel = self._channels.get(topic)
        if channel is not None:
            channel.log(data, log_time=log_time_ns)

    def clear_session(self) -> None:
        """Tell every client to reset (a replay starting over)."""
        if self._sdk is not None:
            self._sdk.clear_session()

    def subscribers(self, topic: str) -> int:
        """Clients subscribed to ``topic`` now: a message logged once this is positive reaches
        them (what a test waits for rather than for a while)."""
        return max(self._listener.subscribers[topic], 0)

    @property
    def stats(self) -> ProxyStats:
        """What the gate has seen: clients, headsets, refusals, drops (zeros before start)."""
        return self._proxy.stats if self._proxy is not None else ProxyStats()

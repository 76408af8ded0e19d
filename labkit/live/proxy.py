"""labkit's gate in front of the Foxglove SDK server: token, page, client-publish allow-list.

``foxglove-sdk``'s WebSocket server has no authentication, so it listens on a loopback port
only, and this proxy listens on the public one. For each connection it

* refuses (HTTP 401) a missing or wrong ``?token=`` — on the WebSocket and on the page — and
  logs the refusal (one line: what, from where);
* serves the headset page (``/``, token required) and its static bundle (``/assets/…``, public
  code shipped in the Python package, no token needed), with TLS when configured;
* relays the WebSocket to the SDK server (subprotocol ``foxglove.sdk.v1``; it also accepts a
  client offering the older ``foxglove.websocket.v1``, as Lichtblick does: the wire format is
  the same), letting through from the client only subscriptions and advertisements of the
  allowed topics (``/ar/rendered``, ``/ar/calibration``) and their messages;
* gives each client a small outgoing queue: when a client is slow or stalled, its oldest data
  frames are dropped, never anyone else's, and never back into the SDK or the control loop;
* bounds what a hostile client can cost: connections without a request yet are capped (the
  oldest closed for a new one, :mod:`labkit.live.gate`) and get :data:`HANDSHAKE_TIMEOUT_S`,
  clients and the channels each may advertise are capped, an unknown ``/assets/`` path is a
  quiet 404, and every refusal, block or loop error is a warning line at most once a second
  (or five) per kind, with a count, never a traceback per occurrence.

The proxy runs its own asyncio loop on its own thread.
"""

from __future__ import annotations

import asyncio
import collections
import concurrent.futures
import contextlib
import hmac
import http
import logging
import ssl
import threading
from collections.abc import Callable, Collection, Hashable, Mapping
from dataclasses import dataclass
from typing import Any
from urllib.parse import parse_qs, urlsplit

import orjson

from labkit.errors import DeviceError
from labkit.live.faults import Throttle
from labkit.live.gate import ConnectionGate, fd_budget, gated_connection

__all__ = ["MAX_CLIENT_CHANNELS", "SUBPROTOCOLS", "AuthProxy", "LiveServerError", "ProxyStats"]

#: Subprotocols a client may offer; the SDK upstream always gets the first.
SUBPROTOCOLS = ("foxglove.sdk.v1", "foxglove.websocket.v1")
_CLIENT_OPS = frozenset({"subscribe", "unsubscribe", "unadvertise"})
_MESSAGE_DATA = 0x01  # opcode of a data message, both directions
_CONTROL_BACKLOG = 2048
#: Seconds a connection has to complete its request and WebSocket handshake (TLS included).
HANDSHAKE_TIMEOUT_S = 5.0
#: Channels one client may advertise: the page advertises one per topic it publishes on (two),
#: a reconnecting page a few more; beyond this a client is not a headset page.
MAX_CLIENT_CHANNELS = 16

_log = logging.getLogger("labkit.live")


class LiveServerError(DeviceError):
    """The live server cannot start or serve as asked (port busy, certificate missing, ...)."""


@dataclass
class ProxyStats:
    """What the gate has seen since it started."""

    #: WebSocket clients connected now.
    clients: int = 0
    #: Of them, those that advertised ``/ar/rendered`` (headset pages).
    headsets: int = 0
    #: Connections and page loads refused (bad or missing token, no subprotocol).
    refused: int = 0
    #: Data frames dropped for slow clients.
    dropped: int = 0
    #: Client messages and advertised channels blocked by the allow-list or the channel cap.
    blocked: int = 0
    #: Connections closed before their request came, to make room (see :mod:`labkit.live.gate`).
    evicted: int = 0


class _Outbox:
    """A client's outgoing queue: control messages kept, data frames capped (oldest dropped)."""

    def __init__(self, data_limit: int) -> None:
        self.items: collections.deque[tuple[bool, str | bytes]] = collections.deque()
        self.data = 0
        self.limit = data_limit
        self.ready = asyncio.Event()

    def put(self, message: str | bytes) -> int:
        """Queue ``message``; return how many data frames were dropped to make room."""
        is_data = isinstance(message, bytes) and message[:1] == b"\x01"
        dropped = 0
        if is_data:
            while self.data >= self.limit:
                for k, (data, _) in enumerate(self.items):
                    if data:
                        del self.items[k]
                        break
                self.data -= 1
                dropped += 1
            self.data += 1
        elif len(self.items) > _CONTROL_BACKLOG:
            raise ConnectionError("client too slow for control messages")
        self.items.append((is_data, message))
        self.ready.set()
        return dropped

    async def get(self) -> str | bytes:
        while not self.items:
            self.ready.clear()
            await self.ready.wait()
        is_data, message = self.items.popleft()
        if is_data:
            self.data -= 1
        return message


class AuthProxy:
    """The public listener: checks the token, serves the page, relays to the SDK server.

    Parameters
    ----------
    host, port : str, int
        Where to listen (port 0 picks a free one; see :attr:`port` after :meth:`start`).
    upstream_port : int
        The SDK server's loopback port.
    token : str
        The session's token; every WebSocket and page URL must carry ``?token=<token>``.
    files : callable
        ``files(path) -> (bytes, content_type) | None`` for the page and its assets.
    ssl_context : ssl.SSLContext, optional
        TLS for ``https://`` and ``wss://`` (required off loopback; see the server).
    allowed_topics : collection of str
        Topics a client may advertise and publish on.
    client_backlog : int
        Data frames queued per client before the oldest is dropped.
    max_channels : int
        Channels one client may advertise (a headset needs two); more are refused.
    max_pending, max_clients : int, optional
        Connections held before their request arrives (the oldest is closed for a new one) and
        clients connected at once (more get HTTP 503); default :func:`~labkit.live.gate.
        fd_budget`, far below the process's file-descriptor limit.
    """

    def __init__(
        self,
        host: str,
        port: int,
        *,
        upstream_port: int,
        token: str,
        files: Callable[[str], tuple[bytes, str] | None],
        ssl_context: ssl.SSLContext | None,
        allowed_topics: Collection[str],
        client_backlog: int = 8,
        max_channels: int = MAX_CLIENT_CHANNELS,
        max_pending: int | None = None,
        max_clients: int | None = None,
    ) -> None:
        self.host, self.port = host, port
        self.upstream_port = upstream_port
        self._token = token
        self._files = files
        self._ssl = ssl_context
        self._allowed = frozenset(allowed_topics)
        self._backlog = client_backlog
        self._max_channels = max_channels
        pending, clients = fd_budget()
        self._max_clients = clients if max_clients is None else max_clients
        self.stats = ProxyStats()
        self._gate = ConnectionGate(pending if max_pending is None else max_pending, self._evicted)
        # Reports of what happens in bulk (evictions, accept errors): once, then every 5 s.
        self._throttle = Throttle(5_000_000_000)
        self._warnings = Throttle(1_000_000_000)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._server: Any = None
        self._stopped: asyncio.Event | None = None

    # -- lifecycle --------------------------------------------------------------------------

    def start(self) -> int:
        """Listen; return the port. Raises :class:`LiveServerError` if the port is taken."""
        ready: concurrent.futures.Future[int] = concurrent.futures.Future()
        self._thread = threading.Thread(
            target=self._run, args=(ready,), name="LiveProxy", daemon=True
        )
        self._thread.start()
        try:
            self.port = ready.result(timeout=10)
        except OSError as error:
            self._thread.join(timeout=5)
            raise LiveServerError(
                f"cannot listen for live clients on {self.host}:{self.port}: "
                f"{error.strerror or error}; choose another port with --live HOST:PORT "
                "(0 picks a free one)"
            ) from None
        return self.port

    def stop(self) -> None:
        """Close every connection and stop listening."""
        loop, thread = self._loop, self._thread
        if loop is None or thread is None:
            return
        if self._stopped is not None:
            loop.call_soon_threadsafe(self._stopped.set)
        thread.join(timeout=10)
        self._thread = None
        if self.stats.evicted:  # the running reports are throttled: the total, once
            _log.warning(
                "live: %d connection(s) in all were closed for sending no request",
                self.stats.evicted,
            )

    def _run(self, ready: concurrent.futures.Future[int]) -> None:
        loop = asyncio.new_event_loop()
        asyncio.set_event_loop(loop)
        self._loop = loop
        try:
            loop.run_until_complete(self._main(ready))
            # Connections still handshaking when the server closed: end them on this loop.
            pending = asyncio.all_tasks(loop)
            for task in pending:
                task.cancel()
            if pending:
                loop.run_until_complete(asyncio.gather(*pending, return_exceptions=True))
        finally:
            loop.close()
            self._loop = None

    async def _main(self, ready: concurrent.futures.Future[int]) -> None:
        from websockets.asyncio.server import serve

        self._stopped = asyncio.Event()
        asyncio.get_running_loop().set_exception_handler(self._loop_error)
        try:
            server = await serve(
                self._relay,
                self.host,
                self.port,
                ssl=self._ssl,
                process_request=self._check_request,
                select_subprotocol=self._subprotocol,
                create_connection=gated_connection(self._gate),
                open_timeout=HANDSHAKE_TIMEOUT_S,
                compression=None,
                max_size=1 << 20,
                ping_interval=5,
                ping_timeout=10,
                close_timeout=2,
                logger=logging.getLogger("labkit.live.websockets"),
            )
        except OSError as error:
            ready.set_exception(error)
            return
        self._server = server
        ready.set_result(int(next(iter(server.sockets)).getsockname()[1]))
        await self._stopped.wait()
        server.close()
        with contextlib.suppress(Exception):
            await asyncio.wait_for(server.wait_closed(), timeout=5)

    # -- the handshake ----------------------------------------------------------------------

    def _check_request(self, connection: Any, request: Any) -> Any:
        from websockets.datastructures import Headers
        from websockets.http11 import Response

        self._gate.arrived(connection)  # its request is here: no longer half-open
        url = urlsplit(request.path)
        upgrade = "websocket" in request.headers.get("Upgrade", "").lower()
        if not upgrade and url.path.startswith("/assets/"):
            # The bundle is public: no token, and a path no file has is a quiet 404.
            found = self._files(url.path)
            if found is None:
                return _not_found(Response, Headers)
            return _response(Response, Headers, http.HTTPStatus.OK, *found)
        given = parse_qs(url.query).get("token", [""])[0]
        if not hmac.compare_digest(given.encode(), self._token.encode()):
            self.stats.refused += 1
            what = "WebSocket" if upgrade else f"page {url.path[:80]}"
            verdict = "wrong" if given else "missing"
            self._warn(
                (_host(connection), upgrade, verdict),
                f"refused {what} from {_peer(connection)}: {verdict} token",
            )
            return _response(
                Response,
                Headers,
                http.HTTPStatus.UNAUTHORIZED,
                b"labkit live: missing or wrong ?token= in the URL; use the URL "
                b"labkit printed for this session\n",
                "text/plain; charset=utf-8",
            )
        if upgrade:
            if self.stats.clients >= self._max_clients:
                self.stats.refused += 1
                self._warn(
                    (_host(connection), "full"),
                    f"refused WebSocket from {_peer(connection)}: {self.stats.clients} clients "
                    "connected, the most at once",
                )
                return _response(
                    Response,
                    Headers,
                    http.HTTPStatus.SERVICE_UNAVAILABLE,
                    b"labkit live: too many clients connected; close one and retry\n",
                    "text/plain; charset=utf-8",
                )
            return None
        found = self._files(url.path)
        if found is None:
            return _not_found(Response, Headers)
        return _response(Response, Headers, http.HTTPStatus.OK, *found)

    # -- what happens in bulk ---------------------------------------------------------------

    def _evicted(self) -> None:
        self.stats.evicted += 1
        since = self._throttle.due("evicted")
        if since is not None:
            _log.warning(
                "live: closed %d connection(s) that sent no request (%d waiting at most; "
                "%d closed in all)",
                since,
                self._gate.max_pending,
                self.stats.evicted,
            )

    def _loop_error(self, loop: asyncio.AbstractEventLoop, context: dict[str, Any]) -> None:
        """The proxy loop's errors (``accept()`` out of file descriptors, say): one line, then
        at most one every 5 s with how many since, never a traceback per occurrence."""
        error = context.get("exception")
        what = str(context.get("message") or "error")
        since = self._throttle.due((what, type(error).__name__))
        if since is None:
            return
        detail = f"{what}: {error}" if error is not None else what
        more = f" ({since} times since the last report)" if since > 1 else ""
        _log.warning("live: %s%s", detail, more)

    def _subprotocol(self, connection: Any, offered: Any) -> Any:
        from websockets.exceptions import NegotiationError

        for name in offered:
            if name in SUBPROTOCOLS:
                return name
        self.stats.refused += 1
        self._warn(
            (_host(connection), "subprotocol"),
            f"refused WebSocket from {_peer(connection)}: subprotocols "
            f"{list(offered)[:5] or 'none'}, expected {SUBPROTOCOLS[0]}",
        )
        raise NegotiationError(f"expected subprotocol {SUBPROTOCOLS[0]}")

    # -- one connection ---------------------------------------------------------------------

    async def _relay(self, client: Any) -> None:
        from websockets.asyncio.client import connect
        from websockets.typing import Subprotocol

        try:
            upstream = await connect(
                f"ws://127.0.0.1:{self.upstream_port}",
                subprotocols=[Subprotocol(SUBPROTOCOLS[0])],
                compression=None,
                max_size=None,
                open_timeout=5,
                ping_interval=None,
                proxy=None,
            )
        except Exception as error:  # refused, timed out, handshake failed: all one answer
            _log.warning(
                "live: SDK server on 127.0.0.1:%d unreachable: %s", self.upstream_port, error
            )
            await client.close(1011, "labkit live server not ready")
            return
        self.stats.clients += 1
        outbox = _Outbox(self._backlog)
        own: dict[int, str] = {}  # this client's advertised channel id → topic
        headset = [False]
        tasks = [
            asyncio.create_task(self._downstream(upstream, outbox)),
            asyncio.create_task(self._writer(client, outbox)),
            asyncio.create_task(self._upstream(client, upstream, own, headset)),
        ]
        try:
            await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
        finally:
            for task in tasks:
                task.cancel()
            await asyncio.gather(*tasks, return_exceptions=True)
            self.stats.clients -= 1
            if headset[0]:
                self.stats.headsets -= 1
            with contextlib.suppress(Exception):
                await upstream.close()
            with contextlib.suppress(Exception):
                await client.close()

    async def _downstream(self, upstream: Any, outbox: _Outbox) -> None:
        async for message in upstream:
            self.stats.dropped += outbox.put(message)

    @staticmethod
    async def _writer(client: Any, outbox: _Outbox) -> None:
        while True:
            await client.send(await outbox.get())

    async def _upstream(
        self, client: Any, upstream: Any, own: dict[int, str], headset: list[bool]
    ) -> None:
        async for message in client:
            forward = self._filter(message, own, client, headset)
            if forward is not None:
                await upstream.send(forward)

    def _filter(
        self, message: str | bytes, own: dict[int, str], client: Any, headset: list[bool]
    ) -> str | bytes | None:
        if isinstance(message, bytes):
            if (
                len(message) >= 5
                and message[0] == _MESSAGE_DATA
                and int.from_bytes(message[1:5], "little") in own
            ):
                return message
            self._block(client, "binary", f"binary opcode {message[:1].hex() or 'empty'}")
            return None
        try:
            request = orjson.loads(message)
            op = request.get("op")
        except (orjson.JSONDecodeError, AttributeError):
            self._block(client, "text", "a text message that is not a JSON object")
            return None
        if op in _CLIENT_OPS:
            if op == "unadvertise":
                ids = request.get("channelIds")
                for cid in ids if isinstance(ids, list) else ():
                    if isinstance(cid, int):
                        own.pop(cid, None)
            return message
        if op != "advertise":
            self._block(client, "op", f"op {op!r:.60}")
            return None
        channels = request.get("channels")
        if not isinstance(channels, list):
            self._block(client, "advertise", "an advertisement without a list of channels")
            return None
        keep, forbidden, over_cap = [], [], 0
        for chan in channels:
            topic = chan.get("topic") if isinstance(chan, Mapping) else None
            if topic not in self._allowed or not isinstance(chan.get("id"), int):
                forbidden.append(topic)
            elif chan["id"] not in own and len(own) >= self._max_channels:
                over_cap += 1
            else:
                keep.append(chan)
                own[chan["id"]] = topic
                if topic == "/ar/rendered" and not headset[0]:
                    headset[0] = True
                    self.stats.headsets += 1
        # One line per message, whatever it holds: 10,000 refused topics are one warning.
        if forbidden:
            shown = ", ".join(repr(t)[:60] for t in forbidden[:3])
            more = f" and {len(forbidden) - 3} more" if len(forbidden) > 3 else ""
            self._block(
                client,
                "advertise",
                f"advertising {len(forbidden)} channels of topics not allowed ({shown}{more})",
                len(forbidden),
            )
        if over_cap:
            self._block(
                client,
                "over_cap",
                f"advertising {over_cap} channels over the cap of {self._max_channels} a client "
                "may advertise",
                over_cap,
            )
        if not keep:
            return None
        return orjson.dumps({**request, "channels": keep}).decode()

    def _block(self, client: Any, kind: str, what: str, count: int = 1) -> None:
        self.stats.blocked += count
        self._warn(
            (_peer(client), kind),
            f"blocked {what} from client {_peer(client)} (clients may publish only "
            f"{', '.join(sorted(self._allowed))})",
        )

    def _warn(self, key: Hashable, line: str) -> None:
        """Warn ``line``; of one kind (``key``) at most once a second, with how many more came
        since, so a client repeating itself costs the terminal a line a second."""
        since = self._warnings.due(key)
        if since is None:
            return
        more = f" ({since - 1} more like it in the last second)" if since > 1 else ""
        _log.warning("live: %s%s", line, more)


def _host(connection: Any) -> str:
    """The peer's address without its port: a refused host's connections are one kind."""
    return _peer(connection).rsplit(":", 1)[0]


def _peer(connection: Any) -> str:
    try:
        host, port = connection.remote_address[:2]
    except (AttributeError, TypeError, ValueError):
        return "?"
    return f"{host}:{port}"


def _not_found(response: Any, headers: Any) -> Any:
    return _response(
        response, headers, http.HTTPStatus.NOT_FOUND, b"not found\n", "text/plain; charset=utf-8"
    )


def _response(
    response: Any, headers: Any, status: http.HTTPStatus, body: bytes, content_type: str
) -> Any:
    return response(
        status.value,
        status.phrase,
        headers(
            [
                ("Content-Type", content_type),
                ("Content-Length", str(len(body))),
                ("Cache-Control", "no-store"),
                ("X-Content-Type-Options", "nosniff"),
            ]
        ),
        body,
    )

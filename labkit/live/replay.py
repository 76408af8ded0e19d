"""Serve a recorded trial on the live server at its recorded pace (``labkit live replay``).

For trying a headset or a Foxglove layout without running a session, and for the browser tests:
every channel of the file is advertised with the file's own schema and each message is
published with its recorded ``log_time`` when its moment comes (the first message at once).
With ``loop`` the trial starts over when it ends (the clients are told to reset first).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from labkit.errors import RecordError
from labkit.live.server import LiveServer

__all__ = ["replay_trial", "serve_recording"]


def _open(path: Path) -> Any:
    from mcap.reader import make_reader

    if not path.is_file():
        raise RecordError(f"{path} does not exist; give a trial's MCAP file from recordings/")
    handle = path.open("rb")
    try:
        reader = make_reader(handle)
        summary = reader.get_summary()
    except Exception as error:  # the mcap package raises several exception types
        handle.close()
        raise RecordError(
            f"{path} is not a readable MCAP file ({error}); run `labkit recover {path}` "
            "first if it was cut short"
        ) from None
    if summary is None:
        handle.close()
        raise RecordError(f"{path} has no summary section; run `labkit recover {path}` first")
    return handle, reader, summary


def serve_recording(
    live: LiveServer,
    path: Path,
    *,
    loop: bool = False,
    stop: threading.Event | None = None,
    speed: float = 1.0,
) -> int:
    """Publish ``path``'s messages on the running ``live`` server; return how many were sent.

    Parameters
    ----------
    live : LiveServer
        A started server (its own topics are not used; the file's channels are advertised).
    path : Path
        A trial's MCAP file.
    loop : bool
        Start over at the end, until ``stop`` is set.
    stop : threading.Event, optional
        Set it to end the replay early.
    speed : float
        Pace factor: 2 plays twice as fast.
    """
    if speed <= 0:
        raise RecordError(f"replay speed must be > 0; got {speed}")
    stop = stop or threading.Event()
    sent = 0
    first_pass = True
    while first_pass or (loop and not stop.is_set()):
        handle, reader, summary = _open(path)
        with handle:
            for channel in summary.channels.values():
                schema = summary.schemas.get(channel.schema_id)
                if schema is not None:
                    live.advertise(
                        channel.topic,
                        schema.name,
                        schema.encoding,
                        schema.data,
                        channel.message_encoding,
                    )
            if not first_pass:
                live.clear_session()
            start_wall = time.perf_counter()
            start_log: int | None = None
            for _schema, channel, message in reader.iter_messages(log_time_order=True):
                if stop.is_set():
                    break
                if start_log is None:
                    start_log = message.log_time
                due = start_wall + (message.log_time - start_log) / 1e9 / speed
                wait = due - time.perf_counter()
                if wait > 0 and stop.wait(wait):
                    break
                live.log(channel.topic, message.log_time, message.data)
                sent += 1
        first_pass = False
    return sent


def replay_trial(
    path: Path,
    *,
    host: str = "127.0.0.1",
    port: int = 0,
    loop: bool = False,
    token: str | None = None,
    on_ready: Callable[[LiveServer], None] | None = None,
    stop: threading.Event | None = None,
    speed: float = 1.0,
    **server_options: Any,
) -> int:
    """Start a live server for ``path``, call ``on_ready(server)``, replay, stop; messages sent.

    ``server_options`` go to :class:`LiveServer` (``tls``, ``tls_folder``, ...).
    """
    _open(path)[0].close()  # a bad file fails before any port is opened
    with LiveServer(host, port, token=token, topics=(), **server_options) as live:
        if on_ready is not None:
            on_ready(live)
        return serve_recording(live, path, loop=loop, stop=stop, speed=speed)

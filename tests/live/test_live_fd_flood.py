"""A flood of half-open connections against a session's live server (issue 27, item 2).

The session runs in a subprocess with a lab desktop's small file-descriptor limit, holding its
participant's session lock and watching it for stop requests as ``session run`` does; the test
opens hundreds of connections that send half a request and then nothing. Only a real stop
request may stop the session, a well-behaved client must be served, and the terminal must get
a few summarised lines, not a traceback per failed ``accept()``.
"""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from live_support import DEADLINE_S, FoxgloveClient

from labkit.channels import AR_SCENE
from labkit.record.session_lock import request_stop

_SESSION = textwrap.dedent("""
    import json, logging, os, resource, sys
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s %(message)s")
    folder, limit, free = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    _, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    resource.setrlimit(resource.RLIMIT_NOFILE, (limit, hard))
    from labkit.live.server import LiveServer
    from labkit.record.session_lock import SessionLock
    lock = SessionLock(folder, "P01").acquire()
    live = LiveServer(port=0).start()
    # A session has files open besides the server's (its trial file, the study database, a
    # serial port...): here /dev/null, until only `free` descriptors are left (-1: none held).
    held = []
    if free >= 0:
        used = len(os.listdir("/proc/self/fd"))
        held = [os.open(os.devnull, os.O_RDONLY) for _ in range(limit - used - free)]
    stops = []
    with lock.watch(stops.append, poll_s=0.01):
        print(json.dumps({"ws": live.ws_url, "port": live.port}), flush=True)
        for line in sys.stdin:
            if line.strip() == "quit":
                break
            status = live.status()
            print(json.dumps({"stops": stops, "clients": status.clients}), flush=True)
    for fd in held:
        os.close(fd)
    live.stop()
    lock.release()
""")


class _Session:
    def __init__(self, folder: Path, limit: int, free: int) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, "-c", _SESSION, str(folder), str(limit), str(free)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        line = self.proc.stdout.readline()
        assert line, self.proc.communicate(timeout=DEADLINE_S)
        ready = json.loads(line)
        self.ws_url, self.port = ready["ws"], ready["port"]

    def report(self) -> dict:
        self.proc.stdin.write("report\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        assert line, "the session ended: " + self.proc.communicate(timeout=DEADLINE_S)[1]
        return json.loads(line)

    def quit(self) -> str:
        _, err = self.proc.communicate("quit\n", timeout=DEADLINE_S)
        assert self.proc.returncode == 0, err
        return err


def _flood(port: int, count: int) -> list[socket.socket]:
    """``count`` connections that send half a WebSocket request and then nothing."""
    held = []
    for _ in range(count):
        s = socket.socket()
        s.settimeout(2.0)
        try:
            s.connect(("127.0.0.1", port))
            s.sendall(b"GET /ws?token=x HTTP/1.1\r\nHost: lab\r\nUpgrade: websocket\r\n")
        except OSError:  # refused, reset or not accepted: the server is saturated already
            s.close()
            break
        held.append(s)
    return held


def _well_served(ws_url: str) -> None:
    """A real client gets the advertisement; as Foxglove's clients do, it reconnects once
    when the proxy answers 'not ready' (1011): just after a flood of half-open connections
    the server may still hold their descriptors for a moment, and its relay to the SDK
    server cannot open (seen once in an idle suite run; the second try is served)."""
    from websockets.exceptions import ConnectionClosedError

    for attempt in (1, 2):
        client = FoxgloveClient(ws_url)
        try:
            client.pump_until(
                lambda seen=client.channels: AR_SCENE in seen, "the server's advertisement"
            )
            return
        except ConnectionClosedError as closed:
            if attempt == 2 or closed.rcvd is None or closed.rcvd.code != 1011:
                raise
            time.sleep(1.0)
        finally:
            client.close()


@pytest.mark.parametrize(
    ("free", "attack"),
    [(-1, "within the fd limit"), (20, "the fd limit reached (the files a session holds)")],
)
def test_a_flood_of_half_open_connections_stops_nothing_and_prints_no_traceback(
    tmp_path: Path, free: int, attack: str
) -> None:
    session = _Session(tmp_path, limit=256, free=free)
    flood: list[socket.socket] = []
    try:
        flood = _flood(session.port, 600)
        assert len(flood) > 50, attack
        if free < 0:  # the gate holds few half-open connections: a real client gets in now
            _well_served(session.ws_url)
        assert session.report()["stops"] == [], "no stop was requested"
    finally:
        for s in flood:
            s.close()
    _well_served(session.ws_url)
    assert session.report()["stops"] == []
    # A real stop request still stops the session.
    request_stop(tmp_path, "P01", "withdrawn in the test", wait_s=0)
    deadline = time.monotonic() + DEADLINE_S
    report = session.report()
    while not report["stops"] and time.monotonic() < deadline:
        time.sleep(0.05)
        report = session.report()
    assert report["stops"] == ["withdrawn in the test"]
    err = session.quit()
    assert "Traceback" not in err, err[:3000]
    lines = err.splitlines()
    assert len(lines) <= 12, err[:3000]
    if free >= 0:  # out of descriptors: said once, in one line each
        unreadable = [line for line in lines if "cannot read" in line]
        assert 1 <= len(unreadable) <= 2 and "not a stop request" in unreadable[0]
        accept = [line for line in lines if "socket.accept()" in line]
        assert 1 <= len(accept) <= 2, err

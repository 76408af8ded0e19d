"""A stop request reaches the running session as an event, not at the next poll (issue 25, 7).

Observed: ``participant withdraw`` took 25.5 s to stop a running trial on a loaded PC. The
request is a file the session polled; now :func:`~labkit.record.session_lock.request_stop` also
wakes the session's watcher with a signal to the pid its lock file names. Here the watcher's
poll is set to an hour, so only the wake-up can deliver the request, and the request comes
from a real second process, as ``participant withdraw`` from another terminal.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import threading
from pathlib import Path

from labkit.record.session_lock import WAKE_SIGNAL, SessionLock

#: A liveness bound only (a wake-up that never comes fails the test; no speed is asserted).
LIVENESS_S = 60.0
_REQUEST = (
    "import sys; from labkit.record.session_lock import request_stop; "
    "print(request_stop(sys.argv[1], 'P01', 'participant withdrawn: test', "
    "end_reason='withdrawn').holder.pid)"
)


def _request_from_another_process(study: Path) -> str:
    done = subprocess.run(
        [sys.executable, "-c", _REQUEST, str(study)],
        capture_output=True,
        text=True,
        timeout=LIVENESS_S,
        check=True,
    )
    return done.stdout.strip()


def test_a_stop_request_wakes_the_session_without_waiting_for_a_poll(tmp_path: Path) -> None:
    heard: list[str] = []
    arrived = threading.Event()

    def on_stop(reason: str) -> None:
        heard.append(reason)
        arrived.set()

    with SessionLock(tmp_path, "P01") as lock:
        entry = json.loads(lock.path.read_text("utf-8"))
        assert entry["wake_signal"] == int(WAKE_SIGNAL)
        with lock.watch(on_stop, poll_s=3600.0):  # no poll within the test's bounds
            assert _request_from_another_process(tmp_path) == str(lock.holder.pid)
            assert arrived.wait(LIVENESS_S), "the stop request never reached the watcher"
        assert lock.requested_end_reason() == "withdrawn"
    assert heard == ["participant withdrawn: test"]
    # The stop file stays, the durable record of the request.
    assert json.loads(lock.stop_path.read_text("utf-8"))["end_reason"] == "withdrawn"
    # After the session, a late wake-up is ignored rather than ending the process.
    assert signal.getsignal(WAKE_SIGNAL) is signal.SIG_IGN


def test_a_lock_taken_off_the_main_thread_is_never_signalled_and_still_polls(
    tmp_path: Path,
) -> None:
    heard: list[str] = []
    arrived = threading.Event()
    entries: list[dict[str, object]] = []

    def session() -> None:
        with SessionLock(tmp_path, "P01") as lock:
            entries.append(json.loads(lock.path.read_text("utf-8")))
            with lock.watch(lambda reason: (heard.append(reason), arrived.set()), poll_s=0.05):
                _request_from_another_process(tmp_path)
                arrived.wait(LIVENESS_S)

    worker = threading.Thread(target=session)
    worker.start()
    worker.join(LIVENESS_S * 2)
    assert entries and entries[0]["wake_signal"] is None  # signal handlers are the main thread's
    assert heard == ["participant withdrawn: test"]

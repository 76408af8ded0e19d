"""One running session per participant: an OS file lock, and a way to ask its holder to stop.

Two sessions of one participant at once would each plan, abort and recover the other's trials,
so ``session run`` holds :class:`SessionLock` for the whole session. The lock is an exclusive
``flock`` on ``locks/<id>.lock`` in the study folder (``<id>`` is the participant id,
case-folded). The kernel drops a ``flock`` when its holder's process ends in any way, SIGKILL
and a crash included, so a lock can never be left stuck; the file itself stays and holds the
last holder's pid, host and start time, which a refused second session names in its message.

API for other commands (a withdrawal or an exclusion stopping the running session)
---------------------------------------------------------------------------------------
``session_holder(folder, code) -> LockHolder | None``
    Who is running ``code``'s session now (``None`` when nobody is). Read-only: it creates
    nothing, and it asks the kernel (a non-blocking ``flock``), so a dead holder's file is
    never mistaken for a running session.
``request_stop(folder, code, reason, wait_s=0, end_reason="interrupted") -> StopOutcome``
    Ask the running session to stop: writes ``locks/<id>.stop`` atomically (with ``reason``
    and ``end_reason``, how the running trial's file and ledger row say it ended),
    which the session polls every :data:`POLL_S` (0.1 s). The session then ends its running
    trial at once (robot stopped, the trial marked ``aborted`` with the reason, its rerun
    planned), stores nothing more, and exits with the reason; a session waiting for a person
    (a confirmation, a questionnaire answer) is interrupted as by Ctrl-C, storing nothing
    half-done. With ``wait_s`` > 0 the call waits up to that long for the lock to be released
    and says whether it was (``StopOutcome.stopped``). Measured: the session ends within
    0.3 s of the request (tests/faults/test_session_lock.py).

Order for a withdrawal: **commit the participant's new status first, then call**
``request_stop``. A session checks the status only after it holds the lock and has cleared any
stale stop file, so either it sees the new status and refuses to run, or the request is made
after it cleared the file and it stops.

Examples
--------
>>> import tempfile, pathlib
>>> study = pathlib.Path(tempfile.mkdtemp())
>>> with SessionLock(study, "P01") as lock:
...     session_holder(study, "p01").pid == lock.holder.pid
True
>>> session_holder(study, "P01") is None
True
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import logging
import math
import os
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import NamedTuple

from labkit.errors import StudyError
from labkit.protocol.participant_id import SAFE_ID, check_participant_id, id_key
from labkit.record.atomic import write_atomic
from labkit.record.paths import inside

__all__ = [
    "LOCK_FOLDER",
    "POLL_S",
    "STOP_END_REASONS",
    "LockHolder",
    "SessionLock",
    "SessionLockedError",
    "SessionStoppedError",
    "StopOutcome",
    "request_stop",
    "session_holder",
]

#: The study folder's sub-folder of lock and stop-request files.
LOCK_FOLDER = "locks"
_log = logging.getLogger("labkit.record")

#: A stop file that cannot be read is warned of at most this often, seconds.
UNREADABLE_WARN_S = 10.0
#: How often a running session looks for a stop request, seconds.
POLL_S = 0.1
#: How a stop request may say the running trial ended (the ledger's ``EndReason`` values).
STOP_END_REASONS = ("withdrawn", "excluded", "interrupted")


@dataclass(frozen=True)
class LockHolder:
    """Who holds (or last held) a participant's session lock."""

    participant: str
    pid: int
    host: str
    started_utc: str
    command: str = ""

    def __str__(self) -> str:
        return f"pid {self.pid} on {self.host}, since {self.started_utc}"


class StopOutcome(NamedTuple):
    """What :func:`request_stop` found: the holder it asked (or ``None``) and if it stopped."""

    holder: LockHolder | None
    stopped: bool


class SessionLockedError(StudyError):
    """Another process runs this participant's session; :attr:`holder` says which."""

    def __init__(self, code: str, holder: LockHolder | None) -> None:
        self.code = code
        self.holder = holder
        who = f" ({holder})" if holder else ""
        super().__init__(
            f"participant {code!r} already has a session running{who}; a second session "
            f"would abort and recover the first one's trial. Wait for it to end, or stop it "
            f"(Ctrl-C in its terminal, or `kill {holder.pid if holder else '<pid>'}`: the "
            f"running trial is kept as aborted), then run this command again"
        )


class SessionStoppedError(StudyError):
    """The session stopped because another command asked it to (:func:`request_stop`)."""


def _paths(folder: str | os.PathLike[str], code: str) -> tuple[Path, Path]:
    key = id_key(check_participant_id(code, SAFE_ID.pattern))
    return (inside(folder, LOCK_FOLDER, f"{key}.lock"), inside(folder, LOCK_FOLDER, f"{key}.stop"))


def _read_holder(path: Path) -> LockHolder | None:
    try:
        data = json.loads(path.read_text("utf-8"))
        return LockHolder(**data)
    except (OSError, ValueError, TypeError):
        return None  # being written, or not labkit's: the message names no holder


def _try_flock(fd: int) -> bool:
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as error:
        if error.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
            return False
        raise
    return True


def _retry_flock(fd: int, tries: int = 5, pause_s: float = 0.02) -> bool:
    # session_holder() probes by taking the lock for a moment; a session starting in that
    # moment must not be refused, so it tries a few times before giving up.
    for attempt in range(tries):
        if _try_flock(fd):
            return True
        if attempt < tries - 1:
            time.sleep(pause_s)
    return False


class SessionLock:
    """The per-participant session lock; ``with SessionLock(folder, code) as lock: ...``.

    Parameters
    ----------
    folder : path-like
        The study folder.
    code : str
        The participant id (checked to be safe in a file name).

    Raises
    ------
    SessionLockedError
        From :meth:`acquire` (or ``with``) when another process holds the lock.
    """

    def __init__(self, folder: str | os.PathLike[str], code: str) -> None:
        self.code = code
        self.path, self.stop_path = _paths(folder, code)
        self._fd: int | None = None
        # Polls that could not read the stop file: how many since the last warning, and when.
        self._unreadable = 0
        self._unreadable_warned = -math.inf
        #: This process's entry, once acquired.
        self.holder: LockHolder | None = None

    def acquire(self) -> SessionLock:
        """Take the lock (non-blocking), write this process's entry, clear a stale stop file."""
        self.path.parent.mkdir(exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            if not _retry_flock(fd):
                raise SessionLockedError(self.code, _read_holder(self.path))
            holder = LockHolder(
                participant=self.code,
                pid=os.getpid(),
                host=socket.gethostname(),
                started_utc=datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
                command=" ".join(sys.argv)[:300],
            )
            os.ftruncate(fd, 0)
            os.pwrite(fd, (json.dumps(asdict(holder)) + "\n").encode(), 0)
            os.fsync(fd)
            # A request left from before this session is not addressed to it.
            with contextlib.suppress(FileNotFoundError):
                self.stop_path.unlink()
        except BaseException:
            os.close(fd)
            raise
        self._fd, self.holder = fd, holder
        return self

    def release(self) -> None:
        """Drop the lock (closing the file releases the ``flock``)."""
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def __enter__(self) -> SessionLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()

    def requested_end_reason(self) -> str:
        """How the pending stop request says the running trial ended (``interrupted`` when
        the request names none or cannot be read)."""
        try:
            data = json.loads(self.stop_path.read_text("utf-8"))
        except (OSError, ValueError):
            return "interrupted"
        end = data.get("end_reason") if isinstance(data, dict) else None
        return end if end in STOP_END_REASONS else "interrupted"

    def stop_requested(self) -> str | None:
        """The reason of a pending stop request, or ``None``.

        Only a stop file that is there is a request (:func:`request_stop` writes it whole, so
        one that does not parse is still someone's request). An error *reading* it — the
        process out of file descriptors (EMFILE), say, which a flood of network connections
        can cause — is not: it is reported (one warning, then at most one every
        :data:`UNREADABLE_WARN_S` with a count) and the next poll tries again.
        """
        try:
            text = self.stop_path.read_text("utf-8")
        except FileNotFoundError:
            return None
        except OSError as error:
            self._report_unreadable(error)
            return None
        try:
            data = json.loads(text)
        except ValueError:
            return "a stop was requested"
        reason = data.get("reason") if isinstance(data, dict) else None
        return str(reason or "a stop was requested")

    def _report_unreadable(self, error: OSError) -> None:
        """One warning for the first unreadable poll, then at most one every
        :data:`UNREADABLE_WARN_S` with how many failed since."""
        self._unreadable += 1
        now = time.monotonic()
        if now - self._unreadable_warned < UNREADABLE_WARN_S:
            return
        since = f" ({self._unreadable} polls failed)" if self._unreadable > 1 else ""
        _log.warning(
            "session of %s: cannot read %s to look for a stop request (%s)%s; not a stop "
            "request: trying again every poll",
            self.code,
            self.stop_path,
            error.strerror or error,
            since,
        )
        self._unreadable, self._unreadable_warned = 0, now

    @contextlib.contextmanager
    def watch(self, on_stop: Callable[[str], None], poll_s: float = POLL_S) -> Iterator[None]:
        """Call ``on_stop(reason)`` (once, from a watcher thread) when a stop is requested."""
        done = threading.Event()

        def poll() -> None:
            while not done.wait(poll_s):
                reason = self.stop_requested()
                if reason is not None:
                    on_stop(reason)
                    return

        thread = threading.Thread(target=poll, name=f"session-stop-{self.code}", daemon=True)
        thread.start()
        try:
            yield
        finally:
            done.set()
            thread.join()


def session_holder(folder: str | os.PathLike[str], code: str) -> LockHolder | None:
    """Who runs ``code``'s session right now, or ``None``; creates and changes nothing."""
    path, _ = _paths(folder, code)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_CLOEXEC)
    except FileNotFoundError:
        return None
    try:
        if _try_flock(fd):
            return None  # nobody holds it (the file is a finished session's)
        return _read_holder(path) or LockHolder(code, 0, "unknown host", "unknown time")
    finally:
        os.close(fd)  # also releases the probe's own lock, when it got one


def request_stop(
    folder: str | os.PathLike[str],
    code: str,
    reason: str,
    *,
    wait_s: float = 0.0,
    end_reason: str = "interrupted",
) -> StopOutcome:
    """Ask ``code``'s running session to stop; see the module docstring for the protocol.

    Parameters
    ----------
    folder : path-like
        The study folder.
    code : str
        The participant id.
    reason : str
        Why (recorded as the running trial's abort reason and printed by the session).
    wait_s : float
        Wait up to this many seconds for the session to release its lock.
    end_reason : str
        How the running trial ended: ``withdrawn``, ``excluded`` or ``interrupted``.

    Returns
    -------
    StopOutcome
        The holder that was asked and whether its lock was released within ``wait_s``;
        ``(None, True)`` when no session was running (then nothing is written).
    """
    if not reason or not reason.strip():
        raise StudyError("a stop request needs a reason")
    if end_reason not in STOP_END_REASONS:
        raise StudyError(
            f"a stop request's end_reason must be one of {STOP_END_REASONS}; found {end_reason!r}"
        )
    _, stop_path = _paths(folder, code)
    holder = session_holder(folder, code)
    if holder is None:
        return StopOutcome(None, True)
    payload = {
        "reason": reason,
        "end_reason": end_reason,
        "requested_utc": datetime.now(UTC).isoformat(),
        "by_pid": os.getpid(),
    }
    write_atomic(stop_path, json.dumps(payload).encode())
    deadline = time.monotonic() + wait_s
    while True:
        if session_holder(folder, code) is None:
            return StopOutcome(holder, True)
        if time.monotonic() >= deadline:
            return StopOutcome(holder, False)
        time.sleep(0.05)

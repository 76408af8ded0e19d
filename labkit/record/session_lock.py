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
    and ``end_reason``, how the running trial's file and ledger row say it ended; the file
    stays, the durable record of the request), then wakes the session at once with
    :data:`WAKE_SIGNAL` (``SIGUSR1``) sent to the pid its lock file names, when the holder is
    on this host and said it listens for it. The signal is the event; the file is also polled
    every :data:`POLL_S` (0.1 s), for a holder that cannot be signalled (another host on a
    shared folder, a session not in its process's main thread). The session then ends its
    running trial at once (robot stopped, the trial marked ``aborted`` with the reason, its
    rerun planned), stores nothing more, and exits with the reason; a session waiting for a
    person (a confirmation, a questionnaire answer) is interrupted as by Ctrl-C, storing
    nothing half-done. With ``wait_s`` > 0 the call waits up to that long for the lock to be
    released and says whether it was (``StopOutcome.stopped``).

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
import select
import signal
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from types import FrameType
from typing import NamedTuple

from labkit.errors import StudyError
from labkit.protocol.participant_id import SAFE_ID, check_participant_id, id_key
from labkit.record.atomic import write_atomic
from labkit.record.paths import inside

__all__ = [
    "LOCK_FOLDER",
    "POLL_S",
    "STOP_END_REASONS",
    "WAKE_SIGNAL",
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
#: The signal :func:`request_stop` wakes a session's stop watcher with (an event, not a poll).
WAKE_SIGNAL = signal.SIGUSR1


@dataclass(frozen=True)
class LockHolder:
    """Who holds (or last held) a participant's session lock."""

    participant: str
    pid: int
    host: str
    started_utc: str
    command: str = ""
    #: The signal the holder wakes its stop watcher on (:data:`WAKE_SIGNAL`), or ``None`` when
    #: it only polls (a lock taken outside the main thread, or an older labkit's).
    wake_signal: int | None = None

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
        known = {k: v for k, v in data.items() if k in LockHolder.__dataclass_fields__}
        return LockHolder(**known)
    except (OSError, ValueError, TypeError, AttributeError):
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
        # The wake-up pipe: WAKE_SIGNAL's handler writes a byte, the stop watcher selects on
        # it (a write to a pipe is safe in a signal handler; taking a lock is not).
        self._wake_r: int | None = None
        self._wake_w: int | None = None
        self._previous_handler: Callable[[int, FrameType | None], object] | int | None = None
        self._handling = False

    def _listen_for_wake(self) -> bool:
        """Install :data:`WAKE_SIGNAL`'s handler (main thread only); whether it was."""
        self._wake_r, self._wake_w = os.pipe2(os.O_NONBLOCK | os.O_CLOEXEC)
        if threading.current_thread() is not threading.main_thread():
            return False  # signal handlers belong to the main thread: this lock polls only

        def wake(signum: int, frame: FrameType | None) -> None:
            fd = self._wake_w  # None once the lock stopped listening: never a reused fd
            if fd is not None:
                with contextlib.suppress(OSError):  # a full pipe is already awake
                    os.write(fd, b"!")

        self._previous_handler = signal.signal(WAKE_SIGNAL, wake)
        self._handling = True
        return True

    def _stop_listening(self) -> None:
        if self._handling:
            # A wake-up sent just before the lock was released may still arrive: it must not
            # end the process (SIGUSR1's default action), so the default becomes "ignore".
            previous = self._previous_handler
            if previous is None or previous == signal.SIG_DFL:
                previous = signal.SIG_IGN
            with contextlib.suppress(ValueError):  # not the main thread now
                signal.signal(WAKE_SIGNAL, previous)
            self._handling = False
        fds, self._wake_r, self._wake_w = (self._wake_r, self._wake_w), None, None
        for fd in fds:
            if fd is not None:
                os.close(fd)

    def acquire(self) -> SessionLock:
        """Take the lock (non-blocking), write this process's entry, clear a stale stop file."""
        self.path.parent.mkdir(exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            if not _retry_flock(fd):
                raise SessionLockedError(self.code, _read_holder(self.path))
            # The handler before the entry that says so: a signal never finds it missing
            # (the default action of SIGUSR1 would end the session).
            listening = self._listen_for_wake()
            holder = LockHolder(
                participant=self.code,
                pid=os.getpid(),
                host=socket.gethostname(),
                started_utc=datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
                command=" ".join(sys.argv)[:300],
                wake_signal=int(WAKE_SIGNAL) if listening else None,
            )
            os.ftruncate(fd, 0)
            os.pwrite(fd, (json.dumps(asdict(holder)) + "\n").encode(), 0)
            os.fsync(fd)
            # A request left from before this session is not addressed to it.
            with contextlib.suppress(FileNotFoundError):
                self.stop_path.unlink()
        except BaseException:
            os.close(fd)
            self._stop_listening()
            raise
        self._fd, self.holder = fd, holder
        return self

    def release(self) -> None:
        """Drop the lock (closing the file releases the ``flock``), then stop listening for
        :data:`WAKE_SIGNAL` (in that order: no holder entry names a handler that is gone)."""
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
        self._stop_listening()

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
        """Call ``on_stop(reason)`` (once, from a watcher thread) when a stop is requested.

        The watcher wakes at once on :data:`WAKE_SIGNAL` (through the lock's wake-up pipe) and
        otherwise looks at the stop file every ``poll_s`` seconds.
        """
        if self._wake_r is None:
            raise StudyError("watch() needs the lock taken first (with SessionLock(...) as lock)")
        done = threading.Event()
        wake_r, wake_w = self._wake_r, self._wake_w

        def poll() -> None:
            while not done.is_set():
                ready, _, _ = select.select([wake_r], [], [], poll_s)
                if ready:
                    with contextlib.suppress(OSError):
                        os.read(wake_r, 4096)
                if done.is_set():
                    return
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
            if wake_w is not None:
                with contextlib.suppress(OSError):
                    os.write(wake_w, b"!")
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


def _wake(holder: LockHolder) -> None:
    """Signal ``holder`` that a stop file is waiting, when it listens and runs on this host.

    A holder entry is only read while its lock is held (:func:`session_holder`), so its pid is
    the running session's, not a reused one. Any failure leaves the poll to find the file.
    """
    if holder.wake_signal != int(WAKE_SIGNAL) or holder.pid <= 0:
        return  # a holder that polls only (or an entry not labkit's: never another signal)
    if holder.host != socket.gethostname():
        return
    with contextlib.suppress(OSError):
        os.kill(holder.pid, WAKE_SIGNAL)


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
    _wake(holder)
    deadline = time.monotonic() + wait_s
    while True:
        if session_holder(folder, code) is None:
            return StopOutcome(holder, True)
        if time.monotonic() >= deadline:
            return StopOutcome(holder, False)
        time.sleep(0.05)

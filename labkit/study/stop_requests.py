"""Stopping a running session from outside: another command's stop request, and Ctrl-C.

Another command stops a session through its lock
(:func:`~labkit.record.session_lock.request_stop`, a withdrawal). The request arrives on the
lock's watcher thread, at any moment: while a trial runs it ends that trial at once (its file
and its ledger row say why, with the one end reason the request names); while a person is
being asked something (a blocking read on the main thread) it interrupts the question as
Ctrl-C would, and nothing half-answered is stored. Ctrl-C itself ends the session with a
message saying what was running and what is kept, which is why :class:`StopRequests` also
knows what the session is doing.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator

from labkit.errors import StudyError
from labkit.record.models import EndReason
from labkit.record.session_lock import SessionLock, SessionStoppedError
from labkit.study.trial_loop import TrialLoop

__all__ = ["SessionInterruptedError", "StopRequests"]


class SessionInterruptedError(StudyError):
    """Ctrl-C (SIGINT) ended the session; the message says what was running and what is kept."""


class StopRequests:
    """A session's stop requests and what they must interrupt.

    Parameters
    ----------
    lock : SessionLock
        The participant's session lock, through which other commands ask for a stop.
    code : str
        The participant's id (for the messages).
    """

    def __init__(self, lock: SessionLock, code: str) -> None:
        self._lock = lock
        self._code = code
        #: Why the session was asked to stop (``None``: it was not).
        self.reason: str | None = None
        #: How the stop request says the running trial ended (withdrawn, excluded...): the one
        #: source for both the trial's file and its ledger row.
        self.end_reason = EndReason.INTERRUPTED
        self._state = threading.Lock()
        self._loop: TrialLoop | None = None
        self._waiting = False
        self._main = (
            threading.get_ident() if threading.current_thread() is threading.main_thread() else None
        )
        if self._main is not None and signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
            # A process started in the background (nohup, `cmd &` in a script, a CI job)
            # inherits SIGINT ignored, and then a withdrawal could not interrupt a question
            # (see on_stop): the session takes SIGINT back.
            signal.signal(signal.SIGINT, signal.default_int_handler)
        #: What the session is doing, for an accurate message if Ctrl-C ends it.
        self.doing = "starting the session (nothing recorded yet)"
        #: The trial running now, as the message names it (``trial 3 of 16 (placing in gui)``).
        self.running: str | None = None

    def watch(self) -> contextlib.AbstractContextManager[None]:
        """Listen for stop requests while the block runs (on the lock's watcher thread)."""
        return self._lock.watch(self.on_stop)

    def on_stop(self, reason: str) -> None:
        """Called on the lock's watcher thread: end the trial, or interrupt a wait for input."""
        with self._state:
            # The end reason first: the main thread reads it once it sees the reason.
            self.end_reason = EndReason(self._lock.requested_end_reason())
            self.reason = reason
            if self._loop is not None:
                self._loop.stop.set(f"session stopped: {reason}", self.end_reason.value)
            elif self._waiting and self._main is not None:
                # A person is being asked something (a blocking read on the main thread):
                # interrupt it as Ctrl-C would; nothing half-answered is stored.
                signal.pthread_kill(self._main, signal.SIGINT)

    @contextlib.contextmanager
    def asking_person(self, doing: str) -> Iterator[None]:
        """A question to a person (``doing`` names it for Ctrl-C's message); a stop request
        interrupts it."""
        self.doing = doing
        with self._state:
            self.check()
            self._waiting = True
        try:
            yield
        finally:
            with self._state:
                self._waiting = False

    @contextlib.contextmanager
    def running_trial(self, loop: TrialLoop) -> Iterator[None]:
        """``loop`` runs: a stop request ends it, also one that came while it was set up."""
        with self._state:
            self._loop = loop
            if self.reason is not None:
                loop.stop.set(f"session stopped: {self.reason}", self.end_reason.value)
        try:
            yield
        finally:
            with self._state:
                self._loop = None

    def stopped(self) -> SessionStoppedError:
        """The error that ends a stopped session: a calm account of what is kept."""
        if self.running is not None:
            kept = (
                f"The robot is stopped; {self.running} is kept as aborted "
                f"({self.end_reason.value}) with its file, and nothing more was recorded."
            )
        else:
            kept = "No trial was running, and nothing more was recorded."
        return SessionStoppedError(
            f"The session of {self._code} was stopped: {self.reason}. {kept}"
        )

    def check(self) -> None:
        """Raise :class:`SessionStoppedError` once a stop was requested."""
        if self.reason is not None:
            raise self.stopped()

    def interrupted(self) -> SessionInterruptedError | SessionStoppedError:
        """What Ctrl-C (or a stop request's SIGINT) ended the session with."""
        if self.reason is not None:
            return self.stopped()
        resume = "Run the same command to resume"
        if self.running is not None:
            return SessionInterruptedError(
                f"Interrupted (Ctrl-C) during {self.running}: the robot was stopped, the trial "
                f"is marked aborted (interrupted) and its file kept. {resume}; it offers that "
                "trial again."
            )
        return SessionInterruptedError(
            f"Interrupted (Ctrl-C) while {self.doing}: no trial was running and nothing "
            f"recorded was lost. {resume}."
        )

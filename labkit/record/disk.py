"""A full disk: recognised wherever a write fails, reported with what to free, survived.

When the filesystem that holds a study fills up, the recorder's writer thread, SQLite and
every other write fail with ``ENOSPC`` (or ``EDQUOT``, a quota). :func:`is_disk_full`
recognises it in any of its forms (an ``OSError``, SQLite's "database or disk is full", a
recorder failure caused by either) and :class:`DiskFullError` says, in one line, which disk is
full, how much is free and what to free.

A session holds a :class:`DiskReserve`, a few megabytes of the same filesystem, taken when the
session starts. When a write fails because the disk is full, the session releases the reserve
first, so that it can still close the trial's file and commit the trial as ``aborted`` in the
ledger; then it stops. After space is freed, the same command resumes.

Examples
--------
>>> import errno
>>> is_disk_full(OSError(errno.ENOSPC, "No space left on device"))
True
>>> is_disk_full(OSError(errno.EACCES, "Permission denied"))
False
"""

from __future__ import annotations

import contextlib
import errno
import os
from pathlib import Path

from labkit.errors import RecordError

__all__ = ["RESERVE_BYTES", "DiskFullError", "DiskReserve", "disk_full_error", "is_disk_full"]

#: What a session keeps in reserve on the study's filesystem, bytes.
RESERVE_BYTES = 4 << 20
_FULL = (errno.ENOSPC, errno.EDQUOT)


class DiskFullError(RecordError):
    """The study's disk is full; the message says which, what is free and what to free."""


def is_disk_full(error: BaseException | None) -> bool:
    """Whether ``error`` (or what caused it) is a full disk or an exhausted quota."""
    seen = 0
    while error is not None and seen < 10:
        if isinstance(error, DiskFullError):
            return True
        if isinstance(error, OSError) and error.errno in _FULL:
            return True
        text = str(getattr(error, "orig", "") or error)
        if "database or disk is full" in text or "No space left on device" in text:
            return True
        error = error.__cause__ or error.__context__
        seen += 1
    return False


def _mount_point(path: Path) -> Path:
    path = path.resolve()
    while not path.is_mount() and path != path.parent:
        path = path.parent
    return path


def disk_full_error(folder: str | os.PathLike[str], doing: str) -> DiskFullError:
    """The error to raise when writing under ``folder`` failed because its disk is full.

    Parameters
    ----------
    folder : path-like
        The study folder (or a file or folder inside it).
    doing : str
        What labkit was writing, e.g. ``"recording trial 7"``.
    """
    where = Path(folder)
    while not where.exists() and where != where.parent:
        where = where.parent
    try:
        stat = os.statvfs(where)
        free = f"{stat.f_bavail * stat.f_frsize / 1e6:.1f} MB free"
    except OSError:
        free = "free space unknown"
    mount = _mount_point(where)
    return DiskFullError(
        f"the disk is full: {doing} failed with no space left on {mount} ({free}); what was "
        f"recorded before is intact. Free at least {2 * RESERVE_BYTES // (1 << 20)} MB on {mount} "
        f"(move old studies, exports/ or reports/ elsewhere, or empty the trash), then run the "
        f"same command to resume"
    )


class DiskReserve:
    """A few megabytes held on the study's filesystem, given back when the disk is full.

    Parameters
    ----------
    path : path-like
        The reserve file to create (it must not exist, or is replaced).
    size : int
        Bytes to hold.

    Raises
    ------
    DiskFullError
        From :meth:`take` when there is not even ``size`` bytes free: a session does not start
        on a disk too full to record its first trial.
    """

    def __init__(self, path: str | os.PathLike[str], size: int = RESERVE_BYTES) -> None:
        self.path = Path(path)
        self.size = size
        self.held = False

    def take(self) -> DiskReserve:
        """Allocate the reserve (real blocks: ``posix_fallocate``, or written zeros)."""
        try:
            with open(self.path, "wb") as f:
                try:
                    os.posix_fallocate(f.fileno(), 0, self.size)
                except OSError as error:
                    if error.errno in _FULL:
                        raise
                    f.write(bytes(self.size))  # a filesystem without fallocate
                f.flush()
                os.fsync(f.fileno())
        except OSError as error:
            with contextlib.suppress(OSError):
                self.path.unlink()
            if error.errno in _FULL:
                raise disk_full_error(self.path.parent, "starting the session") from None
            raise RecordError(f"cannot create {self.path}: {error.strerror or error}") from None
        self.held = True
        return self

    def release(self) -> bool:
        """Give the space back; whether there was a reserve to give."""
        was = self.held
        self.held = False
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
        return was

    def __enter__(self) -> DiskReserve:
        return self.take()

    def __exit__(self, *exc: object) -> None:
        self.release()

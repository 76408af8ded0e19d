"""One ``study init`` of a folder at a time: an OS file lock beside the folder being made.

:func:`~labkit.record.study_folder.create_study` builds a study in a hidden folder beside the
target and renames it into place, and clears what an interrupted init left there. Two inits of
one path at once would each clear the other's half-made folder, so it holds
:func:`creating_study` while it checks, builds and renames. The lock is an exclusive ``flock``
on ``.<name>.init.lock`` in the folder's parent, which the kernel drops whenever its holder
ends (so a killed init never leaves it stuck); the holder writes its pid there, which a refused
second init names, and removes the file when done.

Examples
--------
>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp()) / "study"
>>> with creating_study(folder):
...     sorted(p.name for p in folder.parent.iterdir())
['.study.init.lock']
>>> sorted(p.name for p in folder.parent.iterdir())
[]
"""

from __future__ import annotations

import errno
import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

from labkit.errors import StudyError

__all__ = ["StudyBeingCreatedError", "creating_study"]


class StudyBeingCreatedError(StudyError):
    """Another process is creating the same study folder right now."""


def _lock_path(folder: Path) -> Path:
    return folder.parent / f".{folder.name}.init.lock"


def _holder_pid(fd: int) -> str:
    try:
        text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
    except OSError:
        return ""
    return text if text.isdigit() else ""


@contextmanager
def creating_study(folder: Path) -> Iterator[None]:
    """Hold the lock on creating ``folder`` (whose parent must exist) for the ``with`` block.

    Raises
    ------
    StudyBeingCreatedError
        Another ``labkit study init`` holds it: it is creating ``folder`` now.
    """
    path = _lock_path(folder)
    while True:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as error:
            raise StudyError(f"cannot create {path}: {error.strerror or error}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as error:
            pid = _holder_pid(fd)
            os.close(fd)
            if error.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise StudyError(f"cannot lock {path}: {error.strerror or error}") from None
            holder = f" (pid {pid})" if pid else ""
            raise StudyBeingCreatedError(
                f"another `labkit study init`{holder} is creating {folder} right now; wait "
                f"for it to finish, then run this command again (it then finds the study "
                f"made, or says what is in the way)"
            ) from None
        # The holder before us may have removed the file between our open and our lock: a
        # lock on a removed file guards nothing, so take the one on the file now there.
        try:
            same = os.stat(path).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        # Removed while still locked, so a waiting init opens a new file (checked above).
        with suppress(OSError):
            os.unlink(path)
        os.close(fd)

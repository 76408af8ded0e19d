"""Writes that a crash cannot leave half-done: a temporary name, fsync, then a rename.

A reader of ``path`` sees either the old content or the whole new content, never a part:
the data goes to a temporary file beside ``path`` (same filesystem, so the rename is atomic),
is flushed to the disk (``fsync``), renamed over ``path``, and the folder is fsynced so the
rename itself survives a power cut. A crash before the rename leaves only the temporary file
(named ``.<name>.<random>.tmp``), which :func:`remove_stale_temporaries` clears and which no
reader ever takes for the real file.

Examples
--------
>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> write_atomic(folder / "settings.json", b'{"a": 1}')
>>> (folder / "settings.json").read_bytes()
b'{"a": 1}'
>>> sorted(p.name for p in folder.iterdir())
['settings.json']
"""

from __future__ import annotations

import contextlib
import os
import secrets
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

__all__ = [
    "fsync_folder",
    "publish_new",
    "remove_stale_temporaries",
    "temporary_beside",
    "temporary_name",
    "write_atomic",
]

_SUFFIX = ".tmp"


def fsync_folder(folder: str | os.PathLike[str]) -> None:
    """Flush a folder's entries (a rename or a new file in it) to the disk."""
    fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def temporary_name(path: Path) -> Path:
    """A fresh temporary name beside ``path``: ``.<name>.<random>.tmp``."""
    return path.with_name(f".{path.name}.{secrets.token_hex(4)}{_SUFFIX}")


def publish_new(tmp: Path, path: Path) -> None:
    """Give the temporary file ``tmp`` the name ``path``, which must not exist yet.

    A hard link then the temporary name's removal, so an existing ``path`` is never replaced
    (:class:`FileExistsError`); an open file object of ``tmp`` goes on writing to ``path``.
    Where the filesystem has no hard links, a rename after checking that ``path`` is free.
    A crash in between leaves ``tmp`` beside the new file (:func:`remove_stale_temporaries`).
    """
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise
    except OSError:  # no hard links here (some network and FAT filesystems)
        if path.exists() or path.is_symlink():
            raise FileExistsError(f"{path} exists") from None
        os.rename(tmp, path)
        return
    os.unlink(tmp)


@contextlib.contextmanager
def temporary_beside(path: str | os.PathLike[str]) -> Iterator[tuple[Path, BinaryIO]]:
    """Open a temporary file beside ``path``; on a clean exit, fsync it and rename it to ``path``.

    On an exception the temporary file is removed and ``path`` is left as it was. Yields the
    temporary path and the open binary file.
    """
    path = Path(path)
    tmp = temporary_name(path)
    f = open(tmp, "xb")  # noqa: SIM115 - closed below, on both paths
    try:
        yield tmp, f
        f.flush()
        os.fsync(f.fileno())
        f.close()
        os.replace(tmp, path)
        fsync_folder(path.parent)
    except BaseException:
        f.close()
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


def write_atomic(path: str | os.PathLike[str], data: bytes) -> None:
    """Replace ``path``'s content with ``data`` atomically (temporary name, fsync, rename)."""
    with temporary_beside(path) as (_, f):
        f.write(data)


def remove_stale_temporaries(folder: str | os.PathLike[str], name: str) -> list[Path]:
    """Remove temporaries a killed :func:`temporary_beside` left for ``folder/name``."""
    removed = []
    for tmp in Path(folder).glob(f".{name}.*{_SUFFIX}"):
        with contextlib.suppress(OSError):
            tmp.unlink()
            removed.append(tmp)
    return removed

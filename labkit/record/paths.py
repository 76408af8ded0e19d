"""Files of a study folder: every file labkit writes stays inside its study; their hashes.

A file name that labkit builds from data (a participant id, a condition, a task) goes through
:func:`inside`, which joins the parts, resolves the result (following ``..`` and symbolic
links) and refuses anything that would land outside the study folder. The parts themselves
are validated where they come from (:mod:`labkit.protocol.participant_id`, the protocol's ids);
this is the check that does not depend on every caller having done so.

The headset's files have one place, :func:`live_files` (``<study>/live/``): every command that
serves the live page (a session, ``devices check``, ``live replay``) takes its certificate and
calibration from there, so the headset trusts one certificate per study.

Examples
--------
>>> import tempfile, pathlib
>>> study = pathlib.Path(tempfile.mkdtemp())
>>> inside(study, "recordings", "P01_t1.mcap").relative_to(study.resolve()).as_posix()
'recordings/P01_t1.mcap'
>>> inside(study, "recordings", "../../x.mcap")
Traceback (most recent call last):
...
labkit.errors.RecordError: refusing to write outside the study folder: ...
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

from labkit.errors import RecordError

__all__ = [
    "LIVE_FOLDER",
    "STUDY_FILE",
    "LiveFiles",
    "file_sha256",
    "inside",
    "live_files",
    "output_folder",
    "study_containing",
]

#: The study's settings file; a folder holding it is a study folder.
STUDY_FILE = "study.json"
#: The sub-folder of a study holding the headset's files.
LIVE_FOLDER = "live"


def inside(folder: str | os.PathLike[str], *parts: str) -> Path:
    """``folder / parts...``, resolved, checked to lie inside ``folder``.

    Parameters
    ----------
    folder : path-like
        The study folder.
    *parts : str
        Path components below it (each a single name or a relative path).

    Returns
    -------
    Path
        The resolved path.

    Raises
    ------
    RecordError
        When a part is absolute or the resolved path is not below ``folder``.
    """
    root = Path(folder).resolve()
    for part in parts:
        if not part or Path(part).is_absolute() or "\x00" in part:
            raise RecordError(
                f"refusing to write outside the study folder: {part!r} is not a "
                f"relative name inside {root}"
            )
    path = root.joinpath(*parts).resolve()
    if path == root or not path.is_relative_to(root):
        raise RecordError(
            f"refusing to write outside the study folder: {'/'.join(parts)!r} "
            f"resolves to {path}, which is not inside {root}"
        )
    return path


def file_sha256(path: str | os.PathLike[str]) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def output_folder(path: str | os.PathLike[str], what: str = "--out") -> Path:
    """Make (if needed) and return the folder ``path`` that a command writes its files into.

    Raises
    ------
    RecordError
        When ``path`` is a file (or another non-folder), or cannot be created.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise RecordError(
            f"{what} {path} is a file, not a folder; give a folder to write into "
            f"(it is created when missing)"
        )
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise RecordError(
            f"cannot create the folder {what} {path}: {error.strerror or error}"
        ) from None
    return path


@dataclass(frozen=True)
class LiveFiles:
    """The headset's files of one study, all under ``<study>/live/``.

    Examples
    --------
    >>> files = live_files("study1")
    >>> files.tls.as_posix(), files.calibration.as_posix()
    ('study1/live/tls', 'study1/live/calibration.json')
    """

    #: ``<study>/live/``.
    folder: Path

    @property
    def tls(self) -> Path:
        """The folder of the study's self-signed certificate (``cert.pem``, ``key.pem``)."""
        return self.folder / "tls"

    @property
    def calibration(self) -> Path:
        """The headset's accepted calibration (robot base in headset space), JSON."""
        return self.folder / "calibration.json"


def live_files(study: str | os.PathLike[str]) -> LiveFiles:
    """The headset's files of the study folder ``study`` (nothing is created)."""
    return LiveFiles(Path(study) / LIVE_FOLDER)


def study_containing(path: str | os.PathLike[str]) -> Path | None:
    """The nearest folder at or above ``path`` that holds a ``study.json``, or None.

    A trial's file ``<study>/recordings/<trial>.mcap`` gives ``<study>``; a file outside any
    study gives None.
    """
    start = Path(path).resolve()
    for folder in (start, *start.parents):
        if (folder / STUDY_FILE).is_file():
            return folder
    return None

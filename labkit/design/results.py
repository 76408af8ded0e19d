"""A design run's folder on disk: its manifest and the records that stream in as tasks finish.

``design.json`` holds what determines the results (protocol hash, participant counts,
replicates, seed, parameters file hash, recorded sample, labkit's code hash); a rerun into the
same folder with the same arguments resumes, with different ones (or other code) it refuses.
Each finished task is one JSON line appended to a :class:`JsonLines` file and flushed to disk
at once, so an interrupted run loses at most the tasks that were still running. A line torn
by a crash (the last one, without its newline) is dropped on reading and cut off before the
next append.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from labkit.errors import SimError

__all__ = ["JsonLines", "check_manifest"]

MANIFEST = "design.json"


#: Manifest keys that describe where a run started rather than what it computes: written, and
#: kept from the first start when a run is resumed (on another machine, say), never compared.
DESCRIPTIVE_KEYS = frozenset({"numeric_environment"})
#: The manifest key of the code that computes (:func:`labkit.source_fingerprint.source_sha256`).
CODE_KEY = "labkit_source_sha256"


def check_manifest(folder: Path, manifest: Mapping[str, Any]) -> bool:
    """Write ``manifest`` into a new or empty ``folder``, or check it against the one there.

    The keys of :data:`DESCRIPTIVE_KEYS` are written but not compared.

    Returns
    -------
    bool
        ``True`` when ``folder`` already held this manifest (a resumed run).

    Raises
    ------
    SimError
        When the folder holds another run's manifest, or other files without one.
    """
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / MANIFEST
    wanted = json.loads(json.dumps(dict(manifest)))
    if path.is_file():
        found = json.loads(path.read_text("utf-8"))
        differ = sorted(
            k
            for k in (set(found) | set(wanted)) - DESCRIPTIVE_KEYS
            if found.get(k) != wanted.get(k)
        )
        if differ == [CODE_KEY]:
            raise SimError(
                f"{folder} holds a run started by other labkit code ({CODE_KEY}: "
                f"{found.get(CODE_KEY)!r} there, {wanted.get(CODE_KEY)!r} now): its participants "
                f"and these would come from two simulators; finish it with the labkit that "
                f"started it, or give a new --out"
            )
        if differ:
            shown = "; ".join(f"{k}: {found.get(k)!r} there, {wanted.get(k)!r} now" for k in differ)
            raise SimError(
                f"{folder} holds a run with other arguments ({shown}); rerun with "
                f"the same arguments to resume it, or give a new --out"
            )
        return True
    if any(folder.iterdir()):
        raise SimError(
            f"{folder} is not empty and holds no {MANIFEST}; give a new or empty --out folder"
        )
    path.write_text(json.dumps(wanted, indent=2, sort_keys=True) + "\n", "utf-8")
    return False


class JsonLines:
    """An append-only file of JSON records, one per line, each on disk once appended.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "r.jsonl"
    >>> log = JsonLines(path)
    >>> log.append({"a": 1})
    >>> with open(path, "a") as f:
    ...     _ = f.write('{"a": 2, "torn')   # a crash in the middle of a line
    >>> list(JsonLines(path))
    [{'a': 1}]
    >>> JsonLines(path).append({"a": 3}); list(JsonLines(path))
    [{'a': 1}, {'a': 3}]
    """

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self._repaired = False

    def __iter__(self) -> Iterator[dict[str, Any]]:
        if not self.path.is_file():
            return
        with open(self.path, "rb") as handle:
            for line in handle:
                if not line.endswith(b"\n"):
                    return  # torn by a crash: never finished, so never counted
                yield json.loads(line)

    def _repair(self) -> None:
        """Cut a torn last line off, so the next record starts on a line of its own."""
        self._repaired = True
        if not self.path.is_file():
            return
        data = self.path.read_bytes()
        end = data.rfind(b"\n") + 1
        if end < len(data):
            with open(self.path, "r+b") as handle:
                handle.truncate(end)

    def append(self, record: Mapping[str, Any]) -> None:
        """Append one record and push it to the disk (flush and fsync)."""
        if not self._repaired:
            self._repair()
        line = json.dumps(record, sort_keys=True, allow_nan=True) + "\n"
        with open(self.path, "a", encoding="utf-8") as handle:
            handle.write(line)
            handle.flush()
            os.fsync(handle.fileno())


def require_folder(path: Path) -> Path:
    """``path`` when it is a directory or does not exist; else a clear error."""
    if path.exists() and not path.is_dir():
        raise SimError(f"--out {path} is a file; give a folder")
    return path

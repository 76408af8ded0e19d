"""Rebuild a complete, indexed MCAP file from a truncated or damaged one.

``labkit recover FILE`` reads ``FILE`` (never writing to it), keeps every message of every
intact chunk (and any unchunked message), and writes them with the original schemas, channels
and metadata to a new file with a full summary: statistics, chunk and message indexes. It
reports how many messages and what time span it kept and what it could not read (damaged
chunks with their time ranges, and unreadable bytes such as a chunk cut short by a kill).

The output is written under a temporary name, fsynced and renamed into place, so a kill or a
full disk during recovery never leaves a partial file under the output's name.
:func:`recover_once` is the session's resume step: it keeps a complete earlier recovery
instead of failing on it, and writes beside a partial one left by an older labkit, so a
resume is never blocked by its own earlier attempt.

Examples
--------
>>> import pathlib, tempfile
>>> from labkit.record.mcap_writer import McapWriter
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> with open(folder / "t.mcap", "wb") as f:
...     w = McapWriter(f)
...     cid = w.add_channel("/x", w.add_schema("x", "jsonschema", b"{}"))
...     for t in range(3):
...         w.add_message(cid, t, b"{}")
...         _ = w.close_chunk()
...     w.finish()
>>> cut = folder / "cut.mcap"
>>> _ = cut.write_bytes((folder / "t.mcap").read_bytes()[:-400])  # lose the summary
>>> report = recover(cut)
>>> report.message_counts, report.complete_before, report.output.name
({'/x': 3}, False, 'cut.mcap.recovered.mcap')
"""

from __future__ import annotations

import contextlib
import glob
import hashlib
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

from labkit.errors import RecordError
from labkit.record.atomic import remove_stale_temporaries, temporary_beside
from labkit.record.disk import disk_full_error, is_disk_full
from labkit.record.mcap_scan import McapScan, scan_mcap
from labkit.record.mcap_writer import McapWriter
from labkit.record.paths import file_sha256

__all__ = [
    "RecoveryReport",
    "default_output",
    "recover",
    "recover_once",
    "recover_trial_file",
    "recovered_copies",
    "recovered_from",
]


@dataclass(frozen=True)
class RecoveryReport:
    """What :func:`recover` kept and lost.

    Attributes
    ----------
    source, output : Path
        The damaged file (untouched) and the rebuilt one.
    complete_before : bool
        The source was already a complete, valid file (the output is then a faithful copy).
    message_counts : dict of str to int
        Messages kept per topic.
    first_log_time_ns, last_log_time_ns : int or None
        Time span of the kept messages.
    lost_chunks : list of (start_ns, end_ns, detail)
        Damaged chunks: the time range their header declared and why they were dropped.
    unreadable_bytes : int
        Bytes of the source that could not be parsed (a cut-off tail, a damaged header).
    problems : list of str
        Everything the scan found wrong, in file order.
    sha256 : str
        SHA-256 of the output file.
    """

    source: Path
    output: Path
    complete_before: bool
    message_counts: dict[str, int]
    first_log_time_ns: int | None
    last_log_time_ns: int | None
    lost_chunks: list[tuple[int, int, str]] = field(default_factory=list)
    unreadable_bytes: int = 0
    problems: list[str] = field(default_factory=list)
    sha256: str = ""

    @property
    def message_count(self) -> int:
        """Messages kept over all topics."""
        return sum(self.message_counts.values())


def default_output(path: str | os.PathLike[str]) -> Path:
    """``FILE.recovered.mcap`` beside ``FILE``."""
    path = Path(path)
    return path.with_name(path.name + ".recovered.mcap")


def recover(
    path: str | os.PathLike[str],
    out: str | os.PathLike[str] | None = None,
    *,
    compression: str = "zstd",
    chunk_max_bytes: int = 1 << 20,
) -> RecoveryReport:
    """Rebuild ``path`` into ``out`` (default :func:`default_output`), keeping intact messages.

    Raises
    ------
    RecordError
        When ``path`` is missing or not an MCAP file at all, or ``out`` exists or is ``path``.
    """
    source = Path(path)
    output = default_output(source) if out is None else Path(out)
    _check_source(source)
    if output.exists() or output.is_symlink():
        raise RecordError(f"{output} exists; recover never overwrites: pass another --out")
    if not output.parent.is_dir():
        raise RecordError(
            f"cannot write {output}: the folder {output.parent} does not exist; "
            f"create it first or pass another --out"
        )
    if output.resolve() == source.resolve():
        raise RecordError(f"--out {output} is the damaged file itself; pass another path")
    digest = hashlib.sha256()
    batches: list[list[tuple[int, int, bytes]]] = []
    scan = scan_mcap(source, on_messages=batches.append)
    if scan.header is None and not scan.channels:
        raise RecordError(
            f"{source} is not an MCAP file (or its start is destroyed): "
            f"{'; '.join(scan.problems) or 'no header'}"
        )
    try:
        kept, writer = _rewrite(scan, batches, output, digest, compression, chunk_max_bytes)
    except OSError as error:  # the temporary file is gone; nothing partial is left
        if is_disk_full(error):
            raise disk_full_error(output.parent, f"recovering {source.name}") from None
        raise RecordError(f"cannot write {output}: {error.strerror or error}") from None
    return _report(scan, source, output, kept, digest.hexdigest(), writer.log_time_span_ns)


class _Digest(Protocol):
    """What the rewrite feeds the recovered file's bytes to (a :mod:`hashlib` hash)."""

    def update(self, data: bytes, /) -> None: ...


def _rewrite(
    scan: McapScan,
    batches: list[list[tuple[int, int, bytes]]],
    output: Path,
    digest: _Digest,
    compression: str,
    chunk_max_bytes: int,
) -> tuple[dict[int, int], McapWriter]:
    with temporary_beside(output) as (_, f):
        writer = McapWriter(
            f,
            compression=compression,
            profile=scan.header[0] if scan.header else "",
            library="labkit recover",
            on_bytes=digest.update,
        )
        schema_ids = {
            old: writer.add_schema(name, encoding, data)
            for old, (name, encoding, data) in sorted(scan.schemas.items())
        }
        channel_ids = {
            old: writer.add_channel(
                c.topic, schema_ids.get(c.schema_id, 0), c.message_encoding, c.metadata
            )
            for old, c in sorted(scan.channels.items())
        }
        for name, values in scan.metadata:
            writer.add_metadata(name, values)
        kept: dict[int, int] = {}
        for batch in batches:
            for old, log_time, data in batch:
                new = channel_ids.get(old)
                if new is None:  # a message whose channel record was lost: unusable
                    continue
                writer.add_message(new, log_time, data)
                kept[old] = kept.get(old, 0) + 1
                if writer.open_chunk_bytes >= chunk_max_bytes:
                    writer.close_chunk()
        writer.finish()
    return kept, writer


def _check_source(source: Path) -> None:
    """A clear error for a source that is not a readable regular file."""
    if not source.exists():
        raise RecordError(f"{source} does not exist")
    if source.is_dir():
        raise RecordError(
            f"{source} is a directory, not an MCAP file; give one trial's file "
            f"(e.g. recordings/<name>.mcap)"
        )
    if not source.is_file():
        raise RecordError(
            f"{source} is not a regular file (a FIFO, socket or device); recover "
            f"reads only MCAP files"
        )


def recovered_copies(path: str | os.PathLike[str]) -> list[Path]:
    """The recoveries of ``path`` that exist beside it (``.recovered.mcap``, then numbered)."""
    path = Path(path)
    numbered = sorted(
        path.parent.glob(f"{glob.escape(path.name)}.recovered-*.mcap"),
        key=lambda p: (len(p.name), p.name),
    )
    first = default_output(path)
    return ([first] if first.is_file() else []) + [p for p in numbered if p.is_file()]


def recovered_from(name: str) -> str | None:
    """The name of the file that ``name`` is a recovery of, or ``None``."""
    match = _RECOVERED.fullmatch(name)
    return match.group(1) if match else None


_RECOVERED = re.compile(r"(.+)\.recovered(?:-\d+)?\.mcap")


def recover_once(path: str | os.PathLike[str]) -> RecoveryReport:
    """Recover ``path`` for a resumed session; never blocked by an earlier attempt.

    * A complete ``FILE.recovered.mcap`` (an earlier resume finished recovering but was killed
      before the ledger recorded it) is kept and reported as it is.
    * A partial or empty one (left by a labkit that did not write atomically, or by a full
      disk) is left untouched for the audit, and the recovery is written to
      ``FILE.recovered-2.mcap`` (or the next free number).
    * Temporaries of an interrupted recovery are removed first.
    """
    source = Path(path)
    output = default_output(source)
    for n in range(2, 100):
        remove_stale_temporaries(output.parent, output.name)
        if not output.exists():
            return recover(source, output)
        with contextlib.suppress(RecordError, OSError):
            scan = scan_mcap(output)
            if scan.complete:
                return _report(
                    scan,
                    source,
                    output,
                    dict(scan.counts),
                    file_sha256(output),
                    None
                    if scan.start_ns is None
                    else (scan.start_ns, scan.end_ns or scan.start_ns),
                )
        output = source.with_name(f"{source.name}.recovered-{n}.mcap")
    raise RecordError(f"{source} has 98 earlier recoveries beside it; remove the partial ones")


def recover_trial_file(path: str | os.PathLike[str]) -> RecoveryReport | None:
    """Recover the file of a trial whose process was killed; ``None``: it recorded nothing.

    A recording's start is written under a temporary name (:class:`~labkit.record.recorder.
    TrialRecorder`), so a kill before it took the file's name leaves only that temporary,
    which is removed. An empty file (a power cut as the file was made, or a file of an older
    labkit, which made it before writing its start) holds nothing and is removed too.
    Anything else is recovered by :func:`recover_once`.
    """
    source = Path(path)
    remove_stale_temporaries(source.parent, source.name)
    if source.is_file() and source.stat().st_size == 0:
        source.unlink()
    if not source.is_file():
        return None
    return recover_once(source)


def _report(
    scan: McapScan,
    source: Path,
    output: Path,
    kept: dict[int, int],
    sha256: str,
    span: tuple[int, int] | None,
) -> RecoveryReport:
    counts = {c.topic: kept.get(cid, 0) for cid, c in sorted(scan.channels.items())}
    dropped = sum(n for cid, n in scan.counts.items() if cid not in scan.channels)
    problems = list(scan.problems)
    if dropped:
        problems.append(f"{dropped} messages on channels whose definition was lost")
    return RecoveryReport(
        source=source,
        output=output,
        complete_before=scan.complete,
        message_counts=counts,
        first_log_time_ns=None if span is None else span[0],
        last_log_time_ns=None if span is None else span[1],
        lost_chunks=[(c.start_ns, c.end_ns, c.problem or "") for c in scan.lost_chunks],
        unreadable_bytes=scan.skipped_bytes,
        problems=problems,
        sha256=sha256,
    )

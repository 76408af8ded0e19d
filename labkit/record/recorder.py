"""The trial recorder: one MCAP file per trial, written on a background thread.

The control loop calls :meth:`TrialRecorder.write` (or :meth:`~TrialRecorder.write_many` for a
tick's worth of messages); that only appends to a queue, well under a microsecond. A writer
thread encodes the payloads with orjson, packs them into the open chunk
(:class:`~labkit.record.mcap_writer.McapWriter`), and closes the chunk — compressed, indexed,
handed to the operating system — when it reaches ``chunk_max_bytes`` *or* when it has been open
``chunk_max_age_s`` of wall time. So a SIGKILL loses at most about ``chunk_max_age_s`` plus one
wake-up interval of data; with ``fsync=True`` each chunk is also forced to disk, which bounds a
power cut's loss the same way. A message orjson cannot encode (an integer beyond 64 bits, a
value that is not JSON) is dropped, counted (:attr:`RecordingSummary.dropped_counts`) and
recorded as a ``recorder`` fault on ``/device/status``, and the trial goes on. Any other
exception on the writer thread (the file cannot be written) is re-raised by the next
``write``/``close``, never swallowed; the file keeps what was written before it.

Payload ownership passes to the recorder: do not mutate a payload (or a numpy array in it)
after writing it, since it is encoded later, on the writer thread.

The trial's metadata record (``labkit.trial``, string values) has the keys of
:data:`METADATA_KEYS`; ``labkit audit`` compares them with the ledger, so they mean:

================= =========================================================================
``study``         the study's name (``Ledger.study().name``)
``participant``   the participant's pseudonymous code (``P01``)
``session``       the ledger's session id (``Session.id``)
``condition``     condition id (``gui``, ``ar``, ``haptic``, ``ar_haptic``)
``task``          task id (``placing``, ...)
``trial``         the ledger's trial id (``Trial.id``; a rerun has its own id)
``protocol_sha256`` the study protocol's sha256 (``Ledger.protocol().sha256``)
``labkit_version`` filled in when absent
``seed``          the session's seed
================= =========================================================================

Extra keys (``attempt``, ``practice``, ``clock``...) are kept as given.

Examples
--------
>>> import tempfile, pathlib
>>> from labkit.channels import CRITICALITY
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> meta = dict(study="s", participant="P01", session=1, condition="ar", task="placing",
...             trial=1, protocol_sha256="0" * 64, seed=7)
>>> with TrialRecorder(folder / "t1.mcap", metadata=meta) as rec:
...     for tick in range(3):
...         rec.write(CRITICALITY, 1_000_000 * tick,
...                   {"tick": tick, "C": 0.0, "sigma": 0.01, "critical": False})
>>> rec.summary.message_counts[CRITICALITY], rec.summary.last_log_time_ns
(3, 2000000)
"""

from __future__ import annotations

import collections
import contextlib
import hashlib
import os
import threading
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import TypeAlias

import orjson

import labkit
from labkit.channels import CHANNELS, DEVICE_STATUS, channel, schema_bytes, validate_message
from labkit.errors import RecordError
from labkit.numeric_environment import numeric_environment
from labkit.record.atomic import fsync_folder, publish_new, temporary_name
from labkit.record.disk import disk_full_error, is_disk_full
from labkit.record.mcap_writer import McapWriter

__all__ = [
    "METADATA_KEYS",
    "METADATA_NAME",
    "NUMERIC_ENVIRONMENT_NAME",
    "Payload",
    "RecorderClosedError",
    "RecorderFailedError",
    "RecordingSummary",
    "TrialRecorder",
]

#: Name of the MCAP metadata record describing the trial.
METADATA_NAME = "labkit.trial"
#: Name of the MCAP metadata record of the machine's numeric environment
#: (:func:`labkit.numeric_environment.numeric_environment`): CPU, BLAS kernel, SIMD, libm.
NUMERIC_ENVIRONMENT_NAME = "labkit.numeric_environment"
#: Keys the trial's metadata record must have (``labkit_version`` is filled in when absent).
METADATA_KEYS = (
    "study",
    "participant",
    "session",
    "condition",
    "task",
    "trial",
    "protocol_sha256",
    "labkit_version",
    "seed",
)

#: A message as written: a JSON-able mapping (numpy arrays allowed; orjson encodes it on the
#: writer thread) or JSON already encoded.
Payload: TypeAlias = Mapping[str, object] | bytes
#: A queue entry: one message on its channel, or a tick's messages by topic (channel ``None``).
_Pending: TypeAlias = tuple[int, int, Payload] | tuple[None, int, Iterable[tuple[str, Payload]]]

_ENCODE_OPTIONS = orjson.OPT_SERIALIZE_NUMPY
# Messages the writer thread handles before it lets the loop thread have the GIL.
_SLICE = 512


class RecorderFailedError(RecordError):
    """The writer thread failed; the file holds every chunk closed before the failure."""


class RecorderClosedError(RecordError):
    """A write after :meth:`TrialRecorder.close`."""


@dataclass(frozen=True)
class RecordingSummary:
    """What a closed trial file holds; the ledger stores it with the trial.

    Attributes
    ----------
    path : Path
        The MCAP file.
    sha256 : str
        Hex SHA-256 of the whole file.
    message_counts : dict of str to int
        Messages per topic, every declared topic included (0 when none).
    first_log_time_ns, last_log_time_ns : int or None
        Earliest and latest message log time, nanoseconds; ``None`` for a file with no message.
    size_bytes : int
        File size.
    chunk_count : int
        Chunks written.
    writer_cpu_s : float
        CPU time the writer thread spent (encoding, packing, compressing, writing), seconds.
    dropped_counts : dict of str to int
        Messages dropped because they could not be encoded, per topic (empty when none).
    """

    path: Path
    sha256: str
    message_counts: dict[str, int]
    first_log_time_ns: int | None
    last_log_time_ns: int | None
    size_bytes: int
    chunk_count: int
    writer_cpu_s: float = 0.0
    dropped_counts: dict[str, int] = field(default_factory=dict)

    @property
    def message_count(self) -> int:
        """Messages over all topics."""
        return sum(self.message_counts.values())


class TrialRecorder:
    """Record one trial to a new MCAP file at ``path`` (never overwrites an existing file).

    Parameters
    ----------
    path : path-like
        The file to create; its folder must exist. An existing file is an error.
    metadata : mapping
        The trial's metadata record; needs every key of :data:`METADATA_KEYS` (values are
        stored as strings; ``labkit_version`` defaults to this labkit's version).
    topics : iterable of str, optional
        Channels to declare; default every channel of :data:`~labkit.channels.CHANNELS`
        (a declared channel with no message still shows in the file, with count 0).
    chunk_max_age_s : float
        Close the open chunk once it has been open this long (wall time, seconds). This is the
        bound on what a SIGKILL loses.
    chunk_max_bytes : int
        Close the open chunk once its uncompressed records reach this size.
    compression : {"zstd", "lz4", ""}
        Chunk compression (zstd by measurement: see ``labkit bench recorder``).
    fsync : bool
        ``os.fsync`` after every chunk, so a power cut loses no more than a SIGKILL.
    validate : bool
        Validate every payload against its schema on the writer thread (slow; for tests).
    max_pending : int
        Queue entries (one per ``write``, one per ``write_many``) allowed before a write waits
        for the writer thread to catch up: back-pressure that bounds memory (20 000 ticks of
        ``write_many`` is 20 s at 1 kHz, far more than the writer ever lags in real time).
    """

    def __init__(
        self,
        path: str | os.PathLike[str],
        *,
        metadata: Mapping[str, object],
        topics: Iterable[str] | None = None,
        chunk_max_age_s: float = 0.1,
        chunk_max_bytes: int = 1 << 20,
        compression: str = "zstd",
        fsync: bool = False,
        validate: bool = False,
        max_pending: int = 20_000,
    ) -> None:
        if not 0 < chunk_max_age_s <= 10:
            raise RecordError(f"chunk_max_age_s must be in (0, 10] seconds; got {chunk_max_age_s}")
        self.path = Path(path)
        self._metadata = _metadata_strings(metadata)
        self._chunk_max_age_s = chunk_max_age_s
        self._chunk_max_bytes = chunk_max_bytes
        self._fsync = fsync
        self._validate = validate
        self._max_pending = max_pending
        self._pending: collections.deque[_Pending] = collections.deque()
        self._wake = threading.Event()
        self._drained = threading.Condition()
        self._stopping = False
        self._error: BaseException | None = None
        self._summary: RecordingSummary | None = None
        self._sha = hashlib.sha256()
        self._writer_cpu_s = 0.0
        self._dropped: collections.Counter[str] = collections.Counter()
        exists = RecordError(
            f"{self.path} exists; a recording is never overwritten: use a new trial file"
        )
        if self.path.exists() or self.path.is_symlink():
            raise exists
        # The file's start (header, schemas, channels, the trial's metadata) is written under
        # a temporary name and only then given its own: a kill at any moment leaves either no
        # file or one that begins a whole recording, never an empty or headless one.
        start = temporary_name(self.path)
        try:
            self._file = open(start, "xb")  # noqa: SIM115 - closed by the writer thread
        except OSError as error:
            raise RecordError(f"cannot create {self.path}: {error}") from error
        self._ids: dict[str, int] = {}
        self._topics: list[str] = []
        try:
            self._writer = McapWriter(
                self._file,
                compression=compression,
                library=f"labkit {labkit.__version__}",
                on_bytes=self._sha.update,
            )
            self._declare(CHANNELS if topics is None else topics)
            if fsync:
                os.fsync(self._file.fileno())
            publish_new(start, self.path)
            if fsync:
                fsync_folder(self.path.parent)
        except BaseException as error:
            with contextlib.suppress(OSError):
                self._file.close()
            with contextlib.suppress(OSError):
                start.unlink()  # ours, just created, and holds no message yet
            if isinstance(error, FileExistsError):
                raise exists from None
            if is_disk_full(error):
                raise disk_full_error(self.path.parent, f"creating {self.path.name}") from None
            raise
        self._thread = threading.Thread(
            target=self._run, name=f"TrialRecorder({self.path.name})", daemon=True
        )
        self._thread.start()

    def _declare(self, topics: Iterable[str]) -> None:
        schema_ids: dict[str, int] = {}
        for topic in topics:
            spec = channel(topic)
            name = spec.schema_name
            if name not in schema_ids:
                text = schema_bytes(name, spec.schema_package)
                schema_ids[name] = self._writer.add_schema(name, "jsonschema", text)
            self._ids[topic] = self._writer.add_channel(topic, schema_ids[name], "json")
            self._topics.append(topic)
        self._writer.add_metadata(METADATA_NAME, self._metadata)
        self._writer.add_metadata(NUMERIC_ENVIRONMENT_NAME, numeric_environment())
        self._file.flush()

    # -- the loop thread's side ------------------------------------------------------------

    def write(self, topic: str, log_time_ns: int, payload: Payload) -> None:
        """Queue one message. ``payload``: a JSON-able dict (numpy allowed) or encoded JSON bytes.

        ``log_time_ns`` is the session clock's time, integer nanoseconds.
        """
        if self._error is not None:
            self._raise_error()
        try:
            channel_id = self._ids[topic]
        except KeyError:
            raise self._unknown(topic) from None
        self._pending.append((channel_id, log_time_ns, payload))
        if len(self._pending) > self._max_pending:
            self._throttle()

    def write_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None:
        """Queue several ``(topic, payload)`` messages with one log time (one control tick).

        The cheapest way to record a tick: one queue entry for all of them. Topics are checked
        on the writer thread; an unknown one fails the next call.
        """
        if self._error is not None:
            self._raise_error()
        self._pending.append((None, log_time_ns, messages))
        if len(self._pending) > self._max_pending:
            self._throttle()

    def close(self) -> RecordingSummary:
        """Write everything queued, finish the file (summary and indexes) and return its summary.

        Safe to call more than once. Re-raises a writer-thread failure.
        """
        if self._summary is not None:
            return self._summary
        if isinstance(self._error, RecorderClosedError):
            raise self._error
        self._stopping = True
        self._wake.set()
        self._thread.join()
        if self._error is not None:
            self._raise_error()
        counts = self._writer.message_counts
        span = self._writer.log_time_span_ns
        self._summary = RecordingSummary(
            path=self.path,
            sha256=self._sha.hexdigest(),
            message_counts={topic: counts[self._ids[topic]] for topic in self._topics},
            first_log_time_ns=None if span is None else span[0],
            last_log_time_ns=None if span is None else span[1],
            size_bytes=self.path.stat().st_size,
            chunk_count=self._writer.chunk_count,
            writer_cpu_s=self._writer_cpu_s,
            dropped_counts=dict(self._dropped),
        )
        self._error = RecorderClosedError(f"{self.path} is closed; start a new recorder")
        return self._summary

    @property
    def summary(self) -> RecordingSummary:
        """The summary of a closed recorder."""
        if self._summary is None:
            raise RecordError(f"{self.path} is still open; close() it first")
        return self._summary

    @property
    def pending(self) -> int:
        """Queue entries not yet taken by the writer thread."""
        return len(self._pending)

    def __enter__(self) -> TrialRecorder:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc_type is None:
            self.close()
            return
        # Keep the original exception; still finish the file so nothing queued is lost.
        with contextlib.suppress(RecordError):
            self.close()

    def _raise_error(self) -> None:
        error = self._error
        if isinstance(error, RecordError):
            raise error
        if is_disk_full(error):
            raise disk_full_error(self.path.parent, f"recording {self.path.name}") from error
        raise RecorderFailedError(
            f"recording to {self.path} failed on the writer thread: {error!r}; the file keeps "
            f"every chunk closed before the failure (run `labkit recover` on it)"
        ) from error

    def _unknown(self, topic: str) -> RecordError:
        channel(topic)  # raises UnknownTopicError for a topic labkit does not know at all
        return RecordError(
            f"{topic} was not declared for {self.path.name}; pass it in topics= when "
            f"creating the recorder"
        )

    def _throttle(self) -> None:
        with self._drained:
            self._wake.set()
            self._drained.wait_for(
                lambda: len(self._pending) <= self._max_pending // 2 or self._error is not None,
                timeout=30,
            )
        if self._error is not None:
            self._raise_error()

    # -- the writer thread -----------------------------------------------------------------

    def _run(self) -> None:
        wake_s = min(self._chunk_max_age_s / 4, 0.025)
        chunk_opened = 0.0
        cpu_start = time.thread_time()
        try:
            while True:
                self._wake.wait(wake_s)
                self._wake.clear()
                stopping = self._stopping
                while self._pending:
                    if self._writer.open_chunk_bytes == 0:
                        chunk_opened = time.monotonic()
                    self._encode_slice()
                    if (
                        self._writer.open_chunk_bytes >= self._chunk_max_bytes
                        or time.monotonic() - chunk_opened >= self._chunk_max_age_s
                    ):
                        self._close_chunk()
                    if len(self._pending) <= self._max_pending // 2:
                        with self._drained:
                            self._drained.notify_all()
                    time.sleep(0)  # let the loop thread take the GIL between slices
                if (
                    self._writer.open_chunk_bytes
                    and time.monotonic() - chunk_opened >= self._chunk_max_age_s
                ):
                    self._close_chunk()
                if stopping:
                    break
            self._writer.finish()
            self._file.flush()
            if self._fsync:
                os.fsync(self._file.fileno())
        except BaseException as error:  # re-raised on the loop thread by write/close
            self._error = error
            with self._drained:
                self._drained.notify_all()
        finally:
            try:
                self._file.close()  # flushes what is buffered: may fail on a full disk too
            except OSError as error:
                if self._error is None:
                    self._error = error
            self._writer_cpu_s = time.thread_time() - cpu_start

    def _close_chunk(self) -> None:
        self._writer.close_chunk()
        self._file.flush()
        if self._fsync:
            os.fsync(self._file.fileno())

    def _encode_slice(self) -> None:
        pending = self._pending
        ids = self._ids
        dumps = orjson.dumps
        validate = self._validate
        encoded: list[tuple[int, int, bytes]] = []
        try:
            for _ in range(min(_SLICE, len(pending))):
                entry = pending.popleft()
                if entry[0] is None:
                    _, log_time_ns, messages = entry
                    for topic, item in messages:
                        topic_id = ids.get(topic)
                        if topic_id is None:
                            raise self._unknown(topic)
                        try:
                            data = self._encode(topic, item, validate)
                        except orjson.JSONEncodeError as error:
                            self._drop(topic_id, log_time_ns, error, encoded)
                            continue
                        encoded.append((topic_id, log_time_ns, data))
                    continue
                channel_id, log_time_ns, payload = entry
                try:
                    if validate or type(payload) is not dict:
                        data = self._encode(self._topics[channel_id], payload, validate)
                    else:
                        data = dumps(payload, option=_ENCODE_OPTIONS)
                except orjson.JSONEncodeError as error:
                    self._drop(channel_id, log_time_ns, error, encoded)
                    continue
                encoded.append((channel_id, log_time_ns, data))
        finally:
            # Also when the slice failed: what was encoded before the failure is kept.
            self._writer.add_messages(encoded)

    def _drop(
        self,
        channel_id: int,
        log_time_ns: int,
        error: Exception,
        encoded: list[tuple[int, int, bytes]],
    ) -> None:
        """A message orjson cannot encode (an integer beyond 64 bits, a non-JSON value): drop
        it, count it, and record the fault in the file (``/device/status``, on the 1st, 2nd,
        4th, 8th... drop of each topic) rather than lose the trial."""
        topic = self._topics[channel_id]
        self._dropped[topic] += 1
        n = self._dropped[topic]
        status_id = self._ids.get(DEVICE_STATUS)
        if status_id is None or n & (n - 1):
            return
        status = {
            "device": "recorder",
            "status": "degraded",
            "faults": [
                {
                    "code": "unencodable_message",
                    "severity": "error",
                    "detail": f"dropped a {topic} message it cannot encode ({error}); "
                    f"{n} dropped on {topic} so far",
                }
            ],
        }
        encoded.append((status_id, log_time_ns, orjson.dumps(status)))

    @staticmethod
    def _encode(topic: str, payload: Payload, validate: bool) -> bytes:
        if isinstance(payload, bytes | bytearray | memoryview):
            data = bytes(payload)
            if validate:
                validate_message(topic, orjson.loads(data))
            return data
        if validate:
            validate_message(topic, payload)
        return orjson.dumps(payload, option=_ENCODE_OPTIONS)


def _metadata_strings(metadata: Mapping[str, object]) -> dict[str, str]:
    values = {str(k): str(v) for k, v in metadata.items()}
    values.setdefault("labkit_version", labkit.__version__)
    missing = [k for k in METADATA_KEYS if k not in values]
    if missing:
        raise RecordError(
            f"trial metadata lacks {', '.join(missing)}; a trial file needs every one of "
            f"{', '.join(METADATA_KEYS)}"
        )
    return values

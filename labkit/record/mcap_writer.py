"""A lean MCAP writer: chunked, compressed, fully indexed files, built for throughput.

The ``mcap`` package's :class:`mcap.writer.Writer` builds a dataclass per message and costs
about 4.7 µs a message; a study at 1 kHz writes ten or more messages a tick, millions per
simulated run. This writer packs each message record with one :func:`struct.pack` into the open
chunk's buffer and keeps the chunk's message index as a flat list, about 0.5 µs a message. It
writes what the MCAP specification (format version 0) asks of a complete file: header, schemas,
channels, metadata, chunks each followed by its message indexes, data end with the data
section's CRC, and a summary (schemas, channels, statistics, metadata index, chunk indexes),
summary offsets and footer with the summary CRC. Readers are the ``mcap`` package and, in the
tests, the independent TypeScript ``@mcap/core``.

It is synchronous and not thread-safe; :class:`labkit.record.recorder.TrialRecorder` runs it on
a background thread.

Examples
--------
>>> import io
>>> from mcap.reader import make_reader
>>> buffer = io.BytesIO()
>>> writer = McapWriter(buffer, compression="zstd")
>>> sid = writer.add_schema("labkit.Example", "jsonschema", b"{}")
>>> cid = writer.add_channel("/example", sid, "json")
>>> writer.add_message(cid, 1_000, b'{"x":1}')
>>> writer.finish()
>>> _ = buffer.seek(0)
>>> [(c.topic, m.log_time, m.data) for _, c, m in make_reader(buffer).iter_messages()]
[('/example', 1000, b'{"x":1}')]
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import BinaryIO

import lz4.frame
import zstandard

from labkit.errors import RecordError

__all__ = [
    "COMPRESSIONS",
    "MAGIC",
    "ChunkInfo",
    "McapWriter",
    "Op",
    "compressor",
]

#: The MCAP magic that starts and ends every file (format version 0).
MAGIC = b"\x89MCAP0\r\n"

#: Compression names as MCAP spells them ("" = none).
COMPRESSIONS = ("zstd", "lz4", "")


class Op:
    """MCAP record opcodes."""

    HEADER = 0x01
    FOOTER = 0x02
    SCHEMA = 0x03
    CHANNEL = 0x04
    MESSAGE = 0x05
    CHUNK = 0x06
    MESSAGE_INDEX = 0x07
    CHUNK_INDEX = 0x08
    STATISTICS = 0x0B
    METADATA = 0x0C
    METADATA_INDEX = 0x0D
    SUMMARY_OFFSET = 0x0E
    DATA_END = 0x0F


_RECORD_HEAD = struct.Struct("<BQ")
# Message record: opcode, length, channel id, sequence, log time, publish time; data follows.
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")
_MESSAGE_FIXED = _MESSAGE_HEAD.size - _RECORD_HEAD.size  # 22 bytes before the data


def _string(text: str) -> bytes:
    raw = text.encode()
    return struct.pack("<I", len(raw)) + raw


def _string_map(mapping: Mapping[str, str]) -> bytes:
    body = b"".join(_string(k) + _string(v) for k, v in sorted(mapping.items()))
    return struct.pack("<I", len(body)) + body


def _record(op: int, body: bytes) -> bytes:
    return _RECORD_HEAD.pack(op, len(body)) + body


def compressor(name: str, level: int | None = None) -> Callable[[bytes], bytes]:
    """A function compressing a chunk's records as MCAP's ``compression`` ``name`` expects.

    ``zstd`` makes a Zstandard frame (default level 1, see the recorder benchmark); ``lz4``
    an LZ4 frame; ``""`` none.
    """
    if name == "zstd":
        return zstandard.ZstdCompressor(level=1 if level is None else level).compress
    if name == "lz4":
        lz4_level = 0 if level is None else level
        return lambda data: lz4.frame.compress(data, compression_level=lz4_level)
    if name == "":
        return bytes
    raise RecordError(f"unknown MCAP compression {name!r}; expected one of 'zstd', 'lz4', ''")


@dataclass
class ChunkInfo:
    """What one closed chunk held; the chunk index record is built from it."""

    start_ns: int
    end_ns: int
    offset: int
    length: int
    index_offsets: dict[int, int]
    index_length: int
    compressed_size: int
    uncompressed_size: int
    message_count: int


@dataclass
class _Stats:
    message_count: int = 0
    start_ns: int = 0
    end_ns: int = 0
    channel_counts: dict[int, int] = field(default_factory=dict)


class McapWriter:
    """Write one MCAP file to a binary stream.

    Parameters
    ----------
    stream : binary file
        Written sequentially; never seeked.
    compression : {"zstd", "lz4", ""}
        Chunk compression.
    level : int, optional
        Compression level (zstd default 1, lz4 default 0).
    profile, library : str
        The header's profile and library strings.
    on_bytes : callable, optional
        Called with every block of bytes written, in order (the recorder hashes them).
    """

    def __init__(
        self,
        stream: BinaryIO,
        *,
        compression: str = "zstd",
        level: int | None = None,
        profile: str = "labkit",
        library: str = "labkit",
        on_bytes: Callable[[bytes], object] | None = None,
    ) -> None:
        self._stream = stream
        self._compression = compression
        self._compress = compressor(compression, level)
        self._on_bytes = on_bytes
        self._position = 0
        self._data_crc = 0
        self._schemas: list[bytes] = []
        self._channels: list[bytes] = []
        self._channel_seq: list[int] = []  # by channel id (ids are 0, 1, 2, ...)
        self._metadata_index: list[bytes] = []
        self._chunks: list[ChunkInfo] = []
        self._stats = _Stats()
        self._finished = False
        self._reset_chunk()
        self._emit(MAGIC + _record(Op.HEADER, _string(profile) + _string(library)))

    # -- the data section ------------------------------------------------------------------

    def _emit(self, data: bytes) -> None:
        self._stream.write(data)
        self._data_crc = zlib.crc32(data, self._data_crc)
        self._position += len(data)
        if self._on_bytes is not None:
            self._on_bytes(data)

    def _reset_chunk(self) -> None:
        self._buffer = bytearray()
        # By channel id: flat [log_time, offset, log_time, offset, ...] of the open chunk.
        self._index: list[list[int]] = [[] for _ in self._channels]

    def add_schema(self, name: str, encoding: str, data: bytes) -> int:
        """Write a schema record; return its id (from 1)."""
        schema_id = len(self._schemas) + 1
        rec = _record(
            Op.SCHEMA,
            struct.pack("<H", schema_id)
            + _string(name)
            + _string(encoding)
            + struct.pack("<I", len(data))
            + data,
        )
        self._schemas.append(rec)
        self._emit(rec)
        return schema_id

    def add_channel(
        self,
        topic: str,
        schema_id: int,
        message_encoding: str = "json",
        metadata: Mapping[str, str] | None = None,
    ) -> int:
        """Write a channel record; return its id (from 0)."""
        channel_id = len(self._channels)
        rec = _record(
            Op.CHANNEL,
            struct.pack("<HH", channel_id, schema_id)
            + _string(topic)
            + _string(message_encoding)
            + _string_map(metadata or {}),
        )
        self._channels.append(rec)
        self._channel_seq.append(0)
        self._index.append([])
        self._stats.channel_counts[channel_id] = 0
        self._emit(rec)
        return channel_id

    def add_metadata(self, name: str, metadata: Mapping[str, str]) -> None:
        """Write a metadata record (string keys and values) outside any chunk."""
        self.close_chunk()
        rec = _record(Op.METADATA, _string(name) + _string_map(metadata))
        self._metadata_index.append(
            _record(Op.METADATA_INDEX, struct.pack("<QQ", self._position, len(rec)) + _string(name))
        )
        self._emit(rec)

    def add_message(self, channel_id: int, log_time_ns: int, data: bytes) -> None:
        """Append one message to the open chunk (publish time = log time)."""
        self.add_messages([(channel_id, log_time_ns, data)])

    def add_messages(self, messages: Iterable[tuple[int, int, bytes]]) -> None:
        """Append ``(channel_id, log_time_ns, data)`` messages to the open chunk, in order."""
        buffer = self._buffer
        index = self._index
        seq = self._channel_seq
        pack = _MESSAGE_HEAD.pack
        op = Op.MESSAGE
        for channel_id, log_time_ns, data in messages:
            n = seq[channel_id]
            seq[channel_id] = n + 1
            index[channel_id] += (log_time_ns, len(buffer))
            buffer += pack(op, _MESSAGE_FIXED + len(data), channel_id, n, log_time_ns, log_time_ns)
            buffer += data

    @property
    def open_chunk_bytes(self) -> int:
        """Uncompressed bytes in the open chunk."""
        return len(self._buffer)

    def close_chunk(self) -> ChunkInfo | None:
        """Compress and write the open chunk and its message indexes; ``None`` when empty."""
        if not self._buffer:
            return None
        records = bytes(self._buffer)
        index = {cid: entries for cid, entries in enumerate(self._index) if entries}
        self._reset_chunk()
        start_ns = min(min(entries[0::2]) for entries in index.values())
        end_ns = max(max(entries[0::2]) for entries in index.values())
        compressed = self._compress(records)
        chunk = _record(
            Op.CHUNK,
            struct.pack("<QQQI", start_ns, end_ns, len(records), zlib.crc32(records))
            + _string(self._compression)
            + struct.pack("<Q", len(compressed))
            + compressed,
        )
        offset = self._position
        self._emit(chunk)
        index_offsets: dict[int, int] = {}
        index_records = []
        position = self._position
        count = 0
        stats = self._stats
        for channel_id in sorted(index):
            entries = index[channel_id]
            times = entries[0::2]
            if sorted(times) != times:  # timsort is linear on sorted input
                # The specification wants each index sorted by log time.
                pairs = sorted(zip(times, entries[1::2], strict=True))
                entries = [v for pair in pairs for v in pair]
            n = len(entries) // 2
            count += n
            stats.channel_counts[channel_id] += n
            rec = _record(
                Op.MESSAGE_INDEX,
                struct.pack(f"<HI{len(entries)}Q", channel_id, 8 * len(entries), *entries),
            )
            index_offsets[channel_id] = position
            position += len(rec)
            index_records.append(rec)
        self._emit(b"".join(index_records))
        if stats.message_count == 0:
            stats.start_ns, stats.end_ns = start_ns, end_ns
        else:
            stats.start_ns = min(stats.start_ns, start_ns)
            stats.end_ns = max(stats.end_ns, end_ns)
        stats.message_count += count
        info = ChunkInfo(
            start_ns,
            end_ns,
            offset,
            len(chunk),
            index_offsets,
            position - offset - len(chunk),
            len(compressed),
            len(records),
            count,
        )
        self._chunks.append(info)
        return info

    # -- the summary -----------------------------------------------------------------------

    def finish(self) -> None:
        """Close the open chunk, write data end, summary and footer. The stream stays open."""
        if self._finished:
            return
        self._finished = True
        self.close_chunk()
        self._emit(_record(Op.DATA_END, struct.pack("<I", self._data_crc)))
        summary_start = self._position
        groups: list[tuple[int, bytes]] = [
            (Op.SCHEMA, b"".join(self._schemas)),
            (Op.CHANNEL, b"".join(self._channels)),
            (Op.STATISTICS, _record(Op.STATISTICS, self._statistics_body())),
            (Op.METADATA_INDEX, b"".join(self._metadata_index)),
            (Op.CHUNK_INDEX, b"".join(self._chunk_index(c) for c in self._chunks)),
        ]
        summary = bytearray()
        offsets = bytearray()
        for op, body in groups:
            if body:
                offsets += _record(
                    Op.SUMMARY_OFFSET,
                    struct.pack("<BQQ", op, summary_start + len(summary), len(body)),
                )
                summary += body
        summary_offset_start = summary_start + len(summary)
        summary += offsets
        footer_head = _RECORD_HEAD.pack(Op.FOOTER, 20) + struct.pack(
            "<QQ", summary_start, summary_offset_start
        )
        crc = zlib.crc32(bytes(summary) + footer_head)
        tail = bytes(summary) + footer_head + struct.pack("<I", crc) + MAGIC
        self._stream.write(tail)
        self._position += len(tail)
        if self._on_bytes is not None:
            self._on_bytes(tail)

    def _statistics_body(self) -> bytes:
        stats = self._stats
        counts = b"".join(struct.pack("<HQ", c, n) for c, n in sorted(stats.channel_counts.items()))
        return (
            struct.pack(
                "<QHIIIIQQ",
                stats.message_count,
                len(self._schemas),
                len(self._channels),
                0,
                len(self._metadata_index),
                len(self._chunks),
                stats.start_ns,
                stats.end_ns,
            )
            + struct.pack("<I", len(counts))
            + counts
        )

    def _chunk_index(self, c: ChunkInfo) -> bytes:
        offsets = b"".join(struct.pack("<HQ", k, v) for k, v in sorted(c.index_offsets.items()))
        return _record(
            Op.CHUNK_INDEX,
            struct.pack("<QQQQ", c.start_ns, c.end_ns, c.offset, c.length)
            + struct.pack("<I", len(offsets))
            + offsets
            + struct.pack("<Q", c.index_length)
            + _string(self._compression)
            + struct.pack("<QQ", c.compressed_size, c.uncompressed_size),
        )

    @property
    def chunk_count(self) -> int:
        """Chunks closed so far."""
        return len(self._chunks)

    @property
    def message_counts(self) -> dict[int, int]:
        """Messages per channel id in closed chunks."""
        return dict(self._stats.channel_counts)

    @property
    def log_time_span_ns(self) -> tuple[int, int] | None:
        """(first, last) log time over closed chunks, or ``None`` before the first."""
        if self._stats.message_count == 0:
            return None
        return self._stats.start_ns, self._stats.end_ns

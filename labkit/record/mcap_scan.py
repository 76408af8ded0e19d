"""A lenient MCAP scanner: read what is intact in a file, say precisely what is not.

The ``mcap`` package's readers give up on a damaged file: on a killed file ``make_reader`` and
a default ``NonSeekingReader`` return no message at all. This scanner walks the data section
record by record, decompresses and CRC-checks every chunk on its own, and carries on past a
damaged chunk (resynchronising on the next chunk header when a record's length is garbage), so
:mod:`labkit.record.recover` can keep every intact message and the audit can name what is wrong.
It also checks the summary when there is one: data-section and summary CRCs, the statistics,
the chunk indexes and each chunk's message indexes.

Examples
--------
>>> import io
>>> from labkit.record.mcap_writer import McapWriter
>>> buffer = io.BytesIO()
>>> w = McapWriter(buffer)
>>> cid = w.add_channel("/x", w.add_schema("x", "jsonschema", b"{}"))
>>> w.add_message(cid, 5, b"{}"); w.finish()
>>> scan = scan_mcap_bytes(buffer.getvalue())
>>> scan.problems, scan.message_counts(), scan.complete
([], {'/x': 1}, True)
>>> damaged = scan_mcap_bytes(buffer.getvalue()[:-40])
>>> damaged.complete, damaged.message_counts()
(False, {'/x': 1})
"""

from __future__ import annotations

import collections
import operator
import os
import struct
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field

import lz4.frame
import zstandard

from labkit.record.mcap_writer import MAGIC, Op

__all__ = [
    "ChannelInfo",
    "ChunkScan",
    "McapScan",
    "MessageSink",
    "scan_mcap",
    "scan_mcap_bytes",
]

#: Called with each intact chunk's (or unchunked run's) messages: (channel id, log time, data).
MessageSink = Callable[[list[tuple[int, int, bytes]]], object]

_HEAD = struct.Struct("<BQ")
_CHUNK_FIXED = struct.Struct("<QQQI")
_MSG = struct.Struct("<HIQQ")
#: A message record's header and the fields the scan uses (channel, sequence, log time).
_HEAD_MSG = struct.Struct("<BQHIQ")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")
_KNOWN_OPS = frozenset(range(0x01, 0x10))
# The compression strings our writer and others use; a chunk header is found by them.
_COMPRESSION_MARKERS = (b"\x04\x00\x00\x00zstd", b"\x03\x00\x00\x00lz4", b"\x00\x00\x00\x00")
_COMPRESSION_AT = _HEAD.size + _CHUNK_FIXED.size  # offset of the compression string in a chunk


@dataclass(frozen=True)
class ChannelInfo:
    """A channel as declared in the file."""

    id: int
    topic: str
    schema_id: int
    message_encoding: str
    metadata: dict[str, str]


@dataclass
class ChunkScan:
    """One chunk found in the data section."""

    offset: int
    length: int
    start_ns: int
    end_ns: int
    compression: str
    ok: bool
    problem: str | None = None
    counts: dict[int, int] = field(default_factory=dict)
    #: Per channel, how many entries its message index record after the chunk lists.
    index_counts: dict[int, int] = field(default_factory=dict)


@dataclass
class McapScan:
    """What a scan found.

    ``complete`` is true only for a file that ends in a valid summary and footer and whose
    every chunk is intact; ``problems`` lists every structural defect found, in file order.
    """

    size: int
    header: tuple[str, str] | None = None
    schemas: dict[int, tuple[str, str, bytes]] = field(default_factory=dict)
    channels: dict[int, ChannelInfo] = field(default_factory=dict)
    metadata: list[tuple[str, dict[str, str]]] = field(default_factory=list)
    chunks: list[ChunkScan] = field(default_factory=list)
    counts: dict[int, int] = field(default_factory=dict)
    start_ns: int | None = None
    end_ns: int | None = None
    data_end: int | None = None
    summary_ok: bool = False
    statistics_counts: dict[int, int] | None = None
    #: Where readable data stopped when the file is cut short (bytes), else ``None``.
    truncated_at: int | None = None
    skipped_bytes: int = 0
    problems: list[str] = field(default_factory=list)

    @property
    def complete(self) -> bool:
        return self.summary_ok and not self.problems

    @property
    def lost_chunks(self) -> list[ChunkScan]:
        return [c for c in self.chunks if not c.ok]

    def message_counts(self) -> dict[str, int]:
        """Intact messages per topic (declared topics included, with 0)."""
        result = {c.topic: 0 for c in self.channels.values()}
        for channel_id, n in self.counts.items():
            topic = (
                self.channels[channel_id].topic
                if channel_id in self.channels
                else f"<channel {channel_id}>"
            )
            result[topic] = result.get(topic, 0) + n
        return result


def _string(buf: bytes | memoryview, pos: int) -> tuple[str, int]:
    (n,) = _U32.unpack_from(buf, pos)
    pos += 4
    if pos + n > len(buf):
        raise ValueError("string runs past its record")
    return bytes(buf[pos : pos + n]).decode(), pos + n


def _string_map(buf: bytes | memoryview, pos: int) -> tuple[dict[str, str], int]:
    (n,) = _U32.unpack_from(buf, pos)
    pos += 4
    end = pos + n
    result = {}
    while pos < end:
        key, pos = _string(buf, pos)
        value, pos = _string(buf, pos)
        result[key] = value
    return result, end


def _decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == "":
        return data
    if compression == "zstd":
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        out: bytes = lz4.frame.decompress(data)  # lz4 has no type hints
        return out
    raise ValueError(f"unknown compression {compression!r}")


class _Scanner:
    def __init__(
        self, buf: bytes, on_messages: MessageSink | None, keep_data: bool | frozenset[str]
    ) -> None:
        self.keep_data = keep_data
        self.buf = buf
        self.view = memoryview(buf)
        self.sink = on_messages
        self.scan = McapScan(size=len(buf))
        self.loose: list[tuple[int, int, bytes]] = []

    # -- records shared by the data section, chunks and the summary ---------------------------

    def _definition(self, op: int, body: memoryview) -> None:
        scan = self.scan
        if op == Op.SCHEMA:
            (sid,) = struct.unpack_from("<H", body, 0)
            name, pos = _string(body, 2)
            encoding, pos = _string(body, pos)
            (n,) = _U32.unpack_from(body, pos)
            scan.schemas.setdefault(sid, (name, encoding, bytes(body[pos + 4 : pos + 4 + n])))
        elif op == Op.CHANNEL:
            cid, sid = struct.unpack_from("<HH", body, 0)
            topic, pos = _string(body, 4)
            encoding, pos = _string(body, pos)
            meta, pos = _string_map(body, pos)
            scan.channels.setdefault(cid, ChannelInfo(cid, topic, sid, encoding, meta))

    def _count(self, channel_id: int, log_time: int, counts: dict[int, int]) -> None:
        counts[channel_id] = counts.get(channel_id, 0) + 1
        scan = self.scan
        if scan.start_ns is None or log_time < scan.start_ns:
            scan.start_ns = log_time
        if scan.end_ns is None or log_time > scan.end_ns:
            scan.end_ns = log_time

    def _flush_loose(self) -> None:
        if self.loose and self.sink is not None:
            self.sink(self.loose)
        self.loose = []

    # -- the data section --------------------------------------------------------------------

    def run(self) -> McapScan:
        buf, scan = self.buf, self.scan
        if buf[: len(MAGIC)] != MAGIC:
            scan.problems.append("the file does not start with the MCAP magic")
            scan.truncated_at = 0
            return scan
        pos = len(MAGIC)
        size = len(buf)
        while pos < size:
            if pos + _HEAD.size > size:
                self._truncated(pos, "a record header")
                break
            op, length = _HEAD.unpack_from(buf, pos)
            end = pos + _HEAD.size + length
            if op not in _KNOWN_OPS or end > size:
                # A record cut short by the end of the file, or garbage where a record header
                # should be: carry on from the next intact chunk, if there is one.
                resync = self._next_chunk(pos + 1)
                if resync is None:
                    what = f"a record (opcode 0x{op:02x})" if op in _KNOWN_OPS else "garbage"
                    self._truncated(pos, what)
                    if op == Op.CHUNK and pos + _COMPRESSION_AT <= size:
                        # The cut chunk's header still says which time span was lost.
                        start_ns, end_ns, _, _ = _CHUNK_FIXED.unpack_from(buf, pos + _HEAD.size)
                        scan.chunks.append(
                            ChunkScan(
                                pos,
                                size - pos,
                                start_ns,
                                end_ns,
                                "",
                                ok=False,
                                problem=(
                                    f"chunk at offset {pos} is cut short by the end of the file"
                                ),
                            )
                        )
                    break
                scan.problems.append(
                    f"unreadable bytes at offsets {pos}-{resync} (a damaged record header)"
                )
                scan.skipped_bytes += resync - pos
                pos = resync
                continue
            body = self.view[pos + _HEAD.size : end]
            try:
                if op == Op.CHUNK:
                    self._flush_loose()
                    self._chunk(pos, end - pos, body)
                elif op == Op.MESSAGE:
                    cid, _seq, log_time, _pub = _MSG.unpack_from(body, 0)
                    self._count(cid, log_time, scan.counts)
                    self.loose.append((cid, log_time, bytes(body[_MSG.size :])))
                elif op == Op.MESSAGE_INDEX:
                    self._message_index(body)
                elif op == Op.HEADER:
                    profile, p = _string(body, 0)
                    scan.header = (profile, _string(body, p)[0])
                elif op == Op.METADATA:
                    name, p = _string(body, 0)
                    scan.metadata.append((name, _string_map(body, p)[0]))
                elif op == Op.DATA_END:
                    self._flush_loose()
                    scan.data_end = pos
                    (crc,) = _U32.unpack_from(body, 0)
                    if crc and zlib.crc32(self.view[:pos]) != crc:
                        scan.problems.append("the data section's CRC does not match")
                    self._summary(end)
                    return scan
                else:
                    self._definition(op, body)
            except (struct.error, ValueError, UnicodeDecodeError) as error:
                scan.problems.append(
                    f"a malformed record (opcode 0x{op:02x}) at offset {pos}: {error}"
                )
            pos = end
        self._flush_loose()
        if scan.data_end is None and scan.truncated_at is None:
            scan.truncated_at = pos
            scan.problems.append("the file ends without a data-end record, summary or footer")
        return scan

    def _truncated(self, pos: int, what: str) -> None:
        self.scan.truncated_at = pos
        self.scan.skipped_bytes += self.scan.size - pos
        self.scan.problems.append(
            f"the file is cut short: {what} at offset {pos} runs past its end "
            f"({self.scan.size - pos} bytes unreadable)"
        )

    def _next_chunk(self, start: int) -> int | None:
        """Offset of the next plausible intact chunk record at or after ``start``."""
        buf = self.buf
        candidates = []
        for marker in _COMPRESSION_MARKERS[:2]:
            i = buf.find(marker, start + _COMPRESSION_AT)
            while i != -1:
                pos = i - _COMPRESSION_AT
                if buf[pos] == Op.CHUNK:
                    (length,) = _U64.unpack_from(buf, pos + 1)
                    if pos + _HEAD.size + length <= len(buf):
                        candidates.append(pos)
                        break
                i = buf.find(marker, i + 1)
        return min(candidates) if candidates else None

    def _chunk(self, offset: int, length: int, body: memoryview) -> None:
        start_ns, end_ns, usize, ucrc = _CHUNK_FIXED.unpack_from(body, 0)
        compression, pos = _string(body, _CHUNK_FIXED.size)
        (csize,) = _U64.unpack_from(body, pos)
        chunk = ChunkScan(offset, length, start_ns, end_ns, compression, ok=False)
        self.scan.chunks.append(chunk)
        try:
            records = _decompress(compression, bytes(body[pos + 8 : pos + 8 + csize]), usize)
        except Exception as error:  # any codec failure means this chunk is lost
            chunk.problem = f"chunk at offset {offset} does not decompress: {error}"
            self.scan.problems.append(chunk.problem)
            return
        if len(records) != usize or (ucrc and zlib.crc32(records) != ucrc):
            chunk.problem = f"chunk at offset {offset} fails its CRC (its data is damaged)"
            self.scan.problems.append(chunk.problem)
            return
        messages: list[tuple[int, int, bytes]] = []
        append = messages.append
        view = memoryview(records)
        p = 0
        head, head_msg = _HEAD.unpack_from, _HEAD_MSG.unpack_from
        message, fixed = Op.MESSAGE, _HEAD.size + _MSG.size
        if isinstance(self.keep_data, bool):
            keep_all, keep_ids = self.keep_data, frozenset[int]()
        else:
            keep_all = False
            keep_ids = frozenset(
                c.id for c in self.scan.channels.values() if c.topic in self.keep_data
            )
        try:
            while p < usize:
                start = p
                if p + _HEAD_MSG.size <= usize:  # a message's header and fields in one call
                    op, n, cid, _seq, log_time = head_msg(records, p)
                else:
                    op, n = head(records, p)
                p = start + _HEAD.size + n
                if p > usize:
                    raise ValueError("a record runs past the chunk's end")
                if op == message:
                    if n < _MSG.size:
                        raise ValueError("a message record shorter than its fields")
                    append(
                        (
                            cid,
                            log_time,
                            records[start + fixed : p] if keep_all or cid in keep_ids else b"",
                        )
                    )
                else:
                    self._definition(op, view[start + _HEAD.size : p])
        except (struct.error, ValueError, UnicodeDecodeError) as error:
            chunk.problem = f"chunk at offset {offset} holds malformed records: {error}"
            self.scan.problems.append(chunk.problem)
            return
        counts = dict(collections.Counter(map(operator.itemgetter(0), messages)))
        chunk.ok = True
        chunk.counts = counts
        scan = self.scan
        for cid, n in counts.items():
            scan.counts[cid] = scan.counts.get(cid, 0) + n
        if messages:
            times = list(map(operator.itemgetter(1), messages))
            lo, hi = min(times), max(times)
            scan.start_ns = lo if scan.start_ns is None else min(scan.start_ns, lo)
            scan.end_ns = hi if scan.end_ns is None else max(scan.end_ns, hi)
            if lo < start_ns or hi > end_ns:
                scan.problems.append(
                    f"chunk at offset {offset} holds messages outside the "
                    f"time range its header declares"
                )
        if self.sink is not None:
            self.sink(messages)

    def _message_index(self, body: memoryview) -> None:
        (cid,) = struct.unpack_from("<H", body, 0)
        (n,) = _U32.unpack_from(body, 2)
        if self.scan.chunks:
            self.scan.chunks[-1].index_counts[cid] = n // 16

    # -- the summary -------------------------------------------------------------------------

    def _summary(self, pos: int) -> None:
        buf, scan, size = self.buf, self.scan, self.scan.size
        footer = size - len(MAGIC) - (_HEAD.size + 20)
        if footer < pos or buf[size - len(MAGIC) :] != MAGIC:
            scan.problems.append("the file has no valid footer and closing magic")
            return
        op, length = _HEAD.unpack_from(buf, footer)
        summary_start, _offsets_start, crc = struct.unpack_from("<QQI", buf, footer + _HEAD.size)
        if op != Op.FOOTER or length != 20:
            scan.problems.append("the footer record is malformed")
            return
        if summary_start == 0:
            scan.problems.append("the file has no summary section (no indexes)")
            return
        if crc and zlib.crc32(self.view[summary_start : footer + _HEAD.size + 16]) != crc:
            scan.problems.append("the summary section's CRC does not match")
            return
        chunk_indexes: list[tuple[int, int, dict[int, int]]] = []
        p = summary_start
        try:
            while p < footer:
                op, length = _HEAD.unpack_from(buf, p)
                body = self.view[p + _HEAD.size : p + _HEAD.size + length]
                if op == Op.STATISTICS:
                    (n,) = _U32.unpack_from(body, 42)  # after the fixed 42 bytes
                    entries = struct.unpack_from(f"<{n // 10 * 'HQ'}", body, 46) if n else ()
                    scan.statistics_counts = dict(zip(entries[0::2], entries[1::2], strict=True))
                elif op == Op.CHUNK_INDEX:
                    _s, _e, c_off, c_len = struct.unpack_from("<QQQQ", body, 0)
                    chunk_indexes.append((c_off, c_len, {}))
                elif op in (Op.SCHEMA, Op.CHANNEL):
                    self._definition(op, body)
                p += _HEAD.size + length
        except (struct.error, ValueError, UnicodeDecodeError) as error:
            scan.problems.append(f"the summary section is malformed: {error}")
            return
        if scan.statistics_counts is None:
            scan.problems.append("the summary has no statistics record")
        elif {k: v for k, v in scan.statistics_counts.items() if v} != {
            k: v for k, v in scan.counts.items() if v
        }:
            scan.problems.append("the summary's message counts differ from the messages found")
        found = [(c.offset, c.length) for c in scan.chunks]
        if [(o, n) for o, n, _ in chunk_indexes] != found:
            scan.problems.append("the chunk indexes do not match the chunks in the file")
        for chunk in scan.chunks:
            if chunk.ok and {k: v for k, v in chunk.index_counts.items() if v} != chunk.counts:
                scan.problems.append(
                    f"the message indexes of the chunk at offset "
                    f"{chunk.offset} do not match its messages"
                )
        scan.summary_ok = True


def scan_mcap_bytes(
    data: bytes,
    on_messages: MessageSink | None = None,
    *,
    keep_data: bool | frozenset[str] = True,
) -> McapScan:
    """Scan an MCAP file's bytes; ``on_messages`` receives every intact batch of messages.

    With ``keep_data=False`` the sink gets ``b""`` for each message's data (channel and log
    time only); with a set of topics, only those topics' messages keep their data (the audit
    reads the trial events and nothing else).
    """
    return _Scanner(data, on_messages, keep_data).run()


def scan_mcap(
    path: str | os.PathLike[str],
    on_messages: MessageSink | None = None,
    *,
    keep_data: bool | frozenset[str] = True,
) -> McapScan:
    """Scan the MCAP file at ``path`` (read-only); see :func:`scan_mcap_bytes`."""
    with open(path, "rb") as f:
        data = f.read()
    return scan_mcap_bytes(data, on_messages, keep_data=keep_data)

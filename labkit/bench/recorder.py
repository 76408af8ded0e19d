"""Recorder: enqueue cost, sustained msg/s, loop stalls, fsync, SQLite synchronous, zstd vs lz4.

Prints what the recording contract asks to measure (issue 3; quoted in data_schema/README.md):

* the loop thread's cost per ``write`` (p50 / p99 / p99.9 / max, µs) and the sustained rate of
  ~200-byte JSON messages written flat out, end to end (until the file is closed);
* the loop thread's worst ``write_many`` during a paced 1 kHz run (10 messages a tick), while
  the writer thread closes chunks every 0.1 s — and, for contrast, the stall of finishing a
  chunk with the ``mcap`` package's ``Writer`` on the calling thread;
* the cost of ``fsync`` on chunk close, and of SQLite ``synchronous=FULL`` vs ``NORMAL``;
* what a real SIGKILL of a 1 kHz writer loses (its last wall-clock stamp minus the last one
  that survives :func:`~labkit.record.recover.recover`; the recorder's design bound is about
  ``chunk_max_age_s`` = 0.1 s plus a wake-up, and a loaded machine's stalls add to it);
* zstd vs lz4 on a chunk of recorded messages: ratio and MB/s.
"""

from __future__ import annotations

import io
import os
import random
import signal
import struct
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np
import orjson

from labkit import channels as ch
from labkit.channels import BELIEF
from labkit.protocol.model import bundled_protocol
from labkit.record.mcap_writer import McapWriter, Op, compressor
from labkit.record.recorder import TrialRecorder
from labkit.record.recover import recover
from labkit.record.study_folder import create_study, open_study

__all__ = ["main"]

_META = dict(
    study="bench",
    participant="P00",
    session=1,
    condition="ar_haptic",
    task="placing",
    trial=1,
    protocol_sha256="0" * 64,
    seed=0,
)


def _payload(tick: int) -> dict:
    """A ~200-byte message, like one control tick's belief."""
    return {
        "tick": tick,
        "belief": [0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125],
        "updated": True,
        "goal_ids": ["front_top_upright", "back_top_upright", "front_low_side", "back_low_side"],
        "reset": False,
    }


def _tick_messages(tick: int) -> list[tuple[str, dict]]:

    a = [0.1, 0.0, -0.02]
    topics = [
        ch.ROBOT_STATE,
        ch.JOYSTICK,
        ch.BELIEF,
        ch.ASSISTANCE,
        ch.CRITICALITY,
        ch.CONTROL_TICK,
        ch.GUI_STATE,
        ch.AR_SCENE,
        ch.DISTRACTOR_FRAME,
        ch.TRIAL_EVENTS,
    ]
    return [(t, {"tick": tick, "v": a, "b": [0.25] * 4}) for t in topics]


def _pct(values_ns: list[int] | np.ndarray) -> str:
    v = np.asarray(values_ns, dtype=np.float64) / 1000
    return (
        f"p50 {np.percentile(v, 50):6.2f}  p99 {np.percentile(v, 99):6.2f}  "
        f"p99.9 {np.percentile(v, 99.9):7.2f}  max {v.max():8.1f} µs"
    )


def _enqueue_and_throughput(folder: Path, n: int) -> None:

    payload = _payload(1)
    size = len(orjson.dumps(payload))
    for label, fsync in (("fsync off", False), ("fsync on ", True)):
        rec = TrialRecorder(folder / f"flat-{fsync}.mcap", metadata=_META, fsync=fsync)
        costs = np.empty(n, dtype=np.int64)
        clock = time.perf_counter_ns
        start = time.perf_counter()
        for i in range(n):
            a = clock()
            rec.write(BELIEF, i, payload)
            costs[i] = clock() - a
        enqueued = time.perf_counter() - start
        summary = rec.close()
        total = time.perf_counter() - start
        print(f"  write(), {size}-byte JSON, flat out, {label}: {_pct(costs)}")
        print(
            f"    sustained {n / total:,.0f} msg/s end to end ({n / enqueued:,.0f} msg/s "
            f"enqueued); {summary.chunk_count} chunks, {summary.size_bytes / n:.1f} B/msg; "
            f"writer thread {summary.writer_cpu_s / n * 1e6:.2f} µs CPU/msg"
        )
    # The alternative: encode on the loop thread and hand the recorder bytes.
    rec = TrialRecorder(folder / "bytes.mcap", metadata=_META)
    costs = np.empty(n, dtype=np.int64)
    dumps = orjson.dumps
    start = time.perf_counter()
    for i in range(n):
        a = clock()
        rec.write(BELIEF, i, dumps(payload))
        costs[i] = clock() - a
    summary = rec.close()
    total = time.perf_counter() - start
    print(f"  write(orjson.dumps(payload)) — encoding on the loop thread: {_pct(costs)}")
    print(
        f"    sustained {n / total:,.0f} msg/s end to end; writer thread "
        f"{summary.writer_cpu_s / n * 1e6:.2f} µs CPU/msg"
    )


def _paced_loop(folder: Path, seconds: float) -> None:

    ticks = int(seconds * 1000)
    rec = TrialRecorder(folder / "paced.mcap", metadata=_META)
    costs = np.empty(ticks, dtype=np.int64)
    clock = time.perf_counter_ns
    next_ns = time.monotonic_ns()
    for tick in range(ticks):
        messages = _tick_messages(tick)
        a = clock()
        rec.write_many(tick * 1_000_000, messages)
        costs[tick] = clock() - a
        next_ns += 1_000_000
        while time.monotonic_ns() < next_ns:
            time.sleep(0.0002)
    summary = rec.close()
    print(
        f"  write_many() of 10 messages per tick, paced 1 kHz for {seconds:g} s "
        f"({summary.chunk_count} chunks closed by age): {_pct(costs)}"
    )


def _mcap_package_stall(n: int) -> None:
    from mcap.writer import Writer

    buffer = io.BytesIO()
    writer = Writer(buffer)
    writer.start("bench", "bench")
    sid = writer.register_schema("s", "jsonschema", b"{}")
    cid = writer.register_channel("/x", "json", sid)
    data = orjson.dumps(_payload(1))
    costs = np.empty(n, dtype=np.int64)
    clock = time.perf_counter_ns
    start = time.perf_counter()
    for i in range(n):
        a = clock()
        writer.add_message(cid, i, data, i)
        costs[i] = clock() - a
    elapsed = time.perf_counter() - start
    writer.finish()
    print(
        f"  contrast: mcap.Writer.add_message on the calling thread (1 MiB zstd chunks): "
        f"{n / elapsed:,.0f} msg/s; worst call {costs.max() / 1e6:.2f} ms (a chunk finish)"
    )


def _lean_writer(n: int) -> None:

    writer = McapWriter(io.BytesIO())
    cid = writer.add_channel("/x", writer.add_schema("s", "jsonschema", b"{}"))
    payload = _payload(1)
    dumps = orjson.dumps
    start = time.perf_counter()
    batch = []
    for i in range(n):
        batch.append((cid, i, dumps(payload)))
        if len(batch) == 512:
            writer.add_messages(batch)
            batch = []
            if writer.open_chunk_bytes >= 1 << 20:
                writer.close_chunk()
    writer.add_messages(batch)
    writer.finish()
    elapsed = time.perf_counter() - start
    print(
        f"  labkit McapWriter (encode + pack + zstd, one thread): {n / elapsed:,.0f} msg/s "
        f"= {elapsed / n * 1e6:.2f} µs/msg"
    )


def _fsync_cost(folder: Path, chunks: int) -> None:

    data = orjson.dumps(_payload(1))
    for fsync in (False, True):
        with open(folder / f"fsync-{fsync}.mcap", "wb") as f:
            writer = McapWriter(f)
            cid = writer.add_channel("/x", writer.add_schema("s", "jsonschema", b"{}"))
            costs = []
            for c in range(chunks):
                writer.add_messages([(cid, c * 1000 + i, data) for i in range(1000)])
                a = time.perf_counter_ns()
                writer.close_chunk()
                f.flush()
                if fsync:
                    os.fsync(f.fileno())
                costs.append(time.perf_counter_ns() - a)
            writer.finish()
        print(
            f"  chunk close (1000 msgs, ~{len(data) * 1000 // 1024} KiB) on the writer thread, "
            f"fsync {'on ' if fsync else 'off'}: {_pct(costs)}"
        )


def _sqlite_synchronous(folder: Path, commits: int) -> None:

    study = folder / "study"
    create_study(study, bundled_protocol("demo-quick")).close()
    for setting in ("NORMAL", "FULL"):
        with open_study(study, synchronous=setting) as ledger:
            costs = []
            for i in range(commits):
                a = time.perf_counter_ns()
                ledger.add_note(f"note {i}")
                costs.append(time.perf_counter_ns() - a)
        print(f"  SQLite WAL synchronous={setting:<6} one committed ledger change: {_pct(costs)}")


_KILLED_WRITER = textwrap.dedent("""
    import sys, time
    from labkit.record.recorder import TrialRecorder
    meta = dict(study="bench", participant="P00", session=1, condition="gui", task="placing",
                trial=1, protocol_sha256="0" * 64, seed=0)
    rec = TrialRecorder(sys.argv[1], metadata=meta, chunk_max_age_s=0.1)
    next_ns, tick = time.time_ns(), 0
    while True:  # a 1 kHz loop writing a tick's messages, stamped with the wall clock
        rec.write_many(time.time_ns(), [
            ("/control/tick", {"tick": tick, "scheduled_ns": next_ns, "actual_ns": next_ns,
                               "lateness_ns": 0}),
            ("/autonomy/belief", {"tick": tick, "belief": [0.25] * 4, "updated": True}),
            ("/robot/state", {"tick": tick, "state": [0.1, 0.2], "position_m": [0.1, 0.2, 0]}),
        ])
        tick += 1
        next_ns += 1_000_000
        while time.time_ns() < next_ns:
            time.sleep(0.0002)
""")


def _sigkill_loss(folder: Path, kills: int) -> None:

    rng = random.Random(0)
    lost_ms = []
    for k in range(kills):
        path = folder / f"killed-{k}.mcap"
        child = subprocess.Popen([sys.executable, "-c", _KILLED_WRITER, str(path)])
        try:
            deadline = time.monotonic() + 60
            while (
                not path.exists() or path.stat().st_size < 40_000
            ) and time.monotonic() < deadline:
                time.sleep(0.05)
            time.sleep(rng.uniform(0.2, 1.0))  # an arbitrary moment between chunk closes
            killed_ns = time.time_ns()
            os.kill(child.pid, signal.SIGKILL)
        finally:
            child.wait(timeout=60)
        report = recover(path)
        last_ns = report.last_log_time_ns
        lost_ms.append(float("inf") if last_ns is None else (killed_ns - last_ns) / 1e6)
    print(
        f"  SIGKILL of a 1 kHz writer (chunk_max_age_s 0.1), {kills} kills: lost "
        f"min {min(lost_ms):.0f}, median {float(np.median(lost_ms)):.0f}, "
        f"max {max(lost_ms):.0f} ms of messages"
    )


def _compression(n: int) -> None:

    records = bytearray()
    tick = 0
    while len(records) < n:  # message records as a chunk holds them: header + JSON
        for channel_id, (_, payload) in enumerate(_tick_messages(tick)):
            data = orjson.dumps(payload)
            t = 1_609_459_200_000_000_000 + tick * 1_000_000
            records += struct.pack("<BQHIQQ", Op.MESSAGE, 22 + len(data), channel_id, tick, t, t)
            records += data
        tick += 1
    raw = bytes(records)
    for name, level in (("zstd", 1), ("zstd", 3), ("lz4", 0)):
        compress = compressor(name, level)
        compress(raw)  # warm up (the first call allocates the codec's tables)
        repeats = 5
        start = time.perf_counter()
        for _ in range(repeats):
            out = compress(raw)
        elapsed = (time.perf_counter() - start) / repeats
        print(
            f"  {name} level {level}: ratio {len(raw) / len(out):5.2f}, "
            f"{len(raw) / elapsed / 1e6:7.0f} MB/s compressing a {len(raw) >> 10} KiB chunk"
        )


def main(quick: bool) -> None:
    """Print the recorder's measurements (``quick``: small sizes, for the smoke test)."""
    n = 20_000 if quick else 1_000_000
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        print("recorder benchmark" + (" (quick)" if quick else ""))
        print("loop thread:")
        _enqueue_and_throughput(folder, n)
        _paced_loop(folder, 0.3 if quick else 5.0)
        _mcap_package_stall(n // 2)
        _lean_writer(n)
        print("durability:")
        _fsync_cost(folder, 5 if quick else 50)
        _sqlite_synchronous(folder, 20 if quick else 300)
        _sigkill_loss(folder, 2 if quick else 12)
        print("compression:")
        _compression(1 << 18 if quick else 1 << 20)

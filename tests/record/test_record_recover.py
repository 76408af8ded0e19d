"""recover and the lenient scanner on every kind of damage: cuts, flipped bytes, garbage."""

from __future__ import annotations

import functools
import tempfile
import uuid
from pathlib import Path

import orjson
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader

from labkit.channels import BELIEF, TRIAL_EVENTS
from labkit.errors import RecordError
from labkit.record.mcap_scan import scan_mcap, scan_mcap_bytes
from labkit.record.recorder import TrialRecorder
from labkit.record.recover import recover

META = dict(
    study="s",
    participant="P01",
    session=1,
    condition="gui",
    task="placing",
    trial=1,
    protocol_sha256="0" * 64,
    seed=7,
)


@functools.cache
def _original() -> bytes:
    """A complete trial file of 3000 messages in many small chunks."""
    path = Path(tempfile.mkdtemp()) / "t.mcap"
    with TrialRecorder(
        path, metadata=META, chunk_max_bytes=2048, topics=[BELIEF, TRIAL_EVENTS]
    ) as rec:
        for i in range(3000):
            rec.write(BELIEF, i * 1000, {"tick": i, "belief": [0.5, 0.5], "updated": True})
            if i % 512 == 511:  # let the writer thread take each slice as it comes
                rec.write(TRIAL_EVENTS, i * 1000, {"event": "note", "detail": str(i)})
    return path.read_bytes()


def _messages(path: Path) -> list[tuple[int, dict]]:
    with open(path, "rb") as f:
        return [
            (m.log_time, orjson.loads(m.data))
            for _, _, m in make_reader(f, validate_crcs=True).iter_messages()
            if orjson.loads(m.data).get("tick") is not None
        ]


def test_an_intact_file_is_complete_and_copied_faithfully(tmp_path: Path) -> None:
    original = _original()
    path = tmp_path / "t.mcap"
    path.write_bytes(original)
    report = recover(path)
    assert report.complete_before and report.problems == [] and report.message_count == 3005
    assert _messages(report.output) == _messages(path)


@settings(
    max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(cut=st.floats(0.02, 0.999))
def test_a_cut_keeps_exactly_the_chunks_before_it(tmp_path: Path, cut: float) -> None:
    original = _original()
    whole = scan_mcap_bytes(original)
    at = int(len(original) * cut)
    damaged = scan_mcap_bytes(original[:at])
    assert not damaged.complete
    expected = sum(sum(c.counts.values()) for c in whole.chunks if c.offset + c.length <= at)
    assert sum(damaged.counts.values()) == expected
    path = tmp_path / f"cut-{uuid.uuid4().hex}.mcap"
    path.write_bytes(original[:at])
    out = path.with_suffix(".out.mcap")
    report = recover(path, out)
    assert report.message_count == expected
    assert scan_mcap(out).complete
    assert path.read_bytes() == original[:at]  # never modified


@settings(
    max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(where=st.floats(0.05, 0.95), garbage=st.binary(min_size=1, max_size=64))
@pytest.mark.slow
def test_damage_in_the_middle_loses_one_chunk_at_most_and_never_keeps_a_bad_message(
    tmp_path: Path, where: float, garbage: bytes
) -> None:
    original = _original()
    at = int(len(original) * where)
    data = bytearray(original)
    data[at : at + len(garbage)] = bytes(b ^ 0xA5 for b in garbage)
    path = tmp_path / f"d-{uuid.uuid4().hex}.mcap"
    path.write_bytes(bytes(data))
    report = recover(path)
    kept = _messages(report.output)
    truth = {log_time: payload for log_time, payload in _messages_of(original)}
    assert all(truth[t] == p for t, p in kept)  # every kept message is an original one
    lost = 3000 - len(kept)
    whole = scan_mcap_bytes(original)
    biggest = max(sum(c.counts.values()) for c in whole.chunks)
    # A flip inside a chunk costs that chunk (two when it straddles a boundary); one in the
    # summary costs nothing. Damage before the first chunk may cost the definitions.
    if at > whole.chunks[0].offset:
        assert lost <= 2 * biggest, report.problems


def _messages_of(data: bytes) -> list[tuple[int, dict]]:
    found: list[tuple[int, dict]] = []
    scan_mcap_bytes(
        data, on_messages=lambda batch: found.extend((t, orjson.loads(d)) for _, t, d in batch)
    )
    return [(t, p) for t, p in found if p.get("tick") is not None]


def test_not_an_mcap_file(tmp_path: Path) -> None:
    path = tmp_path / "x.mcap"
    path.write_bytes(b"hello world, not mcap at all")
    with pytest.raises(RecordError, match="not an MCAP file"):
        recover(path)
    with pytest.raises(RecordError, match="does not exist"):
        recover(tmp_path / "missing.mcap")

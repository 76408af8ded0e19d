"""Golden digests: a seeded simulated study must reproduce its recordings and ledger exactly.

The quick demo (``labkit demo --quick --participants 4 --seed 3``, virtual clock) is run once
(the ``quick_demo`` fixture) and compared against ``tests/goldens/``:

* the sha256 of one trial's MCAP bytes (P01's first trial: GUI, Sorting, ~2.9 s of virtual
  time) as records: every schema, channel, metadata record and message (topic, sequence, log
  and publish time, payload bytes) in file order. Left out: the metadata's ``session`` and
  ``trial``, ledger row ids, which depend on which of the demo's worker processes inserts its
  rows first (as do the file names, which contain them). The file's raw bytes are not
  reproducible: the recorder closes a chunk after ``chunk_max_age_s`` of *wall* time (the
  crash-loss bound), so chunk boundaries, and with them the compressed bytes, depend on the
  machine's load;
* the ledger's ``trial`` and ``trial_metric`` tables, canonicalised: one tab-separated line per
  row, sorted, floats to 12 significant digits, each trial's file as its record digest, and
  without the columns that legitimately differ between two runs (row ids, wall-clock times, the
  study folder's paths, the file's raw-byte sha256).

A refactoring must leave all three unchanged. A deliberate change of behaviour regenerates them
(``python tests/test_goldens.py <study folder>``) in its own commit, and the diff of the
``.tsv`` files shows what moved. Make the folder as the fixture does, named ``demo`` (every
trial file records its study's folder name): ``env -i COLUMNS=160 PATH=<venv>/bin:/usr/bin:/bin
HOME=<dir> python -m labkit demo --quick --participants 4 --seed 3 --out <dir>/demo``.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader

GOLDENS = Path(__file__).resolve().parent / "goldens"
#: The trial whose MCAP records are compared on their own (participant, position); every
#: trial's record digest is in the trial table as well.
GOLDEN_TRIAL = ("P01", 0)
#: Metadata keys that are ledger row ids (they vary with the worker processes' timing).
ROW_ID_KEYS = frozenset({"session", "trial"})
#: Metadata records that describe the machine, not the trial (the CPU, the BLAS kernel...):
#: left out of the digest, which must be the same on every machine.
MACHINE_RECORDS = frozenset({"labkit.numeric_environment"})

_TRIALS_SQL = """
SELECT p.code, t.position, t.attempt, t.condition, t.task, t.practice, t.state,
       t.abort_reason, t.mcap_path, t.message_counts, t.first_log_time_ns, t.last_log_time_ns,
       t.nominal_rate_hz
FROM trial t JOIN session s ON s.id = t.session_id JOIN participant p ON p.id = s.participant_id
"""
_METRICS_SQL = """
SELECT p.code, t.position, t.attempt, m.measure, m.value
FROM trial_metric m JOIN trial t ON t.id = m.trial_id JOIN session s ON s.id = t.session_id
JOIN participant p ON p.id = s.participant_id
"""


def mcap_records_sha256(path: Path) -> str:
    """sha256 over an MCAP file's schemas, channels, metadata and messages, in file order."""
    h = hashlib.sha256()
    with path.open("rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None, f"{path} has no summary section"
        for sid in sorted(summary.schemas):
            sch = summary.schemas[sid]
            h.update(f"schema {sid} {sch.name} {sch.encoding}\n".encode() + sch.data)
        for cid in sorted(summary.channels):
            ch = summary.channels[cid]
            h.update(
                f"channel {cid} {ch.topic} {ch.schema_id} {ch.message_encoding} "
                f"{sorted(ch.metadata.items())}\n".encode()
            )
        for meta in reader.iter_metadata():
            if meta.name in MACHINE_RECORDS:
                continue
            kept = sorted((k, v) for k, v in meta.metadata.items() if k not in ROW_ID_KEYS)
            h.update(f"metadata {meta.name} {kept}\n".encode())
        for _, channel, msg in reader.iter_messages(log_time_order=False):
            h.update(
                f"message {channel.topic} {msg.sequence} {msg.log_time} "
                f"{msg.publish_time} {len(msg.data)}\n".encode()
                + msg.data
            )
    return h.hexdigest()


def _cell(value: object) -> str:
    if value is None:
        return "NULL"
    if isinstance(value, float):
        return f"{value:.12g}"
    return str(value)


def canonical_table(db: Path, sql: str, mcap_column: int | None = None) -> str:
    """The rows of ``sql`` on ``db`` as sorted, tab-separated lines with stable formatting.

    ``mcap_column`` is the index of a column holding an MCAP path relative to the study
    folder; it is replaced by the file's :func:`mcap_records_sha256`.
    """
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:
        rows = [list(r) for r in con.execute(sql).fetchall()]
    if mcap_column is not None:
        for r in rows:
            if r[mcap_column] is not None:
                r[mcap_column] = mcap_records_sha256(db.parent / r[mcap_column])
    return "".join(line + "\n" for line in sorted("\t".join(map(_cell, r)) for r in rows))


def golden_mcap(folder: Path) -> Path:
    """The MCAP file of :data:`GOLDEN_TRIAL` in a study folder."""
    with sqlite3.connect(f"file:{folder / 'study.db'}?mode=ro", uri=True) as con:
        [(path,)] = con.execute(
            "SELECT t.mcap_path FROM trial t JOIN session s ON s.id = t.session_id "
            "JOIN participant p ON p.id = s.participant_id "
            "WHERE p.code = ? AND t.position = ? AND t.attempt = 1",
            GOLDEN_TRIAL,
        ).fetchall()
    return folder / path


def digests(folder: Path) -> dict[str, str]:
    """The golden digests of a quick-demo study folder, and the canonical tables behind them."""
    db = folder / "study.db"
    trials = canonical_table(db, _TRIALS_SQL, mcap_column=8)
    metrics = canonical_table(db, _METRICS_SQL)
    return {
        "mcap_sha256": mcap_records_sha256(golden_mcap(folder)),
        "trials_sha256": hashlib.sha256(trials.encode()).hexdigest(),
        "metrics_sha256": hashlib.sha256(metrics.encode()).hexdigest(),
        "trials": trials,
        "metrics": metrics,
    }


def _diff(name: str, found: str) -> str:
    expected = (GOLDENS / f"quick_demo_{name}.tsv").read_text()
    return "".join(
        difflib.unified_diff(
            expected.splitlines(True),
            found.splitlines(True),
            f"golden {name}",
            f"this run's {name}",
            n=0,
        )
    )


@pytest.mark.slow
def test_seeded_quick_demo_reproduces_the_golden_digests(quick_demo) -> None:
    assert quick_demo.proc.returncode == 0, quick_demo.proc.stdout + quick_demo.proc.stderr
    golden = json.loads((GOLDENS / "quick_demo.json").read_text())
    found = digests(quick_demo.folder)
    assert found["trials_sha256"] == golden["trials_sha256"], _diff("trials", found["trials"])
    assert found["metrics_sha256"] == golden["metrics_sha256"], _diff("metrics", found["metrics"])
    assert found["mcap_sha256"] == golden["mcap_sha256"]


def test_canonical_tables_ignore_row_order_and_float_noise(tmp_path) -> None:
    db = tmp_path / "t.db"
    with sqlite3.connect(db) as con:
        con.execute("CREATE TABLE m (code TEXT, value REAL)")
        con.executemany("INSERT INTO m VALUES (?, ?)", [("b", 0.1 + 0.2), ("a", None)])
    text = canonical_table(db, "SELECT code, value FROM m")
    assert text == "a\tNULL\nb\t0.3\n"
    with sqlite3.connect(db) as con:
        con.execute("UPDATE m SET value = 0.31 WHERE code = 'b'")
    assert canonical_table(db, "SELECT code, value FROM m") != text  # a real change shows


#: A second numeric environment on the same machine, as another CPU would give one: OpenBLAS
#: on its oldest x86-64 kernel (SSE3) instead of the one it picks for this CPU, numpy without
#: its AVX2/AVX-512 loops, numba compiling for a generic x86-64 instead of this CPU. If any
#: number a trial records went through BLAS or a CPU-dispatched numpy loop, or through code
#: numba compiles differently per CPU, the two runs' recordings differ.
OTHER_CPU_ENV = {
    "OPENBLAS_CORETYPE": "Prescott",
    "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4",
    "NUMBA_CPU_NAME": "generic",
}


#: The participants of the second environment's demo: the first two of the shared quick demo,
#: whose sessions are the same (each participant's session seed derives from the demo's seed
#: and the participant's code, and enrolment gives the first two the same condition orders).
OTHER_CPU_CODES = ("P01", "P02")


def trial_digests(folder: Path, codes: tuple[str, ...] | None = None) -> dict[str, str]:
    """Each trial's record digest in a demo's study folder (of ``codes``, default all), by
    participant and position."""
    with sqlite3.connect(f"file:{folder / 'study.db'}?mode=ro", uri=True) as con:
        rows = con.execute(
            "SELECT p.code, t.position, t.attempt, t.mcap_path FROM trial t "
            "JOIN session s ON s.id = t.session_id "
            "JOIN participant p ON p.id = s.participant_id"
        ).fetchall()
    return {
        f"{code} trial {position}.{attempt}": mcap_records_sha256(folder / path)
        for code, position, attempt, path in rows
        if codes is None or code in codes
    }


#: The demo's sessions, as ``labkit demo --quick --participants N --seed 3`` runs them
#: (:func:`labkit.study.demo.run_demo`, the simulated participants of the protocol's spreads),
#: in one worker process (numba compiles its kernels once for the other CPU, not once per
#: worker) and without the analysis and report, which record nothing in a trial's file.
_DEMO_SESSIONS = """
import sys
from pathlib import Path
from labkit.sim import SimulatedParticipant
from labkit.study.demo import run_demo
run_demo(Path(sys.argv[1]), simulated=SimulatedParticipant.from_protocol,
         participants=int(sys.argv[2]), seed=3, quick=True, workers=1)
"""


def _quick_demo_digests(home: Path, extra_env: dict[str, str]) -> dict[str, str]:
    """Run a two-participant seeded quick demo's sessions; each trial's record digest."""
    out = home / "demo"
    env = {
        "COLUMNS": "160",
        "PATH": "/usr/bin:/bin",
        "HOME": str(home),
        "NUMBA_CACHE_DIR": str(home / "numba-cache"),
        **extra_env,
    }
    proc = subprocess.run(
        [sys.executable, "-c", _DEMO_SESSIONS, str(out), str(len(OTHER_CPU_CODES))],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
        env=env,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    digests = trial_digests(out)
    assert digests, "the demo recorded no trial"
    return digests


@pytest.mark.slow
def test_another_blas_kernel_and_simd_level_record_the_same_bytes(quick_demo, tmp_path) -> None:
    """The seeded trials are bit-identical under two numeric environments of one machine.

    This machine's own environment is the shared quick demo's (``--seed 3``, the same seed):
    its first two participants' trials, against a two-participant demo run under
    :data:`OTHER_CPU_ENV`.
    """
    assert quick_demo.proc.returncode == 0, quick_demo.proc.stdout + quick_demo.proc.stderr
    this_cpu = trial_digests(quick_demo.folder, OTHER_CPU_CODES)
    other_cpu = _quick_demo_digests(tmp_path / "other", OTHER_CPU_ENV)
    assert sorted(this_cpu) == sorted(other_cpu), "the two demos recorded different trials"
    differing = sorted(k for k in this_cpu if this_cpu[k] != other_cpu[k])
    assert not differing, (
        f"trials {differing} of {len(this_cpu)} recorded other bytes under {OTHER_CPU_ENV}: "
        "some recorded number depends on the BLAS kernel, numpy's SIMD level or numba's "
        "target CPU (see docs/numerics.md)"
    )


if __name__ == "__main__":  # regenerate: python tests/test_goldens.py <quick-demo study folder>
    found = digests(Path(sys.argv[1]))
    for name in ("trials", "metrics"):
        (GOLDENS / f"quick_demo_{name}.tsv").write_text(found.pop(name))
    (GOLDENS / "quick_demo.json").write_text(
        json.dumps(dict(found, trial=list(GOLDEN_TRIAL)), indent=2, sort_keys=True) + "\n"
    )

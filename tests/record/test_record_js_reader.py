"""An independent reader: the TypeScript @mcap/core reads labkit's trial files identically."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import orjson
import pytest
from mcap.reader import make_reader

from labkit import channels as ch
from labkit.record.recorder import METADATA_NAME, NUMERIC_ENVIRONMENT_NAME, TrialRecorder

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "tests" / "js" / "read_mcap.js"


def _run_node(script: Path, *args: str):
    # The root conftest's helper, loaded by path: "conftest" alone names the nearest one.
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.run_node(script, *args)


@pytest.mark.external
@pytest.mark.parametrize("compression", ["zstd", "lz4"])
def test_mcap_core_reads_what_labkit_wrote(
    node_modules: Path, tmp_path: Path, trial_metadata: dict, compression: str
) -> None:
    path = tmp_path / "trial.mcap"
    with TrialRecorder(
        path, metadata=trial_metadata, compression=compression, chunk_max_bytes=8192
    ) as rec:
        for tick in range(2000):
            t = 1_609_459_200_000_000_000 + tick * 1_000_000
            rec.write_many(
                t,
                [
                    (ch.BELIEF, {"tick": tick, "belief": [0.5, 0.5], "updated": tick % 2 == 0}),
                    (
                        ch.CRITICALITY,
                        {"tick": tick, "C": tick * 1e-5, "sigma": 1e-3, "critical": tick > 100},
                    ),
                ],
            )
            if tick % 250 == 0:
                rec.write(
                    ch.PROMPT,
                    t,
                    {
                        "tick": tick,
                        "prompt_id": "up_down",
                        "info_gain_bits": [0.4, 0.1],
                        "delivered": False,
                        "pattern": None,
                    },
                )
    result = _run_node(SCRIPT, str(path))
    assert result.returncode == 0, result.stderr
    seen = json.loads(result.stdout)

    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        ours = [
            [c.topic, str(m.log_time), m.data.decode()]
            for _, c, m in reader.iter_messages(log_time_order=False)
        ]
    assert len(ours) == 2000 * 2 + 8
    # Same messages, same order within each topic, byte-identical JSON.
    for topic in (ch.BELIEF, ch.CRITICALITY, ch.PROMPT):
        assert [m for m in seen["messages"] if m[0] == topic] == [m for m in ours if m[0] == topic]
    assert sorted(seen["messages"]) == sorted(ours)
    assert (
        seen["counts"]
        == seen["streamCounts"]
        == {ch.BELIEF: 2000, ch.CRITICALITY: 2000, ch.PROMPT: 8}
    )
    assert seen["streamDone"] is True
    assert seen["messageCount"] == str(len(ours)) and seen["chunkCount"] > 1
    assert seen["profile"] == "labkit"
    assert [ch.CHANNELS[ch.BELIEF].schema_name, "jsonschema"] in seen["schemas"]
    meta, machine = seen["metadata"]
    assert meta["name"] == METADATA_NAME and meta["metadata"]["participant"] == "P01"
    assert machine["name"] == NUMERIC_ENVIRONMENT_NAME and machine["metadata"]["blas"]
    assert orjson.loads(seen["messages"][0][2])["tick"] == 0

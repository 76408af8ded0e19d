"""The simulated participants a fit has run, kept on disk so that an interrupted fit resumes.

``labkit fit-model --out params.yaml`` keeps every simulated participant's record in
``params.fit/participants.jsonl`` (:class:`~labkit.design.results.JsonLines`: each record on
disk as it finishes, a line torn by a crash dropped). A record is found again by its key, the
sha256 of what determines it: the labkit version and its code
(:func:`~labkit.source_fingerprint.source_sha256`: a record simulated before an edit of labkit
is simulated again, never mixed in), the protocol's text, the participant's parameter
spreads, the seed, the replicate and the index. The optimiser is seeded and a
simulated study depends only on its parameters (common random numbers), so the same command
again asks for the same participants, in the same order, and finds the ones done on disk:
it redoes only the work that was running when it stopped.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import astuple
from pathlib import Path
from typing import Any

import labkit
from labkit.design.results import JsonLines
from labkit.design.task import ParticipantTask
from labkit.sim.params_file import FittedParticipants
from labkit.source_fingerprint import source_sha256

__all__ = ["FitCache", "cache_folder"]


def cache_folder(out: Path) -> Path:
    """Where a fit writing ``out`` keeps its simulated participants (``params.fit/``)."""
    return out.with_name(out.stem + ".fit")


class FitCache:
    """The records of a fit's simulated participants by key (none kept: ``folder=None``)."""

    def __init__(self, folder: Path | None) -> None:
        self.folder = folder
        self.log: JsonLines | None = None
        self.records: dict[str, dict[str, Any]] = {}
        if folder is not None:
            self.log = JsonLines(folder / "participants.jsonl")
            self.records = {r["key"]: r for r in self.log if "key" in r}

    @staticmethod
    def key(task: ParticipantTask) -> str:
        """The sha256 of what determines the task's record (see the module docstring)."""
        simulated = task.simulated
        spread = (
            {name: astuple(p) for name, p in sorted(simulated.spread.items())}
            if isinstance(simulated, FittedParticipants)
            else repr(simulated)
        )
        payload = {
            "labkit": labkit.__version__,
            "labkit_source": source_sha256(),
            "protocol": hashlib.sha256(task.protocol_text.encode("utf-8")).hexdigest(),
            "spread": spread,
            "seed": task.seed,
            "replicate": task.replicate,
            "index": task.index,
        }
        text = json.dumps(payload, sort_keys=True)  # floats as repr: exact
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def get(self, task: ParticipantTask) -> dict[str, Any] | None:
        """The task's record when it was run before, else ``None``."""
        return self.records.get(self.key(task))

    def put(self, task: ParticipantTask, record: dict[str, Any]) -> None:
        """Keep a finished task's record (on disk at once, when there is a folder)."""
        key = self.key(task)
        kept = {**record, "key": key}
        self.records[key] = kept
        if self.log is not None:
            if self.folder is not None:
                self.folder.mkdir(parents=True, exist_ok=True)
            self.log.append(kept)

    def mean_cpu_s(self) -> float | None:
        """Mean CPU seconds of a kept participant (``None`` before any)."""
        cpu = [float(r["cpu_s"]) for r in self.records.values() if "cpu_s" in r]
        return sum(cpu) / len(cpu) if cpu else None

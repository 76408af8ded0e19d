"""The null recorder's shortcut: a simulated trial that records nothing runs the same ticks.

A power analysis records into a :class:`~labkit.design.recorders.CountingRecorder` without a
file, which tells the trial loop it keeps no per-tick messages: the loop then builds none of
the six per-tick payloads and only counts the critical ticks. These tests run seeded sessions of
the real trial loop both ways — the null recorder, and the same recorder handing every message
on to an in-memory recorder — and check them equal tick by tick: the same inference inputs and
outputs at every tick, the same results, and the same critical-tick count as the recorded
``/autonomy/criticality`` messages give.
"""

from __future__ import annotations

from collections import Counter
from typing import Any

import pytest

from labkit.autonomy import SharedAutonomy
from labkit.channels import CRITICALITY
from labkit.design.recorders import CountingRecorder
from labkit.design.task import participant_code, task_seed
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import SimulatedParticipant
from labkit.study.counterbalance import condition_order
from labkit.study.simulated_session import run_simulated_session
from labkit.study.trial_controller import TrialController


class _Messages:
    """Keeps every message a trial writes (the recorder a kept participant's file would get)."""

    def __init__(self) -> None:
        self.topics: Counter[str] = Counter()
        self.critical = 0

    def write(self, topic: str, log_time_ns: int, payload: Any) -> None:
        self.topics[topic] += 1

    def write_many(self, log_time_ns: int, messages: Any) -> None:
        for topic, payload in messages:
            self.write(topic, log_time_ns, payload)
            if topic == CRITICALITY and payload["critical"]:
                self.critical += 1

    def close(self) -> None:
        return None


def _run(index: int, seed: int, keep: bool, monkeypatch: pytest.MonkeyPatch) -> dict[str, Any]:
    """One seeded demo-quick session; every tick's inference inputs and outputs, and counts."""
    ticks: list[tuple[Any, ...]] = []

    class Traced(SharedAutonomy):
        def step(self, t: float, s: Any, a_h: Any) -> Any:
            tick = super().step(t, s, a_h)
            ticks.append(
                (
                    t,
                    s.tobytes(),
                    a_h.tobytes(),
                    self.goals.tobytes(),
                    tick.belief.tobytes(),
                    tick.a.tobytes(),
                    tick.criticality,
                    tick.critical,
                    tick.prompt,
                    tick.updated,
                )
            )
            return tick

    monkeypatch.setattr(TrialController, "autonomy_factory", Traced)
    protocol = load_protocol(bundled_protocol("demo-quick"))
    scheme = protocol.counterbalancing
    order = condition_order(
        list(scheme.conditions or protocol.condition_ids),
        index,
        scheme.scheme,
        seed=scheme.seed or 0,
    )
    counters: list[CountingRecorder] = []
    inners: list[_Messages] = []

    def recorder_for(position: int, planned: Any) -> CountingRecorder:
        inner = _Messages() if keep else None
        if inner is not None:
            inners.append(inner)
        counters.append(CountingRecorder(inner))
        return counters[-1]

    session = run_simulated_session(
        protocol,
        order,
        SimulatedParticipant.from_protocol,
        enrolment_index=index,
        seed=task_seed(seed, 0, index),
        code=participant_code(index),
        recorder_for=recorder_for,
    )
    return {
        "ticks": ticks,
        "results": [t.result for t in session.trials],
        "answers": session.answers,
        "critical": [c.critical_ticks for c in counters],
        "inners": inners,
    }


@pytest.mark.slow
@pytest.mark.parametrize(("index", "seed"), [(0, 3), (1, 11)])
def test_the_null_recorder_runs_the_recorded_loop_tick_by_tick(
    index: int, seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    null = _run(index, seed, keep=False, monkeypatch=monkeypatch)
    kept = _run(index, seed, keep=True, monkeypatch=monkeypatch)
    assert len(null["ticks"]) > 1000  # whole trials ran, not a stub
    assert len(null["ticks"]) == len(kept["ticks"])
    for i, (a, b) in enumerate(zip(null["ticks"], kept["ticks"], strict=True)):
        assert a == b, f"tick {i} differs between the null and the recording loop"
    assert null["results"] == kept["results"]
    assert null["answers"] == kept["answers"]
    # The count the null recorder keeps is the one the recorded criticality messages give,
    # and some ticks were critical (else the comparison would say nothing).
    assert null["critical"] == [m.critical for m in kept["inners"]] == kept["critical"]
    assert sum(null["critical"]) > 0
    # The recording run did get every tick's six messages.
    for messages, result in zip(kept["inners"], kept["results"], strict=True):
        assert messages.topics[CRITICALITY] == result.ticks


def test_a_counting_recorder_with_a_file_wants_the_tick_messages() -> None:
    assert CountingRecorder().tick_messages is False
    assert CountingRecorder(_Messages()).tick_messages is True
    rec = CountingRecorder()
    rec.count_critical()
    rec.count_critical()
    assert rec.critical_ticks == 2

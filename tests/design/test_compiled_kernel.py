"""The compiled inference kernel of design runs against the numpy reference, tick by tick.

Design runs (``labkit simulate``, ``labkit fit-model``) put
:class:`~labkit.autonomy.compiled.CompiledSharedAutonomy` in the trial loop; recorded sessions
use :class:`~labkit.autonomy.SharedAutonomy`. Seeded simulated sessions run through the real
trial loop with each, and every tick must agree: the same times, inputs, critical flags,
prompts and updates exactly, the belief, command and criticality to within rounding (the
kernel sums in another order than BLAS, see its module), and the same trials, measures and
answers. The protocols cover every task kind: static goals (demo-quick's Sorting and Placing,
6-D with orientation), moving goals (mullen2021's Avoiding) and the forgetting reset; the
mullen2021 run has its time limits cut to 8 s to stay short.
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any

import numpy as np
import pytest

import labkit.autonomy.compiled
from labkit.autonomy import SharedAutonomy
from labkit.autonomy.compiled import CompiledSharedAutonomy
from labkit.design.recorders import CountingRecorder
from labkit.design.task import ParticipantTask, participant_code, run_participant_task, task_seed
from labkit.sim import SimulatedParticipant
from labkit.spec.protocol import Protocol, bundled_protocol, load_protocol, parse_protocol
from labkit.study.counterbalance import condition_order
from labkit.study.quiet_ticks import QuietTicks
from labkit.study.simulated_session import run_simulated_session

pytestmark = pytest.mark.slow  # whole simulated sessions, each run twice

#: Rounding allowed between the kernel and the reference (seen: under 1e-15).
ATOL = 1e-12


@pytest.fixture
def kernel_calls(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """Counts the compiled kernel's calls (so a test knows the kernel did run)."""
    calls = [0]
    kernel = labkit.autonomy.compiled._tick

    def counted(*args: Any) -> Any:
        calls[0] += 1
        return kernel(*args)

    monkeypatch.setattr(labkit.autonomy.compiled, "_tick", counted)
    return calls


def _short_mullen2021() -> Protocol:
    text = bundled_protocol("mullen2021").read_text()
    short, count = re.subn(r"time_limit_s: \d+", "time_limit_s: 8", text)
    assert count >= 4
    return parse_protocol(short, "<mullen2021, 8 s trials>")


def _run(protocol: Protocol, index: int, seed: int, base: type[SharedAutonomy]) -> dict[str, Any]:
    """One seeded session with ``base`` as the inference; every tick's inputs and outputs."""
    ticks: list[tuple[Any, ...]] = []

    class Traced(base):  # type: ignore[valid-type, misc]
        def step(self, t: float, s: Any, a_h: Any) -> Any:
            tick = super().step(t, s, a_h)
            ticks.append((t, s.copy(), a_h.copy(), self.goals.copy(), tick.belief.copy(),
                          tick.a.copy(), tick.criticality, tick.critical, tick.prompt,
                          tick.updated, self._log_belief.copy()))
            return tick

    scheme = protocol.counterbalancing
    order = condition_order(list(scheme.conditions or protocol.condition_ids), index,
                            scheme.scheme, seed=scheme.seed or 0)
    session = run_simulated_session(
        protocol, order, SimulatedParticipant.from_protocol, enrolment_index=index,
        seed=task_seed(seed, 0, index), code=participant_code(index),
        recorder_for=lambda position, planned: CountingRecorder(), autonomy=Traced)
    return {"ticks": ticks, "results": [t.result for t in session.trials],
            "answers": session.answers}


def _assert_same_ticks(reference: dict[str, Any], compiled: dict[str, Any]) -> None:
    assert len(reference["ticks"]) == len(compiled["ticks"])
    for i, (ref, fast) in enumerate(zip(reference["ticks"], compiled["ticks"], strict=True)):
        t, s, a_h, goals, belief, a, crit, critical, prompt, updated, log_belief = ref
        assert (fast[0], fast[7], fast[8], fast[9]) == (t, critical, prompt, updated), (
            f"tick {i}: (t, critical, prompt, updated) differ")
        for name, ours, theirs in zip(("s", "a_h", "goals", "belief", "a"),
                                      fast[1:6], (s, a_h, goals, belief, a), strict=True):
            gap = float(np.max(np.abs(ours - theirs)))
            assert gap <= ATOL, f"tick {i}: {name} differs by {gap:.3g}"
        assert abs(fast[6] - crit) <= ATOL, f"tick {i}: criticality differs"
        # The belief's logarithm is the state the next tick starts from.
        np.testing.assert_allclose(fast[10], log_belief, rtol=1e-12, atol=ATOL,
                                   err_msg=f"tick {i}: log-belief differs")


@pytest.mark.parametrize(("index", "seed"), [(0, 3), (1, 11)])
def test_the_kernel_runs_demo_quick_as_the_reference_does(
        index: int, seed: int, kernel_calls: list[int]) -> None:
    protocol = load_protocol(bundled_protocol("demo-quick"))
    reference = _run(protocol, index, seed, SharedAutonomy)
    assert kernel_calls == [0]
    compiled = _run(protocol, index, seed, CompiledSharedAutonomy)
    assert kernel_calls == [len(compiled["ticks"])]  # every tick went through the kernel
    assert len(reference["ticks"]) > 10_000  # whole trials ran
    assert sum(t[8] is not None for t in reference["ticks"]) >= 4  # prompts were chosen
    _assert_same_ticks(reference, compiled)
    _assert_same_results(reference, compiled)


def test_the_kernel_runs_every_mullen2021_task_as_the_reference_does(
        kernel_calls: list[int]) -> None:
    protocol = _short_mullen2021()
    reference = _run(protocol, 2, 7, SharedAutonomy)
    compiled = _run(protocol, 2, 7, CompiledSharedAutonomy)
    assert kernel_calls == [len(compiled["ticks"])]
    tasks = {r.metrics.get("forgetting_applied") for r in reference["results"]}
    assert tasks == {True, False}  # the forgetting reset ran (and trials without it)
    moving = [t for t in reference["ticks"] if not np.array_equal(t[3], reference["ticks"][0][3])]
    assert moving  # goals moved (Avoiding) or changed task
    _assert_same_ticks(reference, compiled)
    _assert_same_results(reference, compiled)


def _assert_same_results(reference: dict[str, Any], compiled: dict[str, Any]) -> None:
    assert reference["answers"] == compiled["answers"]
    for ref, fast in zip(reference["results"], compiled["results"], strict=True):
        assert (ref.end_reason, ref.ticks, ref.duration_s) == (
            fast.end_reason, fast.ticks, fast.duration_s)
        assert ref.metrics.keys() == fast.metrics.keys()
        for name, value in ref.metrics.items():
            if isinstance(value, float):
                assert fast.metrics[name] == pytest.approx(value, rel=0, abs=ATOL), name
            else:
                assert fast.metrics[name] == value, name


def test_design_tasks_run_the_kernel_unless_told_not_to(
        kernel_calls: list[int], monkeypatch: pytest.MonkeyPatch) -> None:
    # Tick by tick: the quiet ticks' stretch calls the kernel from compiled code, uncounted
    # (tests/study/test_quiet_ticks.py checks design tasks run it).
    monkeypatch.setattr(QuietTicks, "for_trial", classmethod(lambda cls, controller: None))
    task = ParticipantTask(bundled_protocol("demo-quick").read_text(),
                           SimulatedParticipant.from_protocol, seed=2, replicate=0, index=0)
    compiled = run_participant_task(task)
    ticks = sum(t["ticks"] for t in compiled["trials"])
    assert kernel_calls == [ticks] and ticks > 10_000
    reference = run_participant_task(dataclasses.replace(task, compiled=False))
    assert kernel_calls == [ticks]  # the reference ran without it
    assert [t["ticks"] for t in reference["trials"]] == [t["ticks"] for t in compiled["trials"]]


def test_without_numba_design_tasks_warn_and_run_the_reference(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import sys

    from labkit.design import task as design_task

    monkeypatch.setitem(sys.modules, "numba", None)  # as if numba could not be imported
    monkeypatch.delitem(sys.modules, "labkit.autonomy.compiled")
    task = ParticipantTask(bundled_protocol("demo-quick").read_text(),
                           SimulatedParticipant.from_protocol, seed=2, replicate=0, index=0)
    with pytest.warns(RuntimeWarning, match="compiled inference kernel is unavailable"):
        assert design_task._autonomy(task) is None

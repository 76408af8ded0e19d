"""labkit simulate: one trial loop, the plan's analysis, resume/refuse, identical on every executor.

Everything runs the real trial loop on demo-quick (2 conditions, 2 short tasks, ~2 s of CPU
per simulated participant), so the designs here are tiny: enough participants and replicates
to exercise each path, never to estimate a real power.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from labkit.design.executor import SerialExecutor, open_executor, run_tasks
from labkit.design.power import POWER_COLUMNS
from labkit.design.results import JsonLines
from labkit.design.simulate import simulate
from labkit.design.task import ParticipantTask, run_participant_task, task_seed
from labkit.errors import SimError
from labkit.protocol.model import bundled_protocol
from labkit.record.study_folder import create_study, open_study
from labkit.sim import SimulatedParticipant
from labkit.source_fingerprint import source_sha256
from labkit.study.enrolment import enrol
from labkit.study.session import SessionOptions, run_session

QUICK = bundled_protocol("demo-quick")
FACTORY = SimulatedParticipant.from_protocol


def _deterministic(folder: Path) -> dict[str, object]:
    """Everything a run wrote that must not depend on where tasks ran (not cpu_s)."""
    records = sorted(
        (
            {k: v for k, v in r.items() if k != "cpu_s"}
            for r in JsonLines(folder / "participants.jsonl")
        ),
        key=lambda r: (r["replicate"], r["n"], r["index"]),
    )
    analyses = sorted(JsonLines(folder / "analyses.jsonl"), key=lambda a: (a["replicate"], a["n"]))
    return {
        "records": records,
        "analyses": analyses,
        "power": (folder / "power.csv").read_text(),
        "effects": (folder / "effects.csv").read_text(),
        "dry_run": (folder / "dry_run.csv").read_text(),
    }


@pytest.mark.slow
def test_a_task_is_the_session_runner_without_a_ledger(tmp_path: Path) -> None:
    # The same participant through run_session (ledger, MCAP files) and through a design task
    # (null recorder): every trial's metrics and every answer are the same.
    task = ParticipantTask(QUICK.read_text(), FACTORY, seed=5, replicate=1, index=1)
    record = run_participant_task(task)
    folder = tmp_path / "study"
    with create_study(folder, QUICK) as ledger:
        enrol(ledger, "P01", consent=True)
        enrol(ledger, "P02", consent=True)
    seed = task_seed(5, 1, 1)
    run_session(
        folder,
        "P02",
        SessionOptions(
            participant="sim",
            clock="virtual",
            yes=True,
            familiarisation=False,
            seed=seed,
            simulated=FACTORY,
        ),
    )
    with open_study(folder) as ledger:
        trials = sorted(ledger.trials("P02"), key=lambda t: t.position)
        metrics = [(t.condition, t.task, ledger.metrics(t.id)) for t in trials]
        answers = [values for _, values in ledger.answers(trials[0].session_id)]
    assert record["order"] == [t.condition for t in trials][::2]
    assert len(record["trials"]) == len(metrics) == 4
    for ours, (condition, task_id, theirs) in zip(record["trials"], metrics, strict=True):
        assert (ours["condition"], ours["task"]) == (condition, task_id)
        for name in ("interaction_time_s", "final_belief_true_goal", "distractor_score"):
            assert ours[name] == pytest.approx(theirs[name], rel=0, abs=1e-12), name
    assert answers == [record["answers"][c] for c in record["order"]]


@pytest.mark.slow
def test_power_csv_and_report(tmp_path: Path) -> None:
    out = tmp_path / "run"
    result = simulate(
        QUICK, participants=[2, 3], replicates=2, simulated=FACTORY, seed=2, out=out, workers=1
    )
    power = pd.read_csv(out / "power.csv")
    assert list(power.columns) == POWER_COLUMNS
    measures = [
        "interaction_time_s",
        "distractor_play_fraction",
        "teaching_efficiency",
        "final_belief_true_goal",
    ]
    assert set(measures) <= set(power["measure"])
    # the game's score, recorded by the trial loop as distractor_score, reaches its measure
    fraction = power[power["measure"] == "distractor_play_fraction"]
    assert fraction["power"].notna().any(), fraction
    assert {"scale:prefer", "scale:intent"} <= set(power["measure"])
    # one row per contrast, measure and N: demo-quick has 2 conditions, so 1 pair + omnibus,
    # and its plan's three hypotheses, counted in their direction and listed first
    assert set(power["contrast"]) == {
        "omnibus",
        "ar_haptic-gui",
        "ar_haptic < gui",
        "ar_haptic > gui",
    }
    hypotheses = power[power["kind"] == "hypothesis"]
    assert len(hypotheses) == 3 * 2 and (power.index[: len(hypotheses)] == hypotheses.index).all()
    assert hypotheses["wrong_sign"].between(0, 1).all()
    assert power[power["kind"] == "two-sided"]["wrong_sign"].isna().all()
    assert len(power) == power[["contrast", "measure", "n"]].drop_duplicates().shape[0]
    assert sorted(power["n"].unique()) == [2, 3]
    assert ((power["power_lo"] <= power["power"]) & (power["power"] <= power["power_hi"])).all()
    # power is the fraction of replicates with a significant contrast; a replicate whose
    # scale failed the reliability check has no contrast of it (and it is listed there)
    effects = pd.read_csv(out / "effects.csv")
    analyses = {(a["replicate"], a["n"]): a for a in JsonLines(out / "analyses.jsonl")}
    for row in power.itertuples():
        part = effects[
            (effects["measure"] == row.measure)
            & (effects["contrast"] == row.contrast)
            & (effects["n"] == row.n)
        ]
        for replicate in set(range(2)) - set(part["replicate"]):
            dropped = analyses[(replicate, row.n)]["dropped_scales"]
            assert row.measure.removeprefix("scale:") in dropped, (row, dropped)
        assert row.power == pytest.approx(part["significant"].sum() / 2)
    html = (out / "report.html").read_text()
    # a scale dropped for its reliability in some replicate is named in the report, with its α
    dropped = {s for a in analyses.values() for s in a["dropped_scales"]}
    for scale in dropped:
        assert "Scales not analysed" in html and f"{scale} (mean α " in html
    assert "Power against N" in html and "data:image/png;base64" in html
    assert "Which way the significant effects went" in html
    assert "power in the stated direction" in html
    assert (out / "power.png").stat().st_size > 1000
    dry = pd.read_csv(out / "dry_run.csv")
    # each N has fresh participants: 2 + 3 per replicate, 10 in all
    assert set(dry["task"]) == {"sorting", "placing"} and (dry["trials"] == 10).all()
    assert ((dry["critical_fraction"] > 0) & (dry["critical_fraction"] < 1)).all()
    # prompts delivered: every ar_haptic trial of demo-quick has one, a GUI trial none
    delivered = dry.set_index("condition")["prompts_per_trial"]
    assert (delivered["ar_haptic"] >= 1).all() and (delivered["gui"] == 0).all()
    assert result.tasks_run == 10 and result.cpu_s_per_participant > 0
    records = list(JsonLines(out / "participants.jsonl"))
    keys = sorted((r["replicate"], r["n"], r["index"]) for r in records)
    assert keys == [(r, n, i) for r in range(2) for n in (2, 3) for i in range(n)]
    # no participant of a replicate's study of 2 is in its study of 3
    assert len({r["seed"] for r in records}) == 10
    assert all(r["seed"] == task_seed(2, r["replicate"], r["index"], r["n"]) for r in records)
    # and the report says first what the simulated model's validation is: none given here
    body = html.split("<body>", 1)[1].lstrip()
    assert body.startswith("<p class='validation'><b>Model validation: NONE")


@pytest.mark.slow
def test_resume_and_refuse(tmp_path: Path) -> None:
    out = tmp_path / "run"
    full = tmp_path / "full"
    simulate(
        QUICK,
        participants=[2],
        replicates=2,
        simulated=FACTORY,
        seed=4,
        out=full,
        workers=1,
        report=False,
    )
    # An interrupted run: its manifest, one participant on disk plus a line torn by the crash,
    # none of the tables written at the end (a copy of the finished run, cut back, rather than
    # the same run again: its folder holds no path of its own).
    first = next(iter(JsonLines(full / "participants.jsonl")))
    shutil.copytree(full, out)
    for table in ("power.csv", "effects.csv", "dry_run.csv"):
        (out / table).unlink()
    (out / "participants.jsonl").write_text(
        json.dumps(first, sort_keys=True) + "\n" + '{"replicate": 1, "ind'
    )
    (out / "analyses.jsonl").unlink()
    resumed = simulate(
        QUICK,
        participants=[2],
        replicates=2,
        simulated=FACTORY,
        seed=4,
        out=out,
        workers=1,
        report=False,
    )
    assert (resumed.tasks_resumed, resumed.tasks_run) == (1, 3)
    assert _deterministic(out) == _deterministic(full)
    with pytest.raises(SimError, match=r"other arguments \(seed: 4 there, 5 now\)"):
        simulate(
            QUICK, participants=[2], replicates=2, simulated=FACTORY, seed=5, out=out, workers=1
        )
    # A run started by other labkit code (an edit since) is not mixed with this code's.
    manifest = json.loads((out / "design.json").read_text())
    assert manifest["labkit_source_sha256"] == source_sha256()
    manifest["labkit_source_sha256"] = "0" * 64
    (out / "design.json").write_text(json.dumps(manifest))
    with pytest.raises(SimError, match=r"started by other labkit code .* two simulators"):
        simulate(
            QUICK, participants=[2], replicates=2, simulated=FACTORY, seed=4, out=out, workers=1
        )
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk" / "x.txt").write_text("x")
    with pytest.raises(SimError, match="not empty"):
        simulate(QUICK, participants=[2], replicates=1, simulated=FACTORY, out=tmp_path / "junk")


@pytest.mark.slow
def test_identical_in_one_process_a_local_pool_and_dask(tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    args = dict(participants=[2], replicates=2, simulated=FACTORY, seed=11, report=False)
    simulate(QUICK, out=tmp_path / "serial", workers=1, **args)
    simulate(QUICK, out=tmp_path / "pool", workers=2, **args)
    with distributed.LocalCluster(
        host="127.0.0.1", n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        simulate(QUICK, out=tmp_path / "dask", scheduler=cluster.scheduler_address, **args)
    serial = _deterministic(tmp_path / "serial")
    assert serial == _deterministic(tmp_path / "pool")
    assert serial == _deterministic(tmp_path / "dask")


@pytest.mark.slow
def test_a_killed_worker_has_its_tasks_rerun_with_the_same_result(tmp_path: Path) -> None:
    text = QUICK.read_text()
    tasks = [ParticipantTask(text, FACTORY, seed=8, replicate=0, index=i) for i in range(4)]
    expected = {t.key: run_participant_task(t) for t in tasks}
    results: dict[tuple[int, int, int], dict] = {}
    pools = []
    killed: list[int] = []

    with open_executor(workers=2) as factory:

        def tracking_factory():
            pools.append(factory())
            return pools[-1]

        def killer() -> None:
            # SIGKILL one of the first pool's worker processes while its tasks run.
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline:
                procs = getattr(pools[0], "_processes", None) if pools else None
                if procs:
                    pid = next(iter(procs))
                    time.sleep(0.5)
                    os.kill(pid, signal.SIGKILL)
                    killed.append(pid)
                    return
                time.sleep(0.05)

        thread = threading.Thread(target=killer)
        thread.start()
        run_tasks(
            tasks,
            run_participant_task,
            tracking_factory,
            lambda task, result: results.__setitem__(task.key, result),
        )
        thread.join()
    assert killed, "no worker was killed"
    assert len(pools) >= 2, "the broken pool was not replaced"
    assert set(results) == set(expected)
    for key, record in results.items():
        assert {k: v for k, v in record.items() if k != "cpu_s"} == {
            k: v for k, v in expected[key].items() if k != "cpu_s"
        }


def test_serial_executor_reports_a_task_error() -> None:
    def boom(x: int) -> int:
        raise SimError("bad task")

    with pytest.raises(SimError, match="bad task"):
        run_tasks([1], boom, SerialExecutor, lambda t, r: None)


def test_serial_executor_hands_each_result_on_before_the_next_task_runs() -> None:
    # --workers 1 runs tasks in this process: each result must reach on_result (the resume
    # file) as it finishes, not after a window of 64 tasks has run.
    log: list[str] = []

    def task(x: int) -> int:
        log.append(f"run {x}")
        return x

    run_tasks(range(3), task, SerialExecutor, lambda t, r: log.append(f"saved {r}"))
    assert log == ["run 0", "saved 0", "run 1", "saved 1", "run 2", "saved 2"]


def test_each_n_has_fresh_participants_reproducible_by_seed() -> None:
    from labkit.design.simulate import design_tasks

    tasks = design_tasks("protocol", FACTORY, 7, 2, [4, 6])
    assert [t.key for t in tasks] == [(r, n, i) for r in range(2) for n in (4, 6) for i in range(n)]
    seeds = {t.key: task_seed(t.seed, t.replicate, t.index, t.study_size) for t in tasks}
    # N = 4 and N = 6 of one replicate share no participant (every seed differs) ...
    assert len(set(seeds.values())) == 2 * (4 + 6)
    # ... and the enrolment index still picks the counterbalancing row
    assert [t.index for t in tasks if t.key[:2] == (0, 6)] == list(range(6))
    # the same seed gives the same participants; another seed, others
    again = design_tasks("protocol", FACTORY, 7, 2, [4, 6])
    assert seeds == {t.key: task_seed(t.seed, t.replicate, t.index, t.study_size) for t in again}
    other = {task_seed(8, r, i, n) for r, n, i in seeds}
    assert not other & set(seeds.values())


def test_bad_arguments_are_one_line(tmp_path: Path) -> None:
    with pytest.raises(SimError, match="at least 2"):
        simulate(QUICK, participants=[1], replicates=1, simulated=FACTORY, out=tmp_path / "a")
    with pytest.raises(SimError, match="--replicates"):
        simulate(QUICK, participants=[2], replicates=0, simulated=FACTORY, out=tmp_path / "b")


def test_the_direction_table_splits_power_by_the_effects_sign() -> None:
    from labkit.design.report import direction_table

    effects = pd.DataFrame(
        {
            "replicate": [0, 1, 2, 3, 0, 1],
            "n": [8, 8, 8, 8, 8, 8],
            "measure": ["interaction_time_s"] * 6,
            "contrast": ["ar_haptic-gui"] * 4 + ["omnibus"] * 2,
            "effect": [1.2, 0.9, -0.4, 0.1, 0.5, 0.6],
            "p": [0.01, 0.02, 0.03, 0.4, 0.01, 0.01],
            "significant": [True, True, True, False, True, True],
        }
    )
    table = direction_table(effects)
    assert len(table) == 1  # the omnibus has no direction
    row = table.iloc[0]
    assert (row["contrast"], row["n"]) == ("ar_haptic-gui", 8)
    assert row["significant_positive"] == 0.5 and row["significant_negative"] == 0.25
    assert row["mean_effect"] == pytest.approx(0.45)


def test_the_trial_loops_recorded_score_is_the_distractor_measure_of_the_power_tables() -> None:
    # a record as run_participant_task returns it: the game's score under the trial loop's
    # name, distractor_score; the plan names the measure distractor_play_fraction
    from labkit.design.power import study_tables
    from labkit.protocol.model import load_protocol

    protocol = load_protocol(QUICK)
    assert "distractor_play_fraction" in protocol.analysis.measures
    record = {
        "code": "P01",
        "trials": [
            {
                "practice": False,
                "condition": "gui",
                "task": "sorting",
                "position": 0,
                "interaction_time_s": 2.5,
                "distractor_score": 0.75,
            }
        ],
        "answers": {},
    }
    trials, _ = study_tables([record], protocol, protocol.analysis.measures)
    values = trials.set_index("measure")["value"]
    assert values["distractor_play_fraction"] == 0.75 and values["interaction_time_s"] == 2.5

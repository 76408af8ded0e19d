"""`labkit import mullen2021`: the restricted unpickler; an import checked against the raw logs."""

from __future__ import annotations

import importlib.util
import os
import pickle
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

from labkit.channels import BELIEF, CONTROL_TICK, JOYSTICK, PROMPT, TRIAL_EVENTS
from labkit.errors import RecordError
from labkit.record.importers import UnsafePickleError, import_mullen2021, load_pickle
from labkit.record.importers.mullen2021 import CONDITIONS, TASKS
from labkit.record.study_folder import open_study

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"


def require_external(available: bool, reason: str) -> None:
    """The root conftest's rule (skip here, fail under CI=true), loaded by path because this
    folder's own conftest.py shadows the name ``conftest``."""
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.require_external(available, reason)


@pytest.fixture(scope="module")
def users() -> Path:
    require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    return USERS


@pytest.fixture(scope="module")
def two_participants(users: Path, tmp_path_factory) -> tuple[Path, object]:
    study = tmp_path_factory.mktemp("import") / "mullen"
    report = import_mullen2021(users, study, participants=["user1", "user3"])
    return study, report


class _Exploit:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def test_restricted_unpickler_refuses_code_and_runs_none_of_it(tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    evil = tmp_path / "data_method_A.pkl"
    evil.write_bytes(pickle.dumps([0.0, _Exploit(marker)]))
    with pytest.raises(UnsafePickleError, match=r"asks for (posix|os|nt)\.system"):
        load_pickle(evil)
    assert not marker.exists()
    # a global smuggled in by name, e.g. builtins.eval via the GLOBAL opcode
    sneaky = tmp_path / "game.pkl"
    sneaky.write_bytes(b"cbuiltins\neval\n(S'1+1'\ntR.")
    with pytest.raises(UnsafePickleError, match=r"builtins\.eval"):
        load_pickle(sneaky)


def test_restricted_unpickler_loads_numpy_rows_and_reports_garbage(tmp_path: Path) -> None:
    good = tmp_path / "ok.pkl"
    rows = [[0.1, {"q": np.zeros(7)}, np.arange(3.0), [np.ones(3)], np.float64(0.5), False]]
    good.write_bytes(pickle.dumps(rows, protocol=4))
    loaded = load_pickle(good)
    assert loaded[0][2].tolist() == [0.0, 1.0, 2.0] and loaded[0][4] == 0.5
    bad = tmp_path / "bad.pkl"
    bad.write_bytes(b"not a pickle")
    with pytest.raises(RecordError, match="not a readable pickle"):
        load_pickle(bad)


def test_every_real_file_loads_with_the_restricted_unpickler(users: Path) -> None:
    files = sorted(users.glob("user1/*/*.pkl"))
    assert len(files) == 40
    for path in files:
        load_pickle(path)


def test_import_reports_userx_and_plans_five_trials_per_condition(two_participants) -> None:
    study, report = two_participants
    assert report.participants == ["user1", "user3"]
    assert "userx" in report.skipped and "incomplete" in report.skipped["userx"]
    with open_study(study) as ledger:
        trials = ledger.trials()
        notes = [n.text for n in ledger.notes()]
        assert ledger.protocol().name == "mullen2021-original"
    assert len(trials) == 40
    assert all(t.state.value == "complete" and t.nominal_rate_hz == 10 for t in trials)
    per_condition = {}
    for t in trials:
        per_condition.setdefault((t.session_id, t.condition), []).append(t.task)
    assert all(sorted(tasks) == sorted(TASKS.values()) for tasks in per_condition.values())
    assert any("userx" in n for n in notes)


def _raw(users: Path, participant: str, condition: str, task: str) -> tuple[list, float]:
    method = {c: m for m, c in CONDITIONS.items()}[condition]
    folder, prior = next(k for k, v in TASKS.items() if v == task)
    suffix = f"method_{method}" + (f"_prior_{prior}" if prior else "")
    base = users / participant / folder
    with open(base / f"data_{suffix}.pkl", "rb") as f:  # trusted test input: plain pickle
        rows = pickle.load(f)
    with open(base / f"game_{suffix}.pkl", "rb") as f:
        return rows, float(pickle.load(f))


def test_metrics_follow_the_authors_definitions(two_participants, users: Path) -> None:
    study, _ = two_participants
    true_goal = {"placing": 5, "avoiding": 2, "sorting": 3, "sorting_certain": 3, "forgetting": 3}
    with open_study(study) as ledger:
        for trial in ledger.trials():
            participant = next(
                p.code
                for p in ledger.participants()
                if any(s.id == trial.session_id for s in ledger.sessions(p.code))
            )
            rows, game = _raw(users, participant, trial.condition, trial.task)
            metrics = ledger.metrics(trial.id)
            active = [np.linalg.norm(r[4]) > 0.01 for r in rows]
            # the authors' analysis script: 0.1 s per row with |a_h| > 0.01
            assert metrics["interaction_time_nominal_s"] == pytest.approx(0.1 * sum(active))
            final = float(rows[-1][7][true_goal[trial.task]])
            assert metrics["final_belief_true_goal"] == pytest.approx(final)
            if sum(active):
                assert metrics["teaching_efficiency_nominal"] == pytest.approx(
                    final / (0.1 * sum(active))
                )
            assert metrics["distractor_points_per_s"] == pytest.approx(game)
            # the time-based value integrates the real spacing (0.100-0.120 s per row)
            t = np.array([r[0] for r in rows])
            spacing = np.append(np.diff(t), np.median(np.diff(t)))
            spacing[-1] = 0.0  # the last row ends the trial (its end_s)
            assert metrics["interaction_time_s"] == pytest.approx(
                float(spacing[np.array(active)].sum()), abs=1e-6
            )


def test_mcap_files_hold_every_row_on_labkits_channels(two_participants, users: Path) -> None:
    study, _ = two_participants
    path = study / "recordings" / "user3_haptic_forgetting.mcap"
    rows, _ = _raw(users, "user3", "haptic", "forgetting")
    with open(path, "rb") as stream:  # the mcap library's reader, not labkit's
        reader = make_reader(stream)
        summary = reader.get_summary()
        counts = {
            summary.channels[cid].topic: n
            for cid, n in summary.statistics.channel_message_counts.items()
        }
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
        messages = [
            (c.topic, m.log_time, m.data)
            for _, c, m in reader.iter_messages(
                topics=[CONTROL_TICK, BELIEF, JOYSTICK, PROMPT, TRIAL_EVENTS]
            )
        ]
    assert counts[CONTROL_TICK] == counts[BELIEF] == counts[JOYSTICK] == len(rows)
    assert metadata["labkit.trial"]["source_method"] == "B"
    with open_study(study) as ledger:
        assert metadata["labkit.trial"]["protocol_sha256"] == ledger.protocol().sha256
    assert metadata["labkit.trial"]["source_file"] == "user3/task3/data_method_B_prior_C.pkl"
    import orjson

    ticks = [(t, orjson.loads(d)) for topic, t, d in messages if topic == CONTROL_TICK]
    times = np.array([t for t, _ in ticks]) / 1e9
    assert np.diff(times) == pytest.approx(np.diff([r[0] for r in rows]), abs=1e-6)
    late = [p["lateness_ns"] for _, p in ticks]
    assert late[0] == 0 and late[-1] > 0 and all(np.diff(late) >= -1)
    beliefs = [orjson.loads(d)["belief"] for topic, _, d in messages if topic == BELIEF]
    assert np.allclose(beliefs, [r[7] for r in rows])
    prompts = [orjson.loads(d) for topic, _, d in messages if topic == PROMPT]
    flags = np.array([r[9:11] for r in rows])
    assert len(prompts) == int(flags.any(axis=0).sum())
    assert {p["prompt_id"] for p in prompts} <= {"up_down", "left_right"}
    events = [orjson.loads(d)["event"] for topic, _, d in messages if topic == TRIAL_EVENTS]
    assert events == ["start", "end"]


def test_import_refuses_unknown_participants_and_a_used_folder(
    two_participants, users, tmp_path
) -> None:
    study, _ = two_participants
    with pytest.raises(RecordError, match="user99"):
        import_mullen2021(users, tmp_path / "new", participants=["user99"])
    with pytest.raises(Exception, match="not a new or empty folder"):
        import_mullen2021(users, study, participants=["user1"])


def test_import_command(users: Path, tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from labkit.cli import app

    runner = CliRunner()
    result = runner.invoke(
        app, ["import", "mullen2021", str(users), str(tmp_path / "s"), "--only", "user2"]
    )
    assert result.exit_code == 0, result.output
    assert "skipped userx" in result.output
    assert "imported 1 participants, 20 trials" in " ".join(result.output.split())
    again = runner.invoke(app, ["import", "mullen2021", str(users), str(tmp_path / "s")])
    assert again.exit_code == 2 and "not a new or empty folder" in again.output


def test_imported_export_says_why_its_questionnaire_is_empty(
    two_participants, tmp_path: Path
) -> None:
    import json

    import pandas as pd

    from labkit.record.export import export_study

    frictionless = pytest.importorskip("frictionless")
    study, _ = two_participants
    out = tmp_path / "export"
    export_study(study, out)
    assert frictionless.validate(out / "datapackage.json").valid
    package = json.loads((out / "datapackage.json").read_text())
    resources = {r["name"]: r for r in package["resources"]}
    assert (
        "published only each condition's mean and SD" in resources["questionnaire"]["description"]
    )
    assert "Empty on purpose" in (out / "data_dictionary.md").read_text()
    trials = pd.read_csv(out / "trials.csv")
    assert len(trials) == 40 and trials.analysed.all()
    assert set(trials.end_reason) == {"imported"}
    assert trials.start_time_utc.isna().all()  # the logs never said when a trial ran
    # the source's recorded score, points/s: its own measure, and labkit's game's is not there
    assert trials.distractor_points_per_s.notna().all()
    assert "distractor_play_fraction" not in trials and "distractor_score" not in trials
    fields = {f["name"]: f for f in resources["trials"]["schema"]["fields"]}
    assert fields["distractor_points_per_s"]["unit"] == "points/s"

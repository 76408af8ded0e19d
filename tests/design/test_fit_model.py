"""labkit fit-model and --sim-params: a small seeded fit of demo-quick (CI's budget), the file
accepted by session run, demo and simulate, its sha256 in the ledger's provenance."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.model import SpreadParam, bundled_protocol, load_protocol
from labkit.record.study_folder import create_study, open_study
from labkit.sim import FittedParticipants, load_sim_params, sim_params_factory, write_sim_params
from labkit.study.enrolment import enrol

QUICK = bundled_protocol("demo-quick")


def _params_file(tmp_path: Path) -> Path:
    path = tmp_path / "params.yaml"
    write_sim_params(
        path,
        {
            "distractor_skill": SpreadParam(0.55, 0.0, 0.4, 1.0),
            "rationality": SpreadParam(9.0, 0.0, 4.0, 25.0),
        },
        protocol_id="demo-quick",
    )
    return path


def test_a_params_file_sets_the_participants_parameters(tmp_path: Path) -> None:
    path = _params_file(tmp_path)
    spread, digest = load_sim_params(path)
    assert spread["distractor_skill"] == SpreadParam(0.55, 0.0, 0.4, 1.0)
    assert digest == hashlib.sha256(path.read_bytes()).hexdigest()
    factory, sha = sim_params_factory(path)
    assert isinstance(factory, FittedParticipants) and sha == digest
    protocol = load_protocol(QUICK)
    sim = factory(protocol, 0, 7)
    assert (sim.params.distractor_skill, sim.params.rationality) == (0.55, 9.0)
    # the others still come from the protocol's spreads
    default = FittedParticipants({})(protocol, 0, 7).params
    assert sim.params.decision_interval_s == default.decision_interval_s


def test_a_bad_params_file_is_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "format: labkit-sim-params/1\nsimulated_participant:\n  wisdom: "
        "{mean: 1, sd: 0, min: 0, max: 2}\n"
    )
    with pytest.raises(Exception, match=r"unknown parameters \['wisdom'\]"):
        load_sim_params(bad)


@pytest.mark.slow
def test_session_run_records_the_params_sha256(tmp_path: Path) -> None:
    path = _params_file(tmp_path)
    folder = tmp_path / "study"
    with create_study(folder, QUICK) as ledger:
        enrol(ledger, "P01", consent=True)
    result = CliRunner().invoke(
        app,
        [
            "session",
            "run",
            str(folder),
            "P01",
            "--participant",
            "sim",
            "--yes",
            "--no-familiarisation",
            "--sim-params",
            str(path),
        ],
    )
    assert result.exit_code == 0, result.output
    with open_study(folder) as ledger:
        rows = [p for p in ledger.provenance() if p.session_id is not None]
    assert [p.sim_params_sha256 for p in rows] == [hashlib.sha256(path.read_bytes()).hexdigest()]
    person = CliRunner().invoke(
        app, ["session", "run", str(folder), "P01", "--sim-params", str(path)]
    )
    assert person.exit_code == 2 and "add --participant sim" in person.output


@pytest.mark.slow
# A hang guard above the suite's 600 s: three clean clones at once (load 14-23 on 2 cores) took
# over 600 s here, the shared quick demo's build included; it takes about 110 s on a quiet one.
@pytest.mark.timeout(1200)
def test_fit_model_on_a_quick_demo(quick_demo, tmp_path: Path) -> None:
    out = tmp_path / "fit" / "params.yaml"
    result = CliRunner().invoke(
        app,
        [
            "fit-model",
            str(quick_demo.folder),
            "--budget",
            "4",
            "--participants",
            "2",
            "--workers",
            "1",
            "--seed",
            "2",
            "--bootstrap",
            "2",
            "--folds",
            "2",
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    spread, _ = load_sim_params(out)
    assert {"rationality", "teach_guess_s", "distractor_skill"} <= set(spread)
    report = (out.parent / "fit.md").read_text()
    for heading in (
        "## Parameters",
        "## Observed vs simulated",
        "## Held-out folds",
        "## What the model does not reproduce",
    ):
        assert heading in report
    # the report opens with the validation: 2 bootstrap studies cannot judge J
    assert report.startswith("Model validation: FAILED — only 2 bootstrap studies"), report
    assert (out.parent / "fit.png").stat().st_size > 1000
    assert "J = " in result.output
    # It says what the budget costs first; progress counts every simulated participant of all
    # stages (main fit, standard errors, held-out check) and ends at 100 %, so a long fit is
    # never silent.
    import re

    assert "--budget 4: up to " in result.output, result.output
    assert re.search(r"simulated participants: 0/\d+ \(0 %\)", result.output), result.output
    assert re.search(r"simulated participants: (\d+)/\1 \(100 %\)", result.output), result.output
    # every simulated participant is kept beside --out, for a resumed run
    assert (out.parent / "params.fit" / "participants.jsonl").stat().st_size > 0
    import yaml

    fit = yaml.safe_load(out.read_text())["fit"]
    assert fit["protocol_sha256"] == load_protocol(QUICK).sha256
    # the fitted file drives a simulated study (simulate --params)
    sim = CliRunner().invoke(
        app,
        [
            "simulate",
            "demo-quick",
            "--participants",
            "2",
            "--replicates",
            "1",
            "--workers",
            "1",
            "--params",
            str(out),
            "--out",
            str(tmp_path / "sim"),
        ],
    )
    assert sim.exit_code == 0, sim.output
    # simulate's first line carries the file's validation over
    assert sim.output.startswith("Model validation: FAILED — only 2 bootstrap studies"), sim.output
    import json

    manifest = json.loads((tmp_path / "sim" / "design.json").read_text())
    assert manifest["sim_params_sha256"] == hashlib.sha256(out.read_bytes()).hexdigest()


@pytest.mark.slow
def test_fit_model_simulates_the_protocol_it_is_given(quick_demo, tmp_path: Path) -> None:
    # --protocol: simulate another version of the study's protocol (here demo-quick with the
    # optional bounded-effort parameter), so its parameter is fitted too.
    text = Path(QUICK).read_text()
    anchor = "simulated_participant:\n"
    assert anchor in text
    edited = tmp_path / "with-effort.yaml"
    edited.write_text(
        text.replace(
            anchor, anchor + "  teach_effort_s: {mean: 5.0, sd: 1.0, min: 1.0, max: 20.0}\n"
        )
    )
    out = tmp_path / "fit" / "params.yaml"
    result = CliRunner().invoke(
        app,
        [
            "fit-model",
            str(quick_demo.folder),
            "--protocol",
            str(edited),
            "--budget",
            "2",
            "--participants",
            "2",
            "--workers",
            "1",
            "--seed",
            "2",
            # (what this test checks is --protocol: no held-out folds and one bootstrap
            # study, the least fit-model takes; test_fit_model_on_a_quick_demo checks both)
            "--bootstrap",
            "1",
            "--folds",
            "0",
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    spread, _ = load_sim_params(out)
    assert "teach_effort_s" in spread and 1.0 <= spread["teach_effort_s"].mean <= 20.0
    assert "teach_effort_s" in result.output
    # A protocol with other conditions cannot be compared per condition: one line, exit 2.
    other = CliRunner().invoke(
        app,
        [
            "fit-model",
            str(quick_demo.folder),
            "--protocol",
            "mullen2021-original",
            "--budget",
            "2",
            "--out",
            str(tmp_path / "x.yaml"),
        ],
    )
    assert other.exit_code == 2 and "same condition ids" in other.output, other.output
    assert "Traceback" not in other.output


def test_moments_of_a_table() -> None:
    import pandas as pd

    from labkit.design.fit import moments

    values = pd.DataFrame(
        {
            "participant": ["a", "b", "a", "b"],
            "condition": ["x", "x", "y", "y"],
            "interaction_time_s": [1.0, 3.0, 2.0, 2.0],
            "teaching_efficiency": [0.1, 0.3, 0.2, 0.2],
            "distractor_score": [1.0, 1.0, 3.0, 3.0],
            "trial_time_s": [5.0, 7.0, 6.0, 6.0],
            "prompt_count": [1.0, 1.0, 2.0, 2.0],
        }
    )
    table = moments(values, ["x", "y"]).set_index(["condition", "measure", "statistic"])
    assert table.loc[("x", "interaction_time_s", "mean"), "value"] == 2.0
    assert table.loc[("x", "interaction_time_s", "sd"), "value"] == pytest.approx(math.sqrt(2))
    assert table.loc[("x", "interaction_time_s", "mean"), "se"] == pytest.approx(1.0)
    # the distractor score is divided by its grand mean (2.0): only its pattern is compared
    assert table.loc[("y", "distractor_score", "mean"), "value"] == 1.5


def _table(observed: dict[str, float], simulated: dict[str, float]):
    """A fit table of one measure's means (interaction time) in conditions x and y."""
    import pandas as pd

    rows = [
        {
            "condition": c,
            "measure": "interaction_time_s",
            "statistic": "mean",
            "n": 10,
            "observed": observed[c],
            "observed_se": 0.1,
            "simulated": simulated[c],
            "z": (simulated[c] - observed[c]) / 0.1,
        }
        for c in ("x", "y")
    ]
    return pd.DataFrame(rows)


def test_an_unreproduced_effect_says_whether_a_parameter_could_close_it() -> None:
    import numpy as np

    from labkit.design.fit import MECHANISMS, _Reach, _unreproduced

    # Observed: x is faster (4 vs 6 s); simulated: y is faster (9 vs 8 s).
    table = _table({"x": 4.0, "y": 6.0}, {"x": 9.0, "y": 8.0})
    lower, upper, theta = np.array([1.0, 0.5]), np.array([30.0, 3.0]), np.array([10.0, 1.0])
    # x's interaction time rises 1 s per s of teach_effort_s; the spread factor moves nothing.
    jacobian = np.array([[1.0, 0.0], [0.0, 0.0]])
    reach = _Reach(jacobian, theta, lower, upper, ("teach_effort_s", "spread_factor"))
    notes = _unreproduced(table, ["x", "y"], reach)
    best, off_x, off_y = notes
    # the contrast: needs x − y to fall by 3 s → teach_effort_s −3, inside [1, 30]
    assert best.startswith("interaction_time_s: the study's best condition is x")
    assert "teach_effort_s could close it alone within range" in best
    # x's mean: −5 s → teach_effort_s 5, in range; y's mean: nothing moves it
    assert "teach_effort_s could close it alone" in off_x
    assert "no fitted parameter moves it" in off_y and MECHANISMS["interaction_time_s"] in off_y
    # The same gap with a parameter that is near its bound: a mechanism is missing.
    near = _Reach(jacobian, np.array([2.0, 1.0]), lower, upper, reach.names)
    assert (
        "none far enough within its range, so a mechanism is missing"
        in _unreproduced(table, ["x", "y"], near)[1]
    )
    # A moment the Jacobian could not compute is not diagnosed, rather than blamed.
    blind = _Reach(np.full((2, 2), np.nan), theta, lower, upper, reach.names)
    assert "not diagnosed" in _unreproduced(table, ["x", "y"], blind)[1]


def test_the_original_studys_fitted_file_in_docs_loads() -> None:
    # The README shows this run's report; its parameters file must be one the commands accept,
    # and it makes the need-driven participant on the protocol it was fitted on and on labkit's.
    from labkit.sim.need_driven import NeedDrivenParticipant

    path = (
        Path(__file__).resolve().parents[2] / "docs" / "design" / "mullen2021-fit" / "params.yaml"
    )
    spread, _ = load_sim_params(path)
    assert all(p.min <= p.mean <= p.max for p in spread.values())
    factory, _ = sim_params_factory(path)
    for name in ("mullen2021-original", "mullen2021"):
        sim = factory(load_protocol(bundled_protocol(name)), 0, 1)
        assert isinstance(sim, NeedDrivenParticipant)
        assert sim.params.first_input_s == pytest.approx(spread["first_input_s"].mean, rel=0.5)


def test_simulated_moments_do_not_depend_on_the_order_tasks_finished() -> None:
    # A pool hands the records back as their tasks finish. Values whose sum depends on the
    # order of addition (1e16 + 1 - 1e16) show whether the moments are summed in one order.
    from labkit.design.fit import moments, simulated_values

    def record(index: int, value: float) -> dict[str, object]:
        trial = {
            "practice": False,
            "condition": "gui",
            "interaction_time_s": value,
            "teaching_efficiency": 0.1,
            "distractor_score": 1.0,
            "duration_s": 10.0,
            "prompt_count": 1,
        }
        return {"replicate": 0, "index": index, "code": f"P{index + 1:02d}", "trials": [trial]}

    records = [record(0, 1e16), record(1, 1.0), record(2, -1e16)]
    in_order = moments(simulated_values(records), ["gui"])
    finished = moments(simulated_values([records[0], records[2], records[1]]), ["gui"])
    assert in_order["value"].tolist() == finished["value"].tolist()

"""A fit that can be trusted (issue 26): floored moments, identification, J's bootstrap, folds.

The fit's machinery (optimiser, cache, Jacobian, identification, bootstrap, held-out folds,
directions) runs for real on demo-quick's protocol; only the simulated participant is a
synthetic one (``_synthetic``: a closed-form person whose measures depend on two of the
fitted parameters and nothing else), so that what the fit must find is known and a fit takes
a fraction of a second instead of minutes of trial loops.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

import labkit.design.fit as fit
from labkit.design.fit import FitPlan, default_budget, fit_values, floor_se, moment_count, moments
from labkit.design.fit_cache import FitCache
from labkit.design.fit_report import write_fit_report
from labkit.design.identification import flat_columns, identify, moment_shift
from labkit.design.task import ParticipantTask, participant_code
from labkit.design.validation import (
    DIRECTION_RATE,
    Direction,
    Validation,
    bootstrap_p,
    folds,
    headline,
    read_validation,
)
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import write_sim_params

QUICK = load_protocol(bundled_protocol("demo-quick"))


def _synthetic(task: ParticipantTask) -> dict[str, Any]:
    """A participant whose interaction time is ``rationality`` (minus 1 s with AR+haptic,
    person-to-person spread ``rationality.sd``) and whose teaching efficiency is
    ``distractor_skill``; no other parameter moves anything. Seeded by the task alone."""
    spread = task.simulated.spread  # type: ignore[attr-defined]
    rng = np.random.default_rng([task.seed, task.replicate, task.index])
    person = spread["rationality"].mean + spread["rationality"].sd * rng.standard_normal()
    skill = spread["distractor_skill"].mean
    trials = []
    for condition, faster in (("gui", 0.0), ("ar_haptic", 1.0)):
        for _ in range(2):
            trials.append(
                {
                    "practice": False,
                    "condition": condition,
                    "interaction_time_s": person - faster + 0.3 * rng.standard_normal(),
                    "teaching_efficiency": skill + faster * 0.1 + 0.02 * rng.standard_normal(),
                    "distractor_score": 1.0 + 0.2 * faster + 0.05 * rng.standard_normal(),
                    "duration_s": 10.0,
                    "prompt_count": 0,
                }
            )
    return {
        "replicate": task.replicate,
        "index": task.index,
        "code": participant_code(task.index),
        "trials": trials,
        "cpu_s": 0.0,
    }


def _observed(n: int, rationality: float, skill: float, seed: int = 99) -> pd.DataFrame:
    """An observed study of ``n`` people drawn from the synthetic model."""
    spread = dict(QUICK.simulated_participant)
    spread["rationality"] = fit.SpreadParam(rationality, 1.0, 4.0, 25.0)
    spread["distractor_skill"] = fit.SpreadParam(skill, 0.05, 0.4, 1.0)
    records = [
        _synthetic(ParticipantTask("", fit.FittedParticipants(spread), seed, 0, i))
        for i in range(n)
    ]
    values = fit.simulated_values(records)
    values["participant"] = values["participant"].str.split("/").str[1]
    return values


@pytest.fixture
def synthetic(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fit, "run_participant_task", _synthetic)


def _fit(per: pd.DataFrame, **kwargs: Any) -> fit.FitResult:
    options: dict[str, Any] = {"budget": 12, "workers": 1, "seed": 3, "bootstrap": 9}
    options.update(kwargs)
    return fit_values(per, QUICK, study="synthetic", **options)


# ------------------------------------------------------------------ floors
def test_a_zero_se_moment_gets_a_floor_and_counts_in_j() -> None:
    values = pd.DataFrame(
        {
            "participant": ["a", "b", "c"] * 2,
            "condition": ["x"] * 3 + ["y"] * 3,
            "interaction_time_s": [1.0, 2.0, 3.0, 1.0, 2.0, 4.0],
            "teaching_efficiency": [0.1, 0.2, 0.3, 0.2, 0.2, 0.2],
            "distractor_score": [1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
            "trial_time_s": [5.0, 6.0, 7.0, 5.0, 6.0, 7.0],
            # no prompt at all in x, some in y: the phantom-prompt case
            "prompt_count": [0.0, 0.0, 0.0, 1.0, 2.0, 2.0],
        }
    )
    raw = moments(values, ["x", "y"])
    floored = floor_se(raw).set_index(["condition", "measure", "statistic"])
    y_se = raw.set_index(["condition", "measure", "statistic"]).loc[
        ("y", "prompt_count", "mean"), "se"
    ]
    # x's zero SE becomes half y's SE (the only positive one of that measure and statistic)
    assert floored.loc[("x", "prompt_count", "mean"), "se"] == pytest.approx(0.5 * y_se)
    assert floored.loc[("x", "prompt_count", "mean"), "floored"]
    assert floored.loc[("x", "prompt_count", "mean"), "se_raw"] == 0.0
    assert not floored.loc[("y", "prompt_count", "mean"), "floored"]
    # the distractor score is the same for everyone everywhere: its floor is 1/n
    assert floored.loc[("x", "distractor_score", "mean"), "se"] == pytest.approx(1 / 3)
    # y's teaching efficiency is 0.2 for everyone: its SE is zero but for rounding, floored
    assert floored.loc[("y", "teaching_efficiency", "sd"), "floored"]
    # every moment counts: 2 conditions × 5 measures × (mean, SD); before, the zero-SE ones
    # were dropped from J
    assert moment_count(floored.reset_index()) == 20
    assert int(np.sum(raw["se"] == 0)) == 6
    # a model with prompts in x now pays for them
    problem = fit._Problem(QUICK, floored.reset_index(), 3, 0, 1, None, np.zeros(1), np.ones(1), ())
    phantom = raw.copy()
    phantom.loc[(phantom["condition"] == "x") & (phantom["measure"] == "prompt_count"), "value"] = 5
    terms = problem.terms(phantom, floored.reset_index())
    assert np.isfinite(terms).sum() == 20
    assert float(np.nansum(terms)) > 100


# ------------------------------------------------------------------ identification
def test_identification_on_a_synthetic_problem() -> None:
    names = ("a", "b", "still", "edge", "twin")
    lower, upper = np.zeros(5), np.full(5, 10.0)
    theta = np.array([5.0, 4.0, 5.0, 10.0, 6.0])
    # moments × parameters: "still" moves nothing, "twin" moves them as "b" does (×2)
    G = np.array(
        [
            [1.0, 0.5, 0.0, 1.0, 1.0],
            [0.0, 1.0, 0.0, 1.0, 2.0],
            [2.0, 0.0, 0.0, 0.5, 0.0],
            [0.5, 0.0, 0.0, 0.0, 0.0],
        ]
    )
    G[:, 4] = 2.0 * G[:, 1]
    se = np.array([0.1, 0.2, 0.1, 0.0])  # a zero SE's row is left out
    found = {s.name: s for s in identify(names, theta, lower, upper, G, se, 1.5)}
    assert found["a"].identified and math.isfinite(found["a"].se)
    assert found["still"].status == "not identified" and "moves no moment" in found["still"].reason
    assert found["edge"].status == "at bound" and "upper bound" in found["edge"].reason
    for name in ("b", "twin"):
        assert found[name].status == "not identified" and "collinear" in found[name].reason
        assert math.isnan(found[name].se)
    assert "most like twin" in found["b"].reason
    # a's SE: from its own information alone (the others are not identified)
    g = G[:3, 0] / se[:3]
    assert found["a"].se == pytest.approx(math.sqrt(1.5 / float(g @ g)))


def test_a_flat_slope_is_checked_across_the_whole_range() -> None:
    # "jumpy" has a flat Jacobian column, but its two ends, simulated, differ by 3 SE in all:
    # no local slope, not "moves no moment"; "still" is flat at both ends too.
    names = ("a", "jumpy", "still")
    lower, upper = np.zeros(3), np.full(3, 10.0)
    theta = np.array([5.0, 5.0, 5.0])
    G = np.array([[1.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.2, 0.0, 0.0]])
    se = np.array([0.1, 0.2, 0.1])
    assert flat_columns(G, se, lower, upper) == [1, 2]
    jump = moment_shift(np.zeros(3), np.array([0.3, 0.0, 0.0]), G, se)
    assert jump == pytest.approx(3.0)
    found = {s.name: s for s in identify(names, theta, lower, upper, G, se, 1.5, {1: jump, 2: 0.0})}
    assert found["jumpy"].status == "not identified" and math.isnan(found["jumpy"].se)
    assert found["jumpy"].reason.startswith("no local slope") and "by 3 SE" in found["jumpy"].reason
    assert "moves no moment: its whole range (simulated at both ends)" in found["still"].reason
    assert found["a"].identified


def _jumpy(task: ParticipantTask) -> dict[str, Any]:
    """The synthetic participant, and 2 s more interaction time per trial whenever a draw
    falls below ``glance_rate_hz`` (seeded by the task: common random numbers), so
    glance_rate_hz moves the moments only where a draw crosses it."""
    record = _synthetic(task)
    rate = task.simulated.spread["glance_rate_hz"].mean  # type: ignore[attr-defined]
    draws = np.random.default_rng([task.seed, task.index, 7]).random(len(record["trials"]))
    for trial, u in zip(record["trials"], draws, strict=True):
        trial["interaction_time_s"] += 2.0 * float(u < rate)
    return record


def test_a_parameter_acting_in_jumps_is_found_by_its_ends(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fit, "run_participant_task", _jumpy)
    result = _fit(_observed(6, 9.0, 0.7), folds=0)
    status = {s.name: s for s in result.identification}
    assert math.isnan(result.stderr["glance_rate_hz"])
    glance = status["glance_rate_hz"]  # a 5 % step crosses no draw, its whole range many
    assert glance.status == "not identified" and glance.reason.startswith("no local slope")
    assert status["teach_guess_s"].reason.startswith(
        "moves no moment: its whole range (simulated at both ends)"
    )


def test_a_parameter_that_moves_no_moment_gets_no_se(synthetic: None) -> None:
    result = _fit(_observed(6, 9.0, 0.7), folds=0)
    status = {s.name: s for s in result.identification}
    # the synthetic participant ignores these: the fit must not give them an SE
    for name in ("teach_guess_s", "confidence_threshold", "glance_rate_hz", "prompt_answer_s"):
        assert status[name].status in ("not identified", "at bound"), status[name]
        assert math.isnan(result.stderr[name])
    assert status["teach_guess_s"].status == "not identified"
    assert "moves no moment" in status["teach_guess_s"].reason
    # the one that moves interaction time is identified, with a finite SE
    assert status["rationality"].identified and math.isfinite(result.stderr["rationality"])


# ------------------------------------------------------------------ the bootstrap
def test_bootstrap_percentile_and_p() -> None:
    null = [float(x) for x in range(1, 20)]  # 1 … 19
    assert bootstrap_p(10.5, null) == pytest.approx((100 * 10 / 19, 10 / 20))
    assert bootstrap_p(100.0, null) == pytest.approx((100.0, 1 / 20))  # never 0
    assert bootstrap_p(0.0, null) == pytest.approx((0.0, 1.0))
    assert all(math.isnan(x) for x in bootstrap_p(1.0, [math.nan]))


def test_j_is_judged_against_studies_simulated_at_the_estimate(synthetic: None) -> None:
    per = _observed(6, 9.0, 0.7)
    result = _fit(per, folds=0)
    v = result.validation
    assert v is not None and v.bootstrap == 9 and len(result.bootstrap_j) == 9
    # fresh participants in every bootstrap study: their J differ
    assert len(set(result.bootstrap_j)) == 9
    assert (v.j_percentile, v.j_p) == bootstrap_p(result.objective, result.bootstrap_j)
    # A study the model cannot make (teaching efficiency far off for everyone, in one
    # condition only): its J lies beyond every bootstrap draw, p at its floor 1/(B+1).
    wrong = per.copy()
    wrong.loc[wrong["condition"] == "gui", "teaching_efficiency"] += 5.0
    bad = _fit(wrong, folds=0, bootstrap=19).validation
    assert bad is not None
    assert bad.j_percentile == 100.0 and bad.j_p == pytest.approx(1 / 20)
    assert not bad.passed and bad.failures[0].startswith("in-sample J")
    # With 9 studies p cannot fall to 0.05: such a validation cannot pass, and says why.
    assert v.failures[0].startswith("only 9 bootstrap studies: p cannot fall below 0.1")


# ------------------------------------------------------------------ held-out folds
def test_folds_cover_every_participant_once() -> None:
    codes = [f"P{i:02d}" for i in range(1, 8)]
    splits = folds(codes, 3, seed=4)
    tests = [c for _, test in splits for c in test]
    assert sorted(tests) == codes and len(splits) == 3
    for train, test in splits:
        assert not set(train) & set(test) and sorted(train + test) == codes
        assert len(test) in (2, 3)
    assert folds(codes, 3, seed=4) == splits and folds(codes, 3, seed=5) != splits
    # at most half the participants: every held-out part has 2 (its SDs and SEs exist)
    assert sorted(len(t) for _, t in folds(codes, 99, 0)) == [2, 2, 3]


def test_heldout_j_is_computed_on_the_heldout_participants(synthetic: None) -> None:
    per = _observed(6, 9.0, 0.7)
    result = _fit(per, folds=3)
    assert len(result.folds) == 3 and len(result.heldout) == 3
    size = 6
    for (train, test, simulated), row in zip(
        result.folds, result.heldout.itertuples(index=False), strict=True
    ):
        assert row.test == ", ".join(test)
        assert not set(train) & set(test)

        def j(codes: list[str], simulated: pd.DataFrame = simulated) -> float:
            obs = floor_se(moments(per[per["participant"].isin(codes)], ["gui", "ar_haptic"]))
            n = obs["n"].to_numpy(dtype=float)
            se2 = obs["se"].to_numpy(dtype=float) ** 2 * (1 + n / size)
            diff = simulated["value"].to_numpy() - obs["value"].to_numpy()
            return float(np.nansum(diff * diff / se2))

        assert row.heldout_j == pytest.approx(j(test), rel=1e-12)
        assert row.train_j == pytest.approx(j(train), rel=1e-12)
    v = result.validation
    assert v is not None and v.folds == 3
    assert v.heldout_j == pytest.approx(result.heldout["heldout_j"].mean())
    # the directions: the synthetic model has AR+haptic faster and teaching better, as
    # demo-quick's plan says, in every simulated study
    rates = {(d.text, d.measure): d.rate for d in v.directions}
    assert rates[("ar_haptic < gui", "interaction_time_s")] >= DIRECTION_RATE
    assert rates[("ar_haptic > gui", "teaching_efficiency")] >= DIRECTION_RATE


# ------------------------------------------------------------------ budget
def test_the_default_budget_is_fifty_per_parameter_and_the_plan_counts_every_stage() -> None:
    assert default_budget(9) == 450
    plan = FitPlan.of(
        450, 9, 10, FitCache(None), bootstrap=39, observed=10, folds=5, fold_budget=90
    )
    assert plan.studies == 450 + 1 + 9 + 18 + 39 + 5 * 91
    assert plan.participants == (450 + 1 + 9 + 18) * 10 + 39 * 10 + 5 * 91 * 10
    assert "bootstrap 39 × 10" in plan.describe(2)
    assert "whole-range checks, for flat parameters only 18 × 10" in plan.describe(2)


# ------------------------------------------------------------------ reports lead with it
def _validation(**changes: Any) -> Validation:
    fields: dict[str, Any] = dict(
        moments=20,
        j=18.0,
        j_p=0.4,
        j_percentile=60.0,
        bootstrap=39,
        heldout_j=21.0,
        heldout_p=0.3,
        heldout_percentile=70.0,
        folds=5,
        directions=(Direction("ar_haptic < gui", "interaction_time_s", 0.9, True),),
    )
    fields.update(changes)
    return Validation(**fields)


def test_the_first_line_says_passed_failed_or_none() -> None:
    assert headline(_validation(), "x").startswith("Model validation: passed — in-sample J = 18.0")
    failed = headline(
        _validation(
            heldout_p=0.01,
            directions=(Direction("ar_haptic < gui", "interaction_time_s", 0.4, True),),
        ),
        "x",
        power=True,
    )
    assert failed.startswith("Model validation: FAILED — held-out J = 21.0 has bootstrap p")
    assert "ar_haptic < gui on interaction_time_s: 40%" in failed
    assert failed.endswith("the power of this model, not of a study of people.")
    none = headline(None, "no --params file", power=True)
    assert none.startswith("Model validation: NONE — no --params file")
    assert "\n" not in failed + none


def test_a_params_file_carries_its_validation_to_simulate(tmp_path: Path) -> None:
    path = tmp_path / "params.yaml"
    write_sim_params(
        path,
        dict(QUICK.simulated_participant),
        protocol_id="demo-quick",
        fit={"validation": _validation(j_p=0.01).to_json()},
    )
    found, source = read_validation(path)
    assert found == _validation(j_p=0.01) and source == str(path)
    assert not found.passed
    # none: no file, or a file from before validation existed
    assert read_validation(None)[0] is None and "no --params file" in read_validation(None)[1]
    old = tmp_path / "old.yaml"
    write_sim_params(old, dict(QUICK.simulated_participant), protocol_id="demo-quick", fit={})
    missing, why = read_validation(old)
    assert missing is None and "records no validation" in why
    # the same file simulated on another protocol: its validation judged demo-quick's robot
    # and tasks, so under mullen2021 there is none, and the line says where it was made
    same = read_validation(path, "demo-quick")
    assert same[0] == found
    elsewhere, why = read_validation(path, "mullen2021")
    assert elsewhere is None
    assert "fitted on protocol 'demo-quick', where its validation failed" in why
    assert headline(elsewhere, why, power=True).startswith("Model validation: NONE — ")


def test_fit_md_opens_with_the_validation(synthetic: None, tmp_path: Path) -> None:
    result = _fit(_observed(6, 9.0, 0.7), folds=2, bootstrap=19, budget=4)
    path = write_fit_report(result, tmp_path, study="synthetic", budget=12, wall_s=1.0)
    lines = path.read_text().splitlines()
    assert lines[0] == headline(result.validation, "the fit ran no validation")
    assert lines[0].startswith(("Model validation: passed", "Model validation: FAILED"))
    assert lines[2].startswith("# Fit of the simulated participant")
    text = path.read_text()
    assert "## Validation" in text and "Held-out J" in text and "## Held-out folds" in text
    # the parameters table says why a parameter has no SE
    assert "| teach_guess_s |" in text and "moves no moment" in text
    # a bootstrap of 19 can reach p = 0.05; one of 9 cannot, and the first line says so
    assert result.validation is not None
    small = dataclasses.replace(
        result, validation=dataclasses.replace(result.validation, bootstrap=9)
    )
    first = write_fit_report(small, tmp_path / "s", study="s", budget=12, wall_s=1.0)
    assert first.read_text().startswith("Model validation: FAILED — only 9 bootstrap studies")

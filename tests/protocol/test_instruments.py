"""The bundled questionnaire instruments: their published scoring, by hand, and a protocol that
names them (validation, loading, the simulated participant's answers)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from labkit.cli import app
from labkit.errors import StudyError
from labkit.protocol.instrument import check_answers, instrument_items, load_instrument
from labkit.protocol.instruments.godspeed import GODSPEED
from labkit.protocol.instruments.nasa_tlx import NASA_TLX, SUBSCALES
from labkit.protocol.instruments.sus import SUS
from labkit.protocol.model import bundled_protocol, load_protocol, validate_protocol
from labkit.protocol.questionnaire import ResponseFormat

runner = CliRunner()


def _sus(*answers: int) -> dict[str, int]:
    return {f"sus_{i}": x for i, x in enumerate(answers, 1)}


def test_sus_is_scored_as_brooke_1996_describes() -> None:
    # Odd items: x - 1; even items: 5 - x; the sum times 2.5.
    # 4,2,5,1,4,2,5,1,4,2 -> odd (3+4+3+4+3) + even (3+4+3+4+3) = 34 -> 85.
    assert SUS.score(_sus(4, 2, 5, 1, 4, 2, 5, 1, 4, 2)) == {"sus": 85.0}
    assert SUS.score(_sus(*[3] * 10)) == {"sus": 50.0}  # every item neutral
    assert SUS.score(_sus(5, 1, 5, 1, 5, 1, 5, 1, 5, 1)) == {"sus": 100.0}
    assert SUS.score(_sus(1, 5, 1, 5, 1, 5, 1, 5, 1, 5)) == {"sus": 0.0}
    # 2,4,3,3,... : odd 1+2+2+2+2 = 9, even 1+2+2+2+2 = 9 -> 18 * 2.5 = 45.
    assert SUS.score(_sus(2, 4, 3, 3, 3, 3, 3, 3, 3, 3)) == {"sus": 45.0}
    assert [i.reverse for i in instrument_items(SUS)] == [False, True] * 5


def test_raw_tlx_is_the_mean_of_its_six_subscales() -> None:
    ratings = dict(zip(SUBSCALES, [70, 20, 55, 30, 65, 40], strict=True))
    scores = NASA_TLX.score({f"nasa_tlx_{s}": r for s, r in ratings.items()})
    assert scores["nasa_tlx"] == pytest.approx(280 / 6)  # 46.67
    assert scores["nasa_tlx_performance"] == 30.0
    assert list(scores) == ["nasa_tlx", *(f"nasa_tlx_{s}" for s in SUBSCALES)]
    formats = {i.id: i.response for i in instrument_items(NASA_TLX)}
    assert formats["nasa_tlx_performance"] == ResponseFormat(0, 100, 5, ("Perfect", "Failure"))
    assert formats["nasa_tlx_effort"] == ResponseFormat(0, 100, 5, ("Very low", "Very high"))
    assert all(f is not None and len(f.values) == 21 for f in formats.values())
    # No alpha for a single item, nor for the composite; each says why.
    assert not any(score.alpha for score in NASA_TLX.scores)
    assert all(score.note for score in NASA_TLX.scores)


def test_godspeed_scales_are_the_means_of_their_items() -> None:
    assert [s.id for s in GODSPEED.scales] == [
        "godspeed_anthropomorphism",
        "godspeed_animacy",
        "godspeed_likeability",
        "godspeed_perceived_intelligence",
        "godspeed_perceived_safety",
    ]
    assert [len(s.items) for s in GODSPEED.scales] == [5, 6, 5, 5, 3]
    answers = {item.id: 3 for item in instrument_items(GODSPEED)}
    answers.update(
        {
            "godspeed_animacy_1": 5,
            "godspeed_animacy_2": 4,  # (5 + 4 + 3 * 4) / 6 = 3.5
            "godspeed_perceived_safety_1": 1,  # (1 + 2 + 3) / 3 = 2
            "godspeed_perceived_safety_2": 2,
        }
    )
    scores = GODSPEED.score(answers)
    assert scores["godspeed_animacy"] == pytest.approx(3.5)
    assert scores["godspeed_perceived_safety"] == pytest.approx(2.0)
    assert scores["godspeed_likeability"] == 3.0
    assert all(score.alpha for score in GODSPEED.scores)
    [first] = GODSPEED.scales[0].items[:1]
    assert first.response == ResponseFormat(1, 5, 1, ("Fake", "Natural"))


def test_answers_off_the_format_or_incomplete_are_refused_in_words() -> None:
    answers = {f"nasa_tlx_{s}": 50 for s in SUBSCALES}
    with pytest.raises(
        StudyError,
        match=r"'nasa_tlx_mental' \(nasa_tlx\) must be 0 \(Very low\) "
        r"to 100 \(Very high\) in steps of 5; got 33",
    ):
        check_answers(NASA_TLX, {**answers, "nasa_tlx_mental": 33})
    with pytest.raises(StudyError, match="the sus answers lack items sus_10"):
        SUS.score({f"sus_{i}": 3 for i in range(1, 10)})
    with pytest.raises(StudyError, match=r"must be 1 .* to 5 .*; got True"):
        check_answers(SUS, {**_sus(*[3] * 10), "sus_4": True})
    with pytest.raises(StudyError, match="a multiple of the step"):
        ResponseFormat(0, 100, 7)


def _protocol(tmp_path: Path, **questionnaire: object) -> Path:
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data["questionnaire"].update(questionnaire)
    path = tmp_path / "with-instruments.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return path


def test_a_protocol_names_instruments_beside_its_own_scales(tmp_path: Path) -> None:
    path = _protocol(tmp_path, instruments=["nasa_tlx", "sus", "godspeed"])
    assert validate_protocol(path) == []
    questionnaire = load_protocol(path).questionnaire
    own = questionnaire.items
    asked = questionnaire.asked_items()
    assert asked[: len(own)] == own  # the protocol's own items first, unchanged
    assert [i.id for i in asked[len(own) :]][:7] == [
        *(f"nasa_tlx_{s}" for s in SUBSCALES),
        "sus_1",
    ]
    assert len(asked) == len(own) + 6 + 10 + 24
    assert questionnaire.format_of(own[0]) == ResponseFormat(
        1, questionnaire.points, 1, questionnaire.anchors
    )
    assert [i.id for i in questionnaire.instruments] == ["nasa_tlx", "sus", "godspeed"]


def test_instruments_alone_make_a_questionnaire(tmp_path: Path) -> None:
    assert validate_protocol(_protocol(tmp_path, scales=[], instruments=["sus"])) == []
    [problem] = validate_protocol(_protocol(tmp_path, scales=[]))
    assert problem.key_path == "questionnaire.scales"
    assert problem.message == "the questionnaire asks nothing"


def test_an_uninstalled_instrument_is_refused_with_the_package_to_install(tmp_path: Path) -> None:
    path = _protocol(
        tmp_path,
        instruments=["sus", "nasa_tlx_weighted"],
        plugin_packages={"nasa_tlx_weighted": "labkit-instrument-tlx"},
    )
    result = runner.invoke(app, ["protocol", "validate", str(path)])
    assert result.exit_code == 2
    assert "questionnaire.instruments[1]: no installed package provides the instrument " in (
        result.output
    )
    assert "install it with `pip install labkit-instrument-tlx`" in result.output
    bare = _protocol(tmp_path, instruments=["attrakdiff"])
    [problem] = validate_protocol(bare)
    assert problem.message.endswith(
        "install a package providing entry point labkit.instruments:attrakdiff"
    )


def test_a_scale_reusing_an_instruments_id_is_refused(tmp_path: Path) -> None:
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data["questionnaire"]["instruments"] = ["sus"]
    data["questionnaire"]["scales"][0]["id"] = "sus"
    path = tmp_path / "clash.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    [problem] = validate_protocol(path)
    assert problem.key_path == "questionnaire.instruments[0]"
    assert "reuse ids of the instrument 'sus'" in problem.message


def test_a_plan_measure_no_package_provides_is_refused(tmp_path: Path) -> None:
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data["analysis"]["measures"].append("cues_per_minute_x")
    data["analysis"]["plugin_packages"] = {"cues_per_minute_x": "labkit-plugin-cues"}
    path = tmp_path / "measure.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    [problem] = validate_protocol(path)
    assert problem.key_path.startswith("analysis.measures[")
    assert problem.message == (
        "no installed package provides the measure 'cues_per_minute_x'; "
        "install it with `pip install labkit-plugin-cues`"
    )


def test_the_builtins_load_through_the_registry() -> None:
    for name, instrument in (("nasa_tlx", NASA_TLX), ("sus", SUS), ("godspeed", GODSPEED)):
        assert load_instrument(name) is instrument
        assert instrument.citation and instrument.name


def test_the_simulated_participant_answers_each_item_on_its_own_format(tmp_path: Path) -> None:
    from labkit.sim.participant import SimulatedParticipant

    protocol = load_protocol(_protocol(tmp_path, instruments=["nasa_tlx", "godspeed"]))
    sim = SimulatedParticipant.from_protocol(protocol, participant_index=0, seed=5)
    condition = protocol.conditions[0]
    sim.begin_trial(protocol.tasks[0], condition)
    tlx = set()
    for item in protocol.questionnaire.asked_items():
        answer = sim.answer(item, condition.id)
        assert protocol.questionnaire.format_of(item).accepts(answer), (item.id, answer)
        if item.id.startswith("nasa_tlx_"):
            tlx.add(answer)
    assert tlx and all(a % 5 == 0 for a in tlx) and max(tlx) > 7  # on 0..100, not 1..7

"""The questionnaire model: five scales, 3-4 items each, reverse-coded scoring."""

from __future__ import annotations

import pytest

from labkit.errors import StudyError
from labkit.protocol.model import bundled_protocol, load_protocol

Q = load_protocol(bundled_protocol("mullen2021")).questionnaire


def test_five_scales_of_three_to_four_items_some_reversed() -> None:
    assert [s.id for s in Q.scales] == ["intent", "prompt", "teaching", "reveal", "prefer"]
    for scale in Q.scales:
        assert 3 <= len(scale.items) <= 4
        assert any(i.reverse for i in scale.items) and not all(i.reverse for i in scale.items)
    assert Q.points == 7 and Q.comment_prompt


def test_reverse_items_score_reversed_and_scales_average() -> None:
    answers = {i.id: (2 if i.reverse else 6) for i in Q.items}
    assert all(Q.score(i.id, answers[i.id]) == 6 for i in Q.items)
    assert Q.scale_scores(answers) == {s.id: 6.0 for s in Q.scales}


@pytest.mark.parametrize("bad", [0, 8, 3.5, True, "4"])
def test_answers_outside_the_scale_are_refused(bad: object) -> None:
    with pytest.raises(StudyError, match="integer from 1 to 7"):
        Q.check_answer("intent_1", bad)  # type: ignore[arg-type]


def test_unknown_item_is_refused() -> None:
    with pytest.raises(StudyError, match="no item 'nope'"):
        Q.score("nope", 3)

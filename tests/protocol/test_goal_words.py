"""The goal in words, as the experimenter's terminal says it before a trial (issue 25, 1).

The words come from the goal's protocol ``description`` when it has one, else from its name and
geometry. Each geometric claim is checked here against the protocol's numbers directly: the
robot's base frame has x away from the base, y to its left, z up (``joystick``: "left stick
right: toward -y").
"""

from __future__ import annotations

import pytest
import yaml

from labkit.errors import ProtocolError
from labkit.protocol.goal_words import goal_words
from labkit.protocol.model import bundled_protocol, parse_protocol

MULLEN_TEXT = bundled_protocol("mullen2021").read_text("utf-8")


def test_the_words_follow_the_geometry() -> None:
    protocol = parse_protocol(MULLEN_TEXT)
    placing = protocol.task("placing")
    # The true goal, back bottom (upright), at [0.45, -0.65, 0.19] from the start [0.307, 0, 0.48].
    words = goal_words(placing)
    assert words.startswith("Back bottom (upright): ")
    assert "0.14 m forward" in words and "0.65 m right" in words and "0.29 m down" in words
    assert words.endswith("held as at the start")  # upright: the start's orientation
    assert goal_words(placing, "back_bottom_side").endswith(
        "turned 90° from the start's orientation"
    )
    avoiding = protocol.task("avoiding")
    for way, said in (
        ("right", "passes right of the obstacle"),
        ("left", "passes left of the obstacle"),
        ("above", "passes above the obstacle"),
        ("through", "passes through the obstacle's opening"),
    ):
        assert said in goal_words(avoiding, way), way


def test_a_goals_description_is_what_the_experimenter_reads() -> None:
    data = yaml.safe_load(MULLEN_TEXT)
    goal = next(g for g in data["tasks"][0]["goals"] if g["id"] == "back_bottom_upright")
    goal["description"] = "back shelf, bottom, upright"
    protocol = parse_protocol(yaml.safe_dump(data, sort_keys=False))
    assert (
        goal_words(protocol.task("placing")) == "Back bottom (upright): back shelf, bottom, upright"
    )
    goal["description"] = ""
    with pytest.raises(ProtocolError, match="description"):
        parse_protocol(yaml.safe_dump(data, sort_keys=False))

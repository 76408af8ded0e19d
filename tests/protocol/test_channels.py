"""The channel registry and its schemas."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from labkit import channels as ch
from labkit.errors import RecordError

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("topic", sorted(ch.CHANNELS))
def test_every_schema_is_a_valid_named_versioned_2020_12_schema(topic: str) -> None:
    c = ch.CHANNELS[topic]
    schema = ch.schema_for(topic)
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["title"] == c.schema_name
    assert schema["$id"] == f"urn:labkit:schema:{c.schema_name}:{schema['version']}"
    # Every top-level field is documented (its unit lives in the description).
    for name, field in schema["properties"].items():
        if c.schema_name.startswith("labkit."):
            assert field.get("description"), f"{c.schema_name}.{name} has no description"


def test_readme_lists_every_topic() -> None:
    readme = (REPO / "data_schema" / "README.md").read_text()
    for topic, c in ch.CHANNELS.items():
        assert f"`{topic}`" in readme and f"`{c.schema_name}`" in readme


def test_validate_accepts_numpy_and_rejects_wrong_payloads() -> None:
    ch.validate_message(
        ch.ASSISTANCE,
        {"tick": 0, "a_h": np.zeros(3), "a_r": np.ones(3), "a": np.ones(3) * 0.4, "alpha": 0.4},
    )
    with pytest.raises(ch.MessageValidationError, match="alpha"):
        ch.validate_message(
            ch.ASSISTANCE, {"tick": 0, "a_h": [0], "a_r": [0], "a": [0], "alpha": 1.5}
        )
    with pytest.raises(ch.MessageValidationError, match="Additional properties"):
        ch.validate_message(
            ch.CRITICALITY, {"tick": 0, "C": 0.0, "sigma": 1.0, "critical": False, "x": 1}
        )
    with pytest.raises(ch.UnknownTopicError, match="/nope"):
        ch.validate_message("/nope", {})


def test_required_topics_follow_the_condition_channels() -> None:
    assert ch.required_topics([]) == ch.CORE_TOPICS
    assert ch.PROMPT in ch.required_topics(["gui"])
    everything = ch.required_topics(["gui", "ar", "haptic"])
    assert everything == ch.CORE_TOPICS | {
        ch.GUI_STATE,
        ch.AR_SCENE,
        ch.TF,
        ch.AR_RENDERED,
        ch.AR_CALIBRATION,
    }
    with pytest.raises(RecordError, match="unknown feedback channel"):
        ch.required_topics(["smell"])


def test_scene_update_schema_accepts_a_goal_marker() -> None:
    pose = {
        "position": {"x": 0.1, "y": 0.2, "z": 0.3},
        "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
    }
    entity = {
        "timestamp": {"sec": 1, "nsec": 5},
        "frame_id": "world",
        "id": "goal/0",
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": False,
        "metadata": [{"key": "belief", "value": "0.5"}],
        "arrows": [],
        "cubes": [],
        "spheres": [
            {
                "pose": pose,
                "size": {"x": 0.02, "y": 0.02, "z": 0.02},
                "color": {"r": 1, "g": 0.5, "b": 0, "a": 0.5},
            }
        ],
        "cylinders": [],
        "lines": [],
        "triangles": [],
        "texts": [],
        "models": [],
    }
    ch.validate_message(ch.AR_SCENE, {"deletions": [], "entities": [entity]})
    assert json.dumps(ch.schema_for(ch.AR_SCENE))  # serialisable

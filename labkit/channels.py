"""The channel registry: every MCAP topic labkit records, its schema, rate and producer.

One place says what a trial file may contain. Each :class:`Channel` names its topic, the JSON
Schema (draft 2020-12) of its messages (``data_schema/NAME.json``, found by
:mod:`labkit.bundled` in a checkout and in an installed wheel), the nominal rate, and which part
of labkit writes it. The recorder embeds the schemas in every file; tests call
:func:`validate_message` on every payload they produce.

Examples
--------
>>> CHANNELS[BELIEF].schema_name
'labkit.Belief'
>>> schema_for(BELIEF)["title"]
'labkit.Belief'
>>> validate_message(CRITICALITY, {"tick": 3, "C": 0.02, "sigma": 0.01, "critical": True})
>>> sorted(required_topics(["ar", "haptic"]) - required_topics([]))
['/ar/calibration', '/ar/rendered', '/ar/scene', '/tf']
"""

from __future__ import annotations

import functools
import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import orjson

from labkit import bundled
from labkit.errors import RecordError

__all__ = [
    "AR_CALIBRATION",
    "AR_RENDERED",
    "AR_SCENE",
    "ASSISTANCE",
    "BELIEF",
    "CHANNELS",
    "CLOCK_ANCHOR",
    "CONDITION_TOPICS",
    "CONTROL_TICK",
    "CORE_TOPICS",
    "CRITICALITY",
    "DEVICE_STATUS",
    "DISTRACTOR_FRAME",
    "DISTRACTOR_SCORE",
    "GUI_STATE",
    "JOYSTICK",
    "PROMPT",
    "ROBOT_STATE",
    "TF",
    "TRIAL_EVENTS",
    "WRISTBAND_FRAMES",
    "Channel",
    "MessageValidationError",
    "UnknownTopicError",
    "channel",
    "required_topics",
    "schema_bytes",
    "schema_for",
    "validate_message",
]

ROBOT_STATE = "/robot/state"
JOYSTICK = "/joystick"
BELIEF = "/autonomy/belief"
ASSISTANCE = "/autonomy/assistance"
CRITICALITY = "/autonomy/criticality"
PROMPT = "/autonomy/prompt"
AR_SCENE = "/ar/scene"
AR_RENDERED = "/ar/rendered"
AR_CALIBRATION = "/ar/calibration"
TF = "/tf"
GUI_STATE = "/gui/state"
DISTRACTOR_FRAME = "/distractor/frame"
DISTRACTOR_SCORE = "/distractor/score"
TRIAL_EVENTS = "/trial/events"
DEVICE_STATUS = "/device/status"
CLOCK_ANCHOR = "/clock/anchor"
CONTROL_TICK = "/control/tick"
WRISTBAND_FRAMES = "/wristband/frames"


class UnknownTopicError(RecordError, KeyError):
    """A topic that is not in :data:`CHANNELS`."""

    def __str__(self) -> str:  # KeyError would print the repr of its argument
        return str(self.args[0])


class MessageValidationError(RecordError, ValueError):
    """A payload that does not validate against its channel's schema."""


@dataclass(frozen=True)
class Channel:
    """One recorded topic.

    Attributes
    ----------
    topic : str
        MCAP topic, e.g. ``/autonomy/belief``.
    schema_name : str
        Schema name embedded in the file (``labkit.Belief``, ``foxglove.SceneUpdate``).
    rate : str
        Nominal rate, for people: ``"control"`` = once per control tick, ``"frame"`` = once per
        distractor frame, or ``"event"`` = when something happens.
    producer : str
        The labkit part that writes it.
    event_driven : bool
        True when a trial may legitimately hold no message on it (the audit then only checks
        the channel is declared).
    """

    topic: str
    schema_name: str
    rate: str
    producer: str
    event_driven: bool = False

    @property
    def schema(self) -> dict[str, Any]:
        """The JSON Schema as a dict (a fresh copy; mutate freely)."""
        return json.loads(schema_bytes(self.schema_name))

    @property
    def schema_version(self) -> int:
        """The schema's ``version``."""
        return int(_schema_dict(self.schema_name)["version"])


CHANNELS: dict[str, Channel] = {
    c.topic: c
    for c in (
        Channel(ROBOT_STATE, "labkit.RobotState", "control", "labkit.study (robot backend)"),
        Channel(JOYSTICK, "labkit.Joystick", "control", "labkit.study (joystick driver)"),
        Channel(BELIEF, "labkit.Belief", "control", "labkit.autonomy via labkit.study"),
        Channel(ASSISTANCE, "labkit.Assistance", "control", "labkit.autonomy via labkit.study"),
        Channel(CRITICALITY, "labkit.Criticality", "control", "labkit.autonomy via labkit.study"),
        Channel(PROMPT, "labkit.Prompt", "event", "labkit.feedback (haptic decision)", True),
        Channel(AR_SCENE, "foxglove.SceneUpdate", "control", "labkit.feedback (AR channel)"),
        Channel(
            TF,
            "foxglove.FrameTransform",
            "frame",
            "labkit.feedback (AR channel); labkit.live (calibration)",
        ),
        Channel(AR_RENDERED, "labkit.ARRendered", "event", "labkit.live (headset echo)", True),
        Channel(AR_CALIBRATION, "labkit.ARCalibration", "event", "labkit.live (calibration)", True),
        Channel(GUI_STATE, "labkit.GuiState", "control", "labkit.feedback (GUI channel)"),
        Channel(DISTRACTOR_FRAME, "labkit.DistractorFrame", "frame", "labkit.devices.distractor"),
        Channel(
            DISTRACTOR_SCORE, "labkit.DistractorScore", "event", "labkit.devices.distractor", True
        ),
        Channel(TRIAL_EVENTS, "labkit.TrialEvent", "event", "labkit.study (trial runner)"),
        Channel(
            DEVICE_STATUS, "labkit.DeviceStatus", "event", "labkit.devices (every driver)", True
        ),
        Channel(CLOCK_ANCHOR, "labkit.ClockAnchor", "event", "labkit.study (session clock)"),
        Channel(CONTROL_TICK, "labkit.ControlTick", "control", "labkit.study (scheduler)"),
        Channel(
            WRISTBAND_FRAMES,
            "labkit.WristbandFrame",
            "event",
            "labkit.devices.wristband_serial",
            True,
        ),
    )
}

#: Topics every trial must contain, whatever its condition. The prompt decisions are among them
#: because they are recorded in every condition (``delivered: false`` without a haptic channel).
CORE_TOPICS: frozenset[str] = frozenset(
    {
        ROBOT_STATE,
        JOYSTICK,
        BELIEF,
        ASSISTANCE,
        CRITICALITY,
        PROMPT,
        TRIAL_EVENTS,
        CLOCK_ANCHOR,
        CONTROL_TICK,
    }
)

#: Extra topics a protocol feedback channel (``conditions[].channels``) requires. The haptic
#: channel adds none: its decisions are on :data:`PROMPT` in every condition.
CONDITION_TOPICS: dict[str, frozenset[str]] = {
    "gui": frozenset({GUI_STATE}),
    "ar": frozenset({AR_SCENE, TF, AR_RENDERED, AR_CALIBRATION}),
    "haptic": frozenset(),
}


def required_topics(feedback_channels: Iterable[str]) -> frozenset[str]:
    """Topics a trial of a condition with these feedback channels must contain.

    Parameters
    ----------
    feedback_channels : iterable of str
        The condition's channels from the protocol, e.g. ``["ar", "haptic"]``.

    Raises
    ------
    RecordError
        For a feedback channel this mapping does not know.
    """
    topics = set(CORE_TOPICS)
    for name in feedback_channels:
        if name not in CONDITION_TOPICS:
            known = ", ".join(sorted(CONDITION_TOPICS))
            raise RecordError(f"unknown feedback channel {name!r}; expected one of {known}")
        topics |= CONDITION_TOPICS[name]
    return frozenset(topics)


def channel(topic: str) -> Channel:
    """The :class:`Channel` of ``topic``; :class:`UnknownTopicError` when there is none."""
    try:
        return CHANNELS[topic]
    except KeyError:
        known = ", ".join(sorted(CHANNELS))
        raise UnknownTopicError(
            f"no channel {topic!r} in labkit.channels; known topics: {known}"
        ) from None


@functools.cache
def schema_bytes(schema_name: str) -> bytes:
    """The schema's JSON text as embedded in MCAP files (``data_schema/NAME.json``)."""
    path = bundled.schema_file(schema_name)
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise RecordError(
            f"schema {schema_name!r} not found at {path}; is the labkit installation complete?"
        ) from None


@functools.cache
def _schema_dict(schema_name: str) -> dict[str, Any]:
    return json.loads(schema_bytes(schema_name))


def schema_for(topic: str) -> dict[str, Any]:
    """The JSON Schema of ``topic``'s messages, as a dict (a fresh copy)."""
    return channel(topic).schema


@functools.cache
def _validator(schema_name: str) -> Any:
    import jsonschema  # only tests and audits validate; keep recording imports light

    schema = _schema_dict(schema_name)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def validate_message(topic: str, payload: Mapping[str, Any]) -> None:
    """Check ``payload`` against ``topic``'s schema, as it would be recorded.

    The payload is first encoded and decoded the way the recorder does (orjson, numpy arrays
    allowed), so numpy values validate exactly as their JSON does.

    Raises
    ------
    UnknownTopicError
        For a topic not in :data:`CHANNELS`.
    MessageValidationError
        Listing every violation with its path in the payload.
    """
    ch = channel(topic)
    as_recorded = orjson.loads(orjson.dumps(payload, option=orjson.OPT_SERIALIZE_NUMPY))
    errors = sorted(_validator(ch.schema_name).iter_errors(as_recorded), key=lambda e: e.path)
    if errors:
        lines = "; ".join(
            f"{'/'.join(map(str, e.path)) or '(root)'}: {e.message}" for e in errors[:10]
        )
        raise MessageValidationError(
            f"{topic} payload does not match {ch.schema_name} v{ch.schema_version}: {lines}; "
            f"see data_schema/{ch.schema_name}.json"
        )

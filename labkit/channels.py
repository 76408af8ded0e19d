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
from labkit.compiled_schema import Check, compile_schema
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
    "plugin_topics",
    "register_plugin_topics",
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
    schema_package : str
        For a plugin's topic: the importable package whose folder holds ``SCHEMA_NAME.json``
        (``"labkit_plugin_audio"``). Empty for labkit's own topics (``data_schema/``).
    """

    topic: str
    schema_name: str
    rate: str
    producer: str
    event_driven: bool = False
    schema_package: str = ""

    @property
    def schema(self) -> dict[str, Any]:
        """The JSON Schema as a dict (a fresh copy; mutate freely)."""
        return json.loads(schema_bytes(self.schema_name, self.schema_package))

    @property
    def schema_version(self) -> int:
        """The schema's ``version``."""
        return int(_schema_dict(self.schema_name, self.schema_package)["version"])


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


# The topics of the plugin feedback channels loaded in this process (topic → Channel), and each
# plugin channel's topics (channel id → topics), filled by register_plugin_topics.
_PLUGIN_CHANNELS: dict[str, Channel] = {}
_PLUGIN_CONDITION_TOPICS: dict[str, frozenset[str]] = {}


def register_plugin_topics(channel_id: str, channels: Iterable[Channel]) -> None:
    """Add a plugin feedback channel's own topics to the registry (idempotent).

    :func:`labkit.feedback.stack.channel_type` calls this when it loads a plugin channel, so
    the recorder can declare its topics, :func:`validate_message` check them and the audit
    require the non-event-driven ones of a condition that enables the channel.

    Raises
    ------
    RecordError
        A topic that is one of labkit's own, or that another plugin channel already declared
        differently.
    """
    specs = tuple(channels)
    for spec in specs:
        if spec.topic in CHANNELS:
            raise RecordError(
                f"the plugin channel {channel_id!r} declares {spec.topic}, one of labkit's own "
                f"topics; give it a topic of its own (e.g. /{channel_id}/...)"
            )
        known = _PLUGIN_CHANNELS.get(spec.topic)
        if known is not None and known != spec:
            raise RecordError(
                f"the plugin channel {channel_id!r} declares {spec.topic} as {spec}, but it is "
                f"already declared as {known}; two plugins cannot share a topic"
            )
    for spec in specs:
        _PLUGIN_CHANNELS[spec.topic] = spec
    _PLUGIN_CONDITION_TOPICS[channel_id] = frozenset(spec.topic for spec in specs)


def plugin_topics(feedback_channels: Iterable[str]) -> tuple[str, ...]:
    """The registered plugin topics of these feedback channels: channel by channel, each
    channel's sorted by topic."""
    return tuple(
        topic
        for name in feedback_channels
        for topic in sorted(_PLUGIN_CONDITION_TOPICS.get(name, ()))
    )


def required_topics(feedback_channels: Iterable[str]) -> frozenset[str]:
    """Topics a trial of a condition with these feedback channels must contain.

    Parameters
    ----------
    feedback_channels : iterable of str
        The condition's channels from the protocol, e.g. ``["ar", "haptic"]``; a plugin
        channel's topics count once :func:`register_plugin_topics` has been called for it.

    Raises
    ------
    RecordError
        For a feedback channel this registry does not know.
    """
    topics = set(CORE_TOPICS)
    for name in feedback_channels:
        extra = CONDITION_TOPICS.get(name, _PLUGIN_CONDITION_TOPICS.get(name))
        if extra is None:
            known = ", ".join(sorted({*CONDITION_TOPICS, *_PLUGIN_CONDITION_TOPICS}))
            raise RecordError(
                f"unknown feedback channel {name!r}; expected one of {known} (a plugin "
                f"channel's topics are known once labkit.feedback.channel_type loads it)"
            )
        topics |= extra
    return frozenset(topics)


def channel(topic: str) -> Channel:
    """The :class:`Channel` of ``topic``; :class:`UnknownTopicError` when there is none."""
    found = CHANNELS.get(topic) or _PLUGIN_CHANNELS.get(topic)
    if found is None:
        known = ", ".join(sorted({*CHANNELS, *_PLUGIN_CHANNELS}))
        raise UnknownTopicError(f"no channel {topic!r} in labkit.channels; known topics: {known}")
    return found


@functools.cache
def schema_bytes(schema_name: str, package: str = "") -> bytes:
    """The schema's JSON text as embedded in MCAP files.

    ``data_schema/NAME.json`` for labkit's own schemas; ``NAME.json`` in the folder of the
    importable ``package`` for a plugin's (see :attr:`Channel.schema_package`).
    """
    if package:
        import importlib.resources

        try:
            return (importlib.resources.files(package) / f"{schema_name}.json").read_bytes()
        except (ModuleNotFoundError, FileNotFoundError) as error:
            raise RecordError(
                f"schema {schema_name!r} of the plugin package {package!r} not found "
                f"({error}); the plugin must ship {schema_name}.json inside its package"
            ) from None
    path = bundled.schema_file(schema_name)
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise RecordError(
            f"schema {schema_name!r} not found at {path}; is the labkit installation complete?"
        ) from None


@functools.cache
def _schema_dict(schema_name: str, package: str = "") -> dict[str, Any]:
    return json.loads(schema_bytes(schema_name, package))


def schema_for(topic: str) -> dict[str, Any]:
    """The JSON Schema of ``topic``'s messages, as a dict (a fresh copy)."""
    return channel(topic).schema


@functools.cache
def _validator(schema_name: str, package: str = "") -> Any:
    import jsonschema  # only tests and audits validate; keep recording imports light

    schema = _schema_dict(schema_name, package)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@functools.cache
def _compiled_check(schema_name: str, package: str = "") -> Check | None:
    """The schema compiled once (:mod:`labkit.compiled_schema`), or ``None`` when it uses a
    keyword only jsonschema checks."""
    return compile_schema(_schema_dict(schema_name, package))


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
    validator = _validator(ch.schema_name, ch.schema_package)  # (checks the schema, once)
    # The compiled check answers "valid" in microseconds; jsonschema, which walks the schema
    # anew for each message, then only describes what is wrong with an invalid one.
    check = _compiled_check(ch.schema_name, ch.schema_package)
    if check is not None and check(as_recorded):
        return
    errors = sorted(validator.iter_errors(as_recorded), key=lambda e: e.path)
    if errors:
        lines = "; ".join(
            f"{'/'.join(map(str, e.path)) or '(root)'}: {e.message}" for e in errors[:10]
        )
        raise MessageValidationError(
            f"{topic} payload does not match {ch.schema_name} v{ch.schema_version}: {lines}; "
            f"see {ch.schema_package or 'data_schema'}/{ch.schema_name}.json"
        )

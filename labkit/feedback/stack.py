"""A condition as a stack of feedback channels, and the channels there are.

The channels are the ``labkit.channels`` plugins (:mod:`labkit.plugins`): labkit's own ``gui``,
``ar`` and ``haptic`` are entry points of labkit's ``pyproject.toml``, a plugin package's are
entry points of its own, and :func:`channel_type` loads either by id, lazily (a condition's
stack imports only its channels' modules). :data:`CHANNEL_TYPES` is the same registry as a
read-only mapping. Loading a plugin channel registers its own topics with
:mod:`labkit.channels`, so the recorder can declare them (:func:`recorded_topics`) and the
audit require them.

Examples
--------
>>> stack = FeedbackStack.from_ids(["ar", "haptic"])
>>> stack.ids, stack.delivers_prompts
(('ar', 'haptic'), True)
>>> FeedbackStack.from_ids([]).ids
()
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from typing import TYPE_CHECKING

from labkit import plugins
from labkit.channels import CHANNELS, plugin_topics, register_plugin_topics
from labkit.errors import LabkitError
from labkit.feedback.channel import FeedbackChannel, FeedbackContext, FeedbackError

if TYPE_CHECKING:
    import numpy as np

    from labkit.autonomy import Tick
    from labkit.devices.views import HapticCue

__all__ = ["CHANNEL_TYPES", "FeedbackStack", "channel_type", "recorded_topics"]


def channel_type(channel_id: str) -> type[FeedbackChannel]:
    """The class of feedback channel ``channel_id`` (a ``labkit.channels`` entry point).

    The entry point must name a :class:`FeedbackChannel` subclass whose ``id`` is its name;
    its :attr:`~FeedbackChannel.topics` are registered with :mod:`labkit.channels`.

    Raises
    ------
    FeedbackError
        No installed package provides the channel (the message says what to install), its
        module fails to import, or it is not a channel with that id.
    """
    try:
        cls = plugins.load("channels", channel_id)
    except plugins.MissingPluginError:
        known = ", ".join(plugins.names("channels"))
        raise FeedbackError(
            f"unknown feedback channel {channel_id!r}; expected one of {known} "
            f"({plugins.install_hint('channels', channel_id)})"
        ) from None
    except plugins.PluginLoadError as error:
        raise FeedbackError(str(error)) from None
    if not (isinstance(cls, type) and issubclass(cls, FeedbackChannel)) or (
        getattr(cls, "id", None) != channel_id
    ):
        raise FeedbackError(
            f"the labkit.channels entry point {channel_id!r} names {cls!r}; expected a "
            f"FeedbackChannel subclass with id = {channel_id!r}; fix the plugin's entry point"
        )
    if cls.topics:
        try:
            register_plugin_topics(channel_id, cls.topics)
        except LabkitError as error:
            raise FeedbackError(str(error)) from None
    return cls


def recorded_topics(channel_ids: Iterable[str]) -> tuple[str, ...]:
    """The topics a trial file of a condition with these channels declares: labkit's own, in
    :data:`~labkit.channels.CHANNELS` order, then its plugin channels' own topics."""
    ids = tuple(channel_ids)
    for cid in ids:
        channel_type(cid)
    return (*CHANNELS, *plugin_topics(ids))


class _ChannelTypes(Mapping[str, type[FeedbackChannel]]):
    """The installed channels as a read-only mapping id → class (loaded when looked up)."""

    def __getitem__(self, channel_id: str) -> type[FeedbackChannel]:
        if channel_id not in plugins.names("channels"):
            raise KeyError(channel_id)
        return channel_type(channel_id)

    def __iter__(self) -> Iterator[str]:
        return iter(plugins.names("channels"))

    def __len__(self) -> int:
        return len(plugins.names("channels"))


#: Every installed feedback channel: id → class (the ids a protocol's ``conditions[].channels``
#: may use), from the ``labkit.channels`` entry points.
CHANNEL_TYPES: Mapping[str, type[FeedbackChannel]] = _ChannelTypes()


class FeedbackStack:
    """The channels of one condition, run in the protocol's order.

    Parameters
    ----------
    channels : iterable of FeedbackChannel
        The condition's channels (at most one per id).
    """

    def __init__(self, channels: Iterable[FeedbackChannel]) -> None:
        self.channels: tuple[FeedbackChannel, ...] = tuple(channels)
        ids = [c.id for c in self.channels]
        if len(set(ids)) != len(ids):
            raise FeedbackError(f"a condition enables each channel at most once; got {ids}")
        self._by_id: Mapping[str, FeedbackChannel] = {c.id: c for c in self.channels}

    @classmethod
    def from_ids(cls, channel_ids: Iterable[str]) -> FeedbackStack:
        """Build the stack of a condition from its channel ids (``condition.channels``)."""
        return cls(channel_type(cid)() for cid in channel_ids)

    @property
    def ids(self) -> tuple[str, ...]:
        """The ids of the enabled channels, in order."""
        return tuple(c.id for c in self.channels)

    @property
    def delivers_prompts(self) -> bool:
        """Whether some channel of this condition delivers prompts to the participant."""
        return any(c.delivers_prompts for c in self.channels)

    @property
    def alerts(self) -> bool:
        """Whether some channel of this condition alerts the participant at critical states."""
        return any(c.alerts for c in self.channels)

    def last_cue(self) -> HapticCue | None:
        """The latest prompt cue any prompt-delivering channel played this trial, or None."""
        cues = [c.last_cue for c in self.channels if c.delivers_prompts and c.last_cue is not None]
        return max(cues, key=lambda cue: cue.onset_s) if cues else None

    def get(self, channel_id: str) -> FeedbackChannel | None:
        """The enabled channel ``channel_id``, or None when the condition does not enable it."""
        return self._by_id.get(channel_id)

    def __iter__(self) -> Iterator[FeedbackChannel]:
        return iter(self.channels)

    def __len__(self) -> int:
        return len(self.channels)

    def start(self, ctx: FeedbackContext) -> None:
        """Start every channel."""
        for c in self.channels:
            c.start(ctx)

    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
        """Give every channel the tick (the trial loop binds the channels' methods instead)."""
        for c in self.channels:
            c.on_tick(index, tick, state, t_ns)

    def stop(self) -> None:
        """Stop every channel, even when one of them fails (the first error is re-raised)."""
        first: BaseException | None = None
        for c in self.channels:
            try:
                c.stop()
            except BaseException as error:  # stop the others first, then report
                first = first or error
        if first is not None:
            raise first

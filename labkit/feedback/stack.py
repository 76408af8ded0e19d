"""A condition as a stack of feedback channels, and the list of the channels there are.

:data:`CHANNEL_TYPES` is written out here (channel id → class), rather than filled by the
channel modules registering themselves on import: the channels import the interface in
:mod:`labkit.feedback.channel`, and this module imports the channels, so the imports run one
way only.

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
from types import MappingProxyType
from typing import TYPE_CHECKING

from labkit.feedback.ar import ARChannel
from labkit.feedback.channel import FeedbackChannel, FeedbackContext, FeedbackError
from labkit.feedback.gui import GuiChannel
from labkit.feedback.haptic import HapticChannel

if TYPE_CHECKING:
    import numpy as np

    from labkit.autonomy import Tick

__all__ = ["CHANNEL_TYPES", "FeedbackStack"]

#: Every feedback channel: id → class (the ids a protocol's ``conditions[].channels`` may use).
CHANNEL_TYPES: Mapping[str, type[FeedbackChannel]] = MappingProxyType(
    {cls.id: cls for cls in (GuiChannel, ARChannel, HapticChannel)}
)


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
        chans = []
        for cid in channel_ids:
            try:
                chans.append(CHANNEL_TYPES[cid]())
            except KeyError:
                known = ", ".join(sorted(CHANNEL_TYPES))
                raise FeedbackError(
                    f"unknown feedback channel {cid!r}; expected one of {known}"
                ) from None
        return cls(chans)

    @property
    def ids(self) -> tuple[str, ...]:
        """The ids of the enabled channels, in order."""
        return tuple(c.id for c in self.channels)

    @property
    def delivers_prompts(self) -> bool:
        """Whether some channel of this condition delivers prompts to the participant."""
        return any(c.delivers_prompts for c in self.channels)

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

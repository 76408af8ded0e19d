"""The ``audio`` feedback channel: each prompt as a short sequence of tones (an earcon).

When the inference chooses a prompt (:attr:`labkit.autonomy.Tick.prompt`, a critical tick past
the refractory period), the channel asks its speaker to play the prompt's earcon
(:func:`earcon`) and records the request on its own topic :data:`AUDIO_CUE`. Once the sound
starts (the speaker's latency later) the cue becomes :attr:`AudioChannel.last_cue`, which the
simulated participant hears wherever it is looking and answers after its reaction time, as it
does a haptic cue.

What labkit asks of a channel plugin, and how this one answers (docs/plugins.md):

* given: a :class:`~labkit.feedback.channel.FeedbackContext` at :meth:`AudioChannel.start`
  (the task's prompt ids and response pairs, the recorder's ``write``, the trial's start) and
  every tick's inference at :meth:`AudioChannel.on_tick`;
* records: one message on ``/audio/cue`` per cue (schema ``labkit_plugin_audio.AudioCue``,
  in this package), event-driven: a trial without a critical state plays none;
* perceived: ``delivers_prompts`` (the prompt log marks its decisions delivered),
  ``alerts`` (the participant expects to be called, so glances at the robot less often:
  ``glance_rate_with_alerts_hz``), and ``last_cue``; it does not show the belief.

Examples
--------
>>> earcon("up_down")
(880.0, 440.0)
>>> AUDIO_CUE.topic, AUDIO_CUE.schema_package
('/audio/cue', 'labkit_plugin_audio')
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from labkit.channels import Channel
from labkit.devices.views import HapticCue
from labkit.feedback.channel import FeedbackChannel, FeedbackContext, FeedbackError
from labkit_plugin_audio.speaker import SimulatedSpeaker, Speaker

if TYPE_CHECKING:
    from labkit.autonomy import Tick

__all__ = ["AUDIO_CUE", "EARCONS", "AudioChannel", "earcon"]

#: The channel's own topic: one message per cue played.
AUDIO_CUE = Channel(
    "/audio/cue",
    "labkit_plugin_audio.AudioCue",
    "event",
    "labkit-plugin-audio (audio channel)",
    event_driven=True,
    schema_package="labkit_plugin_audio",
)

#: Each prompt's tones, Hz, played one after the other: falling for up/down, rising for
#: left/right, a rising triad for the circular sweep.
EARCONS: dict[str, tuple[float, ...]] = {
    "up_down": (880.0, 440.0),
    "left_right": (523.25, 659.25),
    "circular": (440.0, 554.37, 659.25),
}


def earcon(prompt_id: str) -> tuple[float, ...]:
    """The tones (Hz) of prompt ``prompt_id``; :class:`FeedbackError` for a prompt it lacks."""
    try:
        return EARCONS[prompt_id]
    except KeyError:
        raise FeedbackError(
            f"the audio channel has no earcon for prompt {prompt_id!r}; expected one of "
            f"{', '.join(EARCONS)}; add one to labkit_plugin_audio.channel.EARCONS"
        ) from None


class AudioChannel(FeedbackChannel):
    """Plays each prompt's earcon on a speaker and records it on ``/audio/cue``."""

    id = "audio"
    delivers_prompts = True
    alerts = True
    topics: ClassVar[tuple[Channel, ...]] = (AUDIO_CUE,)
    #: How long a cue sounds, seconds.
    cue_s: ClassVar[float] = 0.6

    def __init__(self, speaker: Speaker | None = None) -> None:
        # labkit builds channels with no arguments: a dry run plays on the simulated twin.
        self.speaker: Speaker = speaker if speaker is not None else SimulatedSpeaker()
        self._ctx: FeedbackContext | None = None
        self._seq = 0
        self._pending: tuple[HapticCue, int] | None = None
        self.last_cue = None

    def start(self, ctx: FeedbackContext) -> None:
        for pid in ctx.prompt_ids:
            earcon(pid)  # refuse a task with a prompt it cannot play before the first tick
        self._ctx = ctx
        self._seq = 0
        self._pending = None
        self.last_cue = None
        self.speaker.connect()

    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
        if tick.prompt is not None:
            self._play(index, int(tick.prompt), t_ns)
        if self._pending is not None and t_ns >= self._pending[1]:
            self.last_cue = self._pending[0]  # it sounds now: the participant can hear it
            self._pending = None

    def _play(self, index: int, u: int, t_ns: int) -> None:
        ctx = self._ctx
        if ctx is None:
            raise FeedbackError("the audio channel got a tick before start(); start it first")
        prompt_id = ctx.prompt_ids[u]
        tones = earcon(prompt_id)
        onset_ns = self.speaker.play(tones, self.cue_s, t_ns)
        cue = HapticCue(
            prompt_id,
            np.asarray(ctx.prompt_responses[u], dtype=float),
            onset_s=(onset_ns - ctx.start_ns) / 1e9,
            duration_s=self.cue_s,
        )
        ctx.write(
            AUDIO_CUE.topic,
            t_ns,
            {
                "tick": index,
                "seq": self._seq,
                "prompt_id": prompt_id,
                "prompt_index": u,
                "tones_hz": list(tones),
                "duration_s": self.cue_s,
                "onset_ns": onset_ns,
            },
        )
        self._seq += 1
        self._pending = (cue, onset_ns)

    def stop(self) -> None:
        self.speaker.stop()
        self.speaker.close()
        self._pending = None

"""labkit-plugin-audio: an ``audio`` prompt channel for labkit, and the template for plugins.

The package provides one feedback channel, :class:`~labkit_plugin_audio.channel.AudioChannel`,
registered under the entry point ``labkit.channels:audio`` (see ``pyproject.toml``). A protocol
condition with ``channels: [audio]`` then plays each prompt as a pair of tones on a speaker,
records every cue on its own topic ``/audio/cue`` (schema
``labkit_plugin_audio.AudioCue.json`` in this package) and lets the simulated participant hear
the cue wherever it looks.
"""

from labkit_plugin_audio.channel import AUDIO_CUE, AudioChannel, earcon
from labkit_plugin_audio.speaker import SimulatedSpeaker, Speaker, SpeakerError

__all__ = [
    "AUDIO_CUE",
    "AudioChannel",
    "SimulatedSpeaker",
    "Speaker",
    "SpeakerError",
    "earcon",
]

__version__ = "0.1.0"

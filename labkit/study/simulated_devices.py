"""Which of a person's perception devices a session would only simulate, and what they miss.

A simulated twin is fine for a dry run, but in a person's session a twin of a device the
participant must perceive leaves them without a condition's feedback: with the simulated
headset (no ``--live`` page) the AR conditions show the participant only the game, and with the
simulated wristband (``--wristband sim``) the haptic prompts go nowhere. So a person's session
refuses such a twin (``labkit devices check`` and the checks before ``session run`` mark it not
ready) unless the experimenter allows it explicitly (``--allow-simulated ar,haptic``); an
allowed twin is recorded as a deviation from the protocol in the ledger, and
``labkit session status`` counts it and ``labkit audit`` warns of it.

The simulated robot is not refused: the participant's screen shows it (its robot view), so a
lab can pilot the whole study before the arm is booked.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from labkit.errors import StudyError
from labkit.protocol.model import Protocol
from labkit.record.audit import ALLOWED_TWIN_MARK

__all__ = [
    "ALLOW_SIMULATED_MARK",
    "PERCEIVED_CHANNELS",
    "SimulatedPerception",
    "parse_allow_simulated",
    "simulated_perception",
]

#: The channels whose device a participant must perceive: the headset (AR), the wristband.
PERCEIVED_CHANNELS = ("ar", "haptic")
#: How a ledger deviation about an allowed twin begins (after ``[code] ``); audit finds it so.
ALLOW_SIMULATED_MARK = ALLOWED_TWIN_MARK

_DEVICE = {"ar": "AR headset", "haptic": "wristband"}
_MISSES = {
    "ar": "sees no overlay of the inferred goals, only the game on the screen",
    "haptic": "feels no squeeze and no prompt pattern",
}
_FIX = {
    "ar": "serve the headset page with --live [HOST:]PORT and connect the headset",
    "haptic": "give the wristband's serial port with --wristband PORT",
}


@dataclass(frozen=True)
class SimulatedPerception:
    """One perceived channel a session would drive only through its simulated twin.

    Attributes
    ----------
    channel : str
        ``ar`` or ``haptic``.
    conditions : tuple of str
        The protocol's conditions (names) that use the channel.
    allowed : bool
        The experimenter allowed the twin (``--allow-simulated``).
    """

    channel: str
    conditions: tuple[str, ...]
    allowed: bool

    @property
    def device(self) -> str:
        """The device's name as ``devices check`` lists it."""
        return _DEVICE[self.channel]

    @property
    def missed(self) -> str:
        """What the participant will miss, in words."""
        return f"in {', '.join(self.conditions)} the participant {_MISSES[self.channel]}"

    def detail(self) -> str:
        """The devices check's detail: what is missed, and how to fix it or that it is allowed."""
        if self.allowed:
            return (
                f"simulated twin, allowed by {ALLOW_SIMULATED_MARK} {self.channel} (recorded as "
                f"a deviation): {self.missed}"
            )
        return (
            f"simulated twin: {self.missed}; {_FIX[self.channel]}, or run with "
            f"{ALLOW_SIMULATED_MARK} {self.channel} (recorded as a deviation)"
        )


def parse_allow_simulated(given: str | Sequence[str] | None) -> frozenset[str]:
    """``--allow-simulated ar,haptic`` as a set of channels; a clear error for anything else.

    The option may be given more than once (``--allow-simulated ar --allow-simulated haptic``,
    as each device's hint suggests one): the channels of every one count.

    >>> sorted(parse_allow_simulated(["haptic", "ar"]))
    ['ar', 'haptic']
    """
    if not given:
        return frozenset()
    text = given if isinstance(given, str) else ",".join(given)
    channels = {part.strip() for part in text.split(",") if part.strip()}
    unknown = sorted(channels - set(PERCEIVED_CHANNELS))
    if unknown or not channels:
        raise StudyError(
            f"--allow-simulated takes {' and/or '.join(PERCEIVED_CHANNELS)}, comma-separated "
            f"(e.g. --allow-simulated ar,haptic); got {text!r}"
        )
    return frozenset(channels)


def simulated_perception(
    protocol: Protocol,
    *,
    participant: str,
    live: bool,
    wristband: str,
    allow: frozenset[str] = frozenset(),
) -> tuple[SimulatedPerception, ...]:
    """The perceived channels that a person's session would only simulate (none for ``sim``).

    ``live``: a live server serves the headset page (the participant can see the overlay once
    the headset connects); ``wristband``: ``sim`` or a serial port.
    """
    if participant != "human":
        return ()
    simulated = {"ar": not live, "haptic": wristband == "sim"}
    found = []
    for channel in PERCEIVED_CHANNELS:
        conditions = tuple(c.name for c in protocol.conditions if c.has(channel))
        if conditions and simulated[channel]:
            found.append(SimulatedPerception(channel, conditions, channel in allow))
    return tuple(found)

"""The wristband's pattern table, as the firmware plays it.

The table is ``firmware/patterns.json``, the one source of truth from which the firmware's C
tables are generated and which labkit reads (:func:`labkit.bundled.pattern_table_file`; a wheel
carries it): host and device cannot drift, and a non-editable install still knows the patterns.
The firmware reports the table's CRC-16 in ``HELLO``; :attr:`PatternTable.crc_hex` is the same
number for this file.

A ``PLAY`` of pattern p with ``squeeze_ms`` and ``pattern_ms`` plays, from its start (the
firmware's first millisecond tick after it accepted the command, so that every edge falls on
its 1 ms grid):

* tighten for :math:`s = \\min(\\text{squeeze\\_ms}, s_{max})` if p squeezes (else :math:`s = 0`),
* p's steps rescaled to :math:`L` = ``pattern_ms`` (or the nominal length :math:`N` when 0):
  step k runs from :math:`s + \\lfloor t_k L / N \\rfloor` to the next step's start,
  each vibrotactor it lists at duty :math:`P/9` (power :math:`P`),
* release for :math:`s`, then ``DONE`` at :math:`2s + L`.

Examples
--------
>>> table = PatternTable.load()
>>> [p.name for p in table.patterns.values()][:4]
['off', 'up_down', 'left_right', 'circular']
>>> tl = table.timeline("up_down", squeeze_ms=1000, pattern_ms=0)
>>> tl.end_ms, tl.on("tighten"), tl.on("m0")[:2]
(5500, [(0, 1000)], [(1000, 2000), (2500, 2750)])
"""

from __future__ import annotations

import binascii
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from labkit import bundled
from labkit.errors import DeviceError

__all__ = ["Pattern", "PatternTable", "Timeline", "duty_of_power"]

#: Output names in timelines and emulator traces: vibrotactors m0..m5, then the H-bridge pins.
OUTPUTS = ("m0", "m1", "m2", "m3", "m4", "m5", "tighten", "loosen")


def duty_of_power(power: int, power_max: int = 9) -> float:
    """Vibrotactor duty of ``power``: :math:`d = P / P_{max}`, linear, in [0, 1].

    The firmware rounds it to per mille (``round(1000 P / 9)``).

    >>> duty_of_power(9), round(duty_of_power(3), 3)
    (1.0, 0.333)
    """
    if not 0 <= power <= power_max:
        raise DeviceError(f"wristband power must be 0..{power_max}, got {power}")
    return power / power_max


@dataclass(frozen=True, slots=True)
class Pattern:
    """One pattern: an optional squeeze around steps ``(start_ms, motors)`` of nominal length."""

    name: str
    squeeze: bool
    description: str
    steps: tuple[tuple[int, frozenset[int]], ...]
    nominal_ms: int


@dataclass(frozen=True, slots=True)
class Timeline:
    """When each output is on during one ``PLAY``, ms from the pattern's start.

    Attributes
    ----------
    intervals : dict of str to list of (int, int)
        Output name (:data:`OUTPUTS`) → ``[(on_ms, off_ms), ...]``, merged where they touch.
    end_ms : int
        When the device reports ``DONE``, ms.
    """

    intervals: dict[str, list[tuple[int, int]]]
    end_ms: int

    def on(self, output: str) -> list[tuple[int, int]]:
        """The ``(on_ms, off_ms)`` intervals of ``output``."""
        return self.intervals.get(output, [])


class PatternTable:
    """The pattern table (limits and patterns) read from the JSON file."""

    def __init__(self, raw: bytes, source: str) -> None:
        try:
            data: dict[str, Any] = json.loads(raw)
            self.version = int(data["version"])
            self.motors = int(data["motors"])
            self.power_max = int(data["power_max"])
            self.squeeze_max_on_ms = int(data["squeeze_max_on_ms"])
            self.pattern_max_ms = int(data["pattern_max_ms"])
            self.heartbeat_timeout_ms = int(data["heartbeat_timeout_ms"])
            self.bad_frame_burst = int(data["bad_frame_burst"])
            patterns: dict[str, Pattern] = {}
            for p in data["patterns"]:
                steps, start = [], 0
                for step in p["steps"]:
                    steps.append((start, frozenset(int(m) for m in step["on"])))
                    start += int(step["ms"])
                patterns[p["name"]] = Pattern(
                    p["name"], bool(p["squeeze"]), p.get("description", ""), tuple(steps), start
                )
        except (ValueError, KeyError, TypeError) as error:
            raise DeviceError(
                f"{source}: not a wristband pattern table ({error}); "
                "restore it from firmware/patterns.json"
            ) from error
        self.patterns = patterns
        self.source = source
        #: CRC-16/CCITT-FALSE of the file's bytes, as the firmware reports it in HELLO.
        self.crc_hex = f"{binascii.crc_hqx(raw, 0xFFFF):04X}"

    @classmethod
    def load(cls, path: str | Path | None = None) -> PatternTable:
        """The bundled table (the firmware's ``patterns.json``), or the one at ``path``."""
        path = bundled.pattern_table_file() if path is None else Path(path)
        return cls(path.read_bytes(), str(path))

    def pattern(self, name: str) -> Pattern:
        """The pattern called ``name``; a :class:`DeviceError` naming the known ones if none."""
        try:
            return self.patterns[name]
        except KeyError:
            raise DeviceError(
                f"no wristband pattern {name!r}; the table has {', '.join(self.patterns)}"
            ) from None

    def check_command(self, name: str, power: int, squeeze_ms: int, pattern_ms: int) -> None:
        """Raise a :class:`DeviceError` unless the firmware would accept this ``PLAY``."""
        self.pattern(name)
        duty_of_power(power, self.power_max)
        if not 0 <= squeeze_ms <= self.squeeze_max_on_ms:
            raise DeviceError(
                f"squeeze must be 0..{self.squeeze_max_on_ms} ms (the squeeze "
                f"motor's hard maximum on-time), got {squeeze_ms} ms"
            )
        if not 0 <= pattern_ms <= self.pattern_max_ms:
            raise DeviceError(
                f"a pattern lasts at most {self.pattern_max_ms} ms, got {pattern_ms} ms"
            )

    def timeline(self, name: str, *, squeeze_ms: int, pattern_ms: int) -> Timeline:
        """The outputs of ``PLAY name`` as the firmware's scheduler plays them (ms)."""
        p = self.pattern(name)
        tight = min(squeeze_ms, self.squeeze_max_on_ms) if p.squeeze else 0
        length = pattern_ms or p.nominal_ms
        intervals: dict[str, list[tuple[int, int]]] = {o: [] for o in OUTPUTS}

        def add(output: str, start: int, end: int) -> None:
            if end <= start:
                return
            spans = intervals[output]
            if spans and spans[-1][1] == start:
                spans[-1] = (spans[-1][0], end)
            else:
                spans.append((start, end))

        add("tighten", 0, tight)
        starts = [
            tight + s * length // p.nominal_ms if p.nominal_ms else tight for s, _ in p.steps
        ] + [tight + length]
        for k, (_, motors) in enumerate(p.steps):
            for m in sorted(motors):
                add(f"m{m}", starts[k], starts[k + 1])
        add("loosen", tight + length, 2 * tight + length)
        return Timeline(intervals, 2 * tight + length)

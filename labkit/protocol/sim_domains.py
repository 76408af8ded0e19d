"""Where each simulated-participant parameter may lie, and the one check of a spread.

A spread (``{mean, sd, min, max}``, :class:`~labkit.protocol.model.SpreadParam`) reaches the
simulated participant from two places: a protocol's ``simulated_participant`` section and a
parameters file (``--params`` / ``--sim-params``, written by ``labkit fit-model``). Both go
through :func:`spread_problem`, so ``protocol validate``, ``simulate``, ``demo`` and
``session run`` refuse the same values with the same line.

A spread is sound when

* ``mean``, ``sd``, ``min`` and ``max`` are finite numbers (no NaN, no infinity),
* ``sd >= 0`` and ``min <= max``,
* ``min`` and ``max`` lie in the parameter's domain (:data:`DOMAINS`), and
* ``min <= mean <= max``, so the mean lies in the domain too.

The domains are what the model can mean, not what people do: a decision interval is a
positive number of seconds (at 0 the participant would decide on every tick), rates and the
other durations are at least 0 (0 Hz: it never glances; 0 s: it reacts at once), fractions and
probabilities lie in [0, 1], and every upper bound is far beyond any person (a glance a minute
long) but keeps the numbers finite in the model's arithmetic.

Examples
--------
>>> spread_problem("decision_interval_s", {"mean": 0.0, "sd": 0.0, "min": 0.0, "max": 0.0})
SpreadProblem(field='min', value=0.0, expected='a decision interval in seconds, in (0, 5]')
>>> spread_problem("rationality", {"mean": 12.0, "sd": 3.0, "min": 4.0, "max": 25.0}) is None
True
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

__all__ = ["DOMAINS", "Domain", "SpreadProblem", "spread_problem"]

_KEYS = ("mean", "sd", "min", "max")


@dataclass(frozen=True, slots=True)
class Domain:
    """The values a parameter may take: ``low`` (excluded when ``low_open``) to ``high``."""

    what: str
    low: float
    high: float
    low_open: bool = False

    def contains(self, value: float) -> bool:
        """Whether ``value`` lies in the domain."""
        above = value > self.low if self.low_open else value >= self.low
        return above and value <= self.high

    def describe(self) -> str:
        """The domain in words and interval notation, e.g. ``a rate in Hz, in [0, 10]``."""
        return f"{self.what}, in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}]"


def _seconds(high: float, what: str = "a duration in seconds") -> Domain:
    return Domain(what, 0.0, high)


#: Every parameter of :class:`labkit.sim.params.ParticipantParams` and where it may lie.
DOMAINS: Mapping[str, Domain] = {
    "decision_interval_s": Domain("a decision interval in seconds", 0.0, 5.0, low_open=True),
    "reaction_time_s": _seconds(10.0),
    "rationality": Domain("a Boltzmann inverse temperature", 0.0, 1000.0),
    "deflection": Domain("a fraction of full stick deflection", 0.0, 1.0, low_open=True),
    "glance_rate_hz": Domain("a rate in Hz", 0.0, 10.0),
    "glance_rate_with_alerts_hz": Domain("a rate in Hz", 0.0, 10.0),
    "glance_duration_s": _seconds(60.0),
    "gui_reading_delay_s": _seconds(60.0),
    "confidence_threshold": Domain("a belief (probability)", 0.0, 1.0),
    "teach_guess_s": _seconds(600.0),
    "prompt_answer_s": _seconds(60.0),
    "distractor_skill": Domain("a skill between 0 and 1", 0.0, 1.0),
    "answer_noise_sd": Domain("a standard deviation in scale points", 0.0, 10.0),
    "answer_bias": Domain("a shift in scale points", -10.0, 10.0),
    "teach_effort_s": _seconds(3600.0),
    "first_input_s": _seconds(600.0),
    "bout_s": Domain("a bout length in seconds", 0.0, 60.0, low_open=True),
    "bout_log_sd": Domain("a standard deviation of log bout length", 0.0, 5.0),
    "gap_s": _seconds(60.0),
    "wrong_way_deg": Domain("an angle in degrees", 0.0, 180.0),
    "wrong_way_reaction_s": _seconds(10.0),
    "low_belief_threshold": Domain("a belief (probability)", 0.0, 1.0),
    "prompt_latency_s": _seconds(60.0),
    "direction_noise_rad": Domain("an angle in radians", 0.0, math.pi),
    "single_axis_fraction": Domain("a probability", 0.0, 1.0),
    "wristband_reliance": Domain("a probability", 0.0, 1.0),
    "stall_hazard_hz": Domain("a rate in Hz", 0.0, 10.0),
    "stall_hazard_wristband_hz": Domain("a rate in Hz", 0.0, 10.0),
    "stall_patience_s": Domain("a wait in seconds", 0.0, 600.0, low_open=True),
    "wrong_way_hazard_hz": Domain("a rate in Hz", 0.0, 10.0),
    "gui_alert_latency_s": _seconds(60.0),
    "answer_bout_s": Domain("a bout length in seconds", 0.0, 60.0, low_open=True),
    "answer_repeat": Domain("a probability", 0.0, 1.0),
    "answer_gap_s": Domain("a gap in seconds", 0.0, 60.0),
    "ar_belief_threshold": Domain("a belief (probability)", 0.0, 1.0),
    "low_bar_hazard_hz": Domain("a rate in Hz", 0.0, 10.0),
}


@dataclass(frozen=True, slots=True)
class SpreadProblem:
    """What is wrong with one spread: the ``field`` (mean, sd, min or max), its value, and
    what was expected instead."""

    field: str
    value: object
    expected: str

    def message(self, name: str) -> str:
        """One line: ``simulated_participant.NAME.FIELD is VALUE; expected ...``."""
        return (
            f"simulated_participant.{name}.{self.field} is {self.value!r}; expected {self.expected}"
        )


def spread_problem(name: str, entry: Mapping[str, object]) -> SpreadProblem | None:
    """The first problem of parameter ``name``'s spread ``entry``, or ``None`` if it is sound.

    ``entry`` maps ``mean``, ``sd``, ``min`` and ``max`` to numbers (YAML may give them as
    strings such as ``"1e300"``; those are read as numbers). The checks run in the order of the
    module docstring, so the line names the most basic fault.

    Raises
    ------
    KeyError
        ``name`` is not a parameter of the model (callers check the names first).
    """
    domain = DOMAINS[name]
    values: dict[str, float] = {}
    for key in _KEYS:
        raw = entry.get(key)
        number = _number(raw)
        if number is None or not math.isfinite(number):
            return SpreadProblem(key, raw, "a finite number")
        values[key] = number
    mean, sd, lo, hi = (values[k] for k in _KEYS)
    if sd < 0:
        return SpreadProblem("sd", sd, "a standard deviation >= 0")
    if lo > hi:
        return SpreadProblem("min", lo, f"min <= max ({hi:g})")
    for key in ("min", "max"):
        if not domain.contains(values[key]):
            return SpreadProblem(key, values[key], domain.describe())
    if not lo <= mean <= hi:
        return SpreadProblem("mean", mean, f"a mean inside its own [min, max] = [{lo:g}, {hi:g}]")
    return None


def _number(raw: object) -> float | None:
    if isinstance(raw, bool):
        return None
    if isinstance(raw, int | float):
        return float(raw)
    if isinstance(raw, str):
        try:
            return float(raw)
        except ValueError:
            return None
    return None

"""One simulated participant's parameters, drawn from the protocol's per-participant spread."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, fields
from typing import Any

import numpy as np

from labkit.errors import SimError

__all__ = ["NEED_DRIVEN", "ParticipantParams"]

#: The need-driven participant's parameters (:mod:`labkit.sim.need_driven`): a protocol gives
#: all of them (its participant is then need-driven) or none.
NEED_DRIVEN = (
    "first_input_s",
    "bout_s",
    "bout_log_sd",
    "gap_s",
    "wrong_way_deg",
    "wrong_way_reaction_s",
    "low_belief_threshold",
    "prompt_latency_s",
    "direction_noise_rad",
    "single_axis_fraction",
    "wristband_reliance",
    "stall_hazard_hz",
    "stall_hazard_wristband_hz",
    "stall_patience_s",
    "wrong_way_hazard_hz",
    "low_bar_hazard_hz",
)


@dataclass(frozen=True, slots=True)
class ParticipantParams:
    """The parameters of one simulated participant (the protocol documents each one).

    Attributes
    ----------
    decision_interval_s : float
        Seconds between decisions; axes are held in between (human rate: 0.05-0.15 s).
    reaction_time_s : float
        Seconds from perceiving a haptic cue to acting on it.
    rationality : float
        Boltzmann inverse temperature of the joystick direction choice.
    deflection : float
        Fraction of full stick deflection used when steering.
    glance_rate_hz, glance_rate_with_alerts_hz : float
        Glances at the robot per second, without / with an alert channel in the condition.
    glance_duration_s : float
    gui_reading_delay_s : float
        Seconds to take in a change on the GUI.
    confidence_threshold : float
        Belief in the true goal at which it thinks the robot has learned.
    teach_guess_s : float
        Seconds of teaching it guesses are enough when it cannot see the belief.
    prompt_answer_s : float
        Seconds it pushes in the prompted direction.
    distractor_skill : float
        0..1, how closely the cursor tracks the distractor's target.
    answer_noise_sd, answer_bias : float
        Item-level noise and personal shift of questionnaire answers (scale points).
    teach_effort_s : float
        Seconds of teaching on its own initiative it will spend on one trial (bounded
        teaching effort); after that it leaves the rest to the robot, confident or not, and
        only answers prompts. Optional in a protocol: without it the effort is unbounded.
    first_input_s, bout_s, bout_log_sd, gap_s, wrong_way_deg, wrong_way_reaction_s,
    low_belief_threshold, prompt_latency_s, direction_noise_rad, single_axis_fraction,
    wristband_reliance, stall_hazard_hz, stall_hazard_wristband_hz, stall_patience_s,
    wrong_way_hazard_hz, low_bar_hazard_hz : float
        The need-driven participant's (:data:`NEED_DRIVEN`, :mod:`labkit.sim.need_driven`
        documents each with its unit); NaN when the protocol does not give them.
        ``low_bar_hazard_hz`` is drawn last (after ``ar_belief_threshold``), so adding it
        left every other value a generator gives as it was.
    gui_alert_latency_s : float
        The need-driven participant's latency of answering a GUI alert that names a prompt
        (s); optional (NaN: ``gui_reading_delay_s``).
    answer_bout_s : float
        The need-driven participant's median length of a bout answering a haptic prompt (s);
        optional (NaN: ``bout_s``).
    answer_repeat : float
        The need-driven participant's probability of answering a prompt again after an
        answer, once the gap has passed (probability); optional (NaN: never again).
    ar_belief_threshold : float
        The need-driven participant's shown belief in the true goal on the AR overlay below
        which it teaches (belief); optional (NaN: ``low_belief_threshold``).
    answer_gap_s : float
        The need-driven participant's gap before answering a prompt again (s), drawn last;
        optional (NaN: ``gap_s``).
    """

    decision_interval_s: float
    reaction_time_s: float
    rationality: float
    deflection: float
    glance_rate_hz: float
    glance_rate_with_alerts_hz: float
    glance_duration_s: float
    gui_reading_delay_s: float
    confidence_threshold: float
    teach_guess_s: float
    prompt_answer_s: float
    distractor_skill: float
    answer_noise_sd: float
    answer_bias: float
    teach_effort_s: float = math.inf
    first_input_s: float = math.nan
    bout_s: float = math.nan
    bout_log_sd: float = math.nan
    gap_s: float = math.nan
    wrong_way_deg: float = math.nan
    wrong_way_reaction_s: float = math.nan
    low_belief_threshold: float = math.nan
    prompt_latency_s: float = math.nan
    direction_noise_rad: float = math.nan
    single_axis_fraction: float = math.nan
    wristband_reliance: float = math.nan
    stall_hazard_hz: float = math.nan
    stall_hazard_wristband_hz: float = math.nan
    stall_patience_s: float = math.nan
    wrong_way_hazard_hz: float = math.nan
    gui_alert_latency_s: float = math.nan
    answer_bout_s: float = math.nan
    answer_repeat: float = math.nan
    ar_belief_threshold: float = math.nan
    low_bar_hazard_hz: float = math.nan
    answer_gap_s: float = math.nan

    @property
    def need_driven(self) -> bool:
        """Whether these are a need-driven participant's (the protocol gave :data:`NEED_DRIVEN`)."""
        return not math.isnan(self.first_input_s)

    @classmethod
    def draw(cls, spread: Mapping[str, Any], rng: np.random.Generator) -> ParticipantParams:
        """Draw one participant from the protocol's ``simulated_participant`` section.

        Each entry has ``draw(rng)`` (``labkit.protocol.model.SpreadParam``); they are drawn in
        this class's field order, so a participant's values depend only on the generator. A
        parameter with a default (``teach_effort_s``) may be left out; it then keeps its
        default and draws nothing, so the others are drawn as before. The need-driven
        parameters (:data:`NEED_DRIVEN`) come all together or not at all.
        """
        required = [f.name for f in fields(cls) if f.default is MISSING]
        missing = [n for n in required if n not in spread]
        if missing:
            raise SimError(
                f"the protocol's simulated_participant lacks {missing}; it must give {required}"
            )
        given = [n for n in NEED_DRIVEN if n in spread]
        if given and len(given) < len(NEED_DRIVEN):
            lacking = [n for n in NEED_DRIVEN if n not in spread]
            raise SimError(
                f"the protocol's simulated_participant gives {given} of the need-driven "
                f"participant's parameters but lacks {lacking}; give all of them or none"
            )
        return cls(
            **{f.name: float(spread[f.name].draw(rng)) for f in fields(cls) if f.name in spread}
        )

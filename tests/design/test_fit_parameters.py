"""Which parameters ``labkit fit-model`` fits: the simulated participant's own model's.

The need-driven participant (:mod:`labkit.sim.need_driven`) takes no part in the attention
model's glances, guesses and effort caps, so fitting those (as the fit did, 7 of its 11) left
them not identified and the fit meaningless. The fitted set follows the protocol's model.
"""

from __future__ import annotations

import inspect

from labkit.design import fit
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import need_driven
from labkit.sim.params import NEED_DRIVEN

ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
BUNDLED = load_protocol(bundled_protocol("mullen2021"))


def test_a_need_driven_protocol_fits_the_need_driven_participant_s_parameters() -> None:
    names = fit.fitted_names(ORIGINAL)
    assert names == tuple(fit.NEED_DRIVEN_FITTED)
    # none of the attention model's, which this participant does not use
    attention_only = set(fit.FITTED) - set(fit.NEED_DRIVEN_FITTED)
    assert attention_only and not attention_only & set(names)
    source = inspect.getsource(need_driven)
    spreads = ORIGINAL.simulated_participant
    for name in names:
        unit, origin = fit.NEED_DRIVEN_FITTED[name]
        assert unit and origin, name
        spread = spreads[name]
        assert spread.min < spread.mean < spread.max, (name, spread)  # a range to fit in
        # a parameter of this participant: it reads it (the base model's distractor skill
        # is read where it plays the game, labkit.sim.participant)
        reads = f"p.{name}" in source or f"params.{name}" in source
        assert name in NEED_DRIVEN or reads or name == "distractor_skill", name


def test_answering_a_prompt_is_fitted_with_its_unit_and_source() -> None:
    # A prompt's answer (answer_bout_s, answer_repeat) is half the wristband conditions'
    # interaction time: the fit moves it as it moves the bouts of one's own.
    names = fit.fitted_names(ORIGINAL)
    assert {"answer_bout_s", "answer_repeat"} <= set(names)
    assert fit.NEED_DRIVEN_FITTED["answer_bout_s"][0] == "s"
    assert fit.NEED_DRIVEN_FITTED["answer_repeat"][0] == "probability"
    # a protocol without them (optional parameters) does not fit them
    assert not {"answer_bout_s", "answer_repeat"} & set(fit.fitted_names(BUNDLED))


def test_the_attention_model_s_protocol_keeps_its_own_fitted_set() -> None:
    names = fit.fitted_names(BUNDLED)
    assert not set(NEED_DRIVEN) & set(names)
    assert names == tuple(n for n in fit.FITTED if n in BUNDLED.simulated_participant)
    assert {"rationality", "teach_guess_s", "distractor_skill"} <= set(names)

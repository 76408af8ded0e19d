"""The simulated participant: a model of a person teleoperating in the paper's setting.

:class:`SimulatedParticipant` implements the study's participant contract
(:mod:`labkit.study.participant`, without importing it): it perceives a ``ParticipantView`` as
its condition and its attention allow, and acts through :class:`SimJoystick` and
:class:`SimPointer`, the same interfaces as a person's joystick and mouse;
:mod:`labkit.sim.answers` is its questionnaire response model; :class:`ScriptedHands` turns a
scripted input function into joystick readings for calibration (:mod:`labkit.bench.dry_run`
runs either in the real trial loop, in memory).
"""

from labkit.sim.action import SimAction
from labkit.sim.answers import Experience
from labkit.sim.need_driven import NeedDrivenParticipant
from labkit.sim.params import ParticipantParams
from labkit.sim.params_file import (
    FittedParticipants,
    load_sim_params,
    sim_params_factory,
    write_sim_params,
)
from labkit.sim.participant import SimJoystick, SimPointer, SimulatedParticipant
from labkit.sim.scripted import STATE_STICK, ScriptedHands, ScriptedInput

__all__ = [
    "STATE_STICK",
    "Experience",
    "FittedParticipants",
    "NeedDrivenParticipant",
    "ParticipantParams",
    "ScriptedHands",
    "ScriptedInput",
    "SimAction",
    "SimJoystick",
    "SimPointer",
    "SimulatedParticipant",
    "load_sim_params",
    "sim_params_factory",
    "write_sim_params",
]

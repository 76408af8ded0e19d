"""The simulated participant: a model of a person teleoperating in the paper's setting.

:class:`SimulatedParticipant` perceives a :class:`ParticipantView` as its condition and its
attention allow, and acts through :class:`SimJoystick` and :class:`SimPointer`, the same
interfaces as a person's joystick and mouse; :mod:`labkit.sim.answers` is its questionnaire
response model; :mod:`labkit.sim.dry_run` runs the real trial loop
(:mod:`labkit.study.trial_loop`) in memory, with scripted or simulated hands, for calibration and
tests.
"""

from labkit.sim.answers import Experience
from labkit.sim.params import ParticipantParams
from labkit.sim.participant import SimJoystick, SimPointer, SimulatedParticipant
from labkit.sim.view import ParticipantView, SimAction

__all__ = [
    "Experience",
    "ParticipantParams",
    "ParticipantView",
    "SimAction",
    "SimJoystick",
    "SimPointer",
    "SimulatedParticipant",
]

"""The shared-autonomy mathematics of Mullen et al. (2021), §IV: pure, vectorised numpy.

Shapes: state ``s`` (D,), ``goals`` (G, D), ``belief`` (G,), actions (D,) or (K, D),
``prompts`` (U, 2, D). Positions in metres (orientation scaled to metres by the protocol),
velocities in m/s, ``horizon`` and times in seconds. No I/O, no clocks, no randomness.
:mod:`labkit.autonomy.kernel` is the one implementation of the arithmetic, compiled, the same
bits on every CPU; the functions here check their inputs and call it.
"""

from labkit.autonomy._validate import BeliefError, NonFiniteError, ParameterError, ShapeError
from labkit.autonomy.assistance import assistive_action, blend
from labkit.autonomy.belief import update_belief
from labkit.autonomy.criticality import criticality
from labkit.autonomy.model import optimal_actions, q_values
from labkit.autonomy.prompts import information_gain, select_prompt
from labkit.autonomy.shared_autonomy import AutonomyParameters, SharedAutonomy, Tick

__all__ = [
    "AutonomyParameters",
    "BeliefError",
    "NonFiniteError",
    "ParameterError",
    "ShapeError",
    "SharedAutonomy",
    "Tick",
    "assistive_action",
    "blend",
    "criticality",
    "information_gain",
    "optimal_actions",
    "q_values",
    "select_prompt",
    "update_belief",
]

"""labkit: run, record and analyse shared-autonomy human-robot-interaction user studies.

The packages, in the direction of their imports:

* :mod:`labkit.autonomy` — the paper's equations (goal inference, blending, prompts); pure numpy.
* :mod:`labkit.feedback` — what each feedback channel (GUI, AR, haptic) shows.
* :mod:`labkit.devices` — robot, joystick, wristband, AR sink, distractor; each with a twin.
* :mod:`labkit.study` — protocols, counterbalancing, sessions, the real-time trial loop.
* :mod:`labkit.record` — MCAP recordings, the study database, recovery, audit, export, import.
* :mod:`labkit.sim` — the simulated participant.
"""

from labkit.errors import LabkitError

__all__ = ["LabkitError", "__version__"]

__version__ = "0.1.0"

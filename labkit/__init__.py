"""labkit: run, record and analyse shared-autonomy human-robot-interaction user studies.

The packages, from the ground up (each imports only those above it in this list; see
``docs/architecture.md``, enforced by ``tests/test_layers.py``):

* :mod:`labkit.autonomy` — the paper's equations (goal inference, blending, prompts) and
  :mod:`labkit.autonomy.kernel`, their one compiled implementation (the same bits on every CPU).
* :mod:`labkit.protocol` — the protocol model and schema, tasks, questionnaires, the MCAP channels.
* :mod:`labkit.devices` — robot, joystick, wristband, AR sink, distractor; each with a twin.
* :mod:`labkit.feedback` — what each feedback channel (GUI, AR, haptic) shows.
* :mod:`labkit.record` — MCAP recordings, the study database, recovery, audit, export, import.
* :mod:`labkit.live` — the live server for the headset and Foxglove.
* :mod:`labkit.sim` — the simulated participant.
* :mod:`labkit.study` — counterbalancing, sessions, the real-time trial loop.
* :mod:`labkit.preflight` — the checks before a person's session (devices, timing).
* :mod:`labkit.design` — simulated studies, power, the participant model's fit.
* :mod:`labkit.bench`, :mod:`labkit.cli` — benchmarks and the command line.
"""

from labkit.errors import LabkitError

__all__ = ["LabkitError", "__version__"]

__version__ = "0.1.0"

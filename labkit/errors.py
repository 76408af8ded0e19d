"""The errors labkit raises on purpose.

Every error that labkit raises deliberately derives from :class:`LabkitError`, so a caller (and
the CLI) can tell a problem with the user's input or the environment from a bug. Each area of
the platform has its own subclass; areas add finer subclasses in their own modules.

A message says what was expected, what was found, and how to fix it::

    protocol.yaml: tasks[2].goals has 3 entries but belief_prior has 4; give one prior per goal
"""

from __future__ import annotations

__all__ = [
    "AnalysisError",
    "AnalysisInputError",
    "AutonomyError",
    "DeviceError",
    "LabkitError",
    "ProtocolError",
    "RecordError",
    "SafetyError",
    "SimError",
    "StudyError",
    "TrialStateError",
]


class LabkitError(Exception):
    """Root of every error labkit raises on purpose.

    The CLI prints ``str(error)`` and exits with status 2 instead of showing a traceback.
    """


class AutonomyError(LabkitError, ValueError):
    """Bad input to the shared-autonomy mathematics (shape, finiteness, range)."""


class ProtocolError(LabkitError):
    """A study protocol that cannot be loaded or does not validate."""


class RecordError(LabkitError):
    """Reading or writing study data (MCAP files, the study database, exports) failed."""


class DeviceError(LabkitError):
    """A device could not be reached or reported a fault."""


class SafetyError(DeviceError):
    """A safety limit stopped the robot (watchdog, workspace, speed, lost input)."""


class StudyError(LabkitError):
    """The study, participant or session is not in a state that allows the request."""


class TrialStateError(StudyError):
    """A trial transition its current state does not allow (e.g. completing a planned trial)."""


class SimError(LabkitError):
    """Bad parameters for the simulated participant."""


class AnalysisError(LabkitError):
    """The data cannot be analysed as asked (missing columns, too few subjects, ...)."""


class AnalysisInputError(AnalysisError, ValueError):
    """The data given to an analysis function has the wrong shape or content."""

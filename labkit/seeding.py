"""Seeding: one ``numpy.random.Generator`` per component, derived from one recorded seed.

As in Gymnasium, there is no global random state. A session records one integer seed; every
component (the simulated participant, the distractor's target path, a simulated device's
latency) draws from its own generator, derived from that seed and the component's name, so
adding a component never changes the random stream of another.
"""

from __future__ import annotations

import hashlib

import numpy as np

from labkit.errors import LabkitError

__all__ = ["MAX_SEED", "check_seed", "component_rng"]

#: The largest seed: seeds are stored as signed 64-bit integers (SQL BIGINT).
MAX_SEED = 2**63 - 1


def component_rng(seed: int, *names: str | int) -> np.random.Generator:
    """Return the generator of the component ``names`` under the session seed ``seed``.

    Parameters
    ----------
    seed : int
        The session's recorded seed (non-negative).
    *names : str or int
        The component's path, for example ``("participant", "P01", "joystick")``.

    Returns
    -------
    numpy.random.Generator
        A PCG64 generator; the same ``seed`` and ``names`` always give the same stream.

    Examples
    --------
    >>> a = component_rng(7, "sim", "P01").random()
    >>> b = component_rng(7, "sim", "P01").random()
    >>> c = component_rng(7, "sim", "P02").random()
    >>> a == b, a == c
    (True, False)
    """
    if seed < 0:
        raise ValueError(f"seed must be a non-negative integer; got {seed}")
    key = [int.from_bytes(hashlib.sha256(str(n).encode()).digest()[:4], "little") for n in names]
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=key)))


def check_seed(seed: int, what: str = "--seed") -> int:
    """Return ``seed`` when it is a recordable seed (0 to :data:`MAX_SEED`); else raise.

    Examples
    --------
    >>> check_seed(7)
    7
    """

    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
        shown = str(seed) if len(str(seed)) <= 30 else f"{str(seed)[:27]}..."
        raise LabkitError(
            f"{what} must be an integer from 0 to {MAX_SEED} (2^63 - 1: seeds are "
            f"stored as 64-bit integers); got {shown}"
        )
    return seed

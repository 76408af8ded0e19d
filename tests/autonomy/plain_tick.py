"""A plain-Python tick of eqs. 1-8, as an oracle for the compiled one (tests only).

:class:`PlainAutonomy` steps like :class:`~labkit.autonomy.SharedAutonomy` — belief update
only above the deadband, then assistance, blend, criticality and, on a critical tick after the
refractory period, the prompt — but each quantity comes from the straight transcription of the
equations in ``test_autonomy_reference`` (lists of floats, the ``math`` module, Q-values
evaluated as written), with the belief carried in log space and shifted by its maximum at every
update. It shares no code with :mod:`labkit.autonomy.kernel`, so the kernel's closed forms and
its rule for when to shift are checked against the definitions, to within rounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from test_autonomy_reference import (
    ref_a_g,
    ref_a_r,
    ref_criticality,
    ref_information_gain,
    ref_q,
)

from labkit.autonomy.prompts import TIE_TOLERANCE_BITS


@dataclass
class PlainTick:
    belief: np.ndarray
    a_r: np.ndarray
    a: np.ndarray
    criticality: float
    critical: bool
    prompt: int | None
    information_gain: np.ndarray | None
    updated: bool


class PlainAutonomy:
    """The oracle; the same keyword parameters as :class:`~labkit.autonomy.SharedAutonomy`."""

    def __init__(
        self,
        goals,
        *,
        alpha,
        beta,
        horizon,
        max_speed,
        deadband,
        sigma,
        prompts,  # type: ignore[no-untyped-def]
        refractory_s,
        prior=None,
    ) -> None:
        self.goals = np.array(goals, dtype=float)
        self.alpha, self.beta, self.horizon, self.max_speed = alpha, beta, horizon, max_speed
        self.deadband, self.sigma, self.refractory_s = deadband, sigma, refractory_s
        self.prompts = np.array(prompts, dtype=float)
        g = len(self.goals)
        self._prior = [1.0 / g] * g if prior is None else [float(x) for x in prior]
        self._last_prompt_t = -math.inf
        self.reset()

    @property
    def belief(self) -> np.ndarray:
        return self._belief

    def reset(self) -> None:
        self._log_belief = np.array([math.log(b) if b > 0 else -math.inf for b in self._prior])
        self._belief = np.array(self._prior)

    def set_goals(self, targets) -> None:  # type: ignore[no-untyped-def]
        self.goals = np.array(targets, dtype=float)

    def step(self, t: float, s, a_h) -> PlainTick:  # type: ignore[no-untyped-def]
        s, a_h = [float(x) for x in s], [float(x) for x in a_h]
        goals = self.goals.tolist()
        h, v, beta = self.horizon, self.max_speed, self.beta
        updated = math.sqrt(sum(x * x for x in a_h)) > self.deadband
        if updated:
            logs = [
                lb + beta * (ref_q(s, a_h, g, h) - ref_q(s, ref_a_g(s, g, h, v), g, h))
                for lb, g in zip(self._log_belief.tolist(), goals, strict=True)
            ]
            top = max(logs)
            total = sum(math.exp(x - top) for x in logs)
            self._log_belief = np.array([x - top - math.log(total) for x in logs])
            self._belief = np.array([math.exp(x) for x in self._log_belief])
        b = self._belief.tolist()
        a_r = ref_a_r(b, s, goals, h, v)
        a = [(1 - self.alpha) * x + self.alpha * y for x, y in zip(a_h, a_r, strict=True)]
        crit = ref_criticality(b, s, goals, h, v)
        critical = crit > self.sigma
        prompt, gain = None, None
        if critical and t - self._last_prompt_t >= self.refractory_s:
            gains = ref_information_gain(b, s, goals, self.prompts.tolist(), beta, h)
            gain = np.array(gains)
            prompt = next(i for i, x in enumerate(gains) if x >= max(gains) - TIE_TOLERANCE_BITS)
            self._last_prompt_t = t
        return PlainTick(
            self._belief.copy(), np.array(a_r), np.array(a), crit, critical, prompt, gain, updated
        )

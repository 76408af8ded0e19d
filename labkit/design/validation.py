"""Is the fitted simulated participant like the people it was fitted to? The fit's verdict.

Three checks, each against what the model itself would produce (``labkit.design.fit`` runs
them; this module holds the rules and the verdict every report opens with):

* **In-sample J against its own distribution** (a parametric bootstrap): ``B`` studies of the
  observed size are simulated at the fitted parameters, each with fresh participants, and
  each one's :math:`J_b` is computed against the fitted moments with the observed weights.
  If the model were the process that made the data, the observed :math:`J` would be one more
  draw of that distribution. Its p value is the share of draws at least as large,

  .. math:: p = \\frac{1 + \\#\\{b : J_b \\ge J\\}}{B + 1}

  (Davison & Hinkley 1997, eq. 4.11: counting the observed draw keeps p above 0). The fitted
  parameters were chosen to make the observed :math:`J` small, so this p is optimistic by the
  parameters' count of degrees of freedom: a model that fails here fails clearly.
* **Held-out J**: the participants are split in folds; a fit on the others predicts each
  fold's moments. Its J (the mean over folds) is judged the same way, against studies of the
  fold's size simulated at the full fit's parameters.
* **The paper's directions** (the protocol's ``analysis.hypotheses``): the share of the
  bootstrap studies in which each holds (the mean per-participant difference of the two
  conditions in the stated direction).

The model *passes* when both p values are above :data:`LEVEL` with enough bootstrap studies
for p to fall to it (:math:`B \\ge 19`), and every direction holds in at least
:data:`DIRECTION_RATE` of the simulated studies.

References
----------
.. [1] Davison, A. C., & Hinkley, D. V. (1997). Bootstrap Methods and their Application.
   Cambridge University Press, ch. 4.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from labkit.json_value import JsonValue
from labkit.seeding import component_rng

__all__ = [
    "DIRECTION_RATE",
    "LEVEL",
    "Direction",
    "Validation",
    "bootstrap_p",
    "folds",
    "headline",
    "read_validation",
]

#: The p value below which J says the model did not make the data.
LEVEL = 0.05
#: The share of simulated studies in which each of the paper's directions must hold.
DIRECTION_RATE = 0.8


def bootstrap_p(observed: float, null: Sequence[float]) -> tuple[float, float]:
    """``(percentile, p)`` of ``observed`` among the bootstrap draws ``null``.

    The percentile is the share of draws below ``observed`` (0–100); ``p`` is the module
    docstring's :math:`(1 + \\#\\{J_b \\ge J\\}) / (B + 1)`. Non-finite draws are left out; with
    none left both are NaN.

    >>> bootstrap_p(5.0, [1.0, 2.0, 3.0, 4.0, 6.0, 7.0, 8.0, 9.0, 10.0])
    (44.44444444444444, 0.6)
    """
    draws = np.asarray([x for x in null if math.isfinite(x)], dtype=float)
    if not len(draws) or not math.isfinite(observed):
        return math.nan, math.nan
    percentile = 100.0 * float(np.mean(draws < observed))
    p = (1.0 + float(np.sum(draws >= observed))) / (len(draws) + 1.0)
    return percentile, p


def folds(codes: Sequence[str], k: int, seed: int) -> list[tuple[list[str], list[str]]]:
    """``k`` (train, test) splits of the participants: each in exactly one test fold.

    The codes are shuffled (seeded) and dealt round-robin, so fold sizes differ by at most
    one. ``k`` is capped at half the participants: a held-out part needs 2 participants for
    its moments' SDs and SEs (with one, every term of its J would be undefined), so
    leave-one-out is not offered.
    """
    ordered = sorted(codes)
    k = max(2, min(k, len(ordered) // 2))
    perm = component_rng(seed, "fit", "folds").permutation(len(ordered))
    groups: list[list[str]] = [[] for _ in range(k)]
    for rank, i in enumerate(perm.tolist()):
        groups[rank % k].append(ordered[i])
    out = []
    for test in groups:
        chosen = set(test)
        out.append(([c for c in ordered if c not in chosen], sorted(test)))
    return out


@dataclass(frozen=True)
class Direction:
    """One of the plan's hypotheses: how often the fitted model's studies show it."""

    text: str
    measure: str
    #: Share of the simulated studies in which it holds (NaN: the measure is not simulated).
    rate: float
    #: Whether it holds in the observed study (None: the measure is not in the fit's table).
    observed: bool | None

    @property
    def reproduced(self) -> bool:
        """Holds in at least :data:`DIRECTION_RATE` of the simulated studies."""
        return math.isfinite(self.rate) and self.rate >= DIRECTION_RATE


@dataclass(frozen=True)
class Validation:
    """The fitted model's validation (see the module docstring)."""

    moments: int
    j: float
    j_p: float
    j_percentile: float
    bootstrap: int
    heldout_j: float
    heldout_p: float
    heldout_percentile: float
    folds: int
    directions: tuple[Direction, ...] = field(default_factory=tuple)

    @property
    def failures(self) -> list[str]:
        """What failed, in words (empty: passed)."""
        out = []
        smallest = 1.0 / (self.bootstrap + 1)
        if smallest > LEVEL:
            out.append(
                f"only {self.bootstrap} bootstrap studies: p cannot fall below "
                f"{smallest:.2g} > {LEVEL}, so J is not judged (use at least "
                f"{math.ceil(1 / LEVEL) - 1})"
            )
        if not (self.j_p > LEVEL):
            out.append(f"in-sample J = {self.j:.1f} has bootstrap p = {self.j_p:.3g} ≤ {LEVEL}")
        if self.folds and not (self.heldout_p > LEVEL):
            out.append(
                f"held-out J = {self.heldout_j:.1f} has bootstrap p = {self.heldout_p:.3g} "
                f"≤ {LEVEL}"
            )
        if not self.folds:
            out.append("no held-out check (fewer than 4 participants, or turned off)")
        missed = [d for d in self.directions if not d.reproduced]
        if missed:
            out.append(
                f"{len(missed)} of the paper's {len(self.directions)} directions hold in fewer "
                f"than {DIRECTION_RATE:.0%} of simulated studies ("
                + "; ".join(f"{d.text} on {d.measure}: {_rate(d.rate)}" for d in missed)
                + ")"
            )
        return out

    @property
    def passed(self) -> bool:
        """Every check passed."""
        return not self.failures

    def summary(self) -> str:
        """The numbers of the checks, one sentence."""
        held = (
            f"held-out J = {self.heldout_j:.1f} (mean over {self.folds} folds; "
            f"{self.heldout_percentile:.0f}th percentile, p = {self.heldout_p:.3g})"
            if self.folds
            else "no held-out check"
        )
        reproduced = sum(d.reproduced for d in self.directions)
        return (
            f"in-sample J = {self.j:.1f} over {self.moments} moments "
            f"({self.j_percentile:.0f}th percentile of {self.bootstrap} bootstrap studies, "
            f"p = {self.j_p:.3g}); {held}; {reproduced} of {len(self.directions)} of the "
            f"paper's directions reproduced (in ≥ {DIRECTION_RATE:.0%} of simulated studies)"
        )

    def to_json(self) -> dict[str, JsonValue]:
        """A JSON/YAML-ready dict (the parameters file's ``fit.validation``)."""
        data = asdict(self)
        data["directions"] = [asdict(d) for d in self.directions]
        data["passed"] = self.passed
        return data

    @classmethod
    def from_json(cls, data: Mapping[str, object]) -> Validation:
        """The inverse of :meth:`to_json` (``passed`` is recomputed, not read)."""
        directions = tuple(
            Direction(
                str(d["text"]),
                str(d["measure"]),
                float(d["rate"]),
                None if d.get("observed") is None else bool(d["observed"]),
            )
            for d in data.get("directions", [])  # type: ignore[attr-defined]
        )
        numbers = {
            k: data[k]
            for k in (
                "j",
                "j_p",
                "j_percentile",
                "heldout_j",
                "heldout_p",
                "heldout_percentile",
            )
        }
        return cls(
            moments=int(data["moments"]),  # type: ignore[call-overload]
            bootstrap=int(data["bootstrap"]),  # type: ignore[call-overload]
            folds=int(data["folds"]),  # type: ignore[call-overload]
            directions=directions,
            **{k: float(v) for k, v in numbers.items()},  # type: ignore[arg-type]
        )


def _rate(rate: float) -> str:
    return "not simulated" if not math.isfinite(rate) else f"{rate:.0%}"


def read_validation(
    params: Path | None, protocol_id: str | None = None
) -> tuple[Validation | None, str]:
    """The validation recorded in a parameters file, or ``None`` and why there is none.

    *None* means: no parameters file (the protocol's own spreads, never fitted), a file
    without ``fit.validation`` (written by hand, or by a fit before validation existed), or a
    file fitted on another protocol than ``protocol_id`` (the one to be simulated): its
    validation judged that protocol's robot and tasks, and says nothing of this one's.
    """
    if params is None:
        return None, (
            "no --params file: the protocol's own simulated-participant spreads, never "
            "fitted to people"
        )
    from labkit.sim.params_file import fit_record

    data, fit = fit_record(params)
    found = fit.get("validation")
    if not found:
        return None, f"{params} records no validation (not written by a validated fit-model)"
    try:
        validation = Validation.from_json(found)
    except (KeyError, TypeError, ValueError):
        return None, f"{params}: its fit.validation is not readable; rerun labkit fit-model"
    fitted_on = data.get("protocol")
    if protocol_id is not None and fitted_on and fitted_on != protocol_id:
        verdict = "passed" if validation.passed else "failed"
        return None, (
            f"{params} was fitted on protocol {fitted_on!r}, where its validation {verdict}; "
            f"it is simulated here on {protocol_id!r}, another robot and other tasks, where "
            "no one has compared it with people"
        )
    return validation, str(params)


_POWER_CAVEAT = " so the power below is the power of this model, not of a study of people."


def headline(validation: Validation | None, source: str, *, power: bool = False) -> str:
    """The first line of every report of a model: passed, failed (and what), or none.

    ``power``: the line heads a power analysis, which then says what its numbers are worth.
    """
    if validation is None:
        return (
            f"Model validation: NONE — {source}; nothing checks that the simulated "
            f"participants behave like people" + ("," + _POWER_CAVEAT if power else ".")
        )
    if validation.passed:
        return f"Model validation: passed — {validation.summary()}."
    return (
        "Model validation: FAILED — "
        + "; ".join(validation.failures)
        + ". The simulated participants do not behave like the people they were fitted to"
        + (";" + _POWER_CAVEAT if power else ".")
    )

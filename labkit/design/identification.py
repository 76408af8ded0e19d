"""Which fitted parameters the moments identify, and the standard errors of those alone.

An asymptotic standard error assumes an interior estimate and a Jacobian of full column
rank. A parameter is given one only when both hold for it:

* **at bound** — its estimate is within :data:`BOUND_MARGIN` of its range's width from either
  bound: the optimum may lie outside the box, and the normal approximation does not hold there
  (Andrews 1999);
* **moves no moment** — with :math:`G` the Jacobian and :math:`s_j` the moments' (floored)
  standard errors, its column scaled to moments' SEs per whole range,
  :math:`c_i = G_{\\cdot i}\\,(u_i - l_i) / s`, has :math:`\\lVert c_i \\rVert <`
  :data:`MOVE_MIN`, and so does the change simulated between the range's two ends,
  :math:`\\lVert (\\tilde m(u_i) - \\tilde m(l_i)) / s \\rVert` (``whole_range``): crossing its
  whole range changes the moments by less than that many SEs in all;
* **no local slope** — the Jacobian's step moved no moment, but its whole range does: under
  common random numbers a parameter that thresholds a random draw (a probability, say) moves
  the simulated moments in jumps, and a small step may cross none, so a derivative, and an SE
  from it, mean nothing there;
* **collinear** — the unit column :math:`\\hat c_i` lies within an angle
  :math:`\\arcsin(`:data:`COLLINEAR_SIN`:math:`)` of the span of the other remaining columns
  (the sine is the norm of its least-squares residual on them): another combination of
  parameters moves the moments the same way, so the moments cannot tell them apart.

The others' SEs come from the asymptotic SMM covariance restricted to them,
:math:`(1 + n/S)\\,(G_I^\\top \\Omega^{-1} G_I)^{-1}`, :math:`\\Omega = \\mathrm{diag}(s_j^2)`.

References
----------
.. [1] Andrews, D. W. K. (1999). Estimation when a parameter is on a boundary.
   Econometrica, 67(6), 1341-1383.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = [
    "BOUND_MARGIN",
    "COLLINEAR_SIN",
    "MOVE_MIN",
    "Identification",
    "flat_columns",
    "identify",
    "moment_shift",
]

#: Within this fraction of the range from a bound counts as at the bound.
BOUND_MARGIN = 0.01
#: A parameter whose whole range moves the moments by fewer SEs (in norm) moves none.
MOVE_MIN = 0.1
#: A column whose residual on the others is shorter than this (unit columns) is collinear.
COLLINEAR_SIN = 0.05


@dataclass(frozen=True)
class Identification:
    """One parameter: its status (``identified``, ``at bound``, ``not identified``), why, SE."""

    name: str
    status: str
    reason: str
    se: float

    @property
    def identified(self) -> bool:
        """Interior and identified: it has a standard error."""
        return self.status == "identified"


def _kept(jacobian: np.ndarray, se: np.ndarray) -> np.ndarray:
    """The moments judged: finite Jacobian rows with a finite, positive SE."""
    return np.isfinite(jacobian).all(axis=1) & np.isfinite(se) & (se > 0)


def _scaled(
    jacobian: np.ndarray, se: np.ndarray, width: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """:math:`G/s` (the judged moments in SEs per unit) and its columns scaled to each
    parameter's whole range, :math:`c_i`."""
    keep = _kept(jacobian, se)
    weighted = jacobian[keep] / se[keep, None]
    return weighted, weighted * width[None, :]


def flat_columns(
    jacobian: np.ndarray, se: np.ndarray, lower: np.ndarray, upper: np.ndarray
) -> list[int]:
    """The parameters whose Jacobian column, scaled to their whole range, moves the moments
    by less than :data:`MOVE_MIN` SEs: those to simulate at both ends of their range."""
    _, scaled = _scaled(jacobian, se, upper - lower)
    return [int(i) for i in np.flatnonzero(~(np.linalg.norm(scaled, axis=0) >= MOVE_MIN))]


def moment_shift(low: np.ndarray, high: np.ndarray, jacobian: np.ndarray, se: np.ndarray) -> float:
    """The norm, in SEs, of the change between two simulated moment vectors (the rows
    :func:`identify` judges)."""
    keep = _kept(jacobian, se)
    diff = (np.asarray(high, dtype=float) - np.asarray(low, dtype=float))[keep] / se[keep]
    return float(np.linalg.norm(np.nan_to_num(diff)))


def identify(
    names: Sequence[str],
    theta: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    jacobian: np.ndarray,
    se: np.ndarray,
    inflate: float,
    whole_range: Mapping[int, float] | None = None,
) -> list[Identification]:
    """Each parameter's :class:`Identification` (see the module docstring).

    Parameters
    ----------
    names, theta, lower, upper :
        The parameters, their estimates and their box.
    jacobian : ndarray
        Moments × parameters, :math:`\\partial \\tilde m_j / \\partial \\theta_i`.
    se : ndarray
        The moments' standard errors (floored); rows with a non-finite or zero SE or
        Jacobian entry are left out.
    inflate : float
        :math:`1 + n/S`, the simulation noise's share of the covariance.
    whole_range : mapping, optional
        Parameter index → the norm, in SEs, of the moments' change simulated between its
        range's two ends (:func:`flat_columns` says which to simulate). Without an entry, a
        flat column is judged by the Jacobian alone.
    """
    width = upper - lower
    weighted, scaled = _scaled(jacobian, se, width)
    norms = np.linalg.norm(scaled, axis=0)
    status: dict[int, tuple[str, str]] = {}
    for i, name in enumerate(names):
        position = (theta[i] - lower[i]) / width[i] if width[i] > 0 else 0.0
        if position <= BOUND_MARGIN or position >= 1.0 - BOUND_MARGIN:
            side = "lower" if position <= BOUND_MARGIN else "upper"
            bound = lower[i] if side == "lower" else upper[i]
            status[i] = (
                "at bound",
                f"at its {side} bound ({name} = {theta[i]:.4g}, bound {bound:.4g}): the "
                f"optimum may lie outside the range, so no normal SE",
            )
        elif not norms[i] >= MOVE_MIN:
            ends = (whole_range or {}).get(i)
            if ends is not None and ends >= MOVE_MIN:
                status[i] = (
                    "not identified",
                    f"no local slope: the Jacobian's step moved the moments by {norms[i]:.2g} "
                    f"SE (scaled to its range), but its whole range, simulated at both ends, "
                    f"moves them by {ends:.2g} SE: its effect comes in jumps",
                )
            else:
                measured = "simulated at both ends" if ends is not None else "from its slope"
                moved = norms[i] if ends is None else ends
                status[i] = (
                    "not identified",
                    f"moves no moment: its whole range ({measured}) moves the moments by "
                    f"{moved:.2g} SE in all (< {MOVE_MIN})",
                )
    remaining = [i for i in range(len(names)) if i not in status]
    for i in remaining:
        others = [k for k in remaining if k != i]
        if not others:
            continue
        unit = scaled / np.where(norms > 0, norms, 1.0)[None, :]
        basis = unit[:, others]
        coef, *_ = np.linalg.lstsq(basis, unit[:, i], rcond=None)
        residual = float(np.linalg.norm(unit[:, i] - basis @ coef))
        if residual < COLLINEAR_SIN:
            cosines = np.abs(unit[:, others].T @ unit[:, i])
            partner = names[others[int(np.argmax(cosines))]]
            status[i] = (
                "not identified",
                f"collinear: its effect on the moments is that of the others "
                f"(most like {partner}; residual sine {residual:.2g} < {COLLINEAR_SIN})",
            )
    chosen = [i for i in range(len(names)) if i not in status]
    errors = np.full(len(names), math.nan)
    if chosen:
        g = weighted[:, chosen]
        info = g.T @ g
        try:
            cov = inflate * np.linalg.inv(info)
            errors[chosen] = np.sqrt(np.clip(np.diag(cov), 0.0, None))
        except np.linalg.LinAlgError:
            for i in chosen:
                status[i] = ("not identified", "the information matrix is singular")
    return [
        Identification(name, *status.get(i, ("identified", "")), float(errors[i]))
        for i, name in enumerate(names)
    ]

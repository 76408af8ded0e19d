"""Which fitted parameters the moments identify, and the standard errors of those alone.

An asymptotic standard error assumes an interior estimate and a Jacobian of full column
rank. A parameter is given one only when both hold for it:

* **at bound** — its estimate is within :data:`BOUND_MARGIN` of its range's width from either
  bound: the optimum may lie outside the box, and the normal approximation does not hold there
  (Andrews 1999);
* **moves no moment** — with :math:`G` the Jacobian and :math:`s_j` the moments' (floored)
  standard errors, its column scaled to moments' SEs per whole range,
  :math:`c_i = G_{\\cdot i}\\,(u_i - l_i) / s`, has :math:`\\lVert c_i \\rVert <`
  :data:`MOVE_MIN`: crossing its whole range changes the moments by less than that many SEs
  in all;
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
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["BOUND_MARGIN", "COLLINEAR_SIN", "MOVE_MIN", "Identification", "identify"]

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


def identify(
    names: Sequence[str],
    theta: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    jacobian: np.ndarray,
    se: np.ndarray,
    inflate: float,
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
    """
    width = upper - lower
    keep = np.isfinite(jacobian).all(axis=1) & np.isfinite(se) & (se > 0)
    weighted = jacobian[keep] / se[keep, None]  # G / s: moments in SEs per unit
    scaled = weighted * width[None, :]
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
            status[i] = (
                "not identified",
                f"moves no moment: its whole range moves the moments by "
                f"{norms[i]:.2g} SE in all (< {MOVE_MIN})",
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

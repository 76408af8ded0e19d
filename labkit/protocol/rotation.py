"""Roll, pitch and yaw to a rotation vector, and the angle between two orientations, without scipy.

Every protocol load turns each goal's and start's ``rpy`` into a rotation vector, and so did
every command that opens a study (``participant add``, ``session status``, ``audit``) through
``scipy.spatial.transform``, whose import alone costs about 0.4 s of CPU. This module does the
same arithmetic as scipy's ``Rotation.from_euler("xyz", rpy).as_rotvec()`` — the same
operations in the same order, with ``sin``, ``cos`` and ``atan2`` from the C library — so it
gives the same bits (``tests/protocol/test_rotation.py`` compares them), in any process, with
numpy alone. :func:`angle_between` measures how far one orientation is turned from another
(the robot's pre-session check, the goals' descriptions), as scipy's
``(Ra.inv() * Rb).magnitude()`` does to within rounding.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["angle_between", "rotvec_from_rpy"]

#: Below this angle (radians) the rotation vector's scale is the Taylor series of
#: :math:`\theta / \sin(\theta/2)`, as scipy's, instead of the quotient.
_SMALL_ANGLE = 1e-3


def _libm(function: Callable[..., float], *columns: NDArray[np.float64]) -> NDArray[np.float64]:
    """``function`` of the C library (the :mod:`math` module) on each element of ``columns``.

    numpy's own ``sin`` and ``cos`` have SIMD versions picked by CPU, which need not round as
    the C library does.
    """
    lists = [column.tolist() for column in columns]
    return np.fromiter(map(function, *lists), dtype=np.float64, count=columns[0].shape[0])


def _compose(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """The Hamilton products :math:`p q` of rows of quaternions ``(x, y, z, w)``, (N, 4).

    .. math:: pq = (p_w \\mathbf{q} + q_w \\mathbf{p} + \\mathbf{p} \\times \\mathbf{q},\\;
              p_w q_w - \\mathbf{p} \\cdot \\mathbf{q})
    """
    px, py, pz, pw = p.T
    qx, qy, qz, qw = q.T
    cross = (py * qz - pz * qy, pz * qx - px * qz, px * qy - py * qx)
    return np.stack(
        (
            pw * qx + qw * px + cross[0],
            pw * qy + qw * py + cross[1],
            pw * qz + qw * pz + cross[2],
            pw * qw - (px * qx + py * qy + pz * qz),
        ),
        axis=1,
    )


def _about(axis: int, angles: NDArray[np.float64]) -> NDArray[np.float64]:
    """The quaternions of rotations by ``angles`` (radians) about base axis ``axis``, (N, 4)."""
    half = angles / 2
    quat = np.zeros((angles.shape[0], 4))
    quat[:, 3] = _libm(math.cos, half)
    quat[:, axis] = _libm(math.sin, half)
    return quat


def rotvec_from_rpy(rpy: ArrayLike) -> NDArray[np.float64]:
    """Convert roll, pitch, yaw (radians) to a rotation vector (radians).

    Parameters
    ----------
    rpy : array_like, shape (3,) or (N, 3)
        Roll about x, pitch about y, yaw about z, applied in that order about the fixed base
        axes (R = Rz(yaw)·Ry(pitch)·Rx(roll)), the convention of the original study's logs.

    Returns
    -------
    numpy.ndarray
        The rotation vector(s), shaped as ``rpy``: axis × angle, angle in [0, π].

    Notes
    -----
    With :math:`q_a(\\phi) = (\\sin(\\phi/2)\\,\\mathbf{e}_a, \\cos(\\phi/2))` the quaternion
    of a rotation by :math:`\\phi` about axis :math:`a`,
    :math:`q = q_z(\\text{yaw})\\,(q_y(\\text{pitch})\\,q_x(\\text{roll}))`, negated when
    :math:`q_w < 0`. Then :math:`\\theta = 2 \\operatorname{atan2}(\\lVert \\mathbf{q} \\rVert,
    q_w)` and the rotation vector is :math:`k\\,\\mathbf{q}` with
    :math:`k = \\theta / \\sin(\\theta / 2)`, or
    :math:`k = 2 + \\theta^2/12 + 7\\theta^4/2880` for :math:`\\theta \\le 10^{-3}`.

    Examples
    --------
    >>> rotvec_from_rpy([0.0, 0.0, np.pi / 2]).round(4)
    array([0.    , 0.    , 1.5708])
    """
    angles = np.asarray(rpy, dtype=np.float64)
    rows = np.atleast_2d(angles)
    if rows.ndim != 2 or rows.shape[1] != 3:
        raise ValueError(f"rpy must have shape (3,) or (N, 3); found {angles.shape}")
    quat = _about(0, rows[:, 0])
    quat = _compose(_about(1, rows[:, 1]), quat)
    quat = _compose(_about(2, rows[:, 2]), quat)
    quat = np.where(quat[:, 3:] < 0, -quat, quat)
    x, y, z, w = quat.T
    theta = 2 * _libm(math.atan2, np.sqrt(x * x + y * y + z * z), w)
    small = theta <= _SMALL_ANGLE
    theta2 = theta * theta
    taylor = 2 + theta2 / 12 + 7 * theta2 * theta2 / 2880
    with np.errstate(invalid="ignore", divide="ignore"):  # 0/0 where the series is used
        quotient = theta / _libm(math.sin, theta / 2)
    scale = np.where(small, taylor, quotient)
    rotvec = quat[:, :3] * scale[:, None]
    return rotvec.reshape(angles.shape)


def _quaternion(rotvec: ArrayLike) -> tuple[float, float, float, float]:
    """The unit quaternion ``(x, y, z, w)`` of a rotation vector (radians)."""
    rx, ry, rz = (float(v) for v in np.asarray(rotvec, dtype=np.float64).reshape(3))
    angle = math.sqrt(rx * rx + ry * ry + rz * rz)
    # sin(a/2)/a, by its Taylor series for a tiny angle (exact to double precision there).
    scale = 0.5 - angle * angle / 48.0 if angle < 1e-6 else math.sin(0.5 * angle) / angle
    return (rx * scale, ry * scale, rz * scale, math.cos(0.5 * angle))


def angle_between(a: ArrayLike, b: ArrayLike) -> float:
    """The angle of the rotation from orientation ``a`` to orientation ``b``, radians in [0, π].

    ``a`` and ``b`` are rotation vectors (radians). With their quaternions :math:`q_a, q_b`
    and :math:`(\\mathbf{v}, w) = \\bar{q}_a q_b`,
    :math:`\\theta = 2 \\operatorname{atan2}(\\lVert \\mathbf{v} \\rVert, |w|)`.

    Examples
    --------
    >>> round(math.degrees(angle_between([0.0, 0.0, 0.5], [0.0, 0.0, -0.5])), 6)
    57.29578
    """
    ax, ay, az, aw = _quaternion(a)
    bx, by, bz, bw = _quaternion(b)
    # conj(q_a) q_b: vector aw·b − bw·a − a × b, scalar aw·bw + a·b
    x = aw * bx - bw * ax - (ay * bz - az * by)
    y = aw * by - bw * ay - (az * bx - ax * bz)
    z = aw * bz - bw * az - (ax * by - ay * bx)
    w = aw * bw + (ax * bx + ay * by + az * bz)
    return 2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))

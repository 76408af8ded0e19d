"""Resolved-rate control: from an end-effector twist to joint velocities.

Pure numpy, shared by the pybullet Panda and the real-Franka adapter, so both convert a
command the same way. The Panda's joint limits are those of Franka's datasheet (and of
``pybullet_data/franka_panda/panda.urdf``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.devices.robot.errors import CommandError

__all__ = [
    "PANDA_JOINT_LOWER_RAD",
    "PANDA_JOINT_SPEED_LIMITS_RADPS",
    "PANDA_JOINT_UPPER_RAD",
    "PANDA_READY_Q_RAD",
    "resolved_rate",
]

#: Lower and upper joint limits of the Panda, rad.
PANDA_JOINT_LOWER_RAD = np.array([-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973])
PANDA_JOINT_UPPER_RAD = np.array([2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973])
#: Largest joint speeds of the Panda, rad/s.
PANDA_JOINT_SPEED_LIMITS_RADPS = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
#: Franka's "ready" configuration, rad: the posture the null-space term pulls toward.
PANDA_READY_Q_RAD = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])


def resolved_rate(
    jacobian: ArrayLike,
    twist: ArrayLike,
    *,
    damping: float = 0.05,
    singular_threshold: float | None = 0.1,
    joint_speed_limits: ArrayLike | None = None,
    q: ArrayLike | None = None,
    q_rest: ArrayLike | None = None,
    nullspace_gain: float = 0.0,
) -> NDArray[np.float64]:
    """Joint velocities that realise an end-effector twist, by damped least squares.

    Parameters
    ----------
    jacobian : array_like, shape (6, n)
        Geometric Jacobian in the base frame: rows 0–2 map joint rates to the end effector's
        linear velocity (m/s), rows 3–5 to its angular velocity (rad/s).
    twist : array_like, shape (6,)
        Desired end-effector twist: linear m/s, then angular rad/s, base frame.
    damping : float
        λ_max, the largest damping, in the units of the Jacobian's singular values. Larger
        values trade tracking accuracy for bounded joint speeds near singularities.
    singular_threshold : float or None
        ε: damping applies only where the smallest singular value σ_min of J is below ε, and
        grows to λ_max as σ_min → 0, so the twist is tracked exactly away from singularities.
        ``None`` damps with λ_max everywhere.
    joint_speed_limits : array_like, shape (n,), optional
        Largest |q̇ᵢ| in rad/s. When any is exceeded the whole q̇ is scaled down by one
        factor, so the end effector keeps its direction and only slows.
    q, q_rest : array_like, shape (n,), optional
        Current and preferred joint positions (rad) for the null-space term.
    nullspace_gain : float
        k in 1/s: the secondary motion ``k·(q_rest − q)`` projected into the Jacobian's null
        space, which keeps a redundant arm away from its joint limits without disturbing the
        end effector. 0 disables it.

    Returns
    -------
    ndarray, shape (n,)
        Joint velocities, rad/s.

    Notes
    -----
    With :math:`J^{\\dagger}_\\lambda = J^\\top (J J^\\top + \\lambda^2 I)^{-1}` and the
    variable damping of [3]_,
    :math:`\\lambda^2 = \\lambda_{max}^2 \\, (1 - (\\sigma_{min}/\\epsilon)^2)` when
    :math:`\\sigma_{min} < \\epsilon` and 0 otherwise,

    .. math::

        \\dot q = J^{\\dagger}_\\lambda v + (I - J^{\\dagger}_\\lambda J)\\, k\\,(q_{rest} - q),

    then :math:`\\dot q \\leftarrow \\dot q \\cdot \\min(1, \\min_i \\dot q_{max,i}/|\\dot q_i|)`.
    The damped solution minimises :math:`\\|J\\dot q - v\\|^2 + \\lambda^2\\|\\dot q\\|^2`.

    References
    ----------
    .. [1] Wampler, C. W. (1986). Manipulator inverse kinematic solutions based on vector
       formulations and damped least-squares methods. IEEE Trans. Systems, Man, and
       Cybernetics, 16(1), 93–101.
    .. [2] Nakamura, Y., & Hanafusa, H. (1986). Inverse kinematic solutions with singularity
       robustness for robot manipulator control. J. Dyn. Sys., Meas., Control, 108(3).
    .. [3] Chiaverini, S., Siciliano, B., & Egeland, O. (1994). Review of the damped
       least-squares inverse kinematics with experiments on an industrial robot manipulator.
       IEEE Trans. Control Systems Technology, 2(2), 123–134.

    Examples
    --------
    A redundant arm (a random 6×7 Jacobian) realises the twist; with a speed limit it moves
    the same way, slower:

    >>> J = np.random.default_rng(0).normal(size=(6, 7))
    >>> v = np.array([0.1, 0.0, -0.05, 0.0, 0.2, 0.0])
    >>> qd = resolved_rate(J, v, damping=1e-6)
    >>> bool(np.allclose(J @ qd, v))
    True
    >>> slow = resolved_rate(J, v, damping=1e-6, joint_speed_limits=np.full(7, 0.01))
    >>> float(np.abs(slow).max()) <= 0.01, bool(np.allclose(J @ slow / np.linalg.norm(J @ slow),
    ...                                                   v / np.linalg.norm(v)))
    (True, True)
    """
    J = np.asarray(jacobian, dtype=np.float64)
    v = np.asarray(twist, dtype=np.float64)
    if J.ndim != 2 or J.shape[0] != 6:
        raise CommandError(f"a Jacobian must have shape (6, n), found {J.shape}")
    if v.shape != (6,):
        raise CommandError(f"a twist must have shape (6,), found {v.shape}")
    A = J @ J.T
    lambda_sq = damping * damping
    if singular_threshold is not None:
        sigma_min = float(np.sqrt(max(np.linalg.eigvalsh(A)[0], 0.0)))
        ratio = sigma_min / singular_threshold
        lambda_sq = 0.0 if ratio >= 1.0 else lambda_sq * (1.0 - ratio * ratio)
    A[np.diag_indices(6)] += lambda_sq
    qd = J.T @ np.linalg.solve(A, v)
    if nullspace_gain and q is not None and q_rest is not None:
        secondary = nullspace_gain * (np.asarray(q_rest, float) - np.asarray(q, float))
        qd += secondary - J.T @ np.linalg.solve(A, J @ secondary)
    if joint_speed_limits is not None:
        limits = np.asarray(joint_speed_limits, dtype=np.float64)
        ratio = float(np.max(np.abs(qd) / limits))
        if ratio > 1.0:
            qd /= ratio
    return qd

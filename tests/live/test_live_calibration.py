"""The Kabsch fit in Python: known transforms recovered, bad points refused."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.live.calibration import (
    MAX_RMS_RESIDUAL_M,
    CalibrationError,
    check_fit,
    fit_rigid,
    quaternion_from_matrix,
)


def _rotation(seed: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    return q * np.linalg.det(q)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(3, 12))
def test_a_known_transform_is_recovered(seed: int, n: int) -> None:
    rng = np.random.default_rng(seed)
    R, t = _rotation(seed), rng.uniform(-2, 2, size=3)
    robot = rng.uniform(-0.6, 0.6, size=(n, 3))
    if np.linalg.svd(robot - robot.mean(0), compute_uv=False)[1] < 0.05:
        return  # nearly collinear draws are refused by design (tested below)
    fit = fit_rigid(robot, robot @ R.T + t)
    np.testing.assert_allclose(fit.rotation, R, atol=1e-9)
    np.testing.assert_allclose(fit.translation, t, atol=1e-9)
    assert np.isclose(np.linalg.det(fit.rotation), 1.0)
    assert fit.rms_residual_m < 1e-9


def test_noise_gives_the_residual_and_the_least_squares_optimum() -> None:
    rng = np.random.default_rng(1)
    R, t = _rotation(1), np.array([0.3, 1.0, -0.5])
    robot = rng.uniform(-0.5, 0.5, size=(8, 3))
    headset = robot @ R.T + t + rng.normal(scale=0.004, size=(8, 3))
    fit = check_fit(fit_rigid(robot, headset))
    assert 0.001 < fit.rms_residual_m < MAX_RMS_RESIDUAL_M

    # No small rotation or shift of the optimum does better.
    def cost(Rm: np.ndarray, tv: np.ndarray) -> float:
        return float(np.sum((robot @ Rm.T + tv - headset) ** 2))

    best = cost(fit.rotation, fit.translation)
    for axis in np.eye(3):
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        turn = np.eye(3) + np.sin(1e-3) * k + (1 - np.cos(1e-3)) * k @ k
        assert cost(turn @ fit.rotation, fit.translation) > best
        assert cost(fit.rotation, fit.translation + 1e-3 * axis) > best


def test_a_mirror_image_is_fitted_by_a_rotation_not_a_reflection() -> None:
    robot = np.array([[0, 0, 0], [0.4, 0, 0], [0, 0.4, 0], [0, 0, 0.4]], dtype=float)
    mirrored = robot * [1, 1, -1]
    fit = fit_rigid(robot, mirrored)
    assert np.isclose(np.linalg.det(fit.rotation), 1.0)
    with pytest.raises(CalibrationError, match="RMS residual"):
        check_fit(fit)


@pytest.mark.parametrize(
    ("robot", "headset", "message"),
    [
        ([[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [1, 0, 0]], "at least 3 points; got 2"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [1, 0, 0]], "3 robot points but 2 headset"),
        (
            [[0, 0, 0], [0.1, 0, 0], [0.2, 0.001, 0]],
            [[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]],
            "lie on one line",
        ),
        ([[0, 0, 0], [1, 0, 0], [0, 1, float("nan")]], [[0, 0, 0]] * 3, "NaN"),
        ("abc", [[0, 0, 0]] * 3, r"must be a list of \[x, y, z\]"),
        ([[0, 0], [1, 0], [0, 1]], [[0, 0, 0]] * 3, r"shape \(N, 3\); got \(3, 2\)"),
    ],
)
def test_bad_points_are_refused_with_a_clear_line(robot, headset, message: str) -> None:
    with pytest.raises(CalibrationError, match=message) as info:
        fit_rigid(robot, headset)
    assert "\n" not in str(info.value)


def test_quaternion_round_trip() -> None:
    for seed in range(20):
        R = _rotation(seed)
        x, y, z, w = quaternion_from_matrix(R)
        assert w >= 0 and np.isclose(x * x + y * y + z * z + w * w, 1.0)
        back = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )
        np.testing.assert_allclose(back, R, atol=1e-12)

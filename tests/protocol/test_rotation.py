"""labkit's roll-pitch-yaw conversion gives scipy's bits, so leaving scipy out of start-up moved
no number a protocol, a trial or a golden digest holds."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from labkit.protocol.model import bundled_protocol, bundled_protocol_names, load_protocol
from labkit.protocol.rotation import angle_between, rotvec_from_rpy


def scipy_rotvec(rpy: np.ndarray) -> np.ndarray:
    """What labkit computed before: scipy's conversion."""
    return np.asarray(Rotation.from_euler("xyz", rpy).as_rotvec())


def assert_same_bits(ours: np.ndarray, theirs: np.ndarray) -> None:
    assert ours.shape == theirs.shape and ours.dtype == theirs.dtype == np.float64
    differ = ours.view(np.uint64) != theirs.view(np.uint64)  # -0.0 and 0.0 differ too
    assert not differ.any(), f"rows differ: {np.argwhere(differ)[:5].tolist()}"


#: Angles where a branch turns or a sign matters: ±0, ±π (w = 0 within rounding), 2π, the
#: small-angle series' threshold, tiny angles, and the placing task's poses.
EDGES = (0.0, -0.0, math.pi, -math.pi, math.pi / 2, -math.pi / 2, 3 * math.pi / 4, 2 * math.pi)
EDGES += (1e-3, 5e-4, -1e-9, 1e-300, math.pi - 1e-9, 1.59, 0.766, -0.795)


def test_the_edges_and_many_random_poses_give_scipys_bits() -> None:
    rng = np.random.default_rng(20261224)
    rpy = np.vstack(
        [
            np.array(list(itertools.product(EDGES, repeat=3))),
            rng.uniform(-2 * math.pi, 2 * math.pi, size=(20_000, 3)),
            rng.normal(0.0, 1e-3, size=(5_000, 3)),  # the series branch and its threshold
            np.array([math.pi, 0.0, 0.0]) + rng.normal(0.0, 1e-6, size=(5_000, 3)),  # near π
        ]
    )
    assert_same_bits(rotvec_from_rpy(rpy), scipy_rotvec(rpy))


@given(st.lists(st.floats(-7.0, 7.0, allow_subnormal=False), min_size=3, max_size=3))
def test_one_pose_gives_scipys_bits(rpy: list[float]) -> None:
    assert_same_bits(rotvec_from_rpy(rpy), scipy_rotvec(np.array(rpy)))


@pytest.mark.parametrize("name", bundled_protocol_names())
def test_every_bundled_protocols_poses_give_scipys_bits(name: str) -> None:
    protocol = load_protocol(bundled_protocol(name))
    tasks = [protocol.task(task_id) for task_id in protocol.task_ids]
    poses = [task.start_rpy for task in tasks] + [
        goal.rpy for task in tasks for goal in task.goals if goal.rpy is not None
    ]
    assert len(poses) > len(tasks), f"{name} has no goal poses to compare"
    for rpy in poses:
        assert_same_bits(rotvec_from_rpy(rpy), scipy_rotvec(np.array(rpy, dtype=float)))


def test_a_pose_of_the_wrong_shape_is_refused() -> None:
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(N, 3\); found \(4,\)"):
        rotvec_from_rpy([0.0, 0.0, 0.0, 1.0])


def test_the_angle_between_two_orientations_is_scipys_to_within_rounding() -> None:
    rng = np.random.default_rng(7)
    a = rng.uniform(-3.0, 3.0, size=(3_000, 3))
    b = np.vstack([rng.uniform(-3.0, 3.0, size=(2_000, 3)), a[:1_000] + 1e-7])  # and near a
    theirs = (Rotation.from_rotvec(a).inv() * Rotation.from_rotvec(b)).magnitude()
    ours = np.array([angle_between(x, y) for x, y in zip(a, b, strict=True)])
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-12)
    assert angle_between([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]) == 0.0
    assert angle_between([0.0, 0.0, math.pi], [0.0, 0.0, -math.pi]) < 1e-12  # the same turn

"""Placing's split clip (``autonomy.rotation_max_speed``): the original code clipped each goal's
translation and rotation apart, and its cost and assistance follow from that.

``teleop_task1.py`` of Mullen et al.: ``a*_g = (clip(t_g, 0.05), clip(o_g, 0.25))`` for the
offset's translation ``t_g`` and its rotation ``o_g`` (roll, pitch, yaw), ``a_r = sum_g b(g)
a*_g`` and ``C = sum_g b(g) (|s + a_r - g| - |s + a*_g - g|)``. labkit clipped the 6-D action
as one vector, so its C on Placing's logged rows was about half the logged cost and the
up-down prompt came 10-28 s late. Checked here against a transcription of those lines, and on
the logged Placing rows (where labkit's state holds the rotation vector, not roll/pitch/yaw).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.autonomy import SharedAutonomy
from labkit.errors import AutonomyError
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.protocol.rotation import rotvec_from_rpy
from labkit.protocol.schema import check_protocol_text
from labkit.record.importers.mullen2021 import load_pickle

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"
ROTATION = np.array([False, False, False, True, True, True])
#: Two shelves, upright and sideways (Placing's goals, front column).
GOALS = np.array(
    [
        [0.45, -0.485, 0.65, 1.59, 0.766, 0.058],
        [0.45, -0.485, 0.222, 1.59, 0.766, 0.058],
        [0.45, -0.485, 0.65, 1.59, -0.795, 0.027],
        [0.45, -0.485, 0.222, 1.59, -0.795, 0.027],
    ]
)
PROMPTS = np.array([[[0, 0, 0.05, 0, 0, 0], [0, 0, -0.05, 0, 0, 0]]], dtype=float)


def _original(s: np.ndarray, belief: np.ndarray, goals: np.ndarray) -> tuple[np.ndarray, float]:
    """teleop_task1.py's a_r and C, transcribed (action_scale 0.05, action_scale_rot 0.25)."""

    def clip(a: np.ndarray, cap: float) -> np.ndarray:
        n = float(np.linalg.norm(a))
        return cap * a / n if n > cap else a

    a_star = np.array([np.concatenate((clip(d[:3], 0.05), clip(d[3:], 0.25))) for d in goals - s])
    a_r = np.sum(a_star * belief[:, None], axis=0)
    cost = sum(
        b * (np.linalg.norm(s + a_r - g) - np.linalg.norm(s + a - g))
        for b, a, g in zip(belief, a_star, goals, strict=True)
    )
    return a_r, float(cost)


def _autonomy(prior: np.ndarray, goals: np.ndarray = GOALS, **kwargs: object) -> SharedAutonomy:
    options: dict[str, object] = dict(
        alpha=0.4,
        beta=2.5,
        horizon=1.0,
        max_speed=0.05,
        deadband=0.0005,
        sigma=0.04,
        prompts=PROMPTS,
        refractory_s=0.0,
        assistance="per_goal",
        criticality="distance",
        rotation_max_speed=0.25,
        rotation=ROTATION,
        prior=prior,
    )
    options.update(kwargs)
    return SharedAutonomy(goals, **options)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "s",
    [
        [0.307, 0.001, 0.478, 1.588, 0.775, 0.034],  # Placing's start
        [0.43, -0.40, 0.45, 1.59, 0.30, 0.05],  # in front of the shelf, half turned
        [0.449, -0.484, 0.60, 1.59, 0.70, 0.058],  # 5 cm from a goal, nearly upright
    ],
)
@pytest.mark.parametrize(
    "belief", [[0.25, 0.25, 0.25, 0.25], [0.4, 0.1, 0.4, 0.1], [0.05, 0.85, 0.05, 0.05]]
)
def test_the_split_clip_is_the_original_code_s_assistance_and_cost(
    s: list[float], belief: list[float]
) -> None:
    state, b = np.array(s), np.array(belief)
    tick = _autonomy(b).step(0.0, state, np.zeros(6))
    a_r, cost = _original(state, b, GOALS)
    assert tick.a_r == pytest.approx(a_r, abs=1e-12)
    assert tick.criticality == pytest.approx(cost, abs=1e-12)
    # one clip of the 6-D action is another robot, and another cost, wherever the rotation
    # offset is over 0.25 or the translation's share of the norm matters
    whole = _autonomy(b, rotation_max_speed=None).step(0.0, state, np.zeros(6))
    assert np.abs(whole.a_r - a_r).max() > 1e-3
    assert abs(whole.criticality - cost) > 1e-3


def test_the_split_clip_leaves_a_task_without_rotation_as_it_was() -> None:
    shelves, prior = GOALS[:, :3], np.array([0.4, 0.1, 0.4, 0.1])
    s = np.array([0.43, -0.40, 0.45])
    three_d = dict(goals=shelves, prompts=PROMPTS[:, :, :3])
    split = _autonomy(prior, **three_d, rotation=np.zeros(3, dtype=bool))
    plain = _autonomy(prior, **three_d, rotation_max_speed=None, rotation=None)
    a, b = split.step(0.0, s, np.zeros(3)), plain.step(0.0, s, np.zeros(3))
    assert a.a_r.tobytes() == b.a_r.tobytes() and a.criticality == b.criticality
    assert split.parameters.law == plain.parameters.law


def test_bad_split_clip_options_are_named() -> None:
    prior = np.full(4, 0.25)
    with pytest.raises(AutonomyError, match="rotation_max_speed: expected the 'per_goal'"):
        _autonomy(prior, assistance="mean_goal")
    with pytest.raises(AutonomyError, match="rotation_max_speed: expected the 'per_goal'"):
        _autonomy(prior, criticality="quadratic")
    with pytest.raises(AutonomyError, match="rotation_max_speed"):
        _autonomy(prior, rotation_max_speed=0.0)
    with pytest.raises(AutonomyError, match="rotation"):
        _autonomy(prior, rotation=np.ones(3, dtype=bool))


def test_a_protocol_with_the_split_clip_but_another_law_is_refused_in_one_line() -> None:
    text = bundled_protocol("mullen2021-original").read_text()
    assert "  rotation_max_speed: 0.25" in text
    bad = text.replace("  assistance: per_goal\n", "  assistance: mean_goal\n")
    _, problems = check_protocol_text(bad, "bad.yaml")
    [problem] = [p for p in problems if "rotation_max_speed" in str(p)]
    assert "per_goal" in str(problem) and "\n" not in str(problem).strip()


def test_on_placing_s_logged_rows_the_split_clip_gives_the_logged_cost(
    external_part: Callable[[bool, str], None],
) -> None:
    # labkit's Placing state holds the rotation vector where the code held roll, pitch, yaw;
    # the split clip meets the logged cost to a median 1.5e-8 m, within 6 % on 95 % of the rows
    # over 0.03 m (measured on the 20 wristband trials).
    external_part(USERS.is_dir(), f"the original study's data is not at {USERS}")
    protocol = load_protocol(bundled_protocol("mullen2021-original"))
    task = protocol.task("placing")
    params = protocol.autonomy
    assert params.rotation_max_speed == 0.25
    split, whole = [], []
    for user in ("user1", "user5", "user9"):
        rows = load_pickle(USERS / user / "task1" / "data_method_D.pkl")
        assert isinstance(rows, list)
        for row in rows[::3]:
            pose = np.asarray(row[2], dtype=float)
            s = task.state_from_pose(pose[:3], rotvec_from_rpy(pose[3:6]))
            belief = np.asarray(row[7], dtype=float)
            for clip, out in ((0.25, split), (None, whole)):
                sa = SharedAutonomy(
                    task.goals_at(0.0, s),
                    prompts=task.prompt_array,
                    prior=belief,
                    rotation=task.rotation_mask,
                    **{**params.shared_autonomy_kwargs(), "rotation_max_speed": clip},
                )
                out.append((float(row[8]), sa.step(0.0, s, np.zeros(6)).criticality))
    logged, ours = np.array(split).T
    assert np.median(np.abs(ours - logged)) < 1e-6
    big = logged > 0.03
    assert big.sum() > 50
    assert np.percentile(np.abs(ours[big] / logged[big] - 1.0), 95) < 0.07
    # where the rotation is still undecided (the first 15 s, the logged cost over 0.1) one
    # clip of the 6-D action gives under a third of it (0.034 where the code had 0.15)
    _, one_clip = np.array(whole).T
    undecided = logged > 0.1
    assert undecided.sum() > 20
    assert np.max(one_clip[undecided] / logged[undecided]) < 1 / 3

"""The AR channel: the belief drawn as waypoint trajectories from the end effector to each goal.

At the protocol's frame rate (30–60 Hz) the channel builds one ``foxglove.SceneUpdate`` (JSON)
frame, records it on ``/ar/scene`` and pushes it to the AR sink. Per goal the frame holds one
entity (ARCHITECTURE.md, paper §III):

* waypoints evenly spaced from the end effector (the first moves with it) toward the goal:
  spheres for positions and, when the task's state includes orientation, arrows for
  orientations (interpolated rotation vectors);
* the goal marker: a larger sphere (and arrow) at the goal;
* opacity ``a = b(g)`` (transparent at 0, opaque at 1) and colour linear from dull grey to
  vibrant orange with ``b(g)``; the entity's metadata carries the goal id and ``b(g)``.

Examples
--------
>>> import numpy as np
>>> frame = build_scene_update(
...     1_609_459_200_500_000_000, np.array([0.3, 0.0, 0.5, 0, 0, 0]),
...     np.array([[0.45, -0.5, 0.65, 0, 0, 0], [0.45, -0.5, 0.2, 0, 0, 0]]),
...     np.array([0.75, 0.25]), ("top", "bottom"), orientation=False)
>>> [e["id"] for e in frame["entities"]], len(frame["entities"][0]["spheres"])
(['goal/top', 'goal/bottom'], 5)
>>> frame["entities"][1]["spheres"][0]["color"]["a"], frame["entities"][0]["timestamp"]
(0.25, {'sec': 1609459200, 'nsec': 500000000})
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from labkit.autonomy import kernel
from labkit.channels import AR_SCENE, TF
from labkit.feedback.channel import (
    FeedbackChannel,
    FeedbackContext,
    FeedbackError,
    Pacer,
)

if TYPE_CHECKING:
    from labkit.autonomy import Tick

__all__ = [
    "GREY_RGB",
    "ORANGE_RGB",
    "WAYPOINTS",
    "ARChannel",
    "belief_as_shown",
    "belief_colour",
    "build_scene_update",
    "effector_transform",
    "quaternions_from_rotvecs",
]

#: Colour of a goal the robot rules out (b = 0): a dull grey (r, g, b in [0, 1]).
GREY_RGB = (0.55, 0.55, 0.55)
#: Colour of a goal the robot is sure of (b = 1): a vibrant orange.
ORANGE_RGB = (1.0, 0.45, 0.0)
#: Waypoints per goal between the end effector and the goal marker (the first at the effector).
WAYPOINTS = 4

_WAYPOINT_DIAMETER_M = 0.02
_MARKER_DIAMETER_M = 0.05
_SHAFT_LENGTH_M, _SHAFT_DIAMETER_M, _HEAD_LENGTH_M, _HEAD_DIAMETER_M = 0.05, 0.006, 0.02, 0.014
# Constant parts of every frame, shared by its primitives (orjson encodes them each time).
_WAYPOINT_SIZE = dict.fromkeys("xyz", _WAYPOINT_DIAMETER_M)
_MARKER_SIZE = dict.fromkeys("xyz", _MARKER_DIAMETER_M)
_IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
_FOREVER = {"sec": 0, "nsec": 0}
_COMPONENTS = ("x", "y", "z", "rx", "ry", "rz")
#: The frame the scene's poses are in (and the parent of ``end_effector`` on ``/tf``).
ROBOT_BASE = "robot_base"


def effector_transform(
    t_ns: int, effector_pose: np.ndarray, orientation_weight: float = 1.0
) -> dict[str, Any]:
    """``foxglove.FrameTransform`` robot_base → end_effector for ``/tf`` (JSON-ready).

    Parameters
    ----------
    t_ns : int
        Session clock, nanoseconds since the Unix epoch.
    effector_pose : numpy.ndarray
        Shape (6,): position (m) and rotation vector × ``orientation_weight``.
    orientation_weight : float
        Metres per radian of the rotation components.

    Examples
    --------
    >>> tf = effector_transform(5, np.array([0.3, 0.0, 0.5, 0.0, 0.0, np.pi]))
    >>> tf["child_frame_id"], tf["translation"], round(tf["rotation"]["z"], 6)
    ('end_effector', {'x': 0.3, 'y': 0.0, 'z': 0.5}, 1.0)
    """
    x, y, z = (float(v) for v in effector_pose[:3])
    qx, qy, qz, qw = quaternions_from_rotvecs(
        np.asarray(effector_pose[3:6], dtype=float) / orientation_weight
    ).tolist()
    return {
        "timestamp": {"sec": t_ns // 1_000_000_000, "nsec": t_ns % 1_000_000_000},
        "parent_frame_id": ROBOT_BASE,
        "child_frame_id": "end_effector",
        "translation": {"x": x, "y": y, "z": z},
        "rotation": {"x": qx, "y": qy, "z": qz, "w": qw},
    }


def belief_colour(belief: np.ndarray) -> np.ndarray:
    """RGBA per goal: linear grey → orange with ``b(g)``, alpha = ``b(g)``; shape (G, 4).

    Examples
    --------
    >>> belief_colour(np.array([0.0, 1.0])).round(2).tolist()
    [[0.55, 0.55, 0.55, 0.0], [1.0, 0.45, 0.0, 1.0]]
    """
    b = np.clip(np.asarray(belief, dtype=float), 0.0, 1.0)[:, None]
    grey = np.asarray(GREY_RGB)
    rgb = grey + b * (np.asarray(ORANGE_RGB) - grey)
    return np.clip(np.hstack((rgb, b)), 0.0, 1.0)


def quaternions_from_rotvecs(rotvecs: np.ndarray) -> np.ndarray:
    """Unit quaternions (x, y, z, w) of rotation vectors (radians), shape (..., 4).

    Examples
    --------
    >>> quaternions_from_rotvecs(np.array([[0.0, 0.0, np.pi]])).round(6).tolist()
    [[0.0, 0.0, 1.0, 0.0]]
    """
    r = np.asarray(rotvecs, dtype=float)
    angle = np.linalg.norm(r, axis=-1, keepdims=True)
    half = 0.5 * angle
    # sin(θ/2)/θ → 1/2 as θ → 0; the series keeps tiny rotations exact.
    flat = np.ascontiguousarray(half, dtype=np.float64).reshape(-1)
    sin_half = kernel.sin_of(flat).reshape(half.shape)
    cos_half = kernel.cos_of(flat).reshape(half.shape)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(
            angle > 1e-8, sin_half / np.where(angle > 0, angle, 1.0), 0.5 - angle * angle / 48.0
        )
    return np.concatenate((r * scale, cos_half), axis=-1)


def _opacity(b: float) -> float:
    """A goal's opacity on the overlay: its belief clipped to [0, 1]."""
    return min(max(float(b), 0.0), 1.0)


def _belief_text(a: float) -> str:
    """The ``belief`` metadata of a goal's entity: its opacity to 6 decimals."""
    return f"{a:.6f}"


def belief_as_shown(belief: np.ndarray) -> tuple[float, ...]:
    """The belief a frame of ``belief`` shows, per goal, as its reader parses it back: each
    entity's ``belief`` metadata (:func:`build_scene_update`) as a float, so the same bits as
    reading the frame (:meth:`labkit.devices.ar_sink.SimulatedHeadset.seen_belief`).

    >>> belief_as_shown(np.array([0.1234567, 1.2, -0.1]))
    (0.123457, 1.0, 0.0)
    """
    return tuple(float(_belief_text(_opacity(b))) for b in belief)


def build_scene_update(
    t_ns: int,
    effector_pose: np.ndarray,
    goal_poses: np.ndarray,
    belief: np.ndarray,
    goal_ids: tuple[str, ...],
    *,
    orientation: bool,
    orientation_weight: float = 1.0,
    waypoints: int = WAYPOINTS,
    goal_names: tuple[str, ...] | None = None,
) -> dict[str, Any]:
    """One AR frame as a ``foxglove.SceneUpdate`` dict (JSON-ready).

    Parameters
    ----------
    t_ns : int
        Frame time, session clock, nanoseconds since the Unix epoch.
    effector_pose : numpy.ndarray
        Shape (6,): end-effector position (m) and rotation vector × ``orientation_weight``.
    goal_poses : numpy.ndarray
        Shape (G, 6): each goal's current pose, same units.
    belief : numpy.ndarray
        Shape (G,): b(g).
    goal_ids : tuple of str
        Entity ids are ``goal/<id>``.
    goal_names : tuple of str, optional
        The goals' display names, as each entity's ``goal_name`` metadata (what the headset
        page's desktop preview labels the goal with).
    orientation : bool
        Draw orientation arrows (tasks whose state includes orientation).
    orientation_weight : float
        Metres per radian of the rotation components (divided out for the quaternions).
    waypoints : int
        Waypoints per goal, the first at the end effector.

    Returns
    -------
    dict
        ``{"deletions": [], "entities": [...]}``, one entity per goal.
    """
    stamp = {"sec": t_ns // 1_000_000_000, "nsec": t_ns % 1_000_000_000}
    g = goal_poses.shape[0]
    frac = np.arange(waypoints + 1, dtype=float) / waypoints  # last one = the goal marker
    path = effector_pose + frac[None, :, None] * (goal_poses - effector_pose)[:, None, :]
    positions = path[:, :, :3].tolist()
    quats = (
        quaternions_from_rotvecs(path[:, :, 3:] / orientation_weight).tolist()
        if orientation
        else None
    )
    sizes = [_WAYPOINT_SIZE] * waypoints + [_MARKER_SIZE]
    # Plain floats: eight goals are cheaper in Python than through numpy.
    grey_r, grey_g, grey_b = GREY_RGB
    dr, dg, db = (o - c for o, c in zip(ORANGE_RGB, GREY_RGB, strict=True))
    entities = []
    for k in range(g):
        a = _opacity(belief[k])
        colour = {"r": grey_r + a * dr, "g": grey_g + a * dg, "b": grey_b + a * db, "a": a}
        spheres = []
        arrows = []
        for j, (x, y, z) in enumerate(positions[k]):
            position = {"x": x, "y": y, "z": z}
            spheres.append(
                {
                    "pose": {"position": position, "orientation": _IDENTITY},
                    "size": sizes[j],
                    "color": colour,
                }
            )
            if quats is not None:
                qx, qy, qz, qw = quats[k][j]
                arrows.append(
                    {
                        "pose": {
                            "position": position,
                            "orientation": {"x": qx, "y": qy, "z": qz, "w": qw},
                        },
                        "shaft_length": _SHAFT_LENGTH_M,
                        "shaft_diameter": _SHAFT_DIAMETER_M,
                        "head_length": _HEAD_LENGTH_M,
                        "head_diameter": _HEAD_DIAMETER_M,
                        "color": colour,
                    }
                )
        goal_id = goal_ids[k]
        entities.append(
            {
                "timestamp": stamp,
                "frame_id": ROBOT_BASE,
                "id": f"goal/{goal_id}",
                "lifetime": _FOREVER,
                "frame_locked": False,
                "metadata": [
                    {"key": "goal_id", "value": goal_id},
                    {"key": "belief", "value": _belief_text(a)},
                    *([] if goal_names is None else [{"key": "goal_name", "value": goal_names[k]}]),
                ],
                "arrows": arrows,
                "cubes": [],
                "spheres": spheres,
                "cylinders": [],
                "lines": [],
                "triangles": [],
                "texts": [],
                "models": [],
            }
        )
    return {"deletions": [], "entities": entities}


def _clear_all(t_ns: int) -> dict[str, Any]:
    stamp = {"sec": t_ns // 1_000_000_000, "nsec": t_ns % 1_000_000_000}
    return {"deletions": [{"timestamp": stamp, "type": 1, "id": ""}], "entities": []}


class ARChannel(FeedbackChannel):
    """Builds, records and pushes the AR frame at the protocol's frame rate."""

    id = "ar"

    def __init__(self) -> None:
        self._ctx: FeedbackContext | None = None
        self._pacer = Pacer(1.0, 0)
        #: The belief in the last frame pushed (what the overlay shows), or None.
        self.shown_belief: np.ndarray | None = None
        #: Frames built this trial.
        self.frames = 0

    def start(self, ctx: FeedbackContext) -> None:
        self._ctx = ctx
        self._pacer = Pacer(ctx.ar_frame_rate_hz, ctx.start_ns)
        self._select = np.array([_COMPONENTS.index(c) for c in ctx.state_components])
        self._orientation = bool(np.any(self._select >= 3))
        self._base = np.asarray(ctx.base_pose, dtype=float)
        self.shown_belief = None
        self.frames = 0

    def idle_until_ns(self) -> int:
        return self._pacer.next_ns  # on_tick draws only when its pacer is due

    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
        if not self._pacer.due(t_ns):
            return
        ctx = self._ctx
        if ctx is None:
            raise FeedbackError("the AR channel got a tick before start(); start it first")
        self.shown_belief = tick.belief
        self.frames += 1
        sink = ctx.ar_sink
        if not ctx.keeps_frames:
            if sink is None:
                return  # nobody sees or keeps the frame: build none
            if sink.takes_belief_only:
                # A design run's twin: what it would see of the frame, without the frame
                # (building it was 14 % of a simulated participant's CPU)
                sink.show_belief(belief_as_shown(tick.belief))
                return
        effector = self._base.copy()
        effector[self._select] = state
        targets = ctx.targets()
        goals = np.tile(self._base, (targets.shape[0], 1))
        goals[:, self._select] = targets
        frame = build_scene_update(
            t_ns,
            effector,
            goals,
            tick.belief,
            ctx.goal_ids,
            orientation=self._orientation,
            orientation_weight=ctx.orientation_weight,
            goal_names=ctx.goal_names,
        )
        if ctx.keeps_frames:
            ctx.write(AR_SCENE, t_ns, frame)
            # Where the end effector is, in the scene's frame: the 3-D view's robot, and the
            # robot positions the headset's calibration pairs its placed points with.
            ctx.write(TF, t_ns, effector_transform(t_ns, effector, ctx.orientation_weight))
        if sink is not None:
            sink.push(frame)

    def stop(self) -> None:
        ctx = self._ctx
        if ctx is None:
            return
        self._ctx = None
        frame = _clear_all(ctx.clock.now_ns())
        ctx.write(AR_SCENE, ctx.clock.now_ns(), frame)
        if ctx.ar_sink is not None and ctx.ar_sink.connected:
            ctx.ar_sink.push(frame)
        self.shown_belief = None

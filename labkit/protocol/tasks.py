"""A task of a protocol: its state space, goals, prompts and end condition, ready for the loop.

The trial loop calls these methods every control tick (1 kHz), so everything that can be is
computed once at load time: index maps between poses and the task's state, the goal array, the
densely resampled paths of moving goals, the prompt array.

State space (ARCHITECTURE.md): the task's ``state`` lists components out of
``x, y, z`` (position, metres) and ``rx, ry, rz`` (the end effector's rotation vector in the
robot's base frame, radians, multiplied by ``orientation_weight`` metres per radian), so every
distance is a plain Euclidean norm in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from labkit.autonomy import kernel
from labkit.protocol.rotation import rotvec_from_rpy

__all__ = [
    "Forgetting",
    "Goal",
    "Instruction",
    "Obstacle",
    "Prompt",
    "ScriptedBelief",
    "ScriptedCertainty",
    "StartDelay",
    "Task",
    "TaskGeometry",
    "rotvec_from_rpy",
    "state_point",
]

_COMPONENTS = ("x", "y", "z", "rx", "ry", "rz")
# Spacing of the dense resampling of moving goals' paths, metres: fine enough that the
# look-ahead point moves smoothly, coarse enough that projecting onto the paths stays cheap.
_PATH_STEP_M = 0.005


def state_point(
    state: tuple[str, ...] | list[str],
    orientation_weight: float,
    position: object,
    rpy: object | None = None,
) -> np.ndarray:
    """A pose as a point of a task's state space.

    .. math:: s = [p,\\; w \\cdot r(\\mathrm{rpy})]_{\text{state}}

    where p is the position (metres), r the rotation vector of the roll-pitch-yaw angles
    (radians), w the ``orientation_weight`` (metres per radian), and only the state's
    components are kept, in its order.

    Examples
    --------
    >>> state_point(("x", "z"), 0.1, [0.4, 0.0, 0.3]).tolist()
    [0.4, 0.3]
    """
    rotvec = rotvec_from_rpy(np.asarray(rpy if rpy is not None else [0.0, 0.0, 0.0], float))
    pose = np.concatenate((np.asarray(position, dtype=float), rotvec * orientation_weight))
    return pose[[_COMPONENTS.index(c) for c in state]]


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False, slots=True)
class Goal:
    """One candidate goal.

    Attributes
    ----------
    id, name : str
        Identifier and display name.
    target : numpy.ndarray or None
        Shape (D,): a static goal's state (None for a moving goal).
    path : numpy.ndarray or None
        Shape (K, D): the waypoints of a moving goal, state units (None for a static goal).
    position, rpy : numpy.ndarray or None
        The static goal's pose as written in the protocol (metres, radians).
    description : str
        Where the goal is, in words for the participant (``back shelf, bottom, upright``);
        empty when the protocol gives none (:func:`labkit.protocol.goal_words.goal_words`
        then builds the words from the name and the geometry).
    """

    id: str
    name: str
    target: np.ndarray | None
    path: np.ndarray | None = None
    position: np.ndarray | None = None
    rpy: np.ndarray | None = None
    description: str = ""


@dataclass(frozen=True, eq=False, slots=True)
class Prompt:
    """A prompt of a task: the two actions that answer it and the wristband pattern that asks.

    Attributes
    ----------
    id : str
        ``up_down``, ``left_right`` or ``circular``.
    responses : numpy.ndarray
        Shape (2, D), state units per second.
    pattern : str
        The wristband pattern's name (``alternate_top_bottom``, ...).
    sigma : float or None
        The prompt's own criticality threshold (``tasks[].prompts.<id>.sigma``), in place of
        the task's; None for the task's.
    """

    id: str
    responses: np.ndarray
    pattern: str
    sigma: float | None = None


@dataclass(frozen=True, slots=True)
class Instruction:
    """The card a participant's screen shows before each trial of a task (``tasks[].instruction``).

    Attributes
    ----------
    text : str
        What to do ("Teach the robot to put the block on the back shelf, bottom").
    image : str or None
        An image shown under the text, as the protocol names it (relative to the study folder).
    """

    text: str
    image: str | None = None


@dataclass(frozen=True, slots=True)
class Forgetting:
    """When the robot forgets: the belief resets once, at a time or a progress.

    Exactly one of ``at_s`` (trial seconds) and ``progress_fraction`` (fraction of the start's
    distance to the true goal that the robot has covered) is set. Without ``toward`` the
    belief resets to the prior. With it (a goal index) the robot is confused toward that goal:
    a share ``weight`` :math:`w` of the belief moves onto it,
    :math:`b' = (1 - w)\\, b + w\\, e_{toward}` (the original study's Forgetting script put
    0.43 of the belief on the front-bottom place: :meth:`reset_belief`).
    """

    at_s: float | None = None
    progress_fraction: float | None = None
    toward: int | None = None
    weight: float = 0.0

    def reset_belief(self, belief: np.ndarray, prior: np.ndarray) -> np.ndarray:
        """The belief after the reset, from the belief ``belief`` (G,) before it and the
        task's ``prior`` (G,): the prior, or :math:`(1 - w)\\, b + w\\, e_{toward}`."""
        if self.toward is None:
            return np.array(prior, dtype=np.float64)
        out = (1.0 - self.weight) * np.asarray(belief, dtype=np.float64)
        out[self.toward] += self.weight
        return out


@dataclass(frozen=True, slots=True)
class ScriptedCertainty:
    """The belief is set to certainty on the true goal once the participant has taught this long.

    ``after_effort_s`` counts the trial seconds of ticks whose input taught the inference
    (‖a_h‖ above the input deadband), as the interaction time does. Applied once; the goals
    then ruled out stay at 0. The original study's task 3 prior B (``sorting_certain``) did
    this (protocols/CALIBRATION.md, "The original protocol's physics").
    """

    after_effort_s: float


@dataclass(frozen=True, slots=True)
class ScriptedBelief:
    """The belief is set to ``belief`` once, ``at_s`` trial seconds in, whatever the input.

    Goals it rules out (at 0) stay ruled out. The original study's task 3 did this (its
    script set the belief to the two inner shelf places at a random 5-13 s;
    protocols/CALIBRATION.md, "The original protocol's physics").
    """

    at_s: float
    belief: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class StartDelay:
    """The robot is held still for the first :math:`D \\sim U(\\text{min\\_s}, \\text{max\\_s})`
    seconds of a trial (drawn per trial from its seed); the loop, the inference and the
    recording run meanwhile.

    The original study's scripts slept a random 1-5 s before the robot moved (the logs: the
    robot first moved 1.4-5.4 s after a trial's first row, median 3.4 s, in every task;
    protocols/CALIBRATION.md, "The original protocol's physics").
    """

    min_s: float
    max_s: float


@dataclass(frozen=True, slots=True)
class Obstacle:
    """An axis-aligned box in the workspace (metres), drawn by the AR and pybullet scenes."""

    center: tuple[float, float, float]
    half_extents: tuple[float, float, float]
    opening_radius: float = 0.0


@dataclass(frozen=True, eq=False)
class TaskGeometry:
    """The arrays a task's per-tick methods compute with, for a compiled fast path.

    ``layout`` is how :meth:`Task.state_from_pose` builds the state (``position``: x, y, z;
    ``pose``: the whole pose; ``selected``: the components ``select`` picks from the pose,
    rotation scaled by ``orientation_weight``); ``command_scale`` maps an action to the twist
    (:meth:`Task.command_from_action`); ``final_target`` and ``start_distance`` (metres) are the
    true goal's end and the start state's distance from it. For moving goals ``dense`` (G, N, D),
    ``dense_flat`` (G·N, D), ``dense_sq`` (G·N,), ``dense_last`` (G,) and ``lookahead_steps``
    are what :func:`labkit.autonomy.kernel.path_targets` takes (``None`` and 0 for static
    goals). ``forget_at_s`` or ``forget_covered_m`` is the forgetting reset's threshold in
    trial seconds or in metres covered toward the true goal (:meth:`Task.forgetting_due`).
    """

    layout: str
    select: np.ndarray
    command_scale: np.ndarray
    orientation_weight: float
    final_target: np.ndarray
    start_distance: float
    dense: np.ndarray | None
    dense_flat: np.ndarray | None
    dense_sq: np.ndarray | None
    dense_last: np.ndarray | None
    lookahead_steps: int
    forget_at_s: float | None
    forget_covered_m: float | None


@dataclass(frozen=True, eq=False)
class Task:
    """A task as the trial loop needs it.

    Attributes
    ----------
    id, name, description : str
    state : tuple of str
        The state components, e.g. ``("x", "y", "z", "rx", "ry", "rz")``.
    orientation_weight : float
        Metres per radian applied to the rotation-vector components.
    start_position, start_rpy : numpy.ndarray
        The robot's start pose (metres, radians).
    goals : tuple of Goal
    true_goal : str
        The id of the goal the participant is asked to teach.
    prior : numpy.ndarray
        Shape (G,), the belief at the trial's start (and after a forgetting reset).
    tolerance : float
        The trial ends when the state is this close to the true goal's final target (metres).
    time_limit_s : float
        ... or when this much trial time has passed.
    prompts : tuple of Prompt
    lookahead_m : float or None
        For moving goals: how far ahead of the robot's projection onto each path its target is.
    forgetting : Forgetting or None
    obstacle : Obstacle or None
    scripted_certainty : ScriptedCertainty or None
        A scripted manipulation of the belief: certainty on the true goal after some effort.
    scripted_belief : ScriptedBelief or None
        A scripted manipulation of the belief: a given belief at a given time.
    start_delay : StartDelay or None
        The robot held still for a random time at the trial's start.
    sigma : float or None
        The task's criticality threshold (``tasks[].sigma``), in place of ``autonomy.sigma``;
        None to use the protocol's.
    beta : float or None
        The task's rationality per belief update (``tasks[].beta``), in place of
        ``autonomy.beta``; None to use the protocol's (the original study's code learned at
        another rate in each task).
    prompt_beta : float or None
        The rationality of the prompts' response model in this task (``tasks[].prompt_beta``,
        their information gain), in place of the task's β; None to use it. The original
        study's ``sorting_certain`` did not learn from input (β 0) but chose its prompts as
        Sorting does.
    """

    id: str
    name: str
    description: str
    state: tuple[str, ...]
    orientation_weight: float
    start_position: np.ndarray
    start_rpy: np.ndarray
    goals: tuple[Goal, ...]
    true_goal: str
    prior: np.ndarray
    tolerance: float
    time_limit_s: float
    prompts: tuple[Prompt, ...]
    lookahead_m: float | None = None
    forgetting: Forgetting | None = None
    obstacle: Obstacle | None = None
    scripted_certainty: ScriptedCertainty | None = None
    instruction: Instruction | None = None
    scripted_belief: ScriptedBelief | None = None
    start_delay: StartDelay | None = None
    sigma: float | None = None
    beta: float | None = None
    prompt_beta: float | None = None
    # Precomputed in __post_init__.
    _select: np.ndarray = field(init=False, repr=False)
    _layout: str = field(init=False, repr=False)
    _command_scale: np.ndarray = field(init=False, repr=False)
    _static_goals: np.ndarray | None = field(init=False, repr=False)
    _dense: np.ndarray | None = field(init=False, repr=False)
    _dense_last: np.ndarray | None = field(init=False, repr=False)
    _lookahead_steps: int = field(init=False, repr=False)
    _dense_flat: np.ndarray | None = field(init=False, repr=False)
    _prompt_array: np.ndarray = field(init=False, repr=False)
    _final_true: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        put = object.__setattr__
        select = np.array([_COMPONENTS.index(c) for c in self.state], dtype=np.intp)
        put(self, "_select", select)
        # The two layouts of labkit's protocols skip the selection (the loop's 1 kHz path).
        layout = {3: "position", 6: "pose"}.get(len(select), "selected")
        put(self, "_layout", layout if select.tolist() == list(range(len(select))) else "selected")
        scale = np.where(select >= 3, 1.0 / self.orientation_weight, 1.0)
        put(self, "_command_scale", scale)
        targets = [g.target for g in self.goals if g.target is not None]
        if len(targets) == len(self.goals):
            static = _frozen(np.stack(targets))
            put(self, "_static_goals", static)
            put(self, "_dense", None)
            put(self, "_dense_last", None)
            put(self, "_dense_flat", None)
            put(self, "_lookahead_steps", 0)
            final = static[self.true_goal_index]
        else:
            dense = [_resample(g.path) for g in self.goals]  # type: ignore[arg-type]
            n = max(len(d) for d in dense)
            # Pad with each path's last point, so one (G, N, D) array serves all paths.
            padded = np.stack([np.vstack([d, np.repeat(d[-1:], n - len(d), 0)]) for d in dense])
            put(self, "_static_goals", None)
            put(self, "_dense", _frozen(padded))
            # For the nearest point per path, ||p - s||² = ||p||² - 2 p·s + ||s||²; the last
            # term is the same for every p, so one matrix-vector product finds the minimum.
            flat = padded.reshape(-1, padded.shape[2])
            put(self, "_dense_flat", _frozen(flat))
            put(self, "_dense_last", np.array([len(d) - 1 for d in dense], dtype=np.intp))
            put(self, "_lookahead_steps", round((self.lookahead_m or 0.0) / _PATH_STEP_M))
            final = dense[self.true_goal_index][-1]
        put(self, "_final_true", _frozen(final))
        arr = (
            np.stack([p.responses for p in self.prompts])
            if self.prompts
            else np.zeros((0, 2, self.dim))
        )
        put(self, "_prompt_array", _frozen(arr))

    # The two values that need the compiled kernel are computed when first used, not at
    # load time: loading the kernel's compiled code costs about half a second, which every
    # command that only reads a protocol (``participant add``, ``session status``) would pay.
    @cached_property
    def _dense_sq(self) -> np.ndarray | None:
        """||s||² of every dense path point (moving goals), for the nearest-point search."""
        return None if self._dense_flat is None else _frozen(kernel.row_sq_norms(self._dense_flat))

    @cached_property
    def _start_distance(self) -> float:
        """The start state's distance from the true goal's final target (metres).

        Per tick the Forgetting check needs it; the start state costs a scipy rotation to
        build, so it is computed once.
        """
        return math.sqrt(kernel.sq_distance(self.start_state, self._final_true))

    # ------------------------------------------------------------------ shape and names
    @property
    def dim(self) -> int:
        """D, the number of state components."""
        return len(self.state)

    @property
    def has_orientation(self) -> bool:
        """Whether the state includes rotation components."""
        return bool(np.any(self._select >= 3))

    @property
    def moving_goals(self) -> bool:
        """Whether the goals are trajectories (the Avoiding task)."""
        return self._static_goals is None

    @property
    def goal_names(self) -> tuple[str, ...]:
        """Display names of the goals, in goal order."""
        return tuple(g.name for g in self.goals)

    @property
    def goal_ids(self) -> tuple[str, ...]:
        """Ids of the goals, in goal order."""
        return tuple(g.id for g in self.goals)

    @property
    def true_goal_index(self) -> int:
        """Index of the true goal in goal order."""
        return self.goal_ids.index(self.true_goal)

    @property
    def prompt_ids(self) -> tuple[str, ...]:
        """Ids of this task's prompts, in the order of :attr:`prompt_array`."""
        return tuple(p.id for p in self.prompts)

    @property
    def rotation_mask(self) -> np.ndarray:
        """Which state components are rotations, (D,) bool (for the split clip,
        ``autonomy.rotation_max_speed``)."""
        return self._select >= 3

    def prompt_sigmas(self, sigma: float) -> tuple[float, ...]:
        """Each prompt's own criticality threshold, in :attr:`prompt_array`'s order (``sigma``,
        the trial's threshold, where a prompt has none)."""
        return tuple(sigma if p.sigma is None else p.sigma for p in self.prompts)

    @property
    def prompt_array(self) -> np.ndarray:
        """Shape (U, 2, D): each prompt's two response actions (state units per second)."""
        return self._prompt_array

    def prompt(self, prompt_id: str) -> Prompt:
        """The prompt with id ``prompt_id``; ``KeyError`` when the task has none."""
        for p in self.prompts:
            if p.id == prompt_id:
                return p
        raise KeyError(f"task {self.id!r} has no prompt {prompt_id!r}; it has {self.prompt_ids}")

    # ------------------------------------------------------------------ poses and commands
    def state_from_pose(self, position: np.ndarray, rotvec: np.ndarray) -> np.ndarray:
        """The task state of an end-effector pose.

        Parameters
        ----------
        position : array_like, shape (3,)
            Metres, robot base frame.
        rotvec : array_like, shape (3,)
            Rotation vector, radians.

        Returns
        -------
        numpy.ndarray
            Shape (D,): the selected components, rotation scaled by ``orientation_weight``.
        """
        layout = self._layout
        if layout == "position":  # x, y, z
            return np.array(position, dtype=np.float64)
        pose = np.concatenate((position, np.asarray(rotvec) * self.orientation_weight))
        return pose if layout == "pose" else pose[self._select]

    @property
    def start_state(self) -> np.ndarray:
        """The state of the start pose."""
        return self.state_from_pose(self.start_position, rotvec_from_rpy(self.start_rpy))

    @property
    def start_rotvec(self) -> np.ndarray:
        """The start orientation as a rotation vector (radians)."""
        return rotvec_from_rpy(self.start_rpy)

    def command_from_action(self, a: np.ndarray) -> np.ndarray:
        """The end-effector twist that realises action ``a``.

        Parameters
        ----------
        a : array_like, shape (D,)
            Action in state units per second (m/s; orientation components scaled by
            ``orientation_weight``). Every protocol states its speeds in these physical
            units, so the assistance's offsets (metres) and its speed cap (m/s) agree.

        Returns
        -------
        numpy.ndarray
            Shape (6,): linear velocity (m/s) then angular velocity (rad/s); components the
            task's state lacks are zero.

        Notes
        -----
        :math:`\\text{twist} = a \\cdot w`, with :math:`w` = 1 for position components and
        1 / ``orientation_weight`` for orientation. It is the rate of change of
        the rotation vector, which equals the angular velocity for small rotations about the
        current orientation; the robot backends integrate it as an angular velocity.
        """
        twist = np.zeros(6)
        twist[self._select] = np.asarray(a) * self._command_scale
        return twist

    # ------------------------------------------------------------------ goals and end
    def goals_at(self, t_s: float, s: np.ndarray) -> np.ndarray:
        """The goals' current targets, shape (G, D).

        Static goals are returned as they are. For moving goals each goal's target is the
        point ``lookahead_m`` ahead (along its path) of the path point nearest to the state
        ``s``: the targets advance as the robot advances and stand still while it stands still,
        as in the original study's logs. ``t_s`` (trial seconds) is accepted so that the loop
        has one call for every task; no task of the shipped protocols moves its goals by time.
        """
        if self._static_goals is not None:
            return self._static_goals
        dense, last = self._dense, self._dense_last
        if dense is None or last is None:  # unreachable: set together with _static_goals=None
            raise RuntimeError("moving goals without resampled paths")
        return kernel.path_targets(  # type: ignore[no-any-return]
            dense,
            self._dense_flat,
            self._dense_sq,
            last,
            self._lookahead_steps,
            np.asarray(s, dtype=np.float64),
            np.empty((dense.shape[0], dense.shape[2])),
        )

    def final_target(self) -> np.ndarray:
        """Where the true goal ends: its target, or the end of its path."""
        return self._final_true

    def distance_to_true_goal(self, s: np.ndarray) -> float:
        """Euclidean distance (metres) of ``s`` from the true goal's final target."""
        return math.sqrt(kernel.sq_distance(np.asarray(s, dtype=np.float64), self._final_true))

    def is_done(self, s: np.ndarray, t_s: float) -> bool:
        """Whether the trial ends: the true goal reached within the tolerance, or time is up."""
        return t_s >= self.time_limit_s or self.distance_to_true_goal(s) <= self.tolerance

    def forgetting_due(self, s: np.ndarray, t_s: float) -> bool:
        """Whether the forgetting reset is due at ``(s, t_s)``; the loop applies it once."""
        f = self.forgetting
        if f is None:
            return False
        if f.at_s is not None:
            return t_s >= f.at_s
        covered = self._start_distance - self.distance_to_true_goal(s)
        return covered >= self._forget_covered_m()

    def _forget_covered_m(self) -> float:
        """The distance covered toward the true goal at which forgetting by progress is due."""
        fraction = 0.0 if self.forgetting is None else self.forgetting.progress_fraction or 0.0
        return fraction * self._start_distance

    def geometry(self) -> TaskGeometry:
        """The arrays the per-tick methods compute with (see :class:`TaskGeometry`)."""
        f = self.forgetting
        at_s = None if f is None else f.at_s
        covered = None if f is None or at_s is not None else self._forget_covered_m()
        return TaskGeometry(
            self._layout,
            self._select.astype(np.int64),
            self._command_scale,
            self.orientation_weight,
            self._final_true,
            self._start_distance,
            self._dense,
            self._dense_flat,
            self._dense_sq,
            None if self._dense_last is None else self._dense_last.astype(np.int64),
            self._lookahead_steps,
            at_s,
            covered,
        )


def _resample(path: np.ndarray) -> np.ndarray:
    """Points every ``_PATH_STEP_M`` metres of arc length along a polyline (ends included)."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    arc = np.concatenate(([0.0], np.cumsum(seg)))
    n = max(2, int(np.ceil(arc[-1] / _PATH_STEP_M)) + 1)
    at = np.linspace(0.0, arc[-1], n)
    return np.stack([np.interp(at, arc, path[:, k]) for k in range(path.shape[1])], axis=1)
